/* PAC2002 / MF 5.x / PAC-TIME vertical model: load from deflection, loaded and effective rolling
 * radius, wheel bottoming.  The seed's PAC2002 chapter, "Contact Point and Normal Load
 * Calculation" (eq. 8-14) and "Wheel Bottoming", reconstructed from the extracted text with
 * tire-models.md §3.8.  SI, ISO W axes (Fz > 0 is load).
 *
 *   deflection   rho = R0 - Rl + QV1 R0 (Omega R0/V0)^2           (eq. 10: the free radius grows
 *                                                                  with the spin, V0 = LONGVL)
 *   load         Fz = S * Fe(rho) + Kz rho_dot,  Fz >= 0,          (eq. 8, 9)
 *                S  = 1 + QV2 |Omega| R0/V0 - (QFCX1 Fx/Fz0)^2 - (QFCY1 Fy/Fz0)^2 + QFCG1 gamma^2
 *                Fe = LCZ Fz0 (QFZ1 rho/R0 + QFZ2 (rho/R0)^2), QFZ1 = Cz R0/Fz0 when 0 or absent
 *                     (the seed: "If qFz1 is zero, qFz1 will be CzR0/Fz0"), Cz = VERTICAL_STIFFNESS,
 *                   = LCZ * [DEFLECTION_LOAD_CURVE](rho) when the file has that curve (a not-a-knot
 *                     cubic spline through {pen fz}, inter- and extrapolated, as the seed says;
 *                     it replaces the polynomial, S still multiplies it).
 *                With none of QFZ1, QFZ2, QV2, QFCX1, QFCY1, QFCG1 this is eq. 9, Cz rho LCZ + Kz
 *                rho_dot, so one formula serves both ("compatible with previous versions").
 *                LCZ scales the elastic part only (eq. 9 shows it on Cz rho).  The key names
 *                QFCX1, QFCY1, QFCG1 are the seed's; QFCX, QFCY, QFCG are read as aliases.
 *   Fx, Fy in S  the forces depend on Fz and Fz on them: with a penetration given, the adapter
 *                iterates Fz -> forces -> Fz to a fixed point (converges: dS/dFz is a few
 *                percent for real coefficients); with a load given, S uses the forces at it.
 *   effective rolling radius (eq. 11-14)
 *                Re = R0 + QV1 R0 (Omega R0/V0)^2 - rho_Fz0 (DREFF atan(BREFF rho_d) + FREFF rho_d),
 *                rho_d = rho/rho_Fz0, rho_Fz0 = Fz0/(Cz' LCZ), Cz' = QFZ1 Fz0/R0 (= Cz when QFZ1
 *                is not given).  The seed writes the law in the dimensionless deflection (MFeval
 *                writes Fz/Fz0; the two agree for a linear tire).
 *   loaded radius  Rl = R0 + QV1 R0 (Omega R0/V0)^2 - rho.
 *   bottoming    [BOTTOMING_CURVE] {pen fz} (not-a-knot spline, result >= 0) of the rim
 *                penetration; the rim sits at BOTTOMING_RADIUS ([DIMENSION]; RIM_RADIUS when
 *                absent; 0 = no bottoming) and is RIM_WIDTH wide (WIDTH when absent).  With the
 *                geometric tire penetration p = R0 - Rl, half-width h = RIM_WIDTH/2 |tan gamma|:
 *                  c = p - (R0 - BOTTOMING_RADIUS)      (rim penetration at the wheel plane)
 *                  c + h <= 0: no rim contact;
 *                  c - h < 0 (one edge): d = h + c, Pen_rim = d^2 / (2 RIM_WIDTH |tan gamma|),
 *                      S_rim = RIM_WIDTH/2 - min(RIM_WIDTH, d/|tan gamma|)/3
 *                      (the seed prints "max(width, ...)"; the centroid of the triangular
 *                      footprint of length d/|tan gamma| from the edge needs min);
 *                  else (full width): Pen_rim = c, S_rim = RIM_WIDTH^2 |tan gamma| / (12 c).
 *                Fz_rim adds to Fz (not to the Fz of Fx, Fy, My, Mz, as the seed says) and
 *                Fz_rim S_rim sgn(gamma) to Mx (the lower rim edge is on the side the top
 *                leans to).
 *   MF 6.x files (p->mf6, FITTYP 61/62) use the same law with their own names and pressure
 *                Q_V1, Q_V2, Q_FZ2, Q_FCX, Q_FCY for QV1, QV2, QFZ2, QFCX1, QFCY1 (the 5.x names
 *                win when both are given); Q_FZ1 (absent) = sqrt((Cz R0/Fz0)^2 - 4 Q_FZ2); the
 *                stiffness at the file's INFLPRES is Cz (1 + PFZ1 dpi), folded into lcz so it
 *                scales Fe and rho_Fz0 of Re alike (tire-models.md §3.8, MFeval
 *                calculateRhoRl61).  The free radius is R_omega = R0 (Q_RE0 + Q_V1 (Omega
 *                R0/V0)^2) (MFeval calculateRe; Q_RE0 = 1 when absent): R0 (Q_RE0 - 1) is added
 *                to the growth, so loaded radius, deflection and Re all start from it.
 *   MF 6.2 files (FITTYP 62; the MF-Tyre/MF-Swift 6.2 equation manual as MFeval's calculateFz62
 *                writes it) add camber and the lateral force's camber shift to the load law, at
 *                the free-rolling deflection rho (rho_zfr) and loaded radius Rl = R_omega - rho:
 *                  rho_zg = ((Q_CAM1 Rl + Q_CAM2 Rl^2)/(Q_CAM1 R_omega + Q_CAM2 R_omega^2))^2
 *                           (rtw/8) |tan gamma| - Q_CAM3 rho |gamma|,
 *                           rtw = (1.075 - 0.5 ASPECT_RATIO) WIDTH   (the manual writes both
 *                           brackets times gamma, which cancels; 0 when Q_CAM1 = Q_CAM2 = 0)
 *                  rho_z  = rho + rho_zg                          (the deflection that carries load)
 *                  Sfyg   = (Q_FYS1 + Q_FYS2 Rl/R_omega + Q_FYS3 (Rl/R_omega)^2) gamma
 *                  Fz     = S(Fx, Fy') Fe(rho_z),  Fy' = (rho_z/R0)^Q_FCY2 (Fy - Sfyg)
 *                with S and Fe the 6.1 law above; with Q_FCY2, Q_CAM1-3, Q_FYS1-3 zero every
 *                step is exact (x + 0, 1 * x), so a 6.2 file gives the 6.1 (and MF 5.2) numbers
 *                bit for bit.  With a load given the deflection is found by a bracketed secant
 *                (regula falsi, Illinois) on Fz(rho), not in closed form.
 *                Not read: 6.1's Q_CAM, the contact-patch Q_RA*, Q_RB*, BOTTOM_OFFST and
 *                BOTTOM_STIFF (the rim is [BOTTOMING_CURVE]'s). */
#ifndef ADMRUN_TIRE_MF52_VERTICAL_H
#define ADMRUN_TIRE_MF52_VERTICAL_H

#include "parser/diag.h"
#include "parser/teimorbit.h"
#include "tire/mf52_params.h"
#include "tire/tire_load_curve.h"

typedef struct mf52_vertical {
    double r0, fz0, v0;        /* UNLOADED_RADIUS, FNOMIN, LONGVL (0: no speed terms) */
    double lcz, kz;            /* LCZ, VERTICAL_DAMPING */
    double qfz1, qfz2;         /* qfz1 already replaced by Cz R0/Fz0 when 0 */
    double qv1, qv2, qfcx, qfcy, qfcg;
    double breff, dreff, freff, rho_fz0;
    double bottoming_radius, rim_width;
    int forces_in_load;        /* QFCX1 or QFCY1 non-zero: Fz depends on Fx, Fy */
    double re0_offset;         /* MF 6.x R0 (Q_RE0 - 1): the free radius is R0 Q_RE0 (0 else) */
    int mf62;                  /* FITTYP 62: the 6.2 load law below */
    double qfcy2, qcam1, qcam2, qcam3, qfys1, qfys2, qfys3, rtw;
    tire_load_curve load_curve, bottoming_curve;
} mf52_vertical;

/* Reads the vertical parameters (p from mf52_load_teim of the same file).  0, or non-zero with
 * errors in d (a missing or non-positive VERTICAL_STIFFNESS, a bad curve, speed terms without
 * LONGVL). */
int mf52_vertical_load(const teim_file *f, const mf52_params *p, mf52_vertical *v, diag_list *d);
void mf52_vertical_free(mf52_vertical *v);

/* MF 6.x: v at the pressure increment dpi instead of the file's (the stiffness factor
 * 1 + PFZ1 dpi re-applied to LCZ and rho_Fz0).  -1 (v untouched) when the factor is not
 * positive. */
int mf52_vertical_at_pressure(mf52_vertical *v, const mf52_params *p, double dpi);
/* QV1 R0 (Omega R0/V0)^2: the growth of the free radius with the spin. */
double mf52_radius_growth(const mf52_vertical *v, double omega);
/* S of eq. 8 (speed, force and camber factor of the stiffness). */
double mf52_load_factor(const mf52_vertical *v, double omega, double fx, double fy,
                               double gamma);
/* Fe(rho): the elastic load at deflection rho (0 for rho <= 0), LCZ applied. */
double mf52_elastic_load(const mf52_vertical *v, double rho);
/* The deflection rho >= 0 with S * Fe(rho) = fz (0 for fz <= 0). */
double mf52_deflection_at_load(const mf52_vertical *v, double fz, double S);
/* The elastic load (no damping, no rim) at the free-rolling deflection rho (with the spin
 * growth) for the in-plane forces fx, fy and inclination gamma: S Fe(rho), or MF 6.2's law. */
double mf52_vertical_elastic(const mf52_vertical *v, double rho, double omega, double fx,
                             double fy, double gamma);
/* The deflection rho >= 0 with mf52_vertical_elastic(rho, ...) = fz (0 for fz <= 0; NaN when no
 * deflection carries it). */
double mf52_vertical_deflection(const mf52_vertical *v, double fz, double omega, double fx,
                                double fy, double gamma);
/* Re at deflection rho and spin omega (eq. 11-14). */
double mf52_effective_radius(const mf52_vertical *v, double rho, double omega);
/* The rim's load and its lateral offset (m, from the wheel plane, >= 0) at the geometric
 * penetration pen and inclination gamma.  0 without a [BOTTOMING_CURVE]. */
double mf52_bottoming_load(const mf52_vertical *v, double pen, double gamma, double *offset);

#endif
