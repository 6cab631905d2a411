/* The element-split colouring and fill of the Newton matrix (design in solver/jacobian.c's
 * header, solver/jacobian.h and solver/residual_split.h).
 *
 * What is recorded, and what each share depends on.  Every row of a split body is the sum of
 * recorded shares: the body's own terms (its own 13 columns and its norm multiplier), one per
 * applied force element on it, one per constraint piece on it.  A force element's share
 * depends on the bodies of its I, J (JFLOAT) and RM markers and of the markers its expressions
 * name, and on the user-state columns its expressions reach through VARVAL, DIF, ARYVAL (the
 * closure dae_states_pattern uses for the same rows); an STI tire's share on every user-state
 * entry of the row (tire/sti.h sti_pattern: its DIFFs, scale variables).  An element that reads
 * other elements' forces or reactions (JOINT(), SFORCE(), FX …), or is computed by a user
 * routine, has a dependency set this file does not reconstruct: the bodies it acts on are not
 * split at all (their rows keep the whole pattern row, differenced as in the plain colouring).
 * A constraint row's piece on a body (G_kᵀ λ_k, Φ_q,kᵀ μ_k) depends on the positions of the
 * bodies of that row (all of its coordinate terms' bodies for a COUPLER or GCON; their
 * velocities too for a GCON, whose G may depend on them) and on λ_k resp. μ_k.  These are the
 * dependencies the pattern of solver/jacobian.c is built from, so the split reaches the entries
 * the plain colouring differences.  A pattern entry of a split row that no share would reach
 * goes to the row's remainder r_i − Σ shares (a safety net against terms added to the body rows
 * outside the recorded paths: it is then differenced as in the plain colouring).
 *
 * Since every share is differenced on its own, an entry whose column does not move row i is 0
 * exactly (a plain colouring gives the same); no difference of whole rows, with the rounding of
 * their largest terms, enters a split row's entries. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "solver/dae_force_measure.h"
#include "solver/dae_states_internal.h"
#include "solver/jacobian.h"
#include "solver/residual.h"
#include "solver/usersub.h"
#include "tire/sti.h"

typedef struct pair_list { int *v; int n, cap; } pair_list;   /* (virtual row, column) */

static int pair_push(pair_list *l, int vrow, int col)
{
    if (l->n + 2 > l->cap) {
        int cap = l->cap ? 2 * l->cap : 1024;
        int *v = realloc(l->v, sizeof(int) * (size_t)cap);
        if (!v) return -1;
        l->v = v;
        l->cap = cap;
    }
    l->v[l->n++] = vrow;
    l->v[l->n++] = col;
    return 0;
}

/* sorted by column, then virtual row */
static int cmp_col_vrow(const void *a, const void *b)
{
    const int *x = a, *y = b;
    if (x[1] != y[1]) return (x[1] > y[1]) - (x[1] < y[1]);
    return (x[0] > y[0]) - (x[0] < y[0]);
}

static int nvel_of(const dae_body_slot *s) { return s->nq ? 6 : 3; }
static int npos_of(const dae_body_slot *s) { return 3 + s->nq; }

/* The position (and, with with_vel, velocity) columns of body b into virtual row vrow. */
static int push_body(pair_list *l, const dae_data *d, int vrow, int b, int with_vel)
{
    const dae_body_slot *s = &d->slot[b];
    if (s->pos < 0) return 0;
    for (int a = 0; a < npos_of(s); a++)
        if (pair_push(l, vrow, s->pos + a)) return -1;
    if (with_vel)
        for (int a = 0; a < nvel_of(s); a++)
            if (pair_push(l, vrow, s->vel + a)) return -1;
    return 0;
}

static int note_any(void *ctx, int dep)
{
    (void)dep;
    *(int *)ctx = 1;
    return 1;
}

static const model_vecforce *vecforce_of(const adm_model *m, dae_applied_kind kind, int k)
{
    if (kind == DAE_AF_VFORCE) return &m->vforces[k];
    if (kind == DAE_AF_VTORQ) return &m->vtorques[k];
    if (kind == DAE_AF_GFORCE) return &m->gforces[k];
    return NULL;
}

/* The programs of element g, including a vector form (up to 7). */
static int element_programs(const adm_model *m, int g, const expr_program *progs[7])
{
    dae_applied_kind kind;
    int k;
    dae_applied_programs(m, g, progs);
    dae_applied_locate(m, g, &kind, &k);
    const model_vecforce *v = vecforce_of(m, kind, k);
    progs[6] = v ? v->xyz : NULL;
    return 7;
}

/* How element g enters the split: its shares are recorded, or it stays in the remainder of
 * the bodies it acts on (an STI tire: its dependencies are the tire's own, tire/sti.h), or
 * those bodies are not split. */
enum { ELEM_RECORDED, ELEM_REMAINDER, ELEM_UNSPLIT };

static int element_mode(const dae_data *d, int g)
{
    const adm_model *m = d->m;
    dae_applied_kind kind;
    int k;
    dae_applied_locate(m, g, &kind, &k);
    const expr_program *progs[7];
    element_programs(m, g, progs);
    int reads = 0;
    dae_applied_dependencies(d, g, note_any, &reads);
    if (reads) return ELEM_UNSPLIT;
    for (int q = 0; q < 7; q++)
        if (progs[q] && (expr_program_flags(progs[q]) & EXPR_IS_USER)) return ELEM_UNSPLIT;
    const model_vecforce *v = vecforce_of(m, kind, k);
    if (v && v->user) return kind == DAE_AF_GFORCE && sti_gforce_is_tire(m, k) ? ELEM_REMAINDER : ELEM_UNSPLIT;
    return ELEM_RECORDED;
}

/* The user-state columns element g reaches through VARVAL, DIF, DIF1, ARYVAL (the closure
 * dae_states_pattern gives the rows of the bodies it acts on) into pl's virtual row vrow. */
static int push_closure(pair_list *pl, const dae_data *d, int g, int vrow, int *stamp, int *mark,
                        int_vec *pool)
{
    if (!d->states) return 0;
    const expr_program *progs[7];
    element_programs(d->m, g, progs);
    closure_ctx c = { d->m, d->states, stamp, ++*mark, pool, NULL };
    pool->n = 0;
    for (int q = 0; q < 7; q++)
        if (progs[q] && dae_states_program_deps(d->m, progs[q], dae_states_closure_visit, &c)) return -1;
    int nb = d->m->nbodies, nd = d->states->ndiff;
    for (int t = 0; t < pool->n; t++) {
        int tok = pool->v[t];
        if (tok < nb) { if (push_body(pl, d, vrow, tok, 1)) return -1; }
        else if (tok < nb + nd) { if (pair_push(pl, vrow, d->off_diff + tok - nb)) return -1; }
        else if (pair_push(pl, vrow, d->off_var + tok - nb - nd)) return -1;
    }
    return 0;
}

/* The moving bodies element g depends on (markers and the markers its expressions name),
 * deduplicated, into out (at most cap). */
static int element_bodies(const dae_data *d, int g, int *out, int cap)
{
    const adm_model *m = d->m;
    int mk[3], nb = 0;
    dae_applied_kind kind;
    int k;
    dae_applied_locate(m, g, &kind, &k);
    dae_applied_markers(m, g, &mk[0], &mk[1]);
    const model_vecforce *v = vecforce_of(m, kind, k);
    mk[2] = v ? v->rm : -1;
    int cand[64], nc = 0;
    for (int s = 0; s < 3; s++)
        if (mk[s] >= 0) cand[nc++] = m->markers[mk[s]].body;
    const expr_program *progs[7];
    element_programs(m, g, progs);
    for (int q = 0; q < 7; q++) {
        if (!progs[q]) continue;
        const expr_ref *refs = expr_program_refs(progs[q]);
        for (int r = 0; r < expr_program_ref_count(progs[q]); r++) {
            if (refs[r].kind != ADM_REF_MARKER) continue;
            int mi = model_lookup(m, ADM_REF_MARKER, refs[r].id);
            if (mi >= 0 && nc < 64) cand[nc++] = m->markers[mi].body;
        }
    }
    for (int c = 0; c < nc; c++) {
        int b = cand[c], seen = d->slot[b].pos < 0;
        for (int e = 0; e < nb && !seen; e++) seen = out[e] == b;
        if (!seen && nb < cap) out[nb++] = b;
    }
    return nb;
}

void dae_jac_split_free(dae_jac_split *s)
{
    free(s->color_start); free(s->color_cols); free(s->force_off); free(s->piece_off); free(s->own_off);
    free(s->rec_start); free(s->rec); free(s->ent_self); free(s->ent_start); free(s->ent_rec);
    free(s->rec0); free(s->rec1); free(s->drow);
    free(s->clean_con); free(s->clean_force);
    free(s->recorder.base_rows); free(s->recorder.base_terms); free(s->recorder.base_force);
    memset(s, 0, sizeof *s);
}

/* Index of row i in column j of the pattern, or -1. */
static int entry_of(const dae_jac *jac, int i, int j)
{
    int lo = jac->colptr[j], hi = jac->colptr[j + 1] - 1;
    while (lo <= hi) {
        int mid = (lo + hi) / 2, r = jac->rowind[mid];
        if (r == i) return mid;
        if (r < i) lo = mid + 1; else hi = mid - 1;
    }
    return -1;
}

/* Sorts and deduplicates the pairs; returns their count. */
static int pairs_normalise(pair_list *l)
{
    int np = l->n / 2, k = 0;
    if (np > 0) qsort(l->v, (size_t)np, 2 * sizeof(int), cmp_col_vrow);
    for (int p = 0; p < np; p++) {
        if (k > 0 && l->v[2 * p] == l->v[2 * k - 2] && l->v[2 * p + 1] == l->v[2 * k - 1]) continue;
        l->v[2 * k] = l->v[2 * p];
        l->v[2 * k + 1] = l->v[2 * p + 1];
        k++;
    }
    l->n = 2 * k;
    return k;
}

/* Per colour, which constraints and force elements see only unperturbed columns (their stage
 * values are then those of the base point, solver/residual_split.h).  A constraint reads the
 * poses and twists of its bodies (all its terms' bodies); a recorded element exactly the
 * columns of its share rows; the others (tires, elements on unsplit bodies, expressions that
 * read solver counters) are always evaluated.  With user routines (whose calls may have side
 * effects) nothing is re-used: the caller does not come here. */
static int reuse_init(dae_jac_split *S, const dae_data *d, int n, int ncolors, const int *color,
                      const int *mode, const int *vstart, const int *vcols)
{
    int na = dae_applied_count(d->m), ncon = d->ncon;
    S->clean_con = malloc((size_t)ncolors * (size_t)ncon + 1);
    S->clean_force = malloc((size_t)ncolors * (size_t)na + 1);
    S->recorder.base_rows = malloc(sizeof(double) * (size_t)(29 * d->nrows + 1));
    S->recorder.base_terms = malloc(sizeof(double) * (size_t)(26 * d->nterm + 1));
    S->recorder.base_force = malloc(sizeof(force_pair) * (size_t)(na + 1));
    if (!S->clean_con || !S->clean_force || !S->recorder.base_rows || !S->recorder.base_terms
        || !S->recorder.base_force)
        return -1;
    memset(S->clean_con, 1, (size_t)ncolors * (size_t)ncon);
    memset(S->clean_force, 1, (size_t)ncolors * (size_t)na);
    for (int c = 0; c < ncon; c++) {
        const dae_con *k = &d->con[c];
        int bodies[2] = { k->bi, k->bj };
        for (int t = -1; t < k->nterms; t++) {
            if (t >= 0) { bodies[0] = d->term[k->term0 + t].bi; bodies[1] = d->term[k->term0 + t].bj; }
            for (int side = 0; side < 2; side++) {
                const dae_body_slot *s = &d->slot[bodies[side]];
                if (s->pos < 0) continue;
                for (int a = 0; a < npos_of(s); a++) S->clean_con[(size_t)color[s->pos + a] * (size_t)ncon + (size_t)c] = 0;
                for (int a = 0; a < nvel_of(s); a++) S->clean_con[(size_t)color[s->vel + a] * (size_t)ncon + (size_t)c] = 0;
            }
        }
    }
    for (int g = 0; g < na; g++) {
        int vrow = -1;
        for (int side = 0; side < 2 && vrow < 0; side++)
            if (S->force_off[2 * g + side] >= 0) vrow = n + S->force_off[2 * g + side];
        const expr_program *progs[7];
        element_programs(d->m, g, progs);
        int counters = 0;
        for (int q = 0; q < 7; q++)
            if (progs[q] && (expr_program_flags(progs[q]) & EXPR_USES_SYSTEM)) counters = 1;
        if (mode[g] != ELEM_RECORDED || vrow < 0 || counters) {
            for (int c = 0; c < ncolors; c++) S->clean_force[(size_t)c * (size_t)na + (size_t)g] = 0;
            continue;
        }
        for (int e = vstart[vrow]; e < vstart[vrow + 1]; e++)
            S->clean_force[(size_t)color[vcols[e]] * (size_t)na + (size_t)g] = 0;
    }
    return 0;
}

int dae_jac_split_init(dae_jac *jac, const dae_data *d, const int *xs_start, const int *xs_rows)
{
    dae_jac_split *S = &jac->split;
    memset(S, 0, sizeof *S);
    const adm_model *m = d->m;
    int n = jac->n, nb = m->nbodies, na = dae_applied_count(m), npiece = d->nrows + d->nterm;
    int rc = -1, nrec = 0, cap_rec = 0;
    int *rec_row = NULL, *mode = NULL, *row_body = NULL, *row_con = NULL;
    int *vstart = NULL, *vcols = NULL, *cstart = NULL, *color = NULL, *forbid = NULL, *fill = NULL;
    unsigned char *split = NULL;
    pair_list pl = { 0 };
    int_vec pool = { 0 };
    int mark = 0, *stamp = calloc((size_t)(nb + (d->states ? d->states->ndiff + d->states->nloop : 0)) + 1, sizeof(int));

    split = malloc((size_t)nb + 1);
    mode = malloc(sizeof(int) * (size_t)(na + 1));
    row_body = malloc(sizeof(int) * (size_t)n);
    row_con = malloc(sizeof(int) * (size_t)(d->nrows + 1));
    S->force_off = malloc(sizeof(int) * (size_t)(2 * na + 1));
    S->piece_off = malloc(sizeof(int) * (size_t)(2 * npiece + 1));
    S->own_off = malloc(sizeof(int) * (size_t)(nb + 1));
    if (!S->own_off || !stamp || !split || !mode || !row_body || !row_con || !S->force_off || !S->piece_off) goto done;
    for (int b = 0; b < nb; b++) split[b] = d->slot[b].pos >= 0;
    for (int c = 0; c < d->ncon; c++)
        for (int k = 0; k < d->con[c].nrows; k++) row_con[d->con[c].row + k] = c;
    for (int g = 0; g < na; g++) {
        mode[g] = element_mode(d, g);
        if (mode[g] != ELEM_UNSPLIT) continue;
        int mi, mj;
        dae_applied_markers(m, g, &mi, &mj);
        if (mi >= 0) split[m->markers[mi].body] = 0;
        if (mj >= 0) split[m->markers[mj].body] = 0;
    }
    for (int i = 0; i < n; i++) row_body[i] = -1;
    for (int b = 0; b < nb; b++) {
        const dae_body_slot *s = &d->slot[b];
        if (s->pos < 0 || !split[b]) continue;
        for (int a = 0; a < npos_of(s); a++) row_body[s->pos + a] = b;
        for (int a = 0; a < nvel_of(s); a++) row_body[s->vel + a] = b;
    }

    /* the recorded values: per element side, then per piece side; rec_row = their rows */
#define REC_PUSH(row) do { if (nrec == cap_rec) { cap_rec = cap_rec ? 2 * cap_rec : 256;      \
        int *nv_ = realloc(rec_row, sizeof(int) * (size_t)cap_rec); if (!nv_) goto done;         \
        rec_row = nv_; } rec_row[nrec++] = (row); } while (0)
    for (int b = 0; b < nb; b++) {
        const dae_body_slot *s = &d->slot[b];
        S->own_off[b] = -1;
        if (s->pos < 0 || !split[b]) continue;
        S->own_off[b] = nrec;
        for (int a = 0; a < npos_of(s); a++) REC_PUSH(s->pos + a);
        for (int a = 0; a < nvel_of(s); a++) REC_PUSH(s->vel + a);
    }
    for (int g = 0; g < na; g++) {
        int mk[2];
        dae_applied_markers(m, g, &mk[0], &mk[1]);
        for (int side = 0; side < 2; side++) {
            S->force_off[2 * g + side] = -1;
            if (mode[g] == ELEM_UNSPLIT || mk[side] < 0) continue;
            int b = m->markers[mk[side]].body;
            const dae_body_slot *s = &d->slot[b];
            if (s->pos < 0 || !split[b]) continue;
            S->force_off[2 * g + side] = nrec;
            for (int a = 0; a < nvel_of(s); a++) REC_PUSH(s->vel + a);
        }
    }
    for (int p = 0; p < npiece; p++) {
        int bodies[2];
        if (p < d->nrows) { bodies[0] = d->con[row_con[p]].bi; bodies[1] = d->con[row_con[p]].bj; }
        else { bodies[0] = d->term[p - d->nrows].bi; bodies[1] = d->term[p - d->nrows].bj; }
        for (int side = 0; side < 2; side++) {
            S->piece_off[2 * p + side] = -1;
            const dae_body_slot *s = &d->slot[bodies[side]];
            if (s->pos < 0 || !split[bodies[side]]) continue;
            S->piece_off[2 * p + side] = nrec;
            for (int a = 0; a < nvel_of(s); a++) REC_PUSH(s->vel + a);
            for (int a = 0; a < npos_of(s); a++) REC_PUSH(s->pos + a);
        }
    }
#undef REC_PUSH
    S->nrec = nrec;
    if (nrec == 0) { rc = 0; goto done; }

    /* the virtual rows' columns: v < n the remainder of row v, n + r the recorded value r */
    int eb[64];
    for (int g = 0; g < na; g++) {
        if (mode[g] == ELEM_UNSPLIT) continue;
        int neb = element_bodies(d, g, eb, 64), mk[2];
        dae_applied_markers(m, g, &mk[0], &mk[1]);
        for (int side = 0; side < 2; side++) {
            if (mk[side] < 0) continue;
            int b = m->markers[mk[side]].body;
            const dae_body_slot *s = &d->slot[b];
            if (s->pos < 0 || !split[b]) continue;
            int base = n + S->force_off[2 * g + side];
            for (int a = 0; a < nvel_of(s); a++) {
                for (int e = 0; e < neb; e++)
                    if (push_body(&pl, d, base + a, eb[e], 1)) goto done;
                if (mode[g] == ELEM_RECORDED) {
                    if (push_closure(&pl, d, g, base + a, stamp, &mark, &pool)) goto done;
                } else {               /* a tire: every user-state entry of the row (tire/sti.h) */
                    for (int j = 0; j < n; j++)
                        for (int p = xs_start[j]; p < xs_start[j + 1]; p++)
                            if (xs_rows[p] == s->vel + a && pair_push(&pl, base + a, j)) goto done;
                }
            }
        }
    }
    for (int p = 0; p < npiece; p++) {
        int row = p < d->nrows ? p : d->term[p - d->nrows].row;
        const dae_con *c = &d->con[row_con[row]];
        int with_vel = c->kind == DAE_CON_GCON;
        for (int side = 0; side < 2; side++) {
            int off = S->piece_off[2 * p + side];
            if (off < 0) continue;
            int b = side ? (p < d->nrows ? c->bj : d->term[p - d->nrows].bj)
                         : (p < d->nrows ? c->bi : d->term[p - d->nrows].bi);
            const dae_body_slot *s = &d->slot[b];
            for (int a = 0; a < nvel_of(s) + npos_of(s); a++) {
                int vrow = n + off + a, vel_part = a < nvel_of(s);
                if (pair_push(&pl, vrow, vel_part ? d->off_lam + row : d->off_mu + row)) goto done;
                if (push_body(&pl, d, vrow, c->bi, with_vel) || push_body(&pl, d, vrow, c->bj, with_vel)) goto done;
                for (int t = c->term0; t < c->term0 + c->nterms; t++)
                    if (d->term[t].row == row
                        && (push_body(&pl, d, vrow, d->term[t].bi, with_vel) || push_body(&pl, d, vrow, d->term[t].bj, with_vel)))
                        goto done;
            }
        }
    }
    for (int b = 0; b < nb; b++) {             /* a split body's own terms */
        const dae_body_slot *s = &d->slot[b];
        if (S->own_off[b] < 0) continue;
        for (int a = 0; a < npos_of(s) + nvel_of(s); a++) {
            int vrow = n + S->own_off[b] + a;
            if (push_body(&pl, d, vrow, b, 1)) goto done;
            if (s->norm >= 0 && pair_push(&pl, vrow, s->norm)) goto done;
        }
    }
    for (int j = 0; j < n; j++)                /* every other row keeps its whole pattern row */
        for (int p = jac->colptr[j]; p < jac->colptr[j + 1]; p++)
            if (row_body[jac->rowind[p]] < 0 && pair_push(&pl, jac->rowind[p], j)) goto done;

    /* safety net: a pattern entry of a split row that no virtual row reaches joins the
       remainder (pairs are column-major after normalising) */
    int np = pairs_normalise(&pl), extra = 0;
    for (int q = 0, j = 0; j < n; j++) {
        int q0 = q;
        while (q < np && pl.v[2 * q + 1] == j) q++;
        for (int p = jac->colptr[j]; p < jac->colptr[j + 1]; p++) {
            int i = jac->rowind[p], hit = 0;
            if (row_body[i] < 0) continue;
            for (int e = q0; e < q && !hit; e++) {
                int v = pl.v[2 * e];
                hit = v < n ? v == i : rec_row[v - n] == i;
            }
            if (!hit) { if (pair_push(&pl, i, j)) goto done; extra = 1; }
        }
    }
    if (extra) np = pairs_normalise(&pl);

    /* column -> virtual rows (the pairs, column-major) and virtual row -> columns */
    int nv = n + nrec;
    cstart = calloc((size_t)n + 1, sizeof(int));
    vstart = calloc((size_t)nv + 1, sizeof(int));
    vcols = malloc(sizeof(int) * (size_t)(np > 0 ? np : 1));
    int nfill = nv > jac->nnz ? nv : jac->nnz;   /* counters per virtual row, then per entry */
    fill = calloc((size_t)nfill + 1, sizeof(int));
    if (!cstart || !vstart || !vcols || !fill) goto done;
    for (int q = 0; q < np; q++) { cstart[pl.v[2 * q + 1] + 1]++; vstart[pl.v[2 * q] + 1]++; }
    for (int j = 0; j < n; j++) cstart[j + 1] += cstart[j];
    for (int v = 0; v < nv; v++) vstart[v + 1] += vstart[v];
    for (int q = 0; q < np; q++) { int v = pl.v[2 * q]; vcols[vstart[v] + fill[v]++] = pl.v[2 * q + 1]; }

    /* greedy distance-2 colouring on the virtual rows */
    color = malloc(sizeof(int) * (size_t)(n > 0 ? n : 1));
    forbid = malloc(sizeof(int) * (size_t)(n + 1));
    if (!color || !forbid) goto done;
    for (int j = 0; j <= n; j++) forbid[j] = -1;
    int ncolors = 0;
    for (int j = 0; j < n; j++) {
        for (int q = cstart[j]; q < cstart[j + 1]; q++) {
            int v = pl.v[2 * q];
            for (int e = vstart[v]; e < vstart[v + 1]; e++)
                if (vcols[e] < j) forbid[color[vcols[e]]] = j;
        }
        int c = 0;
        while (forbid[c] == j) c++;
        color[j] = c;
        if (c + 1 > ncolors) ncolors = c + 1;
    }
    /* the split costs a recorded base residual and the bookkeeping per colour; below a quarter
       fewer residuals (small models: a few bodies) the plain colouring is kept */
    if (4 * (ncolors + 1) > 3 * jac->ncolors) { rc = 0; goto done; }

    S->color_start = calloc((size_t)ncolors + 1, sizeof(int));
    S->color_cols = malloc(sizeof(int) * (size_t)(n > 0 ? n : 1));
    if (!S->color_start || !S->color_cols) goto done;
    for (int j = 0; j < n; j++) S->color_start[color[j] + 1]++;
    for (int c = 0; c < ncolors; c++) S->color_start[c + 1] += S->color_start[c];
    memset(fill, 0, sizeof(int) * (size_t)nv);
    for (int j = 0; j < n; j++) S->color_cols[S->color_start[color[j]] + fill[color[j]]++] = j;

    /* per residual row its recorded values (ascending); per matrix entry what it sums */
    S->rec_start = calloc((size_t)n + 1, sizeof(int));
    S->rec = malloc(sizeof(int) * (size_t)nrec);
    S->ent_self = calloc((size_t)(jac->nnz > 0 ? jac->nnz : 1), 1);
    S->ent_start = calloc((size_t)jac->nnz + 1, sizeof(int));
    if (!S->rec_start || !S->rec || !S->ent_self || !S->ent_start) goto done;
    for (int v = 0; v < nrec; v++) S->rec_start[rec_row[v] + 1]++;
    for (int i = 0; i < n; i++) S->rec_start[i + 1] += S->rec_start[i];
    memset(fill, 0, sizeof(int) * (size_t)nv);
    for (int v = 0; v < nrec; v++) S->rec[S->rec_start[rec_row[v]] + fill[rec_row[v]]++] = v;
    for (int j = 0; j < n; j++)
        for (int q = cstart[j]; q < cstart[j + 1]; q++) {
            int v = pl.v[2 * q], p = entry_of(jac, v < n ? v : rec_row[v - n], j);
            if (p < 0) continue;               /* a dependency the matrix has no entry for */
            if (v < n) S->ent_self[p] = 1;
            else S->ent_start[p + 1]++;
        }
    for (int p = 0; p < jac->nnz; p++) S->ent_start[p + 1] += S->ent_start[p];
    S->ent_rec = malloc(sizeof(int) * (size_t)(S->ent_start[jac->nnz] + 1));
    if (!S->ent_rec) goto done;
    memset(fill, 0, sizeof(int) * (size_t)nfill);
    for (int j = 0; j < n; j++)               /* column-major, virtual rows ascending */
        for (int q = cstart[j]; q < cstart[j + 1]; q++) {
            int v = pl.v[2 * q];
            if (v < n) continue;
            int p = entry_of(jac, rec_row[v - n], j);
            if (p >= 0) S->ent_rec[S->ent_start[p] + fill[p]++] = v - n;
        }
    S->rec0 = malloc(sizeof(double) * (size_t)nrec);
    S->rec1 = malloc(sizeof(double) * (size_t)nrec);
    S->drow = calloc((size_t)n, sizeof(double));
    if (!S->rec0 || !S->rec1 || !S->drow) goto done;
    S->recorder.val = S->rec1;
    S->recorder.force_off = S->force_off;
    S->recorder.piece_off = S->piece_off;
    S->recorder.own_off = S->own_off;
    S->ncolors = ncolors;
    if (usersub_count(d) == 0 && reuse_init(S, d, n, ncolors, color, mode, vstart, vcols)) goto done;
    rc = 0;
done:
    if (rc || S->ncolors == 0) dae_jac_split_free(S);
    free(rec_row); free(mode); free(row_body); free(row_con); free(split); free(pl.v);
    free(stamp); free(pool.v);
    free(vstart); free(vcols); free(cstart); free(color); free(forbid); free(fill);
    return rc;
}

/* One residual with the shares recorded into rec (zeroed first: a deactivated element or a
 * removed row records nothing); color < 0: the base point (its stage values are kept),
 * else the evaluation of that colour (the clean elements re-use them). */
static int residual_recorded(dae_jac_split *S, dae_data *d, double t, const double *y, const double *yp,
                             double *r, double *rec, int color)
{
    memset(rec, 0, sizeof(double) * (size_t)S->nrec);
    S->recorder.val = rec;
    S->recorder.capture = color < 0 && S->clean_con;
    S->recorder.clean_con = color >= 0 && S->clean_con ? S->clean_con + (size_t)color * (size_t)d->ncon : NULL;
    S->recorder.clean_force = color >= 0 && S->clean_force
                            ? S->clean_force + (size_t)color * (size_t)dae_applied_count(d->m) : NULL;
    d->split = &S->recorder;
    int st = dae_residual(d, t, y, yp, r);
    d->split = NULL;
    return st;
}

int dae_jac_split_fill(dae_jac *jac, dae_data *d, double t, double cj, const double *y,
                       const double *yp, const double *r, double *data)
{
    dae_jac_split *S = &jac->split;
    int n = jac->n;
    int st = residual_recorded(S, d, t, y, yp, jac->r1, S->rec0, -1);   /* the shares at (y, ẏ) */
    if (st) return st;
    memcpy(jac->y1, y, sizeof(double) * (size_t)n);
    memcpy(jac->yp1, yp, sizeof(double) * (size_t)n);
    for (int c = 0; c < S->ncolors; c++) {
        dae_jac_perturb_columns(jac, S->color_cols, S->color_start[c], S->color_start[c + 1], y, yp, cj);
        usersub_set_differencing(d, 1);      /* user routines see dflag = true */
        st = residual_recorded(S, d, t, jac->y1, jac->yp1, jac->r1, S->rec1, c);
        usersub_set_differencing(d, 0);
        dae_jac_restore_columns(jac, S->color_cols, S->color_start[c], S->color_start[c + 1], y, yp);
        if (st) return st;
        double *dc = S->rec1;                /* Δc, and per row Σ Δc in ascending order */
        for (int v = 0; v < S->nrec; v++) dc[v] -= S->rec0[v];
        for (int i = 0; i < n; i++) {
            double s = 0.0;
            for (int e = S->rec_start[i]; e < S->rec_start[i + 1]; e++) s += dc[S->rec[e]];
            S->drow[i] = s;
        }
        for (int k = S->color_start[c]; k < S->color_start[c + 1]; k++) {
            int j = S->color_cols[k];
            double inv = 1.0 / jac->hcol[j];
            for (int p = jac->colptr[j]; p < jac->colptr[j + 1]; p++) {
                int i = jac->rowind[p];
                double s = 0.0;
                for (int e = S->ent_start[p]; e < S->ent_start[p + 1]; e++) s += dc[S->ent_rec[e]];
                double num = S->ent_self[p] ? s + ((jac->r1[i] - r[i]) - S->drow[i]) : s;
                data[p] = num * inv;
            }
        }
    }
    return 0;
}
