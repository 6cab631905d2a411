/* The ring tire's own one-step integrator for the belt (the seed: "an implicit integration
 * algorithm (BDF) that calculates the belt shape ... runs parallel but synchronized with the
 * Adams main integrator"; BDF_parameter 0 = Euler explicit, 0.5 = trapezoidal rule, 1 = Euler
 * implicit).
 *
 * The theta method on the belt's first-order form, theta = BDF_parameter:
 *     x1 = x0 + h ((1 - theta) v0 + theta v1)
 *     m (v1 - v0) = h ((1 - theta) F(x0, v0) + theta F(x1, v1))
 * solved for v1 by Newton's method with the iteration matrix m I - h theta (dF/dv + h theta
 * dF/dx), built by coloured finite differences and factored by KLU (sparse LU: a node couples
 * to two nodes either side, 15 entries a column); the matrix is
 * kept between steps and rebuilt only when Newton converges slowly (a modified Newton, as IDA
 * does).  theta = 0 needs no solve (explicit Euler) and is stable only for tiny steps, as the
 * seed warns; theta >= 0.5 is A-stable, theta > 0.5 damps the stiff belt-extension modes.
 *
 * The road, the rim angle and the rim spin are held at their end-of-step values during a step
 * (the caller passes them); set-up allocates, stepping does not. */
#ifndef ADMRUN_RING_INTEGRATOR_H
#define ADMRUN_RING_INTEGRATOR_H

#include <sundials/sundials_types.h>

#include "tire/ring/ring_model.h"

typedef struct ring_integrator {
    const ring_model *m;
    int dofs;
    double theta, h;
    double *x, *v;           /* the belt state */
    double *f0, *f1, *x1, *v1, *r, *xt, *ft, *fb;
    sunrealtype *jdata;
    sunrealtype **jcols;
    sunindextype *piv;
    int have_matrix;
    int matrix_builds;       /* statistics */
    long newton_iterations;
    ring_tread *tread;       /* the blocks' friction states (owned; NULL: frictionless tread) */
    double *v_prev;          /* the velocities one step back (the predictor) */
    int have_prev;
    /* the iteration matrix in compressed columns (each node couples to the two nodes either
     * side: 15 entries a column) and its KLU factors (klu.h types, kept opaque here) */
    int *csc_p, *csc_i;
    double *csc_x;
    void *klu_common, *klu_symbolic, *klu_numeric;
} ring_integrator;

/* Allocates; the belt starts unloaded at rest on a rim at phi = 0.  0 or -1 (memory). */
int ring_integrator_init(ring_integrator *it, const ring_model *m, double h, double theta);
void ring_integrator_free(ring_integrator *it);

/* One step of size it->h; rim and road (road may be NULL) are the end-of-step values. Returns
 * 0, or -1 when Newton fails even with a fresh matrix (the state is then unchanged). */
int ring_integrator_step(ring_integrator *it, const ring_rim *rim, const ring_road_plane *road);

/* Gives the blocks tangential shear states and friction (ring_tread.h), all unsheared; from
 * then on every step advances them with the belt.  0 or -1 (memory). */
int ring_integrator_enable_tread(ring_integrator *it);

/* One step on a road query (ring_model.h; road may be NULL), with the blocks' friction when
 * enabled.  ring_integrator_step(it, rim, plane) is this step on ring_road_query_plane(plane).
 * Returns 0, or -1 when Newton fails even with a fresh matrix (the state is then unchanged). */
int ring_integrator_step_road(ring_integrator *it, const ring_rim *rim,
                              const ring_road_query *road);

/* The forces on the nodes (f, 3n) and the loads at the integrator's current state, with the
 * blocks' friction as the states carry it (what the tire passes to the rim now). */
void ring_integrator_forces(const ring_integrator *it, const ring_rim *rim,
                            const ring_road_query *road, double *f, ring_loads *loads);

#endif
