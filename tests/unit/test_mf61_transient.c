/* unit.mf61_transient: the stretched-string modes (USE_MODE 11-15) on an MF-Tyre 6.1 file, whose
 * relaxation lengths come from the slip and carcass stiffnesses (tire/mf52_transient.h), on
 * tests/data/tires/mf61/synthetic_205_55R16_mf61_transient.tir (synthetic, see its README;
 * USE_MODE 14, INFLPRES 2.6 bar against NOMPRES 2.2 bar).  References computed here:
 *  - the MF 6.1 lengths written out independently (2010 paper eq. 17-19, MFeval calculateRelax
 *    form: sin(PKY4 atan(..)), not the model's 2u/(1+u^2)):
 *      sigma_kappa = |Kxk/Cx|, Kxk = Fz (PKX1 + PKX2 dfz) exp(PKX3 dfz)(1 + PPX1 dpi + PPX2 dpi^2),
 *      Cx = LONGITUDINAL_STIFFNESS (1 + PCFX1 dfz + PCFX2 dfz^2)(1 + PCFX3 dpi),
 *      sigma_alpha = |Kya/Cy|, Kya = PKY1 Fz0 (1 + PPY1 dpi)(1 - PKY3 |g|)
 *                    sin(PKY4 atan((Fz/Fz0)/((PKY2 + PKY5 g^2)(1 + PPY2 dpi)))),
 *      Cy = LATERAL_STIFFNESS (1 + PCFY1 dfz + PCFY2 dfz^2)(1 + PCFY3 dpi),
 *    at three loads, two inclinations, 1e-12 relative;
 *  - the state derivatives of the interface equal -Vsx - |Vx| u/sigma_kappa, Vsy - |Vx| v/sigma_alpha;
 *  - a 1 deg slip-angle step at 20 m/s integrated (RK4) over sigma_alpha of travel: the string
 *    deflection is the closed form (1 - 1/e) sigma_alpha tan(alpha) of the first-order lag, and
 *    Fy has made 1 - 1/e of its way from the undeflected tire's Fy to the steady Fy (5 %);
 *  - bad input: USE_MODE 14 without LATERAL_STIFFNESS is an error naming the file and the key;
 *    USE_MODE 11 (Fx only) does not need it;
 *  - the pressure as an input (tire_input.pressure) gives bit for bit what the file written at
 *    that INFLPRES gives (second method: the load-time path). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parser/diag.h"
#include "parser/teimorbit.h"
#include "tests/check.h"
#include "tests/unit/tir_text_util.h"
#include "tire/mf52_params.h"
#include "tire/mf52_transient.h"
#include "tire/tire_model.h"

static const char *tir_rel = "tests/data/tires/mf61/synthetic_205_55R16_mf61_transient.tir";
static const double deg = 3.14159265358979323846 / 180.0;
/* the file's [OPERATING_CONDITIONS] */
static const double inflpres = 260000.0, nompres = 220000.0;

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

static void ref_lengths(double Fz, double g, double *sk, double *sa)
{
    double Fz0 = C("FNOMIN") * C("LFZO"), dfz = (Fz - Fz0) / Fz0;
    double dpi = (inflpres - nompres) / nompres;
    double Kxk = Fz * (C("PKX1") + C("PKX2") * dfz) * exp(C("PKX3") * dfz) *
                 (1 + C("PPX1") * dpi + C("PPX2") * dpi * dpi) * C("LKX");
    double Cx = C("LONGITUDINAL_STIFFNESS") * (1 + C("PCFX1") * dfz + C("PCFX2") * dfz * dfz) *
                (1 + C("PCFX3") * dpi);
    double Kya = C("PKY1") * Fz0 * (1 + C("PPY1") * dpi) * (1 - C("PKY3") * fabs(g)) *
                 sin(C("PKY4") * atan((Fz / Fz0) / ((C("PKY2") + C("PKY5") * g * g) *
                                                    (1 + C("PPY2") * dpi)))) * C("LKY");
    double Cy = C("LATERAL_STIFFNESS") * (1 + C("PCFY1") * dfz + C("PCFY2") * dfz * dfz) *
                (1 + C("PCFY3") * dpi);
    *sk = fabs(Kxk / Cx);
    *sa = fabs(Kya / Cy);
}

static tire_input rig_input(double fz, double vcx, double vsx, double vsy)
{
    tire_input in;
    memset(&in, 0, sizeof in);
    in.vertical = TIRE_FZ_GIVEN;
    in.fz = fz;
    in.vcx = vcx;
    in.vsx = vsx;
    in.vsy = vsy;
    in.kappa = -vsx / fabs(vcx);
    in.alpha = atan2(vsy, fabs(vcx));
    in.omega = (vcx - vsx) / 0.305;
    in.mu_road = 1.0;
    in.time = INFINITY;
    in.side = TIRE_SIDE_LEFT;
    in.use_mode = TIRE_USE_MODE_FILE;
    return in;
}

static void rk4(const tire_instance *t, const tire_input *in, double s[2], double h)
{
    tire_output o;
    double k[4][2], y[2];
    for (int stage = 0; stage < 4; stage++) {
        double a = stage == 0 ? 0.0 : stage == 3 ? 1.0 : 0.5;
        for (int j = 0; j < 2; j++) y[j] = s[j] + (stage ? a * h * k[stage - 1][j] : 0.0);
        t->ops->eval_transient(t->model, in, y, &o, k[stage]);
    }
    for (int j = 0; j < 2; j++) s[j] += h / 6.0 * (k[0][j] + 2 * k[1][j] + 2 * k[2][j] + k[3][j]);
}

static void test_lengths(const mf52_params *p)
{
    ref_p = p;
    CHECK(p->mf6 && p->use_mode == 14);
    CHECK_NEAR(p->dpi, (inflpres - nompres) / nompres, 0.0, 1e-15);
    const double loads[] = {2500.0, 4500.0, 7000.0}, cambers[] = {0.0, -0.05};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 2; j++) {
            double st[2] = {0.0, 0.0}, sd[2], sk, sa;
            mf52_string_slip sl;
            mf52_string_rates(p, 14, loads[i], cambers[j], 20.0, 0.0, 0.0, 0.0, 0.0, st, sd, &sl);
            ref_lengths(loads[i], cambers[j], &sk, &sa);
            CHECK_NEAR(sl.sigma_kappa, sk, 0.0, 1e-12);
            CHECK_NEAR(sl.sigma_alpha, sa, 0.0, 1e-12);
            if (i == 1 && j == 0)
                printf("at FNOMIN, INFLPRES: sigma_kappa %.6f m, sigma_alpha %.6f m\n", sk, sa);
        }
    /* the pressure moves the lengths: the same file at NOMPRES gives others */
    mf52_params q = *p;
    q.dpi = 0.0;
    double st[2] = {0.0, 0.0}, sd[2];
    mf52_string_slip a, b;
    mf52_string_rates(p, 14, 4500.0, 0.0, 20.0, 0.0, 0.0, 0.0, 0.0, st, sd, &a);
    mf52_string_rates(&q, 14, 4500.0, 0.0, 20.0, 0.0, 0.0, 0.0, 0.0, st, sd, &b);
    CHECK(fabs(a.sigma_alpha / b.sigma_alpha - 1.0) > 0.05 && fabs(a.sigma_kappa / b.sigma_kappa - 1.0) > 0.05);
}

static void test_step(const mf52_params *p, const tire_instance *t)
{
    ref_p = p;
    const double fz = 4500.0, V = 20.0;
    double sk, sa;
    ref_lengths(fz, 0.0, &sk, &sa);
    CHECK(t->ops->nstates(t->model) == 2);
    /* the rates at an arbitrary state */
    tire_input in = rig_input(fz, V, -0.4, 0.3);
    double s[2] = {0.004, -0.002}, sd[2];
    tire_output o;
    CHECK(t->ops->eval_transient(t->model, &in, s, &o, sd) == 0);
    CHECK_NEAR(sd[0], 0.4 - V * s[0] / sk, 0.0, 1e-12);
    CHECK_NEAR(sd[1], 0.3 - V * s[1] / sa, 0.0, 1e-12);

    /* 1 deg step, free rolling, integrated over sigma_alpha of travel */
    double a = 1.0 * deg;
    in = rig_input(fz, V, 0.0, V * tan(a));
    tire_output steady, start;
    CHECK(t->ops->eval_steady(t->model, &in, &steady) == 0);
    double st[2] = {0.0, 0.0};
    CHECK(t->ops->eval_transient(t->model, &in, st, &start, sd) == 0);
    int n = 400;
    double h = sa / V / n;
    for (int i = 0; i < n; i++) rk4(t, &in, st, h);
    t->ops->eval_transient(t->model, &in, st, &o, sd);
    double e1 = 1.0 - exp(-1.0);
    CHECK_NEAR(st[1], e1 * sa * tan(a), 0.0, 1e-9);
    CHECK_NEAR(st[0], 0.0, 1e-15, 0.0);
    double made = (o.fy - start.fy) / (steady.fy - start.fy);
    CHECK_NEAR(made, e1, 0.0, 0.05);
    CHECK(steady.fy < 0.0); /* ISO: alpha > 0 gives Fy < 0 */
    printf("step: Fy %.3f N from %.3f N to steady %.3f N after sigma_alpha = %.4f m: %.4f "
           "(1 - 1/e = %.4f); Fy/Fy_steady %.4f\n", o.fy, start.fy, steady.fy, sa, made, e1,
           o.fy / steady.fy);
    for (int i = 0; i < 12 * n; i++) rk4(t, &in, st, h); /* 13 sigma of travel: steady */
    t->ops->eval_transient(t->model, &in, st, &o, sd);
    CHECK_NEAR(o.fy, steady.fy, 0.0, 1e-5);
}

static int load_count_errors(const char *name, const char *text, const char *want)
{
    diag_list d;
    diag_init(&d, NULL);
    teim_file *tf = teim_read_buffer(name, text, strlen(text), &d);
    tire_instance inst = {0};
    int rc = tf ? tire_instance_load(tf, &d, &inst) : -1;
    int hit = 0;
    for (int i = 0; i < d.count; i++)
        if (want && strstr(d.items[i].text, want)) hit = 1;
    int errors = d.errors;
    if (want && !hit) diag_print_all(stderr, &d);
    if (rc == 0) tire_instance_free(&inst);
    teim_free(tf);
    diag_free(&d);
    return want ? (hit && errors > 0 && rc != 0) : (errors == 0 && rc == 0);
}

static void test_bad_input(const char *text)
{
    char *t = tir_set_key(text, "LATERAL_STIFFNESS", NULL);
    CHECK(t != NULL);
    if (!t) return;
    CHECK(load_count_errors("nolat.tir", t, "[STRUCTURAL] LATERAL_STIFFNESS is missing"));
    char *t11 = tir_set_key(t, "USE_MODE", "11");
    CHECK(t11 && load_count_errors("nolat11.tir", t11, NULL));
    char *tneg = tir_set_key(text, "LONGITUDINAL_STIFFNESS", "-5");
    CHECK(tneg && load_count_errors("neg.tir", tneg, "LONGITUDINAL_STIFFNESS = -5"));
    free(t);
    free(t11);
    free(tneg);
}

/* The inflation pressure as an input: the file at INFLPRES 2.6 bar run at 2.0 bar through
 * tire_input.pressure gives what the same file written with INFLPRES = 2.0 bar gives (forces,
 * load from a penetration, loaded and rolling radius, string rates), and differs from 2.6 bar. */
static void test_pressure_input(const char *text)
{
    char *t2 = tir_set_key(text, "INFLPRES", "200000");
    CHECK(t2 != NULL);
    if (!t2) return;
    diag_list d;
    diag_init(&d, NULL);
    teim_file *fa = teim_read_buffer("p26.tir", text, strlen(text), &d);
    teim_file *fb = teim_read_buffer("p20.tir", t2, strlen(t2), &d);
    tire_instance a = {0}, b = {0};
    int ok = fa && fb && tire_instance_load(fa, &d, &a) == 0 && tire_instance_load(fb, &d, &b) == 0;
    CHECK(ok && d.errors == 0);
    if (ok) {
        int same = 1, differs = 1;
        for (int vert = 0; vert < 2; vert++) {
            tire_input in = rig_input(4200.0, 17.0, -0.5, 0.6);
            in.gamma = 0.03;
            in.vertical = vert ? TIRE_FZ_GIVEN : TIRE_FZ_FROM_PENETRATION;
            in.rho = 0.021;
            in.rho_dot = 0.05;
            tire_input at20 = in;
            at20.pressure = 200000.0;
            double s[2] = {0.003, -0.004}, da[2], db[2], d26[2];
            tire_output oa, ob, o26;
            a.ops->eval_transient(a.model, &at20, s, &oa, da);
            b.ops->eval_transient(b.model, &in, s, &ob, db);
            a.ops->eval_transient(a.model, &in, s, &o26, d26);
            same = same && oa.fx == ob.fx && oa.fy == ob.fy && oa.fz == ob.fz && oa.mz == ob.mz &&
                   oa.my == ob.my && oa.rl == ob.rl && oa.re == ob.re && da[0] == db[0] && da[1] == db[1];
            differs = differs && fabs(o26.fy / oa.fy - 1) > 1e-3 && fabs(d26[1] / da[1] - 1) > 1e-3 &&
                      (vert || fabs(o26.fz / oa.fz - 1) > 1e-3);
            if (vert == 0)
                printf("2.0 bar: Fz %.3f N, Fy %.3f N; 2.6 bar: Fz %.3f N, Fy %.3f N\n", oa.fz, oa.fy,
                       o26.fz, o26.fy);
        }
        CHECK(same);
        CHECK(differs);
    }
    if (a.ops) tire_instance_free(&a);
    if (b.ops) tire_instance_free(&b);
    teim_free(fa);
    teim_free(fb);
    diag_free(&d);
    free(t2);
}

int main(void)
{
    char *text = tir_read_text(tir_rel);
    CHECK(text != NULL);
    if (!text) return check_finish("mf61_transient");
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", tir_source_dir(), tir_rel);
    diag_list d;
    diag_init(&d, NULL);
    mf52_params p;
    int rc = mf52_load(path, &p, &d);
    tire_instance t = {0};
    int rc2 = tire_instance_load_file(path, &d, &t);
    if (d.errors) diag_print_all(stderr, &d);
    CHECK(rc == 0 && rc2 == 0 && d.errors == 0);
    if (rc == 0 && rc2 == 0) {
        test_lengths(&p);
        test_step(&p, &t);
        tire_instance_free(&t);
    }
    diag_free(&d);
    test_bad_input(text);
    test_pressure_input(text);
    free(text);
    return check_finish("mf61_transient");
}
