/* PAC2002 / MF 5.2 combined-slip evaluation (tire/mf52_forces.c, USE_MODE 4, weighting functions)
 * against a straightforward transcription of the equations of tire-models.md §3 written out
 * below, over a grid of kappa x alpha x gamma x Fz, to 1e-12 relative.
 *
 * Why this test exists: tire/mf52_forces.c is written for speed (the load and camber terms once
 * per evaluation, cos(atan x) as 1/sqrt(1 + x^2), sin(2 atan u) as 2u/(1 + u^2), ...).  Every
 * such rewrite must leave the result where the textbook form puts it, up to round-off.  The transcription here evaluates each equation as printed, with
 * libm for every atan/sin/cos/tan/exp/pow, no shared terms.
 *
 * Conventions the transcription takes from tire/mf52_forces.c (each is documented there and
 * checked against MFeval / the Python reference in test_mf52_vs_reference.c): B = K/(C D) without
 * eps; alpha* = alpha, gamma* = gamma; MF 5.2 camber scaling gamma_x,y,z = gamma LGAX,Y,Z; the
 * residual moment carries cos(alpha) once; t(alpha_t,eq) without TNO's empirical LFZO; F'y = Fy -
 * SVyk; Mx with the TNO terms QSX4-QSX14; My by eq. 89 with the sign that opposes rolling.
 *
 * Two parameter sets: the MFeval MF 5.2 example file as it is, and the PAC2002 test file with every
 * scaling factor away from 1 and the optional terms (QBZ10, QSX4-14, QSY2-4) switched on, at a road
 * friction of 0.85, so that no term is multiplied by an exact 0 or 1. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "tests/check.h"
#include "tire/mf52_forces.h"

static const double pi = 3.14159265358979323846;

#define V(name) (p->v[MF52_##name])

static double sgn(double x) { return x < 0.0 ? -1.0 : 1.0; }
static double cap1(double e) { return e > 1.0 ? 1.0 : e; }

typedef struct ref_out {
    double Fx, Fy, Mz, Mx, My, Fx0, Fy0, Mz0, t, Mzr, s, Kxk, Kya, Gxa, Gyk, SVyk;
} ref_out;

/* tire-models.md §3.1-3.7 as printed (MF 5.2 branch), combined slip by weighting functions. */
static ref_out transcription(const mf52_params *p, double Fz, double kappa, double alpha,
                             double gamma, double Vcx, double mu_road)
{
    ref_out r;
    double Fz0 = V(FNOMIN), R0 = V(UNLOADED_RADIUS);
    double Fz0p = V(LFZO) * Fz0;                                           /* 4.E1 */
    double dfz = (Fz - Fz0p) / Fz0p;                                       /* 4.E2a */
    double LMUX = V(LMUX) * mu_road, LMUY = V(LMUY) * mu_road;
    double gx = gamma * V(LGAX), gy = gamma * V(LGAY), gz = gamma * V(LGAZ);

    /* 3.2 pure longitudinal */
    double Cx = V(PCX1) * V(LCX);
    double mux = (V(PDX1) + V(PDX2) * dfz) * (1.0 - V(PDX3) * pow(gx, 2)) * LMUX;
    double Dx = mux * Fz;
    double Kxk = Fz * (V(PKX1) + V(PKX2) * dfz) * exp(V(PKX3) * dfz) * V(LKX);
    double Bx = Kxk / (Cx * Dx);
    double SHx = (V(PHX1) + V(PHX2) * dfz) * V(LHX);
    double SVx = Fz * (V(PVX1) + V(PVX2) * dfz) * V(LVX) * LMUX;
    double kx = kappa + SHx;
    double Ex = cap1((V(PEX1) + V(PEX2) * dfz + V(PEX3) * pow(dfz, 2)) * (1.0 - V(PEX4) * sgn(kx)) *
                     V(LEX));
    double Fx0 = Dx * sin(Cx * atan(Bx * kx - Ex * (Bx * kx - atan(Bx * kx)))) + SVx;

    /* 3.3 pure lateral, PKY4 = 2 */
    double Kya = V(PKY1) * Fz0p * sin(2.0 * atan(Fz / (V(PKY2) * Fz0p))) * (1.0 - V(PKY3) * fabs(gy)) *
                 V(LKY);
    double SHy = (V(PHY1) + V(PHY2) * dfz) * V(LHY) + V(PHY3) * gy;
    double SVy = Fz * ((V(PVY1) + V(PVY2) * dfz) * V(LVY) + (V(PVY3) + V(PVY4) * dfz) * gy) * LMUY;
    double ay = alpha + SHy;
    double Cy = V(PCY1) * V(LCY);
    double muy = (V(PDY1) + V(PDY2) * dfz) * (1.0 - V(PDY3) * pow(gy, 2)) * LMUY;
    double Dy = muy * Fz;
    double Ey = cap1((V(PEY1) + V(PEY2) * dfz) * (1.0 - (V(PEY3) + V(PEY4) * gy) * sgn(ay)) * V(LEY));
    double By = Kya / (Cy * Dy);
    double Fy0 = Dy * sin(Cy * atan(By * ay - Ey * (By * ay - atan(By * ay)))) + SVy;

    /* 3.4 pure aligning moment */
    double SHt = V(QHZ1) + V(QHZ2) * dfz + (V(QHZ3) + V(QHZ4) * dfz) * gz;
    double SHf = SHy + SVy / Kya;
    double ar = alpha + SHf, at = alpha + SHt;
    double Bt = (V(QBZ1) + V(QBZ2) * dfz + V(QBZ3) * pow(dfz, 2)) *
                (1.0 + V(QBZ4) * gz + V(QBZ5) * fabs(gz)) * V(LKY) / LMUY;
    double Ct = V(QCZ1);
    double Dt = (V(QDZ1) + V(QDZ2) * dfz) * (1.0 + V(QDZ3) * gz + V(QDZ4) * pow(gz, 2)) * Fz *
                (R0 / Fz0p) * V(LTR);
    double Et = cap1((V(QEZ1) + V(QEZ2) * dfz + V(QEZ3) * pow(dfz, 2)) *
                     (1.0 + (V(QEZ4) + V(QEZ5) * gz) * (2.0 / pi) * atan(Bt * Ct * at)));
    double t0 = Dt * cos(Ct * atan(Bt * at - Et * (Bt * at - atan(Bt * at)))) * cos(alpha);
    double Br = V(QBZ9) * V(LKY) / LMUY + V(QBZ10) * By * Cy;
    double Dr = Fz * R0 * ((V(QDZ6) + V(QDZ7) * dfz) * V(LRES) + (V(QDZ8) + V(QDZ9) * dfz) * gz) * LMUY;
    double Mzr0 = Dr * cos(atan(Br * ar)) * cos(alpha);
    double Mz0 = -t0 * Fy0 + Mzr0;

    /* 3.5 combined slip */
    double Cxa = V(RCX1), Exa = cap1(V(REX1) + V(REX2) * dfz), SHxa = V(RHX1);
    double Bxa = V(RBX1) * cos(atan(V(RBX2) * kappa)) * V(LXAL);
    double as = alpha + SHxa;
    double Gxa0 = cos(Cxa * atan(Bxa * SHxa - Exa * (Bxa * SHxa - atan(Bxa * SHxa))));
    double Gxa = cos(Cxa * atan(Bxa * as - Exa * (Bxa * as - atan(Bxa * as)))) / Gxa0;
    double Fx = Gxa * Fx0;
    double DVyk = muy * Fz * (V(RVY1) + V(RVY2) * dfz + V(RVY3) * gamma) * cos(atan(V(RVY4) * alpha));
    double SVyk = DVyk * sin(V(RVY5) * atan(V(RVY6) * kappa)) * V(LVYKA);
    double SHyk = V(RHY1) + V(RHY2) * dfz, Eyk = cap1(V(REY1) + V(REY2) * dfz), Cyk = V(RCY1);
    double Byk = V(RBY1) * cos(atan(V(RBY2) * (alpha - V(RBY3)))) * V(LYKA);
    double ks = kappa + SHyk;
    double Gyk0 = cos(Cyk * atan(Byk * SHyk - Eyk * (Byk * SHyk - atan(Byk * SHyk))));
    double Gyk = cos(Cyk * atan(Byk * ks - Eyk * (Byk * ks - atan(Byk * ks)))) / Gyk0;
    double Fy = Gyk * Fy0 + SVyk;
    double kk = pow(Kxk / Kya, 2) * pow(kappa, 2);
    double ar_eq = atan(sqrt(pow(tan(ar), 2) + kk)) * sgn(ar);
    double at_eq = atan(sqrt(pow(tan(at), 2) + kk)) * sgn(at);
    double s = R0 * (V(SSZ1) + V(SSZ2) * (Fy / Fz0) + (V(SSZ3) + V(SSZ4) * dfz) * gz) * V(LS);
    double Mzr = Dr * cos(atan(Br * ar_eq)) * cos(alpha);
    double t = Dt * cos(Ct * atan(Bt * at_eq - Et * (Bt * at_eq - atan(Bt * at_eq)))) * cos(alpha);
    double Mz = -t * (Fy - SVyk) + Mzr + s * Fx;

    /* 3.6 overturning moment (TNO form) */
    double Mx = R0 * Fz * V(LMX) *
                    (V(QSX1) * V(LVMX) - V(QSX2) * gamma + V(QSX3) * Fy / Fz0 +
                     V(QSX4) * cos(V(QSX5) * atan(pow(V(QSX6) * Fz / Fz0, 2))) *
                         sin(V(QSX7) * gamma + V(QSX8) * atan(V(QSX9) * Fy / Fz0)) +
                     V(QSX10) * atan(V(QSX11) * Fz / Fz0) * gamma) +
                R0 * V(LMX) * (Fy * (V(QSX13) + V(QSX14) * fabs(gamma)) - Fz * V(QSX12) * gamma * fabs(gamma));

    /* 3.7 rolling resistance */
    double v = Vcx / V(LONGVL);
    double My = -R0 * Fz * V(LMY) *
                (V(QSY1) + V(QSY2) * Fx / Fz0 + V(QSY3) * fabs(v) + V(QSY4) * pow(v, 4)) * sgn(Vcx);

    r.Fx = Fx, r.Fy = Fy, r.Mz = Mz, r.Mx = Mx, r.My = My;
    r.Fx0 = Fx0, r.Fy0 = Fy0, r.Mz0 = Mz0, r.t = t, r.Mzr = Mzr, r.s = s;
    r.Kxk = Kxk, r.Kya = Kya, r.Gxa = Gxa, r.Gyk = Gyk, r.SVyk = SVyk;
    return r;
}

static const char *source_dir(void)
{
    const char *s = getenv("ADMRUN_SOURCE_DIR");
    return s && *s ? s : ".";
}

static int load_rel(const char *rel, mf52_params *p)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", source_dir(), rel);
    diag_list d;
    diag_init(&d, NULL);
    int rc = mf52_load(path, p, &d);
    if (rc != 0 || d.errors) diag_print_all(stderr, &d);
    int errors = d.errors;
    diag_free(&d);
    return rc == 0 && errors == 0;
}

/* 1e-12 relative to the value, or to a floor (1e-6 of the load as a force, times R0 as a moment,
 * 1e-6 for a factor) where a channel crosses zero on the grid and its own size is no scale. */
static int near(double got, double want, double floor)
{
    double scale = fabs(want) > floor ? fabs(want) : floor;
    return fabs(got - want) <= 1e-12 * scale;
}

static double worst; /* largest |got - want| / scale seen, printed for the record */

static void compare(const char *what, const char *name, double got, double want, double floor,
                    double Fz, double kappa, double alpha, double gamma)
{
    double scale = fabs(want) > floor ? fabs(want) : floor;
    double e = fabs(got - want) / scale;
    if (e > worst || isnan(e)) worst = isnan(e) ? INFINITY : e;
    check_count_++;
    if (!near(got, want, floor) || isnan(got)) {
        check_failures_++;
        fprintf(stderr, "%s: %s = %.17g, transcription %.17g (rel %.3g) at Fz %g kappa %g alpha %g "
                "gamma %g\n", what, name, got, want, e, Fz, kappa, alpha, gamma);
    }
}

static void sweep(const char *what, const mf52_params *p, double mu_road)
{
    double Fz0 = p->v[MF52_FNOMIN], R0 = p->v[MF52_UNLOADED_RADIUS];
    static const double kappas[] = {-0.4, -0.15, -0.06, -0.02, 0.0, 0.01, 0.04, 0.1, 0.3};
    static const double alphas[] = {-0.3, -0.12, -0.05, -0.01, 0.0, 0.008, 0.03, 0.09, 0.25};
    static const double gammas[] = {-0.04, 0.0, 0.02, 0.07};
    static const double loads[] = {0.35, 0.7, 1.0, 1.3, 1.8};
    int n = 0;
    for (size_t iz = 0; iz < sizeof loads / sizeof loads[0]; iz++)
        for (size_t ig = 0; ig < sizeof gammas / sizeof gammas[0]; ig++)
            for (size_t ia = 0; ia < sizeof alphas / sizeof alphas[0]; ia++)
                for (size_t ik = 0; ik < sizeof kappas / sizeof kappas[0]; ik++) {
                    double Fz = loads[iz] * Fz0, k = kappas[ik], a = alphas[ia], g = gammas[ig];
                    mf52_inputs in;
                    mf52_inputs_init(p, &in, Fz, k, a, g);
                    in.mu_road = mu_road;
                    in.override_use_mode = 1;
                    in.use_mode = 4;
                    mf52_outputs o;
                    mf52_steady(p, &in, &o);
                    CHECK(o.clamped == 0 && o.mirrored == 0);
                    ref_out r = transcription(p, Fz, k, a, g, in.Vcx, mu_road);
                    double ff = 1e-6 * Fz, fm = 1e-6 * Fz * R0;
#define CMP(ch, floor) compare(what, #ch, o.ch, r.ch, floor, Fz, k, a, g)
                    CMP(Fx, ff);
                    CMP(Fy, ff);
                    CMP(Mz, fm);
                    CMP(Mx, fm);
                    CMP(My, fm);
                    CMP(Fx0, ff);
                    CMP(Fy0, ff);
                    CMP(Mz0, fm);
                    CMP(t, 1e-6 * R0);
                    CMP(Mzr, fm);
                    CMP(s, 1e-6 * R0);
                    CMP(Kxk, ff);
                    CMP(Kya, ff);
                    CMP(Gxa, 1e-6);
                    CMP(Gyk, 1e-6);
                    CMP(SVyk, ff);
#undef CMP
                    n++;
                }
    printf("%s: %d points, largest relative difference %.3g\n", what, n, worst);
}

int main(void)
{
    mf52_params p;
    if (!load_rel("tests/data/tires/reference-set/mfeval_MagicFormula52_Paramerters.tir", &p)) return 1;
    CHECK(p.combined_weighting && !p.old_rolling_resistance && !p.mf6);
    worst = 0.0;
    sweep("MFeval MF 5.2 file", &p, 1.0);

    if (!load_rel("tests/data/tires/reference-set/chrono_hmmwv_pactest_pac2002_235_60R16.tir", &p))
        return 1;
    CHECK(p.combined_weighting && !p.old_rolling_resistance && !p.mf6);
    /* every scaling factor off 1 (a different value each) and the optional terms on */
    static const int scales[] = {MF52_LFZO, MF52_LCX,  MF52_LMUX, MF52_LEX,  MF52_LKX,  MF52_LHX,
                                 MF52_LVX,  MF52_LGAX, MF52_LCY,  MF52_LMUY, MF52_LEY,  MF52_LKY,
                                 MF52_LHY,  MF52_LVY,  MF52_LGAY, MF52_LTR,  MF52_LRES, MF52_LGAZ,
                                 MF52_LXAL, MF52_LYKA, MF52_LVYKA, MF52_LS,  MF52_LMX,  MF52_LVMX,
                                 MF52_LMY};
    for (size_t i = 0; i < sizeof scales / sizeof scales[0]; i++)
        p.v[scales[i]] *= 0.9 + 0.015 * (double)i;
    p.v[MF52_QBZ10] = 0.4;
    p.v[MF52_QSX1] = -0.004, p.v[MF52_QSX2] = 0.6, p.v[MF52_QSX3] = 0.03;
    p.v[MF52_QSX4] = 0.1, p.v[MF52_QSX5] = 1.3, p.v[MF52_QSX6] = 0.8, p.v[MF52_QSX7] = 0.6;
    p.v[MF52_QSX8] = 0.2, p.v[MF52_QSX9] = 1.1, p.v[MF52_QSX10] = 0.05, p.v[MF52_QSX11] = 2.0;
    p.v[MF52_QSX12] = 0.3, p.v[MF52_QSX13] = 0.01, p.v[MF52_QSX14] = 0.02;
    p.v[MF52_QSY2] = 0.002, p.v[MF52_QSY3] = 0.001, p.v[MF52_QSY4] = 0.0005;
    worst = 0.0;
    sweep("PAC2002 file, scaled, optional terms on", &p, 0.85);
    return check_finish("test_mf52_grid");
}
