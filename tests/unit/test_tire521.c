/* The 5.2.1 tire (tire/tire521.c, tire521_tables.c) against independent implementations of the
 * seed's 521-Tire chapter written here (no code shared with the model):
 *  - EQUATION method (the seed's 521_equation.tir: mm, N, Kz 206 N/mm^1.1, theta 1.1, K_alpha 50,
 *    mu 0.95/0.75 at 3000/6000 mm/s, Ky 50 N/mm): at 4 loads x 9 slip angles x 5 slip speeds,
 *    Fy = -mu_s Fz (1 - exp(-K |alpha|)) sgn alpha, Mz = -(a exp(-K |alpha|) / 3) Fy with
 *    a = sqrt(R0^2 - Rl^2) and Rl = R0 - (Fz / Kz)^(1/theta), Mx = Fy Fz / Ky, Fx from the two
 *    STEPs of the friction curve, My = -coefrr Fz Rl: 1e-12 relative;
 *  - combined slip (USE_MODE 2) against the seed's printed friction-ellipse formulas with beta and
 *    tan beta (the model uses a division-free form): 1e-10 relative (roundoff of acos, tan);
 *  - INTERPOLATION method (the seed's 521_interpol.tir): at every one of its 225 grid points
 *    Fy and Mz equal the table value times its conversion factor (SAE -> ISO signs), exactly
 *    (==); between the grid points they equal this file's own Akima (1970) spline, taken along
 *    the slip angle, then the camber, then the load: 1e-11 relative; inputs beyond the table
 *    are clamped; below the smallest load the forces scale with Fz;
 *  - the vertical spring (exponent, damping ramp below 5 % of R0) and USE_MODE smoothing;
 *  - relaxation (USE_MODE 12): the states' steady values reproduce the steady forces;
 *  - bad input: a data list whose count does not match, an unknown LATERAL_FORCE_METHOD, a
 *    USE_MODE the model does not know: errors naming file:line. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parser/teimorbit.h"
#include "tests/check.h"
#include "tire/tire_model.h"

#define R0 0.310
#define KZ 206.0        /* N / mm^1.1 */
#define THETA 1.1
#define CZ 2060.0       /* N s/m */
#define KY 50000.0      /* N/m */
#define KALPHA 50.0
#define MU_S 0.95
#define MU_D 0.75
#define V_S 3.0
#define V_D 6.0
#define CRR 0.01

static const char *source_dir(void)
{
    const char *s = getenv("ADMRUN_SOURCE_DIR");
    return s ? s : ".";
}

static int load(const char *rel, tire_instance *t)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", source_dir(), rel);
    diag_list d;
    diag_init(&d, stderr);
    int rc = tire_instance_load_file(path, &d, t);
    diag_free(&d);
    return rc;
}

static tire_input given(double fz, double vsx, double alpha, double gamma, int mode)
{
    tire_input in;
    memset(&in, 0, sizeof in);
    double vx = 20.0;
    in.vertical = TIRE_FZ_GIVEN;
    in.fz = fz;
    in.vcx = vx;
    in.vsx = vsx;
    in.kappa = -vsx / vx;
    in.vsy = tan(alpha) * vx;
    in.alpha = alpha;
    in.gamma = gamma;
    in.omega = 60.0;
    in.mu_road = 1.0;
    in.time = INFINITY;
    in.use_mode = mode;
    return in;
}

/* Adams' STEP, written out. */
static double step_ref(double x, double x0, double h0, double x1, double h1)
{
    if (x <= x0) return h0;
    if (x >= x1) return h1;
    double a = (x - x0) / (x1 - x0);
    return h0 + (h1 - h0) * (3.0 * a * a - 2.0 * a * a * a);
}

static double sgn(double v) { return v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0; }

/* ---- the equation method ---- */
static void equation_method(void)
{
    tire_instance t;
    CHECK(load("tests/data/tires/seed/521_equation.tir", &t) == 0);
    if (!t.ops) return;
    CHECK_STR(t.ops->name, "5.2.1");
    /* the file asks for the equivalent plane, 100 deg, 50 increments */
    tire_contact_spec spec;
    CHECK(t.ops->contact_spec != NULL);
    t.ops->contact_spec(t.model, &spec);
    CHECK(spec.method == TIRE_CONTACT_EQUIVALENT_PLANE);
    CHECK_NEAR(spec.plane_angle, 100.0 * 3.14159265358979323846 / 180.0, 1e-15, 0);
    CHECK(spec.plane_increments == 50);
    static const double fzs[] = {500, 2000, 4000, 7500};
    static const double alphas[] = {-0.6, -0.1, -0.02, -0.001, 0, 0.003, 0.04, 0.2, 1.2};
    static const double vsxs[] = {-7.0, -1.2, 0.0, 2.5, 4.4};
    double worst = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 9; j++)
            for (int k = 0; k < 5; k++) {
                double fz = fzs[i], alpha = alphas[j], vsx = vsxs[k];
                tire_input in = given(fz, vsx, alpha, 0.03, 1);
                tire_output o;
                CHECK(t.ops->eval_steady(t.model, &in, &o) == 0);
                double rho = 1e-3 * pow(fz / KZ, 1.0 / THETA);
                double rl = R0 - rho, a = sqrt(R0 * R0 - rl * rl);
                double decay = exp(-KALPHA * fabs(alpha));
                double fy = -MU_S * fz * (1.0 - decay) * sgn(alpha);
                double mz = -(a * decay / 3.0) * fy;
                double mx = fy * fz / KY;
                double v = fabs(vsx);
                double mu = step_ref(v, 0, 0, V_S, MU_S) + step_ref(v, V_S, 0, V_D, MU_D - MU_S);
                double fx = -sgn(vsx) * mu * fz;
                double my = -CRR * fz * rl;
                double got[6] = {o.fx, o.fy, o.fz, o.mx, o.my, o.mz};
                double want[6] = {fx, fy, fz, mx, my, mz};
                for (int c = 0; c < 6; c++)
                    worst = fmax(worst, fabs(got[c] - want[c]) / fmax(1.0, fabs(want[c])));
                CHECK_NEAR(o.rl, rl, 1e-15, 1e-13);
            }
    CHECK_NEAR(worst, 0, 1e-12, 0);
    printf("  equation method: 180 points, Fx Fy Fz Mx My Mz max rel dev %.2e\n", worst);

    /* combined slip, USE_MODE 2, the seed's formulas as printed */
    worst = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 9; j++)
            for (int k = 0; k < 5; k++) {
                double fz = fzs[i], alpha = alphas[j], vsx = vsxs[k];
                tire_input pure_in = given(fz, vsx, alpha, 0.0, 1), comb_in = given(fz, vsx, alpha, 0.0, 2);
                tire_output p, c;
                t.ops->eval_steady(t.model, &pure_in, &p);
                t.ops->eval_steady(t.model, &comb_in, &c);
                double kappa = comb_in.kappa;
                double fx = p.fx, fy = p.fy;
                if (kappa != 0 && alpha != 0 && fx != 0 && fy != 0) {
                    double beta = acos(fabs(kappa) / sqrt(kappa * kappa + sin(alpha) * sin(alpha)));
                    double mux_act = fabs(fx) / fz, muy_act = fabs(fy) / fz, tb = tan(beta);
                    double mux = 1.0 / sqrt(pow(1.0 / mux_act, 2) + pow(tb / MU_S, 2));
                    double muy = tb / sqrt(pow(1.0 / MU_S, 2) + pow(tb / muy_act, 2));
                    fx = mux / mux_act * fx;
                    fy = muy / muy_act * fy;
                }
                double mz = p.mz + fx * fy / KY, mx = fy * fz / KY;
                double got[4] = {c.fx, c.fy, c.mz, c.mx}, want[4] = {fx, fy, mz, mx};
                for (int q = 0; q < 4; q++)
                    worst = fmax(worst, fabs(got[q] - want[q]) / fmax(1.0, fabs(want[q])));
            }
    CHECK_NEAR(worst, 0, 1e-10, 0);   /* acos then tan near beta = 0 or pi/2: roundoff */
    printf("  combined slip (USE_MODE 2): 180 points, max rel dev %.2e vs the seed's beta formulas\n", worst);

    /* vertical: Fz from the penetration, damping ramped in below 5 % of R0 = 15.5 mm */
    double rhos[] = {0.002, 0.01, 0.02}, rdots[] = {0.3, -0.1};
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 2; k++) {
            tire_input in = given(0, 0, 0, 0, 1);
            in.vertical = TIRE_FZ_FROM_PENETRATION;
            in.rho = rhos[i];
            in.rho_dot = rdots[k];
            tire_output o;
            t.ops->eval_steady(t.model, &in, &o);
            double fz = KZ * pow(rhos[i] * 1e3, THETA) + CZ * fmin(1.0, rhos[i] / (0.05 * R0)) * rdots[k];
            CHECK_NEAR(o.fz, fz, 0, 1e-13);
        }
    /* penetration_at_load inverts the spring */
    CHECK_NEAR(t.ops->penetration_at_load(t.model, 4000.0), 1e-3 * pow(4000.0 / KZ, 1.0 / THETA), 0, 1e-14);
    /* USE_MODE 3: Fx, Fy, Mx, Mz smoothed by STEP(t, 0, 0, 0.1, 1); Fz, My not */
    {
        tire_input a = given(4000, -1.2, 0.04, 0, 3), b = given(4000, -1.2, 0.04, 0, 3);
        a.time = 0.03;
        tire_output oa, ob;
        t.ops->eval_steady(t.model, &a, &oa);
        t.ops->eval_steady(t.model, &b, &ob);
        double s = step_ref(0.03, 0, 0, 0.1, 1);
        CHECK_NEAR(oa.fx, s * ob.fx, 1e-12, 0);
        CHECK_NEAR(oa.fy, s * ob.fy, 1e-12, 0);
        CHECK_NEAR(oa.mx, s * ob.mx, 1e-12, 0);
        CHECK_NEAR(oa.mz, s * ob.mz, 1e-12, 0);
        CHECK_NEAR(oa.fz, ob.fz, 0, 0);
        CHECK_NEAR(oa.my, ob.my, 0, 0);
    }
    CHECK(t.ops->nstates(t.model) == 0);   /* USE_MODE 1: no relaxation states */
    tire_instance_free(&t);
}

/* ---- the interpolation method: an independent Akima and table reader ---- */

typedef struct ref_tables {
    int na, ng, nf;
    double alpha[16], gamma[16], fz[16];
    double fy[400], mz[400];
} ref_tables;

static int ref_list(const teim_block *b, const char *name, double unit, double *out)
{
    const teim_table *t = teim_find_list(b, name);
    if (!t) return -1;
    int n = (int)t->numbers[0];
    for (int i = 0; i < n; i++) out[i] = t->numbers[2 + i] * t->numbers[1] * unit;
    return n;
}

static int ref_read(const char *rel, ref_tables *r)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", source_dir(), rel);
    diag_list d;
    diag_init(&d, stderr);
    teim_file *f = teim_read_file(path, &d);
    const teim_block *b = teim_find_block(f, "DIMENSION");
    r->na = ref_list(b, "SLIP_ANGLE_DATA_LIST", 1.0, r->alpha);
    r->ng = ref_list(b, "CAMBER_ANGLE_DATA_LIST", 1.0, r->gamma);
    r->nf = ref_list(b, "VERTICAL_FORCE_DATA_LIST", 1.0, r->fz);
    int nfy = ref_list(b, "LATERAL_FORCE_DATA_LIST", 1.0, r->fy);
    int nmz = ref_list(b, "ALIGNING_TORQUE_DATA_LIST", 0.001, r->mz);  /* N mm -> N m */
    teim_free(f);
    diag_free(&d);
    return nfy == 225 && nmz == 225 && r->na == 9 && r->ng == 5 && r->nf == 5 ? 0 : -1;
}

/* Akima (1970): chord slopes m_j, two extra at each end by m_{-1} = 2 m_0 - m_1 and
 * m_{-2} = 2 m_{-1} - m_0 (mirrored at the right end), knot slope
 * t_i = (|m_{i+1} - m_i| m_{i-1} + |m_{i-1} - m_{i-2}| m_i) / (sum of the weights), the mean when
 * both weights vanish; the cubic Hermite basis between the knots. */
static double akima_ref(const double *x, const double *y, int n, double v)
{
    double m[64 + 4];
    for (int j = 0; j < n - 1; j++) m[j + 2] = (y[j + 1] - y[j]) / (x[j + 1] - x[j]);
    m[1] = 2.0 * m[2] - m[3];
    m[0] = 2.0 * m[1] - m[2];
    m[n + 1] = 2.0 * m[n] - m[n - 1];
    m[n + 2] = 2.0 * m[n + 1] - m[n];
    double slope[64];
    for (int i = 0; i < n; i++) {
        double w1 = fabs(m[i + 3] - m[i + 2]), w2 = fabs(m[i + 1] - m[i]);
        slope[i] = w1 + w2 > 0 ? (w1 * m[i + 1] + w2 * m[i + 2]) / (w1 + w2) : 0.5 * (m[i + 1] + m[i + 2]);
    }
    int k = 0;
    while (k < n - 2 && v > x[k + 1]) k++;
    double h = x[k + 1] - x[k], s = (v - x[k]) / h;
    double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    return h00 * y[k] + h10 * h * slope[k] + h01 * y[k + 1] + h11 * h * slope[k + 1];
}

/* Fy or Mz (SAE) of the reference: along alpha, then gamma, then Fz; inputs clamped. */
static double ref_eval(const ref_tables *r, const double *data, double a, double g, double fz)
{
    a = fmin(fmax(a, r->alpha[0]), r->alpha[r->na - 1]);
    g = fmin(fmax(g, r->gamma[0]), r->gamma[r->ng - 1]);
    double fzc = fmin(fmax(fz, r->fz[0]), r->fz[r->nf - 1]);
    double per_fz[16];
    for (int f = 0; f < r->nf; f++) {
        double per_g[16];
        for (int gi = 0; gi < r->ng; gi++) {
            double curve[16];
            for (int ai = 0; ai < r->na; ai++) curve[ai] = data[(gi * r->na + ai) * r->nf + f];
            per_g[gi] = akima_ref(r->alpha, curve, r->na, a);
        }
        per_fz[f] = akima_ref(r->gamma, per_g, r->ng, g);
    }
    double v = akima_ref(r->fz, per_fz, r->nf, fzc);
    return fz < r->fz[0] ? v * fz / r->fz[0] : v;
}

static void interpolation_method(void)
{
    tire_instance t;
    ref_tables r;
    CHECK(load("tests/data/tires/seed/521_interpol.tir", &t) == 0);
    CHECK(ref_read("tests/data/tires/seed/521_interpol.tir", &r) == 0);
    if (!t.ops) return;
    tire_contact_spec spec;
    t.ops->contact_spec(t.model, &spec);
    CHECK(spec.method == TIRE_CONTACT_POINT_FOLLOWER);
    /* every grid point: exactly the table value (SAE -> ISO: alpha, Fy, Mz change sign; the
     * inclination does not, both take the top leaning to the right as positive) */
    int exact = 0, total = 0;
    for (int gi = 0; gi < r.ng; gi++)
        for (int ai = 0; ai < r.na; ai++)
            for (int f = 0; f < r.nf; f++) {
                tire_input in = given(r.fz[f], 0.0, -r.alpha[ai], r.gamma[gi], 1);
                tire_output o;
                t.ops->eval_steady(t.model, &in, &o);
                int idx = (gi * r.na + ai) * r.nf + f;
                exact += o.fy == -r.fy[idx] && o.mz == -r.mz[idx];
                total++;
            }
    CHECK(exact == 225);
    CHECK(total == 225);
    printf("  interpolation: %d of %d grid points reproduce the table (Fy, Mz) exactly\n", exact, total);
    /* between the grid points: the reference spline */
    static const double a_deg[] = {-14.2, -7.7, -3.1, -1.0, 0.4, 1.7, 4.2, 8.8, 13.0};
    static const double g_deg[] = {-2.5, -0.7, 1.9, 4.4, 8.1};
    static const double fz_lbf[] = {240.0, 777.0, 1333.0, 1800.0};
    double worst = 0;
    const double deg = 0.017453292, lbf = 4.448;   /* the file's own conversion factors */
    for (int i = 0; i < 9; i++)
        for (int j = 0; j < 5; j++)
            for (int k = 0; k < 4; k++) {
                double as = a_deg[i] * deg, gs = g_deg[j] * deg, fz = fz_lbf[k] * lbf;
                tire_input in = given(fz, 0.0, -as, gs, 1);
                tire_output o;
                t.ops->eval_steady(t.model, &in, &o);
                double fy = -ref_eval(&r, r.fy, as, gs, fz), mz = -ref_eval(&r, r.mz, as, gs, fz);
                worst = fmax(worst, fabs(o.fy - fy) / fmax(1.0, fabs(fy)));
                worst = fmax(worst, fabs(o.mz - mz) / fmax(1.0, fabs(mz)));
                CHECK_NEAR(o.mx, o.fy * fz / KY, 1e-9, 1e-13);
            }
    CHECK_NEAR(worst, 0, 1e-11, 0);
    printf("  interpolation: 180 points between the grid, max rel dev %.2e vs the reference Akima\n", worst);
    /* clamped beyond the table: 25 deg slip = 15 deg, 3000 lbf = 1900 lbf; 100 lbf scales 200's */
    {
        tire_input far = given(3000 * lbf, 0, -25 * deg, 12 * deg, 1), edge = given(1900 * lbf, 0, -15 * deg, 10 * deg, 1);
        tire_output of, oe;
        t.ops->eval_steady(t.model, &far, &of);
        t.ops->eval_steady(t.model, &edge, &oe);
        CHECK_NEAR(of.fy, oe.fy, 0, 0);
        CHECK_NEAR(of.mz, oe.mz, 0, 0);
        tire_input low = given(100 * lbf, 0, 5 * deg, 0, 1), at = given(200 * lbf, 0, 5 * deg, 0, 1);
        tire_output ol, oa;
        t.ops->eval_steady(t.model, &low, &ol);
        t.ops->eval_steady(t.model, &at, &oa);
        CHECK_NEAR(ol.fy, 0.5 * oa.fy, 1e-12, 1e-14);
        /* one value read off the seed's page: SAE slip -5 deg (ISO +5), camber 0, 200 lbf: 252.34 lbf */
        CHECK_NEAR(oa.fy, -252.34 * 4.448, 1e-9, 0);
    }
    tire_instance_free(&t);
}

/* ---- bad input ---- */
static int load_text(const char *name, const char *text, char *first, size_t n)
{
    diag_list d;
    diag_init(&d, NULL);
    teim_file *f = teim_read_buffer(name, text, strlen(text), &d);
    tire_instance t;
    int rc = tire_instance_load(f, &d, &t);
    first[0] = '\0';
    for (int k = 0; k < d.count; k++)
        if (d.items[k].severity == DIAG_ERROR) {
            snprintf(first, n, "%s:%d: %s", d.items[k].loc.file, d.items[k].loc.line, d.items[k].text);
            break;
        }
    if (rc == 0) tire_instance_free(&t);
    teim_free(f);
    diag_free(&d);
    return rc;
}

static void bad_input(void)
{
    static const char head[] =
        "[UNITS]\n LENGTH = 'mm'\n FORCE = 'newton'\n ANGLE = 'rad'\n[MODEL]\n PROPERTY_FILE_FORMAT = '5.2.1'\n"
        "%s"
        "[DIMENSION]\n UNLOADED_RADIUS = 310.0\n WIDTH = 195.0\n vertical_stiffness = 206.0\n vertical_damping = 2.06\n"
        " lateral_stiffness = 50\n cornering_stiffness_coefficient = 50\n Mu_Static = 0.95\n Mu_Dynamic = 0.75\n"
        " Mu_Static_Velocity = 3000\n Mu_Dynamic_Velocity = 6000\n%s";
    char text[4096], err[1024];
    snprintf(text, sizeof text, head, "", " LATERAL_FORCE_METHOD = EQUATION\n");
    CHECK(load_text("ok.tir", text, err, sizeof err) == 0);
    /* SLIP_ANGLE_DATA_LIST says 9 values but holds 8: the error is at line 21, the list's name */
    snprintf(text, sizeof text, head, "",
             " LATERAL_FORCE_METHOD = INTERPOLATION\n"
             " CAMBER_ANGLE_DATA_LIST\n 2 1.0 0.0 0.1\n"
             " SLIP_ANGLE_DATA_LIST\n 9 1.0 -0.2 -0.1 0.0 0.1 0.2 0.3 0.4 0.5\n");
    CHECK(load_text("list.tir", text, err, sizeof err) != 0);
    CHECK(strstr(err, "list.tir:21:") != NULL && strstr(err, "SLIP_ANGLE_DATA_LIST") != NULL);
    printf("  bad list: %s\n", err);
    /* a 5 x 2 x 2 grid with 19 lateral forces */
    snprintf(text, sizeof text, head, "",
             " LATERAL_FORCE_METHOD = INTERPOLATION\n"
             " CAMBER_ANGLE_DATA_LIST\n 2 1.0 0.0 0.1\n"
             " SLIP_ANGLE_DATA_LIST\n 5 1.0 -0.2 -0.1 0.0 0.1 0.2\n"
             " VERTICAL_FORCE_DATA_LIST\n 2 1.0 1000 3000\n"
             " LATERAL_FORCE_DATA_LIST\n 19 1.0\n 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19\n"
             " ALIGNING_TORQUE_DATA_LIST\n 20 1.0\n 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20\n");
    CHECK(load_text("grid.tir", text, err, sizeof err) != 0);
    CHECK(strstr(err, "grid.tir:25:") != NULL && strstr(err, "needs 20") != NULL);
    printf("  bad grid: %s\n", err);
    snprintf(text, sizeof text, head, "", " LATERAL_FORCE_METHOD = SPLINE\n");
    CHECK(load_text("method.tir", text, err, sizeof err) != 0);
    CHECK(strstr(err, "method.tir:18:") != NULL && strstr(err, "EQUATION or INTERPOLATION") != NULL);
    printf("  bad method: %s\n", err);
    snprintf(text, sizeof text, head, " USE_MODE = 7\n", "");
    CHECK(load_text("mode.tir", text, err, sizeof err) != 0);
    CHECK(strstr(err, "mode.tir:7:") != NULL && strstr(err, "USE_MODE") != NULL);
    printf("  bad mode: %s\n", err);
    /* relaxation modes need the relaxation lengths; with them the states' steady values give
       the steady forces */
    snprintf(text, sizeof text, head, " USE_MODE = 12\n", "");
    CHECK(load_text("relax.tir", text, err, sizeof err) != 0);
    CHECK(strstr(err, "RELAX_LENGTH_X") != NULL);
    snprintf(text, sizeof text, head, " USE_MODE = 12\n", " RELAX_LENGTH_X = 400\n RELAX_LENGTH_Y = 300\n");
    diag_list d;
    diag_init(&d, stderr);
    teim_file *f = teim_read_buffer("relax.tir", text, strlen(text), &d);
    tire_instance t;
    CHECK(tire_instance_load(f, &d, &t) == 0);
    if (t.ops) {
        CHECK(t.ops->nstates(t.model) == 2);
        tire_input in = given(4000, -1.2, 0.04, 0, TIRE_USE_MODE_FILE);
        double state[2] = {-in.vsx * 0.4 / in.vcx, in.vsy * 0.3 / in.vcx}, rate[2];
        tire_output ot, os;
        t.ops->eval_transient(t.model, &in, state, &ot, rate);
        t.ops->eval_steady(t.model, &in, &os);
        CHECK_NEAR(rate[0], 0, 1e-12, 0);
        CHECK_NEAR(rate[1], 0, 1e-12, 0);
        CHECK_NEAR(ot.fx, os.fx, 0, 1e-9);
        CHECK_NEAR(ot.fy, os.fy, 0, 1e-9);
        CHECK_NEAR(ot.mz, os.mz, 0, 1e-9);
        tire_instance_free(&t);
    }
    teim_free(f);
    diag_free(&d);
}

int main(void)
{
    equation_method();
    interpolation_method();
    bad_input();
    return check_finish("tire521");
}
