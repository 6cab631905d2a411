/* PAC MC, the motorcycle Magic Formula (tire/pacmc.c, pacmc_forces.c, pacmc_contact.c), on the
 * seed's example file (tests/data/tires/seed/pacmc_example.tir) against formulas written here
 * from the seed's PAC MC chapter, with the coefficients typed in from the file as printed.
 * Nothing of tire/ is called for a reference number.
 *  1. the pure lateral force (the slip-angle Magic Formula plus the camber Magic Formula,
 *     eq. 31-45), Fx at alpha = 0 (eq. 19-30, the rolling-resistance shift), Mz, Mx, My at
 *     kappa = 0, USE_MODE 4, at 2 loads x 7 slip angles x 5 inclinations up to 60 degrees:
 *     1e-9 relative;
 *  2. camber thrust at 45 degrees and zero slip against the zero-camber residue, and
 *     |Fy| <= mu_y Fz (mu_y written here, eq. 37) over slip-angle sweeps at 0, 20, 45, 60 deg;
 *  3. ISO signs at zero camber (alpha > 0 gives Fy < 0, kappa > 0 gives Fx > 0), the camber
 *     stiffness dFy/dgamma at zero slip equal to the explicit Kgamma (eq. 16, 43), and at
 *     gamma = 0 the single-term Magic Formula;
 *  4. the crown: a [SECTION_PROFILE_TABLE] of the parabola y = a x^2 (which the not-a-knot spline
 *     reproduces exactly) gives P where y' = tan(gamma), the loaded radius, the wheel-centre
 *     height, P - C and Re of the closed forms written here to 1e-9; a sampled circle gives the
 *     torus' s = rc sin(gamma) to the table's accuracy; with a penetration, Fz = Cz rho + Kz
 *     rho_dot cos(gamma) with rho the crown's normal penetration, and the slip from the crown's
 *     rolling radius;
 *  5. USE_MODE masks, the transient string's relaxation length (seed eq. 96) recovered from the
 *     state rates, and the gyroscopic couple (eq. 102). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tests/check.h"
#include "tire/tire_model.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static const char *source_dir(void)
{
    const char *s = getenv("ADMRUN_SOURCE_DIR");
    return s ? s : ".";
}

/* ---- the example's coefficients, as printed ---- */
static const double R0 = 0.322, FZ0 = 1475, CZ = 2e5, KZ = 50, LONGVL = 16.7;
static const double BREFF = 8.4, DREFF = 0.27, FREFF = 0.07;
static const double PCX1 = 1.7655, PDX1 = 1.2839, PDX2 = -0.0078226, PEX1 = 0.4743,
                    PEX2 = 9.3873e-005, PEX3 = 0.066154, PEX4 = 0.00011999, PKX1 = 25.383,
                    PKX2 = 1.0978, PKX3 = 0.19775, PVX1 = 2.1675e-005, PVX2 = 4.7461e-005;
static const double QSX1 = 0, QSX2 = 0.16056, QSX3 = 0.095298, QSY1 = 0.01;
static const double PCY1 = 1.1086, PCY2 = 0.66464, PDY1 = 1.3898, PDY2 = -0.0044718,
                    PDY3 = 0.21428, PEY1 = -0.80276, PEY2 = 0.89416, PEY5 = -2.8159,
                    PKY1 = -19.747, PKY2 = 1.3756, PKY3 = 1.3528, PKY4 = -1.2481, PKY5 = 0.3743,
                    PKY6 = -0.91343, PKY7 = 0.2907;
static const double RBX1 = 12.084, RBX3 = 2.1971e-009, RCX1 = 1.0648, REX1 = 0.0028793,
                    REX2 = -0.00037777;
static const double PTY1 = 0.75, PTY2 = 1, PTY3 = 0.6;
static const double QBZ1 = 9.246, QBZ2 = -1.4442, QBZ3 = -1.8323, QBZ5 = 0.15703, QBZ9 = 8.3146,
                    QCZ1 = 1.2813, QDZ1 = 0.063288, QDZ2 = -0.015642, QDZ4 = -0.45022,
                    QDZ8 = -0.08525, QDZ9 = -0.081035, QDZ10 = 0.030766, QDZ11 = 0.074309,
                    QEZ1 = -3.261, QEZ2 = 0.63036, SSZ2 = 0.0033657, SSZ3 = 0.16833,
                    SSZ4 = 0.017856;
/* TYRESIDE = 'SYMMETRIC' zeroes QDZ3 (and PEY3, PHY1, QHZ1, ... which the file has at 0). */

static double mf_arg(double B, double C, double E, double x)
{
    return C * atan(B * x - E * (B * x - atan(B * x)));
}

static double load_atan(double fz, double den) { return den > 0 ? atan(fz / (den * FZ0)) : PI / 2; }

static double ref_muy(double fz, double g)
{
    double dfz = (fz - FZ0) / FZ0;
    return PDY1 * exp(PDY2 * dfz) * (1 - PDY3 * g * g);
}

/* Fy0 (eq. 32) at load fz, slip angle a, inclination g. */
static double ref_fy0(double fz, double a, double g, double *kg_out)
{
    double dfz = (fz - FZ0) / FZ0;
    double Dy = ref_muy(fz, g) * fz, Cy = PCY1;
    double Ky = PKY1 * FZ0 * sin(PKY2 * load_atan(fz, PKY3 + PKY4 * g * g)) * (1 - PKY5 * g * g);
    double Ey = fmin(1.0, PEY1 + PEY2 * g * g);
    double By = Ky / (Cy * Dy);
    double Cg = PCY2, Kg = (PKY6 + PKY7 * dfz) * fz, Eg = fmin(1.0, PEY5), Bg = Kg / (Cg * Dy);
    if (kg_out) *kg_out = Kg;
    return Dy * sin(mf_arg(By, Cy, Ey, a) + mf_arg(Bg, Cg, Eg, g));
}

/* Fx0 (eq. 20) at kappa k (camber does not enter: PDX3 = 0), rolling forwards. */
static double ref_fx0(double fz, double k)
{
    double dfz = (fz - FZ0) / FZ0;
    double Dx = (PDX1 + PDX2 * dfz) * fz, Cx = PCX1;
    double Kx = fz * (PKX1 + PKX2 * dfz) * exp(PKX3 * dfz);
    double SVx = fz * (PVX1 + PVX2 * dfz);
    double SHx = -(QSY1 * fz + SVx) / Kx;
    double kx = k + SHx;
    double Ex = fmin(1.0, (PEX1 + PEX2 * dfz + PEX3 * dfz * dfz) * (1 - PEX4 * (kx < 0 ? -1 : 1)));
    return Dx * sin(mf_arg(Kx / (Cx * Dx), Cx, Ex, kx)) + SVx;
}

/* Mz at kappa = 0 (eq. 82-89 with kappa = 0: alpha_eq = alpha; the trail on Fy0(gamma = 0)). */
static double ref_mz(double fz, double a, double g, double fx, double fy)
{
    double dfz = (fz - FZ0) / FZ0;
    double Bt = (QBZ1 + QBZ2 * dfz + QBZ3 * dfz * dfz) * (1 + QBZ5 * fabs(g));
    double Dt = fz * (QDZ1 + QDZ2 * dfz) * (1 + QDZ4 * g * g) * R0 / FZ0;
    double Et = fmin(1.0, QEZ1 + QEZ2 * dfz);
    double t = Dt * cos(mf_arg(Bt, QCZ1, Et, a)) * cos(a);
    double Dr = fz * ((QDZ8 + QDZ9 * dfz) * g + (QDZ10 + QDZ11 * dfz) * g * fabs(g)) * R0;
    double Mzr = Dr * cos(atan(QBZ9 * a)) * cos(a);
    double s = R0 * (SSZ2 * fy / FZ0 + (SSZ3 + SSZ4 * dfz) * g);
    return -t * ref_fy0(fz, a, 0.0, NULL) + Mzr + s * fx;
}

/* ---- helpers ---- */
static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) n = 0;
    if (s) s[n] = 0;
    fclose(f);
    return s;
}

static char example_path[1024];

/* The example with the first `from` replaced by `to` (when from is not NULL) and `extra`
 * appended, written to a file of this process; returns its path. */
static const char *variant_edit(const char *name, const char *from, const char *to,
                                const char *extra)
{
    static char path[4][512];
    static int next;
    char *p = path[next++ % 4];
    const char *tmp = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    snprintf(p, 512, "%s/pacmc_%ld_%s.tir", tmp, (long)getpid(), name);
    char *text = read_text(example_path);
    FILE *f = fopen(p, "w");
    if (f && text) {
        char *at = from ? strstr(text, from) : NULL;
        if (at) {
            fwrite(text, 1, (size_t)(at - text), f);
            fputs(to, f);
            fputs(at + strlen(from), f);
        } else {
            fputs(text, f);
        }
        fputs(extra, f);
    }
    if (f) fclose(f);
    free(text);
    return p;
}

static const char *variant(const char *name, const char *extra)
{
    return variant_edit(name, NULL, NULL, extra);
}

static int load(const char *path, tire_instance *t)
{
    diag_list d;
    diag_init(&d, NULL);
    int rc = tire_instance_load_file(path, &d, t);
    if (rc != 0) diag_print_all(stderr, &d);
    diag_free(&d);
    return rc;
}

static tire_input given(double fz, double kappa, double alpha, double gamma)
{
    tire_input in;
    memset(&in, 0, sizeof in);
    in.vertical = TIRE_FZ_GIVEN;
    in.fz = fz;
    in.kappa = kappa;
    in.alpha = alpha;
    in.gamma = gamma;
    in.vcx = LONGVL;
    in.omega = LONGVL / R0;
    in.mu_road = 1.0;
    in.time = INFINITY;
    in.use_mode = TIRE_USE_MODE_FILE;
    return in;
}

static double channel(const tire_instance *t, const tire_output *o, const char *name)
{
    for (int i = 0; t->ops->channel_names[i]; i++)
        if (strcmp(t->ops->channel_names[i], name) == 0) return o->channel[i];
    fprintf(stderr, "no channel %s\n", name);
    return NAN;
}

static tire_output eval(const tire_instance *t, tire_input in)
{
    tire_output o;
    CHECK(t->ops->eval_steady(t->model, &in, &o) == 0);
    return o;
}

/* 1 */
static void test_forces_against_seed(const tire_instance *t)
{
    const double loads[2] = {FZ0, 2200};
    const double alphas[7] = {-12 * DEG, -4 * DEG, -0.5 * DEG, 0, 1 * DEG, 5 * DEG, 15 * DEG};
    const double gammas[5] = {0, 10 * DEG, 30 * DEG, -45 * DEG, 60 * DEG};
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 7; j++)
            for (int k = 0; k < 5; k++) {
                double fz = loads[i], a = alphas[j], g = gammas[k];
                tire_output o = eval(t, given(fz, 0, a, g));
                double fy = ref_fy0(fz, a, g, NULL);
                /* Fx = Gxa(alpha) Fx0 (eq. 62-70 at kappa = 0, RHX1 = 0: Gxa's denominator 1) */
                double dfz = (fz - FZ0) / FZ0, Bxa = RBX1 + RBX3 * g * g;
                double Exa = fmin(1.0, REX1 + REX2 * dfz);
                double fx = cos(mf_arg(Bxa, RCX1, Exa, a)) * ref_fx0(fz, 0.0);
                CHECK_NEAR(o.fy, fy, 1e-9 * fz, 1e-9);
                CHECK_NEAR(o.fx, fx, 1e-9 * fz, 1e-9);
                CHECK_NEAR(o.mz, ref_mz(fz, a, g, fx, fy), 1e-9 * fz * R0, 1e-9);
                CHECK_NEAR(o.mx, R0 * fz * (QSX1 - QSX2 * g + QSX3 * fy / FZ0), 1e-9 * fz * R0, 1e-9);
                CHECK_NEAR(o.my, -R0 * fz * QSY1, 1e-12, 1e-9);
                CHECK_NEAR(channel(t, &o, "muy"), ref_muy(fz, g), 0, 1e-12);
            }
    /* Fx in pure longitudinal slip (alpha = 0: the weighting Gxa is 1) */
    const double kappas[6] = {-0.5, -0.05, 0, 0.002, 0.05, 0.4};
    for (int j = 0; j < 6; j++) {
        tire_output o = eval(t, given(FZ0, kappas[j], 0, 0));
        CHECK_NEAR(o.fx, ref_fx0(FZ0, kappas[j]), 1e-9 * FZ0, 1e-9);
    }
    /* the rolling resistance as a force: Fx(kappa = 0) ~ -QSY1 Fz (eq. 29, linearised) */
    CHECK_NEAR(eval(t, given(FZ0, 0, 0, 0)).fx, -QSY1 * FZ0, 0.01 * QSY1 * FZ0, 0);
}

/* 2 */
static void test_camber_thrust_and_friction(const tire_instance *t)
{
    tire_output lean = eval(t, given(FZ0, 0, 0, 45 * DEG));
    tire_output upright = eval(t, given(FZ0, 0, 0, 0));
    double thrust = fabs(lean.fy), residue = fabs(upright.fy);
    printf("camber thrust at 45 deg, alpha = 0: |Fy| = %.6g N = %.4f Fz; residue at 0 deg: %.3g N"
           " (ratio %s)\n", thrust, thrust / FZ0, residue,
           residue > 0 ? "finite" : "infinite: the SYMMETRIC file has no ply-steer or conicity");
    CHECK(thrust > 0.6 * FZ0);
    CHECK(residue <= 1e-9 * thrust);
    CHECK_NEAR(lean.fy, ref_fy0(FZ0, 0, 45 * DEG, NULL), 0, 1e-9);
    const double gammas[4] = {0, 20 * DEG, 45 * DEG, 60 * DEG};
    const double loads[2] = {600, FZ0};
    for (int k = 0; k < 4; k++)
        for (int i = 0; i < 2; i++) {
            double bound = ref_muy(loads[i], gammas[k]) * loads[i], peak = 0;
            int within = 1;
            for (int a = -89; a <= 89; a++) {
                tire_output o = eval(t, given(loads[i], 0, a * DEG, gammas[k]));
                if (!(fabs(o.fy) <= bound * (1 + 1e-12))) within = 0;
                peak = fmax(peak, fabs(o.fy));
            }
            CHECK(within);
            CHECK(peak > 0.9 * bound); /* the sweep reaches the friction limit */
        }
}

/* 3 */
static void test_signs_and_small_camber(const tire_instance *t)
{
    int ok_fy = 1, ok_fx = 1;
    for (int a = 1; a <= 80; a++)
        if (!(eval(t, given(FZ0, 0, a * DEG, 0)).fy < 0)) ok_fy = 0;
    for (int k = 1; k <= 100; k++) {
        if (!(eval(t, given(FZ0, 0.01 * k, 0, 0)).fx > 0)) ok_fx = 0;
        if (!(eval(t, given(FZ0, -0.01 * k, 0, 0)).fx < 0)) ok_fx = 0;
    }
    CHECK(ok_fy);
    CHECK(ok_fx);
    const double loads[2] = {900, 2000};
    for (int i = 0; i < 2; i++) {
        double fz = loads[i], kg, h = 1e-6;
        ref_fy0(fz, 0, 0, &kg);
        double slope = (eval(t, given(fz, 0, 0, h)).fy - eval(t, given(fz, 0, 0, -h)).fy) / (2 * h);
        CHECK_NEAR(slope, kg, 0, 1e-7);
        tire_output o = eval(t, given(fz, 0, 0, 0));
        CHECK_NEAR(channel(t, &o, "kyg"), kg, 0, 1e-12);
        /* small camber: the linear camber thrust Kgamma gamma */
        double g = 0.1 * DEG;
        CHECK_NEAR(eval(t, given(fz, 0, 0, g)).fy, kg * g, 0, 2e-3);
        /* gamma = 0: the one-term Magic Formula of the slip angle */
        for (int a = -10; a <= 10; a += 4) {
            double dfz = (fz - FZ0) / FZ0, Dy = ref_muy(fz, 0) * fz;
            double Ky = PKY1 * FZ0 * sin(PKY2 * atan(fz / (PKY3 * FZ0)));
            double mf = Dy * sin(PCY1 * atan(Ky / (PCY1 * Dy) * a * DEG -
                                             PEY1 * (Ky / (PCY1 * Dy) * a * DEG -
                                                     atan(Ky / (PCY1 * Dy) * a * DEG))));
            (void)dfz;
            CHECK_NEAR(eval(t, given(fz, 0, a * DEG, 0)).fy, mf, 1e-9 * fz, 1e-12);
        }
    }
}

/* 4 */
static void check_crown_closed_form(const tire_instance *t, double a, double gamma, double fz)
{
    tire_output o = eval(t, given(fz, 0, 0, gamma));
    double g = fabs(gamma), sg = gamma < 0 ? -1 : 1;
    double s = tan(g) / (2 * a), drop = a * s * s;
    double depth = s * sin(g) + (R0 - drop) * cos(g);
    double rho = fz / CZ, h = depth - rho;
    double y_foot = sg * (s * cos(g) - (R0 - drop) * sin(g));
    double contact_y = y_foot + h * tan(gamma);
    double rl = sqrt(y_foot * y_foot + h * h);
    double rho_fz0 = FZ0 / CZ, rd = rho / rho_fz0;
    double re = R0 - drop - rho_fz0 * (DREFF * atan(BREFF * rd) + FREFF * rd);
    CHECK_NEAR(channel(t, &o, "crown_s"), sg * s, 1e-15, 1e-9);
    CHECK_NEAR(channel(t, &o, "rho"), rho, 0, 1e-9);
    CHECK_NEAR(channel(t, &o, "height"), h, 0, 1e-9);
    CHECK_NEAR(channel(t, &o, "contact_y"), contact_y, 1e-15, 1e-9);
    CHECK_NEAR(o.rl, rl, 0, 1e-9);
    CHECK_NEAR(o.re, re, 0, 1e-9);
    CHECK_NEAR(o.mx, R0 * fz * (-QSX2 * gamma + QSX3 * o.fy / FZ0) + contact_y * fz, 1e-9 * fz * R0,
               1e-9);
}

static void test_crown(void)
{
    /* the parabola y = 10 x^2 to the tread's edge at 90 mm (slope tan(60.1 deg) there) */
    const double a = 10.0;
    char table[2048] = "[SECTION_PROFILE_TABLE]\n{x y}\n";
    for (int i = 0; i <= 9; i++) {
        double x = 0.01 * i;
        size_t n = strlen(table);
        snprintf(table + n, sizeof table - n, "%.17g %.17g\n", x, a * x * x);
    }
    tire_instance t = {0};
    if (load(variant("parabola", table), &t) != 0) {
        CHECK(!"the parabola's profile table loads");
        return;
    }
    const double gammas[5] = {5 * DEG, 20 * DEG, 45 * DEG, -45 * DEG, 59 * DEG};
    for (int k = 0; k < 5; k++) {
        check_crown_closed_form(&t, a, gammas[k], FZ0);
        check_crown_closed_form(&t, a, gammas[k], 2500);
    }
    /* upright the crown is the disc */
    tire_output up = eval(&t, given(FZ0, 0, 0, 0));
    CHECK_NEAR(up.rl, R0 - FZ0 / CZ, 0, 1e-12);
    CHECK_NEAR(channel(&t, &up, "contact_y"), 0, 1e-15, 0);
    /* past the edge's slope (tan(60.1 deg)): P stays at the edge, x = 90 mm */
    tire_output past = eval(&t, given(FZ0, 0, 0, 62 * DEG));
    CHECK_NEAR(channel(&t, &past, "crown_s"), 0.09, 1e-15, 1e-12);

    /* with a penetration: the wheel centre h above the road at 45 degrees; the STI's radial
       penetration of the disc is R0 - h / cos(gamma) */
    double g = 45 * DEG, s = tan(g) / (2 * a), drop = a * s * s;
    double depth = s * sin(g) + (R0 - drop) * cos(g), h = depth - 0.006;
    tire_input in = given(0, 0, 0, g);
    in.vertical = TIRE_FZ_FROM_PENETRATION;
    in.rho = R0 - h / cos(g);
    in.rho_dot = 0.02;
    in.omega = 50.0;
    in.vcx = 14.0;
    in.vsx = in.vcx - in.omega * 0.3; /* the STI's (upright) Re: replaced by the crown's */
    in.kappa = -in.vsx / in.vcx;
    tire_output o = eval(&t, in);
    CHECK(in.rho < 0.0); /* the disc would not touch: the crown does */
    CHECK_NEAR(o.fz, CZ * 0.006 + KZ * 0.02 * cos(g), 0, 1e-9);
    CHECK_NEAR(channel(&t, &o, "height"), h, 0, 1e-9);
    double rho_fz0 = FZ0 / CZ, rd = 0.006 / rho_fz0;
    double re = R0 - drop - rho_fz0 * (DREFF * atan(BREFF * rd) + FREFF * rd);
    CHECK_NEAR(o.re, re, 0, 1e-9);
    tire_input same = given(o.fz, -(in.vcx - in.omega * re) / in.vcx, 0, g);
    same.omega = in.omega;
    same.vcx = in.vcx;
    CHECK_NEAR(o.fx, eval(&t, same).fx, 1e-9, 1e-9);
    tire_instance_free(&t);

    /* a sampled circular crown of radius 90 mm (to 0.9 rc): the torus, s = rc sin(gamma),
       P - C = (rc - rho) tan(gamma), to the spline's accuracy over 60 rows */
    const double rc = 0.09;
    char circle[8192] = "[SECTION_PROFILE_TABLE]\n{x y}\n";
    for (int i = 0; i < 60; i++) {
        double x = 0.9 * rc * i / 59.0;
        size_t n = strlen(circle);
        snprintf(circle + n, sizeof circle - n, "%.17g %.17g\n", x, rc - sqrt(rc * rc - x * x));
    }
    if (load(variant("circle", circle), &t) != 0) {
        CHECK(!"the circle's profile table loads");
        return;
    }
    for (int k = 1; k <= 4; k++) {
        double gk = 15 * k * DEG;
        tire_output oc = eval(&t, given(FZ0, 0, 0, gk));
        double rho = FZ0 / CZ;
        CHECK_NEAR(channel(&t, &oc, "crown_s"), rc * sin(gk), 0, 1e-4);
        CHECK_NEAR(channel(&t, &oc, "height"), rc + (R0 - rc) * cos(gk) - rho, 1e-8, 0);
        CHECK_NEAR(channel(&t, &oc, "contact_y"), (rc - rho) * tan(gk), 1e-6, 0);
    }
    tire_instance_free(&t);
}

/* 5 */
static void test_modes_and_transient(const tire_instance *t)
{
    tire_input in = given(FZ0, 0.05, 3 * DEG, 30 * DEG);
    in.use_mode = 2;
    tire_output o2 = eval(t, in);
    CHECK(o2.fx == 0 && o2.my == 0 && o2.fy != 0 && o2.mz != 0);
    in.use_mode = 1;
    tire_output o1 = eval(t, in);
    CHECK(o1.fy == 0 && o1.mz == 0 && o1.mx == 0 && o1.fx != 0);
    in.use_mode = 5; /* turn slip: not a PAC MC mode */
    tire_output o5;
    CHECK(t->ops->eval_steady(t->model, &in, &o5) == -1);
    in.use_mode = -4; /* mirrored: the symmetric tire's Fy at (-alpha, -gamma) reversed */
    tire_output om = eval(t, in);
    in.use_mode = 4;
    in.alpha = -in.alpha;
    in.gamma = -in.gamma;
    tire_output on = eval(t, in);
    CHECK_NEAR(om.fy, -on.fy, 1e-9, 1e-12);

    /* the string (USE_MODE 14, the file's): sigma_alpha from the state rate,
       dv/dt = vsy - |Vcx| v / sigma_alpha */
    CHECK(t->ops->nstates(t->model) == 2);
    const double gammas[3] = {0, 20 * DEG, 45 * DEG};
    for (int k = 0; k < 3; k++) {
        double g = gammas[k], state[2] = {0.0, 0.004}, rate[2];
        tire_input ti = given(FZ0, 0, 0, g);
        ti.vsy = 0.5;
        ti.vsx = 0;
        tire_output ot;
        CHECK(t->ops->eval_transient(t->model, &ti, state, &ot, rate) == 0);
        double sigma = fabs(ti.vcx) * state[1] / (ti.vsy - rate[1]);
        double den = PTY3 + PKY4 * g * g;
        double want = PTY1 * sin(PTY2 * load_atan(FZ0, den)) * (1 - PKY5 * g * g) * R0;
        CHECK_NEAR(sigma, want, 0, 1e-9);
        /* the lagged slip angle atan(v / sigma) drives the forces */
        CHECK_NEAR(ot.fy, ref_fy0(FZ0, atan(state[1] / want), g, NULL), 1e-9 * FZ0, 1e-9);
    }
}

static void test_gyroscopic(void)
{
    /* the example with QTZ1 = 1, MBELT = 2 kg */
    const char *path = variant_edit("gyro", "QTZ1 = 0 $Gyroscopic torque constant\nMBELT = 0",
                                    "QTZ1 = 1\nMBELT = 2", "");
    tire_instance t = {0}, base = {0};
    if (load(path, &t) != 0 || load(example_path, &base) != 0) {
        CHECK(!"the gyroscopic variant loads");
        return;
    }
    double state[2] = {0, 0.004}, rate[2], rate0[2];
    tire_input in = given(FZ0, 0, 0, 0);
    in.vsy = 0.8;
    tire_output o, o0;
    CHECK(t.ops->eval_transient(t.model, &in, state, &o, rate) == 0);
    CHECK(base.ops->eval_transient(base.model, &in, state, &o0, rate0) == 0);
    double sigma = PTY1 * sin(PTY2 * atan(1.0 / PTY3)) * R0;
    double alpha = atan(state[1] / sigma);
    double want = 1.0 * 2.0 * in.omega * o.re * rate[1] * cos(atan(QBZ9 * alpha));
    CHECK(fabs(want) > 1e-3);
    CHECK_NEAR(o.mz - o0.mz, want, 1e-9, 1e-9);
    tire_instance_free(&t);
    tire_instance_free(&base);
}

int main(void)
{
    snprintf(example_path, sizeof example_path, "%s/tests/data/tires/seed/pacmc_example.tir",
             source_dir());
    tire_instance t = {0};
    if (load(example_path, &t) != 0) {
        CHECK(!"the seed's PAC MC example loads");
        return check_finish("test_pacmc");
    }
    CHECK_STR(t.ops->name, "PAC_MC");
    test_forces_against_seed(&t);
    test_camber_thrust_and_friction(&t);
    test_signs_and_small_camber(&t);
    test_modes_and_transient(&t);
    tire_instance_free(&t);
    test_crown();
    test_gyroscopic();
    char path[600];
    const char *tmp = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    const char *names[3] = {"parabola", "circle", "gyro"};
    for (int i = 0; i < 3; i++) {
        snprintf(path, sizeof path, "%s/pacmc_%ld_%s.tir", tmp, (long)getpid(), names[i]);
        remove(path);
    }
    return check_finish("test_pacmc");
}
