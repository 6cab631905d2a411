/* Simulation session on SUNDIALS IDA + KLU (see solver/sim_session.h and solver/simulate.h
 * for the tolerances and the integrator settings). */
#include "solver/sim_session.h"

#include <ida/ida.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "solver/dae_states.h"
#include "solver/ic.h"
#include "solver/jacobian.h"
#include "solver/kinematic.h"
#include "solver/residual.h"
#include "solver/simulate_failure.h"
#include "solver/sensor.h"
#include "solver/simulate_klu.h"
#include "solver/static.h"
#include "solver/sundials_compat.h"
#include "tire/sti.h"

typedef struct sim_ctx {
    dae_data *d;
    dae_jac jac;
    sensor_set *sensors;       /* SENSOR root functions (NULL: none) */
} sim_ctx;

struct sim_session {
    const adm_model *m;
    dae_data *d;
    sim_options opt;
    sim_ctx sc;
    SUNContext sun;
    N_Vector y, yp, id, atol;
    SUNMatrix A;
    SUNLinearSolver LS;
    void *mem;
    double *Y, *YP;
    double *yo, *ypo;          /* the output state (accelerations and λ of the equations) */
    unsigned char *row_keep;   /* per constraint row: 1 unless removed as redundant at set-up */
    unsigned char *held_seen;  /* per constraint: its held flag at the last redundancy analysis */
    double t;                  /* current time */
    int started;               /* the start row was delivered */
    int need_reinit;           /* the model or the settings changed since the last run */
    int restart_model_velocities; /* the restart takes the PART initial velocities (after a
                                     static equilibrium at t0) instead of the current ones */
    long base[6];              /* IDA counters of the integrations before the last IDAReInit */
    double dummy;              /* y and ẏ of a model without equations */
    sim_ida_messages ida_msg;  /* IDA's last error text, for the failure message */
    double t_failed;           /* where the integrator gave up (0: it did not) */
    unsigned sensor_stop;      /* MODEL_SENSOR_HALT / _RETURN: a sensor ended the last run */
    long sensor_stop_id;
    int step_hook;             /* a tire with internal states: IDA one step at a time, every
                                  accepted step reported (tire/tire_model.h) */
};

static int ida_residual(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void *user)
{
    sim_ctx *c = user;
    return dae_residual(c->d, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
}

static int ida_jacobian(sunrealtype t, sunrealtype cj, N_Vector y, N_Vector yp, N_Vector r,
                        SUNMatrix J, void *user, N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)t1; (void)t2; (void)t3;
    sim_ctx *c = user;
    sunindextype *colptr = SUNSparseMatrix_IndexPointers(J);
    sunindextype *rowval = SUNSparseMatrix_IndexValues(J);
    sunrealtype *data = SUNSparseMatrix_Data(J);
    int st = dae_jac_fill(&c->jac, c->d, t, cj, N_VGetArrayPointer(y), N_VGetArrayPointer(yp),
                          N_VGetArrayPointer(r), data);
    if (st) return 1;
    for (int j = 0; j <= c->jac.n; j++) colptr[j] = c->jac.colptr[j];
    for (int p = 0; p < c->jac.nnz; p++) rowval[p] = c->jac.rowind[p];
    return 0;
}

static int ida_sensor_roots(sunrealtype t, N_Vector y, N_Vector yp, sunrealtype *g, void *user)
{
    sim_ctx *c = user;
    return sensor_roots(c->sensors, c->d, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), g);
}

/* IDASolve to tout.  A deck with a tire that has states of its own (tire/tire_model.h "Models
   with internal states") needs every accepted step: IDA_NORMAL has no callback for it, so such
   a deck runs IDA_ONE_STEP (the same steps: the stop time is tout either way) and the tires
   commit at every return, a root's time included (the belt then integrates from the root on);
   every other deck keeps IDA_NORMAL, its numerics untouched. */
static int ida_solve_to(sim_session *s, double tout, double *tret)
{
    if (!s->step_hook) return IDASolve(s->mem, tout, tret, s->y, s->yp, IDA_NORMAL);
    for (;;) {
        int flag = IDASolve(s->mem, tout, tret, s->y, s->yp, IDA_ONE_STEP);
        if (flag < 0) return flag;
        sti_step_accepted(s->d, *tret, s->Y, s->YP);
        if (flag != IDA_SUCCESS || *tret >= tout) return flag;
    }
}

static double integration_error(const sim_options *o) { return o->error > 0 ? o->error : 1e-3; }

/* Is constraint element c deactivated in the model (DEACTIVATE/JOINT, JPRIM, MOTION)? */
static int con_inactive(const adm_model *m, const dae_con *c)
{
    switch (c->kind) {
    case DAE_CON_JOINT: return m->joints[c->index].inactive;
    case DAE_CON_JPRIM: return m->jprims[c->index].inactive;
    case DAE_CON_MOTION: return m->motions[c->index].inactive;
    default: return 0;
    }
}

/* Copies into the solver data what it took from the model at set-up: MOTION functions and
 * which constraint rows are held for deactivated elements. */
static void sync_from_model(sim_session *s)
{
    dae_data *d = s->d;
    for (int c = 0; c < d->ncon; c++) {
        dae_con *k = &d->con[c];
        if (k->kind == DAE_CON_MOTION && k->prof.fn != s->m->motions[k->index].fn) {
            /* a VELOCITY/ACCELERATION motion integrates the new function on from its anchor,
               the last accepted time (solver/motion_profile.h) */
            k->fn = k->prof.fn = s->m->motions[k->index].fn;
            k->prof.cached = 0;
        }
        k->held = (unsigned char)con_inactive(s->m, k);
        for (int r = k->row; r < k->row + k->nrows; r++)
            d->row_active[r] = (unsigned char)(!k->held && (!s->row_keep || s->row_keep[r]));
    }
}

static void apply_options(sim_session *s)
{
    const sim_options *o = &s->opt;
    IDASetMaxStep(s->mem, o->hmax > 0 ? o->hmax : 0.0);   /* 0: no limit */
    if (o->hmin > 0) IDASetMinStep(s->mem, o->hmin);
    IDASetInitStep(s->mem, o->hinit > 0 ? o->hinit : 0.0); /* 0: IDA's estimate */
    IDASetMaxOrd(s->mem, o->kmax > 0 && o->kmax < 5 ? o->kmax : 5);
    /* Adams' default MAXIT is 10 (IDA's own is 4): the body-axis rows of a spinning wheel turn
       by about 0.1 rad per step, so a kept Newton matrix converges linearly, but it converges;
       with 4 iterations the vehicle lane change gave up on the kept matrix on most steps while
       cornering (a fresh matrix and a 4x shorter step each time) */
    IDASetMaxNonlinIters(s->mem, o->maxit > 0 ? o->maxit : 10);
    double e = integration_error(o);
    double *AT = N_VGetArrayPointer(s->atol);
    for (int k = 0; k < s->d->n; k++) AT[k] = k < s->d->off_lam ? e : 1.0;
    IDASVtolerances(s->mem, e * 1e-2, s->atol);
}

/* A fresh Jacobian pattern, sparse matrix and KLU solver for the current model. */
static int setup_linear_solver(sim_session *s, char *err, size_t errlen)
{
    if (s->LS) { SUNLinSolFree(s->LS); s->LS = NULL; }
    if (s->A) { SUNMatDestroy(s->A); s->A = NULL; }
    dae_jac_free(&s->sc.jac);
    memset(&s->sc.jac, 0, sizeof s->sc.jac);
    int n = s->d->n;
    if (dae_jac_init(&s->sc.jac, s->d)) { snprintf(err, errlen, "out of memory (Jacobian pattern)"); return -1; }
    s->A = SUNSparseMatrix(n, n, s->sc.jac.nnz > 0 ? s->sc.jac.nnz : 1, CSC_MAT, s->sun);
    if (!s->A) { snprintf(err, errlen, "out of memory (sparse matrix)"); return -1; }
    s->LS = admrun_klu_solver(s->sun);
    if (!s->LS || IDASetLinearSolver(s->mem, s->LS, s->A) != IDA_SUCCESS
        || IDASetJacFn(s->mem, ida_jacobian) != IDA_SUCCESS) {
        snprintf(err, errlen, "KLU set-up failed");
        return -1;
    }
    return 0;
}

static int setup_integrator(sim_session *s, char *err, size_t errlen)
{
    int n = s->d->n;
    double *ID = N_VGetArrayPointer(s->id);
    for (int k = 0; k < n; k++) ID[k] = k < s->d->off_lam ? 1.0 : 0.0;
    s->mem = IDACreate(s->sun);
    if (!s->mem || IDAInit(s->mem, ida_residual, s->t, s->y, s->yp) != IDA_SUCCESS
        || IDASetId(s->mem, s->id) != IDA_SUCCESS || IDASetSuppressAlg(s->mem, SUNTRUE) != IDA_SUCCESS
        || IDASetUserData(s->mem, &s->sc) != IDA_SUCCESS || IDASetMaxNumSteps(s->mem, 1000000) != IDA_SUCCESS) {
        snprintf(err, errlen, "IDA set-up failed");
        return -1;
    }
    sim_capture_ida_messages(s->mem, s->sun, &s->ida_msg);
    /* The output stop times shorten the last step of every interval; IDA scales the solve for
       a lagged c_j, so keep the matrix until c_j changes by 50 % instead of IDA's 25 % (a
       chain of 1000 links: 73 instead of 160 Jacobians per simulated second, 1.8x faster; 0.8
       is faster still on big models but costs small stiff ones extra steps; a Newton failure
       still refreshes it).  SUNDIALS >= 6.2. */
#if SUNDIALS_VERSION_MAJOR > 6 || (SUNDIALS_VERSION_MAJOR == 6 && SUNDIALS_VERSION_MINOR >= 2)
    IDASetDeltaCjLSetup(s->mem, 0.5);
#endif
    apply_options(s);
    return setup_linear_solver(s, err, errlen);
}

sim_session *sim_session_create(const adm_model *m, const sim_options *o, char *err, size_t errlen)
{
    if (!dae_forces_supported(m, err, errlen)) return NULL;
    sim_session *s = calloc(1, sizeof *s);
    if (!s) { snprintf(err, errlen, "out of memory"); return NULL; }
    s->m = m;
    s->opt = *o;
    s->d = dae_data_create(m, err, errlen);
    if (!s->d) { free(s); return NULL; }
    dae_data *d = s->d;
    d->log = o->log;
    sync_from_model(s);              /* elements deactivated before the first analysis */
    int n = d->n;
    if (n == 0) {                    /* nothing moves (ground only): no IDA */
        if (m->nsensors > 0 && o->log)   /* no integrator, no root finding */
            fprintf(o->log, "admrun: warning: the model has no equations: its %d SENSOR statement%s "
                    "cannot trigger\n", m->nsensors, m->nsensors == 1 ? "" : "s");
        s->Y = s->YP = s->yo = s->ypo = &s->dummy;
        return s;
    }
    if (admrun_sun_context_create(&s->sun)) { snprintf(err, errlen, "SUNDIALS context failed"); goto fail; }
    s->y = N_VNew_Serial(n, s->sun); s->yp = N_VNew_Serial(n, s->sun);
    s->id = N_VNew_Serial(n, s->sun); s->atol = N_VNew_Serial(n, s->sun);
    s->yo = malloc(sizeof(double) * (size_t)n);
    s->ypo = malloc(sizeof(double) * (size_t)n);
    s->row_keep = malloc((size_t)(d->nrows > 0 ? d->nrows : 1));
    s->held_seen = malloc((size_t)(d->ncon > 0 ? d->ncon : 1));
    if (!s->held_seen || !s->y || !s->yp || !s->id || !s->atol || !s->yo || !s->ypo || !s->row_keep) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    s->Y = N_VGetArrayPointer(s->y);
    s->YP = N_VGetArrayPointer(s->yp);

    /* multipliers scaled by the output rate (≈ 1/h): see dae_data.mult_scale */
    if (o->t_end > 0 && o->steps > 0) d->mult_scale = (double)o->steps / o->t_end;
    if (o->hmax > 0 && 1.0 / o->hmax > d->mult_scale) d->mult_scale = 1.0 / o->hmax;
    dae_state_design(d, s->Y);
    if (o->start_pos) memcpy(s->Y, o->start_pos, sizeof(double) * (size_t)d->npos);
    if (o->start_states) {
        memcpy(s->Y + d->off_diff, o->start_states, sizeof(double) * (size_t)d->ndiff);
        memcpy(s->Y + d->off_var, o->start_states + d->ndiff, sizeof(double) * (size_t)d->nloopvar);
    }
    s->step_hook = sti_has_internal_states(d->tires);
    sti_log_notes(d->tires, o->log);
    if (s->step_hook) sti_initial_internal_states(d, 0.0, s->Y, s->YP);   /* at the design pose */
    if (dae_initial_conditions(d, 0.0, s->Y, s->YP, err, errlen)) goto fail;
    /* which rows the redundancy analysis kept (rows held for deactivated elements count as
       kept: they are not redundant, only switched off) */
    for (int c = 0; c < d->ncon; c++)
        for (int r = d->con[c].row; r < d->con[c].row + d->con[c].nrows; r++)
            s->row_keep[r] = (unsigned char)(d->con[c].held || d->row_active[r]);
    for (int c = 0; c < d->ncon; c++) s->held_seen[c] = d->con[c].held;

    double *r0 = malloc(sizeof(double) * (size_t)n);
    if (!r0) { snprintf(err, errlen, "out of memory"); goto fail; }
    dae_residual(d, 0.0, s->Y, s->YP, r0);
    double rmax = 0.0;
    for (int k = 0; k < n; k++) rmax = fmax(rmax, fabs(r0[k]));
    free(r0);
    if (o->log) fprintf(o->log, "admrun: initial conditions: %d equations, max residual %.3g\n", n, rmax);
    memcpy(s->yo, s->Y, sizeof(double) * (size_t)n);
    memcpy(s->ypo, s->YP, sizeof(double) * (size_t)n);

    s->sc.d = d;
    if (setup_integrator(s, err, errlen)) goto fail;
    if (m->nsensors > 0) {           /* one IDA root function per SENSOR (solver/sensor.h) */
        s->sc.sensors = sensor_set_create(m, d);
        if (!s->sc.sensors) { snprintf(err, errlen, "out of memory (sensors)"); goto fail; }
        if (IDARootInit(s->mem, m->nsensors, ida_sensor_roots) != IDA_SUCCESS
            || IDASetRootDirection(s->mem, s->sc.sensors->direction) != IDA_SUCCESS) {
            snprintf(err, errlen, "IDA root finding set-up failed (SENSOR)");
            goto fail;
        }
    }
    return s;
fail:
    sim_session_free(s);
    return NULL;
}

static void read_counters(void *mem, long v[6])
{
    memset(v, 0, 6 * sizeof(long));
    if (!mem) return;
    IDAGetNumSteps(mem, &v[0]);
    IDAGetNumResEvals(mem, &v[1]);
    IDAGetNumJacEvals(mem, &v[2]);
    IDAGetNumNonlinSolvIters(mem, &v[3]);
    IDAGetNumErrTestFails(mem, &v[4]);
    IDAGetNumNonlinSolvConvFails(mem, &v[5]);
}

void sim_session_stats(const sim_session *s, sim_stats *out)
{
    memset(out, 0, sizeof *out);
    long v[6];
    read_counters(s->mem, v);
    out->steps = s->base[0] + v[0];
    out->resevals = s->base[1] + v[1];
    out->jacevals = s->base[2] + v[2];
    out->nliters = s->base[3] + v[3];
    out->errfails = s->base[4] + v[4];
    out->convfails = s->base[5] + v[5];
    /* the colouring the dynamics differences with (the element-split one when it pays) */
    out->ncolors = s->sc.jac.split.ncolors > 0 ? s->sc.jac.split.ncolors : s->sc.jac.ncolors;
    out->nnz = s->sc.jac.nnz;
    out->n = s->d->n;
    out->t_reached = s->t;
    out->t_failed = s->t_failed;
    admrun_klu_counts(s->LS, &out->klu_refactor, &out->klu_full);   /* of the current solver */
}

/* After ACTIVATE/DEACTIVATE of constraints: the redundancy analysis again at the current
 * pose when the set of active constraints differs from that of the last analysis (the rows
 * kept, the λ and μ of the rows now removed zeroed).  0 or -1 with err. */
static int refresh_redundancy(sim_session *s, char *err, size_t errlen)
{
    dae_data *d = s->d;
    int changed = 0;
    for (int c = 0; c < d->ncon && s->held_seen; c++) changed |= s->held_seen[c] != d->con[c].held;
    if (!changed) return 0;
    if (dae_redundancy_again(d, s->t, s->Y, err, errlen)) return -1;
    for (int c = 0; c < d->ncon; c++) {
        s->held_seen[c] = d->con[c].held;
        for (int r = d->con[c].row; r < d->con[c].row + d->con[c].nrows; r++) {
            s->row_keep[r] = (unsigned char)(d->con[c].held || d->row_active[r]);
            if (!d->row_active[r]) s->Y[d->off_lam + r] = s->Y[d->off_mu + r] = 0.0;
        }
    }
    return 0;
}

/* After a model or settings change: the state made consistent with the changed model
 * (dae_restart_conditions), a new Jacobian pattern, and IDA restarted there. */
static int reinitialise(sim_session *s, char *err, size_t errlen)
{
    s->need_reinit = 0;
    sync_from_model(s);
    /* a FUNCTION= may now read other variables: order, closures and solve groups afresh (the
       Jacobian pattern below then follows them) */
    if (dae_states_rebuild(s->d, err, errlen)) return -1;
    if (s->d->n == 0) return 0;
    if (refresh_redundancy(s, err, errlen)) return -1;
    if (!dae_forces_supported(s->m, err, errlen)) return -1;
    /* the initial-conditions analysis from the current state: a no-op for positions and
       velocities unless a re-activated constraint or a changed MOTION no longer holds */
    memcpy(s->yo, s->Y, sizeof(double) * (size_t)s->d->n);
    /* a STRING command may have loaded a tire with internal states (tire/tire_model.h) */
    s->step_hook = sti_has_internal_states(s->d->tires);
    if (s->step_hook) sti_initial_internal_states(s->d, s->t, s->Y, s->YP);
    int model_vel = s->restart_model_velocities;
    s->restart_model_velocities = 0;
    if (dae_restart_conditions(s->d, s->t, s->Y, s->YP, model_vel, err, errlen)) return -1;
    double moved = 0.0;
    for (int k = 0; k < s->d->off_lam; k++) moved = fmax(moved, fabs(s->Y[k] - s->yo[k]));
    if (s->opt.log && moved > integration_error(&s->opt))
        fprintf(s->opt.log, "admrun: the model changed at time %g: positions and velocities re-assembled "
                "(largest change %.3g)\n", s->t, moved);
    memcpy(s->yo, s->Y, sizeof(double) * (size_t)s->d->n);     /* the output state, should the */
    memcpy(s->ypo, s->YP, sizeof(double) * (size_t)s->d->n);   /* start row still be due */
    long v[6];
    read_counters(s->mem, v);
    for (int k = 0; k < 6; k++) s->base[k] += v[k];
    if (IDAReInit(s->mem, s->t, s->y, s->yp) != IDA_SUCCESS) {
        snprintf(err, errlen, "IDA restart failed at time %g", s->t);
        return -1;
    }
    apply_options(s);
    return setup_linear_solver(s, err, errlen);
}

int sim_session_output_start(sim_session *s, sim_output_fn out, void *ctx, char *err, size_t errlen)
{
    if (s->started) return 0;
    s->started = 1;
    dae_data *d = s->d;
    if (d->n == 0) {
        dae_state_kinematics(d, s->t, s->Y, s->YP);
        if (dae_stage_variables(d, s->Y, s->YP)) { snprintf(err, errlen, "%s", d->err); return -1; }
    } else dae_residual(d, s->t, s->yo, s->ypo, s->sc.jac.r1);
    if (out && out(ctx, d, s->t, s->yo, s->ypo)) {
        snprintf(err, errlen, "output failed at time %g", s->t);
        return -1;
    }
    return 0;
}

/* The output times of a run: count and the k-th (k = 1..count; the last is exactly t_end). */
static int output_count(double t0, double t_end, const sim_run *run)
{
    if (run->steps > 0) return run->steps;
    double q = (t_end - t0) / run->dtout;
    int n = (int)ceil(q - 1e-9 * (q > 1 ? q : 1));
    return n > 0 ? n : 1;
}

static double output_time(double t0, double t_end, const sim_run *run, int k, int count)
{
    if (k == count) return t_end;
    if (run->steps > 0) return t0 + (t_end - t0) * (double)k / (double)count;
    return t0 + run->dtout * (double)k;
}

/* Output at an accepted time t (IDA's y, ẏ there): accelerations and reactions of the
   equations of motion at the accepted (positions, velocities), then every stage evaluated
   there; angle branches committed. */
static int deliver_row(sim_session *s, double t, sim_output_fn out, void *ctx, char *err, size_t errlen)
{
    dae_data *d = s->d;
    int n = d->n;
    s->t = t;
    memcpy(s->yo, s->Y, sizeof(double) * (size_t)n);
    memcpy(s->ypo, s->YP, sizeof(double) * (size_t)n);   /* DIFF derivatives: first guess */
    if (dae_acceleration_analysis(d, t, s->yo, s->ypo, err, errlen)) return -1;
    dae_residual(d, t, s->yo, s->ypo, s->sc.jac.r1);
    dae_state_commit_angles(d);
    if (out && out(ctx, d, t, s->yo, s->ypo)) { snprintf(err, errlen, "output failed at time %g", t); return -1; }
    return 0;
}

/* IDA stopped at a SENSOR root t (before or at the output time tout).  Returns 1 when a
   sensor ends the run (HALT, RETURN: the row at t is written), 0 to go on (a PRINT row
   written unless t is the output time itself; IDA restarted for RESTART, STEPSIZE= and
   EVALUATE=, whose SENVAL may change the equations), -1 on error. */
static int on_sensor(sim_session *s, double t, double tout, sim_output_fn out, void *ctx,
                     char *err, size_t errlen)
{
    sensor_set *ss = s->sc.sensors;
    IDAGetRootInfo(s->mem, ss->rootsfound);
    sensor_outcome oc;
    if (sensor_trigger(ss, s->d, t, s->Y, s->YP, s->opt.log, &oc, err, errlen)) return -1;
    s->t = t;
    unsigned stop = oc.actions & (MODEL_SENSOR_HALT | MODEL_SENSOR_RETURN);
    int at_output = t >= tout - 1e-12 * fmax(1.0, fabs(tout));
    if (stop || ((oc.actions & MODEL_SENSOR_PRINT) && !at_output))
        if (deliver_row(s, t, out, ctx, err, errlen)) return -1;
    if (stop) {
        s->sensor_stop = (oc.actions & MODEL_SENSOR_HALT) ? MODEL_SENSOR_HALT : MODEL_SENSOR_RETURN;
        s->sensor_stop_id = oc.halt_id;
        if (s->opt.log)
            fprintf(s->opt.log, "admrun: SENSOR/%ld %s at time %.12g\n", oc.halt_id,
                    s->sensor_stop == MODEL_SENSOR_HALT ? "halted the simulation"
                                                        : "ended this SIMULATE (RETURN)", t);
        return 1;
    }
    int evaluated = 0;
    for (int k = 0; k < ss->n; k++) evaluated |= ss->rootsfound[k] && s->m->sensors[k].evaluate;
    if (!(oc.actions & (MODEL_SENSOR_RESTART | MODEL_SENSOR_STEPSIZE)) && !evaluated) return 0;
    /* restart: the state made consistent at t (positions and velocities kept, accelerations
       and multipliers solved), IDA from order 1 with the STEPSIZE= step if given */
    if (dae_restart_conditions(s->d, t, s->Y, s->YP, 0, err, errlen)) return -1;
    long v[6];
    read_counters(s->mem, v);
    for (int k = 0; k < 6; k++) s->base[k] += v[k];
    if (IDAReInit(s->mem, t, s->y, s->yp) != IDA_SUCCESS) {
        snprintf(err, errlen, "IDA restart failed at time %g (SENSOR)", t);
        return -1;
    }
    apply_options(s);
    if (oc.stepsize > 0) IDASetInitStep(s->mem, oc.stepsize);
    IDASetStopTime(s->mem, tout);
    if (s->opt.log && (oc.actions & (MODEL_SENSOR_RESTART | MODEL_SENSOR_STEPSIZE)))
        fprintf(s->opt.log, "admrun: integrator restarted at time %.12g (SENSOR)%s\n", t,
                oc.stepsize > 0 ? ", first step STEPSIZE=" : "");
    return 0;
}

unsigned sim_session_sensor_stop(const sim_session *s, long *sensor_id)
{
    if (sensor_id) *sensor_id = s->sensor_stop_id;
    return s->sensor_stop;
}

int sim_session_run(sim_session *s, const sim_run *run, sim_output_fn out, void *ctx,
                    char *err, size_t errlen)
{
    s->sensor_stop = 0;
    s->sensor_stop_id = 0;
    double t0 = s->t;
    double t_end = run->end > 0 ? run->end : run->duration > 0 ? t0 + run->duration : -1.0;
    if (t_end < 0) { snprintf(err, errlen, "SIMULATE: END= or DURATION= (> 0) is needed"); return -1; }
    if (!(t_end > t0 + 1e-12 * fmax(1.0, fabs(t0)))) {
        snprintf(err, errlen, "SIMULATE: END=%g is not after the current time %g", t_end, t0);
        return -1;
    }
    if (run->steps <= 0 && !(run->dtout > 0)) {
        snprintf(err, errlen, "SIMULATE: STEPS= (>= 1) or DTOUT= (> 0) is needed");
        return -1;
    }
    if (s->need_reinit && reinitialise(s, err, errlen)) return -1;
    if (sim_session_output_start(s, out, ctx, err, errlen)) return -1;
    dae_data *d = s->d;
    int n = d->n, count = output_count(t0, t_end, run);
    /* Without HMIN a solution that runs away (a force singular in finite time) makes IDA
       shrink the step to round-off and take a million steps there; 1e-9 of the output
       interval (Adams' default is 1e-6 HMAX) stops it at once and is far below any step a
       physical model needs. */
    if (n > 0 && !(s->opt.hmin > 0) && count > 0) IDASetMinStep(s->mem, 1e-9 * (t_end - t0) / count);
    for (int k = 1; k <= count; k++) {
        double tout = output_time(t0, t_end, run, k, count);
        if (n == 0) {
            dae_state_kinematics(d, tout, s->Y, s->YP);
            if (dae_stage_variables(d, s->Y, s->YP)) { snprintf(err, errlen, "%s", d->err); return -1; }
            s->t = tout;
            if (out && out(ctx, d, tout, s->Y, s->YP)) { snprintf(err, errlen, "output failed at time %g", tout); return -1; }
            continue;
        }
        double tret = 0.0;
        IDASetStopTime(s->mem, tout);
        int flag = ida_solve_to(s, tout, &tret);
        while (flag == IDA_ROOT_RETURN) {     /* a SENSOR triggered at tret (solver/sensor.c) */
            int st = on_sensor(s, tret, tout, out, ctx, err, errlen);
            if (st) return st < 0 ? -1 : 0;
            flag = tret < tout ? ida_solve_to(s, tout, &tret) : IDA_TSTOP_RETURN;
        }
        if (flag < 0) {
            IDAGetCurrentTime(s->mem, &s->t_failed);
            sim_failure_message(s->mem, d, flag, &s->ida_msg, err, errlen);
            return -1;
        }
        if (deliver_row(s, tret, out, ctx, err, errlen)) return -1;
        /* after the row is written, so the kept output shows where the conflict appeared */
        if (d->nremoved > 0 && dae_check_removed_rows(d, tret, "dynamics", err, errlen)) return -1;
    }
    return 0;
}

int sim_session_static(sim_session *s, const static_settings *st, sim_output_fn out, void *ctx,
                       char *err, size_t errlen)
{
    dae_data *d = s->d;
    if (s->need_reinit) {                           /* deactivations, MOTION functions, */
        sync_from_model(s);                         /* the variables' order */
        if (dae_states_rebuild(d, err, errlen)) return -1;
        if (d->n > 0 && refresh_redundancy(s, err, errlen)) return -1;
    }
    if (d->n == 0) return sim_session_output_start(s, out, ctx, err, errlen);
    static_stats stats;
    memset(&stats, 0, sizeof stats);            /* static_equilibrium adds to the counts */
    if (static_equilibrium(d, st, s->t, s->Y, s->YP, &stats, err, errlen)) return -1;
    if (s->opt.log)
        fprintf(s->opt.log, "admrun: static equilibrium at t = %g: %d iterations, largest imbalance %.3g\n",
                s->t, stats.iterations, stats.imbalance);
    memcpy(s->yo, s->Y, sizeof(double) * (size_t)d->n);
    memcpy(s->ypo, s->YP, sizeof(double) * (size_t)d->n);
    /* the dynamics that follows restarts from the equilibrium; at t0 with the PART initial
       velocities, as simulate_static_then_dynamics does */
    s->restart_model_velocities = !s->started && s->t == 0.0;
    s->need_reinit = 1;
    if (s->started) {
        if (s->opt.log)
            fprintf(s->opt.log, "admrun: the output row at t = %g was written before the equilibrium "
                    "(one row per time)\n", s->t);
        return 0;
    }
    s->started = 1;
    if (out && out(ctx, d, s->t, s->yo, s->ypo)) {     /* stages evaluated at the equilibrium */
        snprintf(err, errlen, "output failed at time %g", s->t);
        return -1;
    }
    return 0;
}

void sim_session_model_changed(sim_session *s) { s->need_reinit = 1; }

void sim_session_set_options(sim_session *s, const sim_options *o)
{
    FILE *log = s->opt.log;
    s->opt = *o;
    if (!s->opt.log) s->opt.log = log;
    s->need_reinit = 1;
}

void sim_session_set_state(sim_session *s, const double *positions_velocities)
{
    if (s->d->n == 0) return;
    memcpy(s->Y, positions_velocities, sizeof(double) * (size_t)s->d->off_lam);
    s->need_reinit = 1;
}

double sim_session_time(const sim_session *s) { return s->t; }
dae_data *sim_session_data(sim_session *s) { return s->d; }

const double *sim_session_state(const sim_session *s, const double **yp)
{
    if (yp) *yp = s->ypo;
    return s->yo;
}

void sim_session_free(sim_session *s)
{
    if (!s) return;
    if (s->mem) IDAFree(&s->mem);
    if (s->LS) SUNLinSolFree(s->LS);
    if (s->A) SUNMatDestroy(s->A);
    if (s->y) N_VDestroy(s->y);
    if (s->yp) N_VDestroy(s->yp);
    if (s->id) N_VDestroy(s->id);
    if (s->atol) N_VDestroy(s->atol);
    if (s->sun) SUNContext_Free(&s->sun);
    dae_jac_free(&s->sc.jac);
    sensor_set_free(s->sc.sensors);
    if (s->yo != &s->dummy) { free(s->yo); free(s->ypo); }
    free(s->row_keep);
    free(s->held_seen);
    dae_data_free(s->d);
    free(s);
}

/* ---- kinematic and quasi-static analyses continuing the session ---------------------------- */

/* End time and number of equal output intervals of a sweep (DTOUT that does not divide the
   span: the intervals are made equal, ceil(span / DTOUT) of them). */
static int sweep_span(const sim_session *s, const sim_run *run, double *t_end, int *steps,
                      const char *what, char *err, size_t errlen)
{
    *t_end = run->end > 0 ? run->end : run->duration > 0 ? s->t + run->duration : -1.0;
    if (!(*t_end > s->t + 1e-12 * fmax(1.0, fabs(s->t)))) {
        snprintf(err, errlen, "%s: END=%g is not after the current time %g", what, *t_end, s->t);
        return -1;
    }
    if (run->steps <= 0 && !(run->dtout > 0)) {
        snprintf(err, errlen, "%s: STEPS= (>= 1) or DTOUT= (> 0) is needed", what);
        return -1;
    }
    *steps = output_count(s->t, *t_end, run);
    return 0;
}

/* After a sweep left Y, YP at t_end: that is the session's state; the next run restarts there. */
static void sweep_done(sim_session *s, double t_end)
{
    s->t = t_end;
    if (s->d->n > 0) {
        memcpy(s->yo, s->Y, sizeof(double) * (size_t)s->d->n);
        memcpy(s->ypo, s->YP, sizeof(double) * (size_t)s->d->n);
    }
    s->restart_model_velocities = 0;
    s->need_reinit = 1;
}

int sim_session_kinematics(sim_session *s, const kinematic_settings *ks, const sim_run *run,
                           sim_output_fn out, void *ctx, char *err, size_t errlen)
{
    double t_end;
    int steps;
    if (sweep_span(s, run, &t_end, &steps, "SIMULATE/KINEMATICS", err, errlen)) return -1;
    /* a changed model: the state made consistent with it first (restart conditions) */
    if (s->need_reinit && reinitialise(s, err, errlen)) return -1;
    if (sim_session_output_start(s, out, ctx, err, errlen)) return -1;
    kinematic_stats st;
    double t0 = s->t;
    int rc = kinematic_continue(s->d, ks, t0, t_end, steps, s->Y, s->YP, out, ctx, &st, err, errlen);
    if (st.outputs > 0) sweep_done(s, st.t_reached);
    if (rc == 0 && s->opt.log)
        fprintf(s->opt.log, "admrun: kinematic analysis %g to %g: %d outputs, %d position iterations "
                "(at most %d at one time)\n", t0, t_end, st.outputs, st.iterations, st.max_iterations);
    return rc;
}

int sim_session_quasi_static(sim_session *s, const static_settings *set, const sim_run *run,
                             sim_output_fn out, void *ctx, char *err, size_t errlen)
{
    double t_end;
    int steps;
    if (sweep_span(s, run, &t_end, &steps, "SIMULATE/STATICS", err, errlen)) return -1;
    /* the first equilibrium at the current time: the start row when none was written yet */
    if (!s->started) {
        if (sim_session_static(s, set, out, ctx, err, errlen)) return -1;
    } else if (s->need_reinit) {
        sync_from_model(s);
        if (dae_states_rebuild(s->d, err, errlen)) return -1;
    }
    static_stats st;
    memset(&st, 0, sizeof st);
    double t0 = s->t;
    int rc = static_continue(s->d, set, t0, t_end, steps, s->Y, s->YP, out, ctx, &st, err, errlen);
    if (st.equilibria > 0) sweep_done(s, st.t_reached);
    if (rc == 0 && s->opt.log)
        fprintf(s->opt.log, "admrun: quasi-static analysis %g to %g: %d equilibria, %d iterations\n",
                t0, t_end, st.equilibria, st.iterations);
    return rc;
}

/* ---- SAVE / RELOAD (the format: docs/command-files.md) -------------------------------------- */

/* The model signature: counts of the state layout and a hash (FNV-1a) of the element ids, so
   a file saved from another model (or an edited dataset) is refused. */
static unsigned long long model_signature(const sim_session *s)
{
    const adm_model *m = s->m;
    unsigned long long h = 1469598103934665603ULL;
    long ids[8192];
    int n = 0;
    for (int k = 0; k < m->nbodies && n < 8192; k++) ids[n++] = m->bodies[k].id;
    for (int k = 0; k < m->njoints && n < 8192; k++) ids[n++] = m->joints[k].id;
    for (int k = 0; k < m->njprims && n < 8192; k++) ids[n++] = m->jprims[k].id;
    for (int k = 0; k < m->nmotions && n < 8192; k++) ids[n++] = m->motions[k].id;
    for (int k = 0; k < m->ndiffs && n < 8192; k++) ids[n++] = m->diffs[k].id;
    for (int k = 0; k < m->nvariables && n < 8192; k++) ids[n++] = m->variables[k].id;
    for (int k = 0; k < n; k++)
        for (int b = 0; b < 8; b++) { h ^= (unsigned long long)((ids[k] >> (8 * b)) & 0xff); h *= 1099511628211ULL; }
    return h;
}

int sim_session_save(sim_session *s, FILE *f)
{
    /* the run after SAVE restarts the integrator here, as one after RELOAD does, so the two
       continuations are the same computation */
    s->need_reinit = 1;
    const dae_data *d = s->d;
    const sim_options *o = &s->opt;
    fprintf(f, "layout %d %d %d %d %d %d %d %016llx\n", d->n, d->npos, d->nvel, d->ndiff, d->nrows,
            d->nloopvar, d->ncon, model_signature(s));
    fprintf(f, "time %.17g\n", s->t);
    fprintf(f, "integrator %.17g %.17g %.17g %.17g %d %d %.17g\n", o->error, o->hmax, o->hmin, o->hinit,
            o->kmax, o->maxit, d->mult_scale);
    fprintf(f, "held");
    for (int c = 0; c < d->ncon; c++) fprintf(f, " %d", d->con[c].held);
    fprintf(f, "\nrow_keep");
    for (int r = 0; r < d->nrows; r++) fprintf(f, " %d", s->row_keep ? s->row_keep[r] : 1);
    /* the integrator's state (y, ẏ) and the output state (accelerations, λ of the equations) */
    const double *v[4] = { s->Y, s->YP, s->yo, s->ypo };
    static const char *const names[4] = { "y", "yp", "y_out", "yp_out" };
    for (int q = 0; q < 4; q++) {
        fprintf(f, "\n%s", names[q]);
        for (int k = 0; k < d->n; k++) fprintf(f, " %.17g", v[q][k]);
    }
    fprintf(f, "\nend\n");
    return ferror(f) ? -1 : 0;
}

static int read_word(FILE *f, const char *want, char *err, size_t errlen)
{
    char w[32];
    if (fscanf(f, "%31s", w) != 1 || strcmp(w, want) != 0) {
        snprintf(err, errlen, "'%s' expected, found '%s'", want, feof(f) ? "end of file" : w);
        return -1;
    }
    return 0;
}

int sim_session_reload(sim_session *s, FILE *f, sim_options *restored, char *err, size_t errlen)
{
    dae_data *d = s->d;
    int lay[7];
    unsigned long long sig = 0;
    if (read_word(f, "layout", err, errlen)) return -1;
    if (fscanf(f, "%d %d %d %d %d %d %d %llx", &lay[0], &lay[1], &lay[2], &lay[3], &lay[4], &lay[5], &lay[6], &sig) != 8) {
        snprintf(err, errlen, "the layout line is unreadable");
        return -1;
    }
    const int here[7] = { d->n, d->npos, d->nvel, d->ndiff, d->nrows, d->nloopvar, d->ncon };
    if (memcmp(lay, here, sizeof here) != 0 || sig != model_signature(s)) {
        snprintf(err, errlen, "the file was saved from another model (%d state entries, %d constraint "
                 "rows; this model has %d and %d%s)", lay[0], lay[4], d->n, d->nrows,
                 memcmp(lay, here, sizeof here) == 0 ? ", and different element ids" : "");
        return -1;
    }
    double t, mult;
    sim_options o = s->opt;
    if (read_word(f, "time", err, errlen) || fscanf(f, "%lf", &t) != 1) { snprintf(err, errlen, "the time is unreadable"); return -1; }
    if (read_word(f, "integrator", err, errlen)
        || fscanf(f, "%lf %lf %lf %lf %d %d %lf", &o.error, &o.hmax, &o.hmin, &o.hinit, &o.kmax, &o.maxit, &mult) != 7) {
        snprintf(err, errlen, "the integrator line is unreadable");
        return -1;
    }
    unsigned char *held = malloc((size_t)d->ncon + 1), *keep = malloc((size_t)d->nrows + 1);
    double *v = malloc(sizeof(double) * (4 * (size_t)d->n + 1));
    int rc = -1;
    if (!held || !keep || !v) { snprintf(err, errlen, "out of memory"); goto done; }
    if (read_word(f, "held", err, errlen)) goto done;
    for (int c = 0; c < d->ncon; c++) {
        int x;
        if (fscanf(f, "%d", &x) != 1) { snprintf(err, errlen, "the held flags are unreadable"); goto done; }
        held[c] = (unsigned char)(x != 0);
        if (held[c] != (unsigned char)con_inactive(s->m, &d->con[c])) {
            char name[64];
            dae_con_name(d, &d->con[c], name, sizeof name);
            snprintf(err, errlen, "%s was %s when the file was saved and is %s now (ACTIVATE/DEACTIVATE "
                     "before RELOAD as it was)", name, x ? "deactivated" : "active", x ? "active" : "deactivated");
            goto done;
        }
    }
    if (read_word(f, "row_keep", err, errlen)) goto done;
    for (int r = 0; r < d->nrows; r++) {
        int x;
        if (fscanf(f, "%d", &x) != 1) { snprintf(err, errlen, "the row flags are unreadable"); goto done; }
        keep[r] = (unsigned char)(x != 0);
    }
    static const char *const names[4] = { "y", "yp", "y_out", "yp_out" };
    for (int q = 0; q < 4; q++) {
        if (read_word(f, names[q], err, errlen)) goto done;
        for (int k = 0; k < d->n; k++)
            if (fscanf(f, "%lf", &v[(size_t)q * (size_t)d->n + (size_t)k]) != 1) {
                snprintf(err, errlen, "%s: entry %d of %d is unreadable", names[q], k + 1, d->n);
                goto done;
            }
    }
    if (read_word(f, "end", err, errlen)) goto done;
    /* all read: take it over */
    s->t = t;
    o.t_end = 0;
    o.steps = 0;
    sim_session_set_options(s, &o);
    if (restored) { *restored = o; restored->log = NULL; }
    d->mult_scale = mult;
    if (s->row_keep) memcpy(s->row_keep, keep, (size_t)d->nrows);
    for (int c = 0; c < d->ncon; c++) if (s->held_seen) s->held_seen[c] = held[c];
    if (d->n > 0) {
        memcpy(s->Y, v, sizeof(double) * (size_t)d->n);
        memcpy(s->YP, v + d->n, sizeof(double) * (size_t)d->n);
        memcpy(s->yo, v + 2 * (size_t)d->n, sizeof(double) * (size_t)d->n);
        memcpy(s->ypo, v + 3 * (size_t)d->n, sizeof(double) * (size_t)d->n);
    }
    sync_from_model(s);
    s->restart_model_velocities = 0;
    s->started = 0;              /* the reloaded state is the start row of this output */
    s->need_reinit = 1;
    rc = 0;
done:
    free(held); free(keep); free(v);
    return rc;
}
