/* PAC MC (the motorcycle Magic Formula, MF-MCTyre) steady-state forces and moments.
 *
 * The seed's PAC MC chapter, "Steady-State: Magic Formula for PAC MC", eq. 19-91 (numbers in the
 * comments), read with tire-models.md §9.  PAC MC is MF 5.2 with a camber Magic Formula of its
 * own inside the lateral force, so that the camber thrust stays right up to 60 degrees of lean.
 * What differs from MF 5.2 (tire/mf52_forces.c), and so lives here:
 *
 *   Fx0   SHx = -(QSY1 Fz LMY sgn(Vx) + SVx)/Kx (eq. 29): the horizontal shift is the rolling
 *         resistance, so that at kappa = 0 the tire gives Fx = -QSY1 Fz (no PHX1, PHX2).
 *         sgn(Vx) is ours (the seed is silent): rolling backwards the resistance pushes forwards.
 *   Fy0   Dy sin[Cy atan{By ay - Ey (By ay - atan(By ay))}
 *                + Cg atan{Bg gy - Eg (Bg gy - atan(Bg gy))}]            (eq. 32; no SVy)
 *         ay = alpha + SHy, SHy = PHY1 LHY (eq. 33, 42), gy = gamma LGAY (eq. 34)
 *         Cy = PCY1 LCY, muy = PDY1 exp(PDY2 dfz) (1 - PDY3 gy^2) LMUY, Dy = muy Fz (eq. 35-37)
 *         Ey = (PEY1 + PEY2 gy^2 - (PEY3 + PEY4 gy) sin(ay)) LEY <= 1 (eq. 38, sin as printed)
 *         Ky = PKY1 Fz0' sin[PKY2 atan{Fz / ((PKY3 + PKY4 gy^2) Fz0')}] (1 - PKY5 gy^2) LKY
 *                                                                          (eq. 39), By = Ky/(Cy Dy)
 *         Cg = PCY2 LCC, Kg = (PKY6 + PKY7 dfz) Fz LKC, Eg = PEY5 LEC <= 1, Bg = Kg/(Cg Dy)
 *                                                                          (eq. 42-45)
 *         so that dFy0/dgamma = Kg LGAY at ay = 0, gamma = 0: the explicit camber stiffness of
 *         eq. 16 (the seed's "Dgamma" in Bg is Dy, the only peak the sine has).
 *   Mz0   -t Fy0(gamma = 0) + Mzr (eq. 46), SHt = 0 (eq. 50's alpha_t = alpha),
 *         Br = QBZ9 LKY/LMUY (no QBZ10), alpha_r = alpha + SHr, SHr = QHZ1 + QHZ2 dfz
 *         + (QHZ3 + QHZ4 dfz) gz (eq. 59), Dr = Fz [(QDZ6 + QDZ7 dfz) LRES + (QDZ8 + QDZ9 dfz) gz
 *         + (QDZ10 + QDZ11 dfz) gz |gz|] R0 LMUY (eq. 58).
 *   combined  the weighting functions with RBX3, RBY4 (eq. 62-81, those of MF 6.1:
 *         mf61_combined_weighting), or the friction ellipse when the file has no combined-slip
 *         coefficients (mf52_combined_ellipse); Mz = -t(at,eq) Gyk Fy0(gamma = 0) + Mzr(ar,eq)
 *         + s Fx (eq. 82-89, mf52_aligning_combined).  Mx (eq. 90) and My (eq. 91) are MF 5.2's.
 *
 * Choices where the seed is unclear or its formula misbehaves, each the physically sound one:
 *  - The pneumatic trail multiplies the side force at zero camber, in pure (eq. 46) as in
 *    combined slip (eq. 85 labels F'y "gamma = 0"): the camber thrust of a leaning motorcycle
 *    tire acts at the contact centre, its moment is the residual torque's camber terms
 *    (QDZ8-QDZ11), and Mz at kappa = 0 is then the same in pure and combined slip.
 *  - Dr's camber-squared term is gz |gz| (odd): Mz is odd under the mirror, so a symmetric tire
 *    leaning left and right gives opposite moments.
 *  - eq. 39's atan{Fz/((PKY3 + PKY4 gy^2) Fz0')}: with a negative PKY4 (the seed's example file:
 *    PKY3 + PKY4 gy^2 = 0 at 59.6 degrees) the printed formula jumps from +pi/2 to -pi/2 and
 *    reverses the cornering stiffness beyond that lean, so that the tire would push the way it
 *    slides.  The denominator going to 0+ sends the atan to pi/2: that limit is kept for a
 *    denominator <= 0, which is continuous and keeps the sign (pacmc_load_atan).  The same
 *    holds for the lateral relaxation length's PTY3 + PKY4 gy^2 (tire/pacmc.c).
 *  - Dt takes R0/Fz0' like MF 5.2 (the seed prints R0/Fz0, equal for LFZO = 1).
 * Every zeta (turn slip) is 1: PAC MC has no turn-slip USE_MODE. */
#include <math.h>

#include "tire/mf52_internal.h"
#include "tire/pacmc.h"

#define P(name) (p->v[MF52_##name])

static const double pi = 3.14159265358979323846;

static double sgn(double x) { return x < 0.0 ? -1.0 : 1.0; } /* sgn(0) = +1, as MF-Tyre */
static double at_most_one(double e) { return e > 1.0 ? 1.0 : e; }

double pacmc_load_atan(double fz, double den, double fz0p)
{
    return den > 0.0 ? atan(fz / (den * fz0p)) : pi / 2.0;
}

/* C atan(B x - E (B x - atan(B x))): the argument of the sine of one Magic Formula term. */
static double mf_argument(double B, double C, double E, double x)
{
    double bx = B * x;
    return C * atan(bx - E * (bx - atan(bx)));
}

void pacmc_lateral_pure(const mf52_params *p, const mf52_point *pt, double gy,
                        pacmc_lateral *l)
{
    double dfz = pt->dfz, Fz = pt->Fz;
    l->Cy = P(PCY1) * P(LCY);                                                       /* eq. 35 */
    l->muy = P(PDY1) * exp(P(PDY2) * dfz) * (1.0 - P(PDY3) * gy * gy) * pt->lmuy;   /* eq. 37 */
    l->Dy = l->muy * Fz;                                                            /* eq. 36 */
    double den = P(PKY3) + P(PKY4) * gy * gy;
    l->Ky = P(PKY1) * pt->Fz0p * sin(P(PKY2) * pacmc_load_atan(Fz, den, pt->Fz0p)) *
            (1.0 - P(PKY5) * gy * gy) * P(LKY);                                     /* eq. 39 */
    l->SHy = P(PHY1) * P(LHY);                                                      /* eq. 42 */
    double ay = pt->alpha + l->SHy;                                                 /* eq. 33 */
    l->Ey = at_most_one((P(PEY1) + P(PEY2) * gy * gy - (P(PEY3) + P(PEY4) * gy) * sin(ay)) *
                        P(LEY));                                                    /* eq. 38 */
    l->By = mf52_stiffness_factor(l->Ky, l->Cy, l->Dy);                             /* eq. 41 */
    l->Cg = P(PCY2) * P(LCC);                                                       /* eq. 43 */
    l->Kg = (P(PKY6) + P(PKY7) * dfz) * Fz * P(LKC);                                /* eq. 43 */
    l->Eg = at_most_one(P(PEY5) * P(LEC));                                          /* eq. 44 */
    l->Bg = mf52_stiffness_factor(l->Kg, l->Cg, l->Dy);                             /* eq. 45 */
    l->Fy0 = l->Dy * sin(mf_argument(l->By, l->Cy, l->Ey, ay) +
                         mf_argument(l->Bg, l->Cg, l->Eg, gy));                     /* eq. 32 */
}

/* Pure longitudinal slip, eq. 19-30. */
static void longitudinal_pure(const mf52_params *p, const mf52_point *pt, mf52_outputs *o)
{
    double dfz = pt->dfz, Fz = pt->Fz;
    o->Cx = P(PCX1) * P(LCX);                                                       /* eq. 23 */
    o->mux = (P(PDX1) + P(PDX2) * dfz) * (1.0 - P(PDX3) * pt->gamma_x * pt->gamma_x) *
             pt->lmux;                                                              /* eq. 25 */
    o->Dx = o->mux * Fz;                                                            /* eq. 24 */
    o->Kxk = Fz * (P(PKX1) + P(PKX2) * dfz) * exp(P(PKX3) * dfz) * P(LKX);          /* eq. 27 */
    o->SVx = Fz * (P(PVX1) + P(PVX2) * dfz) * P(LVX) * pt->lmux;                    /* eq. 30 */
    o->SHx = o->Kxk != 0.0
                 ? -(P(QSY1) * Fz * P(LMY) * sgn(pt->vcx) + o->SVx) / o->Kxk : 0.0;  /* eq. 29 */
    double kx = pt->kappa + o->SHx;                                                 /* eq. 21 */
    o->Ex = at_most_one((P(PEX1) + P(PEX2) * dfz + P(PEX3) * dfz * dfz) *
                        (1.0 - P(PEX4) * sgn(kx)) * P(LEX));                        /* eq. 26 */
    o->Bx = mf52_stiffness_factor(o->Kxk, o->Cx, o->Dx);                            /* eq. 28 */
    o->Fx0 = mf52_sine_formula(o->Bx, o->Cx, o->Dx, o->Ex, kx) + o->SVx;            /* eq. 20 */
}

/* Pure aligning-moment coefficients, eq. 50-59 (SHt = 0; SHf carries SHr for the shared
 * combined-slip code, which takes alpha_r = alpha + SHf). */
static void aligning_coefficients(const mf52_params *p, const mf52_point *pt, mf52_outputs *o)
{
    double dfz = pt->dfz, Fz = pt->Fz, gz = pt->gamma_z;
    o->SHt = 0.0;                                                                   /* eq. 55 */
    o->SHf = P(QHZ1) + P(QHZ2) * dfz + (P(QHZ3) + P(QHZ4) * dfz) * gz;              /* eq. 59 */
    o->Bt = (P(QBZ1) + P(QBZ2) * dfz + P(QBZ3) * dfz * dfz) *
            (1.0 + P(QBZ4) * gz + P(QBZ5) * fabs(gz)) * pt->lkmuy;                  /* eq. 52 */
    o->Ct = P(QCZ1);                                                                /* eq. 53 */
    o->Dt = Fz * (P(QDZ1) + P(QDZ2) * dfz) * (1.0 + P(QDZ3) * gz + P(QDZ4) * gz * gz) *
            (pt->R0 / pt->Fz0p) * P(LTR);                                           /* eq. 54 */
    o->Et = at_most_one((P(QEZ1) + P(QEZ2) * dfz + P(QEZ3) * dfz * dfz) *
                        (1.0 + (P(QEZ4) + P(QEZ5) * gz) * (2.0 / pi) *
                                   atan(o->Bt * o->Ct * pt->alpha)));               /* eq. 55 */
    o->Br = P(QBZ9) * pt->lkmuy;                                                    /* eq. 56 */
    o->Dr = Fz * ((P(QDZ6) + P(QDZ7) * dfz) * P(LRES) + (P(QDZ8) + P(QDZ9) * dfz) * gz +
                  (P(QDZ10) + P(QDZ11) * dfz) * gz * fabs(gz)) * pt->R0 * pt->lmuy; /* eq. 58 */
}

void pacmc_forces(const mf52_params *p, const mf52_point *pt, double Vcx, int mode,
                  mf52_outputs *o)
{
    longitudinal_pure(p, pt, o);
    pacmc_lateral l, flat;
    pacmc_lateral_pure(p, pt, pt->gamma_y, &l);
    if (pt->gamma_y != 0.0) pacmc_lateral_pure(p, pt, 0.0, &flat);
    else flat = l;
    o->Kya = l.Ky;
    o->Kyg = l.Kg;
    o->Cy = l.Cy;
    o->muy = l.muy;
    o->Dy = l.Dy;
    o->Ey = l.Ey;
    o->By = l.By;
    o->SHy = l.SHy;
    o->SVy = 0.0;
    o->Fy0 = l.Fy0;
    aligning_coefficients(p, pt, o);

    double cos_alpha = cos(pt->alpha);
    double t0 = o->Dt * mf52_cosine_formula(o->Bt, o->Ct, o->Et, pt->alpha) * cos_alpha; /* 47 */
    double mzr0 = o->Dr * cos(atan(o->Br * (pt->alpha + o->SHf))) * cos_alpha;     /* eq. 49 */
    o->Mz0 = -t0 * flat.Fy0 + mzr0;                                                 /* eq. 46 */
    if (mode >= 4) {
        if (p->combined_weighting) mf61_combined_weighting(p, pt, o);
        else mf52_combined_ellipse(pt, o);
        mf52_aligning_combined(p, pt, o, flat.Fy0, cos_alpha);
    } else {
        mf52_pure_slip_outputs(o, t0, mzr0);
    }
    o->Mx = mf52_overturning(p, pt, o->Fy);                                         /* eq. 90 */
    o->My = mf52_rolling_resistance(p, pt, o, o->Fx, Vcx);                          /* eq. 91 */
}
