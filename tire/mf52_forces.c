/* PAC2002 / MF 5.2 steady-state equations (see mf52_forces.h).  Equation numbers "eq. N" are the
 * seed's PAC2002 chapter; its formulas were reconstructed with tire-models.md §3.  Where the seed
 * text and the public MF 5.2 sources differ, the comment says which was taken and why. */
#include "tire/mf52_forces.h"

#include <math.h>
#include <string.h>

#include "tire/mf52_internal.h"

#define P(name) (p->v[MF52_##name])

static const double pi = 3.14159265358979323846;

static double sgn(double x) { return x < 0.0 ? -1.0 : 1.0; } /* sgn(0) = +1, as MF-Tyre */
static double at_most_one(double e) { return e > 1.0 ? 1.0 : e; } /* curvature factors E <= 1 */
/* cos(atan(x)) = 1/sqrt(1 + x^2) exactly, at a fraction of the cost (the weighting functions and
 * the residual moment use it at every evaluation). */
static double cos_atan(double x) { return 1.0 / sqrt(1.0 + x * x); }

double mf52_sine_formula(double B, double C, double D, double E, double x)
{
    double bx = B * x;
    return D * sin(C * atan(bx - E * (bx - atan(bx))));
}

double mf52_cosine_formula(double B, double C, double E, double x)
{
    double bx = B * x;
    return cos(C * atan(bx - E * (bx - atan(bx))));
}

double mf52_stiffness_factor(double K, double C, double D)
{
    double cd = C * D;
    return cd != 0.0 ? K / cd : 0.0;
}

/* Pure longitudinal slip, eq. 19-30. */
static void longitudinal_pure(const mf52_params *p, const mf52_point *pt, mf52_outputs *o)
{
    double dfz = pt->dfz, Fz = pt->Fz;
    o->SHx = (P(PHX1) + P(PHX2) * dfz) * P(LHX);                                  /* eq. 29 */
    double kx = pt->kappa + o->SHx;                                                 /* eq. 21 */
    o->Cx = P(PCX1) * P(LCX);                                                       /* eq. 23 */
    o->mux = (P(PDX1) + P(PDX2) * dfz) * (1.0 - P(PDX3) * pt->gamma_x * pt->gamma_x) *
             pt->lmux;                                                              /* eq. 25 */
    if (pt->ts) mf52_zeta_longitudinal(pt->ts, pt->R0, dfz, pt->kappa, pt->zeta);
    double zeta1 = pt->zeta->z[1];
    o->Dx = o->mux * Fz * zeta1;                                                    /* eq. 24 */
    o->Ex = at_most_one((P(PEX1) + P(PEX2) * dfz + P(PEX3) * dfz * dfz) *
                        (1.0 - P(PEX4) * sgn(kx)) * P(LEX));                        /* eq. 26 */
    o->Kxk = Fz * (P(PKX1) + P(PKX2) * dfz) * exp(P(PKX3) * dfz) * P(LKX);          /* eq. 27 */
    o->Bx = mf52_stiffness_factor(o->Kxk, o->Cx, o->Dx);                            /* eq. 28 */
    o->SVx = Fz * (P(PVX1) + P(PVX2) * dfz) * P(LVX) * pt->lmux * zeta1;            /* eq. 30 */
    o->Fx0 = mf52_sine_formula(o->Bx, o->Cx, o->Dx, o->Ex, kx) + o->SVx;            /* eq. 20 */
}

/* Pure side slip, eq. 31-43 with the turn-slip factors zeta0, zeta2, zeta3, zeta4
 * (tire/mf52_turn_slip.h; all 1, zeta0 = 1, without turn slip).  Returns the force the pneumatic
 * trail multiplies in Mz0 (eq. 45: Fy0 itself). */
static double lateral_pure(const mf52_params *p, const mf52_point *pt, mf52_outputs *o)
{
    double dfz = pt->dfz, Fz = pt->Fz, gy = pt->gamma_y;
    o->Kyg = 0.0;
    o->Cy = P(PCY1) * P(LCY);                                                       /* eq. 35 */
    o->muy = (P(PDY1) + P(PDY2) * dfz) * (1.0 - P(PDY3) * gy * gy) * pt->lmuy;      /* eq. 37 */
    mf52_zeta *z = pt->zeta;
    if (pt->ts) mf52_zeta_lateral_peak(pt->ts, pt->R0, dfz, pt->alpha, z);
    o->Dy = o->muy * Fz * z->z[2];                                                  /* eq. 36 */
    /* eq. 39-40: Ky0 = PKY1 Fz0 sin(2 atan(Fz/(PKY2 Fz0 LFZO))) LFZO LKY,
     * Ky = Ky0 (1 - PKY3 |gamma_y|) */
    double u = Fz / (P(PKY2) * pt->Fz0p); /* sin(2 atan(u)) = 2u/(1 + u^2) */
    double ky0 = P(PKY1) * pt->Fz0p * (2.0 * u / (1.0 + u * u)) * P(LKY);
    o->Kya = ky0 * (1.0 - P(PKY3) * fabs(gy)) * z->z[3];                            /* eq. 40 */
    double svyg = Fz * (P(PVY3) + P(PVY4) * dfz) * gy * pt->lmuy * z->z[2];
    o->SVy = Fz * (P(PVY1) + P(PVY2) * dfz) * P(LVY) * pt->lmuy * z->z[2] + svyg;   /* eq. 43 */
    if (pt->ts) {
        double kyg0 = P(PHY3) * ky0 + Fz * (P(PVY3) + P(PVY4) * dfz);               /* eq. 44 */
        /* the spin's lateral shift acts in the direction of travel (sgn(Vx) in the seed),
           which a wheel at rest does not have: faded in linearly below VXLOW (our choice;
           sgn(0) would give a wheel turned at standstill a side force of ~0.8 Fz) */
        double vxlow = P(VXLOW) > 0.0 ? P(VXLOW) : 1.0;
        double direction = fmax(-1.0, fmin(1.0, pt->vcx / vxlow));
        mf52_zeta_lateral_shift(pt->ts, pt->R0, dfz, ky0, kyg0, o->Kya, svyg, direction, z);
    }
    /* zeta4 - 1 only with turn slip: adding 1 - 1 is not exact and would move the result off
       MF 5.2 (and MF 6.1's reduction to it) by an ulp */
    double shy_spin = pt->ts ? z->z[4] - 1.0 : 0.0;
    o->SHy = (P(PHY1) + P(PHY2) * dfz) * P(LHY) + P(PHY3) * gy * z->z[0] + shy_spin; /* eq. 42 */
    double ay = pt->alpha + o->SHy;                                                 /* eq. 33 */
    o->Ey = at_most_one((P(PEY1) + P(PEY2) * dfz) * (1.0 - (P(PEY3) + P(PEY4) * gy) * sgn(ay)) *
                        P(LEY));                                                    /* eq. 38 */
    o->By = mf52_stiffness_factor(o->Kya, o->Cy, o->Dy);                            /* eq. 41 */
    o->Fy0 = mf52_sine_formula(o->By, o->Cy, o->Dy, o->Ey, ay) + o->SVy;            /* eq. 32 */
    return o->Fy0;
}

/* Pure aligning-moment coefficients, eq. 46-58 with the turn-slip factors zeta0, zeta2, zeta5,
 * zeta6, zeta8 (zeta7 = Cr is set by the caller, it needs Gyk).  Bt takes Fz0' in Dt as MF 5.2
 * (tire-models.md §3.4; the seed writes Fz0 with Fz0' = LFZO Fz0 defined just before). */
static void aligning_coefficients(const mf52_params *p, const mf52_point *pt, mf52_outputs *o)
{
    double dfz = pt->dfz, Fz = pt->Fz, gz = pt->gamma_z;
    mf52_zeta *z = pt->zeta;
    if (pt->ts)
        mf52_zeta_aligning(pt->ts, pt->R0, Fz, pt->Fz0, dfz, o->muy, P(QDZ8), P(QDZ9), z);
    o->SHt = P(QHZ1) + P(QHZ2) * dfz + (P(QHZ3) + P(QHZ4) * dfz) * gz;             /* eq. 58 */
    o->SHf = o->SHy + (o->Kya != 0.0 ? o->SVy / o->Kya : 0.0);                      /* eq. 50 */
    o->Bt = (P(QBZ1) + P(QBZ2) * dfz + P(QBZ3) * dfz * dfz) *
            (1.0 + P(QBZ4) * gz + P(QBZ5) * fabs(gz)) * pt->lkmuy;                  /* eq. 52 */
    o->Ct = P(QCZ1);                                                                /* eq. 53 */
    o->Dt = Fz * (P(QDZ1) + P(QDZ2) * dfz) * (1.0 + P(QDZ3) * gz + P(QDZ4) * gz * gz) *
            (pt->R0 / pt->Fz0p) * P(LTR) * pt->zeta->z[5];                          /* eq. 54 */
    double at = pt->alpha + o->SHt;                                                 /* eq. 47 */
    o->Et = at_most_one((P(QEZ1) + P(QEZ2) * dfz + P(QEZ3) * dfz * dfz) *
                        (1.0 + (P(QEZ4) + P(QEZ5) * gz) * (2.0 / pi) *
                                   atan(o->Bt * o->Ct * at)));                      /* eq. 55 */
    o->Br = (P(QBZ9) * pt->lkmuy + P(QBZ10) * o->By * o->Cy) * z->z[6];             /* eq. 56 */
    o->Dr = Fz * ((P(QDZ6) + P(QDZ7) * dfz) * P(LRES) * z->z[2] +
                  (P(QDZ8) + P(QDZ9) * dfz) * gz * z->z[0]) * pt->R0 * pt->lmuy +
            (pt->ts ? z->z[8] - 1.0 : 0.0);                                         /* eq. 57 */
}

/* Pneumatic trail at slip angle x (eq. 46) and residual moment at x (eq. 48, Cr = zeta7, 1 without
 * turn slip); both carry cos(alpha) of the actual slip angle. */
static double trail_at(const mf52_outputs *o, double x, double cos_alpha)
{
    return o->Dt * mf52_cosine_formula(o->Bt, o->Ct, o->Et, x) * cos_alpha;
}

static double residual_at(const mf52_outputs *o, double x, double cos_alpha, double Cr)
{
    if (Cr == 1.0) return o->Dr * cos_atan(o->Br * x) * cos_alpha;
    return o->Dr * cos(Cr * atan(o->Br * x)) * cos_alpha;
}

/* Combined slip with the cosine weighting functions, eq. 60-79.  Sets Fx, Fy, Gxa, Gyk, SVyk. */
static void combined_weighting(const mf52_params *p, const mf52_point *pt, mf52_outputs *o)
{
    double dfz = pt->dfz, a = pt->alpha, k = pt->kappa;
    /* Fx: eq. 61-68 */
    double Bxa = P(RBX1) * cos_atan(P(RBX2) * k) * P(LXAL);
    double Cxa = P(RCX1);
    double Exa = at_most_one(P(REX1) + P(REX2) * dfz);
    double SHxa = P(RHX1);
    o->Gxa = mf52_cosine_formula(Bxa, Cxa, Exa, a + SHxa) /
             mf52_cosine_formula(Bxa, Cxa, Exa, SHxa);
    o->Fx = o->Gxa * o->Fx0;
    /* Fy: eq. 69-79 */
    double Byk = P(RBY1) * cos_atan(P(RBY2) * (a - P(RBY3))) * P(LYKA);
    double Cyk = P(RCY1);
    double Eyk = at_most_one(P(REY1) + P(REY2) * dfz);
    double SHyk = P(RHY1) + P(RHY2) * dfz;
    double DVyk = o->muy * pt->Fz * (P(RVY1) + P(RVY2) * dfz + P(RVY3) * pt->gamma) *
                  cos_atan(P(RVY4) * a);                                            /* eq. 78 */
    o->SVyk = DVyk * sin(P(RVY5) * atan(P(RVY6) * k)) * P(LVYKA);                   /* eq. 77 */
    o->Gyk = mf52_cosine_formula(Byk, Cyk, Eyk, k + SHyk) /
             mf52_cosine_formula(Byk, Cyk, Eyk, SHyk);
    o->Fy = o->Gyk * o->Fy0 + o->SVyk;
}

/* Combined slip by MSC's friction ellipse (seed, "Combined Slip with friction ellipse").  The
 * seed's
 *   mu_x = 1/sqrt((1/mu_x,act)^2 + (tan(beta)/mu_y,max)^2),
 *   mu_y = tan(beta)/sqrt((1/mu_x,max)^2 + (tan(beta)/mu_y,act)^2),
 *   tan(beta) = |alpha*|/|kappa_c|,   Fx = Fx0 mu_x/mu_x,act,   Fy = Fy0 mu_y/mu_y,act
 * is rewritten here with the slips multiplied through, which is the same algebra but stays
 * finite at kappa_c = 0 or a zero pure force:
 *   Fx/Fx0 = |kc| mu_y,max / sqrt(kc^2 mu_y,max^2 + a*^2 mu_x,act^2)
 *   Fy/Fy0 = |a*| mu_x,max / sqrt(kc^2 mu_y,act^2 + a*^2 mu_x,max^2)
 * At kc = a* = 0 (or a degenerate zero denominator) the pure forces are kept. */
void mf52_combined_ellipse(const mf52_point *pt, mf52_outputs *o)
{
    double kc = pt->kappa + o->SHx + (o->Kxk != 0.0 ? o->SVx / o->Kxk : 0.0);
    double ac = pt->alpha + o->SHy + (o->Kya != 0.0 ? o->SVy / o->Kya : 0.0);
    double as = sin(ac);
    double mux_act = fabs((o->Fx0 - o->SVx) / pt->Fz), muy_act = fabs((o->Fy0 - o->SVy) / pt->Fz);
    double mux_max = fabs(o->Dx / pt->Fz), muy_max = fabs(o->Dy / pt->Fz);
    double dx = sqrt(kc * kc * muy_max * muy_max + as * as * mux_act * mux_act);
    double dy = sqrt(kc * kc * muy_act * muy_act + as * as * mux_max * mux_max);
    double fx = dx > 0.0 ? fabs(kc) * muy_max / dx : 1.0;
    double fy = dy > 0.0 ? fabs(as) * mux_max / dy : 1.0;
    o->Gxa = fx;
    o->Gyk = fy;
    o->SVyk = 0.0;
    o->Fx = fx * o->Fx0;
    o->Fy = fy * o->Fy0;
}

/* Aligning moment at combined slip, eq. 80-87: Mz = -t(alpha_t,eq) F'y + Mzr(alpha_r,eq) + s Fx.
 * F'y: PAC2002 Fy - SVyk (= Gyk Fy0) with camber, as TNO's MF 5.2 and MFeval (the seed's subscript
 * "gamma = 0" on F'y is read as MF 6's Fy0(gamma=0), which is not MF 5.2); PAC-TIME
 * Gyk (Fy0 - SVy)|gamma=0, so that at kappa = 0 it reduces to PAC-TIME's own Mz0 (eq. 44). */
void mf52_aligning_combined(const mf52_params *p, const mf52_point *pt, mf52_outputs *o,
                            double fy_trail, double cos_alpha)
{
    double ratio = o->Kya != 0.0 ? o->Kxk / o->Kya : 0.0;
    double k2 = ratio * ratio * pt->kappa * pt->kappa;
    double at = pt->alpha + o->SHt, ar = pt->alpha + o->SHf;
    double at_eq = atan(sqrt(tan(at) * tan(at) + k2)) * sgn(at);                    /* eq. 86 */
    double ar_eq = atan(sqrt(tan(ar) * tan(ar) + k2)) * sgn(ar);                    /* eq. 87 */
    double Fyp = o->Gyk * fy_trail;
    o->s = pt->R0 * (P(SSZ1) + P(SSZ2) * (o->Fy / pt->Fz0) + (P(SSZ3) + P(SSZ4) * pt->dfz) *
                                                                 pt->gamma_z) * P(LS);
    o->t = trail_at(o, at_eq, cos_alpha);
    double Cr = pt->ts ? mf52_zeta7(pt->ts, pt->R0, o->Gyk, pt->zeta) : 1.0;
    pt->zeta->z[7] = Cr;
    o->Mzr = residual_at(o, ar_eq, cos_alpha, Cr);
    o->Mz = -o->t * Fyp + o->Mzr + o->s * o->Fx;
}

/* Overturning moment, eq. 88: Mx = R0 Fz (QSX1 LVMX - QSX2 gamma + QSX3 Fy/Fz0) LMX.  The TNO
 * terms QSX4-QSX14 (tire-models.md §3.6) are added: they default to 0, so a PAC2002 file gives
 * eq. 88 exactly, while a file that carries them is not silently cut short. */
double mf52_overturning(const mf52_params *p, const mf52_point *pt, double Fy)
{
    double Fz = pt->Fz, g = pt->gamma, fz_n = Fz / pt->Fz0, fy_n = Fy / pt->Fz0;
    double inner = P(QSX1) * P(LVMX) - P(QSX2) * g + P(QSX3) * fy_n;
    if (P(QSX4) != 0.0)
        inner += P(QSX4) * cos(P(QSX5) * atan(pow(P(QSX6) * fz_n, 2))) *
                 sin(P(QSX7) * g + P(QSX8) * atan(P(QSX9) * fy_n));
    if (P(QSX10) != 0.0) inner += P(QSX10) * atan(P(QSX11) * fz_n) * g;
    return pt->R0 * Fz * inner * P(LMX) +
           pt->R0 * P(LMX) * (Fy * (P(QSX13) + P(QSX14) * fabs(g)) - Fz * P(QSX12) * g * fabs(g));
}

/* Rolling resistance moment.  eq. 89: My = R0 Fz (QSY1 + QSY2 Fx/Fz0 + QSY3 |Vx/Vref|
 * + QSY4 (Vx/Vref)^4) LMY, with the sign that opposes rolling (ISO W: a wheel rolling forwards
 * turns about +y, and the seed asks QSY1 > 0 for a realistic resistance, so My = -R0 Fz (...)),
 * reversed when rolling backwards.  eq. 90 (FITTYP 5 with QSY1 = QSY2 = 0):
 * My = R0 (SVx + Kx SHx), the moment of the Fx the MF gives at kappa = 0 (negative for a rolling
 * resistance), scaled by LMY like eq. 89. */
double mf52_rolling_resistance(const mf52_params *p, const mf52_point *pt, const mf52_outputs *o,
                               double Fx, double Vcx)
{
    if (p->old_rolling_resistance) return pt->R0 * (o->SVx + o->Kxk * o->SHx) * P(LMY) * sgn(Vcx);
    double v = P(LONGVL) > 0.0 ? Vcx / P(LONGVL) : 0.0;
    double v2 = v * v;
    return -pt->R0 * pt->Fz *
           (P(QSY1) + P(QSY2) * Fx / pt->Fz0 + P(QSY3) * fabs(v) + P(QSY4) * v2 * v2) * P(LMY) *
           sgn(Vcx);
}

static double clamp(double x, double lo, double hi, int bit, int *flags)
{
    if (x < lo) {
        *flags |= bit;
        return lo;
    }
    if (x > hi) {
        *flags |= bit;
        return hi;
    }
    return x;
}

static int is_mirrored(const mf52_params *p, int use_mode, mf52_mount mount)
{
    int m = use_mode < 0;
    if ((p->tyreside == MF52_TYRESIDE_LEFT && mount == MF52_MOUNT_RIGHT) ||
        (p->tyreside == MF52_TYRESIDE_RIGHT && mount == MF52_MOUNT_LEFT))
        m = !m;
    return m;
}

void mf52_inputs_init(const mf52_params *p, mf52_inputs *in, double Fz, double kappa,
                      double alpha, double gamma)
{
    memset(in, 0, sizeof *in);
    in->Fz = Fz;
    in->kappa = kappa;
    in->alpha = alpha;
    in->gamma = gamma;
    in->Vcx = P(LONGVL) > 0.0 ? P(LONGVL) : 1.0;
    in->mu_road = 1.0;
    in->mount = MF52_MOUNT_AS_FILE;
}

/* PAC2002 / MF 5.x / PAC-TIME: every force and moment at the point (mode = units digit of
 * |USE_MODE|), before the masks, load scaling and mirroring of mf52_steady. */
static void steady_mf52(const mf52_params *p, const mf52_point *pt, double Vcx, int mode,
                        mf52_outputs *o)
{
    int pactime = p->format == MF52_FORMAT_PACTIME;
    longitudinal_pure(p, pt, o);
    double fy_trail = pactime ? pactime_lateral_pure(p, pt, o) : lateral_pure(p, pt, o);
    if (pactime) pactime_aligning_coefficients(p, pt, o);
    else aligning_coefficients(p, pt, o);

    double cos_alpha = cos(pt->alpha);
    double t0 = trail_at(o, pt->alpha + o->SHt, cos_alpha);                         /* eq. 46 */
    double cr0 = pt->ts ? mf52_zeta7(pt->ts, pt->R0, 1.0, pt->zeta) : 1.0;
    pt->zeta->z[7] = cr0;
    double mzr0 = residual_at(o, pt->alpha + o->SHf, cos_alpha, cr0);               /* eq. 48 */
    o->Mz0 = -t0 * fy_trail + mzr0;                                                 /* eq. 45 */

    if (mode >= 4) {
        if (p->combined_weighting) combined_weighting(p, pt, o);
        else mf52_combined_ellipse(pt, o);
        mf52_aligning_combined(p, pt, o, fy_trail, cos_alpha);
    } else {
        mf52_pure_slip_outputs(o, t0, mzr0);
    }
    o->Mx = mf52_overturning(p, pt, o->Fy);
    o->My = mf52_rolling_resistance(p, pt, o, o->Fx, Vcx);
}

/* The factors without turn slip (as mf52_zeta_none), as a constant to copy: the evaluation is hot. */
static const mf52_zeta no_turn_slip = {.z = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0}};

void mf52_steady(const mf52_params *p, const mf52_inputs *in, mf52_outputs *o)
{
    memset(o, 0, sizeof *o);
    int use_mode = in->override_use_mode ? in->use_mode : p->use_mode;
    o->mirrored = is_mirrored(p, use_mode, in->mount);
    o->Fz = in->Fz;
    o->zeta = no_turn_slip;
    if (!(in->Fz > 0.0)) return; /* no contact: no force (also NaN loads) */

    mf52_point pt;
    double mirror = o->mirrored ? -1.0 : 1.0;
    int flags = 0;
    pt.kappa = clamp(in->kappa, P(KPUMIN), P(KPUMAX), MF52_CLAMP_KAPPA, &flags);
    pt.alpha = clamp(mirror * in->alpha, P(ALPMIN), P(ALPMAX), MF52_CLAMP_ALPHA, &flags);
    pt.gamma = clamp(mirror * in->gamma, P(CAMMIN), P(CAMMAX), MF52_CLAMP_GAMMA, &flags);
    pt.Fz = clamp(in->Fz, -1e300, P(FZMAX), MF52_CLAMP_FZMAX, &flags);
    double load_scale = 1.0;
    if (pt.Fz < P(FZMIN)) {
        load_scale = pt.Fz / P(FZMIN);
        pt.Fz = P(FZMIN);
        flags |= MF52_CLAMP_FZMIN;
    }
    o->clamped = flags;
    o->Fz_used = pt.Fz;
    o->kappa_used = pt.kappa;
    o->alpha_used = pt.alpha;
    o->gamma_used = pt.gamma;

    pt.Fz0 = P(FNOMIN);
    pt.Fz0p = P(LFZO) * P(FNOMIN);
    pt.R0 = P(UNLOADED_RADIUS);
    pt.dfz = (pt.Fz - pt.Fz0p) / pt.Fz0p;
    pt.lmux = P(LMUX) * in->mu_road;
    pt.lmuy = P(LMUY) * in->mu_road;
    pt.lkmuy = pt.lmuy != 0.0 ? P(LKY) / pt.lmuy : 0.0; /* frictionless: Dy = Dr = 0 anyway */
    pt.gamma_x = pt.gamma * P(LGAX);
    pt.gamma_y = pt.gamma * P(LGAY);
    pt.gamma_z = pt.gamma * P(LGAZ);
    pt.dpi = p->mf6 ? mf61_pressure_increment(p, in->pressure) : 0.0;
    int mode = (use_mode < 0 ? -use_mode : use_mode) % 10;
    pt.ts = in->turn_slip && mode == 5 && p->format != MF52_FORMAT_PACTIME ? in->turn_slip : NULL;
    pt.zeta = &o->zeta; /* filled in place (all 1 already without turn slip) */
    pt.vcx = in->Vcx;
    if (pt.ts) /* the spin mirrors with the tire, like alpha and gamma */
        mf52_zeta_begin(pt.ts, pt.dfz, mirror * in->phit, in->omega, pt.gamma, in->Vcx, &o->zeta);

    if (p->pacmc) {
        pacmc_forces(p, &pt, in->Vcx, mode, o);
    } else if (p->mf6) {
        mf61_forces(p, &pt, in->Vcx, mode, o);
    } else {
        steady_mf52(p, &pt, in->Vcx, mode, o);
    }

    /* USE_MODE: which outputs the model gives (seed table "USE_MODE Values of PAC2002"). */
    if (mode == 0 || mode == 2) o->Fx = o->My = 0.0;
    if (mode == 0 || mode == 1) o->Fy = o->Mx = o->Mz = 0.0;

    o->Fz = in->Fz;
    o->Fx *= load_scale;
    o->Fy *= load_scale * mirror;
    o->Mx *= load_scale * mirror;
    o->My *= load_scale;
    o->Mz *= load_scale * mirror;
}
