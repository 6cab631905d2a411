/* Request values at an output time (see solver/request_eval.h). */
#include "solver/request_eval.h"
#include "tire/sti.h"

#include <stdlib.h>
#include <string.h>

#include "solver/dae_expr.h"
#include "solver/dae_force_measure.h"
#include "solver/dae_states.h"
#include "solver/rotation.h"
#include "solver/usersub.h"

const int REQUEST_REQ_COLUMNS[6] = { 1, 2, 3, 5, 6, 7 };

int request_req_type_code(model_request_type type)
{
    switch (type) {
    case MODEL_REQ_DISPLACEMENT: return 1;
    case MODEL_REQ_VELOCITY: return 2;
    case MODEL_REQ_ACCELERATION: return 3;
    case MODEL_REQ_FORCE: return 4;
    default: return 5;
    }
}

const char *request_type_name(model_request_type type)
{
    switch (type) {
    case MODEL_REQ_DISPLACEMENT: return "DISPLACEMENT";
    case MODEL_REQ_VELOCITY: return "VELOCITY";
    case MODEL_REQ_ACCELERATION: return "ACCELERATION";
    case MODEL_REQ_FORCE: return "FORCE";
    case MODEL_REQ_EXPRESSIONS: return "EXPRESSIONS";
    case MODEL_REQ_USER: return "USER";
    default: return "VARIABLES";
    }
}

int request_eval_init(request_eval *e, const adm_model *m, FILE *log)
{
    memset(e, 0, sizeof *e);
    e->m = m;
    e->log = log;
    e->nreq = m->nrequests;
    e->order = malloc(sizeof(int) * (size_t)(e->nreq + 1));
    e->track_off = malloc(sizeof(int) * (size_t)(8 * e->nreq + 1));
    if (!e->order || !e->track_off) { request_eval_free(e); return -1; }
    for (int k = 0; k < e->nreq; k++) e->order[k] = k;
    for (int a = 1; a < e->nreq; a++)      /* insertion sort by id (few requests) */
        for (int b = a; b > 0 && m->requests[e->order[b]].id < m->requests[e->order[b - 1]].id; b--) {
            int t = e->order[b]; e->order[b] = e->order[b - 1]; e->order[b - 1] = t;
        }
    int ntr = 0;
    for (int k = 0; k < e->nreq; k++)
        for (int f = 0; f < 8; f++) {
            e->track_off[8 * k + f] = ntr;
            const expr_program *p = m->requests[k].f[f];
            if (p) ntr += expr_program_call_count(p);
        }
    e->tracks = calloc((size_t)ntr + 1, sizeof *e->tracks);
    if (!e->tracks) { request_eval_free(e); return -1; }
    return 0;
}

void request_eval_free(request_eval *e)
{
    free(e->order);
    free(e->track_off);
    free(e->tracks);
    e->order = NULL;
    e->track_off = NULL;
    e->tracks = NULL;
}

const model_request *request_eval_request(const request_eval *e, int k)
{
    return &e->m->requests[e->order[k]];
}

/* The 8 Adams columns of one request at the current stage. */
static void request_values(request_eval *e, const dae_data *d, const double *y, const model_request *q,
                           double v[8])
{
    memset(v, 0, 8 * sizeof(double));
    measure_marker mi, mj, mr;
    if (q->i >= 0) dae_marker_kinematics(d, q->i, &mi); else measure_marker_ground(&mi);
    const measure_marker *pj = NULL, *pr = NULL;
    if (q->j >= 0) { dae_marker_kinematics(d, q->j, &mj); pj = &mj; }
    if (q->rm >= 0) { dae_marker_kinematics(d, q->rm, &mr); pr = &mr; }
    switch (q->type) {
    case MODEL_REQ_DISPLACEMENT: measure_request_displacement(&mi, pj, pr, 0, v); break;
    case MODEL_REQ_VELOCITY: measure_request_velocity(&mi, pj, pr, v); break;
    case MODEL_REQ_ACCELERATION: measure_request_acceleration(&mi, pj, pr, v); break;
    case MODEL_REQ_FORCE: {
        if (q->appfor > 0) {
            /* MREQUEST APPFORS: the force the element applies on I, torque about I, in RM */
            double ft[6];
            if (dae_applied_reaction(d, y, q->appfor - 1, 0, ft)) {
                memset(ft, 0, sizeof ft);
                if (!e->failed && e->log)
                    fprintf(e->log, "admrun: warning: REQUEST/%ld: the applied force could not be evaluated at "
                            "time %g; written as 0\n", q->id, d->t);
                e->failed = 1;
            }
            if (pr) {
                mat3_tvec(pr->A, ft, v + 1);
                mat3_tvec(pr->A, ft + 3, v + 5);
            } else {
                memcpy(v + 1, ft, 3 * sizeof(double));
                memcpy(v + 5, ft + 3, 3 * sizeof(double));
            }
            v[0] = vec3_norm(v + 1);
            v[4] = vec3_norm(v + 5);
            break;
        }
        /* the joints, JPRIMs and MOTIONs between I and J: their reaction on I, at I, in RM */
        const model_joint *lists[2] = { d->m->joints, d->m->jprims };
        int counts[2] = { d->m->njoints, d->m->njprims };
        for (int kind = 0; kind < 2; kind++)
            for (int k = 0; k < counts[kind]; k++) {
                const model_joint *jt = &lists[kind][k];
                int jflag;
                if (jt->i == q->i && (q->j < 0 || jt->j == q->j)) jflag = 0;
                else if (jt->j == q->i && (q->j < 0 || jt->i == q->j)) jflag = 1;
                else continue;
                double ft[6];
                if (kind == 0) dae_joint_reaction(d, y, k, jflag, q->rm, ft);
                else dae_jprim_reaction(d, y, k, jflag, q->rm, ft);
                for (int a = 0; a < 3; a++) { v[1 + a] += ft[a]; v[5 + a] += ft[3 + a]; }
            }
        /* and the MOTIONs between I and J: a joint's motion drives it through its own
           multiplier, so the torque (or force) that turns a crank is the motion's reaction, not
           the joint's (a deactivated motion's rows are held: 0) */
        for (int k = 0; k < d->m->nmotions; k++) {
            const model_motion *mo = &d->m->motions[k];
            int jflag;
            if (mo->i == q->i && (q->j < 0 || mo->j == q->j)) jflag = 0;
            else if (mo->j == q->i && (q->j < 0 || mo->i == q->j)) jflag = 1;
            else continue;
            double ft[6];
            dae_con_reaction(d, y, d->motion_con[k], jflag, q->rm, ft);
            for (int a = 0; a < 3; a++) { v[1 + a] += ft[a]; v[5 + a] += ft[3 + a]; }
        }
        /* and the applied elements between I and J (springs, bushings, fields, beams, SFORCEs,
           VFORCEs…): Adams' FORCE request is the net action-reaction force on I of everything
           acting between the two markers (without J, the action-only forces on I), as
           FX…TM(I, J) */
        double fa[6] = { 0, 0, 0, 0, 0, 0 };
        if (q->i >= 0 && dae_applied_between(d, y, q->i, q->j, 0, fa)) {
            memset(fa, 0, sizeof fa);
            if (!e->failed && e->log)
                fprintf(e->log, "admrun: warning: REQUEST/%ld: a force between its markers could not be "
                        "evaluated at time %g; its applied forces written as 0\n", q->id, d->t);
            e->failed = 1;
        }
        if (pr) {
            double w[6];
            mat3_tvec(pr->A, fa, w);
            mat3_tvec(pr->A, fa + 3, w + 3);
            memcpy(fa, w, sizeof w);
        }
        for (int a = 0; a < 3; a++) { v[1 + a] += fa[a]; v[5 + a] += fa[3 + a]; }
        v[0] = vec3_norm(v + 1);
        v[4] = vec3_norm(v + 5);
        break;
    }
    case MODEL_REQ_EXPRESSIONS:
        for (int k = 0; k < 8; k++) {
            if (!q->f[k]) continue;
            int k8 = (int)(q - e->m->requests) * 8 + k;
            int st = dae_eval_expression_tracked(d, y, q->f[k], e->tracks + e->track_off[k8], &v[k]);
            if (st != EXPR_OK) {
                v[k] = 0.0;
                if (!e->failed && e->log)
                    fprintf(e->log, "admrun: warning: REQUEST/%ld F%d could not be evaluated at time %g "
                            "(%s); written as 0\n", q->id, k + 1, d->t, expr_status_text(st));
                e->failed = 1;
            }
        }
        break;
    case MODEL_REQ_VARIABLES:
        /* The values of the listed VARIABLEs (evaluated by the residual at this output time),
           in order, in the components that are written: F2, F3, F4, F6, F7, F8.  (Adams does not
           say which component a VARIABLES entry fills; these are the ones every output shows.) */
        for (int k = 0; k < q->nvariables && k < 6; k++) {
            if (d->states && dae_states_variable_evaluated(d->m, q->variables[k])) {
                v[REQUEST_REQ_COLUMNS[k]] = d->states->value[q->variables[k]];
            } else if (!e->failed && e->log) {
                fprintf(e->log, "admrun: warning: REQUEST/%ld: VARIABLES entry %d is a user-written "
                        "(USER) VARIABLE, not evaluated yet; written as 0\n", q->id, k + 1);
                e->failed = 1;
            }
        }
        if (q->nvariables > 6 && !e->failed && e->log) {
            fprintf(e->log, "admrun: warning: REQUEST/%ld: only the first 6 VARIABLES are written\n", q->id);
            e->failed = 1;
        }
        break;
    case MODEL_REQ_USER: {
        /* USER(902, …): the tire's request channels (tire/sti.h) */
        if (d->tires && sti_request_values(d, y, q, v) == 0) break;
        /* REQSUB (solver/usersub.h); 1 = no routine bound (a USER request without arguments) */
        int st = usersub_request(d, (int)(q - e->m->requests), v);
        if (st != 0 && !e->failed && e->log) {
            if (st == 1) fprintf(e->log, "admrun: warning: REQUEST/%ld: no user routine; written as 0\n", q->id);
            else fprintf(e->log, "admrun: %s: %s; written as 0\n", st == -1 ? "error" : "warning", d->err);
        }
        if (st != 0) e->failed = 1;
        break;
    }
    default:
        if (!e->failed && e->log)
            fprintf(e->log, "admrun: warning: REQUEST/%ld: this request type is not "
                    "evaluated yet; written as 0\n", q->id);
        e->failed = 1;
        break;
    }
    for (int c = 0; c < 8; c++)
        if (v[c] == 0.0) v[c] = 0.0;     /* no "-0" in any file */
}

void request_eval_step(request_eval *e, const dae_data *d, const double *y, double *out)
{
    for (int k = 0; k < e->nreq; k++) request_values(e, d, y, request_eval_request(e, k), out + 8 * k);
}
