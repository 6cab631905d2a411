/* The STI in the residual: wheel kinematics from the GFORCE markers, the road, the model, the
 * force at the wheel centre and the DIFF state derivatives (see tire/sti.h). */
#include "tire/sti.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "solver/rotation.h"
#include "solver/dae_states.h"
#include "solver/phase_timers.h"
#include "solver/state.h"

/* The contact of the method the tire's property file names (tire_model_ops.contact_spec), else
 * the road's. */
static int contact_by_method(const sti_tire *t, const tire_wheel_state *ws, tire_contact *c)
{
    switch (t->contact.method) {
    case TIRE_CONTACT_EQUIVALENT_PLANE:
        return tire_contact_equivalent_plane(&t->road, ws, t->r0, &t->contact, c);
    case TIRE_CONTACT_POINT_FOLLOWER:
    default:
        break;
    }
    /* the tire file asks for no method of its own: the road's (road.h; Adams: "based entirely on
       the road model"), the equivalent volume on a shell road */
    switch (t->road_contact) {
    case ROAD_CONTACT_EQUIVALENT_VOLUME: {
        road_tire_shape shape = tire_shape_view(&t->shape);
        return tire_contact_equivalent_volume(&t->road, ws, &shape, c);
    }
    default:
        return tire_contact_point_follower(&t->road, ws, t->r0, c);
    }
}

/* A model with states of its own (tire_model.h "Models with internal states"): evaluated
 * whether or not the road contact could be made (the belt is then free of the road). */
static void evaluate_internal(const dae_data *d, const double *y, const sti_tire *t,
                              const tire_wheel_state *ws, tire_commit commit, sti_eval *e)
{
    int have_contact = contact_by_method(t, ws, &e->c) == 0;
    tire_input *in = &e->in;
    if (have_contact) {
        double re = t->inst.ops->rolling_radius(t->inst.model, e->c.rho > 0 ? e->c.rho : 0.0, 0.0);
        in->vertical = TIRE_FZ_FROM_PENETRATION;
        tire_input_from_contact(&e->c, re, in);
    }
    in->time = d->t * d->tires->time;
    in->side = t->side;
    in->use_mode = TIRE_USE_MODE_FILE;
    tire_internal_input ii = { ws, have_contact ? &e->c : NULL, &t->road, in, in->time, commit };
    t->inst.ops->eval_internal(t->inst.model, &ii, &e->out);
    /* the ARRAY's DIFFs carry nothing for such a model: they decay */
    for (int j = 0; j < t->ndiff; j++)
        e->state_dot[j] = -y[d->off_diff + t->diff[j]] * d->tires->len / d->tires->time;
    e->ok = have_contact;
    if (have_contact) tire_force_at_centre(&e->c, e->centre, &e->out, e->force, e->torque);
}

static void evaluate_tire(const dae_data *d, const double *y, int ti, tire_commit commit, sti_eval *e);

void sti_evaluate(const dae_data *d, const double *y, int ti, sti_eval *e)
{
    evaluate_tire(d, y, ti, TIRE_TRIAL, e);
}

static void evaluate_tire(const dae_data *d, const double *y, int ti, tire_commit commit, sti_eval *e)
{
    const sti_set *s = d->tires;
    const sti_tire *t = &s->tire[ti];
    const double L = s->len, T = s->time;
    memset(e, 0, sizeof *e);

    measure_marker mi, mr;
    dae_marker_kinematics(d, t->wheel, &mi);
    dae_marker_kinematics(d, t->rm, &mr);
    /* the wheel relative to the road reference marker, in its axes, SI */
    double rel[3], vrel[3], wrel[3], spin_g[3], tmp[3];
    for (int a = 0; a < 3; a++) rel[a] = mi.r[a] - mr.r[a];
    vec3_cross(mr.w, rel, tmp);
    for (int a = 0; a < 3; a++) {
        vrel[a] = mi.v[a] - mr.v[a] - tmp[a];
        wrel[a] = mi.w[a] - mr.w[a];
        spin_g[a] = mi.A[3 * a + 1];          /* the wheel-centre marker's y axis: spin axis */
    }
    tire_wheel_state ws;
    mat3_tvec(mr.A, rel, ws.centre);
    mat3_tvec(mr.A, spin_g, ws.spin_axis);
    mat3_tvec(mr.A, vrel, ws.velocity);
    mat3_tvec(mr.A, wrel, ws.omega);
    for (int a = 0; a < 3; a++) {
        ws.centre[a] *= L;
        ws.velocity[a] *= L / T;
        ws.omega[a] /= T;
        e->centre[a] = ws.centre[a];
        e->velocity[a] = ws.velocity[a];
    }

    const tire_model_ops *ops = t->inst.ops;
    if (ops->eval_internal) {
        evaluate_internal(d, y, t, &ws, commit, e);
        return;
    }
    double state[STI_MAX_STATES] = { 0 };
    for (int j = 0; j < t->ndiff; j++) state[j] = y[d->off_diff + t->diff[j]] * L;
    if (contact_by_method(t, &ws, &e->c) != 0) {
        /* no usable contact (off the road data, spin axis along the normal): no force, the
           states decay */
        for (int j = 0; j < t->ndiff; j++) e->state_dot[j] = -state[j] / T;
        return;
    }
    e->ok = 1;
    double re = ops->rolling_radius(t->inst.model, e->c.rho > 0 ? e->c.rho : 0.0, 0.0);
    tire_input *in = &e->in;
    in->vertical = TIRE_FZ_FROM_PENETRATION;
    tire_input_from_contact(&e->c, re, in);
    in->time = d->t * T;
    in->side = t->side;
    in->use_mode = TIRE_USE_MODE_FILE;
    if (t->nscale > 0) {       /* online scaling: the VARIABLEs of this evaluation */
        for (int i = 0; i < t->nscale; i++)
            e->scale_value[i] = d->states ? d->states->value[t->scale_var[i]] : d->m->variables[t->scale_var[i]].ic;
        in->nscale = t->nscale;
        in->scale_index = t->scale_index;
        in->scale_value = e->scale_value;
    }
    double sd[STI_MAX_STATES] = { 0 };
    if (t->nstates > 0 && ops->eval_transient)
        ops->eval_transient(t->inst.model, in, state, &e->out, sd);
    else
        ops->eval_steady(t->inst.model, in, &e->out);
    for (int j = 0; j < t->ndiff; j++)
        e->state_dot[j] = j < t->nstates && ops->eval_transient ? sd[j] : -state[j] / T;
    tire_force_at_centre(&e->c, e->centre, &e->out, e->force, e->torque);
}

/* Tire ti evaluated once per residual (see sti_eval_cache in tire/sti.h). */
static const sti_eval *evaluate_once(const dae_data *d, const double *y, int ti)
{
    const sti_tire *t = &d->tires->tire[ti];
    sti_eval_cache *c = &d->tires->cache[ti];
    int hit = c->valid && c->stamp == d->kin_stamp && c->t == d->t;
    for (int j = 0; hit && j < t->ndiff; j++) hit = c->state[j] == y[d->off_diff + t->diff[j]];
    if (!hit) {
        double t0 = phase_clock();
        sti_evaluate(d, y, ti, &c->e);
        phase_add(PHASE_TIRE, t0);
        c->valid = 1;
        c->stamp = d->kin_stamp;
        c->t = d->t;
        for (int j = 0; j < t->ndiff; j++) c->state[j] = y[d->off_diff + t->diff[j]];
    }
    return &c->e;
}

int sti_has_internal_states(const sti_set *s)
{
    for (int ti = 0; s && ti < s->n; ti++)
        if (s->tire[ti].inst.ops->eval_internal) return 1;
    return 0;
}

/* Every tire with internal states evaluated at the accepted (t, y) with `commit`; the
 * residual's cached evaluations are dropped (they were trials from the old state). */
static void notify_internal(dae_data *d, double t, const double *y, const double *yp, tire_commit commit)
{
    sti_set *s = d->tires;
    if (!sti_has_internal_states(s)) return;
    dae_state_kinematics(d, t, y, yp);
    for (int ti = 0; ti < s->n; ti++) {
        if (!s->tire[ti].inst.ops->eval_internal) continue;
        double t0 = phase_clock();
        evaluate_tire(d, y, ti, commit, &s->cache[ti].e);
        phase_add(PHASE_TIRE, t0);
        s->cache[ti].valid = 0;
    }
}

void sti_step_accepted(dae_data *d, double t, const double *y, const double *yp)
{
    notify_internal(d, t, y, yp, TIRE_COMMIT);
}

void sti_initial_internal_states(dae_data *d, double t, const double *y, const double *yp)
{
    notify_internal(d, t, y, yp, TIRE_INITIAL);
}

void sti_log_notes(const sti_set *s, FILE *log)
{
    for (int ti = 0; s && log && ti < s->n; ti++)
        if (s->tire[ti].note[0])
            fprintf(log, "admrun: GFORCE/%ld, tire '%s':\n%s\n", s->tire[ti].gforce_id,
                    s->tire[ti].tire_path, s->tire[ti].note);
}

int sti_gforce_eval(const dae_data *d, const double *y, int k, force_pair *fp)
{
    const sti_set *s = d->tires;
    if (!s || s->tire_of_gforce[k] < 0) return 1;
    const sti_tire *t = &s->tire[s->tire_of_gforce[k]];
    const sti_eval *e = evaluate_once(d, y, s->tire_of_gforce[k]);
    measure_marker mi, mr;
    dae_marker_kinematics(d, t->wheel, &mi);
    dae_marker_kinematics(d, t->rm, &mr);
    double f[3], tq[3];
    for (int a = 0; a < 3; a++) {
        f[a] = e->force[a] / s->force;
        tq[a] = e->torque[a] / (s->force * s->len);
    }
    memset(fp, 0, sizeof *fp);
    mat3_vec(mr.A, f, fp->f_i);
    mat3_vec(mr.A, tq, fp->t_i);
    for (int a = 0; a < 3; a++) {
        fp->p_i[a] = fp->p_j[a] = mi.r[a];
        fp->f_j[a] = -fp->f_i[a];
        fp->t_j[a] = -fp->t_i[a];
    }
    fp->has_reaction = t->jfloat >= 0;
    return 0;
}

double sti_diff_rate(const dae_data *d, int k)
{
    const sti_set *s = d->tires;
    int ti = s->tire_of_diff[k];
    const sti_eval *e = evaluate_once(d, d->states->y, ti);
    /* m/s -> model length per model time */
    return e->state_dot[s->slot_of_diff[k]] * s->time / s->len;
}

static int push_body(const dae_data *d, int body, int row, int (*push)(void *, int, int), void *ctx)
{
    const dae_body_slot *sl = &d->slot[body];
    if (sl->pos < 0) return 0;
    for (int a = 0; a < 3 + sl->nq; a++)
        if (push(ctx, sl->pos + a, row)) return -1;
    for (int a = 0; a < (sl->nq ? 6 : 3); a++)
        if (push(ctx, sl->vel + a, row)) return -1;
    return 0;
}

/* The columns an online scaling VARIABLE v reaches (itself when it is a loop variable, and its
 * closure: bodies, DIFFs, loop variables; solver/dae_states.h) get `row`. */
static int push_variable(const dae_data *d, int v, int row, int (*push)(void *, int, int), void *ctx)
{
    const dae_states *st = d->states;
    if (!st) return 0;
    if (st->loop_of_var[v] >= 0 && push(ctx, d->off_var + st->loop_of_var[v], row)) return -1;
    int nb = d->m->nbodies, nd = st->ndiff;
    for (int i = 0; i < st->clo_len[v]; i++) {
        int tok = st->clo[st->clo_off[v] + i];
        int rc = tok < nb ? push_body(d, tok, row, push, ctx)
                 : tok < nb + nd ? push(ctx, d->off_diff + tok - nb, row)
                 : push(ctx, d->off_var + tok - nb - nd, row);
        if (rc) return -1;
    }
    return 0;
}

int sti_pattern(const dae_data *d, int (*push)(void *ctx, int col, int row), void *ctx)
{
    const sti_set *s = d->tires;
    if (!s) return 0;
    const adm_model *m = d->m;
    for (int ti = 0; ti < s->n; ti++) {
        const sti_tire *t = &s->tire[ti];
        int bodies[3] = { m->markers[t->wheel].body, t->rm >= 0 ? m->markers[t->rm].body : 0,
                          t->jfloat >= 0 ? m->markers[t->jfloat].body : 0 };
        for (int j = 0; j < t->ndiff; j++) {
            int row = d->off_diff + t->diff[j];
            for (int b = 0; b < 3; b++)
                if (push_body(d, bodies[b], row, push, ctx)) return -1;
            for (int i = 0; i < t->ndiff; i++)
                if (push(ctx, d->off_diff + t->diff[i], row)) return -1;
            for (int i = 0; i < t->nscale; i++)
                if (push_variable(d, t->scale_var[i], row, push, ctx)) return -1;
        }
        int fbodies[2] = { bodies[0], bodies[2] };
        for (int b = 0; b < 2; b++) {
            const dae_body_slot *sl = &d->slot[fbodies[b]];
            if (sl->vel < 0) continue;
            for (int a = 0; a < (sl->nq ? 6 : 3); a++)
                for (int i = 0; i < t->ndiff; i++)
                    if (push(ctx, d->off_diff + t->diff[i], sl->vel + a)) return -1;
            for (int a = 0; a < (sl->nq ? 6 : 3); a++)
                for (int i = 0; i < t->nscale; i++)
                    if (push_variable(d, t->scale_var[i], sl->vel + a, push, ctx)) return -1;
        }
    }
    return 0;
}
