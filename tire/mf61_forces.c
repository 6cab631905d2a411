/* MF-Tyre 6.1 / 6.2 steady-state forces and moments (files with FITTYP 61 or 62).
 *
 * The equations are the MF 6.1 set of Pacejka, "Tire and Vehicle Dynamics", 3rd ed. 2012,
 * §4.3.2 (4.Exx) with the corrections of Besselink, Schmeitz, Pacejka, VSD 48 (2010) (Axx) that
 * make it match TNO's solver, as collected in tire-models.md §3 and §5.  What differs from the
 * PAC2002 / MF 5.2 code of mf52_forces.c, and so lives here:
 *
 *   pressure   dpi = (p - p0)/p0 (p = INFLPRES or the caller's pressure, p0 = NOMPRES)
 *     Kxk  = Fz (PKX1 + PKX2 dfz) exp(PKX3 dfz) (1 + PPX1 dpi + PPX2 dpi^2) LKX          (4.E15)
 *     mux  = (PDX1 + PDX2 dfz)(1 + PPX3 dpi + PPX4 dpi^2)(1 - PDX3 gamma^2) LMUX         (4.E13)
 *     Kya  = PKY1 Fz0' (1 + PPY1 dpi)(1 - PKY3 |gamma|)
 *            sin(PKY4 atan((Fz/Fz0') / ((PKY2 + PKY5 gamma^2)(1 + PPY2 dpi)))) LKY        (4.E25)
 *     muy  = (PDY1 + PDY2 dfz)(1 + PPY3 dpi + PPY4 dpi^2)(1 - PDY3 gamma^2) LMUY         (4.E23)
 *     Kyg0 = Fz (PKY6 + PKY7 dfz)(1 + PPY5 dpi) LKYC                                       (4.E30)
 *     Dt   = Fz (QDZ1 + QDZ2 dfz)(1 - PPZ1 dpi)(1 + QDZ3 gamma + QDZ4 gamma^2) R0/Fz0' LTR (A60)
 *     Dr   = Fz R0 ((QDZ6 + QDZ7 dfz) LRES
 *            + ((QDZ8 + QDZ9 dfz)(1 + PPZ2 dpi) + (QDZ10 + QDZ11 dfz)|gamma|) gamma LKZC) LMUY
 *                                                                                          (4.E47)
 *     Mx   : QSX2 gamma (1 + PPMX1 dpi) in the TNO overturning moment                      (49)
 *     My   = -R0 Fz0 LMY (QSY1 + QSY2 Fx/Fz0 + QSY3 |Vcx/V0| + QSY4 (Vcx/V0)^4
 *            + (QSY5 + QSY6 Fz/Fz0) gamma^2) (Fz/Fz0)^QSY7 (p/p0)^QSY8                     (A48)
 *   camber (no PHY3; the camber thrust is its own stiffness Kyg0):
 *     SVyg = Fz (PVY3 + PVY4 dfz) gamma LKYC LMUY,  SVy = Fz (PVY1 + PVY2 dfz) LVY LMUY + SVyg
 *     SHy  = (PHY1 + PHY2 dfz) LHY + (Kyg0 gamma - SVyg)/Kya                               (4.E27)
 *     Ey   gets (1 + PEY5 gamma^2 - (PEY3 + PEY4 gamma) sgn(ay))                          (4.E24)
 *     Bxa  = (RBX1 + RBX3 gamma^2) ..., Byk = (RBY1 + RBY4 gamma^2) ...                  (4.E54, 62)
 *   aligning moment: the pneumatic trail multiplies the side force at zero camber,
 *     Mz0 = -t0 Fy0(gamma = 0) + Mzr0,   Mz = -t Gyk Fy0(gamma = 0) + Mzr + s Fx     (4.E32, 71-74)
 *     with t (combined) multiplied by LFZO as TNO's solver does (tire-models.md §3.5).
 *   combined slip: always the cosine weighting functions (MF 6.x has no friction ellipse).
 *
 * Choices where the public sources differ, all made so that a 6.1 file at its nominal
 * pressure and zero camber gives the MF 5.2 code's numbers exactly (tests/unit/test_mf61_pressure.c):
 *  - Dr carries one cos(alpha) (book 4.E47 with alpha* = alpha), as mf52_forces.c's residual
 *    moment; MFeval multiplies the pure Mzr0 by a second cos(alpha') (but not the combined
 *    Mzr), which would make Mz at kappa = 0 differ between pure and combined slip.
 *  - Divisions by Kya, Dy are guarded against zero as in mf52_forces.c instead of adding
 *    MFeval's eps = 1e-6 (which shifts results by ~1e-11 relative).
 *  - sgn(Vcx) on Dt, Dr (MFeval) is left out like in the MF 5.2 code: for a wheel rolling
 *    backwards the slip definitions of the STI already use |Vcx|.
 *  - LGAX, LGAY, LGAZ are PAC2002 names; MF 6.x scales camber with LKYC / LKZC only, so here the
 *    inclination enters unscaled.
 * Turn slip (USE_MODE units digit 5, [TURNSLIP_COEFFICIENTS] with the 6.1 names, which are the
 * PAC2002 ones): the zeta factors of tire/mf52_turn_slip.c on the 6.1 quantities, book §4.3.3
 * with 4.E22-4.E47: zeta1 on Dx, SVx; zeta2 on Dy, SVy, SVyg and Dr's QDZ6/7 term; zeta3 on Kya;
 * zeta0 = 0 and zeta4 in SHy (4.E27), the spin shift's stiffness from 6.1's Kyg0 (4.E30); zeta5
 * on Dt; zeta6 on Br; zeta0 on Dr's camber term; zeta7 = Cr and zeta8 - 1 in Mzr.  Without turn
 * slip every zeta is 1 and the code multiplies by exactly 1.  MF 6.2 files are
 * evaluated with these equations (its force and moment equations are 6.1's; it differs in the
 * loaded-radius model, see mf52_vertical.h). */
#include <math.h>

#include "tire/mf52_internal.h"

#define P(name) (p->v[MF52_##name])

static const double pi = 3.14159265358979323846;

static double sgn(double x) { return x < 0.0 ? -1.0 : 1.0; } /* sgn(0) = +1, as MF-Tyre */
static double at_most_one(double e) { return e > 1.0 ? 1.0 : e; }
static double cos_atan(double x) { return 1.0 / sqrt(1.0 + x * x); }

double mf61_pressure_increment(const mf52_params *p, double pressure)
{
    if (!(pressure > 0.0)) return p->dpi;
    double p0 = P(NOMPRES);
    if (!(p0 > 0.0)) return 0.0; /* no nominal pressure in the file: the terms stay off */
    if (pressure < P(PRESMIN)) pressure = P(PRESMIN);
    if (pressure > P(PRESMAX)) pressure = P(PRESMAX);
    return (pressure - p0) / p0;
}

/* 4.E15: the longitudinal slip stiffness with its pressure terms. */
static double slip_stiffness(const mf52_params *p, double Fz, double dfz, double dpi)
{
    return Fz * (P(PKX1) + P(PKX2) * dfz) * exp(P(PKX3) * dfz) *
           (1.0 + P(PPX1) * dpi + P(PPX2) * dpi * dpi) * P(LKX);
}

/* 4.E25: the cornering stiffness at inclination g (before any turn-slip factor).  With PKY4 = 2
 * (the usual value) sin(2 atan(u)) = 2u/(1 + u^2), the form the MF 5.2 code uses, so that both
 * give the same bits. */
static double cornering_stiffness(const mf52_params *p, double Fz, double Fz0p, double g,
                                  double dpi)
{
    double den = (P(PKY2) + P(PKY5) * g * g) * (1.0 + P(PPY2) * dpi);
    double u = Fz / (den * Fz0p);
    double shape = P(PKY4) == 2.0 ? 2.0 * u / (1.0 + u * u) : sin(P(PKY4) * atan(u));
    double ky0 = P(PKY1) * Fz0p * (1.0 + P(PPY1) * dpi) * shape * P(LKY);
    return ky0 * (1.0 - P(PKY3) * fabs(g));
}

/* The carcass stiffness C0 (1 + c1 dfz + c2 dfz^2)(1 + c3 dpi) of the 2010 paper's eq. 17, 18. */
static double carcass_stiffness(double c0, double c1, double c2, double c3, double dfz,
                                double dpi)
{
    return c0 * (1.0 + c1 * dfz + c2 * dfz * dfz) * (1.0 + c3 * dpi);
}

void mf61_relaxation_lengths(const mf52_params *p, double Fz, double gamma, double dpi,
                             double *sigma_kappa, double *sigma_alpha)
{
    *sigma_kappa = *sigma_alpha = 0.0;
    double Fz0p = P(LFZO) * P(FNOMIN);
    if (!(Fz > 0.0) || !(Fz0p > 0.0)) return;
    double dfz = (Fz - Fz0p) / Fz0p;
    double cx = carcass_stiffness(P(LONGITUDINAL_STIFFNESS), P(PCFX1), P(PCFX2), P(PCFX3), dfz, dpi);
    double cy = carcass_stiffness(P(LATERAL_STIFFNESS), P(PCFY1), P(PCFY2), P(PCFY3), dfz, dpi);
    if (cx > 0.0) *sigma_kappa = fabs(slip_stiffness(p, Fz, dfz, dpi) / cx);
    if (cy > 0.0) *sigma_alpha = fabs(cornering_stiffness(p, Fz, Fz0p, gamma, dpi) / cy);
}

/* The pure-side-slip quantities at inclination g (the actual one, or 0 for the force the trail
 * multiplies). */
typedef struct lateral61 {
    double Kya, Kyg0, SVyg, SHy, SVy, Cy, muy, Dy, Ey, By, Fy0;
} lateral61;

static void lateral_pure(const mf52_params *p, const mf52_point *pt, double g, mf52_zeta *z,
                         lateral61 *l)
{
    double dfz = pt->dfz, Fz = pt->Fz, dpi = pt->dpi;
    if (pt->ts) mf52_zeta_lateral_peak(pt->ts, pt->R0, dfz, pt->alpha, z);         /* zeta2, 3 */
    double zeta2 = z->z[2];
    l->Cy = P(PCY1) * P(LCY);                                                       /* 4.E21 */
    l->muy = (P(PDY1) + P(PDY2) * dfz) * (1.0 + P(PPY3) * dpi + P(PPY4) * dpi * dpi) *
             (1.0 - P(PDY3) * g * g) * pt->lmuy;                                    /* 4.E23 */
    l->Dy = l->muy * Fz * zeta2;                                                    /* 4.E22 */
    l->Kya = cornering_stiffness(p, Fz, pt->Fz0p, g, dpi) * z->z[3];                /* 4.E25 */
    l->Kyg0 = Fz * (P(PKY6) + P(PKY7) * dfz) * (1.0 + P(PPY5) * dpi) * P(LKYC);     /* 4.E30 */
    l->SVyg = Fz * (P(PVY3) + P(PVY4) * dfz) * g * P(LKYC) * pt->lmuy * zeta2;      /* 4.E28 */
    l->SVy = Fz * ((P(PVY1) + P(PVY2) * dfz) * P(LVY)) * pt->lmuy * zeta2 + l->SVyg; /* 4.E29 */
    if (pt->ts) {
        /* 4.E27 with turn slip: zeta0 = 0 drops the camber shift, zeta4 - 1 carries the spin's
           shift SHyp (whose stiffness KyRp0 = Kyg0/(1 - eps_gamma) is 6.1's own camber
           stiffness, not 5.2's PHY3 Ky0 + Fz (PVY3 + PVY4 dfz)) and -SVyg/Kya; the direction of
           travel fades below VXLOW as in mf52_forces.c */
        double vxlow = P(VXLOW) > 0.0 ? P(VXLOW) : 1.0;
        double direction = fmax(-1.0, fmin(1.0, pt->vcx / vxlow));
        double ky0 = cornering_stiffness(p, Fz, pt->Fz0p, 0.0, dpi);
        mf52_zeta_lateral_shift(pt->ts, pt->R0, dfz, ky0, l->Kyg0, l->Kya, l->SVyg, direction, z);
        l->SHy = (P(PHY1) + P(PHY2) * dfz) * P(LHY) +
                 (l->Kya != 0.0 ? (l->Kyg0 * g - l->SVyg) / l->Kya : 0.0) * z->z[0] +
                 z->z[4] - 1.0;
    } else {
        l->SHy = (P(PHY1) + P(PHY2) * dfz) * P(LHY) +
                 (l->Kya != 0.0 ? (l->Kyg0 * g - l->SVyg) / l->Kya : 0.0);          /* 4.E27 */
    }
    double ay = pt->alpha + l->SHy;                                                 /* 4.E20 */
    l->Ey = at_most_one((P(PEY1) + P(PEY2) * dfz) *
                        (1.0 + P(PEY5) * g * g - (P(PEY3) + P(PEY4) * g) * sgn(ay)) *
                        P(LEY));                                                    /* 4.E24 */
    l->By = mf52_stiffness_factor(l->Kya, l->Cy, l->Dy);                            /* 4.E26 */
    l->Fy0 = mf52_sine_formula(l->By, l->Cy, l->Dy, l->Ey, ay) + l->SVy;            /* 4.E19 */
}

static void longitudinal_pure(const mf52_params *p, const mf52_point *pt, mf52_outputs *o)
{
    double dfz = pt->dfz, Fz = pt->Fz, dpi = pt->dpi, g = pt->gamma;
    o->SHx = (P(PHX1) + P(PHX2) * dfz) * P(LHX);                                    /* 4.E17 */
    double kx = pt->kappa + o->SHx;                                                 /* 4.E10 */
    o->Cx = P(PCX1) * P(LCX);                                                       /* 4.E11 */
    o->mux = (P(PDX1) + P(PDX2) * dfz) * (1.0 + P(PPX3) * dpi + P(PPX4) * dpi * dpi) *
             (1.0 - P(PDX3) * g * g) * pt->lmux;                                    /* 4.E13 */
    if (pt->ts) mf52_zeta_longitudinal(pt->ts, pt->R0, dfz, pt->kappa, pt->zeta);  /* zeta1 */
    double zeta1 = pt->zeta->z[1];
    o->Dx = o->mux * Fz * zeta1;                                                    /* 4.E12 */
    o->Ex = at_most_one((P(PEX1) + P(PEX2) * dfz + P(PEX3) * dfz * dfz) *
                        (1.0 - P(PEX4) * sgn(kx)) * P(LEX));                        /* 4.E14 */
    o->Kxk = slip_stiffness(p, Fz, dfz, dpi);                                       /* 4.E15 */
    o->Bx = mf52_stiffness_factor(o->Kxk, o->Cx, o->Dx);                            /* 4.E16 */
    o->SVx = Fz * (P(PVX1) + P(PVX2) * dfz) * P(LVX) * pt->lmux * zeta1;            /* 4.E18 */
    o->Fx0 = mf52_sine_formula(o->Bx, o->Cx, o->Dx, o->Ex, kx) + o->SVx;            /* 4.E9 */
}

static void aligning_coefficients(const mf52_params *p, const mf52_point *pt, mf52_outputs *o)
{
    double dfz = pt->dfz, Fz = pt->Fz, g = pt->gamma, dpi = pt->dpi;
    mf52_zeta *z = pt->zeta;
    if (pt->ts) {
        /* zeta5, 6, 8 (book 4.91-4.102 with the 6.1 quantities): the bore torque
           Mzp_inf = QCRP1 |muy| R0 Fz sqrt(Fz/Fz0') LMP (muy passed scaled by LMP, the only place
           it enters), and the residual moment's camber stiffness at zero camber, the slope of
           Dr's camber term below, Kzgr0 = Fz R0 (QDZ8 + QDZ9 dfz)(1 + PPZ2 dpi) LKZC (MFeval
           has no pressure factor here; with it the spin moment follows the same Dr the file's
           pressure gives, and at NOMPRES both agree) */
        double kz = (1.0 + P(PPZ2) * dpi) * P(LKZC);
        mf52_zeta_aligning(pt->ts, pt->R0, Fz, pt->Fz0p, dfz, o->muy * P(LMP), P(QDZ8) * kz,
                           P(QDZ9) * kz, z);
    }
    o->SHt = P(QHZ1) + P(QHZ2) * dfz + (P(QHZ3) + P(QHZ4) * dfz) * g;               /* 4.E35 */
    o->SHf = o->SHy + (o->Kya != 0.0 ? o->SVy / o->Kya : 0.0);                      /* 4.E38 */
    o->Bt = (P(QBZ1) + P(QBZ2) * dfz + P(QBZ3) * dfz * dfz) *
            (1.0 + P(QBZ4) * g + P(QBZ5) * fabs(g)) * pt->lkmuy;                    /* A58 */
    o->Ct = P(QCZ1);                                                                /* 4.E41 */
    o->Dt = Fz * (P(QDZ1) + P(QDZ2) * dfz) * (1.0 - P(PPZ1) * dpi) *
            (1.0 + P(QDZ3) * g + P(QDZ4) * g * g) * (pt->R0 / pt->Fz0p) * P(LTR) *
            z->z[5];                                                                /* A60 */
    double at = pt->alpha + o->SHt;                                                 /* 4.E34 */
    o->Et = at_most_one((P(QEZ1) + P(QEZ2) * dfz + P(QEZ3) * dfz * dfz) *
                        (1.0 + (P(QEZ4) + P(QEZ5) * g) * (2.0 / pi) *
                                   atan(o->Bt * o->Ct * at)));                      /* 4.E44 */
    o->Br = (P(QBZ9) * pt->lkmuy + P(QBZ10) * o->By * o->Cy) * z->z[6];             /* 4.E45 */
    o->Dr = Fz * ((P(QDZ6) + P(QDZ7) * dfz) * P(LRES) * z->z[2] +
                  ((P(QDZ8) + P(QDZ9) * dfz) * (1.0 + P(PPZ2) * dpi) +
                   (P(QDZ10) + P(QDZ11) * dfz) * fabs(g)) * g * P(LKZC) * z->z[0]) *
            pt->R0 * pt->lmuy;                                                      /* 4.E47 */
}

static double trail_at(const mf52_outputs *o, double x, double cos_alpha)
{
    return o->Dt * mf52_cosine_formula(o->Bt, o->Ct, o->Et, x) * cos_alpha;         /* 4.E33 */
}

/* 4.E36 with 4.E47: Mzr = (Dr cos(alpha) + zeta8 - 1) cos(Cr atan(Br x)), Cr = zeta7.  The spin
 * moment zeta8 - 1 = Drp is outside the cos(alpha), as the book writes it (a tire turned at
 * 90 deg of slip still has its bore torque); without turn slip the form of the MF 5.2 code. */
static double residual_at(const mf52_point *pt, const mf52_outputs *o, double x,
                          double cos_alpha, double Gyk)
{
    if (!pt->ts) return o->Dr * cos_atan(o->Br * x) * cos_alpha;
    double Cr = mf52_zeta7(pt->ts, pt->R0, Gyk, pt->zeta);
    pt->zeta->z[7] = Cr;
    return (o->Dr * cos_alpha + pt->zeta->Drp) * cos(Cr * atan(o->Br * x));
}

/* Combined slip, 4.E50-4.E67 (with the 6.x camber terms RBX3, RBY4). */
void mf61_combined_weighting(const mf52_params *p, const mf52_point *pt, mf52_outputs *o)
{
    double dfz = pt->dfz, a = pt->alpha, k = pt->kappa, g = pt->gamma;
    double Bxa = (P(RBX1) + P(RBX3) * g * g) * cos_atan(P(RBX2) * k) * P(LXAL);     /* 4.E54 */
    double Cxa = P(RCX1);
    double Exa = at_most_one(P(REX1) + P(REX2) * dfz);
    double SHxa = P(RHX1);
    o->Gxa = mf52_cosine_formula(Bxa, Cxa, Exa, a + SHxa) /
             mf52_cosine_formula(Bxa, Cxa, Exa, SHxa);                              /* 4.E51 */
    o->Fx = o->Gxa * o->Fx0;                                                        /* 4.E50 */
    double Byk = (P(RBY1) + P(RBY4) * g * g) * cos_atan(P(RBY2) * (a - P(RBY3))) * P(LYKA);
    double Cyk = P(RCY1);
    double Eyk = at_most_one(P(REY1) + P(REY2) * dfz);
    double SHyk = P(RHY1) + P(RHY2) * dfz;
    double DVyk = o->muy * pt->Fz * (P(RVY1) + P(RVY2) * dfz + P(RVY3) * g) *
                  cos_atan(P(RVY4) * a);                                            /* 4.E67 */
    o->SVyk = DVyk * sin(P(RVY5) * atan(P(RVY6) * k)) * P(LVYKA);                   /* 4.E66 */
    o->Gyk = mf52_cosine_formula(Byk, Cyk, Eyk, k + SHyk) /
             mf52_cosine_formula(Byk, Cyk, Eyk, SHyk);                              /* 4.E59 */
    o->Fy = o->Gyk * o->Fy0 + o->SVyk;                                              /* 4.E58 */
}

/* Combined aligning moment, 4.E71-4.E78 with A54-A56. */
static void aligning_combined(const mf52_params *p, const mf52_point *pt, mf52_outputs *o,
                              double fy0_flat, double cos_alpha)
{
    double ratio = o->Kya != 0.0 ? o->Kxk / o->Kya : 0.0;
    double k2 = ratio * ratio * pt->kappa * pt->kappa;
    double at = pt->alpha + o->SHt, ar = pt->alpha + o->SHf;
    double at_eq = atan(sqrt(tan(at) * tan(at) + k2)) * sgn(at);                    /* A55 */
    double ar_eq = atan(sqrt(tan(ar) * tan(ar) + k2)) * sgn(ar);                    /* A54 */
    double Fyp = o->Gyk * fy0_flat;                                                 /* 4.E74 */
    o->s = pt->R0 * (P(SSZ1) + P(SSZ2) * (o->Fy / pt->Fz0) + (P(SSZ3) + P(SSZ4) * pt->dfz) *
                                                                 pt->gamma) * P(LS); /* A56 */
    o->t = trail_at(o, at_eq, cos_alpha) * P(LFZO);                                 /* 4.E73 */
    o->Mzr = residual_at(pt, o, ar_eq, cos_alpha, o->Gyk);                       /* 4.E75 */
    o->Mz = -o->t * Fyp + o->Mzr + o->s * o->Fx;                                    /* 4.E71 */
}

/* Overturning moment: TNO's form (tire-models.md §3.6, draft-paper eq. 49) with PPMX1. */
static double overturning(const mf52_params *p, const mf52_point *pt, double Fy)
{
    double Fz = pt->Fz, g = pt->gamma, fz_n = Fz / pt->Fz0, fy_n = Fy / pt->Fz0;
    double inner = P(QSX1) * P(LVMX) - P(QSX2) * g * (1.0 + P(PPMX1) * pt->dpi) +
                   P(QSX3) * fy_n;
    if (P(QSX4) != 0.0)
        inner += P(QSX4) * cos(P(QSX5) * atan(pow(P(QSX6) * fz_n, 2))) *
                 sin(P(QSX7) * g + P(QSX8) * atan(P(QSX9) * fy_n));
    if (P(QSX10) != 0.0) inner += P(QSX10) * atan(P(QSX11) * fz_n) * g;
    return pt->R0 * Fz * inner * P(LMX) +
           pt->R0 * P(LMX) * (Fy * (P(QSX13) + P(QSX14) * fabs(g)) - Fz * P(QSX12) * g * fabs(g));
}

/* Rolling resistance (A48), opposing the rolling direction. */
static double rolling_resistance(const mf52_params *p, const mf52_point *pt, double Fx, double Vcx)
{
    double v = P(LONGVL) > 0.0 ? Vcx / P(LONGVL) : 0.0, v2 = v * v, g = pt->gamma;
    double fz_n = pt->Fz / pt->Fz0;
    double law = P(QSY1) + P(QSY2) * Fx / pt->Fz0 + P(QSY3) * fabs(v) + P(QSY4) * v2 * v2 +
                 (P(QSY5) + P(QSY6) * fz_n) * g * g;
    double load = pow(fz_n, P(QSY7)) * pow(1.0 + pt->dpi, P(QSY8));
    return -pt->R0 * pt->Fz0 * law * load * P(LMY) * sgn(Vcx);
}

void mf61_forces(const mf52_params *p, const mf52_point *pt, double Vcx, int mode,
                 mf52_outputs *o)
{
    longitudinal_pure(p, pt, o);
    lateral61 l, flat;
    lateral_pure(p, pt, pt->gamma, pt->zeta, &l);
    if (pt->gamma != 0.0) {
        /* the force the trail multiplies: at zero inclination in the Magic Formula, with the
           spin of the actual point (phi keeps its camber part); its zeta4 stays its own */
        mf52_zeta zflat = *pt->zeta;
        lateral_pure(p, pt, 0.0, &zflat, &flat);
    } else {
        flat = l;
    }
    o->Kya = l.Kya;
    o->Kyg = l.Kyg0;
    o->Cy = l.Cy;
    o->muy = l.muy;
    o->Dy = l.Dy;
    o->Ey = l.Ey;
    o->By = l.By;
    o->SHy = l.SHy;
    o->SVy = l.SVy;
    o->Fy0 = l.Fy0;
    aligning_coefficients(p, pt, o);

    double cos_alpha = cos(pt->alpha);
    double t0 = trail_at(o, pt->alpha + o->SHt, cos_alpha);
    double mzr0 = residual_at(pt, o, pt->alpha + o->SHf, cos_alpha, 1.0);
    o->Mz0 = -t0 * flat.Fy0 + mzr0;                                                 /* 4.E31-32 */
    if (mode >= 4) {
        mf61_combined_weighting(p, pt, o);
        aligning_combined(p, pt, o, flat.Fy0, cos_alpha);
    } else {
        mf52_pure_slip_outputs(o, t0, mzr0);
    }
    o->Mx = overturning(p, pt, o->Fy);
    o->My = rolling_resistance(p, pt, o->Fx, Vcx);
}
