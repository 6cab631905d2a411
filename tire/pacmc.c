/* PAC MC (motorcycle Magic Formula) behind the common tire interface (tire/tire_model.h); the
 * pieces are listed in tire/pacmc.h.
 *
 *  - files: PROPERTY_FILE_FORMAT 'PAC_MC' (the seed's example) or 'PAC-MC'.  Required beyond
 *    MF 5.2's FNOMIN, UNLOADED_RADIUS, VERTICAL_STIFFNESS: the coefficients without which the
 *    equations have no force or divide by zero (PCX1, PDX1, PKX1, PCY1, PCY2, PDY1, PKY1, PKY2,
 *    PKY3, PKY6).  Checked at load, each an error at file:line:col: Cy + Cgamma < 2 (seed
 *    eq. 33: the sum of the two sine arguments must stay below pi), the inclination range
 *    (CAMMIN < CAMMAX, both within +-90 degrees: a wheel cannot lean past the road), the
 *    relaxation coefficients of a transient USE_MODE.  Warned: PKY3 + PKY4 gamma^2 (or
 *    PTY3 + PKY4 gamma^2 in a transient mode) reaching 0 inside the inclination range, where the
 *    printed formula would reverse the stiffness (pacmc_forces.c says what is done instead).
 *  - USE_MODE (seed table "USE_MODE Values of PAC MC"): 0 Fz only, 1 Fx My, 2 Fy Mx Mz,
 *    3 uncombined, 4 combined, 11-14 the same with the stretched string; negative mirrors.
 *    Anything else (5, 10, 15, 2x) is an error at load and -1 as an override.
 *  - vertical: Fz = S Fe(rho) + Kz rho_dot (seed eq. 6, 106; Fe, S and a [DEFLECTION_LOAD_CURVE]
 *    as MF 5.2's, tire/mf52_vertical.h).  Without a [SECTION_PROFILE_TABLE] rho is the STI's
 *    radial penetration and C the contact point; with one, rho is the crown's penetration normal
 *    to the road (tire/pacmc_contact.h), its rate taken as the STI's rho_dot cos(gamma) (the
 *    interface carries no inclination rate; the part of the rate from a changing lean is
 *    left out), and the forces act at the crown's point P: moved to the STI's C they add
 *    Mx = yP Fz and Mz = -yP Fx (yP = P - C along W y; Fy acts in the road plane, no arm).  The
 *    effective rolling radius is the crown's at P (R0 - y(sP) less MF 5.2's reduction), and the
 *    longitudinal slip is recomputed with it from the STI's Vcx and spin (the STI's Re is the
 *    upright one: at 45 degrees on a round crown the difference is several percent of slip).
 *    With a load given (tire eval) the penetration is the one that carries it.
 *  - transient (11-14): the stretched string of tire/tire_relaxation.h with
 *    sigma_kappa = MF 5.2's (tire/mf52_transient.h) and PAC MC's sigma_alpha (seed eq. 96,
 *    pacmc_sigma_alpha), at the sidewall's load; the low-speed blend of MF 5.2 (VXLOW); the
 *    gyroscopic couple Mz,gyr = QTZ1 LGYR MBELT Vr dv/dt cos(atan(Br alpha_r,eq)) (seed eq. 102-105,
 *    Vr = Re Omega, v the string's lateral deflection).
 *  - side and mirroring, validity ranges (clamped, reported in the 'clamped' channel): MF 5.2's.
 *  - channels: trail, mzr, kxk, kya, kyg (camber stiffness), gyk, fx0, fy0, muy, rho (the
 *    penetration used), rl (|P - W|), re, height (wheel centre above the road), contact_y (P - C
 *    along W y), crown_s (P's section coordinate along the spin axis), clamped. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tire/mf52_forces.h"
#include "tire/mf52_transient.h"
#include "tire/mf52_vertical.h"
#include "tire/pacmc.h"
#include "tire/pacmc_contact.h"
#include "tire/tire_kinematics.h"
#include "tire/tire_model.h"
#include "tire/tire_relaxation.h"

#define P(name) (p->v[MF52_##name])

static const double pi = 3.14159265358979323846;

typedef struct pacmc_model {
    mf52_params p;
    mf52_vertical v;
    pacmc_crown crown;
} pacmc_model;

enum {
    CH_TRAIL, CH_MZR, CH_KXK, CH_KYA, CH_KYG, CH_GYK, CH_FX0, CH_FY0, CH_MUY, CH_RHO, CH_RL,
    CH_RE, CH_HEIGHT, CH_CONTACT_Y, CH_CROWN_S, CH_CLAMPED, CH_COUNT
};
static const char *const pacmc_channels[] = {
    "trail", "mzr", "kxk", "kya", "kyg", "gyk", "fx0", "fy0", "muy", "rho", "rl", "re",
    "height", "contact_y", "crown_s", "clamped", NULL};
static const char *const pacmc_formats[] = {"PAC_MC", "PAC-MC", NULL};

#define LOAD_ITERATIONS 40
#define SIGMA_FLOOR 0.01 /* lengths held at 1 % of their FNOMIN value near lift-off */

static int valid_use_mode(int u)
{
    int a = u < 0 ? -u : u;
    return a <= 4 || (a >= 11 && a <= 14);
}

static int is_string_mode(int u) { return (u < 0 ? -u : u) >= 11; }

static src_loc file_loc(const teim_file *f)
{
    src_loc loc = {f->nblocks > 0 ? f->blocks[0].loc.file : f->name, 0, 0};
    return loc;
}

/* The key of parameter id wherever the file has it, or NULL. */
static const teim_key *param_key(const teim_file *f, mf52_param_id id)
{
    const char *name = mf52_param_name(id);
    const teim_key *k = teim_find_key(teim_find_block(f, mf52_param_block(id)), name);
    for (int i = 0; !k && i < f->nblocks; i++) k = teim_find_key(&f->blocks[i], name);
    return k;
}

static src_loc param_loc(const teim_file *f, mf52_param_id id)
{
    const teim_key *k = param_key(f, id);
    if (k) return k->value.loc;
    const teim_block *b = teim_find_block(f, mf52_param_block(id));
    return b ? b->loc : file_loc(f);
}

double pacmc_sigma_alpha(const mf52_params *p, double fz, double gamma)
{
    double fz0p = P(LFZO) * P(FNOMIN), gy = gamma * P(LGAY);
    if (!(fz > 0.0) || !(fz0p > 0.0)) return 0.0;
    double den = P(PTY3) + P(PKY4) * gy * gy;
    double s = P(PTY1) * sin(P(PTY2) * pacmc_load_atan(fz, den, fz0p)) *
               (1.0 - P(PKY5) * gy * gy) * P(UNLOADED_RADIUS) * P(LFZO) * P(LSGAL); /* eq. 96 */
    return s > 0.0 ? s : 0.0;
}

/* A load-dependency denominator c0 + PKY4 gamma^2 that reaches 0 inside the inclination range. */
static void warn_vanishing(const teim_file *f, const mf52_params *p, mf52_param_id c0,
                           const char *what, diag_list *d)
{
    double g = fmax(fabs(P(CAMMIN)), fabs(P(CAMMAX))) * P(LGAY);
    if (!(P(PKY4) < 0.0) || !(p->v[c0] > 0.0) || !(p->v[c0] + P(PKY4) * g * g <= 0.0)) return;
    double at = sqrt(-p->v[c0] / P(PKY4)) / P(LGAY);
    diag_warning(d, param_loc(f, MF52_PKY4), "[LATERAL_COEFFICIENTS] PKY4 = %g: %s + PKY4 gamma^2 "
                 "is 0 at %.2f degrees, inside the inclination range; beyond it the %s is held "
                 "at its limit (the printed formula would reverse its sign)", P(PKY4),
                 mf52_param_name(c0), at * 180.0 / pi, what);
}

static int check_pacmc(const teim_file *f, const mf52_params *p, diag_list *d)
{
    static const mf52_param_id required[] = {MF52_PCX1, MF52_PDX1, MF52_PKX1, MF52_PCY1,
                                             MF52_PCY2, MF52_PDY1, MF52_PKY1, MF52_PKY2,
                                             MF52_PKY3, MF52_PKY6};
    int ok = 1;
    for (size_t i = 0; i < sizeof required / sizeof required[0]; i++) {
        mf52_param_id id = required[i];
        if (p->present[id]) continue;
        diag_error(d, param_loc(f, id), "[%s] has no key %s (required by PAC MC)",
                   mf52_param_block(id), mf52_param_name(id));
        ok = 0;
    }
    if (!ok) return 0;
    if (P(PKY3) == 0.0) {
        diag_error(d, param_loc(f, MF52_PKY3), "[LATERAL_COEFFICIENTS] PKY3 = 0: the cornering "
                   "stiffness divides the load by PKY3 Fz0 (seed eq. 39)");
        ok = 0;
    }
    double c_sum = P(PCY1) * P(LCY) + P(PCY2) * P(LCC);
    if (!(c_sum < 2.0)) {
        diag_error(d, param_loc(f, MF52_PCY2), "[LATERAL_COEFFICIENTS] PCY1 LCY + PCY2 LCC = %g: "
                   "PAC MC needs Cy + Cgamma < 2 (seed eq. 33)", c_sum);
        ok = 0;
    }
    const mf52_param_id range[] = {MF52_CAMMIN, MF52_CAMMAX};
    for (int i = 0; i < 2; i++)
        if (p->present[range[i]] && !(fabs(p->v[range[i]]) <= pi / 2.0)) {
            diag_error(d, param_loc(f, range[i]), "[INCLINATION_ANGLE_RANGE] %s = %g rad: an "
                       "inclination beyond +-90 degrees is not a tire on the road",
                       mf52_param_name(range[i]), p->v[range[i]]);
            ok = 0;
        }
    if (ok && !(P(CAMMIN) < P(CAMMAX))) {
        diag_error(d, param_loc(f, MF52_CAMMAX), "[INCLINATION_ANGLE_RANGE] CAMMAX = %g rad is not "
                   "above CAMMIN = %g rad", P(CAMMAX), P(CAMMIN));
        ok = 0;
    }
    if (!ok) return 0;
    warn_vanishing(f, p, MF52_PKY3, "cornering stiffness", d);
    if (is_string_mode(p->use_mode)) {
        int a = p->use_mode < 0 ? -p->use_mode : p->use_mode;
        double sk, sa;
        mf52_relaxation_lengths(p, P(FNOMIN), 0.0, &sk, &sa);
        if (a != 12 && !(sk > 0.0)) {
            diag_error(d, param_loc(f, MF52_PTX1), "[LONGITUDINAL_COEFFICIENTS] PTX1 = %g: USE_MODE "
                       "%d (relaxation) needs a positive longitudinal relaxation length at FNOMIN",
                       P(PTX1), p->use_mode);
            ok = 0;
        }
        if (a != 11) {
            const mf52_param_id lat[] = {MF52_PTY1, MF52_PTY2, MF52_PTY3};
            for (int i = 0; i < 3; i++)
                if (!p->present[lat[i]]) {
                    diag_error(d, param_loc(f, lat[i]), "[LATERAL_COEFFICIENTS] has no key %s: "
                               "USE_MODE %d (relaxation) needs it for the lateral relaxation "
                               "length", mf52_param_name(lat[i]), p->use_mode);
                    ok = 0;
                }
            if (ok && !(pacmc_sigma_alpha(p, P(FNOMIN), 0.0) > 0.0)) {
                diag_error(d, param_loc(f, MF52_PTY1), "[LATERAL_COEFFICIENTS] PTY1, PTY2, PTY3 "
                           "give no positive lateral relaxation length at FNOMIN (USE_MODE %d)",
                           p->use_mode);
                ok = 0;
            }
            if (ok) warn_vanishing(f, p, MF52_PTY3, "lateral relaxation length", d);
        }
    }
    return ok;
}

static void pacmc_free(void *mv)
{
    pacmc_model *m = mv;
    if (!m) return;
    mf52_vertical_free(&m->v);
    pacmc_crown_free(&m->crown);
    free(m);
}

static void *pacmc_load(const teim_file *f, diag_list *d)
{
    pacmc_model *m = calloc(1, sizeof *m);
    if (!m) return NULL;
    if (mf52_load_teim(f, &m->p, d) != 0) {
        free(m);
        return NULL;
    }
    if (!m->p.pacmc) {
        diag_error(d, file_loc(f), "not a PAC MC file ([MODEL] PROPERTY_FILE_FORMAT 'PAC_MC')");
        free(m);
        return NULL;
    }
    if (!valid_use_mode(m->p.use_mode)) {
        const teim_key *k = teim_find_key(teim_find_block(f, "MODEL"), "USE_MODE");
        diag_error(d, k ? k->value.loc : file_loc(f), "[MODEL] USE_MODE: %d is not a PAC MC use "
                   "mode (0-4 steady state, 11-14 with relaxation, negative = mirrored)",
                   m->p.use_mode);
        free(m);
        return NULL;
    }
    if (!check_pacmc(f, &m->p, d) || mf52_vertical_load(f, &m->p, &m->v, d) != 0) {
        free(m);
        return NULL;
    }
    if (pacmc_crown_load(f, m->p.v[MF52_UNLOADED_RADIUS], &m->crown, d) != 0) {
        pacmc_free(m);
        return NULL;
    }
    return m;
}

static int pacmc_nstates(const void *mv)
{
    const pacmc_model *m = mv;
    return is_string_mode(m->p.use_mode) ? MF52_STRING_NSTATES : 0;
}

/* The Magic Formula at load fz and slips kappa, alpha, with the interface's side and friction. */
static void magic_formula(const pacmc_model *m, const tire_input *in, int use_mode, double fz,
                          double kappa, double alpha, mf52_outputs *y)
{
    mf52_inputs x;
    memset(&x, 0, sizeof x);
    x.Fz = fz;
    x.kappa = kappa;
    x.alpha = alpha;
    x.gamma = in->gamma;
    x.Vcx = in->vcx;
    x.mu_road = in->mu_road;
    x.mount = in->side == TIRE_SIDE_RIGHT ? MF52_MOUNT_RIGHT : MF52_MOUNT_LEFT;
    x.override_use_mode = 1;
    x.use_mode = use_mode;
    mf52_steady(&m->p, &x, y);
}

/* The contact state of one evaluation: where the tire touches and how deep. */
typedef struct contact_state {
    pacmc_crown_point cp;
    double pen, pen_dot;  /* m, m/s: penetration (normal to the road with a profile) */
    double re;            /* m, effective rolling radius at P */
    double kappa;         /* the slip with that radius (the STI's without a profile) */
    double vsx;
} contact_state;

static void contact_from_input(const pacmc_model *m, const tire_input *in, contact_state *cs)
{
    pacmc_crown_at(&m->crown, in->gamma, &cs->cp);
    cs->kappa = in->kappa;
    cs->vsx = in->vsx;
    if (!m->crown.profile) {
        cs->pen = in->rho;
        cs->pen_dot = in->rho_dot;
    } else {
        double height = (m->p.v[MF52_UNLOADED_RADIUS] - in->rho) * cos(in->gamma);
        cs->pen = cs->cp.depth - height;
        cs->pen_dot = in->rho_dot * cos(in->gamma);
    }
    cs->re = mf52_effective_radius(&m->v, cs->pen, 0.0) - cs->cp.drop;
    if (m->crown.profile && in->vertical != TIRE_FZ_GIVEN) {
        cs->vsx = in->vcx - in->omega * cs->re;
        cs->kappa = -cs->vsx / fmax(fabs(in->vcx), TIRE_KIN_VLOW);
    }
}

/* The sidewall's load at penetration pen with the in-plane forces fx, fy (QFCX/QFCY). */
static double sidewall_load(const pacmc_model *m, const tire_input *in, const contact_state *cs,
                            double fx, double fy)
{
    if (!(cs->pen > 0.0)) return 0.0;
    double S = mf52_load_factor(&m->v, in->omega, fx, fy, in->gamma);
    double fz = S * mf52_elastic_load(&m->v, cs->pen) + m->v.kz * cs->pen_dot;
    return fz > 0.0 ? fz : 0.0;
}

/* Forces and moments at slips kappa, alpha (the lagged ones in a transient mode), the vertical
 * load, the geometry, moved to the STI's contact point.  *y gets the Magic Formula's outputs. */
static int evaluate(const pacmc_model *m, const tire_input *in, int use_mode, contact_state *cs,
                    double kappa, double alpha, tire_output *out, mf52_outputs *y)
{
    const mf52_vertical *v = &m->v;
    memset(out, 0, sizeof *out);
    double fz;
    if (in->vertical == TIRE_FZ_GIVEN) {
        fz = in->fz > 0.0 ? in->fz : 0.0;
        magic_formula(m, in, use_mode, fz, kappa, alpha, y);
        double S = mf52_load_factor(v, in->omega, y->Fx, y->Fy, in->gamma);
        cs->pen = mf52_deflection_at_load(v, fz, S);
        cs->re = mf52_effective_radius(v, cs->pen, 0.0) - cs->cp.drop;
    } else {
        double fx = 0.0, fy = 0.0;
        fz = 0.0;
        for (int it = 0; it < LOAD_ITERATIONS; it++) {
            double next = sidewall_load(m, in, cs, fx, fy);
            int done = it > 0 && fabs(next - fz) <= 1e-13 * fabs(next);
            fz = next;
            magic_formula(m, in, use_mode, fz, kappa, alpha, y);
            if (done || !v->forces_in_load || isnan(fz)) break;
            fx = y->Fx;
            fy = y->Fy;
        }
    }
    pacmc_geometry g;
    pacmc_crown_geometry(&m->crown, &cs->cp, in->gamma, cs->pen, &g);
    double arm = fz > 0.0 ? g.contact_y : 0.0;
    double mirror = y->mirrored ? -1.0 : 1.0;
    out->fx = y->Fx + 0.0;
    out->fy = y->Fy + 0.0;
    out->fz = fz;
    out->mx = y->Mx + arm * fz + 0.0;
    out->my = y->My + 0.0;
    out->mz = y->Mz - arm * y->Fx + 0.0;
    out->rl = g.rl;
    out->re = cs->re;
    double *c = out->channel;
    c[CH_TRAIL] = y->t;
    c[CH_MZR] = y->Mzr * mirror;
    c[CH_KXK] = y->Kxk;
    c[CH_KYA] = y->Kya;
    c[CH_KYG] = y->Kyg; /* a stiffness: the same under the mirror, like kya */
    c[CH_GYK] = y->Gyk;
    c[CH_FX0] = y->Fx0;
    c[CH_FY0] = y->Fy0 * mirror;
    c[CH_MUY] = y->muy;
    c[CH_RHO] = cs->pen;
    c[CH_RL] = g.rl;
    c[CH_RE] = cs->re;
    c[CH_HEIGHT] = g.height;
    c[CH_CONTACT_Y] = arm;
    c[CH_CROWN_S] = cs->cp.s;
    c[CH_CLAMPED] = y->clamped;
    return tire_output_finite_or_clear(out);
}

static int pacmc_steady(const void *mv, const tire_input *in, tire_output *out)
{
    const pacmc_model *m = mv;
    int use_mode = in->use_mode == TIRE_USE_MODE_FILE ? m->p.use_mode : in->use_mode;
    memset(out, 0, sizeof *out);
    if (!valid_use_mode(use_mode)) return -1;
    contact_state cs;
    contact_from_input(m, in, &cs);
    mf52_outputs y;
    return evaluate(m, in, use_mode, &cs, cs.kappa, in->alpha, out, &y);
}

static double pacmc_penetration_at_load(const void *mv, double fz)
{
    const pacmc_model *m = mv;
    return mf52_deflection_at_load(&m->v, fz, 1.0);
}

/* The upright rolling radius (the STI's; a profile's inclined one is applied in the model). */
static double pacmc_rolling_radius(const void *mv, double rho, double fz)
{
    const pacmc_model *m = mv;
    if (!(rho > 0.0) && fz > 0.0) rho = mf52_deflection_at_load(&m->v, fz, 1.0);
    return mf52_effective_radius(&m->v, rho, 0.0);
}

/* USE_MODE 11-14: the lagged slips of the stretched string, the low-speed blend and the
 * gyroscopic couple.  Another mode (an override): steady state, the states decay. */
static int pacmc_transient(const void *mv, const tire_input *in, const double *state,
                           tire_output *out, double *state_dot)
{
    const pacmc_model *m = mv;
    const mf52_params *p = &m->p;
    int use_mode = in->use_mode == TIRE_USE_MODE_FILE ? p->use_mode : in->use_mode;
    if (!valid_use_mode(use_mode) || !is_string_mode(use_mode)) {
        for (int j = 0; j < MF52_STRING_NSTATES; j++) state_dot[j] = -state[j];
        return pacmc_steady(mv, in, out);
    }
    contact_state cs;
    contact_from_input(m, in, &cs);
    double fz_sigma = in->vertical == TIRE_FZ_GIVEN ? (in->fz > 0.0 ? in->fz : 0.0)
                                                    : sidewall_load(m, in, &cs, 0.0, 0.0);
    double sk, sa_unused, sk0, sa0;
    mf52_relaxation_lengths(p, fz_sigma, in->gamma, &sk, &sa_unused);
    mf52_relaxation_lengths(p, P(FNOMIN), in->gamma, &sk0, &sa_unused);
    double sa = pacmc_sigma_alpha(p, fz_sigma, in->gamma);
    sa0 = pacmc_sigma_alpha(p, P(FNOMIN), in->gamma);
    sk = fmax(sk, SIGMA_FLOOR * sk0);
    sa = fmax(sa, SIGMA_FLOOR * sa0);
    int digit = (use_mode < 0 ? -use_mode : use_mode) % 10;
    double speed = fabs(in->vcx);
    double kappa = tire_lag_kappa(digit != 2 ? sk : 0.0, speed, cs.vsx, state[MF52_STRING_U],
                                  cs.kappa, &state_dot[MF52_STRING_U]);
    double alpha = tire_lag_alpha(digit >= 2 ? sa : 0.0, speed, in->vsy, state[MF52_STRING_V],
                                  in->alpha, &state_dot[MF52_STRING_V]);
    mf52_outputs y;
    contact_state lagged = cs;
    if (evaluate(m, in, use_mode, &lagged, kappa, alpha, out, &y) != 0) return -1;
    double r = mf52_low_speed_factor(p, in->vcx);
    if (r < 1.0) {
        tire_output rest;
        mf52_outputs y0;
        contact_state still = cs;
        if (evaluate(m, in, use_mode, &still, 0.0, 0.0, &rest, &y0) != 0) return -1;
        out->fx -= (1.0 - r) * rest.fx;
        out->fy -= (1.0 - r) * rest.fy;
        out->mz -= (1.0 - r) * rest.mz;
        out->my *= r;
    }
    /* the gyroscopic couple, eq. 102-105: alpha_r,eq as in the combined aligning moment (from the
       file's frame, y; the cosine is even, so mirroring does not change it); v and Vr are the
       vehicle's, so the couple needs no mirroring */
    double c_gyr = P(QTZ1) * P(LGYR) * P(MBELT);
    if (c_gyr != 0.0 && digit >= 2 && out->fz > 0.0) {
        double ar = y.alpha_used + y.SHf, ratio = y.Kya != 0.0 ? y.Kxk / y.Kya : 0.0;
        double ar_eq = atan(sqrt(tan(ar) * tan(ar) + ratio * ratio * kappa * kappa));
        double vr = in->omega * lagged.re;
        out->mz += c_gyr * vr * state_dot[MF52_STRING_V] * cos(atan(y.Br * ar_eq));
    }
    return tire_output_finite_or_clear(out);
}

const tire_model_ops tire_model_pacmc = {
    .name = "PAC_MC",
    .formats = pacmc_formats,
    .load = pacmc_load,
    .free = pacmc_free,
    .nstates = pacmc_nstates,
    .eval_steady = pacmc_steady,
    .eval_transient = pacmc_transient,
    .rolling_radius = pacmc_rolling_radius,
    .penetration_at_load = pacmc_penetration_at_load,
    .channel_names = pacmc_channels,
};
