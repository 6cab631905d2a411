/* Sparsity pattern, colouring and finite-difference fill of the Newton matrix (see
 * solver/jacobian.h).
 *
 * Design of the fill.  A plain colouring gives two columns one residual evaluation only when no
 * row holds both; on a vehicle the chassis rows hold the columns of every body joined to it by
 * a bushing, a spring or a joint, and of their multipliers, so the lane-change deck needed 151
 * colours for 364 unknowns, i.e. 151 residuals per Jacobian.  But a body row is a sum of
 * shares: the body's own terms, one per force element acting on it, one per constraint row on
 * it (solver/residual_split.h).  Each share depends only on the columns of its own element (a
 * bushing: the 26 of its two bodies), so the colouring is done on an element-expanded pattern
 * in which every share is a virtual row of its own (solver/jacobian_split.c): two columns that
 * reach the chassis only through different elements may share a colour.  While the Jacobian's
 * residuals run, the residual records each share separately (into a buffer allocated here, no
 * allocation in the residual), and each entry is the difference of the shares its column
 * reaches, summed (the formula in jacobian.h).  The values equal the plain column-by-column
 * differences to rounding (tests/unit/test_jacobian_split.c); they are a little more exact,
 * since no whole-row difference (with the rounding of m g and the largest forces) enters.  On
 * the lane change this gives 39 colours (the widest share is the anti-roll bar, whose
 * expression reads three bodies: 39 columns, so no colouring of this pattern can use fewer),
 * 40 residuals per Jacobian with the one at the base point that records the unperturbed shares.
 * In a colour's residual the constraints and force elements that see no perturbed column take
 * their base-point values back instead of being evaluated again (bit for bit the same numbers).
 *
 * Considered and not done: writing the multiplier columns (λ, μ, quaternion norm) analytically
 * from G and Φ_q.  With the split they already share colours with body columns (a multiplier
 * column reaches only its constraint's pieces), so it would save no residual; it only paid
 * (151 -> 132) against the plain colouring.  The plain colouring stays (jac->ncolors): the static
 * analysis (solver/static.c) differences with it, and it is used when splitting does not save
 * residuals. */
#include "solver/jacobian.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "solver/dae_states.h"
#include "solver/dae_force_measure.h"
#include "solver/phase_timers.h"
#include "solver/residual.h"
#include "solver/usersub.h"

typedef struct int_list { int *v; int n, cap; } int_list;

static int list_push(int_list *l, int x)
{
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 64;
        int *v = realloc(l->v, sizeof(int) * (size_t)cap);
        if (!v) return -1;
        l->v = v;
        l->cap = cap;
    }
    l->v[l->n++] = x;
    return 0;
}

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

static int cmp_pair(const void *a, const void *b)
{
    const int *x = a, *y = b;
    if (x[0] != y[0]) return (x[0] > y[0]) - (x[0] < y[0]);
    return (x[1] > y[1]) - (x[1] < y[1]);
}

/* Adjacency (CSR over bodies) from a list of body pairs, both directions, deduplicated. */
typedef struct adjacency { int *start, *adj; } adjacency;

static int adjacency_build(int nb, int_list *pairs, adjacency *out)
{
    int np = pairs->n / 2;
    if (np > 0) qsort(pairs->v, (size_t)np, 2 * sizeof(int), cmp_pair);
    out->start = calloc((size_t)nb + 1, sizeof(int));
    out->adj = malloc(sizeof(int) * (size_t)(np > 0 ? np : 1));
    if (!out->start || !out->adj) return -1;
    int k = 0;
    for (int p = 0; p < np; p++) {
        int a = pairs->v[2 * p], b = pairs->v[2 * p + 1];
        if (p > 0 && a == pairs->v[2 * p - 2] && b == pairs->v[2 * p - 1]) continue;
        out->adj[k++] = b;
        out->start[a + 1]++;
    }
    for (int b = 0; b < nb; b++) out->start[b + 1] += out->start[b];
    return 0;
}

static int add_pair(int_list *pairs, int a, int b)
{
    if (a == b || a == 0 || b == 0) return 0;
    if (list_push(pairs, a) || list_push(pairs, b) || list_push(pairs, b) || list_push(pairs, a)) return -1;
    return 0;
}

/* Bodies each force element couples: its markers and every marker its expressions name. */
static int add_force_group(const adm_model *m, int_list *pairs, const int *markers, int nmk,
                           const expr_program *const *progs, int nprog)
{
    int bodies[64], nb = 0;
    for (int k = 0; k < nmk; k++)
        if (markers[k] >= 0 && nb < 64) bodies[nb++] = m->markers[markers[k]].body;
    for (int p = 0; p < nprog; p++) {
        if (!progs[p]) continue;
        const expr_ref *refs = expr_program_refs(progs[p]);
        int nr = expr_program_ref_count(progs[p]);
        for (int r = 0; r < nr; r++) {
            if (refs[r].kind != ADM_REF_MARKER) continue;
            int mk = model_lookup(m, ADM_REF_MARKER, refs[r].id);
            if (mk >= 0 && nb < 64) bodies[nb++] = m->markers[mk].body;
        }
    }
    for (int a = 0; a < nb; a++)
        for (int b = a + 1; b < nb; b++)
            if (add_pair(pairs, bodies[a], bodies[b])) return -1;
    return 0;
}

static int force_pairs(const adm_model *m, int_list *pairs)
{
    for (int k = 0; k < m->nsforces; k++) {
        int mk[2] = { m->sforces[k].i, m->sforces[k].j };
        const expr_program *p[1] = { m->sforces[k].fn };
        if (add_force_group(m, pairs, mk, 2, p, 1)) return -1;
    }
    for (int k = 0; k < m->nspringdampers; k++) {
        int mk[2] = { m->springdampers[k].i, m->springdampers[k].j };
        if (add_force_group(m, pairs, mk, 2, NULL, 0)) return -1;
    }
    for (int k = 0; k < m->nbushings; k++) {
        int mk[2] = { m->bushings[k].i, m->bushings[k].j };
        if (add_force_group(m, pairs, mk, 2, NULL, 0)) return -1;
    }
    for (int k = 0; k < m->nfields; k++) {
        int mk[2] = { m->fields[k].i, m->fields[k].j };
        if (add_force_group(m, pairs, mk, 2, NULL, 0)) return -1;
    }
    for (int k = 0; k < m->nbeams; k++) {
        int mk[2] = { m->beams[k].i, m->beams[k].j };
        if (add_force_group(m, pairs, mk, 2, NULL, 0)) return -1;
    }
    for (int k = 0; k < m->ncontacts; k++) {
        int mk[2] = { m->contacts[k].i, m->contacts[k].j };
        if (add_force_group(m, pairs, mk, 2, NULL, 0)) return -1;
    }
    const model_vecforce *sets[3] = { m->vforces, m->vtorques, m->gforces };
    int counts[3] = { m->nvforces, m->nvtorques, m->ngforces };
    for (int s = 0; s < 3; s++)
        for (int k = 0; k < counts[s]; k++) {
            const model_vecforce *f = &sets[s][k];
            int mk[3] = { f->i, f->jfloat, f->rm };
            const expr_program *p[7] = { f->comp[0], f->comp[1], f->comp[2], f->comp[3],
                                         f->comp[4], f->comp[5], f->xyz };
            if (add_force_group(m, pairs, mk, 3, p, 7)) return -1;
        }
    return 0;
}

/* Forces that read other elements' forces or constraint reactions (JOINT(), SFORCE(), FX…
 * inside an expression, solver/dae_force_measure.h): the bodies where such a force acts are
 * coupled to every body the forces it reads depend on (their markers and the markers their
 * expressions name, transitively), and the λ columns of every constraint it reads touch the
 * velocity rows of those bodies.  Adds the body pairs to pairs and (constraint, body) pairs
 * to lam_links. */
typedef struct dep_walk {
    const dae_data *d;
    unsigned char *seen_applied, *seen_con;
    int_list *bodies, *cons;
    int failed;
} dep_walk;

static int walk_dep(void *ctx, int dep);

static void walk_applied(dep_walk *w, int g)
{
    const adm_model *m = w->d->m;
    if (w->seen_applied[g]) return;
    w->seen_applied[g] = 1;
    int mi, mj;
    dae_applied_markers(m, g, &mi, &mj);
    if (mi >= 0) w->failed |= list_push(w->bodies, m->markers[mi].body);
    if (mj >= 0) w->failed |= list_push(w->bodies, m->markers[mj].body);
    const expr_program *progs[7];
    dae_applied_programs(m, g, progs);
    for (int q = 0; q < 7; q++) {
        if (!progs[q]) continue;
        const expr_ref *refs = expr_program_refs(progs[q]);
        for (int r = 0; r < expr_program_ref_count(progs[q]); r++) {
            if (refs[r].kind != ADM_REF_MARKER) continue;
            int mk = model_lookup(m, ADM_REF_MARKER, refs[r].id);
            if (mk >= 0) w->failed |= list_push(w->bodies, m->markers[mk].body);
        }
    }
    dae_applied_dependencies(w->d, g, walk_dep, w);
}

static int walk_dep(void *ctx, int dep)
{
    dep_walk *w = ctx;
    if (dep >= 0) {
        walk_applied(w, dep);
    } else if (!w->seen_con[-(dep + 1)]) {
        int c = -(dep + 1);
        w->seen_con[c] = 1;
        w->failed |= list_push(w->cons, c);
        w->failed |= list_push(w->bodies, w->d->con[c].bi);
        w->failed |= list_push(w->bodies, w->d->con[c].bj);
    }
    return 0;
}

static int note_any(void *ctx, int dep)
{
    (void)dep;
    *(int *)ctx = 1;
    return 1;
}

static int force_measure_coupling(const dae_data *d, int_list *pairs, int_list *lam_links)
{
    const adm_model *m = d->m;
    int na = dae_applied_count(m), rc = 0;
    int_list bodies = { 0 }, cons = { 0 };
    unsigned char *sa = calloc((size_t)na + 1, 1), *sc = calloc((size_t)d->ncon + 1, 1);
    if (!sa || !sc) { free(sa); free(sc); return -1; }
    for (int g = 0; g < na && !rc; g++) {
        int direct = 0;
        dae_applied_dependencies(d, g, note_any, &direct);
        if (!direct) continue;
        memset(sa, 0, (size_t)na + 1);
        memset(sc, 0, (size_t)d->ncon + 1);
        bodies.n = cons.n = 0;
        dep_walk w = { d, sa, sc, &bodies, &cons, 0 };
        walk_applied(&w, g);
        if (w.failed) { rc = -1; break; }
        int mk[2];
        dae_applied_markers(m, g, &mk[0], &mk[1]);
        for (int s = 0; s < 2 && !rc; s++) {
            if (mk[s] < 0) continue;
            int b = m->markers[mk[s]].body;
            if (d->slot[b].pos < 0) continue;
            for (int k = 0; k < bodies.n && !rc; k++) rc = add_pair(pairs, b, bodies.v[k]);
            for (int k = 0; k < cons.n && !rc; k++)
                rc = list_push(lam_links, cons.v[k]) || list_push(lam_links, b) ? -1 : 0;
        }
    }
    free(sa); free(sc); free(bodies.v); free(cons.v);
    return rc;
}

typedef struct row_set { int_list rows; int *stamp; int mark; } row_set;

static int rs_add(row_set *s, int row)
{
    if (s->stamp[row] == s->mark) return 0;
    s->stamp[row] = s->mark;
    return list_push(&s->rows, row);
}

static int rs_range(row_set *s, int first, int count)
{
    for (int k = 0; k < count; k++)
        if (rs_add(s, first + k)) return -1;
    return 0;
}

static int body_npos(const dae_body_slot *s) { return 3 + s->nq; }
static int body_nvel(const dae_body_slot *s) { return s->nq ? 6 : 3; }

int dae_jac_init(dae_jac *jac, const dae_data *d)
{
    memset(jac, 0, sizeof *jac);
    const adm_model *m = d->m;
    int nb = m->nbodies, n = d->n;
    int rc = -1;
    int_list cpairs = { 0 }, fpairs = { 0 }, incid = { 0 }, cols = { 0 }, lam_links = { 0 };
    int *lam_start = NULL, *lam_body = NULL;
    adjacency cadj = { 0 }, fadj = { 0 };
    int *row_con = NULL, *inc_start = NULL, *inc = NULL, *rowptr = NULL, *rowcols = NULL, *color = NULL, *forbid = NULL;
    row_set rs = { { 0 }, NULL, 0 };
    int *xs_start = NULL, *xs_rows = NULL;     /* user-state entries, rows per column */
    if (dae_states_pattern(d, &xs_start, &xs_rows)) goto done;

    for (int c = 0; c < d->ncon; c++)
        if (add_pair(&cpairs, d->con[c].bi, d->con[c].bj)) goto done;
    for (int a = 0; a < d->nterm; a++)       /* every body of a multi-term row with every other */
        for (int b = a; b < d->nterm; b++) {
            const dae_term *ta = &d->term[a], *tb = &d->term[b];
            if (ta->row != tb->row) continue;
            if (add_pair(&cpairs, ta->bi, tb->bi) || add_pair(&cpairs, ta->bi, tb->bj)
                || add_pair(&cpairs, ta->bj, tb->bi) || add_pair(&cpairs, ta->bj, tb->bj))
                goto done;
        }
    if (force_pairs(m, &fpairs)) goto done;
    if (force_measure_coupling(d, &fpairs, &lam_links)) goto done;
    /* per constraint: the bodies whose force reads its reaction (CSR) */
    lam_start = calloc((size_t)d->ncon + 1, sizeof(int));
    lam_body = malloc(sizeof(int) * (size_t)(lam_links.n / 2 + 1));
    if (!lam_start || !lam_body) goto done;
    for (int p = 0; p < lam_links.n; p += 2) lam_start[lam_links.v[p] + 1]++;
    for (int c = 0; c < d->ncon; c++) lam_start[c + 1] += lam_start[c];
    {
        int *fill = calloc((size_t)d->ncon + 1, sizeof(int));
        if (!fill) goto done;
        for (int p = 0; p < lam_links.n; p += 2) {
            int c = lam_links.v[p];
            lam_body[lam_start[c] + fill[c]++] = lam_links.v[p + 1];
        }
        free(fill);
    }
    for (int u = 0; u < usersub_count(d); u++) {   /* USER forces: the bodies their routine reads */
        const int *ub;
        int nub = usersub_bodies(d, u, &ub);
        for (int a = 0; a < nub; a++)
            for (int b = a + 1; b < nub; b++)
                if (add_pair(&fpairs, ub[a], ub[b])) goto done;
    }
    if (adjacency_build(nb, &cpairs, &cadj) || adjacency_build(nb, &fpairs, &fadj)) goto done;

    /* constraints incident to each body */
    inc_start = calloc((size_t)nb + 1, sizeof(int));
    inc = malloc(sizeof(int) * (size_t)(2 * d->ncon + 2 * d->nterm + 1));
    if (!inc_start || !inc) goto done;
    for (int c = 0; c < d->ncon; c++) {
        inc_start[d->con[c].bi + 1]++;
        if (d->con[c].bj != d->con[c].bi) inc_start[d->con[c].bj + 1]++;
    }
    for (int a = 0; a < d->nterm; a++) {     /* a body of a coordinate term: its element too */
        inc_start[d->term[a].bi + 1]++;
        if (d->term[a].bj != d->term[a].bi) inc_start[d->term[a].bj + 1]++;
    }
    for (int b = 0; b < nb; b++) inc_start[b + 1] += inc_start[b];
    {
        int *fill = calloc((size_t)nb, sizeof(int));
        if (!fill) goto done;
        for (int c = 0; c < d->ncon; c++) {
            int bi = d->con[c].bi, bj = d->con[c].bj;
            inc[inc_start[bi] + fill[bi]++] = c;
            if (bj != bi) inc[inc_start[bj] + fill[bj]++] = c;
        }
        for (int a = 0; a < d->nterm; a++) {
            int bi = d->term[a].bi, bj = d->term[a].bj;
            inc[inc_start[bi] + fill[bi]++] = d->term[a].con;
            if (bj != bi) inc[inc_start[bj] + fill[bj]++] = d->term[a].con;
        }
        free(fill);
    }

    jac->n = n;
    jac->colptr = calloc((size_t)n + 1, sizeof(int));
    rs.stamp = calloc((size_t)n, sizeof(int));
    if (!jac->colptr || !rs.stamp) goto done;

    /* which column belongs to what: build the row set of every column in order */
    int_list all = { 0 };
    int *col_body = malloc(sizeof(int) * (size_t)n), *col_kind = malloc(sizeof(int) * (size_t)n);
    if (!col_body || !col_kind) { free(col_body); free(col_kind); goto done; }
    for (int j = 0; j < n; j++) { col_body[j] = -1; col_kind[j] = 0; }
    row_con = malloc(sizeof(int) * (size_t)(d->nrows + 1));
    if (!row_con) { free(col_body); free(col_kind); goto done; }
    for (int c = 0; c < d->ncon; c++)
        for (int k = 0; k < d->con[c].nrows; k++) row_con[d->con[c].row + k] = c;
    for (int b = 0; b < nb; b++) {
        const dae_body_slot *s = &d->slot[b];
        if (s->pos < 0) continue;
        for (int k = 0; k < body_npos(s); k++) { col_body[s->pos + k] = b; col_kind[s->pos + k] = 1; }
        for (int k = 0; k < body_nvel(s); k++) { col_body[s->vel + k] = b; col_kind[s->vel + k] = 2; }
        if (s->norm >= 0) { col_body[s->norm] = b; col_kind[s->norm] = 3; }
    }
    for (int j = 0; j < n; j++) {
        rs.mark = j + 1;
        rs.rows.n = 0;
        int err = rs_add(&rs, j);
        int b = col_body[j];
        if (col_kind[j] == 1 || col_kind[j] == 2) {
            const dae_body_slot *s = &d->slot[b];
            int pos = col_kind[j] == 1;
            err |= rs_range(&rs, s->pos, body_npos(s));
            err |= rs_range(&rs, s->vel, body_nvel(s));
            if (pos && s->norm >= 0) err |= rs_add(&rs, s->norm);
            for (int p = inc_start[b]; p < inc_start[b + 1]; p++) {
                const dae_con *c = &d->con[inc[p]];
                err |= rs_range(&rs, d->off_lam + c->row, c->nrows);
                if (pos) err |= rs_range(&rs, d->off_mu + c->row, c->nrows);
            }
            if (pos)
                for (int p = cadj.start[b]; p < cadj.start[b + 1]; p++) {
                    const dae_body_slot *o = &d->slot[cadj.adj[p]];
                    err |= rs_range(&rs, o->pos, body_npos(o));
                    err |= rs_range(&rs, o->vel, body_nvel(o));
                }
            for (int p = fadj.start[b]; p < fadj.start[b + 1]; p++) {
                const dae_body_slot *o = &d->slot[fadj.adj[p]];
                err |= rs_range(&rs, o->vel, body_nvel(o));
            }
        } else if (col_kind[j] == 3) {
            const dae_body_slot *s = &d->slot[b];
            err |= rs_range(&rs, s->pos + 3, 4);
        } else if (dae_states_is_column(d, j)) {
            /* a DIFF or loop-variable column: its rows are all in the user-state entries */
        } else {
            /* a λ or μ column: the rows of the two bodies of its constraint */
            int row = j >= d->off_mu ? j - d->off_mu : j - d->off_lam;
            const dae_con *c = row_con[row] >= 0 ? &d->con[row_con[row]] : NULL;
            if (c) {
                int bodies[2] = { c->bi, c->bj };
                for (int side = 0; side < 2; side++) {
                    const dae_body_slot *s = &d->slot[bodies[side]];
                    if (s->pos < 0) continue;
                    if (j >= d->off_mu) err |= rs_range(&rs, s->pos, body_npos(s));
                    else err |= rs_range(&rs, s->vel, body_nvel(s));
                }
                for (int a = c->term0; a < c->term0 + c->nterms; a++) {
                    int tb[2] = { d->term[a].bi, d->term[a].bj };
                    for (int side = 0; side < 2; side++) {
                        const dae_body_slot *s = &d->slot[tb[side]];
                        if (s->pos < 0) continue;
                        if (j >= d->off_mu) err |= rs_range(&rs, s->pos, body_npos(s));
                        else err |= rs_range(&rs, s->vel, body_nvel(s));
                    }
                }
                if (j < d->off_mu)      /* forces that read this reaction */
                    for (int p = lam_start[row_con[row]]; p < lam_start[row_con[row] + 1]; p++) {
                        const dae_body_slot *s = &d->slot[lam_body[p]];
                        err |= rs_range(&rs, s->vel, body_nvel(s));
                    }
            }
        }
        for (int p = xs_start[j]; p < xs_start[j + 1]; p++) err |= rs_add(&rs, xs_rows[p]);
        if (err) { free(col_body); free(col_kind); free(all.v); goto done; }
        qsort(rs.rows.v, (size_t)rs.rows.n, sizeof(int), cmp_int);
        for (int k = 0; k < rs.rows.n; k++)
            if (list_push(&all, rs.rows.v[k])) { free(col_body); free(col_kind); free(all.v); goto done; }
        jac->colptr[j + 1] = all.n;
    }
    free(col_body);
    free(col_kind);
    jac->rowind = all.v;
    jac->nnz = all.n;

    /* row -> columns (transpose), then greedy distance-2 colouring */
    rowptr = calloc((size_t)n + 1, sizeof(int));
    rowcols = malloc(sizeof(int) * (size_t)(jac->nnz > 0 ? jac->nnz : 1));
    color = malloc(sizeof(int) * (size_t)n);
    forbid = malloc(sizeof(int) * (size_t)(n + 1));
    if (!rowptr || !rowcols || !color || !forbid) goto done;
    for (int p = 0; p < jac->nnz; p++) rowptr[jac->rowind[p] + 1]++;
    for (int i = 0; i < n; i++) rowptr[i + 1] += rowptr[i];
    {
        int *fill = calloc((size_t)n, sizeof(int));
        if (!fill) goto done;
        for (int j = 0; j < n; j++)
            for (int p = jac->colptr[j]; p < jac->colptr[j + 1]; p++) {
                int i = jac->rowind[p];
                rowcols[rowptr[i] + fill[i]++] = j;
            }
        free(fill);
    }
    for (int j = 0; j <= n; j++) forbid[j] = -1;
    int ncolors = 0;
    for (int j = 0; j < n; j++) {
        for (int p = jac->colptr[j]; p < jac->colptr[j + 1]; p++) {
            int i = jac->rowind[p];
            for (int q = rowptr[i]; q < rowptr[i + 1]; q++) {
                int j2 = rowcols[q];
                if (j2 < j) forbid[color[j2]] = j;
            }
        }
        int c = 0;
        while (forbid[c] == j) c++;
        color[j] = c;
        if (c + 1 > ncolors) ncolors = c + 1;
    }
    jac->ncolors = ncolors;
    jac->color_start = calloc((size_t)ncolors + 1, sizeof(int));
    jac->color_cols = malloc(sizeof(int) * (size_t)n);
    if (!jac->color_start || !jac->color_cols) goto done;
    for (int j = 0; j < n; j++) jac->color_start[color[j] + 1]++;
    for (int c = 0; c < ncolors; c++) jac->color_start[c + 1] += jac->color_start[c];
    {
        int *fill = calloc((size_t)ncolors, sizeof(int));
        if (!fill) goto done;
        for (int j = 0; j < n; j++) jac->color_cols[jac->color_start[color[j]] + fill[color[j]]++] = j;
        free(fill);
    }
    jac->y1 = malloc(sizeof(double) * (size_t)n);
    jac->yp1 = malloc(sizeof(double) * (size_t)n);
    jac->r1 = malloc(sizeof(double) * (size_t)n);
    jac->hcol = malloc(sizeof(double) * (size_t)n);
    if (!jac->y1 || !jac->yp1 || !jac->r1 || !jac->hcol) goto done;
    if (dae_jac_split_init(jac, d, xs_start, xs_rows)) goto done;
    rc = 0;
done:
    free(cpairs.v); free(fpairs.v); free(incid.v); free(cols.v);
    free(lam_links.v); free(lam_start); free(lam_body);
    free(cadj.start); free(cadj.adj); free(fadj.start); free(fadj.adj);
    free(row_con); free(inc_start); free(inc); free(rowptr); free(rowcols); free(color); free(forbid);
    free(rs.rows.v); free(rs.stamp);
    free(xs_start); free(xs_rows);
    if (rc) dae_jac_free(jac);
    return rc;
}

void dae_jac_free(dae_jac *jac)
{
    free(jac->colptr); free(jac->rowind); free(jac->color_start); free(jac->color_cols);
    free(jac->y1); free(jac->yp1); free(jac->r1); free(jac->hcol);
    dae_jac_split_free(&jac->split);
    memset(jac, 0, sizeof *jac);
}

static int jac_fill_colored(dae_jac *jac, dae_data *d, double t, double cj, const double *y,
                            const double *yp, const double *r, double *data);

/* timed for the benchmark table: the tires evaluated inside count as tire time, not here */
int dae_jac_fill(dae_jac *jac, dae_data *d, double t, double cj, const double *y,
                 const double *yp, const double *r, double *data)
{
    double t0 = phase_clock(), tires0 = phase_total(PHASE_TIRE);
    int st = jac->split.ncolors > 0 ? dae_jac_split_fill(jac, d, t, cj, y, yp, r, data)
                                    : jac_fill_colored(jac, d, t, cj, y, yp, r, data);
    phase_add(PHASE_JACOBIAN, t0 + (phase_total(PHASE_TIRE) - tires0));
    return st;
}

int dae_jac_residuals_per_fill(const dae_jac *jac)
{
    return jac->split.ncolors > 0 ? jac->split.ncolors + 1 : jac->ncolors;
}

void dae_jac_perturb_columns(dae_jac *jac, const int *cols, int k0, int k1, const double *y,
                             const double *yp, double cj)
{
    const double sq = sqrt(DBL_EPSILON);
    for (int k = k0; k < k1; k++) {
        int j = cols[k];
        double h = sq * fmax(fabs(y[j]), 1.0);
        volatile double yj = y[j] + h;   /* the step actually representable */
        h = yj - y[j];
        jac->hcol[j] = h;
        jac->y1[j] = y[j] + h;
        jac->yp1[j] = yp[j] + cj * h;
    }
}

void dae_jac_restore_columns(dae_jac *jac, const int *cols, int k0, int k1, const double *y,
                             const double *yp)
{
    for (int k = k0; k < k1; k++) {
        jac->y1[cols[k]] = y[cols[k]];
        jac->yp1[cols[k]] = yp[cols[k]];
    }
}

static int jac_fill_colored(dae_jac *jac, dae_data *d, double t, double cj, const double *y,
                            const double *yp, const double *r, double *data)
{
    int n = jac->n;
    memcpy(jac->y1, y, sizeof(double) * (size_t)n);
    memcpy(jac->yp1, yp, sizeof(double) * (size_t)n);
    for (int c = 0; c < jac->ncolors; c++) {
        dae_jac_perturb_columns(jac, jac->color_cols, jac->color_start[c], jac->color_start[c + 1], y, yp, cj);
        usersub_set_differencing(d, 1);      /* user routines see dflag = true */
        int st = dae_residual(d, t, jac->y1, jac->yp1, jac->r1);
        usersub_set_differencing(d, 0);
        dae_jac_restore_columns(jac, jac->color_cols, jac->color_start[c], jac->color_start[c + 1], y, yp);
        if (st) return st;
        for (int k = jac->color_start[c]; k < jac->color_start[c + 1]; k++) {
            int j = jac->color_cols[k];
            double inv = 1.0 / jac->hcol[j];
            for (int p = jac->colptr[j]; p < jac->colptr[j + 1]; p++) {
                int i = jac->rowind[p];
                data[p] = (jac->r1[i] - r[i]) * inv;
            }
        }
    }
    return 0;
}
