/* Force stage of the residual: every applied force element through solver/force.h, with its
 * expressions (SFORCE FUNCTION=, VFORCE/VTORQUE/GFORCE components) evaluated on the current
 * kinematics and, for reactions they read, the λ of the y being evaluated
 * (solver/dae_force_measure.h dae_applied_force).  Gravity is in the assembly (m g on every body, solver/residual.c).
 * Each side of a force_pair goes to its marker's body: the force to the body force (ground
 * axes), its moment about the body origin, rotated into body axes, to the body torque. */
#include <stdio.h>
#include <string.h>

#include "solver/force.h"
#include "solver/dae_force_measure.h"
#include "solver/residual.h"
#include "solver/residual_split.h"
#include "solver/rotation.h"
#include "solver/usersub.h"
#include "tire/sti.h"

int dae_forces_supported(const adm_model *m, char *err, size_t errlen)
{
    for (int k = 0; k < m->nsforces; k++)
        if (!m->sforces[k].fn) {
            snprintf(err, errlen, "SFORCE/%ld: no FUNCTION= to evaluate", m->sforces[k].id);
            return 0;
        }
    const model_vecforce *sets[3] = { m->vforces, m->vtorques, m->gforces };
    int counts[3] = { m->nvforces, m->nvtorques, m->ngforces };
    static const char *names[3] = { "VFORCE", "VTORQUE", "GFORCE" };
    for (int s = 0; s < 3; s++)
        for (int k = 0; k < counts[s]; k++)
            if (sets[s][k].xyz) {     /* USER(...) goes to the user routine (solver/usersub.h)
                                         or, for a tire GFORCE, to tire/sti.h */
                snprintf(err, errlen, "%s/%ld: the vector (FXYZ/TXYZ) form is not supported yet",
                         names[s], sets[s][k].id);
                return 0;
            }
    for (int k = 0; k < m->nfields; k++)
        if (m->fields[k].user) {
            snprintf(err, errlen, "FIELD/%ld: user-written (USER) fields are not supported", m->fields[k].id);
            return 0;
        }
    return 1;
}

/* rec: the 2 g + side slot of d->split->force_off (solver/residual_split.h) */
static void apply_side(dae_data *d, int marker, const double f[3], const double t[3], const double p[3],
                       int rec)
{
    int b = d->m->markers[marker].body;
    if (d->slot[b].pos < 0) return;            /* on ground: no equation */
    double *F = d->force + 6 * b, tg[3], tb[3];
    force_torque_about(d->pose[b].x, p, f, t, tg);
    mat3_tvec(d->A + 9 * b, tg, tb);
    for (int a = 0; a < 3; a++) {
        F[a] += f[a];
        F[3 + a] += tb[a];
    }
    if (d->split && d->split->force_off[rec] >= 0) {   /* the share as it enters the rows */
        double *v = d->split->val + d->split->force_off[rec], ucf = d->m->ucf;
        for (int a = 0; a < 3; a++) v[a] = -ucf * f[a];
        if (d->slot[b].nq)
            for (int a = 0; a < 3; a++) v[3 + a] = -ucf * tb[a];
    }
}

static void apply_pair(dae_data *d, int g, int mi, int mj, const force_pair *fp)
{
    apply_side(d, mi, fp->f_i, fp->t_i, fp->p_i, 2 * g);
    if (fp->has_reaction && mj >= 0) apply_side(d, mj, fp->f_j, fp->t_j, fp->p_j, 2 * g + 1);
}

int dae_stage_forces(dae_data *d)
{
    const adm_model *m = d->m;
    if (usersub_stopped(d)) return -1;         /* a REQSUB called ERRMES STOP at the last output */
    memset(d->force, 0, sizeof(double) * 6 * (size_t)m->nbodies);
    int na = dae_applied_count(m);
    for (int g = 0; g < na; g++) {
        force_pair fp;
        int mi, mj;
        if (dae_applied_inactive(m, g)) continue;      /* DEACTIVATE/ command */
        const dae_split_rec *sp = d->split;
        if (sp && sp->clean_force && sp->clean_force[g]) {
            fp = sp->base_force[g];                    /* inputs as at the base point */
        } else {
            int st = dae_applied_force(d, d->y_stage, g, 0, &fp);
            if (st) return st;                         /* -1: a user routine stopped the run */
            if (sp && sp->capture) sp->base_force[g] = fp;
        }
        dae_applied_markers(m, g, &mi, &mj);
        apply_pair(d, g, mi, mj, &fp);
    }
    return 0;
}
