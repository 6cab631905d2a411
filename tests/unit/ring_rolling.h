/* Shared by the ring tire's rolling tests: a standalone rig (no deck) that drives the rim
 * kinematically over a flat road and averages the steady-state forces.
 *
 * The wheel centre stays at a fixed height above the road (the road plane sits `deflection`
 * above the unloaded tire's lowest block tips), travels at speed V with the slip angle alpha
 * (its velocity in the wheel frame is V (cos alpha, -sin alpha, 0), so the ground moves at
 * -that), and the rim turns at omega = V (1 + kappa) / r_roll.  The belt starts in the static
 * equilibrium on the road at rest, the tread blocks unsheared; ring_rig_start accelerates it.
 * Forces are those of the belt on the rim (the solver's view), averaged over whole belt
 * segments' passages to take out the segment ripple. */
#ifndef ADMRUN_RING_ROLLING_H
#define ADMRUN_RING_ROLLING_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "tests/unit/ring_test_util.h"
#include "tire/ring/ring_integrator.h"
#include "tire/ring/ring_static.h"
#include "tire/ring/ring_tread.h"

typedef struct ring_rig {
    ring_model *m;
    ring_integrator it;
    ring_road_plane plane;
    ring_road_query road;
    ring_rim rim;
    double speed, r_roll;
    double target_omega, target_ground[3];  /* what ring_rig_run ramps to */
    double *f;
} ring_rig;

typedef struct ring_rig_result {
    double fx, fy, fz, my;   /* N, N*m: the belt's force and moment on the rim, mean */
    double contact_blocks;   /* mean number of blocks in contact */
    double sliding_share;    /* mean share of those that slide */
} ring_rig_result;

static inline void ring_rig_init(ring_rig *g, ring_model *m, double deflection, double speed,
                                 double r_roll)
{
    g->m = m;
    g->speed = speed;
    g->r_roll = r_roll;
    if (ring_integrator_init(&g->it, m, m->max_time_step, m->bdf_parameter) != 0
        || ring_integrator_enable_tread(&g->it) != 0) {
        fprintf(stderr, "ring rig: no memory\n");
        exit(1);
    }
    g->plane = ring_flat_road_at_deflection(m, deflection);
    if (ring_static_inplane(m, &g->plane, g->it.x, NULL) < 0) {
        fprintf(stderr, "ring rig: no static equilibrium\n");
        exit(1);
    }
    g->road = ring_road_query_plane(&g->plane);
    /* at rest: ring_rig_start accelerates the rig (a start at full speed would ring the belt's
     * rotation mode, 5 % damped, for longer than a test can wait) */
    g->rim.phi = 0.0;
    g->rim.omega = 0.0;
    for (int d = 0; d < 3; d++) g->target_ground[d] = g->road.ground_velocity[d] = 0.0;
    g->target_omega = 0.0;
    g->f = malloc((size_t)ring_dofs(m) * sizeof *g->f);
}

static inline void ring_rig_free(ring_rig *g)
{
    ring_integrator_free(&g->it);
    free(g->f);
}

/* The slip the next ring_rig_run goes to (ISO: kappa = (omega r_roll - Vx) / Vx with Vx =
 * V cos alpha the wheel centre's forward speed; alpha the slip angle, rad). */
static inline void ring_rig_slip(ring_rig *g, double kappa, double alpha)
{
    g->target_omega = g->speed * cos(alpha) * (1.0 + kappa) / g->r_roll;
    g->target_ground[0] = -g->speed * cos(alpha);
    g->target_ground[1] = g->speed * sin(alpha);
    g->target_ground[2] = 0.0;
}

/* Ramps the slip linearly to its target in `ramp` seconds (a step would ring the belt's
 * rotation mode, f1 = 62 Hz with D1 = 5 %, for 50 ms), holds it `settle` seconds, then averages
 * over at least `average` seconds (rounded up to whole belt-segment passages). */
static inline ring_rig_result ring_rig_run(ring_rig *g, double ramp, double settle,
                                           double average)
{
    double h = g->it.h;
    double t_segment = 2.0 * 3.14159265358979323846 / g->m->n / fmax(g->target_omega, 1e-3);
    int n_ramp = (int)ceil(ramp / h), n_settle = n_ramp + (int)ceil(settle / h);
    int n_avg = (int)ceil(ceil(average / t_segment) * t_segment / h);
    double omega0 = g->rim.omega, ground0[3];
    for (int d = 0; d < 3; d++) ground0[d] = g->road.ground_velocity[d];
    ring_rig_result r = {0, 0, 0, 0, 0, 0};
    for (int s = 0; s < n_settle + n_avg; s++) {
        double t = s + 1 >= n_ramp ? 1.0 : (s + 1.0) / n_ramp;
        g->rim.omega = omega0 + t * (g->target_omega - omega0);
        for (int d = 0; d < 3; d++)
            g->road.ground_velocity[d] = ground0[d] + t * (g->target_ground[d] - ground0[d]);
        g->rim.phi += g->rim.omega * h;
        if (ring_integrator_step_road(&g->it, &g->rim, &g->road) != 0) {
            fprintf(stderr, "ring rig: step failed at %d\n", s);
            exit(1);
        }
        if (s < n_settle) continue;
        ring_loads l;
        ring_integrator_forces(&g->it, &g->rim, &g->road, g->f, &l);
        r.fx += l.rim_force[0];
        r.fy += l.rim_force[1];
        r.fz += l.rim_force[2];
        r.my += l.rim_moment[1];
        r.contact_blocks += l.blocks_in_contact;
        r.sliding_share += l.blocks_in_contact ? (double)l.blocks_sliding / l.blocks_in_contact : 0;
    }
    r.fx /= n_avg;
    r.fy /= n_avg;
    r.fz /= n_avg;
    r.my /= n_avg;
    r.contact_blocks /= n_avg;
    r.sliding_share /= n_avg;
    return r;
}

/* Accelerates the rig to its speed at kappa = 0 in 0.04 s, rolls 0.01 s, averages 0.016 s,
 * and moves r_roll
 * so that kappa = 0 is nearly free rolling, with the tread's brush stiffness 2 c_p a^2 (c_p =
 * k_blk_t / block pitch, 2a = blocks in contact x pitch) as the slope: only to centre the
 * small slips of a test near free rolling; stiffnesses come from differences of Fx. */
static inline ring_rig_result ring_rig_start(ring_rig *g)
{
    ring_rig_slip(g, 0.0, 0.0);
    ring_rig_result a = ring_rig_run(g, 0.04, 0.01, 0.016);
    double pitch = g->m->chord0 / g->m->n_blocks;
    double half = 0.5 * a.contact_blocks * pitch;
    double brush = 2.0 * g->m->k_blk_t / pitch * half * half;
    double kappa0 = -a.fx / brush;
    g->r_roll /= 1.0 + kappa0;
    printf("start: Fx %.1f N, Fz %.1f N at the belt radius %.5f m; r_roll -> %.5f m\n", a.fx,
           a.fz, g->m->r_belt, g->r_roll);
    ring_rig_slip(g, 0.0, 0.0);
    return a;
}

#endif
