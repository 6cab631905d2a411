/* Constraint stage of the residual: every JOINT, JPRIM, MOTION, COUPLER and GCON row at the
 * current state. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "solver/constraint_coupler.h"
#include "solver/constraint_gcon.h"
#include "solver/residual.h"
#include "solver/residual_split.h"
#include "solver/usersub.h"

/* D, Ḋ, D̈ of a MOTION of any level at the stage time (solver/motion_profile.h). */
static int motion_values(dae_data *d, dae_con *k)
{
    double tf = d->t;
    int user = usersub_motion(d, k->index, &k->par.f, &k->par.f_dot, &k->par.f_ddot);   /* MOTSUB */
    if (user <= 0) return user < 0 ? 1 : 0;
    int st = motion_profile_eval(&k->prof, d->t, &k->par.f, &k->par.f_dot, &k->par.f_ddot, &tf);
    if (st != EXPR_OK) {
        snprintf(d->err, sizeof d->err, "MOTION/%ld: FUNCTION= failed at time %.9g: %s",
                 d->m->motions[k->index].id, tf, expr_status_text(st));
        return 1;
    }
    return 0;
}

static int eval_one(dae_data *d, dae_con *k)
{
    if (k->kind == DAE_CON_COUPLER) {
        dae_coupler_eval(d, k);
        return 0;
    }
    if (k->kind == DAE_CON_GCON) return dae_gcon_eval(d, k);
    if (k->fn && motion_values(d, k)) return 1;
    if (k->kind == DAE_CON_JOINT_IC) {
        k->par.f = k->ic_disp;
        k->par.f_dot = k->ic_has_vel ? k->ic_vel : 0.0;
        k->par.f_ddot = 0.0;
    }
    int row = k->row;
    constraint_eval(k->type, &k->par, &d->pose[k->bi], &d->twist[k->bi], &k->mi,
                    &d->pose[k->bj], &d->twist[k->bj], &k->mj,
                    d->phi + row, d->G + 12 * row, d->Phi_q + 14 * row, d->gamma + row, d->nu + row);
    return 0;
}

/* The rows of constraint c (and of its coordinate terms) to or from the base-point copy of
 * the Jacobian's split evaluation (solver/residual_split.h). */
static void base_copy(dae_data *d, int c, int restore)
{
    const dae_con *k = &d->con[c];
    for (int row = k->row; row < k->row + k->nrows; row++) {
        double *b = d->split->base_rows + 29 * row;
        double *G = d->G + 12 * row, *P = d->Phi_q + 14 * row;
        if (restore) {
            d->phi[row] = b[0]; d->nu[row] = b[1]; d->gamma[row] = b[2];
            memcpy(G, b + 3, 12 * sizeof(double));
            memcpy(P, b + 15, 14 * sizeof(double));
        } else {
            b[0] = d->phi[row]; b[1] = d->nu[row]; b[2] = d->gamma[row];
            memcpy(b + 3, G, 12 * sizeof(double));
            memcpy(b + 15, P, 14 * sizeof(double));
        }
    }
    for (int t = k->term0; t < k->term0 + k->nterms; t++) {
        double *b = d->split->base_terms + 26 * t;
        if (restore) {
            memcpy(d->term[t].G, b, 12 * sizeof(double));
            memcpy(d->term[t].Phi_q, b + 12, 14 * sizeof(double));
        } else {
            memcpy(b, d->term[t].G, 12 * sizeof(double));
            memcpy(b + 12, d->term[t].Phi_q, 14 * sizeof(double));
        }
    }
}

int dae_stage_constraints(dae_data *d, int with_ic)
{
    const dae_split_rec *sp = d->split;
    for (int c = 0; c < d->ncon; c++) {
        if (sp && sp->clean_con && sp->clean_con[c]) {   /* inputs as at the base point */
            base_copy(d, c, 1);
            continue;
        }
        if (eval_one(d, &d->con[c])) return 1;
        if (sp && sp->capture) base_copy(d, c, 0);
    }
    if (with_ic)
        for (int c = 0; c < d->niccon; c++)
            if (eval_one(d, &d->iccon[c])) return 1;
    return 0;
}
