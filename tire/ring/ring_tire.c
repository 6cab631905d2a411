/* The flexible-ring tire behind the common tire interface (tire/tire_model.h): the FTire data
 * file (PROPERTY_FILE_FORMAT = 'FTIRE') read and preprocessed (ring_params, ring_preprocess),
 * the belt advanced by its own one-step integrator (ring_integrator) in step with IDA, the six
 * wheel forces and moments handed to the STI.
 *
 * States and time (the protocol of tire_model.h "Models with internal states"): the committed
 * belt state (x_c, v_c, rim angle phi_c) belongs to the last accepted time t_c.  A trial
 * evaluation at time t integrates from it over [t_c, t] in N = ceil((t - t_c) /
 * maximum_time_step) equal steps; within the interval the rim spin and the road plane (in the
 * wheel frame) go linearly from their values at t_c to those at t, and the rim angle is the
 * trapezoidal integral of the spin.  The forces are those on the rim at t.  A commit keeps the
 * result; a trial leaves the committed state as it was, so a residual is a function of
 * (t, y) alone and the solver's finite-difference Jacobian of the six forces (over the trial
 * integration) is consistent.  Should the belt's Newton fail, the interval is re-integrated
 * with twice as many steps (up to 16 times as many).  The committed state is what the
 * integrator steps: the belt's x and v (ring_integrator.x, .v); a stage that gives the
 * integrator more states (the tread blocks' shear states of ring_tread) must add them to the
 * snapshot (integrate_to restores, commit keeps) or a trial would leak into the next one.
 *
 * Initial state: the belt's in-plane static equilibrium on the road at the design pose
 * (ring_static_inplane, at rest, no friction), committed before the initial-conditions
 * analysis; the lateral displacements and the velocities start at zero.
 *
 * Frames: the belt lives in the wheel frame of tire/ring/ring_road.h, treated as inertial: the
 * rim centre's acceleration, the frame's rotation (steering, camber rates) and gravity do not
 * act on the belt mass (they would need a body-force term in ring_belt_forces).  With the
 * rim-fixed mass of the CTI message on the rim part the static and rolling loads are right;
 * the belt's share of the wheel's inertia in fast vertical motion is missing.
 *
 * Outputs: the force and moment of the belt on the rim (foundation reactions, ring_loads),
 * given to the STI as the equivalent force at C in ISO W (tire_force_at_centre gives back the
 * same force and moment at the wheel centre).  Without a road contact point (wheel lifted,
 * off the road data) the belt integrates free of the road and no force is passed on.
 * Channels: blocks in contact, belt steps of the last integration. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tire/ring/ring_integrator.h"
#include "tire/ring/ring_preprocess.h"
#include "tire/ring/ring_road.h"
#include "tire/ring/ring_static.h"
#include "tire/ring/ring_tire.h"
#include "tire/tire_model.h"

#define MATRIX_STEP_RATIO 0.25 /* see integrate_to */
#define MAX_REFINEMENTS 4
#define MAX_TRIAL_SPAN 1.0  /* s: see integrate_to */   /* step halvings after a failed belt Newton: 16x the steps */

typedef struct ring_tire {
    ring_file_data p;
    ring_model m;
    ring_integrator it;
    /* the committed state */
    double *x_c, *v_c;
    double t_c, phi_c, omega_c;
    ring_road_plane road_c;
    int road_c_valid;
    int initialised;         /* the initial state was set (TIRE_INITIAL) */
    /* the end of the last integration */
    double phi_end;
    int steps_last;
    double *f;               /* node forces (workspace) */
    double h_matrix;         /* the step the integrator's kept Newton matrix was built with */
    int builds_seen;
    /* the last trial: its inputs and outputs (the Jacobian's colours that do not move the
       wheel evaluate the tire again at the same wheel state and time) */
    int last_valid;
    double last_time;
    tire_wheel_state last_wheel;
    tire_output last_out;
    ring_tire_stats stats;
} ring_tire;

static void ring_tire_free(void *model)
{
    ring_tire *rt = model;
    if (!rt) return;
    ring_integrator_free(&rt->it);
    ring_model_free_tables(&rt->m);
    free(rt->x_c);
    free(rt->v_c);
    free(rt->f);
    free(rt);
}

static void *ring_tire_load(const teim_file *f, diag_list *d)
{
    ring_tire *rt = calloc(1, sizeof *rt);
    if (!rt) return NULL;
    if (ring_params_read(f, &rt->p, d) != 0 || ring_preprocess(&rt->p, &rt->m, d) != 0) {
        free(rt);                /* ring_preprocess frees the tables on failure */
        return NULL;
    }
    size_t n = (size_t)ring_dofs(&rt->m);
    rt->x_c = calloc(n, sizeof *rt->x_c);
    rt->v_c = calloc(n, sizeof *rt->v_c);
    rt->f = calloc(n, sizeof *rt->f);
    if (!rt->x_c || !rt->v_c || !rt->f
        || ring_integrator_init(&rt->it, &rt->m, rt->m.max_time_step, rt->m.bdf_parameter) != 0) {
        diag_error(d, rt->p.file_loc, "out of memory (flexible-ring tire, %d belt nodes)", rt->m.n);
        ring_tire_free(rt);
        return NULL;
    }
    ring_reference_state(&rt->m, 0.0, rt->x_c);
    return rt;
}

static int ring_tire_nstates(const void *model)
{
    (void)model;
    return 0;                /* the belt's states are the model's own, not DIFFs */
}

/* The ring has no steady state without its belt states: `tire eval` cannot use it. */
static int ring_tire_steady(const void *model, const tire_input *in, tire_output *out)
{
    (void)model; (void)in;
    memset(out, 0, sizeof *out);
    return -1;
}

/* An effective rolling radius for the STI's slip quantities (requests only; the ring's forces
 * do not use it): the unloaded radius less a third of the deflection, the usual behaviour of
 * a radial tire whose belt hardly stretches. */
static double ring_tire_rolling_radius(const void *model, double rho, double fz)
{
    (void)fz;
    const ring_tire *rt = model;
    return rt->m.r_free - (rho > 0 ? rho : 0.0) / 3.0;
}

/* The deflection of the file's static curve at load fz: F = a d + b d^2 through the two
 * static loads (the set-up's estimate; the deck's statics are the ring's own). */
static double ring_tire_penetration_at_load(const void *model, double fz)
{
    const ring_tire *rt = model;
    double d1 = rt->p.defl[0], d2 = rt->p.defl[1], f1 = rt->p.load[0], f2 = rt->p.load[1];
    double b = (f2 / d2 - f1 / d1) / (d2 - d1), a = f1 / d1 - b * d1;
    if (!(fz > 0)) return 0.0;
    if (fabs(b) < 1e-12 * fabs(a)) return fz / a;
    return (-a + sqrt(a * a + 4.0 * b * fz)) / (2.0 * b);
}

static const char *const ring_channels[] = {"blocks_in_contact", "belt_steps", NULL};

/* The plane at fraction s of the interval between the committed plane and the trial's. */
static void plane_between(const ring_road_plane *a, const ring_road_plane *b, double s, ring_road_plane *out)
{
    double l = 0.0;
    for (int k = 0; k < 3; k++) {
        out->normal[k] = a->normal[k] + s * (b->normal[k] - a->normal[k]);
        l += out->normal[k] * out->normal[k];
    }
    l = sqrt(l);
    for (int k = 0; k < 3; k++) out->normal[k] /= l;
    out->height = a->height + s * (b->height - a->height);
    out->mu_scale = a->mu_scale + s * (b->mu_scale - a->mu_scale);
}

/* The belt from the committed state to time t (road: the plane at t, NULL: none); the result
 * in it->x, it->v and rt->phi_end.  0, or -1 when the belt's Newton failed at every step size
 * tried (the committed state is then held). */
static int integrate_to(ring_tire *rt, double t, const ring_road_plane *road, double omega)
{
    ring_integrator *it = &rt->it;
    size_t bytes = (size_t)it->dofs * sizeof(double);
    double span = t - rt->t_c;
    rt->phi_end = rt->phi_c;
    rt->steps_last = 0;
    memcpy(it->x, rt->x_c, bytes);
    memcpy(it->v, rt->v_c, bytes);
    if (!(span > 0)) return 0;
    /* an analysis that reports no accepted steps (kinematics): no belt, no force */
    if (span > MAX_TRIAL_SPAN) return -1;
    int n = (int)ceil(span / rt->m.max_time_step * (1.0 - 1e-12));
    if (n < 1) n = 1;
    for (int refine = 0; refine <= MAX_REFINEMENTS; refine++, n *= 2) {
        double h = span / n, phi = rt->phi_c, omega_prev = rt->omega_c;
        it->h = h;
        /* the kept iteration matrix m I - h theta (C + h theta K) belongs to its step: for a
           step far from it the modified Newton converges slowly (each iteration a dense
           solve), a fresh matrix is cheaper */
        if (it->have_matrix && fabs(h / rt->h_matrix - 1.0) > MATRIX_STEP_RATIO) it->have_matrix = 0;
        int ok = 1;
        for (int k = 1; k <= n && ok; k++) {
            double s = (double)k / n, om = rt->omega_c + s * (omega - rt->omega_c);
            phi += 0.5 * h * (omega_prev + om);
            omega_prev = om;
            ring_rim rim = {phi, om};
            ring_road_plane mid;
            const ring_road_plane *pl = road;
            if (road && rt->road_c_valid && k < n) {
                plane_between(&rt->road_c, road, s, &mid);
                pl = &mid;
            }
            ok = ring_integrator_step(it, &rim, pl) == 0;
            if (it->matrix_builds != rt->builds_seen) {
                rt->builds_seen = it->matrix_builds;
                rt->h_matrix = h;
            }
            rt->stats.belt_steps++;
        }
        if (ok) {
            rt->phi_end = phi;
            rt->steps_last = n;
            return 0;
        }
        memcpy(it->x, rt->x_c, bytes);
        memcpy(it->v, rt->v_c, bytes);
    }
    return -1;
}

static void commit(ring_tire *rt, double t, const ring_road_plane *road, double omega)
{
    size_t bytes = (size_t)rt->it.dofs * sizeof(double);
    memcpy(rt->x_c, rt->it.x, bytes);
    memcpy(rt->v_c, rt->it.v, bytes);
    rt->t_c = t;
    rt->phi_c = rt->phi_end;
    rt->omega_c = omega;
    rt->road_c_valid = road != NULL;
    if (road) rt->road_c = *road;
}

/* The belt's in-plane static shape on the road at rest (the initial state). */
static void initial_state(ring_tire *rt, double t, const ring_road_plane *road, double omega)
{
    size_t bytes = (size_t)rt->it.dofs * sizeof(double);
    ring_reference_state(&rt->m, 0.0, rt->it.x);
    memset(rt->it.v, 0, bytes);
    if (road && ring_static_inplane(&rt->m, road, rt->it.x, NULL) < 0)
        ring_reference_state(&rt->m, 0.0, rt->it.x);   /* no equilibrium: start unloaded */
    rt->phi_end = 0.0;
    commit(rt, t, road, omega);
}

static void force_at_contact(const ring_wheel_frame *frame, const tire_contact *c,
                             const ring_loads *loads, tire_output *out);

static int ring_tire_eval_internal(void *model, const tire_internal_input *in, tire_output *out)
{
    ring_tire *rt = model;
    if (in->commit == TIRE_TRIAL && rt->last_valid && rt->last_time == in->time
        && memcmp(&rt->last_wheel, in->wheel, sizeof rt->last_wheel) == 0) {
        *out = rt->last_out;     /* the same trial as the last one: the same result */
        rt->stats.repeated_trials++;
        return 0;
    }
    rt->last_valid = 0;
    if (in->commit == TIRE_TRIAL) rt->stats.trials++;
    else rt->stats.commits++;
    memset(out, 0, sizeof *out);
    ring_wheel_frame fr;
    if (ring_wheel_frame_make(in->wheel, in->contact, &fr) != 0) return -1;
    ring_road_plane plane;
    const ring_road_plane *road = ring_road_plane_at_contact(in->road, in->contact, &fr, &plane) == 0
                                  ? &plane : NULL;
    double omega_w[3];
    ring_frame_to_wheel(&fr, in->wheel->omega, omega_w);
    double omega = omega_w[1];          /* spin about +y of the wheel frame */
    if (in->commit == TIRE_INITIAL && !rt->initialised) {
        initial_state(rt, in->time, road, omega);
        rt->initialised = 1;
    } else {
        int rc = integrate_to(rt, in->time, road, omega);
        if (in->commit == TIRE_COMMIT && rc == 0) commit(rt, in->time, road, omega);
        if (rc != 0) return -1;
    }
    ring_rim rim = {rt->phi_end, omega};
    ring_loads loads;
    ring_belt_forces(&rt->m, &rim, road, rt->it.x, rt->it.v, rt->f, &loads);
    out->channel[0] = loads.blocks_in_contact;
    out->channel[1] = rt->steps_last;
    const tire_contact *c = in->contact;
    out->rl = c ? c->rl : rt->m.r_free;
    out->re = ring_tire_rolling_radius(rt, c ? c->rho : 0.0, 0.0);
    if (c) force_at_contact(&fr, c, &loads, out);
    if (in->commit == TIRE_TRIAL) {
        rt->last_valid = 1;
        rt->last_time = in->time;
        rt->last_wheel = *in->wheel;
        rt->last_out = *out;
    }
    return 0;
}

/* The belt's force and moment on the rim (wheel frame, about the centre) as the force at C in
 * ISO W that tire_force_at_centre moves back to the centre: M_C = M_centre - (C - W) x F. */
static void force_at_contact(const ring_wheel_frame *frame, const tire_contact *c,
                             const ring_loads *loads, tire_output *out)
{
    const ring_wheel_frame *fr = frame;
    double f[3], mc[3], arm[3], am[3];
    ring_frame_to_road(fr, loads->rim_force, f);
    ring_frame_to_road(fr, loads->rim_moment, mc);
    for (int k = 0; k < 3; k++) arm[k] = c->point[k] - fr->origin[k];
    am[0] = arm[1] * f[2] - arm[2] * f[1];
    am[1] = arm[2] * f[0] - arm[0] * f[2];
    am[2] = arm[0] * f[1] - arm[1] * f[0];
    double *fo[3] = {&out->fx, &out->fy, &out->fz}, *mo[3] = {&out->mx, &out->my, &out->mz};
    for (int a = 0; a < 3; a++) {
        *fo[a] = 0.0;
        *mo[a] = 0.0;
        for (int k = 0; k < 3; k++) {
            *fo[a] += f[k] * c->w_axes[a][k];
            *mo[a] += (mc[k] - am[k]) * c->w_axes[a][k];
        }
    }
}

/* The seed's CTI message: the rim-fixed mass properties the user adds to the rim part. */
static void ring_tire_setup_message(const void *model, char *buf, size_t size)
{
    const ring_tire *rt = model;
    ring_rim_mass_message(&rt->m, buf, size);
}

void ring_tire_get_stats(const void *model, ring_tire_stats *out)
{
    const ring_tire *rt = model;
    *out = rt->stats;
    out->newton_iterations = rt->it.newton_iterations;
    out->matrix_builds = rt->it.matrix_builds;
}

static const char *const ring_formats[] = {"FTIRE", NULL};

const tire_model_ops tire_model_ring = {
    .name = "FTIRE (flexible ring)",
    .formats = ring_formats,
    .load = ring_tire_load,
    .free = ring_tire_free,
    .nstates = ring_tire_nstates,
    .eval_steady = ring_tire_steady,
    .eval_transient = NULL,
    .rolling_radius = ring_tire_rolling_radius,
    .penetration_at_load = ring_tire_penetration_at_load,
    .channel_names = ring_channels,
    .contact_spec = NULL,
    .scaling_factor = NULL,
    .eval_internal = ring_tire_eval_internal,
    .setup_message = ring_tire_setup_message,
};
