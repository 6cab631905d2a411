/* The residual of the GGL equations of motion (equations in solver/residual.h).  This is the
 * one function that runs a residual evaluation, stage by stage, in order. */
#include "solver/residual.h"

#include <string.h>

#include "solver/dae_states.h"
#include "solver/residual_split.h"
#include "solver/rotation.h"

/* While the Newton matrix is differenced: the share of piece p on one side, as added to r
 * (G λ on the velocity rows, then Φ_q μ on the position rows; solver/residual_split.h). */
static void record_piece(const dae_data *d, int p, int side, const dae_body_slot *s, const double *Gs,
                         const double *Ps, double lam, double mu)
{
    int off = d->split->piece_off[2 * p + side];
    if (off < 0) return;
    double *v = d->split->val + off;
    int nv = s->nq ? 6 : 3;
    for (int a = 0; a < nv; a++) v[a] = Gs[a] * lam;
    for (int a = 0; a < 3 + s->nq; a++) v[nv + a] = Ps[a] * mu;
}

/* Adds Gᵀλ and Φ_qᵀμ of one two-body piece p (6 + 7 columns per side) to the rows of its
 * bodies. */
static void add_piece(const dae_data *d, int p, int bi, int bj, const double *G, const double *P,
                      double lam, double mu, double *r)
{
    const dae_body_slot *s[2] = { &d->slot[bi], &d->slot[bj] };
    for (int side = 0; side < 2; side++) {
        if (s[side]->pos < 0) continue;
        const double *Gs = G + 6 * side, *Ps = P + 7 * side;
        for (int a = 0; a < 3; a++) {
            r[s[side]->vel + a] += Gs[a] * lam;
            r[s[side]->pos + a] += Ps[a] * mu;
        }
        if (s[side]->nq)
            for (int a = 0; a < 3; a++) r[s[side]->vel + 3 + a] += Gs[3 + a] * lam;
        for (int a = 0; a < s[side]->nq; a++) r[s[side]->pos + 3 + a] += Ps[3 + a] * mu;
        if (d->split) record_piece(d, p, side, s[side], Gs, Ps, lam, mu);
    }
}

/* Adds Σ G_kᵀ λ_k and Σ Φ_q,kᵀ μ_k of every constraint row (and of its coordinate terms) to the
 * rows of its bodies. */
static void add_constraint_terms(const dae_data *d, const double *y, double *r)
{
    double ucf = d->m->ucf, S = d->mult_scale;
    for (int c = 0; c < d->ncon; c++) {
        const dae_con *k = &d->con[c];
        for (int row = k->row; row < k->row + k->nrows; row++) {
            if (!d->row_active[row]) continue;
            double lam = S * ucf * y[d->off_lam + row], mu = S * y[d->off_mu + row];
            add_piece(d, row, k->bi, k->bj, d->G + 12 * row, d->Phi_q + 14 * row, lam, mu, r);
        }
    }
    for (int k = 0; k < d->nterm; k++) {
        const dae_term *t = &d->term[k];
        if (!d->row_active[t->row]) continue;
        double lam = S * ucf * y[d->off_lam + t->row], mu = S * y[d->off_mu + t->row];
        add_piece(d, d->nrows + k, t->bi, t->bj, t->G, t->Phi_q, lam, mu, r);
    }
}

/* Kinematic and dynamic rows of every moving body (without the constraint terms). */
static void body_rows(const dae_data *d, const double *y, const double *yp, double *r)
{
    const adm_model *m = d->m;
    const double *g = m->gravity;
    double ucf = m->ucf;
    for (int b = 0; b < m->nbodies; b++) {
        const dae_body_slot *s = &d->slot[b];
        if (s->pos < 0) continue;
        const model_body *body = &m->bodies[b];
        const double *F = d->force + 6 * b, *acc = d->acc + 6 * b;
        double *own = d->split && d->split->own_off[b] >= 0 ? d->split->val + d->split->own_off[b] : NULL;
        int np = 3 + s->nq;
        for (int a = 0; a < 3; a++) {
            double inertial = body->mass * (acc[a] - g[a]);
            r[s->pos + a] = yp[s->pos + a] - y[s->vel + a];
            r[s->vel + a] = inertial - ucf * F[a];
            if (own) { own[a] = r[s->pos + a]; own[np + a] = inertial; }
        }
        if (!s->nq) continue;
        const double *q = y + s->pos + 3, *w = y + s->vel + 3;
        double w4[4] = { 0, w[0], w[1], w[2] }, qw[4];
        quat_mul(q, w4, qw);
        double mun = d->mult_scale * y[s->norm];
        for (int a = 0; a < 4; a++) r[s->pos + 3 + a] = yp[s->pos + 3 + a] - 0.5 * qw[a] + q[a] * mun;
        double Jw[3], Jwd[3], gyro[3];
        mat3_vec(body->inertia, w, Jw);
        mat3_vec(body->inertia, acc + 3, Jwd);
        vec3_cross(w, Jw, gyro);
        for (int a = 0; a < 3; a++) r[s->vel + 3 + a] = Jwd[a] + gyro[a] - ucf * F[3 + a];
        if (own) {    /* the body's own terms, for the Jacobian's split differences */
            for (int a = 0; a < 4; a++) own[3 + a] = r[s->pos + 3 + a];
            for (int a = 0; a < 3; a++) own[np + 3 + a] = Jwd[a] + gyro[a];
        }
        r[s->norm] = 0.5 * (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0);
    }
}

/* Velocity- and position-level constraint rows. */
static void constraint_equations(const dae_data *d, const double *y, double *r)
{
    for (int c = 0; c < d->ncon; c++) {
        const dae_con *k = &d->con[c];
        const body_twist *ti = &d->twist[k->bi], *tj = &d->twist[k->bj];
        double V[12];
        memcpy(V, ti->v, 3 * sizeof(double)); memcpy(V + 3, ti->w, 3 * sizeof(double));
        memcpy(V + 6, tj->v, 3 * sizeof(double)); memcpy(V + 9, tj->w, 3 * sizeof(double));
        for (int row = k->row; row < k->row + k->nrows; row++) {
            const double *G = d->G + 12 * row;
            double gv = 0.0;
            for (int a = 0; a < 12; a++) gv += G[a] * V[a];
            if (d->row_active[row]) {
                r[d->off_lam + row] = gv - d->nu[row];
                r[d->off_mu + row] = k->velocity_only ? y[d->off_mu + row] : d->phi[row];
            } else {                         /* a redundant row: its multipliers stay 0 */
                r[d->off_lam + row] = y[d->off_lam + row];
                r[d->off_mu + row] = y[d->off_mu + row];
            }
        }
    }
    for (int k = 0; k < d->nterm; k++) {     /* coordinate terms add their G V to their row */
        const dae_term *t = &d->term[k];
        if (!d->row_active[t->row]) continue;
        const body_twist *ti = &d->twist[t->bi], *tj = &d->twist[t->bj];
        double gv = 0.0;
        for (int a = 0; a < 3; a++)
            gv += t->G[a] * ti->v[a] + t->G[3 + a] * ti->w[a] + t->G[6 + a] * tj->v[a] + t->G[9 + a] * tj->w[a];
        r[d->off_lam + t->row] += gv;
    }
}

int dae_residual(dae_data *d, double t, const double *y, const double *yp, double *r)
{
    dae_state_kinematics(d, t, y, yp);        /* 1. body and marker kinematics */
    if (dae_stage_constraints(d, 0)) return 1;/* 2. Φ, G, Φ_q, ν of every constraint row (they
                                                    need only kinematics and time) */
    if (dae_stage_variables(d, y, yp)) return 1;  /*  VARIABLE values, DIF/DIF1 bound to (y, ẏ) */
    int fs = dae_stage_forces(d);             /* 3. applied forces (gravity is in step 4); with
                                                    G known they may read reactions from y's λ */
    if (fs) return fs < 0 ? -1 : 1;           /*    < 0: a user routine stopped the run */
    body_rows(d, y, yp, r);                   /* 4. assembly: equations of motion */
    add_constraint_terms(d, y, r);            /*    reactions and GGL stabilisation */
    constraint_equations(d, y, r);                  /*    G V = ν, Φ = 0 (norm rows in body_rows) */
    if (dae_state_rows(d, r)) return 1;       /*    DIFF equations, VARIABLE loops */
    return 0;
}
