/* PAC2002 / MF 5.2 stretched-string transient model, USE_MODE 11-15 (see mf52_transient.h). */
#include "tire/mf52_transient.h"
#include "tire/mf52_internal.h"
#include "tire/tire_relaxation.h"

#include <math.h>

#define P(name) (p->v[MF52_##name])

static const double pi = 3.14159265358979323846;

/* The seed's "VXLOW  Approximately 1 m/s" when a file gives none. */
#define VXLOW_DEFAULT 1.0
/* Lengths are held at this fraction of their FNOMIN value at small loads (lift-off). */
#define SIGMA_FLOOR 0.01

int mf52_is_string_mode(int use_mode)
{
    int a = use_mode < 0 ? -use_mode : use_mode;
    return a >= 10 && a <= 15;
}

static double length_kappa(const mf52_params *p, double fz)
{
    if (p->mf6) {
        double sk, sa;
        mf61_relaxation_lengths(p, fz, 0.0, p->dpi, &sk, &sa);
        return sk;
    }
    double fz0 = P(FNOMIN), fz0p = P(LFZO) * fz0;
    if (!(fz > 0.0) || !(fz0p > 0.0)) return 0.0;
    double dfz = (fz - fz0p) / fz0p;
    double s = fz * (P(PTX1) + P(PTX2) * dfz) * exp(-P(PTX3) * dfz) * (P(UNLOADED_RADIUS) / fz0) *
               P(LSGKP);                                                         /* eq. 94 */
    return s > 0.0 ? s : 0.0;
}

static double length_alpha(const mf52_params *p, double fz, double gamma)
{
    if (p->mf6) {
        double sk, sa;
        mf61_relaxation_lengths(p, fz, gamma, p->dpi, &sk, &sa);
        return sa;
    }
    double fz0p = P(LFZO) * P(FNOMIN);
    if (!(fz > 0.0) || !(fz0p > 0.0) || P(PTY2) == 0.0) return 0.0;
    double x = fz / (P(PTY2) * fz0p);                 /* sin(2 atan(x)) = 2x / (1 + x^2) */
    double gy = gamma * P(LGAY);
    double s = P(PTY1) * (2.0 * x / (1.0 + x * x)) * (1.0 - P(PKY3) * fabs(gy)) *
               P(UNLOADED_RADIUS) * P(LFZO) * P(LSGAL);                            /* eq. 95 */
    return s > 0.0 ? s : 0.0;
}

void mf52_relaxation_lengths(const mf52_params *p, double fz, double gamma, double *sigma_kappa,
                             double *sigma_alpha)
{
    *sigma_kappa = length_kappa(p, fz);
    *sigma_alpha = length_alpha(p, fz, gamma);
}

double mf52_low_speed_factor(const mf52_params *p, double vcx)
{
    double vlow = P(VXLOW) > 0.0 ? P(VXLOW) : VXLOW_DEFAULT;
    double a = fabs(vcx);
    if (a >= vlow) return 1.0;
    return 0.5 * (1.0 - cos(pi * a / vlow));
}

/* Which lags a mode needs: units digit 1 Fx only, 2 Fy only, 3-5 both (0: neither). */
static int needs_kappa(int use_mode)
{
    int d = (use_mode < 0 ? -use_mode : use_mode) % 10;
    return d == 1 || d >= 3;
}

static int needs_alpha(int use_mode)
{
    int d = (use_mode < 0 ? -use_mode : use_mode) % 10;
    return d >= 2;
}

void mf52_string_rates(const mf52_params *p, int use_mode, double fz, double gamma, double vcx,
                       double vsx, double vsy, double kappa, double alpha, const double *state,
                       double *state_dot, mf52_string_slip *out)
{
    double vabs = fabs(vcx);
    double sk = length_kappa(p, fz), sa = length_alpha(p, fz, gamma);
    double sk_floor = SIGMA_FLOOR * length_kappa(p, P(FNOMIN));
    double sa_floor = SIGMA_FLOOR * length_alpha(p, P(FNOMIN), gamma);
    if (sk < sk_floor) sk = sk_floor;
    if (sa < sa_floor) sa = sa_floor;
    out->sigma_kappa = sk;
    out->sigma_alpha = sa;
    /* eq. 92, 93 (rates) and 96, 97 (lagged slips); a state the mode does not lag decays */
    out->kappa = tire_lag_kappa(needs_kappa(use_mode) ? sk : 0.0, vabs, vsx, state[MF52_STRING_U],
                                kappa, &state_dot[MF52_STRING_U]);
    out->alpha = tire_lag_alpha(needs_alpha(use_mode) ? sa : 0.0, vabs, vsy, state[MF52_STRING_V],
                                alpha, &state_dot[MF52_STRING_V]);
}

/* ---- load-time check ------------------------------------------------------------------------ */

static src_loc key_loc(const teim_file *f, mf52_param_id id, int *found)
{
    const char *name = mf52_param_name(id);
    const teim_key *k = teim_find_key(teim_find_block(f, mf52_param_block(id)), name);
    for (int i = 0; !k && i < f->nblocks; i++) k = teim_find_key(&f->blocks[i], name);
    *found = k != NULL;
    if (k) return k->value.loc;
    src_loc loc = {f->nblocks > 0 ? f->blocks[0].loc.file : f->name, 0, 0};
    return loc;
}

/* One needed coefficient: present and satisfying its condition, else an error. */
static int require(const teim_file *f, const mf52_params *p, mf52_param_id id, int ok,
                   const char *what, diag_list *d)
{
    int found;
    src_loc loc = key_loc(f, id, &found);
    if (found && ok) return 0;
    if (!found)
        diag_error(d, loc, "[%s] %s is missing: USE_MODE %d (stretched-string relaxation) needs "
                   "it for the %s", mf52_param_block(id), mf52_param_name(id), p->use_mode, what);
    else
        diag_error(d, loc, "[%s] %s = %g: USE_MODE %d (stretched-string relaxation) needs a "
                   "positive %s at FNOMIN", mf52_param_block(id), mf52_param_name(id),
                   p->v[id], p->use_mode, what);
    return -1;
}

int mf52_transient_check(const teim_file *f, const mf52_params *p, diag_list *d)
{
    if (!mf52_is_string_mode(p->use_mode)) return 0;
    int rc = 0;
    double fz0 = P(FNOMIN);
    if (p->mf6) {
        /* MF 6.x: the lengths come from the carcass stiffnesses of [STRUCTURAL] */
        if (needs_kappa(p->use_mode) &&
            require(f, p, MF52_LONGITUDINAL_STIFFNESS, length_kappa(p, fz0) > 0.0,
                    "longitudinal relaxation length |Kxk/Cx|", d))
            rc = -1;
        if (needs_alpha(p->use_mode) &&
            require(f, p, MF52_LATERAL_STIFFNESS, length_alpha(p, fz0, 0.0) > 0.0,
                    "lateral relaxation length |Kya/Cy|", d))
            rc = -1;
        return rc;
    }
    if (needs_kappa(p->use_mode)) {
        if (require(f, p, MF52_PTX1, P(PTX1) > 0.0, "longitudinal relaxation length", d)) rc = -1;
        else if (require(f, p, MF52_LSGKP, length_kappa(p, fz0) > 0.0,
                         "longitudinal relaxation length", d))
            rc = -1;
    }
    if (needs_alpha(p->use_mode)) {
        if (require(f, p, MF52_PTY1, P(PTY1) > 0.0, "lateral relaxation length", d)) rc = -1;
        else if (require(f, p, MF52_PTY2, P(PTY2) > 0.0, "lateral relaxation length", d)) rc = -1;
        else if (!(length_alpha(p, fz0, 0.0) > 0.0)) {
            int found;
            src_loc loc = key_loc(f, MF52_LSGAL, &found);
            diag_error(d, loc, "[SCALING_COEFFICIENTS] LSGAL = %g, LFZO = %g: USE_MODE %d needs "
                       "a positive lateral relaxation length at FNOMIN", P(LSGAL), P(LFZO),
                       p->use_mode);
            rc = -1;
        }
    }
    return rc;
}
