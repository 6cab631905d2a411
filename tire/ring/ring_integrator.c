/* The belt's theta-method integrator (see ring_integrator.h). */
#include "tire/ring/ring_integrator.h"

#include "tire/ring/ring_tread.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <klu.h>

#define MAX_NEWTON 20
#define SLOW_RATE 0.2
/* Newton stops when the velocity update is below this (m/s): far below any belt motion of
 * interest and above the round-off of the stiffest chord forces. */
#define VEL_TOL 1e-9
#define FD_X 1e-8  /* m */
#define FD_V 1e-5  /* m/s */

/* The pattern of the iteration matrix: column 3 i + c has the rows of nodes i - 2 .. i + 2
 * (cyclic), ascending; KLU's symbolic analysis of it, once. */
static int setup_sparse(ring_integrator *it)
{
    int n = it->m->n, dofs = it->dofs, per_col = n >= 5 ? 15 : 3 * n;
    it->csc_p = malloc((size_t)(dofs + 1) * sizeof *it->csc_p);
    it->csc_i = malloc((size_t)dofs * (size_t)per_col * sizeof *it->csc_i);
    it->csc_x = malloc((size_t)dofs * (size_t)per_col * sizeof *it->csc_x);
    klu_common *common = malloc(sizeof *common);
    it->klu_common = common;
    if (!it->csc_p || !it->csc_i || !it->csc_x || !common) return -1;
    int nz = 0;
    for (int col = 0; col < dofs; col++) {
        int i = col / 3;
        it->csc_p[col] = nz;
        for (int node = 0; node < n; node++) {
            int d = node - i;
            if (d > n / 2) d -= n;
            if (d < -n / 2) d += n;
            if (n >= 5 && (d < -2 || d > 2)) continue;
            for (int rc = 0; rc < 3; rc++) it->csc_i[nz++] = 3 * node + rc;
        }
    }
    it->csc_p[dofs] = nz;
    klu_defaults(common);
    it->klu_symbolic = klu_analyze(dofs, it->csc_p, it->csc_i, common);
    return it->klu_symbolic ? 0 : -1;
}

int ring_integrator_init(ring_integrator *it, const ring_model *m, double h, double theta)
{
    memset(it, 0, sizeof *it);
    it->m = m;
    it->dofs = ring_dofs(m);
    it->h = h;
    it->theta = theta;
    size_t n = (size_t)it->dofs;
    double **vecs[] = {&it->x, &it->v, &it->f0, &it->f1, &it->x1, &it->v1, &it->r, &it->xt,
                       &it->ft, &it->fb, &it->v_prev};
    for (size_t i = 0; i < sizeof vecs / sizeof vecs[0]; i++)
        if (!(*vecs[i] = calloc(n, sizeof(double)))) goto fail;
    it->jdata = malloc(n * n * sizeof *it->jdata);
    it->jcols = malloc(n * sizeof *it->jcols);
    it->piv = malloc(n * sizeof *it->piv);
    if (!it->jdata || !it->jcols || !it->piv) goto fail;
    for (size_t j = 0; j < n; j++) it->jcols[j] = it->jdata + j * n;
    if (setup_sparse(it) != 0) goto fail;
    ring_reference_state(m, 0.0, it->x);
    return 0;
fail:
    ring_integrator_free(it);
    return -1;
}

void ring_integrator_free(ring_integrator *it)
{
    if (it->tread) {
        ring_tread_free(it->tread);
        free(it->tread);
    }
    double *vecs[] = {it->x, it->v, it->f0, it->f1, it->x1, it->v1, it->r, it->xt, it->ft, it->fb,
                      it->v_prev};
    for (size_t i = 0; i < sizeof vecs / sizeof vecs[0]; i++) free(vecs[i]);
    free(it->jdata);
    free(it->jcols);
    free(it->piv);
    klu_common *common = it->klu_common;
    if (common) {
        klu_symbolic *sym = it->klu_symbolic;
        klu_numeric *num = it->klu_numeric;
        if (num) klu_free_numeric(&num, common);
        if (sym) klu_free_symbolic(&sym, common);
        free(common);
    }
    free(it->csc_p);
    free(it->csc_i);
    free(it->csc_x);
    memset(it, 0, sizeof *it);
}

int ring_integrator_enable_tread(ring_integrator *it)
{
    if (it->tread) return 0;
    it->tread = malloc(sizeof *it->tread);
    if (!it->tread || ring_tread_init(it->tread, it->m) != 0) {
        free(it->tread);
        it->tread = NULL;
        return -1;
    }
    return 0;
}

/* The belt forces at the step's start (trial 0: the blocks' stored states) or at a trial end
 * state (trial 1: the blocks' end-of-step solve). */
static void forces(const ring_integrator *it, const ring_rim *rim, const ring_road_query *road,
                   int trial, const double *x, const double *v, double *f)
{
    ring_belt_forces_road(it->m, rim, road, it->tread, trial, x, v, f, NULL);
}

void ring_integrator_forces(const ring_integrator *it, const ring_rim *rim,
                            const ring_road_query *road, double *f, ring_loads *loads)
{
    ring_belt_forces_road(it->m, rim, road, it->tread, 0, it->x, it->v, f, loads);
}

static int colour_count(int n)
{
    for (int c = 5; c <= 10; c++)
        if (n % c == 0 || n % c >= 5) return c;
    return n;
}

/* The iteration matrix at (x1, v1): m I - h theta (dF/dv + h theta dF/dx).  A node's force
 * depends on the nodes up to two away (chords, bending, blocks); the lateral bending's mean
 * couples all nodes weakly (4 sin^2(pi/n) / n) and is left out of the matrix, which only slows
 * Newton a little. */
static int build_matrix(ring_integrator *it, const ring_rim *rim, const ring_road_query *road)
{
    const ring_model *m = it->m;
    int n = m->n, dofs = it->dofs, nc = colour_count(n);
    double ht = it->h * it->theta;
    memset(it->jdata, 0, (size_t)dofs * (size_t)dofs * sizeof *it->jdata);
    forces(it, rim, road, 1, it->x1, it->v1, it->fb);
    for (int which = 0; which < 2; which++) {
        double step = which ? FD_V : FD_X, scale = which ? ht : ht * ht;
        for (int c = 0; c < nc; c++)
            for (int comp = 0; comp < 3; comp++) {
                memcpy(it->xt, it->x1, (size_t)dofs * sizeof(double));
                memcpy(it->r, it->v1, (size_t)dofs * sizeof(double));
                double *var = which ? it->r : it->xt;
                for (int i = c; i < n; i += nc) var[3 * i + comp] += step;
                forces(it, rim, road, 1, it->xt, it->r, it->ft);
                for (int i = c; i < n; i += nc) {
                    int col = 3 * i + comp;
                    for (int d = -2; d <= 2; d++) {
                        int node = (i + d + n) % n;
                        for (int rc = 0; rc < 3; rc++) {
                            int row = 3 * node + rc;
                            it->jcols[col][row] -= scale * (it->ft[row] - it->fb[row]) / step;
                        }
                    }
                }
            }
    }
    for (int k = 0; k < dofs; k++) it->jcols[k][k] += m->m_node;
    it->matrix_builds++;
    for (int col = 0; col < dofs; col++)
        for (int q = it->csc_p[col]; q < it->csc_p[col + 1]; q++)
            it->csc_x[q] = it->jcols[col][it->csc_i[q]];
    klu_common *common = it->klu_common;
    klu_numeric *num = it->klu_numeric;
    if (num) klu_free_numeric(&num, common);
    num = klu_factor(it->csc_p, it->csc_i, it->csc_x, it->klu_symbolic, common);
    it->klu_numeric = num;
    it->have_matrix = num != NULL;
    return it->have_matrix ? 0 : -1;
}

/* Newton on v1; returns 0 when converged. */
/* Newton on v1; returns 0 when converged.  With a kept matrix it gives up early (so the
 * caller rebuilds the matrix) when the updates shrink by less than SLOW_RATE per iteration:
 * the contact set and the blocks' stick/slip change as the belt rolls, and a stale matrix
 * then costs more iterations than a fresh one. */
static int solve_step(ring_integrator *it, const ring_rim *rim, const ring_road_query *road,
                      int fresh_matrix)
{
    const ring_model *m = it->m;
    int dofs = it->dofs;
    double h = it->h, th = it->theta, d_prev = 0.0;
    if (fresh_matrix && build_matrix(it, rim, road) != 0) return -1;
    for (int k = 0; k < MAX_NEWTON; k++) {
        for (int i = 0; i < dofs; i++)
            it->x1[i] = it->x[i] + h * ((1.0 - th) * it->v[i] + th * it->v1[i]);
        forces(it, rim, road, 1, it->x1, it->v1, it->f1);
        for (int i = 0; i < dofs; i++)
            it->r[i] = -(m->m_node * (it->v1[i] - it->v[i])
                         - h * ((1.0 - th) * it->f0[i] + th * it->f1[i]));
        if (!klu_solve(it->klu_symbolic, it->klu_numeric, dofs, 1, it->r, it->klu_common))
            return -1;
        double dmax = 0.0;
        for (int i = 0; i < dofs; i++) {
            it->v1[i] += it->r[i];
            dmax = fmax(dmax, fabs(it->r[i]));
        }
        it->newton_iterations++;
        if (!(dmax == dmax)) return -1;
        if (dmax < VEL_TOL) {
            for (int i = 0; i < dofs; i++)
                it->x1[i] = it->x[i] + h * ((1.0 - th) * it->v[i] + th * it->v1[i]);
            return 0;
        }
        if (!fresh_matrix && k >= 1 && dmax > SLOW_RATE * d_prev) return -1;
        d_prev = dmax;
    }
    return -1;
}

int ring_integrator_step(ring_integrator *it, const ring_rim *rim, const ring_road_plane *road)
{
    if (!road) return ring_integrator_step_road(it, rim, NULL);
    ring_road_query q = ring_road_query_plane(road);
    return ring_integrator_step_road(it, rim, &q);
}

/* The blocks' states go with the belt's: the end-of-step solve of the last force evaluation
 * (at the last Newton iterate, whose velocity differs from the accepted one by less than
 * VEL_TOL) is what the step keeps. */
int ring_integrator_step_road(ring_integrator *it, const ring_rim *rim,
                              const ring_road_query *road)
{
    const ring_model *m = it->m;
    int dofs = it->dofs;
    double h = it->h;
    forces(it, rim, road, 0, it->x, it->v, it->f0);
    if (it->tread) ring_tread_begin_step(it->tread, h, it->theta);
    if (it->theta == 0.0) { /* explicit Euler */
        for (int i = 0; i < dofs; i++) {
            it->x[i] += h * it->v[i];
            it->v[i] += h * it->f0[i] / m->m_node;
        }
        if (it->tread) {
            /* the blocks' explicit step: their end states at the new belt state */
            forces(it, rim, road, 1, it->x, it->v, it->f1);
            ring_tread_accept(it->tread, m);
        }
        return 0;
    }
    /* predictor: the velocity extrapolated from the last two steps (the first step: the
     * explicit step's velocity, which overshoots on the stiff belt) */
    for (int i = 0; i < dofs; i++) {
        it->v1[i] = it->have_prev ? 2.0 * it->v[i] - it->v_prev[i]
                                  : it->v[i] + h * it->f0[i] / m->m_node;
        it->x1[i] = it->x[i] + h * it->v[i];
    }
    int ok = it->have_matrix && solve_step(it, rim, road, 0) == 0;
    if (!ok) {
        for (int i = 0; i < dofs; i++) {
            it->v1[i] = it->v[i];
            it->x1[i] = it->x[i];
        }
        if (solve_step(it, rim, road, 1) != 0) return -1;
    }
    memcpy(it->v_prev, it->v, (size_t)dofs * sizeof(double));
    it->have_prev = 1;
    memcpy(it->x, it->x1, (size_t)dofs * sizeof(double));
    memcpy(it->v, it->v1, (size_t)dofs * sizeof(double));
    if (it->tread) ring_tread_accept(it->tread, m);
    return 0;
}
