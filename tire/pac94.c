/* Pacejka '94, PROPERTY_FILE_FORMAT = 'PAC94', as the seed's chapter "Using Pacejka '94 Handling
 * Force Model" writes it: coefficients A0...A17, B0...B13, C0...C20 and the scale factors DLAT,
 * DLON, BCDLAT, BCDLON of [SCALING_COEFFICIENTS] (1 when absent), not converted by [UNITS];
 * Fz in kN, kappa in %, alpha and gamma in degrees.  Everything the two Pacejka models share is
 * in tire/pac_legacy.c.  SIGN(1, X1) is Fortran's: +1 for X1 >= 0.
 *
 *   Fx: C = B0, D = (B1 Fz^2 + B2 Fz) DLON, BCD = (B3 Fz^2 + B4 Fz) exp(-B5 Fz) BCDLON,
 *       Sh = B9 Fz + B10, Sv = B11 Fz + B12, X1 = kappa + Sh,
 *       E = ((B6 Fz + B7) Fz + B8)(1 - B13 SIGN(1, X1))
 *   Fy: C = A0, D = (A1 Fz + A2)(1 - A15 gamma^2) Fz DLAT,
 *       BCD = A3 sin(2 atan(Fz / A4))(1 - A5 |gamma|) BCDLAT,
 *       Sh = A8 Fz + A9 + A10 gamma, Sv = A11 Fz + A12 + (A13 Fz^2 + A14 Fz) gamma, X1 = alpha + Sh,
 *       E = (A6 Fz + A7)(1 - (A16 gamma + A17) SIGN(1, X1))
 *   Mz: C = C0, D = (C1 Fz^2 + C2 Fz)(1 - C18 gamma^2),
 *       BCD = (C3 Fz^2 + C4 Fz)(1 - C6 |gamma|) exp(-C5 Fz),
 *       Sh = C11 Fz + C12 + C13 gamma, Sv = C14 Fz + C15 + (C16 Fz^2 + C17 Fz) gamma, X1 = alpha + Sh,
 *       E = (C7 Fz^2 + C8 Fz + C9)(1 - (C19 gamma + C20) SIGN(1, X1)) / (1 - C10 |gamma|)
 *   each F = D sin(C atan(B X1 - E (B X1 - atan(B X1)))) + Sv, B = BCD / (C D).
 *
 * Axes.  The seed's table for '94 is standard SAE: side slip "positive in a left turn", the
 * inclination positive with the top to the right, Mz "positive in a left turn" (clockwise seen
 * from above), Fx and kappa positive in traction, and Fy "positive in a right turn".  Those four
 * input/moment rows are used as printed:
 *   alpha94 = -alpha_iso, gamma94 = +gamma_iso (the top to the right, -y of W, in both),
 *   kappa94 = 100 kappa_iso, Fx_iso = Fx94, Mz_iso = -Mz94.
 * The Fy row is not: the seed's own example file cannot be a tire under it.  Its BCDy
 * (A3 sin(2 atan(Fz/A4)), A3 and A4 both negative) and its BCDz are both positive, i.e. Fy94
 * and Mz94 rise together with alpha94, while in any right-handed axes a tire's aligning
 * moment and side force have opposite signs at small slip (positive pneumatic trail, Mz = -t Fy).
 * With the Fy row as printed that file would push outward in every turn; its camber terms
 * (A10 Sh with BCDy, A13, A14) would push away from the lean.  Read with Fy94 positive to the
 * left (Fy_iso = +Fy94) every sign of the example is physical: Fy < 0 for alpha_iso > 0, the
 * trail positive, the camber thrust toward the lean.  So
 *   Fy_iso = +Fy94,
 * the one reading consistent with the only '94 data the seed gives (admrun's choice; a file
 * that follows the printed Fy row literally would come out with a negative trail, which
 * `admrun tire eval` shows at once).  The Mx and Fx-on-Mz terms are formed from the ISO forces
 * (tire/pac_legacy.c), so they do not depend on this choice. */
#include <math.h>

#include "tire/pac_legacy.h"

static void pac94_pure(const pacl_coeffs *k, double fz, double kappa, double alpha, double gamma,
                       pacl_curve *x, pacl_curve *y, pacl_curve *z)
{
    const double *a = k->a, *b = k->b, *c = k->c;
    double fz2 = fz * fz, ag = fabs(gamma), g2 = gamma * gamma;

    x->C = b[0];
    x->D = (b[1] * fz2 + b[2] * fz) * k->dlon;
    x->BCD = (b[3] * fz2 + b[4] * fz) * exp(-b[5] * fz) * k->bcdlon;
    x->Sh = b[9] * fz + b[10];
    x->Sv = b[11] * fz + b[12];
    x->X1 = kappa + x->Sh;
    x->E = ((b[6] * fz + b[7]) * fz + b[8]) * (1.0 - b[13] * pacl_sign1(x->X1));

    y->C = a[0];
    y->D = (a[1] * fz + a[2]) * (1.0 - a[15] * g2) * fz * k->dlat;
    y->BCD = a[3] * sin(2.0 * atan(fz / a[4])) * (1.0 - a[5] * ag) * k->bcdlat;
    y->Sh = a[8] * fz + a[9] + a[10] * gamma;
    y->Sv = a[11] * fz + a[12] + (a[13] * fz2 + a[14] * fz) * gamma;
    y->X1 = alpha + y->Sh;
    y->E = (a[6] * fz + a[7]) * (1.0 - (a[16] * gamma + a[17]) * pacl_sign1(y->X1));

    z->C = c[0];
    z->D = (c[1] * fz2 + c[2] * fz) * (1.0 - c[18] * g2);
    z->BCD = (c[3] * fz2 + c[4] * fz) * (1.0 - c[6] * ag) * exp(-c[5] * fz);
    z->Sh = c[11] * fz + c[12] + c[13] * gamma;
    z->Sv = c[14] * fz + c[15] + (c[16] * fz2 + c[17] * fz) * gamma;
    z->X1 = alpha + z->Sh;
    z->E = (c[7] * fz2 + c[8] * fz + c[9]) * (1.0 - (c[19] * gamma + c[20]) * pacl_sign1(z->X1))
           / (1.0 - c[10] * ag);
}

static const pacl_variant pac94_variant = {
    .name = "PAC94",
    .letters = "ABC",
    .n_lat = 18,
    .n_lon = 14,
    .n_aln = 21,
    .has_scaling = 1,
    .pure = pac94_pure,
    .alpha_sign = -1.0,
    .gamma_sign = 1.0,
    .fy_sign = 1.0,
    .mz_sign = -1.0,
};

static void *pac94_load(const teim_file *f, diag_list *d) { return pacl_load(f, d, &pac94_variant); }

static const char *const pac94_formats[] = {"PAC94", NULL};

const tire_model_ops tire_model_pac94 = {
    .name = "PAC94",
    .formats = pac94_formats,
    .load = pac94_load,
    .free = pacl_free,
    .nstates = pacl_nstates,
    .eval_steady = pacl_steady,
    .eval_transient = pacl_transient,
    .rolling_radius = pacl_rolling_radius,
    .penetration_at_load = pacl_penetration_at_load,
    .channel_names = pacl_channel_names,
};
