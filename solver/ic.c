/* Initial-conditions analysis (see solver/ic.h). */
#include "solver/ic.h"

#include <klu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "solver/dae_states.h"
#include "solver/dae_force_measure.h"
#include "solver/rank.h"
#include "solver/residual.h"
#include "solver/rotation.h"
#include "solver/triplets.h"
#include "solver/sparse_cache.h"

int dae_sparse_solve(int n, int nnz, const int *ti, const int *tj, const double *tx, double *b)
{
    int rc = -1;
    int *Ap = calloc((size_t)n + 1, sizeof(int)), *Ai = malloc(sizeof(int) * (size_t)(nnz + 1));
    int *seen = malloc(sizeof(int) * (size_t)(n + 1)), *where = malloc(sizeof(int) * (size_t)(n + 1));
    int *order = malloc(sizeof(int) * (size_t)(nnz + 1)), *start = calloc((size_t)n + 1, sizeof(int));
    double *Ax = malloc(sizeof(double) * (size_t)(nnz + 1));
    klu_symbolic *sym = NULL;
    klu_numeric *num = NULL;
    klu_common common;
    if (!Ap || !Ai || !seen || !where || !order || !start || !Ax) goto done;
    /* bucket the triplets by column, then merge duplicate rows within each column */
    for (int k = 0; k < nnz; k++) start[tj[k] + 1]++;
    for (int j = 0; j < n; j++) start[j + 1] += start[j];
    {
        int *fill = calloc((size_t)n + 1, sizeof(int));
        if (!fill) goto done;
        for (int k = 0; k < nnz; k++) order[start[tj[k]] + fill[tj[k]]++] = k;
        free(fill);
    }
    for (int i = 0; i < n; i++) seen[i] = -1;
    int p = 0;
    for (int j = 0; j < n; j++) {
        Ap[j] = p;
        for (int q = start[j]; q < start[j + 1]; q++) {
            int k = order[q], i = ti[k];
            if (seen[i] == j) { Ax[where[i]] += tx[k]; continue; }
            seen[i] = j;
            where[i] = p;
            Ai[p] = i;
            Ax[p] = tx[k];
            p++;
        }
    }
    Ap[n] = p;
    klu_defaults(&common);
    sym = klu_analyze(n, Ap, Ai, &common);
    if (!sym) goto done;
    num = klu_factor(Ap, Ai, Ax, sym, &common);
    if (!num || common.status != KLU_OK) goto done;
    klu_rcond(sym, num, &common);
    if (common.rcond < 1e-14) goto done;
    if (!klu_solve(sym, num, n, 1, b, &common)) goto done;
    rc = 0;
done:
    if (num) klu_free_numeric(&num, &common);
    if (sym) klu_free_symbolic(&sym, &common);
    free(Ap); free(Ai); free(seen); free(where); free(order); free(start); free(Ax);
    return rc;
}

/* Symmetric KKT entries: A(row, col) and A(col, row). */
static int tsym(triplets *t, int row, int col, double x)
{
    if (x == 0.0) return 0;
    return tpush(t, row, col, x) || tpush(t, col, row, x);
}

/* Names of the constraints of the rows, for messages. */
static void name_con(const dae_data *d, const dae_con *c, char *buf, size_t n)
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

static void list_constraints(const dae_data *d, char *buf, size_t n)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int c = 0; c < d->ncon + d->niccon && used + 40 < n; c++) {
        const dae_con *k = c < d->ncon ? &d->con[c] : &d->iccon[c - d->ncon];
        char one[64];
        name_con(d, k, one, sizeof one);
        used += (size_t)snprintf(buf + used, n - used, "%s%s", used ? ", " : "", one);
    }
    if (!buf[0]) snprintf(buf, n, "(no constraints)");
}

static const dae_con *con_at(const dae_data *d, int c)
{
    return c < d->ncon ? &d->con[c] : &d->iccon[c - d->ncon];
}

/* Adds the Φ_p rows of constraint row `row` (of con k) at KKT row `krow`, columns = positions. */
static int add_phiq(triplets *t, const dae_data *d, const dae_con *k, int row, int krow)
{
    const double *P = d->Phi_q + 14 * row;
    int bodies[2] = { k->bi, k->bj };
    for (int side = 0; side < 2; side++) {
        const dae_body_slot *s = &d->slot[bodies[side]];
        if (s->pos < 0) continue;
        for (int a = 0; a < 3 + s->nq; a++)
            if (tsym(t, krow, s->pos + a, P[7 * side + a])) return -1;
    }
    for (int q = k->term0; q < k->term0 + k->nterms; q++) {   /* coordinate terms of the row */
        const dae_term *tm = &d->term[q];
        int tb[2] = { tm->bi, tm->bj };
        for (int side = 0; side < 2; side++) {
            const dae_body_slot *s = &d->slot[tb[side]];
            if (s->pos < 0) continue;
            for (int a = 0; a < 3 + s->nq; a++)
                if (tsym(t, krow, s->pos + a, tm->Phi_q[7 * side + a])) return -1;
        }
    }
    return 0;
}

static int add_g_piece(triplets *t, const dae_data *d, int bi, int bj, const double *G, int krow, double scale)
{
    int bodies[2] = { bi, bj };
    for (int side = 0; side < 2; side++) {
        const dae_body_slot *s = &d->slot[bodies[side]];
        if (s->vel < 0) continue;
        for (int a = 0; a < (s->nq ? 6 : 3); a++) {
            double g = G[6 * side + a];
            if (g == 0.0) continue;
            if (tpush(t, krow, s->vel - d->off_vel + a, g)) return -1;
            if (tpush(t, s->vel - d->off_vel + a, krow, scale * g)) return -1;
        }
    }
    return 0;
}

/* The G row `row` of con k (and of its coordinate terms) at KKT row krow, Gᵀ·scale in its column. */
static int add_g(triplets *t, const dae_data *d, const dae_con *k, int row, int krow, double scale)
{
    if (add_g_piece(t, d, k->bi, k->bj, d->G + 12 * row, krow, scale)) return -1;
    for (int q = k->term0; q < k->term0 + k->nterms; q++)
        if (add_g_piece(t, d, d->term[q].bi, d->term[q].bj, d->term[q].G, krow, scale)) return -1;
    return 0;
}

/* ---- PART EXACT= on rotations (PSI, THETA, PHI) ----
 * The 3-1-3 angles of the part's BCS in ground, A_bcs = A(q/|q|) C_bcs.  An EXACT angle is held
 * at its design value like an EXACT translation, by a weight of EXACT_WEIGHT on it in the least
 * change objective: ½ w (h(q) − h0)² linearised, i.e. w a aᵀ added to the q block and
 * w a (h0 − h) to its right-hand side, a = ∂h/∂q by central differences.  Near θ = 0 (or π) ψ
 * and φ are not separately defined, only the turn about ground z; there EXACT=PSI or PHI holds
 * that turn, atan2(A21, A11), which is the physical meaning of either at θ = 0. */
static const double EXACT_WEIGHT = 1e8;

static double exact_angle(const model_body *body, const double q_in[4], int bit)
{
    double q[4], n = sqrt(q_in[0] * q_in[0] + q_in[1] * q_in[1] + q_in[2] * q_in[2] + q_in[3] * q_in[3]);
    for (int a = 0; a < 4; a++) q[a] = q_in[a] / n;
    double A[9], B[9], psi, theta, phi;
    quat_to_mat(q, A);
    mat3_mul(A, body->bcs_C, B);
    euler313_from_mat(B, &psi, &theta, &phi);
    if (bit == MODEL_EXACT_THETA) return theta;
    if (fabs(sin(theta)) < 1e-3) return atan2(B[3], B[0]);
    return bit == MODEL_EXACT_PSI ? psi : phi;
}

static int add_exact_rotations(triplets *t, const dae_data *d, const double *y, const double *p0, double *rhs)
{
    static const unsigned bits[3] = { MODEL_EXACT_PSI, MODEL_EXACT_THETA, MODEL_EXACT_PHI };
    const adm_model *m = d->m;
    for (int b = 0; b < m->nbodies; b++) {
        const dae_body_slot *s = &d->slot[b];
        const model_body *body = &m->bodies[b];
        if (!s->nq || !(body->exact & (MODEL_EXACT_PSI | MODEL_EXACT_THETA | MODEL_EXACT_PHI))) continue;
        const double *q = y + s->pos + 3;
        for (int k = 0; k < 3; k++) {
            if (!(body->exact & bits[k])) continue;
            double a[4], qp[4];
            const double h = 1e-7;
            for (int c = 0; c < 4; c++) {
                memcpy(qp, q, sizeof qp);
                qp[c] = q[c] + h;
                double fp = exact_angle(body, qp, (int)bits[k]);
                qp[c] = q[c] - h;
                double fm = exact_angle(body, qp, (int)bits[k]);
                a[c] = remainder(fp - fm, 6.28318530717958647692) / (2 * h);
            }
            double miss = remainder(exact_angle(body, p0 + s->pos + 3, (int)bits[k])
                                    - exact_angle(body, q, (int)bits[k]), 6.28318530717958647692);
            for (int r = 0; r < 4; r++) {
                rhs[s->pos + 3 + r] += EXACT_WEIGHT * a[r] * miss;
                for (int c = 0; c < 4; c++)
                    if (tpush(t, s->pos + 3 + r, s->pos + 3 + c, EXACT_WEIGHT * a[r] * a[c])) return -1;
            }
        }
    }
    return 0;
}

static int position_analysis(dae_data *d, double t0, double *y, char *err, size_t errlen)
{
    const adm_model *m = d->m;
    int np = d->npos, nc = d->nrows + d->nicrows, nk = np + nc + d->nnorm;
    if (nk == 0) return 0;        /* nothing moves (a model of DIFFs only) */
    double *p0 = malloc(sizeof(double) * (size_t)np), *rhs = malloc(sizeof(double) * (size_t)nk);
    double *w = malloc(sizeof(double) * (size_t)np);
    triplets t = { 0 };
    int rc = -1;
    if (!p0 || !rhs || !w) { snprintf(err, errlen, "out of memory"); goto done; }
    memcpy(p0, y, sizeof(double) * (size_t)np);
    for (int k = 0; k < np; k++) w[k] = 1.0;
    for (int b = 0; b < m->nbodies; b++) {          /* EXACT translations stay put (rotations: add_exact_rotations) */
        const dae_body_slot *s = &d->slot[b];
        if (s->pos < 0) continue;
        for (int a = 0; a < 3; a++)
            if (m->bodies[b].exact & (1u << a)) w[s->pos + a] = 1e8;
    }
    /* The constraint residuals are differences of positions, so round-off limits them to a few
       ulp of the largest coordinate: a car 8 m down the road in a millimetre deck (x = 8000)
       cannot get its joints below about 1e-12 mm.  The tolerance is 1e-12 model length units
       near the origin and that many ulp of the coordinates beyond. */
    double reach = 1.0;
    for (int b = 0; b < m->nbodies; b++)
        if (d->slot[b].pos >= 0)
            for (int a = 0; a < 3; a++) reach = fmax(reach, fabs(y[d->slot[b].pos + a]));
    double tol = 1e-12 * reach;
    double worst = 0.0;
    int worst_con = -1;
    for (int it = 0; it < 60; it++) {
        dae_state_kinematics(d, t0, y, NULL);
        if (dae_stage_constraints(d, 1)) { snprintf(err, errlen, "%s", d->err); goto done; }
        worst = 0.0;
        worst_con = -1;
        for (int c = 0; c < d->ncon + d->niccon; c++) {
            const dae_con *k = con_at(d, c);
            for (int r = k->row; r < k->row + k->nrows; r++)
                if (d->row_active[r] && fabs(d->phi[r]) > worst) { worst = fabs(d->phi[r]); worst_con = c; }
        }
        double wn = 0.0;
        for (int b = 0; b < m->nbodies; b++)
            if (d->slot[b].norm >= 0) {
                const double *q = y + d->slot[b].pos + 3;
                wn = fmax(wn, fabs(0.5 * (vec3_dot(q + 1, q + 1) + q[0] * q[0] - 1.0)));
            }
        if (worst < tol && wn < 1e-14 && it > 0) { rc = 0; goto done; }
        t.n = 0;
        for (int k = 0; k < np; k++) {
            if (tpush(&t, k, k, w[k])) goto oom;
            rhs[k] = w[k] * (p0[k] - y[k]);
        }
        if (add_exact_rotations(&t, d, y, p0, rhs)) goto oom;
        for (int c = 0; c < d->ncon + d->niccon; c++) {
            const dae_con *k = con_at(d, c);
            for (int r = k->row; r < k->row + k->nrows; r++) {
                rhs[np + r] = 0.0;
                if (!d->row_active[r] || k->velocity_only) {   /* no position-level equation */
                    if (tpush(&t, np + r, np + r, 1.0)) goto oom;
                    continue;
                }
                if (add_phiq(&t, d, k, r, np + r)) goto oom;
                rhs[np + r] = -d->phi[r];
            }
        }
        int nr = np + nc;
        for (int b = 0; b < m->nbodies; b++) {
            const dae_body_slot *s = &d->slot[b];
            if (s->norm < 0) continue;
            const double *q = y + s->pos + 3;
            for (int a = 0; a < 4; a++)
                if (tsym(&t, nr, s->pos + 3 + a, q[a])) goto oom;
            rhs[nr] = -0.5 * (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0);
            nr++;
        }
        for (int k = np + nc; k < nk; k++) tpush(&t, k, k, 0.0);
        for (int k = np; k < np + nc; k++) tpush(&t, k, k, 0.0);
        if (dae_sparse_solve(nk, t.n, t.i, t.j, t.x, rhs)) {
            char names[200];
            list_constraints(d, names, sizeof names);
            snprintf(err, errlen, "position analysis at time %g: the constraint Jacobian is singular "
                     "(redundant or conflicting constraints among %s)", t0, names);
            goto done;
        }
        double smax = 0.0;
        for (int k = 0; k < np; k++) smax = fmax(smax, fabs(rhs[k]));
        double damp = smax > 1.0 ? 1.0 / smax : 1.0;   /* at most a unit step per iteration */
        for (int k = 0; k < np; k++) y[k] += damp * rhs[k];
    }
    {
        char one[64] = "a quaternion norm";
        if (worst_con >= 0) name_con(d, con_at(d, worst_con), one, sizeof one);
        snprintf(err, errlen, "position analysis at time %g failed to assemble the model: %s is "
                 "violated by %.3g after 60 iterations", t0, one, worst);
    }
    goto done;
oom:
    snprintf(err, errlen, "out of memory");
done:
    free(p0); free(rhs); free(w); tfree(&t);
    return rc;
}

/* target: the velocities to stay closest to (the layout of y's velocities, equal weights), or
   NULL for the PART initial velocities of the model (given components weigh 1e4). */
static int velocity_analysis(dae_data *d, double t0, double *y, const double *target, char *err, size_t errlen)
{
    const adm_model *m = d->m;
    int nv = d->nvel, nc = d->nrows + d->nicrows, nk = nv + nc;
    if (nk == 0) return 0;
    double *rhs = malloc(sizeof(double) * (size_t)nk);
    triplets t = { 0 };
    int rc = -1;
    if (!rhs) { snprintf(err, errlen, "out of memory"); return -1; }
    dae_state_kinematics(d, t0, y, NULL);
    if (dae_stage_constraints(d, 1)) { snprintf(err, errlen, "%s", d->err); goto done; }
    for (int b = 0; b < m->nbodies; b++) {
        const dae_body_slot *s = &d->slot[b];
        const model_body *body = &m->bodies[b];
        if (s->vel < 0) continue;
        int o = s->vel - d->off_vel;
        for (int a = 0; a < (s->nq ? 6 : 3); a++) {
            unsigned given = a < 3 ? body->v_given : body->w_given;
            double wt = target ? 1.0 : given ? 1e4 : 1.0;
            if (tpush(&t, o + a, o + a, wt)) goto oom;
            rhs[o + a] = wt * (target ? target[o + a] : a < 3 ? body->v0[a] : body->w0[a - 3]);
        }
    }
    for (int c = 0; c < d->ncon + d->niccon; c++) {
        const dae_con *k = con_at(d, c);
        for (int r = k->row; r < k->row + k->nrows; r++) {
            if ((k->kind == DAE_CON_JOINT_IC && !k->ic_has_vel) || !d->row_active[r]) {
                if (tpush(&t, nv + r, nv + r, 1.0)) goto oom;   /* row unused: κ = 0 */
                rhs[nv + r] = 0.0;
                continue;
            }
            if (add_g(&t, d, k, r, nv + r, 1.0)) goto oom;
            tpush(&t, nv + r, nv + r, 0.0);
            rhs[nv + r] = d->nu[r];
        }
    }
    if (dae_sparse_solve(nk, t.n, t.i, t.j, t.x, rhs)) {
        char names[200];
        list_constraints(d, names, sizeof names);
        snprintf(err, errlen, "velocity analysis at time %g: singular constraint Jacobian "
                 "(redundant or conflicting constraints among %s)", t0, names);
        goto done;
    }
    memcpy(y + d->off_vel, rhs, sizeof(double) * (size_t)nv);
    rc = 0;
    goto done;
oom:
    snprintf(err, errlen, "out of memory");
done:
    free(rhs); tfree(&t);
    return rc;
}

int dae_acceleration_analysis(dae_data *d, double t0, double *y, double *yp, char *err, size_t errlen)
{
    const adm_model *m = d->m;
    int nv = d->nvel, nc = d->nrows, nk = nv + nc;
    double ucf = m->ucf;
    double *rhs = malloc(sizeof(double) * (size_t)(nk > 0 ? nk : 1));
    triplets t = { 0 };
    int rc = -1;
    if (!rhs) { snprintf(err, errlen, "out of memory"); return -1; }
    dae_state_kinematics(d, t0, y, NULL);
    if (dae_stage_constraints(d, 0)) { snprintf(err, errlen, "%s", d->err); goto done; }
    /* user states next: the forces read VARVAL, DIF1 and the loop variables */
    if (dae_states_solve(d, t0, y, yp, err, errlen)) goto done;
    if (dae_stage_forces(d)) { snprintf(err, errlen, "%s", d->err); goto done; }
    /* Forces that read reactions (JOINT(), FX… in an expression) make the system implicit in
       λ: fixed-point iteration, forces at the last λ → solve → λ, until λ settles.  It
       converges when the reaction-dependent forces change the reactions less than they are
       changed by them (|∂Q/∂λ| < 1 in effect, e.g. any friction coefficient below 1 on a
       joint whose friction does not load its own normal reaction); the matrix is the same
       every time, only the force terms of the right-hand side move. */
    int iterate = dae_forces_use_reactions(d);
    for (int iter = 0;; iter++) {
        tfree(&t);
        for (int b = 0; b < m->nbodies; b++) {
            const dae_body_slot *s = &d->slot[b];
            const model_body *body = &m->bodies[b];
            if (s->vel < 0) continue;
            int o = s->vel - d->off_vel;
            const double *F = d->force + 6 * b;
            for (int a = 0; a < 3; a++) {
                if (tpush(&t, o + a, o + a, body->mass)) goto oom;
                rhs[o + a] = body->mass * m->gravity[a] + ucf * F[a];
            }
            if (!s->nq) continue;
            const double *w = d->twist[b].w;
            double Jw[3], gyro[3];
            mat3_vec(body->inertia, w, Jw);
            vec3_cross(w, Jw, gyro);
            for (int a = 0; a < 3; a++) {
                for (int c = 0; c < 3; c++)
                    if (body->inertia[3 * a + c] != 0.0 && tpush(&t, o + 3 + a, o + 3 + c, body->inertia[3 * a + c]))
                        goto oom;
                if (tpush(&t, o + 3 + a, o + 3 + a, 0.0)) goto oom;
                rhs[o + 3 + a] = ucf * F[3 + a] - gyro[a];
            }
        }
        for (int c = 0; c < d->ncon; c++) {
            const dae_con *k = &d->con[c];
            for (int r = k->row; r < k->row + k->nrows; r++) {
                if (!d->row_active[r]) {
                    if (tpush(&t, nv + r, nv + r, 1.0)) goto oom;
                    rhs[nv + r] = 0.0;
                    continue;
                }
                if (add_g(&t, d, k, r, nv + r, ucf)) goto oom;
                tpush(&t, nv + r, nv + r, 0.0);
                rhs[nv + r] = d->gamma[r];
            }
        }
        if (nk > 0 && dae_sparse_solve_cached(&d->acc_cache, nk, t.n, t.i, t.j, t.x, rhs)) {
            char names[200];
            list_constraints(d, names, sizeof names);
            snprintf(err, errlen, "acceleration/force analysis at time %g: singular system (a massless "
                     "part with free degrees of freedom, or redundant constraints among %s)", t0, names);
            goto done;
        }
        if (!iterate) break;
        double change = 0.0, size = 0.0;
        for (int r = 0; r < nc; r++) {
            double lam = rhs[nv + r] / d->mult_scale;
            change = fmax(change, fabs(lam - y[d->off_lam + r]));
            size = fmax(size, fabs(lam));
            y[d->off_lam + r] = lam;
        }
        if (change <= 1e-12 * (1.0 + size)) break;
        if (iter >= 100) {
            snprintf(err, errlen, "acceleration/force analysis at time %g: the forces that read joint "
                     "reactions and the reactions did not settle in 100 fixed-point iterations (a force "
                     "that grows faster than the reaction it reads, e.g. a friction coefficient above 1)", t0);
            goto done;
        }
        if (dae_stage_forces(d)) { snprintf(err, errlen, "%s", d->err); goto done; }
    }
    /* the DIFF derivatives stay as dae_states_solve left them */
    memset(yp, 0, sizeof(double) * (size_t)d->off_diff);
    memset(yp + d->off_lam, 0, sizeof(double) * (size_t)(d->n - d->off_lam));
    memcpy(yp + d->off_vel, rhs, sizeof(double) * (size_t)nv);
    for (int r = 0; r < nc; r++) {
        y[d->off_lam + r] = rhs[nv + r] / d->mult_scale;
        y[d->off_mu + r] = 0.0;
    }
    for (int b = 0; b < m->nbodies; b++) {
        const dae_body_slot *s = &d->slot[b];
        if (s->pos < 0) continue;
        for (int a = 0; a < 3; a++) yp[s->pos + a] = y[s->vel + a];
        if (!s->nq) continue;
        const double *w = y + s->vel + 3;
        double w4[4] = { 0, w[0], w[1], w[2] }, qw[4];
        quat_mul(y + s->pos + 3, w4, qw);
        for (int a = 0; a < 4; a++) yp[s->pos + 3 + a] = 0.5 * qw[a];
        y[s->norm] = 0.0;
    }
    /* A DIFF or loop variable that reads an acceleration measure: solve again with the
       accelerations just found (exact for the DIFFs; a force that depends on such a state
       through an acceleration is one pass behind at this instant only). */
    if (d->states && d->states->reads_accel) {
        dae_state_kinematics(d, t0, y, yp);
        if (dae_states_solve(d, t0, y, yp, err, errlen)) goto done;
    }
    rc = 0;
    goto done;
oom:
    snprintf(err, errlen, "out of memory");
done:
    free(rhs); tfree(&t);
    return rc;
}

/* Redundant constraint rows (SuiteSparseQR on G at the design pose, solver/rank.h): the later
 * rows of a dependent set are removed, and said so, as Adams does. */
static int remove_redundant(dae_data *d, double t0, const double *y, char *err, size_t errlen)
{
    int nr = d->nrows;
    if (nr == 0) return 0;
    dae_state_kinematics(d, t0, y, NULL);
    if (dae_stage_constraints(d, 0)) { snprintf(err, errlen, "%s", d->err); return -1; }
    /* one two-body term per row (its own G) plus the coordinate terms of multi-body rows */
    int nt = nr + d->nterm;
    int *trow = malloc(sizeof(int) * (size_t)nt), *bi = malloc(sizeof(int) * (size_t)nt);
    int *bj = malloc(sizeof(int) * (size_t)nt);
    double *G = malloc(sizeof(double) * 12 * (size_t)nt);
    unsigned char *keep = malloc((size_t)nr);
    int rank = 0, rc = -1;
    if (!trow || !bi || !bj || !G || !keep) { snprintf(err, errlen, "out of memory"); goto done; }
    for (int c = 0; c < d->ncon; c++)
        for (int r = d->con[c].row; r < d->con[c].row + d->con[c].nrows; r++) {
            trow[r] = r;
            bi[r] = d->con[c].bi - 1;      /* rank.h numbers moving bodies from 0, ground = -1 */
            bj[r] = d->con[c].bj - 1;
        }
    memcpy(G, d->G, sizeof(double) * 12 * (size_t)nr);
    for (int q = 0; q < d->nterm; q++) {
        trow[nr + q] = d->term[q].row;
        bi[nr + q] = d->term[q].bi - 1;
        bj[nr + q] = d->term[q].bj - 1;
        memcpy(G + 12 * (size_t)(nr + q), d->term[q].G, 12 * sizeof(double));
        if (d->con[d->term[q].con].held) memset(G + 12 * (size_t)(nr + q), 0, 12 * sizeof(double));
    }
    /* rows of deactivated elements (held) take no part: zero rows are dependent on anything */
    for (int c = 0; c < d->ncon; c++)
        if (d->con[c].held) memset(G + 12 * d->con[c].row, 0, sizeof(double) * 12 * (size_t)d->con[c].nrows);
    if (rank_constraint_terms(nr, nt, trow, bi, bj, G, d->m->nbodies - 1, 1e-6, keep, &rank) != RANK_OK) {
        snprintf(err, errlen, "redundant-constraint analysis (SuiteSparseQR) failed");
        goto done;
    }
    for (int c = 0; c < d->ncon; c++) {
        const dae_con *k = &d->con[c];
        for (int r = k->row; r < k->row + k->nrows; r++) {
            d->row_active[r] = (unsigned char)(keep[r] && !k->held);
            if (keep[r] || k->held) continue;
            d->nremoved++;
            if (d->log) {
                char name[64];
                name_con(d, k, name, sizeof name);
                fprintf(d->log, "admrun: %s: constraint equation %d of %d is redundant and was removed\n",
                        name, r - k->row + 1, k->nrows);
            }
        }
    }
    if (d->log && d->nremoved)
        fprintf(d->log, "admrun: %d redundant constraint equation(s) removed; %d degrees of freedom\n",
                d->nremoved, d->npos - d->nnorm - rank);
    rc = 0;
done:
    free(trow); free(bi); free(bj); free(G); free(keep);
    return rc;
}

int dae_redundancy_again(dae_data *d, double t, const double *y, char *err, size_t errlen)
{
    d->nremoved = 0;
    if (d->log)
        fprintf(d->log, "admrun: constraints activated or deactivated: redundancy analysis again at "
                "time %g\n", t);
    if (remove_redundant(d, t, y, err, errlen)) return -1;
    if (d->log && d->nremoved == 0 && d->nrows > 0)
        fprintf(d->log, "admrun: no redundant constraint equations now\n");
    return 0;
}

/* A removed equation was dependent on the kept ones at the design pose only: two MOTIONs on one
 * joint agree at t0 and part afterwards.  It must keep holding to about the accuracy of the kept
 * equations (which hold to the integrator's Newton tolerance, not exactly), else the model is
 * over-constrained and the run stops, as Adams does, naming the element. */
int dae_check_removed_rows(const dae_data *d, double t, const char *analysis, char *err, size_t errlen)
{
    double kept_violation = 0.0;
    for (int r = 0; r < d->nrows; r++)
        if (d->row_active[r] && fabs(d->phi[r]) > kept_violation) kept_violation = fabs(d->phi[r]);
    double tol = 10.0 * kept_violation > 1e-6 ? 10.0 * kept_violation : 1e-6;
    for (int c = 0; c < d->ncon; c++)
        for (int r = d->con[c].row; r < d->con[c].row + d->con[c].nrows; r++)
            if (!d->row_active[r] && !d->con[c].held && fabs(d->phi[r]) > tol) {
                char name[64];
                name_con(d, &d->con[c], name, sizeof name);
                snprintf(err, errlen, "%s at time %g: %s is redundant but inconsistent "
                         "with the other constraints (equation %d violated by %.3g)", analysis, t, name,
                         r - d->con[c].row + 1, d->phi[r]);
                return -1;
            }
    return 0;
}

int dae_initial_conditions(dae_data *d, double t0, double *y, double *yp, char *err, size_t errlen)
{
    if (remove_redundant(d, t0, y, err, errlen)) return -1;
    if (position_analysis(d, t0, y, err, errlen)) return -1;
    /* a removed (redundant) equation must still hold at the assembled pose, else it conflicts */
    dae_state_kinematics(d, t0, y, NULL);
    if (dae_stage_constraints(d, 0)) { snprintf(err, errlen, "%s", d->err); return -1; }
    if (dae_check_removed_rows(d, t0, "position analysis", err, errlen)) return -1;
    dae_state_kinematics(d, t0, y, NULL);
    dae_state_commit_angles(d);
    if (velocity_analysis(d, t0, y, NULL, err, errlen)) return -1;
    dae_states_guess_rates(d, yp);   /* DIFF derivatives: IC's second value as the first guess */
    if (dae_acceleration_analysis(d, t0, y, yp, err, errlen)) return -1;
    return 0;
}

int dae_assemble(dae_data *d, double t0, double *y, char *err, size_t errlen)
{
    if (remove_redundant(d, t0, y, err, errlen)) return -1;
    if (position_analysis(d, t0, y, err, errlen)) return -1;
    dae_state_kinematics(d, t0, y, NULL);
    if (dae_stage_constraints(d, 0)) { snprintf(err, errlen, "%s", d->err); return -1; }
    if (dae_check_removed_rows(d, t0, "position analysis", err, errlen)) return -1;
    dae_state_commit_angles(d);
    return 0;
}

int dae_restart_conditions(dae_data *d, double t, double *y, double *yp, int model_velocities,
                           char *err, size_t errlen)
{
    /* the joint IC rows belong to t0 only: left out (the loops stop at ncon, the systems at nrows) */
    int niccon = d->niccon, nicrows = d->nicrows;
    d->niccon = d->nicrows = 0;
    double *v = malloc(sizeof(double) * (size_t)(d->nvel > 0 ? d->nvel : 1));
    int rc = -1;
    if (!v) { snprintf(err, errlen, "out of memory"); goto done; }
    memcpy(v, y + d->off_vel, sizeof(double) * (size_t)d->nvel);
    if (position_analysis(d, t, y, err, errlen)) goto done;
    dae_state_kinematics(d, t, y, NULL);
    dae_state_commit_angles(d);
    if (velocity_analysis(d, t, y, model_velocities ? NULL : v, err, errlen)) goto done;
    if (dae_acceleration_analysis(d, t, y, yp, err, errlen)) goto done;
    rc = 0;
done:
    free(v);
    d->niccon = niccon;
    d->nicrows = nicrows;
    return rc;
}
