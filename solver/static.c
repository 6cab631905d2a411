/* Static and quasi-static equilibrium by damped Newton–Raphson (see solver/static.h). */
#include "solver/static.h"
#include "tire/sti.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "solver/dae_states.h"
#include "solver/ic.h"
#include "solver/jacobian.h"
#include "solver/output_csv.h"
#include "solver/residual.h"
#include "solver/rotation.h"

void static_settings_default(static_settings *s)
{
    memset(s, 0, sizeof *s);
    s->alimit = 10.0 * 3.14159265358979323846 / 180.0;
    s->tlimit = 20.0;
    s->error = 1e-4;
    s->imbalance = 1e-4;
    s->maxit = 25;
    s->stability = 1e-5;
    s->npattern = 1;
    s->pattern[0] = 1;
}

int static_settings_from_deck(const adm_deck *deck, static_settings *s, char *err, size_t errlen)
{
    static_settings_default(s);
    int n = adm_deck_count(deck, ADM_STMT_EQUILIBRIUM);
    if (n == 0) return 0;
    const adm_stmt *st = adm_deck_at(deck, ADM_STMT_EQUILIBRIUM, n - 1);   /* the last one rules */
    src_loc loc = adm_stmt_loc(st);
    if (adm_stmt_has(st, "DYNAMIC")) {
        snprintf(err, errlen, "%s:%d:%d: error: EQUILIBRIUM/DYNAMIC (equilibrium by damped dynamics) is "
                 "not supported; use STATIC (the default)", loc.file ? loc.file : "", loc.line, loc.col);
        return -1;
    }
    s->alimit = adm_stmt_real(st, "ALIMIT", s->alimit);
    s->tlimit = adm_stmt_real(st, "TLIMIT", s->tlimit);
    s->error = adm_stmt_real(st, "ERROR", s->error);
    s->imbalance = adm_stmt_real(st, "IMBALANCE", s->imbalance);
    s->maxit = (int)adm_stmt_int(st, "MAXIT", s->maxit);
    s->stability = adm_stmt_real(st, "STABILITY", s->stability);
    if (s->stability < 0) {
        snprintf(err, errlen, "%s:%d:%d: error: EQUILIBRIUM: STABILITY must not be negative",
                 loc.file ? loc.file : "", loc.line, loc.col);
        return -1;
    }
    const adm_arg *pat = adm_stmt_arg(st, "PATTERN");
    if (pat) {
        int k = adm_arg_count(pat);
        s->npattern = k < STATIC_PATTERN_MAX ? k : STATIC_PATTERN_MAX;
        for (int i = 0; i < s->npattern; i++) {
            const char *w = adm_arg_word(pat, i);
            s->pattern[i] = w && (w[0] == 'T' || w[0] == 'Y');
        }
        if (s->npattern == 0) { s->npattern = 1; s->pattern[0] = 1; }
    }
    return 0;
}

void dae_con_name(const dae_data *d, const dae_con *c, char *buf, size_t n)
{
    const adm_model *m = d->m;
    switch (c->kind) {
    case DAE_CON_JOINT: snprintf(buf, n, "JOINT/%ld", m->joints[c->index].id); break;
    case DAE_CON_JPRIM: snprintf(buf, n, "JPRIM/%ld", m->jprims[c->index].id); break;
    case DAE_CON_MOTION: snprintf(buf, n, "MOTION/%ld", m->motions[c->index].id); break;
    case DAE_CON_COUPLER: snprintf(buf, n, "%s/%ld", m->couplers[c->index].is_gear ? "GEAR" : "COUPLER", m->couplers[c->index].id); break;
    case DAE_CON_GCON: snprintf(buf, n, "GCON/%ld", m->gcons[c->index].id); break;
    default: snprintf(buf, n, "JOINT/%ld (IC)", m->joints[c->index].id); break;
    }
}

/* ---- the reduced system --------------------------------------------------------------- */

typedef struct static_system {
    dae_data *d;
    dae_jac jac;
    int n;                  /* unknowns = equations */
    int *unk_col;           /* unknown -> column of y */
    int *col_unk;           /* column of y -> unknown or -1 */
    int *eq_row;            /* equation -> residual row */
    int *row_eq;            /* residual row -> equation or -1 */
    double *r, *y1, *yp0, *rhs;
    int nt, cap;            /* the last Jacobian as triplets */
    int *ti, *tj;
    double *tx;
} static_system;

static void system_free(static_system *s)
{
    dae_jac_free(&s->jac);
    free(s->unk_col); free(s->col_unk); free(s->eq_row); free(s->row_eq);
    free(s->r); free(s->y1); free(s->yp0); free(s->rhs);
    free(s->ti); free(s->tj); free(s->tx);
    memset(s, 0, sizeof *s);
}

/* A DIFF that keeps its value in statics: STATIC_HOLD, and the STI tire states (at rest their
 * relaxation equations have no restoring term: tire/sti.h). */
/* A DIFF-block state the static leaves at its value: STATIC_HOLD (DIFF, LSE), or a tire's
   lag state (at rest its equation has nothing to solve). k may be past the model's DIFFs:
   the LSE/TFSISO states follow them in the block. */
static int static_held(const dae_data *d, int k)
{
    if (dae_states_static_hold(d->m, k)) return 1;
    return k < d->m->ndiffs && d->tires && d->tires->tire_of_diff[k] >= 0;
}

static int system_init(static_system *s, dae_data *d)
{
    memset(s, 0, sizeof *s);
    s->d = d;
    int N = d->n;
    int nfree = 0;                       /* DIFFs solved for (the STATIC_HOLD ones stay put) */
    for (int k = 0; k < d->ndiff; k++) nfree += !static_held(d, k);
    s->n = d->npos + d->nrows + nfree + d->nloopvar;
    if (dae_jac_init(&s->jac, d)) return -1;
    size_t nn = (size_t)(s->n > 0 ? s->n : 1), NN = (size_t)(N > 0 ? N : 1);
    s->unk_col = malloc(sizeof(int) * nn);
    s->eq_row = malloc(sizeof(int) * nn);
    s->col_unk = malloc(sizeof(int) * NN);
    s->row_eq = malloc(sizeof(int) * NN);
    s->r = malloc(sizeof(double) * NN);
    s->y1 = malloc(sizeof(double) * NN);
    s->yp0 = calloc(NN, sizeof(double));
    s->rhs = malloc(sizeof(double) * nn);
    s->cap = s->jac.nnz + 15 * d->m->nbodies + 1;
    s->ti = malloc(sizeof(int) * (size_t)s->cap);
    s->tj = malloc(sizeof(int) * (size_t)s->cap);
    s->tx = malloc(sizeof(double) * (size_t)s->cap);
    if (!s->unk_col || !s->eq_row || !s->col_unk || !s->row_eq || !s->r || !s->y1 || !s->yp0
        || !s->rhs || !s->ti || !s->tj || !s->tx)
        return -1;
    for (int j = 0; j < N; j++) { s->col_unk[j] = -1; s->row_eq[j] = -1; }
    int u = 0, e = 0;
    for (int j = 0; j < d->npos; j++) { s->unk_col[u] = j; s->col_unk[j] = u++; }
    for (int k = 0; k < d->nrows; k++) { s->unk_col[u] = d->off_lam + k; s->col_unk[d->off_lam + k] = u++; }
    /* user states: a DIFF's value with its equation at ẏ = 0 (unless STATIC_HOLD), and the
       loop variables (their rows are among the last ones below) */
    for (int k = 0; k < d->ndiff; k++)
        if (!static_held(d, k)) {
            s->unk_col[u] = d->off_diff + k; s->col_unk[d->off_diff + k] = u++;
            s->eq_row[e] = d->off_diff + k; s->row_eq[d->off_diff + k] = e++;
        }
    for (int k = 0; k < d->nloopvar; k++) { s->unk_col[u] = d->off_var + k; s->col_unk[d->off_var + k] = u++; }
    for (int i = 0; i < d->nvel; i++) { s->eq_row[e] = d->off_vel + i; s->row_eq[d->off_vel + i] = e++; }
    for (int k = 0; k < d->nrows; k++) {
        int row = d->row_active[k] ? d->off_mu + k : d->off_lam + k;   /* removed: λ_k = 0 */
        s->eq_row[e] = row;
        s->row_eq[row] = e++;
    }
    for (int k = d->off_mu + d->nrows; k < N; k++) { s->eq_row[e] = k; s->row_eq[k] = e++; }
    return e == s->n && u == s->n ? 0 : -1;
}

static int push(static_system *s, int i, int j, double x)
{
    if (s->nt >= s->cap) return -1;
    s->ti[s->nt] = i; s->tj[s->nt] = j; s->tx[s->nt] = x;
    s->nt++;
    return 0;
}

/* The rotation (body axes) of a quaternion change dq at q: δθ = 2 Lᵀ(q) dq, with
 * q ⊗ (0, w) = L(q) w. */
static void rotation_of_dq(const double *q, const double *dq, double out[3])
{
    const double *v = q + 1, *dv = dq + 1;
    double c[3] = { v[1] * dv[2] - v[2] * dv[1], v[2] * dv[0] - v[0] * dv[2], v[0] * dv[1] - v[1] * dv[0] };
    for (int a = 0; a < 3; a++) out[a] = 2.0 * (q[0] * dv[a] - dq[0] * v[a] - c[a]);
}

/* The Jacobian of the static equations at y (whose residual is s->r) into the triplets:
 * coloured finite differences over the static unknowns only, plus STABILITY·M. */
static int fill_jacobian(static_system *s, double t, const double *y, double stability)
{
    dae_data *d = s->d;
    dae_jac *J = &s->jac;
    const double sq = sqrt(DBL_EPSILON);
    memcpy(s->y1, y, sizeof(double) * (size_t)d->n);
    s->nt = 0;
    for (int c = 0; c < J->ncolors; c++) {
        int any = 0;
        for (int k = J->color_start[c]; k < J->color_start[c + 1]; k++) {
            int j = J->color_cols[k];
            if (s->col_unk[j] < 0) continue;
            double h = sq * fmax(fabs(y[j]), 1.0);
            volatile double yj = y[j] + h;
            J->hcol[j] = yj - y[j];
            s->y1[j] = y[j] + J->hcol[j];
            any = 1;
        }
        if (!any) continue;
        int st = dae_residual(d, t, s->y1, s->yp0, J->r1);
        for (int k = J->color_start[c]; k < J->color_start[c + 1]; k++) s->y1[J->color_cols[k]] = y[J->color_cols[k]];
        if (st) return 1;
        for (int k = J->color_start[c]; k < J->color_start[c + 1]; k++) {
            int j = J->color_cols[k];
            if (s->col_unk[j] < 0) continue;
            double inv = 1.0 / J->hcol[j];
            for (int p = J->colptr[j]; p < J->colptr[j + 1]; p++) {
                int i = J->rowind[p];
                if (s->row_eq[i] < 0) continue;
                double v = (J->r1[i] - s->r[i]) * inv;
                if (v != 0.0 && push(s, s->row_eq[i], s->col_unk[j], v)) return -1;
            }
        }
    }
    for (int k = 0; k < s->n; k++)            /* keep every diagonal in the pattern */
        if (push(s, k, k, 0.0)) return -1;
    if (stability > 0.0) {
        const adm_model *m = d->m;
        for (int b = 0; b < m->nbodies; b++) {
            const dae_body_slot *sl = &d->slot[b];
            if (sl->pos < 0) continue;
            const model_body *body = &m->bodies[b];
            for (int a = 0; a < 3; a++)
                if (body->mass > 0 && push(s, s->row_eq[sl->vel + a], s->col_unk[sl->pos + a], stability * body->mass))
                    return -1;
            if (!sl->nq) continue;
            const double *q = y + sl->pos + 3;
            for (int col = 0; col < 4; col++) {
                double e4[4] = { 0, 0, 0, 0 }, th[3];
                e4[col] = 1.0;
                rotation_of_dq(q, e4, th);
                for (int a = 0; a < 3; a++) {
                    double v = 0.0;
                    for (int bb = 0; bb < 3; bb++) v += body->inertia[3 * a + bb] * th[bb];
                    if (v != 0.0 && push(s, s->row_eq[sl->vel + 3 + a], s->col_unk[sl->pos + 3 + col], stability * v))
                        return -1;
                }
            }
        }
    }
    return 0;
}

/* Imbalance of equation e in the units of static.h (force rows divided by ucf). */
static double imbalance_of(const static_system *s, int e)
{
    const dae_data *d = s->d;
    int row = s->eq_row[e];
    double v = fabs(s->r[row]);
    if (row >= d->off_vel && row < d->off_vel + d->nvel) v /= d->m->ucf;
    return v;
}

static const char *body_kind_name(const model_body *b)
{
    return b->kind == MODEL_BODY_POINT_MASS ? "POINT_MASS" : "PART";
}

/* What equation e is, for messages: "PART/2 force along global y", "JOINT/3 equation 2 of 5". */
static void equation_name(const static_system *s, int e, char *buf, size_t n)
{
    const dae_data *d = s->d;
    const adm_model *m = d->m;
    int row = s->eq_row[e];
    static const char axis[3] = { 'x', 'y', 'z' };
    for (int b = 0; b < m->nbodies; b++) {
        const dae_body_slot *sl = &d->slot[b];
        if (sl->pos < 0) continue;
        int nv = sl->nq ? 6 : 3;
        if (row >= sl->vel && row < sl->vel + nv) {
            int a = row - sl->vel;
            if (a < 3) snprintf(buf, n, "%s/%ld force along global %c", body_kind_name(&m->bodies[b]), m->bodies[b].id, axis[a]);
            else snprintf(buf, n, "%s/%ld torque about its body %c axis", body_kind_name(&m->bodies[b]), m->bodies[b].id, axis[a - 3]);
            return;
        }
        if (row == sl->norm) { snprintf(buf, n, "PART/%ld quaternion norm", m->bodies[b].id); return; }
    }
    if (row >= d->off_diff && row < d->off_diff + d->ndiff) {
        char name[64];
        dae_states_diff_name(m, row - d->off_diff, name, sizeof name);
        snprintf(buf, n, "%s equation", name);
        return;
    }
    if (row >= d->off_var && row < d->off_var + d->nloopvar) {
        snprintf(buf, n, "VARIABLE/%ld (algebraic loop)", m->variables[d->states->var_of_loop[row - d->off_var]].id);
        return;
    }
    int k = row >= d->off_mu ? row - d->off_mu : row - d->off_lam;
    for (int c = 0; c < d->ncon; c++)
        if (k >= d->con[c].row && k < d->con[c].row + d->con[c].nrows) {
            char nm[64];
            dae_con_name(d, &d->con[c], nm, sizeof nm);
            snprintf(buf, n, "%s equation %d of %d", nm, k - d->con[c].row + 1, d->con[c].nrows);
            return;
        }
    snprintf(buf, n, "equation %d", e);
}

/* The (at most) three largest imbalances, named, into buf; equations within `floor` (the
 * IMBALANCE tolerance) are left out unless none is above it. */
static void worst_equations(const static_system *s, double floor, char *buf, size_t n)
{
    int top[3] = { -1, -1, -1 };
    for (int e = 0; e < s->n; e++) {
        double v = imbalance_of(s, e);
        for (int k = 0; k < 3; k++)
            if (top[k] < 0 || v > imbalance_of(s, top[k])) {
                for (int q = 2; q > k; q--) top[q] = top[q - 1];
                top[k] = e;
                break;
            }
    }
    size_t used = 0;
    buf[0] = '\0';
    for (int k = 0; k < 3 && top[k] >= 0 && used + 8 < n; k++) {
        if (k > 0 && !(imbalance_of(s, top[k]) > floor)) break;
        char nm[128];
        equation_name(s, top[k], nm, sizeof nm);
        used += (size_t)snprintf(buf + used, n - used, "%s%s (%.3g)", k ? ", " : "", nm, imbalance_of(s, top[k]));
    }
}

/* The constraint equation violated most, if by more than floor: "; JOINT/1 equation 2 of 5
 * is violated by 0.2" (near a lock-up the multipliers grow and the force rows dominate the
 * imbalance list, while the cause is the constraint). */
static void worst_constraint(const static_system *s, double floor, char *buf, size_t n)
{
    const dae_data *d = s->d;
    int worst = -1;
    double wv = floor;
    for (int e = d->nvel; e < d->nvel + d->nrows; e++)
        if (d->row_active[e - d->nvel] && imbalance_of(s, e) > wv) { wv = imbalance_of(s, e); worst = e; }
    buf[0] = '\0';
    if (worst < 0) return;
    char nm[128];
    equation_name(s, worst, nm, sizeof nm);
    snprintf(buf, n, "; %s is violated by %.3g", nm, wv);
}

static int equilibrium_on(static_system *sys, const static_settings *set, double t, double *y,
                          double *yp, static_stats *stats, char *err, size_t errlen)
{
    dae_data *d = sys->d;
    const adm_model *m = d->m;
    int N = d->n;
    if (sti_has_internal_states(d->tires)) {
        /* tire/tire_model.h: the belt's committed state would not follow the Newton iterates */
        snprintf(err, errlen, "static equilibrium: the deck has a flexible-ring (FTIRE) tire, whose belt "
                 "states are integrated by the tire itself and have no static solve in the deck's "
                 "statics yet; settle the model with SIMULATE/DYNAMIC instead (the belt starts in its "
                 "static shape on the road)");
        return -1;
    }
    for (int k = d->off_vel; k < d->off_vel + d->nvel; k++) y[k] = 0.0;   /* at rest */
    for (int k = d->off_mu; k < d->off_var; k++) y[k] = 0.0;        /* μ = 0 (loop variables kept) */
    int have_jac = 0, it, limited = 0;
    double step_t = INFINITY, step_a = INFINITY, step_l = INFINITY;
    for (it = 0;; it++) {
        if (dae_residual(d, t, y, sys->yp0, sys->r)) {
            snprintf(err, errlen, "static equilibrium at time %g: %s", t, d->err);
            return -1;
        }
        double imb = 0.0;
        for (int e = 0; e < sys->n; e++) imb = fmax(imb, imbalance_of(sys, e));
        if (stats) stats->imbalance = imb;
        if (it > 0 && imb < set->imbalance && step_t < set->error && step_a < set->error && step_l < set->error)
            break;
        if (!isfinite(imb) || it >= set->maxit) {
            char worst[400], con[200];
            worst_equations(sys, set->imbalance, worst, sizeof worst);
            worst_constraint(sys, set->imbalance, con, sizeof con);
            snprintf(err, errlen, "static equilibrium at time %g did not converge in %d iterations "
                     "(MAXIT): the largest imbalances are %s%s; last correction %.3g (ERROR %.3g), "
                     "largest imbalance %.3g (IMBALANCE %.3g)%s", t, it, worst, con,
                     fmax(step_t, fmax(step_a, step_l)), set->error, imb, set->imbalance,
                     limited ? "; the last step was cut to TLIMIT/ALIMIT: either the equilibrium is "
                     "further than MAXIT such steps (raise MAXIT, TLIMIT or ALIMIT) or there is "
                     "none along the loaded direction" : "");
            return -1;
        }
        if (!have_jac || set->pattern[it % set->npattern]) {
            int st = fill_jacobian(sys, t, y, set->stability);
            if (st < 0) { snprintf(err, errlen, "out of memory (static Jacobian)"); return -1; }
            if (st > 0) { snprintf(err, errlen, "static equilibrium at time %g: %s", t, d->err); return -1; }
            have_jac = 1;
            if (stats) stats->jacobians++;
        }
        for (int e = 0; e < sys->n; e++) sys->rhs[e] = -sys->r[sys->eq_row[e]];
        if (sys->n > 0 && dae_sparse_solve(sys->n, sys->nt, sys->ti, sys->tj, sys->tx, sys->rhs)) {
            char worst[400], con[200];
            worst_equations(sys, set->imbalance, worst, sizeof worst);
            worst_constraint(sys, set->imbalance, con, sizeof con);
            snprintf(err, errlen, "static equilibrium at time %g: the Jacobian is singular (a "
                     "direction with neither stiffness nor constraint, e.g. a massless part free "
                     "to move; a mechanism at a lock-up; or no equilibrium); the largest "
                     "imbalances are %s%s", t, worst, con);
            return -1;
        }
        /* damping: no body translates by more than TLIMIT nor turns by more than ALIMIT */
        double max_t = 0.0, max_a = 0.0;
        for (int b = 0; b < m->nbodies; b++) {
            const dae_body_slot *sl = &d->slot[b];
            if (sl->pos < 0) continue;
            const double *dx = sys->rhs + sys->col_unk[sl->pos];
            max_t = fmax(max_t, sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]));
            if (sl->nq) {
                double th[3];
                rotation_of_dq(y + sl->pos + 3, dx + 3, th);
                max_a = fmax(max_a, sqrt(th[0] * th[0] + th[1] * th[1] + th[2] * th[2]));
            }
        }
        double scale = 1.0;
        if (max_t > set->tlimit) scale = fmin(scale, set->tlimit / max_t);
        if (max_a > set->alimit) scale = fmin(scale, set->alimit / max_a);
        limited = scale < 1.0;
        step_t = scale * max_t;
        step_a = scale * max_a;
        step_l = 0.0;
        for (int u = 0; u < sys->n; u++) {
            int j = sys->unk_col[u];
            double dv = scale * sys->rhs[u];
            /* λ and the user states (DIFF values, loop variables): relative to max(1, |value|) */
            if (j >= d->off_diff) step_l = fmax(step_l, fabs(dv) / fmax(1.0, fabs(y[j])));
            y[j] += dv;
        }
        for (int b = 0; b < m->nbodies; b++) {
            const dae_body_slot *sl = &d->slot[b];
            if (!sl->nq) continue;
            double *q = y + sl->pos + 3;
            double nq = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            if (nq > 0) for (int a = 0; a < 4; a++) q[a] /= nq;
        }
    }
    if (stats) {
        stats->iterations += it;
        if (it > stats->max_iterations) stats->max_iterations = it;
        stats->equilibria++;
        stats->t_reached = t;
    }
    if (yp) memset(yp, 0, sizeof(double) * (size_t)N);
    return 0;
}

int static_equilibrium(dae_data *d, const static_settings *s, double t, double *y, double *yp,
                       static_stats *stats, char *err, size_t errlen)
{
    static_system sys;
    if (system_init(&sys, d)) {
        system_free(&sys);
        snprintf(err, errlen, "out of memory (static equilibrium)");
        return -1;
    }
    int rc = equilibrium_on(&sys, s, t, y, yp, stats, err, errlen);
    system_free(&sys);
    return rc;
}

int static_continue(dae_data *d, const static_settings *s, double t0, double t_end, int steps,
                    double *y, double *yp, sim_output_fn out, void *ctx, static_stats *stats,
                    char *err, size_t errlen)
{
    if (!(t_end > t0) || steps < 1) {
        snprintf(err, errlen, "a quasi-static sweep needs END after the current time %g "
                 "and STEPS >= 1", t0);
        return -1;
    }
    int n = d->n, rc = -1;
    double *yprev = calloc((size_t)(n > 0 ? n : 1), sizeof(double));   /* the equilibrium before */
    static_system sys;
    memset(&sys, 0, sizeof sys);
    if (!yprev || (n > 0 && system_init(&sys, d))) { snprintf(err, errlen, "out of memory (static equilibrium)"); goto done; }
    memcpy(yprev, y, sizeof(double) * (size_t)n);
    for (int k = 1; k <= steps; k++) {
        double t = k == steps ? t_end : t0 + (t_end - t0) * (double)k / (double)steps;
        if (n > 0) {
            /* the secant predictor of simulate_static (from the second equilibrium on) */
            if (k >= 2) {
                for (int j = 0; j < d->off_vel; j++) { double c = y[j]; y[j] = 2.0 * c - yprev[j]; yprev[j] = c; }
                for (int j = d->off_lam; j < d->off_lam + d->nrows; j++) { double c = y[j]; y[j] = 2.0 * c - yprev[j]; yprev[j] = c; }
                for (int b = 0; b < d->m->nbodies; b++)
                    if (d->slot[b].nq) quat_normalize(y + d->slot[b].pos + 3);
            }
            if (equilibrium_on(&sys, s, t, y, yp, stats, err, errlen)) goto done;
            dae_state_commit_angles(d);
        } else {
            dae_state_kinematics(d, t, y, yp);
            stats->equilibria++;
            stats->t_reached = t;
        }
        if (out && out(ctx, d, t, y, yp)) { snprintf(err, errlen, "output failed at time %g", t); goto done; }
    }
    rc = 0;
done:
    system_free(&sys);
    free(yprev);
    return rc;
}

int simulate_static(const adm_model *m, const static_settings *s, double t_end, int steps,
                    sim_output_fn out, void *ctx, FILE *log, static_stats *stats, char *err,
                    size_t errlen)
{
    static_stats local;
    if (!stats) stats = &local;
    memset(stats, 0, sizeof *stats);
    if (steps < 0 || (steps > 0 && !(t_end > 0.0))) {
        snprintf(err, errlen, "SIMULATE/STATIC: a quasi-static sweep needs END > 0 and STEPS >= 1");
        return -1;
    }
    if (!dae_forces_supported(m, err, errlen)) return -1;
    dae_data *d = dae_data_create(m, err, errlen);
    if (!d) return -1;
    d->log = log;
    d->mult_scale = 1.0;
    int rc = -1, n = d->n;
    double *y = calloc((size_t)(n > 0 ? n : 1), sizeof(double));
    double *yp = calloc((size_t)(n > 0 ? n : 1), sizeof(double));
    double *ylast = calloc((size_t)(n > 0 ? n : 1), sizeof(double));   /* the last equilibrium */
    double *yprev = calloc((size_t)(n > 0 ? n : 1), sizeof(double));   /* the one before */
    static_system sys;
    memset(&sys, 0, sizeof sys);
    if (!y || !yp || !ylast || !yprev) { snprintf(err, errlen, "out of memory"); goto done; }
    dae_state_design(d, y);
    if (n > 0 && dae_assemble(d, 0.0, y, err, errlen)) goto done;
    if (n > 0 && system_init(&sys, d)) { snprintf(err, errlen, "out of memory (static equilibrium)"); goto done; }
    for (int k = 0; k <= steps; k++) {
        double t = steps > 0 ? t_end * (double)k / (double)steps : 0.0;
        if (n > 0) {
            /* sweep predictor: the secant through the last two equilibria (equal time steps),
               positions and λ; the corrector starts closer, so fewer iterations are cut by
               ALIMIT/TLIMIT */
            if (k >= 2)
                for (int j = 0; j < d->off_vel; j++) y[j] = 2.0 * y[j] - yprev[j];
            if (k >= 2) {
                for (int j = d->off_lam; j < d->off_lam + d->nrows; j++) y[j] = 2.0 * y[j] - yprev[j];
                for (int b = 0; b < m->nbodies; b++)
                    if (d->slot[b].nq) quat_normalize(y + d->slot[b].pos + 3);
            }
            memcpy(yprev, ylast, sizeof(double) * (size_t)n);
            if (equilibrium_on(&sys, s, t, y, yp, stats, err, errlen)) goto done;
            memcpy(ylast, y, sizeof(double) * (size_t)n);
            dae_state_commit_angles(d);
        } else {
            dae_state_kinematics(d, t, y, yp);
            stats->equilibria++;
            stats->t_reached = t;
        }
        if (log && steps == 0)
            fprintf(log, "admrun: static equilibrium: %d iterations, %d Jacobians, largest imbalance %.3g\n",
                    stats->iterations, stats->jacobians, stats->imbalance);
        if (out && out(ctx, d, t, y, yp)) { snprintf(err, errlen, "output failed at time %g", t); goto done; }
    }
    rc = 0;
done:
    system_free(&sys);
    free(y);
    free(yp);
    free(ylast);
    free(yprev);
    dae_data_free(d);
    return rc;
}

int simulate_static_to_csv(const adm_model *m, const static_settings *s, double t_end, int steps,
                           const char *csv_path, FILE *log, static_stats *stats, char *err,
                           size_t errlen)
{
    csv_output c;
    if (csv_output_open(&c, m, csv_path, log)) {
        snprintf(err, errlen, "cannot write %s: %s", csv_path, strerror(errno));
        return -1;
    }
    int rc = simulate_static(m, s, t_end, steps, csv_output_callback, &c, log, stats, err, errlen);
    if (csv_output_close(&c) && rc == 0) {
        snprintf(err, errlen, "error writing %s", csv_path);
        rc = -1;
    }
    return rc;
}

/* Keeps the positions and user states (DIFF values, loop variables) of the static solution
   for the dynamics that follows. */
typedef struct keep_positions { double *pos; int npos; double *states; } keep_positions;

static int keep_out(void *ctx, dae_data *d, double t, const double *y, const double *yp)
{
    (void)t; (void)yp;
    keep_positions *k = ctx;
    k->npos = d->npos;
    k->pos = malloc(sizeof(double) * (size_t)(d->npos > 0 ? d->npos : 1));
    k->states = malloc(sizeof(double) * (size_t)(d->ndiff + d->nloopvar + 1));
    if (!k->pos || !k->states) return 1;
    memcpy(k->pos, y, sizeof(double) * (size_t)d->npos);
    memcpy(k->states, y + d->off_diff, sizeof(double) * (size_t)d->ndiff);
    memcpy(k->states + d->ndiff, y + d->off_var, sizeof(double) * (size_t)d->nloopvar);
    return 0;
}

int simulate_static_then_dynamics(const adm_model *m, const static_settings *s,
                                  const sim_options *o, sim_output_fn out, void *ctx,
                                  sim_stats *stats, char *err, size_t errlen)
{
    keep_positions k = { NULL, 0, NULL };
    if (simulate_static(m, s, 0.0, 0, keep_out, &k, o->log, NULL, err, errlen)) {
        free(k.pos);
        free(k.states);
        return -1;
    }
    sim_options o2 = *o;
    o2.start_pos = k.pos;
    o2.start_states = k.states;
    int rc = simulate_dynamics(m, &o2, out, ctx, stats, err, errlen);
    free(k.pos);
    free(k.states);
    return rc;
}
