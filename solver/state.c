/* State layout and the mutable solver data (see solver/state.h). */
#include "solver/state.h"
#include "tire/sti.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "solver/constraint_coupler.h"
#include "solver/constraint_gcon.h"
#include "solver/dae_states.h"
#include "solver/dae_force_measure.h"
#include "solver/rotation.h"
#include "solver/sparse_cache.h"
#include "solver/usersub.h"

static constraint_type joint_constraint_type(model_joint_type t)
{
    switch (t) {
    case MODEL_JOINT_CONVEL: return CONSTRAINT_CONVEL;
    case MODEL_JOINT_CYLINDRICAL: return CONSTRAINT_CYLINDRICAL;
    case MODEL_JOINT_FIXED: return CONSTRAINT_FIXED;
    case MODEL_JOINT_HOOKE: return CONSTRAINT_HOOKE;
    case MODEL_JOINT_PLANAR: return CONSTRAINT_PLANAR;
    case MODEL_JOINT_RACKPIN: return CONSTRAINT_RACKPIN;
    case MODEL_JOINT_REVOLUTE: return CONSTRAINT_REVOLUTE;
    case MODEL_JOINT_SCREW: return CONSTRAINT_SCREW;
    case MODEL_JOINT_SPHERICAL: return CONSTRAINT_SPHERICAL;
    case MODEL_JOINT_TRANSLATIONAL: return CONSTRAINT_TRANSLATIONAL;
    case MODEL_JOINT_UNIVERSAL: return CONSTRAINT_UNIVERSAL;
    case MODEL_JPRIM_ATPOINT: return CONSTRAINT_ATPOINT;
    case MODEL_JPRIM_INLINE: return CONSTRAINT_INLINE;
    case MODEL_JPRIM_INPLANE: return CONSTRAINT_INPLANE;
    case MODEL_JPRIM_ORIENTATION: return CONSTRAINT_ORIENTATION;
    case MODEL_JPRIM_PARALLEL_AXES: return CONSTRAINT_PARALLEL_AXES;
    case MODEL_JPRIM_PERPENDICULAR: return CONSTRAINT_PERPENDICULAR;
    default: return CONSTRAINT_TYPE_COUNT;
    }
}

static constraint_type motion_constraint_type(const model_motion *mo)
{
    if (mo->joint >= 0)
        return mo->axis == MODEL_AXIS_Z ? CONSTRAINT_MOTION_TRANSLATION : CONSTRAINT_MOTION_ROTATION;
    switch (mo->axis) {
    case MODEL_AXIS_X: return CONSTRAINT_MOTION_X;
    case MODEL_AXIS_Y: return CONSTRAINT_MOTION_Y;
    case MODEL_AXIS_Z: return CONSTRAINT_MOTION_Z;
    case MODEL_AXIS_B1: return CONSTRAINT_MOTION_B1;
    case MODEL_AXIS_B2: return CONSTRAINT_MOTION_B2;
    default: return CONSTRAINT_MOTION_B3;
    }
}

static void set_markers(const adm_model *m, dae_con *c, int i, int j)
{
    const model_marker *mi = &m->markers[i], *mj = &m->markers[j];
    c->bi = mi->body;
    c->bj = mj->body;
    memcpy(c->mi.s, mi->s, sizeof c->mi.s);
    memcpy(c->mi.C, mi->C, sizeof c->mi.C);
    memcpy(c->mj.s, mj->s, sizeof c->mj.s);
    memcpy(c->mj.C, mj->C, sizeof c->mj.C);
}

static int marker_fixed(const adm_model *m, int k)
{
    return k >= 0 && k < m->nmarkers && !m->markers[k].floating;
}

dae_data *dae_data_create(const adm_model *m, char *err, size_t errlen)
{
    err[0] = '\0';
    dae_states *states = dae_states_create(m, err, errlen);
    if (!states) return NULL;

    dae_data *d = calloc(1, sizeof *d);
    if (!d) { dae_states_free(states); snprintf(err, errlen, "out of memory"); return NULL; }
    d->states = states;
    d->tires = sti_create(m, err, errlen);
    if (!d->tires) { dae_data_free(d); return NULL; }
    d->m = m;
    d->mult_scale = 1.0;
    int nb = m->nbodies;
    d->slot = calloc((size_t)nb, sizeof *d->slot);
    d->joint_con = malloc(sizeof(int) * (size_t)(m->njoints > 0 ? m->njoints : 1));
    d->jprim_con = malloc(sizeof(int) * (size_t)(m->njprims > 0 ? m->njprims : 1));
    d->motion_con = malloc(sizeof(int) * (size_t)(m->nmotions > 0 ? m->nmotions : 1));
    int maxcon = m->njoints + m->njprims + m->nmotions + m->ncouplers + m->ngcons;
    d->con = calloc((size_t)(maxcon > 0 ? maxcon : 1), sizeof *d->con);
    d->iccon = calloc((size_t)(2 * m->njoints + 1), sizeof *d->iccon);
    if (!d->slot || !d->joint_con || !d->jprim_con || !d->motion_con || !d->con || !d->iccon) goto oom;

    /* positions, then velocities */
    int off = 0;
    for (int b = 0; b < nb; b++) {
        const model_body *body = &m->bodies[b];
        d->slot[b].pos = d->slot[b].vel = d->slot[b].norm = -1;
        if (body->kind == MODEL_BODY_GROUND) continue;
        d->slot[b].nq = body->kind == MODEL_BODY_PART ? 4 : 0;
        d->slot[b].pos = off;
        off += 3 + d->slot[b].nq;
    }
    d->npos = off;
    d->off_vel = off;
    for (int b = 0; b < nb; b++) {
        if (d->slot[b].pos < 0) continue;
        d->slot[b].vel = off;
        off += d->slot[b].nq ? 6 : 3;
    }
    d->nvel = off - d->off_vel;
    d->off_diff = off;
    d->ndiff = states->ndiff;
    off += d->ndiff;

    /* constraints */
    int row = 0;
    for (int k = 0; k < m->njoints; k++) {
        const model_joint *jt = &m->joints[k];
        dae_con *c = &d->con[d->ncon];
        c->type = joint_constraint_type(jt->type);
        if (c->type == CONSTRAINT_TYPE_COUNT || !marker_fixed(m, jt->i) || !marker_fixed(m, jt->j)) {
            snprintf(err, errlen, "JOINT/%ld: not supported by the dynamics (type or floating marker)", jt->id);
            dae_data_free(d);
            return NULL;
        }
        c->kind = DAE_CON_JOINT;
        c->index = k;
        set_markers(m, c, jt->i, jt->j);
        c->par.pd = jt->pd;
        c->par.pitch = jt->pitch;
        c->row = row;
        c->nrows = constraint_rows(c->type);
        row += c->nrows;
        d->joint_con[k] = d->ncon++;
    }
    for (int k = 0; k < m->njprims; k++) {
        const model_joint *jt = &m->jprims[k];
        dae_con *c = &d->con[d->ncon];
        c->type = joint_constraint_type(jt->type);
        if (c->type == CONSTRAINT_TYPE_COUNT || !marker_fixed(m, jt->i) || !marker_fixed(m, jt->j)) {
            snprintf(err, errlen, "JPRIM/%ld: not supported by the dynamics", jt->id);
            dae_data_free(d);
            return NULL;
        }
        c->kind = DAE_CON_JPRIM;
        c->index = k;
        set_markers(m, c, jt->i, jt->j);
        c->row = row;
        c->nrows = constraint_rows(c->type);
        row += c->nrows;
        d->jprim_con[k] = d->ncon++;
    }
    for (int k = 0; k < m->nmotions; k++) {
        const model_motion *mo = &m->motions[k];
        dae_con *c = &d->con[d->ncon];
        int user = mo->fn && (expr_program_flags(mo->fn) & EXPR_IS_USER);
        if (!mo->fn || (user && mo->level != MODEL_MOTION_DISPLACEMENT)) {   /* MOTSUB: solver/usersub.h */
            snprintf(err, errlen, "MOTION/%ld: user-written (USER) %s motions are not supported; "
                     "write FUNCTION= as an expression of time", mo->id,
                     mo->level == MODEL_MOTION_DISPLACEMENT ? "DISPLACEMENT"
                     : mo->level == MODEL_MOTION_VELOCITY   ? "VELOCITY" : "ACCELERATION");
            dae_data_free(d);
            return NULL;
        }
        if ((!user && (expr_program_flags(mo->fn) & EXPR_USES_STATES))
            || !marker_fixed(m, mo->i) || !marker_fixed(m, mo->j)) {
            snprintf(err, errlen, "MOTION/%ld: only FUNCTION= expressions of time are supported", mo->id);
            dae_data_free(d);
            return NULL;
        }
        c->type = motion_constraint_type(mo);
        c->kind = DAE_CON_MOTION;
        c->index = k;
        c->fn = mo->fn;
        motion_profile_init(&c->prof, mo);
        set_markers(m, c, mo->i, mo->j);
        c->row = row;
        c->nrows = 1;
        row += 1;
        d->motion_con[k] = d->ncon++;
    }
    if (dae_couplers_layout(d, &row, err, errlen) || dae_gcons_layout(d, &row, err, errlen)) {
        dae_data_free(d);
        return NULL;
    }
    d->nrows = row;

    /* joint initial conditions: extra rows for the IC analysis only */
    int icrow = row;
    for (int k = 0; k < m->njoints; k++) {
        const model_joint *jt = &m->joints[k];
        const model_joint_ic *ics[2] = { &jt->ictran, &jt->icrot };
        for (int a = 0; a < 2; a++) {
            if (!ics[a]->given) continue;
            dae_con *c = &d->iccon[d->niccon++];
            c->type = a == 0 ? CONSTRAINT_MOTION_TRANSLATION : CONSTRAINT_MOTION_ROTATION;
            c->kind = DAE_CON_JOINT_IC;
            c->index = k;
            set_markers(m, c, jt->i, jt->j);
            c->ic_disp = ics[a]->disp;
            c->ic_vel = ics[a]->vel;
            c->ic_has_vel = ics[a]->given == 2;
            c->row = icrow;
            c->nrows = 1;
            icrow += 1;
        }
    }
    d->nicrows = icrow - row;

    d->off_lam = off;
    off += d->nrows;
    d->off_mu = off;
    off += d->nrows;
    for (int b = 0; b < nb; b++)
        if (d->slot[b].nq) {
            d->slot[b].norm = off++;
            d->nnorm++;
        }
    d->off_var = off;
    d->nloopvar = states->nloop;
    off += d->nloopvar;
    d->n = off;

    int nr = icrow > 0 ? icrow : 1;
    d->pose = calloc((size_t)nb, sizeof *d->pose);
    d->twist = calloc((size_t)nb, sizeof *d->twist);
    d->A = calloc((size_t)nb * 9, sizeof(double));
    d->acc = calloc((size_t)nb * 6, sizeof(double));
    d->force = calloc((size_t)nb * 6, sizeof(double));
    d->phi = calloc((size_t)nr, sizeof(double));
    d->G = calloc((size_t)nr * 12, sizeof(double));
    d->Phi_q = calloc((size_t)nr * 14, sizeof(double));
    d->nu = calloc((size_t)nr, sizeof(double));
    d->gamma = calloc((size_t)nr, sizeof(double));
    d->sd_angle = calloc((size_t)m->nspringdampers + 1, sizeof *d->sd_angle);
    d->row_active = malloc((size_t)nr);
    if (d->row_active) memset(d->row_active, 1, (size_t)nr);
    if (!d->sd_angle || !d->row_active || !d->pose || !d->twist || !d->A || !d->acc || !d->force || !d->phi || !d->G || !d->Phi_q
        || !d->nu || !d->gamma)
        goto oom;
    for (int b = 0; b < nb; b++) {
        memcpy(d->pose[b].q, m->bodies[b].q0, sizeof d->pose[b].q);
        memcpy(d->pose[b].x, m->bodies[b].x0, sizeof d->pose[b].x);
        quat_to_mat(d->pose[b].q, d->A + 9 * b);
    }
    if (dae_force_tables_create(d, err, errlen)) {
        dae_data_free(d);
        return NULL;
    }
    /* last: the user routines' dependency pass reads the design pose set just above */
    if (usersub_setup(d, &d->user, err, errlen)) {
        dae_data_free(d);
        return NULL;
    }
    return d;
oom:
    snprintf(err, errlen, "out of memory");
    dae_data_free(d);
    return NULL;
}

void dae_data_free(dae_data *d)
{
    if (!d) return;
    dae_force_tables_free(d);
    dae_sparse_cache_free(d->acc_cache);
    usersub_free(d->user);
    free(d->slot); free(d->joint_con); free(d->jprim_con); free(d->motion_con); free(d->con); free(d->iccon); free(d->term);
    free(d->pose); free(d->twist); free(d->A); free(d->acc); free(d->force);
    free(d->phi); free(d->G); free(d->Phi_q); free(d->nu); free(d->gamma); free(d->sd_angle); free(d->row_active);
    dae_states_free(d->states);
    sti_free(d->tires);
    free(d);
}

void dae_state_design(const dae_data *d, double *y)
{
    const adm_model *m = d->m;
    memset(y, 0, sizeof(double) * (size_t)d->n);
    for (int b = 0; b < m->nbodies; b++) {
        const dae_body_slot *s = &d->slot[b];
        const model_body *body = &m->bodies[b];
        if (s->pos < 0) continue;
        for (int k = 0; k < 3; k++) {
            y[s->pos + k] = body->x0[k];
            y[s->vel + k] = body->v0[k];
        }
        if (s->nq)
            for (int k = 0; k < 4; k++) y[s->pos + 3 + k] = body->q0[k];
        if (s->nq)
            for (int k = 0; k < 3; k++) y[s->vel + 3 + k] = body->w0[k];
    }
    dae_states_design(d, y);
}

void dae_state_kinematics(dae_data *d, double t, const double *y, const double *yp)
{
    const adm_model *m = d->m;
    d->t = t;
    d->y_stage = y;
    d->kin_stamp++;
    for (int b = 0; b < m->nbodies; b++) {
        const dae_body_slot *s = &d->slot[b];
        body_pose *p = &d->pose[b];
        body_twist *tw = &d->twist[b];
        double *acc = d->acc + 6 * b;
        if (s->pos < 0) {                      /* ground: at rest, design pose */
            memset(tw, 0, sizeof *tw);
            memset(acc, 0, 6 * sizeof(double));
            continue;
        }
        for (int k = 0; k < 3; k++) {
            p->x[k] = y[s->pos + k];
            tw->v[k] = y[s->vel + k];
            acc[k] = yp ? yp[s->vel + k] : 0.0;
        }
        if (s->nq) {
            for (int k = 0; k < 4; k++) p->q[k] = y[s->pos + 3 + k];
            /* Every force and constraint sees the rotation of q/|q|, never the length of q: the
               integrator's predictor extrapolates the quaternion of a fast-spinning body along
               its tangent, off the unit sphere by (ωh)²/8 (0.1 % for a wheel at 73 rad/s and
               h = 1 ms), and the quadratic A(q) would scale the body-axis components of the
               wheel's large tire and bearing moments by that much.  The Newton correction of
               |q| then left a second-order defect in those rows that stalled the iteration even
               with a fresh matrix (bench/README.md).  |q| itself is held by its norm row. */
            quat_normalize(p->q);
            for (int k = 0; k < 3; k++) {
                tw->w[k] = y[s->vel + 3 + k];
                acc[3 + k] = yp ? yp[s->vel + 3 + k] : 0.0;
            }
            quat_to_mat(p->q, d->A + 9 * b);
        } else {
            for (int k = 0; k < 3; k++) { tw->w[k] = 0.0; acc[3 + k] = 0.0; }
        }
    }
}

void dae_marker_kinematics(const dae_data *d, int marker, measure_marker *out)
{
    if (marker < 0) {
        measure_marker_ground(out);
        return;
    }
    const model_marker *mk = &d->m->markers[marker];
    int b = mk->body;
    const double *A = d->A + 9 * b;
    const double *acc = d->acc + 6 * b;
    double wg[3], wdg[3];
    mat3_vec(A, d->twist[b].w, wg);
    mat3_vec(A, acc + 3, wdg);   /* d/dt (A ω) = A ω̇ because A ω̃ ω = 0 */
    measure_marker_on_body(d->pose[b].x, A, d->twist[b].v, wg, acc, wdg, mk->s, mk->C, out);
}

void dae_state_commit_angles(dae_data *d)
{
    for (int k = 0; k < d->m->nspringdampers; k++) {
        const model_springdamper *e = &d->m->springdampers[k];
        if (!e->rotational) continue;
        measure_marker mi, mj;
        double ax[3];
        dae_marker_kinematics(d, e->i, &mi);
        dae_marker_kinematics(d, e->j, &mj);
        measure_rot_axes(&mi, &mj, ax);
        measure_angle_commit(&d->sd_angle[k], measure_angle_continue(&d->sd_angle[k], ax[2]));
    }
    dae_terms_commit_angles(d);
    for (int c = 0; c < d->ncon; c++)         /* VELOCITY/ACCELERATION quadrature anchors */
        if (d->con[c].kind == DAE_CON_MOTION) motion_profile_commit(&d->con[c].prof, d->t);
    for (int c = 0; c < d->ncon; c++) {
        dae_con *k = &d->con[c];
        joint_coord_kind kind;
        switch (k->type) {
        case CONSTRAINT_SCREW:
        case CONSTRAINT_MOTION_ROTATION: kind = JOINT_COORD_ROTATION; break;
        case CONSTRAINT_RACKPIN: kind = JOINT_COORD_RACKPIN_ANGLE; break;
        case CONSTRAINT_MOTION_B1: kind = JOINT_COORD_B1; break;
        case CONSTRAINT_MOTION_B3: kind = JOINT_COORD_B3; break;
        default: continue;
        }
        joint_coord jc;
        joint_coord_eval(kind, k->par.theta_ref, &d->pose[k->bi], &d->twist[k->bi], &k->mi,
                         &d->pose[k->bj], &d->twist[k->bj], &k->mj, &jc);
        k->par.theta_ref = jc.value;
    }
}
