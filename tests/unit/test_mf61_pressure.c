/* MF-Tyre 6.1 files (FITTYP 61): pressure terms, 6.1 camber terms, reduction to MF 5.2, bad input.
 *
 * Independent sources used here:
 *  - a second implementation of the MF 6.1 steady-state equations written below in this test
 *    (Pacejka 2012 §4.3.2 with the TNO corrections of tire-models.md §3/§5: A54-A56, A58, A60,
 *    t*LFZO; one cos(alpha) on the residual moment, as tire/mf61_forces.c documents), written
 *    in MFeval's literal form (sin(PKY4 atan(..)), cos(atan(..)), no shared code with
 *    tire/mf61_forces.c), compared at 1e-9 relative;
 *  - closed forms at the nominal load: Kxk = PKX1 Fz0 (1 + PPX1 dpi + PPX2 dpi^2),
 *    mux = PDX1 (1 + PPX3 dpi + PPX4 dpi^2), Kya = PKY1 Fz0 (1 + PPY1 dpi)
 *    sin(2 atan(1/(PKY2 (1 + PPY2 dpi)))), and the loaded radius of the linear vertical law with
 *    the pressure-stiffened Cz: Rl = R0 - Fz/(Cz (1 + PFZ1 dpi));
 *  - the MF 5.2 code (tire/mf52_forces.c) on the same coefficients read as FITTYP 6: at zero
 *    camber and with dpi = 0, or with every pressure coefficient zero, the 6.1 file must give
 *    the 5.2 results (1e-14 relative; the run prints how many were bit-identical).
 * The file is tests/data/tires/mf61/synthetic_205_55R16_mf61.tir (synthetic, see its README). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tests/check.h"
#include "tests/unit/tir_text_util.h"
#include "tire/mf52_forces.h"
#include "tire/tire_model.h"

static const char *tir_rel = "tests/data/tires/mf61/synthetic_205_55R16_mf61.tir";

static char *set_key_free(char *text, const char *key, const char *value)
{
    char *t = tir_set_key(text, key, value);
    free(text);
    return t;
}

static int load_text(const char *name, const char *text, mf52_params *p, diag_list *d)
{
    teim_file *tf = teim_read_buffer(name, text, strlen(text), d);
    int rc = tf && d->errors == 0 ? mf52_load_teim(tf, p, d) : 1;
    teim_free(tf);
    return rc;
}

static int load_quiet(const char *name, const char *text, mf52_params *p)
{
    diag_list d;
    diag_init(&d, NULL);
    int rc = load_text(name, text, p, &d);
    if (rc != 0 || d.errors) diag_print_all(stderr, &d);
    int ok = rc == 0 && d.errors == 0;
    diag_free(&d);
    return ok;
}

static mf52_outputs eval(const mf52_params *p, double Fz, double kappa, double alpha, double gamma,
                         double pressure, int use_mode)
{
    mf52_inputs in;
    mf52_inputs_init(p, &in, Fz, kappa, alpha, gamma);
    in.pressure = pressure;
    in.override_use_mode = 1;
    in.use_mode = use_mode;
    mf52_outputs o;
    mf52_steady(p, &in, &o);
    return o;
}

/* ---------------------------------------------------------------------------------------------
 * The independent MF 6.1 implementation.  Coefficients by name from the loaded file. */
static const mf52_params *ref_p;
static double C(const char *name)
{
    int i = mf52_param_find(name);
    if (i < 0) {
        fprintf(stderr, "no parameter %s\n", name);
        exit(2);
    }
    return ref_p->v[i];
}

static double mf(double B, double Cc, double D, double E, double x)
{
    return D * sin(Cc * atan(B * x - E * (B * x - atan(B * x))));
}
static double mfc(double B, double Cc, double E, double x)
{
    return cos(Cc * atan(B * x - E * (B * x - atan(B * x))));
}
static double sgnp(double x) { return x < 0 ? -1.0 : 1.0; }
static double le1(double x) { return x > 1 ? 1 : x; }

typedef struct ref61 {
    double Fx, Fy, Mz, Mx, My, Kxk, Kya, mux;
} ref61;

/* Fy0 (4.E19-4.E30) at inclination g; also gives muy, By, Cy, SHy, SVy, Kya. */
static double ref_fy0(double Fz, double dfz, double dpi, double alpha, double g, double *muy,
                      double *By, double *Cy, double *SHy, double *SVy, double *Kya)
{
    double Fz0p = C("FNOMIN") * C("LFZO");
    *Kya = C("PKY1") * Fz0p * (1 + C("PPY1") * dpi) * (1 - C("PKY3") * fabs(g)) *
           sin(C("PKY4") * atan((Fz / Fz0p) / ((C("PKY2") + C("PKY5") * g * g) * (1 + C("PPY2") * dpi)))) *
           C("LKY");
    double SVyg = Fz * (C("PVY3") + C("PVY4") * dfz) * g * C("LKYC") * C("LMUY");
    double Kyg0 = Fz * (C("PKY6") + C("PKY7") * dfz) * (1 + C("PPY5") * dpi) * C("LKYC");
    *SHy = (C("PHY1") + C("PHY2") * dfz) * C("LHY") + (Kyg0 * g - SVyg) / *Kya;
    *SVy = Fz * (C("PVY1") + C("PVY2") * dfz) * C("LVY") * C("LMUY") + SVyg;
    double ay = alpha + *SHy;
    *Cy = C("PCY1") * C("LCY");
    *muy = (C("PDY1") + C("PDY2") * dfz) * (1 + C("PPY3") * dpi + C("PPY4") * dpi * dpi) *
           (1 - C("PDY3") * g * g) * C("LMUY");
    double Dy = *muy * Fz;
    double Ey = le1((C("PEY1") + C("PEY2") * dfz) *
                    (1 + C("PEY5") * g * g - (C("PEY3") + C("PEY4") * g) * sgnp(ay)) * C("LEY"));
    *By = *Kya / (*Cy * Dy);
    return mf(*By, *Cy, Dy, Ey, ay) + *SVy;
}

static ref61 ref_mf61(const mf52_params *p, double Fz, double kappa, double alpha, double g,
                      double pressure, double Vcx)
{
    ref_p = p;
    ref61 r;
    double Fz0 = C("FNOMIN"), Fz0p = Fz0 * C("LFZO"), R0 = C("UNLOADED_RADIUS");
    double dfz = (Fz - Fz0p) / Fz0p, dpi = (pressure - C("NOMPRES")) / C("NOMPRES");
    /* Fx0 */
    double SHx = (C("PHX1") + C("PHX2") * dfz) * C("LHX");
    double kx = kappa + SHx;
    double Cx = C("PCX1") * C("LCX");
    r.mux = (C("PDX1") + C("PDX2") * dfz) * (1 + C("PPX3") * dpi + C("PPX4") * dpi * dpi) *
            (1 - C("PDX3") * g * g) * C("LMUX");
    double Dx = r.mux * Fz;
    double Ex = le1((C("PEX1") + C("PEX2") * dfz + C("PEX3") * dfz * dfz) * (1 - C("PEX4") * sgnp(kx)) *
                    C("LEX"));
    r.Kxk = Fz * (C("PKX1") + C("PKX2") * dfz) * exp(C("PKX3") * dfz) *
            (1 + C("PPX1") * dpi + C("PPX2") * dpi * dpi) * C("LKX");
    double Bx = r.Kxk / (Cx * Dx);
    double SVx = Fz * (C("PVX1") + C("PVX2") * dfz) * C("LVX") * C("LMUX");
    double Fx0 = mf(Bx, Cx, Dx, Ex, kx) + SVx;
    /* Fy0 at g and at 0 */
    double muy, By, Cy, SHy, SVy, Kya, muy0, By0, Cy0, SHy0, SVy0, Kya0;
    double Fy0 = ref_fy0(Fz, dfz, dpi, alpha, g, &muy, &By, &Cy, &SHy, &SVy, &Kya);
    double Fy0flat = ref_fy0(Fz, dfz, dpi, alpha, 0.0, &muy0, &By0, &Cy0, &SHy0, &SVy0, &Kya0);
    r.Kya = Kya;
    /* Mz coefficients */
    double SHt = C("QHZ1") + C("QHZ2") * dfz + (C("QHZ3") + C("QHZ4") * dfz) * g;
    double SHf = SHy + SVy / Kya;
    double ar = alpha + SHf, at = alpha + SHt;
    double Bt = (C("QBZ1") + C("QBZ2") * dfz + C("QBZ3") * dfz * dfz) *
                (1 + C("QBZ4") * g + C("QBZ5") * fabs(g)) * C("LKY") / C("LMUY");
    double Ct = C("QCZ1");
    double Dt = (C("QDZ1") + C("QDZ2") * dfz) * (1 - C("PPZ1") * dpi) *
                (1 + C("QDZ3") * g + C("QDZ4") * g * g) * Fz * (R0 / Fz0p) * C("LTR");
    double Et = le1((C("QEZ1") + C("QEZ2") * dfz + C("QEZ3") * dfz * dfz) *
                    (1 + (C("QEZ4") + C("QEZ5") * g) * (2 / 3.14159265358979323846) * atan(Bt * Ct * at)));
    double Br = C("QBZ9") * C("LKY") / C("LMUY") + C("QBZ10") * By * Cy;
    double Dr = Fz * R0 * ((C("QDZ6") + C("QDZ7") * dfz) * C("LRES") +
                           ((C("QDZ8") + C("QDZ9") * dfz) * (1 + C("PPZ2") * dpi) +
                            (C("QDZ10") + C("QDZ11") * dfz) * fabs(g)) * g * C("LKZC")) *
                C("LMUY") * cos(alpha);
    /* combined slip */
    double Bxa = (C("RBX1") + C("RBX3") * g * g) * cos(atan(C("RBX2") * kappa)) * C("LXAL");
    double Cxa = C("RCX1"), Exa = le1(C("REX1") + C("REX2") * dfz), SHxa = C("RHX1");
    double Gxa = mfc(Bxa, Cxa, Exa, alpha + SHxa) / mfc(Bxa, Cxa, Exa, SHxa);
    r.Fx = Gxa * Fx0;
    double DVyk = muy * Fz * (C("RVY1") + C("RVY2") * dfz + C("RVY3") * g) * cos(atan(C("RVY4") * alpha));
    double SVyk = DVyk * sin(C("RVY5") * atan(C("RVY6") * kappa)) * C("LVYKA");
    double SHyk = C("RHY1") + C("RHY2") * dfz, Eyk = le1(C("REY1") + C("REY2") * dfz), Cyk = C("RCY1");
    double Byk = (C("RBY1") + C("RBY4") * g * g) * cos(atan(C("RBY2") * (alpha - C("RBY3")))) * C("LYKA");
    double Gyk = mfc(Byk, Cyk, Eyk, kappa + SHyk) / mfc(Byk, Cyk, Eyk, SHyk);
    r.Fy = Gyk * Fy0 + SVyk;
    double q = Kya != 0 ? r.Kxk / Kya : 0;
    double ar_eq = atan(sqrt(tan(ar) * tan(ar) + q * q * kappa * kappa)) * sgnp(ar);
    double at_eq = atan(sqrt(tan(at) * tan(at) + q * q * kappa * kappa)) * sgnp(at);
    double s = R0 * (C("SSZ1") + C("SSZ2") * (r.Fy / Fz0) + (C("SSZ3") + C("SSZ4") * dfz) * g) * C("LS");
    double Mzr = Dr * cos(atan(Br * ar_eq));
    double t = Dt * mfc(Bt, Ct, Et, at_eq) * cos(alpha) * C("LFZO");
    r.Mz = -t * (Gyk * Fy0flat) + Mzr + s * r.Fx;
    /* Mx (QSX4-14 zero in the file) and My (A48) */
    r.Mx = R0 * Fz * (C("QSX1") * C("LVMX") - C("QSX2") * g * (1 + C("PPMX1") * dpi) +
                      C("QSX3") * r.Fy / Fz0) * C("LMX");
    double V0 = C("LONGVL");
    r.My = -R0 * Fz0 * C("LMY") *
           (C("QSY1") + C("QSY2") * r.Fx / Fz0 + C("QSY3") * fabs(Vcx / V0) + C("QSY4") * pow(Vcx / V0, 4) +
            (C("QSY5") + C("QSY6") * Fz / Fz0) * g * g) *
           pow(Fz / Fz0, C("QSY7")) * pow(pressure / C("NOMPRES"), C("QSY8"));
    return r;
}

/* ------------------------------------------------------------------------------------------- */

static const double pts[][4] = {
    {4500, 0.0, 0.0, 0.0},       {4500, 0.05, 0.0, 0.0},     {3000, -0.12, 0.04, 0.03},
    {6500, 0.08, -0.09, -0.05},  {4500, 0.0, 0.06, 0.1},     {2000, 0.25, 0.2, 0.0},
    {5200, -0.03, -0.02, 0.2},   {8000, 0.01, 0.12, -0.02}};
static const int npts = (int)(sizeof pts / sizeof pts[0]);

static void test_against_reference(const mf52_params *p)
{
    CHECK(p->mf6 == 1 && p->fittyp == 61 && p->format == MF52_FORMAT_USER_MF6);
    CHECK_NEAR(p->dpi, (260000.0 - 220000.0) / 220000.0, 0, 1e-15);
    double pressures[] = {0.0 /* file: 2.6 bar */, 220000.0, 180000.0, 340000.0};
    double worst = 0;
    for (int ip = 0; ip < 4; ip++) {
        double pr = pressures[ip] > 0 ? pressures[ip] : 260000.0;
        for (int i = 0; i < npts; i++) {
            double Fz = pts[i][0], k = pts[i][1], a = pts[i][2], g = pts[i][3];
            mf52_outputs o = eval(p, Fz, k, a, g, pressures[ip], 4);
            ref61 r = ref_mf61(p, Fz, k, a, g, pr, p->v[MF52_LONGVL]);
            double fs = 1e-9 * Fz, ms = 1e-9 * Fz * 0.316;
            CHECK_NEAR(o.Fx, r.Fx, fs * 1e-3, 1e-9);
            CHECK_NEAR(o.Fy, r.Fy, fs * 1e-3, 1e-9);
            CHECK_NEAR(o.Mz, r.Mz, ms * 1e-3, 1e-9);
            CHECK_NEAR(o.Mx, r.Mx, ms * 1e-3, 1e-9);
            CHECK_NEAR(o.My, r.My, ms * 1e-3, 1e-9);
            double e[] = {fabs(o.Fx - r.Fx) / (fabs(r.Fx) + 1e-3), fabs(o.Fy - r.Fy) / (fabs(r.Fy) + 1e-3),
                          fabs(o.Mz - r.Mz) / (fabs(r.Mz) + 1e-3)};
            for (int j = 0; j < 3; j++)
                if (e[j] > worst) worst = e[j];
            if (ip == 0 && i >= 2 && i <= 4)
                printf("p 2.6 bar Fz %6.0f k %6.3f a %6.3f g %6.3f: Fx %10.3f (ref %10.3f) Fy %10.3f "
                       "(ref %10.3f) Mz %8.4f (ref %8.4f)\n",
                       Fz, k, a, g, o.Fx, r.Fx, o.Fy, r.Fy, o.Mz, r.Mz);
        }
    }
    printf("MF 6.1 vs the test's own 6.1 equations: worst relative difference %.3g (Fx, Fy, Mz; "
           "%d points x 4 pressures)\n", worst, npts);

    /* the pressure terms act: 2.6 bar against 2.2 bar changes Fx, Fy, Mz by percents */
    mf52_outputs hi = eval(p, 4500, 0.05, 0.06, 0.0, 0.0, 4), nom = eval(p, 4500, 0.05, 0.06, 0.0, 220000.0, 4);
    printf("pressure effect at Fz 4500, kappa 0.05, alpha 0.06: Fx %.2f -> %.2f, Fy %.2f -> %.2f, "
           "Mz %.3f -> %.3f (2.2 -> 2.6 bar)\n", nom.Fx, hi.Fx, nom.Fy, hi.Fy, nom.Mz, hi.Mz);
    CHECK(fabs(hi.Fx - nom.Fx) > 0.01 * fabs(nom.Fx));
    CHECK(fabs(hi.Fy - nom.Fy) > 0.01 * fabs(nom.Fy));
    CHECK(fabs(hi.Mz - nom.Mz) > 0.01 * fabs(nom.Mz));

    /* closed forms at the nominal load, zero camber */
    double dpi = p->dpi, Fz0 = p->v[MF52_FNOMIN];
    ref_p = p;
    mf52_outputs o = eval(p, Fz0, 0.0, 0.0, 0.0, 0.0, 4);
    CHECK_NEAR(o.Kxk, C("PKX1") * Fz0 * (1 + C("PPX1") * dpi + C("PPX2") * dpi * dpi), 0, 1e-14);
    CHECK_NEAR(o.mux, C("PDX1") * (1 + C("PPX3") * dpi + C("PPX4") * dpi * dpi), 0, 1e-14);
    CHECK_NEAR(o.Kya, C("PKY1") * Fz0 * (1 + C("PPY1") * dpi) *
                          sin(2 * atan(1 / (C("PKY2") * (1 + C("PPY2") * dpi)))), 0, 1e-14);
    CHECK_NEAR(o.Kyg, C("PKY6") * Fz0 * (1 + C("PPY5") * dpi), 0, 1e-14);

    /* pressure outside [INFLATION_PRESSURE_RANGE] is limited to PRESMAX/PRESMIN */
    mf52_outputs over = eval(p, 4500, 0.05, 0.06, 0.02, 900000.0, 4);
    mf52_outputs at_max = eval(p, 4500, 0.05, 0.06, 0.02, 350000.0, 4);
    CHECK(over.Fx == at_max.Fx && over.Fy == at_max.Fy && over.Mz == at_max.Mz);
}

/* The 6.1 file must give MF 5.2's numbers where the two models coincide. */
static int compare_52(const mf52_params *p61, const mf52_params *p52, double pressure, int with_my,
                      const char *what)
{
    static const double ks[] = {-0.3, -0.1, 0.0, 0.03, 0.2}, as[] = {-0.2, -0.05, 0.0, 0.02, 0.15},
                        fzs[] = {900, 3000, 4500, 7000};
    int n = 0, identical = 0;
    double worst = 0;
    for (int mode = 3; mode <= 4; mode++)
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 5; j++)
                for (int l = 0; l < 5; l++) {
                    mf52_outputs a = eval(p61, fzs[i], ks[j], as[l], 0.0, pressure, mode);
                    mf52_outputs b = eval(p52, fzs[i], ks[j], as[l], 0.0, 0.0, mode);
                    double ga[] = {a.Fx, a.Fy, a.Mz, a.Mx, a.My}, gb[] = {b.Fx, b.Fy, b.Mz, b.Mx, b.My};
                    for (int c = 0; c < (with_my ? 5 : 4); c++) {
                        CHECK_NEAR(ga[c], gb[c], 1e-300, 1e-14);
                        double e = fabs(ga[c] - gb[c]) / (fabs(gb[c]) > 1e-300 ? fabs(gb[c]) : 1.0);
                        if (e > worst) worst = e;
                        identical += ga[c] == gb[c];
                        n++;
                    }
                }
    printf("%s: %d of %d values bit-identical to MF 5.2, worst relative difference %.3g\n", what,
           identical, n, worst);
    return identical;
}

static void test_reduces_to_mf52(const char *text)
{
    mf52_params p61, p52, z61;
    char *t52 = tir_set_key(text, "FITTYP", "6");
    CHECK(t52 && load_quiet("as_mf52.tir", t52, &p52));
    CHECK(p52.mf6 == 0 && p52.format == MF52_FORMAT_USER_MF5);
    CHECK(load_quiet("mf61.tir", text, &p61));
    /* (1) the file as written, run at its nominal pressure: dpi = 0 (My has QSY7 = 0.85, the 6.1
     * load law, so only Fx, Fy, Mz, Mx are MF 5.2's) */
    compare_52(&p61, &p52, 220000.0, 0, "MF 6.1 at p = NOMPRES (Fx Fy Mz Mx)");
    /* (2) every pressure coefficient zero, QSY7 = 1: the file's own INFLPRES 2.6 bar then changes
     * nothing and My too is MF 5.2's */
    static const char *zero[] = {"PPX1", "PPX2", "PPX3", "PPX4", "PPY1", "PPY2", "PPY3", "PPY4",
                                 "PPY5", "PPZ1", "PPZ2", "PPMX1", "PFZ1", "QSY8"};
    char *tz = malloc(strlen(text) + 1);
    strcpy(tz, text);
    for (size_t i = 0; i < sizeof zero / sizeof zero[0] && tz; i++) tz = set_key_free(tz, zero[i], "0");
    if (tz) tz = set_key_free(tz, "QSY7", "1");
    char *tz52 = tz ? tir_set_key(tz, "FITTYP", "6") : NULL;
    CHECK(tz && load_quiet("mf61_zero.tir", tz, &z61));
    CHECK(tz52 && load_quiet("mf52_zero.tir", tz52, &p52));
    CHECK(z61.dpi > 0.18);
    compare_52(&z61, &p52, 0.0, 1, "MF 6.1, pressure terms 0, p = INFLPRES (Fx Fy Mz Mx My)");

    /* the interface: the vertical model of both is the same when PFZ1 = 0, and the forces the
     * adapter returns are mf52_steady's */
    diag_list d;
    diag_init(&d, NULL);
    teim_file *f61 = teim_read_buffer("mf61_zero.tir", tz, strlen(tz), &d);
    teim_file *f52 = teim_read_buffer("mf52_zero.tir", tz52, strlen(tz52), &d);
    tire_instance i61, i52;
    CHECK(f61 && f52 && tire_instance_load(f61, &d, &i61) == 0 && tire_instance_load(f52, &d, &i52) == 0);
    if (d.errors) diag_print_all(stderr, &d);
    tire_input in;
    memset(&in, 0, sizeof in);
    in.vertical = TIRE_FZ_GIVEN;
    in.fz = 5000;
    in.kappa = 0.04;
    in.alpha = -0.05;
    in.vcx = 16.7;
    in.omega = 16.7 / 0.31;
    in.mu_road = 1;
    in.time = INFINITY;
    in.side = TIRE_SIDE_LEFT;
    in.use_mode = TIRE_USE_MODE_FILE;
    tire_output a, b;
    CHECK(i61.ops->eval_steady(i61.model, &in, &a) == 0 && i52.ops->eval_steady(i52.model, &in, &b) == 0);
    CHECK_NEAR(a.fx, b.fx, 0, 1e-14);
    CHECK_NEAR(a.fy, b.fy, 0, 1e-14);
    CHECK_NEAR(a.mz, b.mz, 0, 1e-14);
    CHECK_NEAR(a.rl, b.rl, 0, 1e-14);
    CHECK_NEAR(a.re, b.re, 0, 1e-14);
    tire_instance_free(&i61);
    tire_instance_free(&i52);
    teim_free(f61);
    teim_free(f52);
    diag_free(&d);
    free(t52);
    free(tz);
    free(tz52);
}

/* Through the tire interface with the pressure terms on: the adapter's forces are mf52_steady's,
 * and the loaded radius is that of the linear law with Cz (1 + PFZ1 dpi). */
static void test_interface(const mf52_params *p)
{
    diag_list d;
    diag_init(&d, NULL);
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", tir_source_dir(), tir_rel);
    tire_instance t;
    CHECK(tire_instance_load_file(path, &d, &t) == 0);
    if (d.errors) diag_print_all(stderr, &d);
    tire_input in;
    memset(&in, 0, sizeof in);
    in.vertical = TIRE_FZ_GIVEN;
    in.fz = 5500;
    in.kappa = -0.06;
    in.alpha = 0.07;
    in.gamma = 0.03;
    in.vcx = 16.7;
    in.mu_road = 1;
    in.time = INFINITY;
    in.side = TIRE_SIDE_LEFT;
    in.use_mode = TIRE_USE_MODE_FILE;
    tire_output out;
    CHECK(t.ops->eval_steady(t.model, &in, &out) == 0);
    mf52_inputs x;
    mf52_inputs_init(p, &x, 5500, -0.06, 0.07, 0.03);
    x.Vcx = 16.7;
    x.mount = MF52_MOUNT_LEFT;
    mf52_outputs o;
    mf52_steady(p, &x, &o);
    CHECK(out.fx == o.Fx && out.fy == o.Fy && out.mz == o.Mz && out.mx == o.Mx);
    double cz = p->v[MF52_VERTICAL_STIFFNESS] * (1 + p->v[MF52_PFZ1] * p->dpi);
    double rl = p->v[MF52_UNLOADED_RADIUS] - 5500.0 / cz;
    printf("loaded radius at 5500 N, 2.6 bar: %.9f m (closed form %.9f, at NOMPRES %.9f)\n", out.rl, rl,
           p->v[MF52_UNLOADED_RADIUS] - 5500.0 / p->v[MF52_VERTICAL_STIFFNESS]);
    CHECK_NEAR(out.rl, rl, 0, 1e-13);
    tire_instance_free(&t);
    diag_free(&d);
}

/* Bad input: a non-zero return and an error naming the file (and a line) and the key. */
static void bad_case(const char *label, char *text, const char *want1, const char *want2)
{
    mf52_params p;
    diag_list d;
    diag_init(&d, NULL);
    int rc = text ? load_text(label, text, &p, &d) : 1;
    int found = 0;
    for (int i = 0; i < d.count; i++) {
        const diag *g = &d.items[i];
        if (g->severity == DIAG_ERROR && g->loc.file && strcmp(g->loc.file, label) == 0 &&
            g->loc.line > 0 && strstr(g->text, want1) && (!want2 || strstr(g->text, want2)))
            found = 1;
    }
    if (!found || rc == 0) {
        fprintf(stderr, "bad case %s: rc %d, messages:\n", label, rc);
        diag_print_all(stderr, &d);
    } else {
        diag_print(stdout, &d.items[0]);
    }
    CHECK(rc != 0);
    CHECK(found);
    diag_free(&d);
    free(text);
}

static void test_bad_input(const char *text)
{
    bad_case("inflpres_zero.tir", tir_set_key(text, "INFLPRES", "0"), "INFLPRES", "positive");
    bad_case("inflpres_negative.tir", tir_set_key(text, "INFLPRES", "-2.6e5"), "INFLPRES", "-2.6e5");
    bad_case("nompres_zero.tir", tir_set_key(text, "NOMPRES", "0"), "NOMPRES", "positive");
    bad_case("no_nompres.tir", tir_set_key(text, "NOMPRES", NULL), "INFLPRES", "NOMPRES");
    bad_case("fittyp63.tir", tir_set_key(text, "FITTYP", "63"), "FITTYP", "63");
    bad_case("fittyp_word.tir", tir_set_key(text, "FITTYP", "'MF61'"), "FITTYP", "integer");
    bad_case("mf61_as_pac2002.tir", tir_set_key(text, "PROPERTY_FILE_FORMAT", "'PAC2002'"), "FITTYP",
             "61");
    bad_case("inflpres_word.tir", tir_set_key(text, "INFLPRES", "high"), "INFLPRES", "high");
    /* PFZ1 that makes the stiffness at INFLPRES non-positive: an error of the vertical model */
    {
        char *t = tir_set_key(text, "PFZ1", "-6");
        diag_list d;
        diag_init(&d, NULL);
        teim_file *f = teim_read_buffer("pfz1.tir", t, strlen(t), &d);
        tire_instance inst;
        CHECK(f && tire_instance_load(f, &d, &inst) != 0);
        int found = 0;
        for (int i = 0; i < d.count; i++)
            if (d.items[i].severity == DIAG_ERROR && strstr(d.items[i].text, "PFZ1") &&
                d.items[i].loc.file && strcmp(d.items[i].loc.file, "pfz1.tir") == 0 &&
                d.items[i].loc.line > 0)
                found = 1;
        CHECK(found);
        if (found) diag_print(stdout, &d.items[d.count - 1]);
        teim_free(f);
        diag_free(&d);
        free(t);
    }
    /* FITTYP 62: the same force equations, no warning (6.2's vertical model is read:
       tests/unit/test_mf62_vertical.c) */
    {
        char *t = tir_set_key(text, "FITTYP", "62");
        mf52_params p62, p61;
        diag_list d;
        diag_init(&d, NULL);
        CHECK(t && load_text("mf62.tir", t, &p62, &d) == 0);
        CHECK(d.errors == 0 && d.warnings == 0);
        CHECK(load_quiet("mf61.tir", text, &p61));
        CHECK(p62.mf6 && p62.fittyp == 62);
        mf52_outputs a = eval(&p62, 3000, -0.12, 0.04, 0.03, 0.0, 4), b = eval(&p61, 3000, -0.12, 0.04, 0.03, 0.0, 4);
        CHECK(a.Fx == b.Fx && a.Fy == b.Fy && a.Mz == b.Mz);
        diag_free(&d);
        free(t);
    }
    /* warnings, not errors: no pressures at all (nominal), MF-Tyre's hundreds digit of USE_MODE */
    {
        char *t = set_key_free(set_key_free(tir_set_key(text, "INFLPRES", NULL), "NOMPRES", NULL), "USE_MODE", "114");
        mf52_params p;
        diag_list d;
        diag_init(&d, NULL);
        CHECK(t && load_text("nopress.tir", t, &p, &d) == 0);
        CHECK(d.errors == 0 && d.warnings == 2);
        CHECK(p.dpi == 0.0 && p.use_mode == 14);
        diag_free(&d);
        free(t);
    }
}

int main(void)
{
    char *text = tir_read_text(tir_rel);
    CHECK(text != NULL);
    if (!text) return check_finish("mf61_pressure");
    mf52_params p;
    CHECK(load_quiet(tir_rel, text, &p));
    test_against_reference(&p);
    test_reduces_to_mf52(text);
    test_interface(&p);
    test_bad_input(text);
    free(text);
    return check_finish("mf61_pressure");
}
