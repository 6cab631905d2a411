/* The UA-Tire (University of Arizona; Gim and Nikravesh), PROPERTY_FILE_FORMAT = 'UATIRE', as
 * the seed's chapter "Using the UA-Tire Model" writes it (the seed is SAE; everything below is
 * ISO W, the interface's axes: Fy, Mz and alpha change sign between the two; kappa, Fx and the
 * inclination gamma do not (both define gamma > 0 with the top leaning to the right seen from
 * behind, SAE +y, ISO -y), so the seed's case test alpha_sae gamma < 0 is alpha gamma > 0 here
 * and its tan(alpha_sae) - l sin(gamma) / (2 rl) is -(tan alpha + l sin(gamma) / (2 rl))).
 *
 * Slip (seed, "Definition of Tire Slip Quantities"; traction uses Vr = Omega Re):
 *   D = |Vx| when braking (Vsx >= 0), |Vr| = |Vx - Vsx| in traction (Vsx < 0)  (floored at 1e-3)
 *   Ss = min(1, |Vsx| / D),  tan(alpha) = Vsy / D
 *   (the seed's traction S_alpha* = (1 - Ss) tan(alpha) with the geometric tan(alpha) = Vsy/|Vx|
 *   is the same number, |Vsy| / |Vr|: both of the seed's statements hold)
 *   S_alpha = min(1, |tan alpha|),  S_gamma = |sin gamma|,
 *   S_alphagamma = min(1, |tan alpha + l sin(gamma) / (2 rl)|),  l = sqrt(8 R1 rho), rl = R1 - rho
 *   S* = sqrt(Ss^2 + S_alphagamma^2),  Ssag = min(1, S*)
 *   mu = (UMAX - (UMAX - UMIN) Ssag) mu_road,  mu_x = mu Ss / S*,  mu_y = mu S_alphagamma / S*
 *   (the friction circle's cos and sin of beta, with the uncapped S* so that they stay a unit
 *   vector; mu_x = mu, mu_y = 0 at S* = 0).
 * Cases: 1 alpha gamma > 0 (slip and camber push the same way: both to -y); 2 alpha gamma <= 0
 * and Ca Sa >= Cg Sg; 3 alpha gamma <= 0 and Ca Sa < Cg Sg (camber wins; the force points to the
 * lean).
 *   Sn = (B2 + sqrt(B2^2 - B1 B3)) / B1, B1 = (3 mu Fz)^2 - (3 Cg Sg)^2, B2 = 2 Ca Sa Cg Sg,
 *   B3 = -((Cs Ss)^2 + (Ca Sa)^2)  (as printed, the same in the three cases),  ln = 1 - Sn
 *   critical ratios: Ssc = 3 mu Fz / Cs (cases 1, 2), Sgc = mu Fz / Cg (case 1),
 *   Sac = (Cs/Ca) sqrt(Ssc^2 - Ss^2) -+ 3 Cg Sg / Ca (case 1 minus, case 2 plus);
 *   case 3: Sgc = (3 mu Fz + Ca Sa) / (3 Cg), Ssc = sqrt((3 mu Fz)^2 - (Ca Sa - 3 Cg Sg)^2) / Cs.
 *   Elastic state when every ratio the case names is below its critical value:
 *     P = 1 - 3 ln^2 + 2 ln^3
 *     F_xi  = Cs Ss ln^2 + mu_x Fz P
 *     F_eta = Ca Sa ln^2 + Cg Sg + mu_ym Fz P,  mu_ym = max(0, mu_y - Cg Sg / Fz)   (case 1)
 *             Ca Sa ln^2 - Cg Sg + mu_ym Fz P,  mu_ym = mu_y + Cg Sg / Fz           (case 2)
 *             Cg Sg - Ca Sa ln^2 + mu_ym Fz P,  mu_ym = max(0, mu_y - Cg Sg / Fz)   (case 3)
 *     Mz_a  = l ln^2 (Ca Sa (2 ln / 3 - 1/2) + 3/2 mu_ym Fz Sn^2)
 *     Mzs_a = l (2/3 Cs Ss Sa ln^3 + 3 mu_x mu_y Fz^2 / (5 Ca) (1 - 10 ln^3 + 15 ln^4 - 6 ln^5))
 *     Mzs_g = eta F_xi,  eta = Sg sqrt(rl^2 - l^2 / 4)  (the tread base's offset; 0 if negative)
 *   Complete sliding: F_xi = mu_x Fz, F_eta = mu_y Fz, Mz_a = 0, Mzs_a = 3 mu_x mu_y Fz^2 l / (5 Ca),
 *   Mzs_g = eta F_xi.
 *   The seed's text is garbled where the camber term of F_eta and the case-3 mu_ym are printed:
 *   they are chosen here so that F_eta is the sum of the slip and camber forces in the elastic
 *   limit (ln = 1) and meets the sliding value mu_y Fz at ln = 0, the one choice continuous with
 *   the sliding state the seed prints; Mzs_a's l (printed only in the sliding state) is put in
 *   the elastic state too (a moment needs it).  ln is kept in [0, 1].
 * Signs (ISO): Fx = sgn(kappa) F_xi; Fy = -sgn(alpha) F_eta (cases 1, 2), -sgn(gamma) F_eta
 *   (case 3, towards the lean);
 *   Mz = sgn(alpha) Mz_a + sgn(kappa) (sgn(alpha) Mzs_a + sgn(gamma) Mzs_g);
 *   My = -ROLLING_RESISTANCE Fz sgn(Omega) (ROLLING_RESISTANCE is a length); Mx = 0.
 * Vertical: Fz = max(0, Fzk + cz' rho_dot), Fzk = VERTICAL_STIFFNESS rho or the
 *   [DEFLECTION_LOAD_CURVE] (cubic spline); the damping is reduced at small deflection as the seed
 *   says, cz' = VERTICAL_DAMPING min(1, rho / 1 mm) (the seed gives no number: admrun's choice).
 * Transient (USE_MODE 1 and 2, REL_LEN_LON/LAT > 0): string deflections u1, v1 (m),
 *   du1/dt = -Vsx - D u1 / REL_LEN_LON,  dv1/dt = Vsy - D v1 / REL_LEN_LAT  (D as above: Vr in
 *   traction, as the seed says), kappa' = u1 / REL_LEN_LON - kx Vsx, tan(alpha') = v1 / REL_LEN_LAT
 *   - ky Vsy replace -Vsx/D and Vsy/D; kx = 100 ky, ky = LOW_SPEED_DAMPING (the seed's
 *   "kVlow_x = 100 kVlow_y = LOW_SPEED_DAMPING"), faded from full at |Vx| = 0 to none at
 *   |Vx| = LOW_SPEED_THRESHOLD by Adams' cubic STEP(|Vx|, 0, 1, LOW_SPEED_THRESHOLD, 0) (the seed
 *   applies them "below" it; a switch would make the force jump, a linear fade would still kink
 *   it at the threshold, which costs the integrator a step-size collapse each time a wheel
 *   crosses it; the STEP's slope is zero at both ends).  The seed writes -kVlow_y vsy in its SAE axes; here both terms damp the slip
 *   velocity (the physically correct sign).  A zero relaxation length: that state decays.
 * USE_MODE: 0 steady state, 1 relaxation, 2 relaxation and the start-up smoothing of Fx, Fy, Mz
 *   by STEP(time, 0, 0, 0.1, 1) (the seed's header table lost its column marks).
 * [SHAPE] {radial width}: the carcass cross-section, read and checked (fractions of the radius
 *   and half width, width rising from 0 to 1); the point-follower contact the STI uses does not
 *   need it (it is for the 3-D durability contact's interference volume). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tire/tire_load_curve.h"
#include "tire/tire_params.h"
#include "tire/tire_model.h"

#define V_FLOOR 1e-3           /* m/s, as TIRE_KIN_VLOW */
#define DAMPING_RAMP 1e-3      /* m, deflection below which the vertical damping is reduced */

typedef struct ua_model {
    double r1, width;
    double kz, cz, cr;
    double cs, ca, cg;
    double umin, umax;
    double sigma_x, sigma_y;
    double v_low, k_low;
    int use_mode;
    tire_load_curve curve; /* [DEFLECTION_LOAD_CURVE], when the file has one */
    int nshape;
    double shape[2 * 100];     /* radial, width pairs */
} ua_model;

enum { CH_MU, CH_SS, CH_SA, CH_SG, CH_CASE, CH_LN, CH_LENGTH, CH_RHO, CH_RL, CH_RE, CH_COUNT };
static const char *const ua_channels[] = {"mu", "ss", "salpha", "sgamma", "case", "ln",
                                          "contact_length", "rho", "rl", "re", NULL};
static const char *const ua_formats[] = {"UATIRE", NULL};

static void get_optional(const teim_file *f, const teim_block *b, const char *key,
                         const char *dims, double *out, diag_list *d)
{
    *out = 0.0;
    if (b && teim_find_key(b, key)) tire_get_param(f, b, "PARAMETER", key, dims,
                                                   TIRE_PARAM_NONNEG, out, d);
}

static void ua_free(void *mv)
{
    ua_model *m = mv;
    if (!m) return;
    tire_load_curve_free(&m->curve);
    free(m);
}

static void load_shape(const teim_block *b, ua_model *m, diag_list *d)
{
    const teim_table *t = teim_block_table(b, 0);
    if (!t || t->nrows < 1 || t->ncols != 2) {
        diag_error(d, b->loc, "[SHAPE] needs a {radial width} table of two columns");
        return;
    }
    if (t->nrows > 100) {
        diag_error(d, t->loc, "[SHAPE] has %d rows; at most 100", t->nrows);
        return;
    }
    int cr = teim_table_column(t, "radial"), cw = teim_table_column(t, "width");
    if (cr < 0 || cw < 0) {
        cr = 0;
        cw = 1;
    }
    for (int r = 0; r < t->nrows; r++) {
        double rv = teim_table_number(t, r, cr), wv = teim_table_number(t, r, cw);
        src_loc where = t->cells[r * t->ncols].loc;
        if (!(rv > 0 && rv <= 1) || !(wv >= 0 && wv <= 1)) {
            diag_error(d, where, "[SHAPE] row %d: radial must be in (0, 1] and width in [0, 1] "
                       "(fractions of the radius and half width)", r + 1);
            return;
        }
        if (r > 0 && !(wv > m->shape[2 * (r - 1) + 1])) {
            diag_error(d, where, "[SHAPE] row %d: width must increase from row to row", r + 1);
            return;
        }
        m->shape[2 * r] = rv;
        m->shape[2 * r + 1] = wv;
    }
    m->nshape = t->nrows;
}

static void *ua_load(const teim_file *f, diag_list *d)
{
    ua_model *m = calloc(1, sizeof *m);
    if (!m) return NULL;
    int e0 = d->errors;
    src_loc file_only = {f->nblocks > 0 ? f->blocks[0].loc.file : f->name, 0, 0};
    const teim_block *dim = teim_find_block(f, "DIMENSION");
    const teim_block *par = teim_find_block(f, "PARAMETER");
    if (!dim) diag_error(d, file_only, "no [DIMENSION] block (UNLOADED_RADIUS, WIDTH)");
    if (!par) diag_error(d, file_only, "no [PARAMETER] block (VERTICAL_STIFFNESS, CSLIP, CALPHA, ...)");
    tire_get_param(f, dim, "DIMENSION", "UNLOADED_RADIUS", "length",
                   TIRE_PARAM_POSITIVE, &m->r1, d);
    tire_get_param(f, dim, "DIMENSION", "WIDTH", "length", TIRE_PARAM_POSITIVE, &m->width, d);
    tire_get_param(f, par, "PARAMETER", "VERTICAL_STIFFNESS", "force/length",
                   TIRE_PARAM_POSITIVE, &m->kz, d);
    tire_get_param(f, par, "PARAMETER", "VERTICAL_DAMPING", "force*time/length",
                   TIRE_PARAM_NONNEG, &m->cz, d);
    tire_get_param(f, par, "PARAMETER", "ROLLING_RESISTANCE", "length",
                   TIRE_PARAM_NONNEG, &m->cr, d);
    tire_get_param(f, par, "PARAMETER", "CSLIP", "force", TIRE_PARAM_POSITIVE, &m->cs, d);
    tire_get_param(f, par, "PARAMETER", "CALPHA", "force/angle", TIRE_PARAM_POSITIVE, &m->ca, d);
    tire_get_param(f, par, "PARAMETER", "CGAMMA", "force/angle", TIRE_PARAM_NONNEG, &m->cg, d);
    tire_get_param(f, par, "PARAMETER", "UMIN", "1", TIRE_PARAM_NONNEG, &m->umin, d);
    tire_get_param(f, par, "PARAMETER", "UMAX", "1", TIRE_PARAM_NONNEG, &m->umax, d);
    get_optional(f, par, "REL_LEN_LON", "length", &m->sigma_x, d);
    get_optional(f, par, "REL_LEN_LAT", "length", &m->sigma_y, d);
    get_optional(f, par, "LOW_SPEED_THRESHOLD", "length/time", &m->v_low, d);
    get_optional(f, par, "LOW_SPEED_DAMPING", "time/length", &m->k_low, d);
    m->use_mode = 1;
    const teim_key *ku = teim_find_key(teim_find_block(f, "MODEL"), "USE_MODE");
    if (ku) {
        double v = ku->value.number;
        if (!ku->value.is_number || !(v == 0 || v == 1 || v == 2))
            diag_error(d, ku->value.loc, "[MODEL] USE_MODE = %s: the UA-Tire knows 0 (steady "
                       "state), 1 (relaxation) and 2 (relaxation and start-up smoothing)",
                       ku->value.text);
        else
            m->use_mode = (int)v;
    }
    const teim_block *shape = teim_find_block(f, "SHAPE");
    if (shape && d->errors == e0) load_shape(shape, m, d);
    const teim_block *curve = teim_find_block(f, "DEFLECTION_LOAD_CURVE");
    if (curve && d->errors == e0) tire_load_curve_read(f, curve, 1, 1, &m->curve, d);
    if (d->errors > e0) {
        ua_free(m);
        return NULL;
    }
    return m;
}

static int ua_nstates(const void *m)
{
    (void)m;
    return 2;
}

static double ua_penetration_at_load(const void *mv, double fz)
{
    const ua_model *m = mv;
    return tire_load_curve_penetration(&m->curve, m->kz, fz);
}

static double ua_rolling_radius(const void *mv, double rho, double fz)
{
    (void)fz;
    const ua_model *m = mv;
    return m->r1 - rho;
}

static double sgn(double v) { return (v > 0) - (v < 0); }

/* The denominator of the slips: |Vx| braking, |Vr| in traction. */
static double slip_speed(const tire_input *in)
{
    double d = in->vsx < 0 ? fabs(in->vcx - in->vsx) : fabs(in->vcx);
    return fmax(d, V_FLOOR);
}

typedef struct ua_forces { double fxi, feta, mza, mzsa, mzsg; int kase; double ln, mu; } ua_forces;

/* The seed's force evaluation at the magnitudes ss, sa, sg (and the signed products). */
static void gim_forces(const ua_model *m, double fz, double mu, double mux, double muy, double ss,
                       double sa, double sg, double alpha_gamma, double l, double rl, ua_forces *o)
{
    double cs = m->cs, ca = m->ca, cg = m->cg;
    int kase = alpha_gamma > 0 ? 1 : (ca * sa >= cg * sg ? 2 : 3);
    double b1 = pow(3.0 * mu * fz, 2) - pow(3.0 * cg * sg, 2);
    double b2 = 2.0 * ca * sa * cg * sg;
    double b3 = -(pow(cs * ss, 2) + pow(ca * sa, 2));
    double disc = b2 * b2 - b1 * b3;
    double sn = b1 > 0 && disc >= 0 ? (b2 + sqrt(disc)) / b1 : 1.0;
    double ln = fmin(1.0, fmax(0.0, 1.0 - sn));
    int elastic;
    if (kase == 3) {
        double sgc = cg > 0 ? (3.0 * mu * fz + ca * sa) / (3.0 * cg) : INFINITY;
        double rad = pow(3.0 * mu * fz, 2) - pow(ca * sa - 3.0 * cg * sg, 2);
        double ssc = rad >= 0 ? sqrt(rad) / cs : -1.0;
        elastic = sg < sgc && ss < ssc;
    } else {
        double ssc = 3.0 * mu * fz / cs;
        double root = ss <= ssc ? (cs / ca) * sqrt(ssc * ssc - ss * ss) : -INFINITY;
        double sac = root + (kase == 1 ? -1.0 : 1.0) * 3.0 * cg * sg / ca;
        double sgc = cg > 0 ? mu * fz / cg : INFINITY;
        elastic = ss < ssc && sa < sac && (kase == 2 || sg < sgc);
    }
    double eta_r = rl * rl - l * l / 4.0;
    double eta = eta_r > 0 ? sg * sqrt(eta_r) : 0.0;
    o->kase = kase;
    o->mu = mu;
    if (elastic) {
        double ln2 = ln * ln, ln3 = ln2 * ln;
        double p = 1.0 - 3.0 * ln2 + 2.0 * ln3;
        double muym;
        o->fxi = cs * ss * ln2 + mux * fz * p;
        if (kase == 1) {
            muym = fmax(0.0, muy - cg * sg / fz);
            o->feta = ca * sa * ln2 + cg * sg + muym * fz * p;
        } else if (kase == 2) {
            muym = muy + cg * sg / fz;
            o->feta = ca * sa * ln2 - cg * sg + muym * fz * p;
        } else {
            muym = fmax(0.0, muy - cg * sg / fz);
            o->feta = cg * sg - ca * sa * ln2 + muym * fz * p;
        }
        o->mza = l * ln2 * (ca * sa * (2.0 * ln / 3.0 - 0.5) + 1.5 * muym * fz * (1.0 - ln) * (1.0 - ln));
        o->mzsa = l * (2.0 / 3.0 * cs * ss * sa * ln3
                       + 3.0 * mux * muy * fz * fz / (5.0 * ca)
                             * (1.0 - 10.0 * ln3 + 15.0 * ln3 * ln - 6.0 * ln3 * ln2));
        o->ln = ln;
    } else {
        o->fxi = mux * fz;
        o->feta = muy * fz;
        o->mza = 0.0;
        o->mzsa = 3.0 * mux * muy * fz * fz * l / (5.0 * ca);
        o->ln = 0.0;
    }
    o->mzsg = eta * o->fxi;
}

/* Forces at the slips kappa_s = -Vsx/D and tan_a = Vsy/D (signed, ISO). */
static void evaluate(const ua_model *m, const tire_input *in, double kappa_s, double tan_a,
                     tire_output *out)
{
    memset(out, 0, sizeof *out);
    double rho, fz;
    if (in->vertical == TIRE_FZ_GIVEN) {
        fz = fmax(0.0, in->fz);
        rho = ua_penetration_at_load(m, fz);
    } else {
        rho = in->rho;
        double cz = m->cz * fmin(1.0, fmax(rho, 0.0) / DAMPING_RAMP);
        double fzk = tire_load_curve_elastic(&m->curve, m->kz, rho);
        fz = rho > 0 ? fmax(0.0, fzk + cz * in->rho_dot) : 0.0;
    }
    double rl = m->r1 - rho;
    double l = rho > 0 ? sqrt(8.0 * m->r1 * rho) : 0.0;
    out->rl = rl;
    out->re = rl;
    out->channel[CH_RHO] = rho;
    out->channel[CH_RL] = rl;
    out->channel[CH_RE] = rl;
    out->channel[CH_LENGTH] = l;
    if (!(fz > 0)) return;
    out->fz = fz;
    double ss = fmin(1.0, fabs(kappa_s));
    double sa = fmin(1.0, fabs(tan_a));
    double sg = fabs(sin(in->gamma));
    double sag = fmin(1.0, fabs(tan_a + l * sin(in->gamma) / (2.0 * rl)));
    double sstar = sqrt(ss * ss + sag * sag);
    double ssag = fmin(1.0, sstar);
    double mu = (m->umax - (m->umax - m->umin) * ssag) * in->mu_road;
    double mux = sstar > 0 ? mu * ss / sstar : mu, muy = sstar > 0 ? mu * sag / sstar : 0.0;
    out->channel[CH_MU] = mu;
    out->channel[CH_SS] = ss;
    out->channel[CH_SA] = sa;
    out->channel[CH_SG] = sg;
    if (!(mu > 0)) return;
    ua_forces g;
    gim_forces(m, fz, mu, mux, muy, ss, sa, sg, tan_a * sin(in->gamma), l, rl, &g);
    out->channel[CH_CASE] = g.kase;
    out->channel[CH_LN] = g.ln;
    double sk = sgn(kappa_s), sa_sign = sgn(tan_a), sgam = sgn(in->gamma);
    out->fx = sk * g.fxi;
    out->fy = g.kase == 3 ? -sgam * g.feta : -sa_sign * g.feta;
    out->mz = sa_sign * g.mza + sk * (sa_sign * g.mzsa + sgam * g.mzsg);
    out->my = -m->cr * fz * sgn(in->omega);
    int mode = in->use_mode == TIRE_USE_MODE_FILE ? m->use_mode : in->use_mode;
    if (mode == 2) tire_output_smooth_startup(out, in->time);
    out->fx += 0.0;
    out->fy += 0.0;
    out->mz += 0.0;
    out->my += 0.0;
}

static int ua_steady(const void *mv, const tire_input *in, tire_output *out)
{
    const ua_model *m = mv;
    double d = slip_speed(in);
    evaluate(m, in, -in->vsx / d, in->vsy / d, out);
    return tire_output_finite_or_clear(out);
}

/* STEP(|vx|, 0, 1, LOW_SPEED_THRESHOLD, 0): the weight of the low-speed damping terms. */
static double low_speed_fade(const ua_model *m, double vx)
{
    if (!(m->v_low > 0)) return 0.0;
    double u = fabs(vx) / m->v_low;
    return u >= 1.0 ? 0.0 : 1.0 - u * u * (3.0 - 2.0 * u);
}

static int ua_transient(const void *mv, const tire_input *in, const double *state,
                        tire_output *out, double *state_dot)
{
    const ua_model *m = mv;
    int mode = in->use_mode == TIRE_USE_MODE_FILE ? m->use_mode : in->use_mode;
    double d = slip_speed(in);
    double kappa_s = -in->vsx / d, tan_a = in->vsy / d;
    double fade = low_speed_fade(m, in->vcx);
    double ky = m->k_low * fade, kx = 100.0 * ky;
    if (mode >= 1 && m->sigma_x > 0) {
        state_dot[0] = -in->vsx - d * state[0] / m->sigma_x;
        kappa_s = state[0] / m->sigma_x - kx * in->vsx;
    } else {
        state_dot[0] = -state[0];
    }
    if (mode >= 1 && m->sigma_y > 0) {
        state_dot[1] = in->vsy - d * state[1] / m->sigma_y;
        tan_a = state[1] / m->sigma_y + ky * in->vsy;
    } else {
        state_dot[1] = -state[1];
    }
    evaluate(m, in, kappa_s, tan_a, out);
    return tire_output_finite_or_clear(out);
}

const tire_model_ops tire_model_uatire = {
    .name = "UATIRE",
    .formats = ua_formats,
    .load = ua_load,
    .free = ua_free,
    .nstates = ua_nstates,
    .eval_steady = ua_steady,
    .eval_transient = ua_transient,
    .rolling_radius = ua_rolling_radius,
    .penetration_at_load = ua_penetration_at_load,
    .channel_names = ua_channels,
};
