/* Pacejka '89, PROPERTY_FILE_FORMAT = 'PAC89', as the seed's chapter "Using Pacejka '89 Handling
 * Force Model" writes it: coefficients a0...a13 ([LATERAL_COEFFICIENTS]), b0...b10
 * ([LONGITUDINAL_COEFFICIENTS]), c0...c17 ([ALIGNING_COEFFICIENTS]), not converted by [UNITS];
 * Fz in kN, kappa in %, alpha and gamma in degrees.  Everything the two Pacejka models share
 * (vertical force, combined slip, Mx, the Fx term of Mz, My, smoothing, USE_MODE, relaxation)
 * is in tire/pac_legacy.c.
 *
 *   Fx: C = b0, D = b1 Fz^2 + b2 Fz, BCD = (b3 Fz^2 + b4 Fz) exp(-b5 Fz), E = b6 Fz^2 + b7 Fz + b8,
 *       Sh = b9 Fz + b10, Sv = 0, X1 = kappa + Sh
 *   Fy: C = a0, D = a1 Fz^2 + a2 Fz, BCD = a3 sin(2 atan(Fz / a4)) (1 - a5 |gamma|),
 *       E = a6 Fz + a7, Sh = a9 Fz + a10 + a8 gamma, Sv = a11 Fz gamma + a12 Fz + a13, X1 = alpha + Sh
 *   Mz: C = c0, D = c1 Fz^2 + c2 Fz, BCD = (c3 Fz^2 + c4 Fz)(1 - c6 |gamma|) exp(-c5 Fz),
 *       E = (c7 Fz^2 + c8 Fz + c9)(1 - c10 |gamma|), Sh = c11 gamma + c12 Fz + c13,
 *       Sv = (c14 Fz^2 + c15 Fz) gamma + c16 Fz + c17, X1 = alpha + Sh
 *   each F = D sin(C atan(B X1 - E (B X1 - atan(B X1)))) + Sv, B = BCD / (C D).
 *
 * Axes: the seed's "modified SAE" table.  Its outputs are SAE (Fy positive in a right turn, i.e.
 * to the right; Mz positive in a left turn, i.e. clockwise seen from above, about SAE z down;
 * Fx positive in traction; kappa positive in traction), its inputs are not: the side-slip angle
 * is "positive in a right turn" and the inclination "positive when the top of the tire tilts to
 * the right".  Conversions from and to the interface's ISO W (x forward, y left, z up):
 *   alpha89 = +alpha_iso   (in a right turn the contact point slides to the left, +y in W, so
 *                           alpha_iso = atan(Vsy / |Vx|) > 0 too)
 *   gamma89 = +gamma_iso   (both positive with the top to the right seen from behind: ISO
 *                           inclination is the rotation about x of W, towards -y)
 *   kappa89 = 100 kappa_iso, Fx_iso = Fx89
 *   Fy_iso = -Fy89, Mz_iso = -Mz89   (SAE y and z are -y, -z of W)
 * The seed's example confirms each: its cornering stiffness BCDy > 0 with Fy89 > 0 in a right
 * turn gives Fy_iso < 0 for alpha_iso > 0; BCDz < 0 gives Mz_iso > 0 there (positive pneumatic
 * trail); a11 > 0 gives a camber thrust toward the side the tire leans to.  (The table stars the
 * inclination as "opposite to standard SAE" while its words are the SAE definition; the words
 * and the example's a11 agree, so the words are used.) */
#include <math.h>

#include "tire/pac_legacy.h"

static void pac89_pure(const pacl_coeffs *k, double fz, double kappa, double alpha, double gamma,
                       pacl_curve *x, pacl_curve *y, pacl_curve *z)
{
    const double *a = k->a, *b = k->b, *c = k->c;
    double fz2 = fz * fz, ag = fabs(gamma);

    x->C = b[0];
    x->D = b[1] * fz2 + b[2] * fz;
    x->BCD = (b[3] * fz2 + b[4] * fz) * exp(-b[5] * fz);
    x->E = b[6] * fz2 + b[7] * fz + b[8];
    x->Sh = b[9] * fz + b[10];
    x->Sv = 0.0;
    x->X1 = kappa + x->Sh;

    y->C = a[0];
    y->D = a[1] * fz2 + a[2] * fz;
    y->BCD = a[3] * sin(2.0 * atan(fz / a[4])) * (1.0 - a[5] * ag);
    y->E = a[6] * fz + a[7];
    y->Sh = a[9] * fz + a[10] + a[8] * gamma;
    y->Sv = a[11] * fz * gamma + a[12] * fz + a[13];
    y->X1 = alpha + y->Sh;

    z->C = c[0];
    z->D = c[1] * fz2 + c[2] * fz;
    z->BCD = (c[3] * fz2 + c[4] * fz) * (1.0 - c[6] * ag) * exp(-c[5] * fz);
    z->E = (c[7] * fz2 + c[8] * fz + c[9]) * (1.0 - c[10] * ag);
    z->Sh = c[11] * gamma + c[12] * fz + c[13];
    z->Sv = (c[14] * fz2 + c[15] * fz) * gamma + c[16] * fz + c[17];
    z->X1 = alpha + z->Sh;
}

static const pacl_variant pac89_variant = {
    .name = "PAC89",
    .letters = "abc",
    .n_lat = 14,
    .n_lon = 11,
    .n_aln = 18,
    .has_scaling = 0,
    .pure = pac89_pure,
    .alpha_sign = 1.0,
    .gamma_sign = 1.0,
    .fy_sign = -1.0,
    .mz_sign = -1.0,
};

static void *pac89_load(const teim_file *f, diag_list *d) { return pacl_load(f, d, &pac89_variant); }

static const char *const pac89_formats[] = {"PAC89", NULL};

const tire_model_ops tire_model_pac89 = {
    .name = "PAC89",
    .formats = pac89_formats,
    .load = pac89_load,
    .free = pacl_free,
    .nstates = pacl_nstates,
    .eval_steady = pacl_steady,
    .eval_transient = pacl_transient,
    .rolling_radius = pacl_rolling_radius,
    .penetration_at_load = pacl_penetration_at_load,
    .channel_names = pacl_channel_names,
};
