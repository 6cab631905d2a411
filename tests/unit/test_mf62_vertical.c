/* unit.mf62_vertical: the MF-Tyre 6.1 / 6.2 vertical model (tire/mf52_vertical.h) on
 * tests/data/tires/mf61/synthetic_205_55R16_mf62.tir (synthetic, see its README; every vertical
 * term non-zero, INFLPRES 2.6 bar against NOMPRES 2.2 bar, PFZ1 0.65).  References:
 *  - the MF 6.2 load law written out here in the equation manual's literal form (as MFeval's
 *    calculateFz62 has it: gamma inside both camber brackets, Q_FZ1 from VERTICAL_STIFFNESS):
 *      R_omega = R0 (Q_RE0 + Q_V1 (Omega R0/V0)^2),  rho_zfr = R_omega - Rl,
 *      rho_zg  = ((Q_CAM1 Rl + Q_CAM2 Rl^2) gamma)^2 (rtw/8) |tan gamma|
 *                / ((Q_CAM1 R_omega + Q_CAM2 R_omega^2) gamma)^2 - Q_CAM3 rho_zfr |gamma|,
 *      rho_z   = rho_zfr + rho_zg,  Sfyg = (Q_FYS1 + Q_FYS2 Rl/R_omega + Q_FYS3 (Rl/R_omega)^2) gamma,
 *      Fz      = (1 + Q_V2 (R0/V0)|Omega| - (Q_FCX Fx/Fz0)^2 - ((rho_z/R0)^Q_FCY2 Q_FCY (Fy - Sfyg)/Fz0)^2)
 *                (1 + PFZ1 dpi) (Q_FZ1 rho_z/R0 + Q_FZ2 (rho_z/R0)^2) Fz0,
 *    at five states, 1e-12 relative; the inverse (deflection at a load) gives the load back;
 *  - through the tire interface with a penetration: Fz is the law at the tire's own Fx, Fy
 *    (the fixed point, 1e-9) and Rl = R0 - penetration; with that load given, the same Rl;
 *  - reduction: with Q_FCY2, Q_CAM1-3, Q_FYS1-3 zero and Q_RE0 = 1 the FITTYP 62 file gives the
 *    FITTYP 61 file's Fz, Rl, Re, Fx, Fy bit for bit, and its vertical functions give the MF 5.2
 *    vertical model's (the same coefficients under the 5.2 names in a FITTYP 6 file, at the
 *    nominal pressure, Q_FZ2 = 0 so that both laws have the stiffness VERTICAL_STIFFNESS) bit
 *    for bit. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parser/diag.h"
#include "parser/teimorbit.h"
#include "tests/check.h"
#include "tire/mf52_params.h"
#include "tire/mf52_vertical.h"
#include "tire/tire_model.h"

static const char *tir_rel = "tests/data/tires/mf61/synthetic_205_55R16_mf62.tir";

static char *read_text(const char *rel)
{
    const char *src = getenv("ADMRUN_SOURCE_DIR");
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", src && *src ? src : ".", rel);
    FILE *fp = fopen(path, "rb");
    if (!fp) return NULL;
    fseek(fp, 0, SEEK_END);
    long n = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    size_t got = s ? fread(s, 1, (size_t)n, fp) : 0;
    fclose(fp);
    if (!s) return NULL;
    s[got] = 0;
    return s;
}

/* text with the line of KEY replaced by "NEWKEY = value" (the key renamed when newkey given) */
static char *set_key(char *text, const char *key, const char *newkey, const char *value)
{
    size_t n = strlen(text), k = strlen(key);
    char *line = text;
    while (line && *line) {
        if (strncmp(line, key, k) == 0 && (line[k] == ' ' || line[k] == '=')) break;
        line = strchr(line, '\n');
        if (line) line++;
    }
    if (!line || !*line) {
        fprintf(stderr, "set_key: no line %s\n", key);
        exit(2);
    }
    char *end = strchr(line, '\n');
    if (!end) end = text + n;
    char *out = malloc(n + 128 + strlen(value));
    size_t head = (size_t)(line - text);
    memcpy(out, text, head);
    size_t w = head + (size_t)sprintf(out + head, "%s = %s", newkey ? newkey : key, value);
    strcpy(out + w, end);
    free(text);
    return out;
}

typedef struct loaded {
    teim_file *f;
    mf52_params p;
    mf52_vertical v;
    tire_instance t;
    int ok;
} loaded;

static void load(const char *name, const char *text, loaded *l)
{
    diag_list d;
    diag_init(&d, NULL);
    memset(l, 0, sizeof *l);
    l->f = teim_read_buffer(name, text, strlen(text), &d);
    l->ok = l->f && d.errors == 0 && mf52_load_teim(l->f, &l->p, &d) == 0 &&
            mf52_vertical_load(l->f, &l->p, &l->v, &d) == 0 &&
            tire_instance_load(l->f, &d, &l->t) == 0 && d.errors == 0;
    if (!l->ok || d.warnings) diag_print_all(stderr, &d);
    diag_free(&d);
}

static void unload(loaded *l)
{
    if (l->ok) {
        mf52_vertical_free(&l->v);
        tire_instance_free(&l->t);
    }
    teim_free(l->f);
}

static double K(const loaded *l, const char *name)
{
    int i = mf52_param_find(name);
    if (i >= 0 && l->p.present[i]) return l->p.v[i];
    for (int b = 0; b < l->f->nblocks; b++) {
        const teim_key *k = teim_find_key(&l->f->blocks[b], name);
        if (k) return k->value.number;
    }
    fprintf(stderr, "no key %s\n", name);
    exit(2);
}

/* The 6.2 law at loaded radius Rl (the manual's form). */
static double ref_fz62(const loaded *l, double Rl, double omega, double Fx, double Fy, double g)
{
    double R0 = K(l, "UNLOADED_RADIUS"), Fz0 = K(l, "FNOMIN"), V0 = K(l, "LONGVL");
    double dpi = (K(l, "INFLPRES") - K(l, "NOMPRES")) / K(l, "NOMPRES");
    double Rw = R0 * (K(l, "Q_RE0") + K(l, "Q_V1") * pow(omega * R0 / V0, 2));
    double Qfz1 = sqrt(pow(K(l, "VERTICAL_STIFFNESS") * R0 / Fz0, 2) - 4 * K(l, "Q_FZ2"));
    double Sfyg = (K(l, "Q_FYS1") + K(l, "Q_FYS2") * (Rl / Rw) + K(l, "Q_FYS3") * pow(Rl / Rw, 2)) * g;
    double rho_zfr = fmax(Rw - Rl, 0.0);
    double rtw = (1.075 - 0.5 * K(l, "ASPECT_RATIO")) * K(l, "WIDTH");
    double q1 = K(l, "Q_CAM1"), q2 = K(l, "Q_CAM2");
    double rho_zg = pow((q1 * Rl + q2 * Rl * Rl) * g, 2) * (rtw / 8) * fabs(tan(g)) /
                        pow((q1 * Rw + q2 * Rw * Rw) * g, 2) -
                    K(l, "Q_CAM3") * rho_zfr * fabs(g);
    double rho_z = rho_zfr + rho_zg;
    double fcorr = (1 + K(l, "Q_V2") * (R0 / V0) * fabs(omega) - pow(K(l, "Q_FCX") * Fx / Fz0, 2) -
                    pow(pow(rho_z / R0, K(l, "Q_FCY2")) * K(l, "Q_FCY") * (Fy - Sfyg) / Fz0, 2)) *
                   (1 + K(l, "PFZ1") * dpi);
    return fcorr * (Qfz1 * (rho_z / R0) + K(l, "Q_FZ2") * pow(rho_z / R0, 2)) * Fz0;
}

static tire_input rolling(double vcx, double kappa, double alpha, double gamma)
{
    tire_input in;
    memset(&in, 0, sizeof in);
    in.vcx = vcx;
    in.kappa = kappa;
    in.alpha = alpha;
    in.gamma = gamma;
    in.vsx = -kappa * vcx;
    in.vsy = tan(alpha) * vcx;
    in.omega = (vcx - in.vsx) / 0.305;
    in.mu_road = 1.0;
    in.time = INFINITY;
    in.side = TIRE_SIDE_LEFT;
    in.use_mode = TIRE_USE_MODE_FILE;
    return in;
}

static void test_closed_form(const loaded *l)
{
    double R0 = K(l, "UNLOADED_RADIUS");
    const double st[][5] = {
        /* Rl, omega, Fx, Fy, gamma */
        {0.300, 60.0, 1500.0, -2500.0, 0.05},
        {0.296, 10.0, -3000.0, 1800.0, -0.03},
        {0.305, 80.0, 0.0, 0.0, 0.08},
        {0.290, 0.0, 500.0, 4000.0, 0.01},
        {0.302, 30.0, -200.0, -600.0, -0.12},
    };
    for (int i = 0; i < 5; i++) {
        const double *s = st[i];
        double rho = R0 + mf52_radius_growth(&l->v, s[1]) - s[0];
        double fz = mf52_vertical_elastic(&l->v, rho, s[1], s[2], s[3], s[4]);
        double want = ref_fz62(l, s[0], s[1], s[2], s[3], s[4]);
        CHECK_NEAR(fz, want, 0.0, 1e-12);
        CHECK(want > 500.0);
        double back = mf52_vertical_deflection(&l->v, want, s[1], s[2], s[3], s[4]);
        CHECK_NEAR(back, rho, 1e-14, 1e-10);
        printf("Rl %.3f m, gamma %+.2f: Fz %.6f N (closed form %.6f N)\n", s[0], s[4], fz, want);
    }
    /* the camber terms matter: the same state at zero camber differs by more than 1 % */
    double rho = R0 + mf52_radius_growth(&l->v, 60.0) - 0.300;
    CHECK(fabs(mf52_vertical_elastic(&l->v, rho, 60.0, 1500.0, -2500.0, 0.05) /
               mf52_vertical_elastic(&l->v, rho, 60.0, 1500.0, -2500.0, 0.0) - 1.0) > 0.01);
}

static void test_interface(const loaded *l)
{
    double R0 = K(l, "UNLOADED_RADIUS");
    tire_input in = rolling(18.0, 0.02, 0.05, 0.04);
    in.vertical = TIRE_FZ_FROM_PENETRATION;
    in.rho = 0.018;
    tire_output o;
    CHECK(l->t.ops->eval_steady(l->t.model, &in, &o) == 0);
    CHECK_NEAR(o.rl, R0 - in.rho, 1e-15, 0.0);
    CHECK_NEAR(o.fz, ref_fz62(l, o.rl, in.omega, o.fx, o.fy, in.gamma), 0.0, 1e-9);
    printf("penetration %.3f m: Fz %.3f N, Fx %.3f N, Fy %.3f N, Rl %.6f m\n", in.rho, o.fz, o.fx,
           o.fy, o.rl);
    tire_input given = in;
    given.vertical = TIRE_FZ_GIVEN;
    given.fz = o.fz;
    tire_output g;
    CHECK(l->t.ops->eval_steady(l->t.model, &given, &g) == 0);
    CHECK_NEAR(g.rl, o.rl, 1e-10, 0.0);
    CHECK_NEAR(g.fy, o.fy, 0.0, 1e-12);
}

static int same_output(const tire_output *a, const tire_output *b)
{
    return a->fz == b->fz && a->rl == b->rl && a->re == b->re && a->fx == b->fx && a->fy == b->fy &&
           a->mz == b->mz;
}

static void test_reduction(const char *text62)
{
    /* 6.2 with its own terms zero vs 6.1 */
    char *z = malloc(strlen(text62) + 1);
    strcpy(z, text62);
    const char *zero[] = {"Q_FCY2", "Q_CAM1", "Q_CAM2", "Q_CAM3", "Q_FYS1", "Q_FYS2", "Q_FYS3"};
    for (int i = 0; i < 7; i++) z = set_key(z, zero[i], NULL, "0");
    z = set_key(z, "Q_RE0", NULL, "1");
    char *z61 = malloc(strlen(z) + 1);
    strcpy(z61, z);
    z61 = set_key(z61, "FITTYP", NULL, "61");
    loaded a, b;
    load("zero62.tir", z, &a);
    load("zero61.tir", z61, &b);
    CHECK(a.ok && b.ok && a.v.mf62 && !b.v.mf62);
    if (a.ok && b.ok) {
        int same = 1;
        for (int i = 0; i < 4; i++) {
            tire_input in = rolling(12.0 + 4 * i, 0.03 * i - 0.04, 0.02 * i - 0.03, 0.03 * (i - 1.5));
            in.vertical = i % 2 ? TIRE_FZ_GIVEN : TIRE_FZ_FROM_PENETRATION;
            in.fz = 3000.0 + 900.0 * i;
            in.rho = 0.01 + 0.004 * i;
            tire_output oa, ob;
            a.t.ops->eval_steady(a.t.model, &in, &oa);
            b.t.ops->eval_steady(b.t.model, &in, &ob);
            if (!same_output(&oa, &ob)) {
                same = 0;
                printf("state %d: 6.2 Fz %.17g Rl %.17g, 6.1 Fz %.17g Rl %.17g\n", i, oa.fz, oa.rl, ob.fz, ob.rl);
            }
        }
        CHECK(same);
    }
    unload(&a);
    unload(&b);

    /* 6.2 (zero terms, nominal pressure, Q_FZ2 = 0) vs MF 5.2 names in a FITTYP 6 file */
    z = set_key(z, "INFLPRES", NULL, "220000");
    z = set_key(z, "Q_FZ2", NULL, "0");
    char *z5 = malloc(strlen(z) + 1);
    strcpy(z5, z);
    z5 = set_key(z5, "FITTYP", NULL, "6");
    z5 = set_key(z5, "Q_V1", "QV1", "0.0005");
    z5 = set_key(z5, "Q_V2", "QV2", "0.04");
    z5 = set_key(z5, "Q_FZ2", "QFZ2", "0");
    z5 = set_key(z5, "Q_FCX", "QFCX1", "0.1");
    z5 = set_key(z5, "Q_FCY", "QFCY1", "0.3");
    load("zero62.tir", z, &a);
    load("mf52.tir", z5, &b);
    CHECK(a.ok && b.ok && a.v.mf62 && !b.p.mf6);
    if (a.ok && b.ok) {
        int same = 1;
        for (int i = 0; i < 6; i++) {
            double rho = 0.004 * i, om = 15.0 * i, fx = 700.0 * (i - 2), fy = -900.0 * (i - 3), g = 0.02 * (i - 2);
            double fa = mf52_vertical_elastic(&a.v, rho, om, fx, fy, g);
            double fb = mf52_vertical_elastic(&b.v, rho, om, fx, fy, g);
            double ra = mf52_vertical_deflection(&a.v, 1000.0 * i, om, fx, fy, g);
            double rb = mf52_vertical_deflection(&b.v, 1000.0 * i, om, fx, fy, g);
            double ea = mf52_effective_radius(&a.v, rho, om), eb = mf52_effective_radius(&b.v, rho, om);
            if (!(fa == fb && ra == rb && ea == eb)) {
                same = 0;
                printf("state %d: 6.2 %.17g %.17g %.17g, 5.2 %.17g %.17g %.17g\n", i, fa, ra, ea, fb, rb, eb);
            }
        }
        CHECK(same);
    }
    unload(&a);
    unload(&b);
    free(z);
    free(z61);
    free(z5);
}

int main(void)
{
    char *text = read_text(tir_rel);
    CHECK(text != NULL);
    if (!text) return check_finish("mf62_vertical");
    loaded l;
    load(tir_rel, text, &l);
    CHECK(l.ok && l.v.mf62 && l.p.fittyp == 62);
    if (l.ok) {
        test_closed_form(&l);
        test_interface(&l);
    }
    unload(&l);
    test_reduction(text);
    free(text);
    return check_finish("mf62_vertical");
}
