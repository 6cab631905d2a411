/* Shared between tire/mf52_forces.c (PAC2002 / MF 5.2) and tire/pactime.c (PAC-TIME's pure
 * lateral force and aligning moment).  Not part of the public API. */
#ifndef ADMRUN_TIRE_MF52_INTERNAL_H
#define ADMRUN_TIRE_MF52_INTERNAL_H

#include "tire/mf52_forces.h"
#include "tire/mf52_turn_slip.h"

/* The evaluation point after mirroring and clamping, and the quantities every equation uses. */
typedef struct mf52_point {
    double Fz, kappa, alpha, gamma;
    double Fz0;        /* FNOMIN */
    double Fz0p;       /* Fz0' = LFZO*FNOMIN (seed eq. 18) */
    double R0;
    double dfz;        /* (Fz - Fz0')/Fz0' (seed eq. 17) */
    double lmux, lmuy; /* LMUX, LMUY times the road friction scaling */
    double lkmuy;      /* LKY/lmuy (0 when lmuy = 0) */
    double gamma_x, gamma_y, gamma_z; /* gamma*LGAX, gamma*LGAY, gamma*LGAZ */
    double dpi;        /* MF 6.x (p - p0)/p0; 0 for every other file */
    const mf52_turn_slip *ts;         /* NULL: no turn slip (every zeta 1) */
    mf52_zeta *zeta;                  /* the factors (all 1, zeta0 = 1, without turn slip) */
    double vcx;                       /* signed speed (direction of the spin shift) */
} mf52_point;

/* y = D sin(C atan(B x - E (B x - atan(B x)))): the Magic Formula (seed eq. 15). */
double mf52_sine_formula(double B, double C, double D, double E, double x);
/* cos(C atan(B x - E (B x - atan(B x)))): the cosine version without D (seed eq. 16). */
double mf52_cosine_formula(double B, double C, double E, double x);
/* B = K/(C D), 0 when C D = 0 (then D, and with it the force, is 0 too). */
double mf52_stiffness_factor(double K, double C, double D);

/* PAC-TIME pure side slip (seed PAC-TIME eq. 30-43): fills Fy0, Kya, Kyg, By, Cy, Dy, Ey, SHy,
 * SVy, muy and returns the force that multiplies the pneumatic trail in Mz0,
 * (Fy0 - SVy) at gamma = 0 (PAC-TIME eq. 44). */
double pactime_lateral_pure(const mf52_params *p, const mf52_point *pt, mf52_outputs *out);

/* PAC-TIME pure aligning-moment coefficients (eq. 44-56): Bt, Ct, Dt, Et, SHt, Br, Dr, and
 * SHf = 0 (the residual moment's shift S_Hr is 0).  Needs out->By etc. from the lateral call. */
void pactime_aligning_coefficients(const mf52_params *p, const mf52_point *pt, mf52_outputs *out);

/* MF 6.x dpi = (p - p0)/p0 at inflation pressure `pressure` (Pa, limited to PRESMIN..PRESMAX;
 * <= 0: the file's INFLPRES, i.e. p->dpi), p0 = NOMPRES. */
double mf61_pressure_increment(const mf52_params *p, double pressure);

/* MF-Tyre 6.1 / 6.2 relaxation lengths (m) at load Fz, inclination gamma and pressure increment
 * dpi (2010 paper eq. 17-19, MF-Tyre 6.1 A3.9): sigma_kappa = |Kxk/Cx|, sigma_alpha = |Kya/Cy|,
 * Kxk (4.E15) and Kya (4.E25) the steady slip stiffnesses with their pressure terms,
 *   Cx = LONGITUDINAL_STIFFNESS (1 + PCFX1 dfz + PCFX2 dfz^2)(1 + PCFX3 dpi),
 *   Cy = LATERAL_STIFFNESS (1 + PCFY1 dfz + PCFY2 dfz^2)(1 + PCFY3 dpi).
 * 0 where there is no contact or no positive carcass stiffness. */
void mf61_relaxation_lengths(const mf52_params *p, double Fz, double gamma, double dpi,
                             double *sigma_kappa, double *sigma_alpha);

/* MF-Tyre 6.1 / 6.2 (p->mf6): every force and moment at the point, before the USE_MODE masks,
 * the load scaling and the mirroring that mf52_steady applies to all files.  `mode` is the units
 * digit of |USE_MODE| (>= 4: combined slip).  See tire/mf61_forces.c. */
void mf61_forces(const mf52_params *p, const mf52_point *pt, double Vcx, int mode,
                 mf52_outputs *out);

/* Pieces of the MF 5.2 and 6.1 equations that PAC MC (tire/pacmc_forces.c) shares, called
 * rather than copied:
 *  - mf52_combined_ellipse: MSC's friction-ellipse combined slip (Fx, Fy, Gxa, Gyk from the pure
 *    forces and shifts in out);
 *  - mf61_combined_weighting: the cosine weighting functions with the camber terms RBX3, RBY4
 *    (4.E50-67; needs out->Fx0, Fy0, muy);
 *  - mf52_aligning_combined: Mz = -t(alpha_t,eq) Gyk fy_trail + Mzr(alpha_r,eq) + s Fx (eq. 80-87;
 *    needs the aligning coefficients, SHt and SHf in out);
 *  - mf52_overturning: Mx (eq. 88 with the TNO terms, which default to 0);
 *  - mf52_rolling_resistance: My (eq. 89, opposing the rolling). */
void mf52_combined_ellipse(const mf52_point *pt, mf52_outputs *out);
void mf61_combined_weighting(const mf52_params *p, const mf52_point *pt, mf52_outputs *out);
void mf52_aligning_combined(const mf52_params *p, const mf52_point *pt, mf52_outputs *out,
                            double fy_trail, double cos_alpha);
double mf52_overturning(const mf52_params *p, const mf52_point *pt, double Fy);
double mf52_rolling_resistance(const mf52_params *p, const mf52_point *pt, const mf52_outputs *o,
                               double Fx, double Vcx);

/* Pure slip (USE_MODE below 4): the forces are the pure ones and Mz is Mz0, with the pure
 * trail t0 and residual torque mzr0.  MF 5.2, MF 6.1 and PAC MC all end their evaluation so. */
static inline void mf52_pure_slip_outputs(mf52_outputs *o, double t0, double mzr0)
{
    o->Fx = o->Fx0;
    o->Fy = o->Fy0;
    o->Gxa = o->Gyk = 1.0;
    o->t = t0;
    o->Mzr = mzr0;
    o->Mz = o->Mz0;
}

/* PAC MC (p->pacmc): every force and moment at the point, before the masks, load scaling and
 * mirroring of mf52_steady.  See tire/pacmc_forces.c. */
void pacmc_forces(const mf52_params *p, const mf52_point *pt, double Vcx, int mode,
                  mf52_outputs *out);

#endif
