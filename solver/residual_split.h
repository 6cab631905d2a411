/* Per-element shares of the body rows, recorded while the Newton matrix is differenced.
 *
 * A body's kinematic and dynamic rows (solver/residual.h) are sums: its own terms (ẋ − v,
 * m v̇ − m g, J ω̇ + ω × J ω, q̇ − ½ q ⊗ ω, the norm multiplier) plus one share per applied force
 * element acting on it (−ucf F, −ucf T of that element) plus one share per constraint row on it
 * (G_kᵀ λ_k, Φ_q,kᵀ μ_k).  The element-split colouring of solver/jacobian.h differences each
 * share separately, so it needs every share of one residual evaluation on its own: while
 * d->split is set, the force stage and the assembly write each share (as it is added to r) into
 * val as well.  Set-up decides which shares are recorded (offsets below, -1 = not recorded:
 * its value stays in the body's own remainder); the residual only stores, never allocates.
 * Outside the Jacobian d->split is NULL and the residual records nothing. */
#ifndef ADMRUN_RESIDUAL_SPLIT_H
#define ADMRUN_RESIDUAL_SPLIT_H

#include "solver/force.h"

typedef struct dae_split_rec {
    double *val;            /* the recorded shares of the current evaluation */
    const int *force_off;   /* per applied element g (solver/dae_force_measure.h numbering) and
                               side s (0 = I, 1 = J): force_off[2 g + s] = offset in val of its
                               share of the velocity rows of that side's body (3 force, then 3
                               torque for a PART: as they enter r, i.e. times −ucf), or -1 */
    const int *own_off;     /* per body: offset of its own terms (the position rows, then the
                               velocity rows, as body_rows writes them before any share), or -1 */
    const int *piece_off;   /* per two-body piece p (constraint rows 0 .. nrows − 1, then the
                               coordinate terms nrows + t) and side s: piece_off[2 p + s] =
                               offset of its share: G λ on the velocity rows (3 or 6), then
                               Φ_q μ on the position rows (3 or 7), or -1 */
    /* Re-use of the base point.  In one colour only a few columns move, so most constraints
     * and force elements see exactly the inputs they had at the base point: with capture set
     * (the base evaluation) the stages keep every constraint's rows and every element's force
     * pair; in a colour's evaluation a constraint with clean_con[c] (an element with
     * clean_force[g]) takes them back instead of evaluating again: the same numbers, bit for
     * bit, since its inputs are the same.  NULL masks: everything is evaluated. */
    int capture;
    const unsigned char *clean_con, *clean_force;
    double *base_rows;       /* per constraint row: Φ, ν, γ, G (12), Φ_q (14) */
    double *base_terms;      /* per coordinate term: G (12), Φ_q (14) */
    force_pair *base_force;  /* per applied element */
} dae_split_rec;

#endif
