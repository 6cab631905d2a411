/* PAC2002 / MF-Tyre 5.x / PAC-TIME behind the common tire interface (tire/tire_model.h).
 *
 * The equations live in the plain API: tire/mf52_forces.c (steady-state forces and moments),
 * tire/pactime.c (PAC-TIME's pure side slip), tire/mf52_vertical.c (load, radii, bottoming).
 * This file only maps the interface onto them:
 *  - files: PROPERTY_FILE_FORMAT 'PAC2002', 'MF_05', 'PAC-TIME', 'USER' (mf52_load_teim accepts
 *    'USER' only with FITTYP 5, 6, 21 (MF 5.x) or 61, 62 (MF 6.x, tire/mf61_forces.c, at the file's
 *    INFLPRES) and names the file and FITTYP otherwise);
 *  - USE_MODE: the file's, or in->use_mode when it is not TIRE_USE_MODE_FILE; the units digit
 *    picks the outputs (seed table "USE_MODE Values of PAC2002": 0 Fz only, 1 Fx My, 2 Fy Mx Mz,
 *    3 uncombined, 4 combined, 5 combined + turn slip evaluated as 4), a negative value
 *    mirrors.  Units digit 5 applies turn slip and the parking torque (tire/mf52_turn_slip.h,
 *    [TURNSLIP_COEFFICIENTS], defaults said in a warning).  21-25: the contact-mass model
 *    (tire/mf52_contact_mass.h), 9 states on the tire's DIFFs, evaluated by pac_transient as the
 *    steady-state model at the contact body's slips plus the carcass.  11-15: the stretched-string
 *    relaxation (tire/mf52_transient.h), two states (the string deflections u, v on the ARRAY's
 *    two DIFFs), kappa and alpha replaced by the lagged slips; an MF 6.x file's lengths come
 *    from its slip and carcass stiffnesses (|Kxk/Cx|, |Kya/Cy|, [STRUCTURAL]) instead of
 *    PTX/PTY.  An override outside 0..5, 10..15, 20..25 (either sign)
 *    cannot be evaluated: -1;
 *  - pressure: an MF 6.x tire runs at in->pressure when it is positive (limited to PRESMIN..
 *    PRESMAX), else at the file's INFLPRES: forces, relaxation lengths and vertical stiffness;
 *  - online scaling: the [SCALING_COEFFICIENTS] factors (except LCZ, which the vertical model
 *    takes at load) can follow a VARIABLE (tire/sti_scaling.c): the steady evaluation then runs
 *    on a copy of the parameters with those factors multiplied by the VARIABLEs' values;
 *  - start-up smoothing: none.  The PAC2002 and PAC-TIME USE_MODE tables of the seed have no
 *    smoothing mode (unlike Fiala's USE_MODE 2 or the 5.2.1 tire's 3 and 4), so the forces are
 *    never ramped over the first 0.1 s;
 *  - side: mounted on the other side than its TYRESIDE (LEFT/RIGHT), the tire is mirrored
 *    (mf52_forces.h); SYMMETRIC, UNKNOWN or absent are used as measured on both sides;
 *  - vertical: with a penetration (dynamics) Fz = S Fe(rho) + Kz rho_dot + the rim's load, rho
 *    the STI's geometric penetration plus the spin growth of the free radius; S depends on the
 *    Fx, Fy the Magic Formula gives at that Fz, so the two are iterated to a fixed point.  With
 *    a load given (tire eval, rigs) the Magic Formula runs at that Fz and rho, Rl, Re are the
 *    ones that carry it (no damping, no bottoming: the given load is the tire's own);
 *  - channels: trail (pneumatic trail, m), mzr (residual moment), s (Fx's arm in Mz), kxk, kya
 *    (slip stiffnesses), gxa, gyk (combined-slip weights), fx0, fy0, mz0 (pure-slip values),
 *    muy (lateral friction), rho (deflection, m), rl, re (m), fz_rim (bottoming load, N) and
 *    clamped (the MF52_CLAMP_* bits of the validity ranges that limited this evaluation: the
 *    interface has no message channel at evaluation time, so this is how tire eval shows it).
 *    Odd channels (fy0, mz0, mzr, s) are in the vehicle's frame, i.e. mirrored back. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tire/mf52_contact_mass.h"
#include "tire/mf52_forces.h"
#include "tire/mf52_internal.h"
#include "tire/mf52_transient.h"
#include "tire/mf52_turn_slip.h"
#include "tire/mf52_vertical.h"
#include "tire/tire_model.h"

typedef struct pac_model {
    mf52_params p;
    mf52_vertical v;
    mf52_turn_slip ts;      /* read for every tire (USE_MODE units digit 5 uses it) */
    mf52_contact_mass cm;   /* USE_MODE 21-25 (tire/mf52_contact_mass.h) */
    int contact_mass;       /* 1: the file's USE_MODE is 21-25, nstates = MF52_CM_NSTATES */
} pac_model;

enum {
    CH_TRAIL, CH_MZR, CH_S, CH_KXK, CH_KYA, CH_GXA, CH_GYK, CH_FX0, CH_FY0, CH_MZ0, CH_MUY,
    CH_RHO, CH_RL, CH_RE, CH_FZ_RIM, CH_CLAMPED, CH_COUNT
};
static const char *const pac_channels[] = {"trail", "mzr", "s",   "kxk", "kya",    "gxa",
                                           "gyk",   "fx0", "fy0", "mz0", "muy",    "rho",
                                           "rl",    "re",  "fz_rim", "clamped", NULL};
static const char *const pac_formats[] = {"PAC2002", "MF_05", "PAC-TIME", "USER", NULL};

/* Fixed-point iterations of Fz -> Fx, Fy -> Fz at most (each is one Magic Formula evaluation). */
#define LOAD_ITERATIONS 40

static void pac_free(void *m)
{
    pac_model *pm = m;
    if (!pm) return;
    mf52_vertical_free(&pm->v);
    free(pm);
}

/* One note per tire naming the parameters the file left to the defaults of the table in
 * tire/mf52_params.h (issue 7: "print, per tire, which ones a file relied on"); the note is
 * cut at the message length with the count kept. */
static void note_defaults(const teim_file *f, const mf52_params *p, diag_list *d)
{
    char list[900];
    size_t n = 0;
    int count = 0, listed = 0;
    for (int i = 0; i < MF52_NPARAMS; i++) {
        if (p->present[i] || i == MF52_FITTYP) continue;
        if (i == MF52_BOTTOMING_RADIUS) continue; /* absent means RIM_RADIUS (mf52_vertical.h) */
        if (!mf52_param_used(p, (mf52_param_id)i))
            continue; /* e.g. PAC2002 has no PKY4-6 (its law is PAC-TIME's with PKY4 = 2) and
                         no MF 6.x pressure terms */
        if ((i == MF52_QFCX1 && teim_find_key(teim_find_block(f, "VERTICAL"), "QFCX")) ||
            (i == MF52_QFCY1 && teim_find_key(teim_find_block(f, "VERTICAL"), "QFCY")) ||
            (i == MF52_QFCG1 && teim_find_key(teim_find_block(f, "VERTICAL"), "QFCG")))
            continue; /* given under the alias */
        count++;
        const char *name = mf52_param_name((mf52_param_id)i);
        if (n + strlen(name) + 2 < sizeof list) {
            n += (size_t)snprintf(list + n, sizeof list - n, "%s%s", listed ? " " : "", name);
            listed++;
        }
    }
    if (count == 0) return;
    src_loc loc = {f->nblocks > 0 ? f->blocks[0].loc.file : f->name, 0, 0};
    diag_add(d, DIAG_NOTE, loc, "%d parameters not in the file take their defaults (scaling "
             "factors 1, PKY4 2, ranges unlimited, the rest 0): %s%s", count, list,
             listed < count ? " ..." : "");
}

static void *pac_load(const teim_file *f, diag_list *d)
{
    pac_model *m = calloc(1, sizeof *m);
    if (!m) return NULL;
    if (mf52_load_teim(f, &m->p, d) != 0) {
        free(m);
        return NULL;
    }
    if (mf52_vertical_load(f, &m->p, &m->v, d) != 0) {
        free(m);
        return NULL;
    }
    note_defaults(f, &m->p, d);
    if (mf52_transient_check(f, &m->p, d) != 0) {
        pac_free(m);
        return NULL;
    }
    int a = m->p.use_mode < 0 ? -m->p.use_mode : m->p.use_mode;
    /* turn slip: read always (an override may ask for units digit 5), defaults said only when
     * the file's own mode uses them */
    if (mf52_turn_slip_load(f, &m->ts, a % 10 == 5 && m->p.format != MF52_FORMAT_PACTIME, d) != 0 ||
        (a >= 20 && mf52_contact_mass_load(f, &m->p, &m->cm, d) != 0)) {
        pac_free(m);
        return NULL;
    }
    m->contact_mass = a >= 20;
    return m;
}

static int pac_nstates(const void *mv)
{
    const pac_model *m = mv;
    if (m->contact_mass) return MF52_CM_NSTATES;
    return mf52_is_string_mode(m->p.use_mode) ? MF52_STRING_NSTATES : 0;
}

/* The model the evaluation runs on: m itself, or (online scaling) a copy in *scaled with the
 * factors of in multiplied by their VARIABLEs' values.  A shallow copy: the vertical model's
 * tables are shared, read-only. */
static const pac_model *scaled_model(const pac_model *m, const tire_input *in, pac_model *scaled)
{
    int pressure = m->p.mf6 && in->pressure > 0.0;
    if (in->nscale <= 0 && !pressure) return m;
    *scaled = *m;
    for (int i = 0; i < in->nscale; i++)
        if (in->scale_index[i] >= 0 && in->scale_index[i] < MF52_NPARAMS)
            scaled->p.v[in->scale_index[i]] *= in->scale_value[i];
    if (pressure) {
        /* MF 6.x at the caller's inflation pressure: the steady equations take it from the
           inputs (mf52_inputs.pressure), the relaxation lengths from p.dpi, the vertical
           stiffness from v (a pressure whose 1 + PFZ1 dpi is not positive keeps the file's) */
        scaled->p.dpi = mf61_pressure_increment(&m->p, in->pressure);
        mf52_vertical_at_pressure(&scaled->v, &scaled->p, scaled->p.dpi);
    }
    return scaled;
}

static int pac_scaling_factor(const void *mv, const char *name)
{
    (void)mv;
    int i = mf52_param_find(name);
    if (i < 0 || i == MF52_LCZ || strcmp(mf52_param_block((mf52_param_id)i), "SCALING_COEFFICIENTS"))
        return -1;
    return i;
}

static int valid_use_mode(int u)
{
    int a = u < 0 ? -u : u;
    return a <= 25 && a % 10 <= 5;
}

/* The Magic Formula at load fz with the interface's slips, side, friction and mode. */
static void magic_formula(const pac_model *m, const tire_input *in, int use_mode, double fz,
                          mf52_outputs *y)
{
    mf52_inputs x;
    memset(&x, 0, sizeof x);
    x.Fz = fz;
    x.kappa = in->kappa;
    x.alpha = in->alpha;
    x.gamma = in->gamma;
    x.Vcx = in->vcx;
    x.phit = in->phit;
    x.mu_road = in->mu_road;
    x.pressure = in->pressure;
    x.mount = in->side == TIRE_SIDE_RIGHT ? MF52_MOUNT_RIGHT : MF52_MOUNT_LEFT;
    x.override_use_mode = 1;
    x.use_mode = use_mode;
    x.turn_slip = &m->ts;
    x.omega = in->omega;
    mf52_steady(&m->p, &x, y);
}

/* The vertical force of the elastic and damped sidewall (no rim bottoming) at the point of
 * contact, with the load factor of the in-plane forces fx, fy (QFCX/QFCY; 1 without them). */
static double sidewall_load(const mf52_vertical *v, const tire_input *in, double fx, double fy)
{
    double rho = in->rho + mf52_radius_growth(v, in->omega);
    double damping = rho > 0.0 ? v->kz * in->rho_dot : 0.0;
    double fz = mf52_vertical_elastic(v, rho, in->omega, fx, fy, in->gamma) + damping;
    return fz > 0.0 ? fz : 0.0;
}

static int pac_steady(const void *mv, const tire_input *in, tire_output *out)
{
    pac_model scaled;
    const pac_model *m = scaled_model(mv, in, &scaled);
    const mf52_vertical *v = &m->v;
    memset(out, 0, sizeof *out);
    int use_mode = in->use_mode == TIRE_USE_MODE_FILE ? m->p.use_mode : in->use_mode;
    if (!valid_use_mode(use_mode)) return -1;
    double growth = mf52_radius_growth(v, in->omega);
    mf52_outputs y;
    double fz, rho, fz_rim = 0.0, rim_offset = 0.0;
    if (in->vertical == TIRE_FZ_GIVEN) {
        fz = in->fz > 0.0 ? in->fz : 0.0;
        magic_formula(m, in, use_mode, fz, &y);
        rho = mf52_vertical_deflection(v, fz, in->omega, y.Fx, y.Fy, in->gamma);
    } else {
        rho = in->rho + growth;
        double pen = in->rho;
        fz_rim = mf52_bottoming_load(v, pen, in->gamma, &rim_offset);
        double fx = 0.0, fy = 0.0;
        fz = 0.0;
        for (int it = 0; it < LOAD_ITERATIONS; it++) {
            double next = sidewall_load(v, in, fx, fy);
            int done = it > 0 && fabs(next - fz) <= 1e-13 * fabs(next);
            fz = next;
            magic_formula(m, in, use_mode, fz, &y);
            if (done || !v->forces_in_load || isnan(fz)) break;
            fx = y.Fx;
            fy = y.Fy;
        }
    }
    double mirror = y.mirrored ? -1.0 : 1.0;
    out->fx = y.Fx;
    out->fy = y.Fy;
    out->fz = fz + fz_rim;
    out->mx = y.Mx + fz_rim * rim_offset * (in->gamma < 0.0 ? -1.0 : 1.0);
    out->my = y.My;
    out->mz = y.Mz;
    out->rl = v->r0 + growth - rho;
    out->re = mf52_effective_radius(v, rho, in->omega);
    /* a zero times a negative sign is -0.0: print it as 0 */
    out->fx += 0.0;
    out->fy += 0.0;
    out->mx += 0.0;
    out->my += 0.0;
    out->mz += 0.0;
    double *c = out->channel;
    c[CH_TRAIL] = y.t;
    c[CH_MZR] = y.Mzr * mirror;
    c[CH_S] = y.s * mirror; /* Mz reverses under the mirror, Fx does not */
    c[CH_KXK] = y.Kxk;
    c[CH_KYA] = y.Kya;
    c[CH_GXA] = y.Gxa;
    c[CH_GYK] = y.Gyk;
    c[CH_FX0] = y.Fx0;
    c[CH_FY0] = y.Fy0 * mirror;
    c[CH_MZ0] = y.Mz0 * mirror;
    c[CH_MUY] = y.muy;
    c[CH_RHO] = rho;
    c[CH_RL] = out->rl;
    c[CH_RE] = out->re;
    c[CH_FZ_RIM] = fz_rim;
    c[CH_CLAMPED] = y.clamped;
    if (isnan(out->fx) || isnan(out->fy) || isnan(out->fz) || isnan(out->mz) || isnan(out->re)) {
        memset(out, 0, sizeof *out);
        return -1;
    }
    return 0;
}

static double pac_penetration_at_load(const void *mv, double fz)
{
    const pac_model *m = mv;
    return mf52_deflection_at_load(&m->v, fz, 1.0);
}

/* Re at a penetration; the spin is not known here, so without the radius growth.  When only a
 * load is known (rho <= 0, fz > 0) the deflection that carries it is used. */
static double pac_rolling_radius(const void *mv, double rho, double fz)
{
    const pac_model *m = mv;
    if (!(rho > 0.0) && fz > 0.0) rho = mf52_deflection_at_load(&m->v, fz, 1.0);
    return mf52_effective_radius(&m->v, rho, 0.0);
}

/* USE_MODE 11-15 (a file whose own mode is one of them): the lagged slips of the stretched
 * string replace kappa and alpha; the relaxation lengths are taken at the load the tire
 * carries without the influence of its horizontal forces on Fz (one Fz-only evaluation), so
 * that they need no iteration.  An override to another mode: steady state, the states decay. */
static int string_transient(const pac_model *m, const tire_input *in, int use_mode,
                            const double *state, tire_output *out, double *state_dot)
{
    pac_model scaled;
    m = scaled_model(m, in, &scaled);
    tire_input x = *in;
    x.nscale = 0; /* m is already scaled */
    if (!mf52_is_string_mode(use_mode)) {
        for (int j = 0; j < MF52_STRING_NSTATES; j++) state_dot[j] = -state[j];
        return pac_steady(m, &x, out);
    }
    /* the relaxation lengths take the load without the in-plane forces' effect on it: the
       sidewall spring alone, not a whole Magic Formula evaluation for it */
    double fz = in->vertical == TIRE_FZ_GIVEN ? (in->fz > 0.0 ? in->fz : 0.0)
                                              : sidewall_load(&m->v, in, 0.0, 0.0);
    mf52_string_slip sl;
    mf52_string_rates(&m->p, use_mode, fz, in->gamma, in->vcx, in->vsx, in->vsy, in->kappa,
                      in->alpha, state, state_dot, &sl);
    x.use_mode = use_mode;
    x.kappa = sl.kappa;
    x.alpha = sl.alpha;
    if (pac_steady(m, &x, out) != 0) return -1;
    double r = mf52_low_speed_factor(&m->p, in->vcx);
    if (r < 1.0) {
        tire_output rest;
        x.kappa = x.alpha = 0.0;
        if (pac_steady(m, &x, &rest) != 0) return -1;
        out->fx -= (1.0 - r) * rest.fx;
        out->fy -= (1.0 - r) * rest.fy;
        out->mz -= (1.0 - r) * rest.mz;
        out->my *= r;
    }
    return 0;
}

/* USE_MODE 21-25: the steady-state model at the contact body's slips, then the carcass
 * (tire/mf52_contact_mass.h).  Other modes: steady state, the states held. */
static int pac_transient(const void *mv, const tire_input *in, const double *state,
                         tire_output *out, double *state_dot)
{
    const pac_model *m = mv;
    int use_mode = in->use_mode == TIRE_USE_MODE_FILE ? m->p.use_mode : in->use_mode;
    int a = use_mode < 0 ? -use_mode : use_mode;
    if (pac_nstates(m) == MF52_STRING_NSTATES && !m->contact_mass)
        return string_transient(m, in, use_mode, state, out, state_dot);
    if (!m->contact_mass || a < 20) {
        memset(state_dot, 0, sizeof(double) * (m->contact_mass ? MF52_CM_NSTATES : 0));
        return pac_steady(mv, in, out);
    }
    tire_input patch;
    mf52_cm_patch_input(in, state, &patch);
    int rc = pac_steady(mv, &patch, out);
    const double *c = out->channel;
    mf52_cm_patch pf = {out->fx, out->fy, out->mz, out->fz, c[CH_KXK], c[CH_KYA], c[CH_MUY],
                        c[CH_RHO], out->re};
    mf52_cm_step(&m->cm, in, state, &pf, out, state_dot);
    /* The rolling resistance moment carries sgn(Vx) (mf52_forces.c): a parked wheel, which this
       model holds, creeps back and forth about Vx = 0 and the jump of My at each reversal stops
       the integrator.  At rest there is no rolling to resist: My fades in linearly below VXLOW
       (1 m/s when the file has none). */
    double vxlow = m->p.v[MF52_VXLOW] > 0.0 ? m->p.v[MF52_VXLOW] : 1.0;
    out->my *= fmin(1.0, fabs(in->vcx) / vxlow);
    if (rc != 0 || tire_output_finite_or_clear(out) != 0) {
        memset(state_dot, 0, sizeof(double) * MF52_CM_NSTATES);
        return -1;
    }
    return 0;
}

const tire_model_ops tire_model_pac2002 = {
    .name = "PAC2002",
    .formats = pac_formats,
    .load = pac_load,
    .free = pac_free,
    .nstates = pac_nstates,
    .eval_steady = pac_steady,
    .eval_transient = pac_transient,
    .rolling_radius = pac_rolling_radius,
    .penetration_at_load = pac_penetration_at_load,
    .channel_names = pac_channels,
    .scaling_factor = pac_scaling_factor,
};
