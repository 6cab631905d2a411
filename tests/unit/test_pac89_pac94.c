/* Pacejka '89 and '94 (tire/pac89.c, tire/pac94.c, tire/pac_legacy.c) on the seed's example files
 * (tests/data/tires/seed/pac89_example.tir, pac94_example.tir, see the README there) against an
 * implementation written here from the seed's equations: the coefficients typed in from the
 * files as printed, the formulas of the chapters "Using Pacejka '89/'94 Handling Force Model"
 * and "Combined Slip of Pacejka '89 and '94" (as tire/pac_legacy.c reads them: mu_y_act in the
 * second term of mu_y, the slip part F - Sv scaled), the SAE output axes turned to ISO W.
 * Nothing of tire/ is called for the reference numbers; the model's own penetration is used only
 * for the loaded radius of My (the load curve's spline).
 *  - 3 loads x 5 slips x 5 slip angles x 3 inclinations, USE_MODE 1 (uncombined), 2 (combined)
 *    and 4 at t = 0.05 s (combined, smoothing factor 1/2): Fx, Fy, Mz, Mx, My to 1e-9 relative;
 *  - the relaxation-length channels against |BCD| / stiffness computed here, and the relaxation
 *    states' steady state giving the steady forces with zero state rates;
 *  - the ISO signs: alpha > 0 gives Fy < 0, Fx > 0 in traction, Mz of the sign of a positive
 *    pneumatic trail, the camber thrust toward the lean; the opposite TYRESIDE mirrors;
 *  - Fz from the penetration at the load curve's knots (and the damping);
 *  - '89 Fx, Fy against the table of the reference notes (Chrono's formulas), to 3 decimals;
 *  - bad input: a missing coefficient names the file, line and key; a bad USE_MODE. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tests/check.h"
#include "tire/tire_model.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define LBF 4.4482216152605 /* N */
#define INCH 0.0254         /* m */

static const char *source_dir(void)
{
    const char *s = getenv("ADMRUN_SOURCE_DIR");
    return s ? s : ".";
}

/* ---- the seed's example coefficients, as printed ---- */
static const double A89[14] = {1.65000, -34.0, 1250.00, 3036.00, 12.80, 0.00501, -0.02103,
                               0.77394, 0.0022890, 0.013442, 0.003709, 19.1656, 1.21356, 6.26206};
static const double B89[11] = {1.67272, -9.46000, 1490.00, 30.000, 176.000, 0.08860,
                               0.00402, -0.06150, 0.20000, 0.02990, -0.17600};
static const double C89[18] = {2.34000, 1.4950, 6.416654, -3.57403, -0.087737, 0.098410,
                               0.0027699, -0.0001151, 0.1000, -1.33329, 0.025501, -0.02357,
                               0.03027, -0.0647, 0.0211329, 0.89469, -0.099443, -3.336941};
static const double A94[18] = {1.5535430E+00, -1.2854474E+01, -1.1133711E+03, -4.4104698E+03,
                               -1.2518279E+01, -2.4000120E-03, 6.5642332E-02, 2.0865589E-01,
                               -1.5717978E-02, 5.8287762E-02, -9.2761963E-02, 1.8649096E+01,
                               -1.8642199E+02, 1.3462023E+00, -2.0845180E-01, 2.3183540E-03,
                               6.6483573E-01, 3.5017404E-01};
static const double B94[14] = {1.4900000E+00, -2.8808998E+01, -1.4016957E+03, 1.0133759E+02,
                               -1.7259867E+02, -6.1757933E-02, 1.5667623E-02, 1.8554619E-01,
                               1.0, 0, 0, 0, 0, 0};
static const double C94[21] = {2.2300000E+00, 3.1552342E+00, -7.1338826E-01, 8.7134880E+00,
                               1.3411892E+01, -1.0375348E-01, -5.0880786E-03, -1.3726071E-02,
                               -1.0000000E-01, -6.1144302E-01, 3.6187314E-02, -2.3679781E-03,
                               1.7324400E-01, -1.7680388E-02, -3.4007351E-01, -1.6418691E+00,
                               4.1322424E-01, -2.3573702E-01, 6.0754417E-03, -4.2525059E-01,
                               -2.1503067E-01};
/* [PARAMETER] / [DIMENSION] in SI by each file's [UNITS]; the scale factors of '94 are all 1. */
#define K_LAT_89 (190.0 * 1000.0)       /* 190 N/mm */
#define R0_89 0.326                     /* 326 mm */
#define RR_89 0.0
#define K_LAT_94 (1210.0 * LBF / INCH)  /* 1210 lbf/inch */
#define R0_94 (12.95 * INCH)
#define RR_94 0.01

/* One Magic Formula curve (model units). */
typedef struct curve { double C, D, BCD, E, Sh, Sv, X1, F; } curve;

static void finish(curve *c)
{
    double B = c->BCD / (c->C * c->D);
    double bx = B * c->X1;
    c->F = c->D * sin(c->C * atan(bx - c->E * (bx - atan(bx)))) + c->Sv;
}

static double sign1(double x) { return x >= 0 ? 1.0 : -1.0; }

/* Pacejka '89: fz kN, kappa %, alpha, gamma deg (modified SAE). */
static void ref89(double fz, double k, double a, double g, curve *x, curve *y, curve *z)
{
    x->C = B89[0];
    x->D = B89[1] * fz * fz + B89[2] * fz;
    x->BCD = (B89[3] * fz * fz + B89[4] * fz) * exp(-B89[5] * fz);
    x->Sh = B89[9] * fz + B89[10];
    x->Sv = 0.0;
    x->X1 = k + x->Sh;
    x->E = B89[6] * fz * fz + B89[7] * fz + B89[8];
    finish(x);
    y->C = A89[0];
    y->D = A89[1] * fz * fz + A89[2] * fz;
    y->BCD = A89[3] * sin(atan(fz / A89[4]) * 2.0) * (1.0 - A89[5] * fabs(g));
    y->Sh = A89[9] * fz + A89[10] + A89[8] * g;
    y->Sv = A89[11] * fz * g + A89[12] * fz + A89[13];
    y->X1 = a + y->Sh;
    y->E = A89[6] * fz + A89[7];
    finish(y);
    z->C = C89[0];
    z->D = C89[1] * fz * fz + C89[2] * fz;
    z->BCD = (C89[3] * fz * fz + C89[4] * fz) * (1 - C89[6] * fabs(g)) * exp(-C89[5] * fz);
    z->Sh = C89[11] * g + C89[12] * fz + C89[13];
    z->Sv = (C89[14] * fz * fz + C89[15] * fz) * g + C89[16] * fz + C89[17];
    z->X1 = a + z->Sh;
    z->E = (C89[7] * fz * fz + C89[8] * fz + C89[9]) * (1.0 - C89[10] * fabs(g));
    finish(z);
}

/* Pacejka '94: fz kN, kappa %, alpha, gamma deg (SAE), DLAT = DLON = BCDLAT = BCDLON = 1. */
static void ref94(double fz, double k, double a, double g, curve *x, curve *y, curve *z)
{
    x->C = B94[0];
    x->D = B94[1] * fz * fz + B94[2] * fz;
    x->BCD = (B94[3] * fz * fz + B94[4] * fz) * exp(-B94[5] * fz);
    x->Sh = B94[9] * fz + B94[10];
    x->Sv = B94[11] * fz + B94[12];
    x->X1 = k + x->Sh;
    x->E = ((B94[6] * fz + B94[7]) * fz + B94[8]) * (1 - B94[13] * sign1(x->X1));
    finish(x);
    y->C = A94[0];
    y->D = (A94[1] * fz + A94[2]) * (1 - A94[15] * g * g) * fz;
    y->BCD = A94[3] * sin(atan(fz / A94[4]) * 2.0) * (1 - A94[5] * fabs(g));
    y->Sh = A94[8] * fz + A94[9] + A94[10] * g;
    y->Sv = A94[11] * fz + A94[12] + (A94[13] * fz * fz + A94[14] * fz) * g;
    y->X1 = a + y->Sh;
    y->E = (A94[6] * fz + A94[7]) * (1 - (A94[16] * g + A94[17]) * sign1(y->X1));
    finish(y);
    z->C = C94[0];
    z->D = (C94[1] * fz * fz + C94[2] * fz) * (1 - C94[18] * g * g);
    z->BCD = (C94[3] * fz * fz + C94[4] * fz) * (1 - C94[6] * fabs(g)) * exp(-C94[5] * fz);
    z->Sh = C94[11] * fz + C94[12] + C94[13] * g;
    z->Sv = C94[14] * fz + C94[15] + (C94[16] * fz * fz + C94[17] * fz) * g;
    z->X1 = a + z->Sh;
    z->E = (C94[7] * fz * fz + C94[8] * fz + C94[9]) * (1 - (C94[19] * g + C94[20]) * sign1(z->X1))
           / (1 - C94[10] * fabs(g));
    finish(z);
}

typedef struct ref_out { double fx, fy, mz, mx, my, sigma_kappa, sigma_alpha; } ref_out;

/* The reference at ISO inputs: is94 picks the file; combined, smooth as the USE_MODE says. */
static ref_out reference(int is94, double fz_n, double kappa, double alpha, double gamma,
                         double rl, int combined, double smooth)
{
    curve x, y, z;
    double fz = fz_n / 1000.0, k = 100.0 * kappa;
    double k_lat = is94 ? K_LAT_94 : K_LAT_89, rr = is94 ? RR_94 : RR_89;
    /* ISO -> model axes: '89 alpha = +alpha_iso, '94 alpha = -alpha_iso; gamma = +gamma_iso
     * (SAE and ISO both take the top leaning to the right, seen from behind, as positive). */
    if (is94)
        ref94(fz, k, -alpha / DEG, gamma / DEG, &x, &y, &z);
    else
        ref89(fz, k, alpha / DEG, gamma / DEG, &x, &y, &z);
    double fx = x.F, fy = y.F;
    if (combined) {
        /* The seed's friction ellipse, literally (with the two readings named above). */
        double ks = x.X1 / 100.0, as = y.X1 * DEG, sag = sin(as);
        double beta = acos(fabs(ks) / sqrt(ks * ks + sag * sag));
        double mxa = fabs(x.F - x.Sv) / fz, mya = fabs(y.F - y.Sv) / fz;
        double mxm = fabs(x.D) / fz, mym = fabs(y.D) / fz;
        double tb = tan(beta);
        double mux = 1.0 / sqrt(pow(1.0 / mxa, 2) + pow(tb / mym, 2));
        double muy = tb / sqrt(pow(1.0 / mxm, 2) + pow(tb / mya, 2));
        fx = mux / mxa * (x.F - x.Sv) + x.Sv;
        fy = muy / mya * (y.F - y.Sv) + y.Sv;
        if (ks == 0) {
            /* beta = 90 deg: pure side slip, the limits mu_x -> 0 with Fx - Svx = 0 and
             * mu_y -> mu_y_act ('94's example has no Fx shifts, so kappa = 0 is exactly here) */
            fx = x.F;
            fy = y.F;
        }
    }
    /* Output axes: SAE (y right, z down).  '89's Fy and Mz are SAE; '94's Mz is SAE and its Fy
     * is taken positive to the left (tire/pac94.c), i.e. Fy_sae = -Fy94. */
    double fy_sae = is94 ? -fy : fy;
    double defl = fy_sae / k_lat;
    double mx_sae = -fz_n * defl;
    double mz_sae = z.F + fx * defl;
    ref_out r;
    r.fx = smooth * fx;
    r.fy = smooth * -fy_sae;
    r.mx = smooth * mx_sae;
    r.mz = smooth * -mz_sae;
    r.my = smooth * -rr * fz_n * rl; /* rolling forward */
    r.sigma_kappa = fabs(x.BCD) * 100.0 / (4.0 * k_lat);
    r.sigma_alpha = fabs(y.BCD) / DEG / k_lat;
    return r;
}

static tire_instance load_seed(const char *name)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/tests/data/tires/seed/%s", source_dir(), name);
    diag_list d;
    diag_init(&d, stderr);
    tire_instance t = {0};
    CHECK(tire_instance_load_file(path, &d, &t) == 0);
    CHECK(d.errors == 0);
    diag_free(&d);
    return t;
}

static tire_input input(const tire_instance *t, double fz, double kappa, double alpha, double gamma,
                        int use_mode, double time)
{
    tire_input in;
    memset(&in, 0, sizeof in);
    double vx = 20;
    in.vertical = TIRE_FZ_GIVEN;
    in.fz = fz;
    in.rho = t->ops->penetration_at_load(t->model, fz);
    in.kappa = kappa;
    in.alpha = alpha;
    in.gamma = gamma;
    in.vcx = vx;
    in.vsx = -kappa * vx;
    in.vsy = tan(alpha) * vx;
    in.omega = (vx - in.vsx) / t->ops->rolling_radius(t->model, in.rho, fz);
    in.mu_road = 1;
    in.time = time;
    in.side = TIRE_SIDE_LEFT;
    in.use_mode = use_mode;
    return in;
}

static int channel(const tire_instance *t, const char *name)
{
    for (int i = 0; t->ops->channel_names[i]; i++)
        if (strcmp(t->ops->channel_names[i], name) == 0) return i;
    return -1;
}

#define REL 1e-9
#define ABS_N 1e-9 /* N or N m, only where the reference is exactly zero */

static void compare_grid(int is94)
{
    tire_instance t = load_seed(is94 ? "pac94_example.tir" : "pac89_example.tir");
    if (!t.ops) return;
    CHECK_STR(t.ops->name, is94 ? "PAC94" : "PAC89");
    static const double fzs[] = {2000, 4000, 7000};
    static const double kappas[] = {-0.6, -0.05, 0, 0.03, 0.3};
    static const double alphas[] = {-10, -1.5, 0, 2, 12};
    static const double gammas[] = {-3, 0, 4};
    static const int modes[] = {1, 2, 4};
    int isk = channel(&t, "sigma_kappa"), isa = channel(&t, "sigma_alpha");
    CHECK(isk >= 0 && isa >= 0);
    double r0 = is94 ? R0_94 : R0_89;
    int n = 0, bad = 0;
    for (int mi = 0; mi < 3; mi++)
        for (int f = 0; f < 3; f++)
            for (int k = 0; k < 5; k++)
                for (int a = 0; a < 5; a++)
                    for (int g = 0; g < 3; g++) {
                        int mode = modes[mi];
                        double time = mode == 4 ? 0.05 : INFINITY;
                        tire_input in = input(&t, fzs[f], kappas[k], alphas[a] * DEG,
                                              gammas[g] * DEG, mode, time);
                        tire_output o;
                        CHECK(t.ops->eval_steady(t.model, &in, &o) == 0);
                        /* STEP(0.05, 0, 0, 0.1, 1) = 0.5^2 (3 - 2 0.5) = 0.5 */
                        ref_out r = reference(is94, fzs[f], kappas[k], alphas[a] * DEG,
                                              gammas[g] * DEG, r0 - in.rho, mode != 1,
                                              mode == 4 ? 0.5 : 1.0);
                        double got[7] = {o.fx, o.fy, o.mz, o.mx, o.my, o.channel[isk],
                                         o.channel[isa]};
                        double want[7] = {r.fx, r.fy, r.mz, r.mx, r.my, r.sigma_kappa,
                                          r.sigma_alpha};
                        for (int q = 0; q < 7; q++) {
                            n++;
                            if (!(fabs(got[q] - want[q]) <= ABS_N + REL * fabs(want[q]))) {
                                if (bad++ < 10)
                                    fprintf(stderr, "%s mode %d fz %g kappa %g alpha %g gamma %g "
                                            "output %d: got %.17g want %.17g\n", t.ops->name,
                                            mode, fzs[f], kappas[k], alphas[a], gammas[g], q,
                                            got[q], want[q]);
                            }
                        }
                        CHECK_NEAR(o.fz, fzs[f], 0, 0);
                    }
    CHECK(n == 3 * 3 * 5 * 5 * 3 * 7);
    CHECK(bad == 0);
    printf("%s: %d values vs the reference, %d off by more than 1e-9 relative\n", t.ops->name, n,
           bad);
    tire_instance_free(&t);
}

/* The ISO W signs of the interface, on each seed file. */
static void check_signs(int is94)
{
    tire_instance t = load_seed(is94 ? "pac94_example.tir" : "pac89_example.tir");
    if (!t.ops) return;
    for (int f = 0; f < 2; f++) {
        double fz = f ? 6000 : 4000;
        tire_output p, m, o;
        tire_input in = input(&t, fz, 0, 0.5 * DEG, 0, 1, INFINITY);
        t.ops->eval_steady(t.model, &in, &p);
        in = input(&t, fz, 0, -0.5 * DEG, 0, 1, INFINITY);
        t.ops->eval_steady(t.model, &in, &m);
        CHECK(p.fy < 0);              /* alpha > 0 (contact point sliding to +y): Fy toward -y */
        CHECK(m.fy > 0);
        CHECK(p.mz > 0 && m.mz < 0);  /* Mz = -t Fy with a positive pneumatic trail t */
        /* the cornering and aligning stiffnesses: opposite signs (trail > 0) */
        CHECK((p.fy - m.fy) * (p.mz - m.mz) < 0);
        in = input(&t, fz, 0.05, 0, 0, 1, INFINITY);
        t.ops->eval_steady(t.model, &in, &p);
        in = input(&t, fz, -0.05, 0, 0, 1, INFINITY);
        t.ops->eval_steady(t.model, &in, &m);
        CHECK(p.fx > 0 && m.fx < 0);  /* traction forward, braking backward */
        CHECK(p.my <= 0);             /* rolling resistance against the forward spin */
        /* camber thrust toward the side the top leans to (+gamma: top to -y, ISO) */
        in = input(&t, fz, 0, 0, 3 * DEG, 1, INFINITY);
        t.ops->eval_steady(t.model, &in, &p);
        in = input(&t, fz, 0, 0, 0, 1, INFINITY);
        t.ops->eval_steady(t.model, &in, &o);
        CHECK(p.fy < o.fy);
        /* Mx: the load at the patch displaced by Fy / k toward Fy */
        in = input(&t, fz, 0, 2 * DEG, 0, 1, INFINITY);
        t.ops->eval_steady(t.model, &in, &p);
        CHECK(p.mx < 0 && p.fy < 0);
    }
    /* Mounted on the right (the files say TYRESIDE = 'LEFT'): mirrored. */
    tire_input in = input(&t, 4000, 0.03, 2 * DEG, 1 * DEG, 2, INFINITY);
    tire_input mir = input(&t, 4000, 0.03, -2 * DEG, -1 * DEG, 2, INFINITY);
    mir.side = TIRE_SIDE_RIGHT;
    tire_output l, r;
    t.ops->eval_steady(t.model, &in, &l);
    t.ops->eval_steady(t.model, &mir, &r);
    CHECK_NEAR(r.fx, l.fx, 0, 1e-12);
    CHECK_NEAR(r.fy, -l.fy, 0, 1e-12);
    CHECK_NEAR(r.mz, -l.mz, 0, 1e-12);
    CHECK_NEAR(r.mx, -l.mx, 0, 1e-12);
    CHECK(fabs(l.fy) > 1000);
    tire_instance_free(&t);
}

/* The relaxation states at their steady state give the steady forces, with zero rates. */
static void check_transient(int is94)
{
    tire_instance t = load_seed(is94 ? "pac94_example.tir" : "pac89_example.tir");
    if (!t.ops) return;
    CHECK(t.ops->nstates(t.model) == 2);
    tire_input in = input(&t, 5000, 0.04, 3 * DEG, 1 * DEG, 12, INFINITY);
    tire_output st;
    CHECK(t.ops->eval_steady(t.model, &in, &st) == 0);
    int isk = channel(&t, "sigma_kappa"), isa = channel(&t, "sigma_alpha");
    double sk = st.channel[isk], sa = st.channel[isa];
    CHECK(sk > 0.05 && sk < 1.0 && sa > 0.2 && sa < 2.0); /* lengths of a car tire, m */
    double state[2] = {sk * 0.04, sa * tan(3 * DEG)}, rate[2];
    tire_output tr;
    CHECK(t.ops->eval_transient(t.model, &in, state, &tr, rate) == 0);
    CHECK_NEAR(tr.fx, st.fx, 1e-9, 1e-10);
    CHECK_NEAR(tr.fy, st.fy, 1e-9, 1e-10);
    CHECK_NEAR(tr.mz, st.mz, 1e-9, 1e-10);
    CHECK_NEAR(rate[0], 0, 1e-12, 0);
    CHECK_NEAR(rate[1], 0, 1e-12, 0);
    /* From rest (no deflection) the string deflects at the slip velocities. */
    double zero[2] = {0, 0};
    CHECK(t.ops->eval_transient(t.model, &in, zero, &tr, rate) == 0);
    CHECK_NEAR(rate[0], -in.vsx, 1e-12, 1e-12);
    CHECK_NEAR(rate[1], in.vsy, 1e-12, 1e-12);
    CHECK(fabs(tr.fy) < 0.2 * fabs(st.fy)); /* no lateral slip yet: only the offsets */
    /* A steady USE_MODE: the states decay and the steady slip is used. */
    in.use_mode = 2;
    CHECK(t.ops->eval_transient(t.model, &in, state, &tr, rate) == 0);
    CHECK_NEAR(rate[0], -state[0], 0, 1e-15);
    CHECK_NEAR(tr.fy, st.fy, 1e-9, 1e-10);
    in.use_mode = 5;
    CHECK(t.ops->eval_steady(t.model, &in, &tr) == -1);
    tire_instance_free(&t);
}

/* Fz from the penetration: the {pen fz} curve at its knots, plus the damping. */
static void check_vertical(void)
{
    tire_instance t = load_seed("pac89_example.tir");
    if (t.ops) {
        tire_input in = input(&t, 0, 0, 0, 0, 1, INFINITY);
        tire_output o;
        in.vertical = TIRE_FZ_FROM_PENETRATION;
        in.rho = 0.005;
        t.ops->eval_steady(t.model, &in, &o);
        CHECK_NEAR(o.fz, 1100.0, 1e-6, 1e-12);
        in.rho = 0.010;
        in.rho_dot = 0.1;
        t.ops->eval_steady(t.model, &in, &o);
        CHECK_NEAR(o.fz, 2300.0 + 3100.0 * 0.1, 1e-6, 1e-12); /* 3.1 N s/mm */
        CHECK_NEAR(o.rl, 0.326 - 0.010, 1e-15, 0);
        in.rho = -0.001;
        t.ops->eval_steady(t.model, &in, &o);
        CHECK(o.fz == 0 && o.fx == 0 && o.fy == 0 && o.mz == 0);
        tire_instance_free(&t);
    }
    t = load_seed("pac94_example.tir");
    if (t.ops) {
        tire_input in = input(&t, 0, 0, 0, 0, 1, INFINITY);
        tire_output o;
        in.vertical = TIRE_FZ_FROM_PENETRATION;
        in.rho = 0.197 * INCH;
        t.ops->eval_steady(t.model, &in, &o);
        CHECK_NEAR(o.fz, 4893.0 * LBF, 1e-6, 1e-12);
        tire_instance_free(&t);
    }
}

/* Writes the seed file without the line starting with `drop` (or with `replace` instead). */
static int write_variant(const char *name, const char *drop, const char *replace, const char *out)
{
    char path[2048], line[512];
    snprintf(path, sizeof path, "%s/tests/data/tires/seed/%s", source_dir(), name);
    FILE *in = fopen(path, "r"), *o = fopen(out, "w");
    if (!in || !o) {
        if (in) fclose(in);
        if (o) fclose(o);
        return 0;
    }
    int dropped = 0;
    while (fgets(line, sizeof line, in)) {
        const char *s = line;
        while (*s == ' ') s++;
        if (strncmp(s, drop, strlen(drop)) == 0) {
            dropped = 1;
            if (replace) fputs(replace, o);
            continue;
        }
        fputs(line, o);
    }
    fclose(in);
    fclose(o);
    return dropped;
}

/* The load fails with an error at `path` (line > 0) whose text has each of the words. */
static void expect_error(const char *path, const char *w1, const char *w2)
{
    diag_list d;
    diag_init(&d, NULL);
    tire_instance t = {0};
    CHECK(tire_instance_load_file(path, &d, &t) == -1);
    CHECK(t.ops == NULL);
    int found = 0;
    for (int i = 0; i < d.count; i++) {
        const diag *e = &d.items[i];
        if (e->severity == DIAG_ERROR && e->loc.file && strcmp(e->loc.file, path) == 0
            && e->loc.line > 0 && strstr(e->text, w1) && strstr(e->text, w2))
            found = 1;
    }
    if (!found) diag_print_all(stderr, &d);
    CHECK(found);
    diag_free(&d);
}

static void check_bad_input(void)
{
    const char *tmp = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    char p1[1024], p2[1024], p3[1024], p4[1024];
    snprintf(p1, sizeof p1, "%s/pac89_missing_b7.tir", tmp);
    snprintf(p2, sizeof p2, "%s/pac94_missing_c20.tir", tmp);
    snprintf(p3, sizeof p3, "%s/pac89_use_mode_5.tir", tmp);
    snprintf(p4, sizeof p4, "%s/pac89_no_lateral_stiffness.tir", tmp);
    CHECK(write_variant("pac89_example.tir", "b7 ", NULL, p1));
    expect_error(p1, "LONGITUDINAL_COEFFICIENTS", "b7");
    CHECK(write_variant("pac94_example.tir", "C20 ", NULL, p2));
    expect_error(p2, "ALIGNING_COEFFICIENTS", "C20");
    CHECK(write_variant("pac89_example.tir", "USE_MODE", "USE_MODE = 5\n", p3));
    expect_error(p3, "USE_MODE", "5");
    CHECK(write_variant("pac89_example.tir", "LATERAL_STIFFNESS", NULL, p4));
    expect_error(p4, "PARAMETER", "LATERAL_STIFFNESS");
    remove(p1);
    remove(p2);
    remove(p3);
    remove(p4);
}

/* A second source for '89: the table of /work/shared/reference/tire-models.md section 16,
 * computed there from Chrono's ChPac89Tire formulas with the same example coefficients (raw
 * modified-SAE outputs, printed to 3 decimals).  Its c9 differs from the seed's (-1.3329 vs
 * -1.33329), so only Fx and Fy are compared.  Modified SAE -> ISO: alpha = alpha89,
 * gamma = +gamma89 (the same lean: top to the right), Fy = -Fy89. */
static void check_published_pac89(void)
{
    static const double rows[][6] = {
        /* Fz kN, kappa %, alpha89, gamma89 deg, Fx, Fy89 */
        {4, 0, 0, 0, -46.850, 110.457},   {4, 5, 0, 0, 3599.321, 110.457},
        {4, -10, 0, 0, -5382.189, 110.457}, {4, 0, 2, 0, -46.850, 2924.283},
        {4, 0, 5, 0, -46.850, 4268.147},  {4, 0, -5, 0, -46.850, -4227.212},
        {6, 0, 5, 2, 4.268, 6205.806},
    };
    tire_instance t = load_seed("pac89_example.tir");
    if (!t.ops) return;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const double *r = rows[i];
        tire_input in = input(&t, 1000 * r[0], r[1] / 100, r[2] * DEG, r[3] * DEG, 1, INFINITY);
        tire_output o;
        CHECK(t.ops->eval_steady(t.model, &in, &o) == 0);
        CHECK_NEAR(o.fx, r[4], 6e-4, 0);
        CHECK_NEAR(o.fy, -r[5], 6e-4, 0);
    }
    tire_instance_free(&t);
}

int main(void)
{
    CHECK(tire_model_for_format("PAC89") != NULL && tire_model_for_format("pac94") != NULL);
    compare_grid(0);
    compare_grid(1);
    check_signs(0);
    check_signs(1);
    check_transient(0);
    check_transient(1);
    check_published_pac89();
    check_vertical();
    check_bad_input();
    return check_finish("test_pac89_pac94");
}
