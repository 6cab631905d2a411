/* The Newton matrix J = ∂F/∂y + c_j ∂F/∂ẏ of the residual in CSC form for KLU.
 *
 * The sparsity pattern is computed once from the model topology:
 *  - a body's 13 (point mass 6) columns touch the kinematic and dynamic rows of that body and
 *    of every body it is coupled to (through a constraint or a force element, including every
 *    marker a force expression names), the rows Φ and G V − ν of its constraints and its
 *    quaternion-norm row;
 *  - the λ and μ columns of a constraint row touch the rows of its two bodies;
 *  - the user states add their entries (dae_states_pattern in solver/dae_states.h): DIFF and
 *    loop-variable rows in the columns their expressions reach (bodies, DIFFs, loop variables,
 *    transitively through VARVAL), force rows in the columns reached through VARVAL/DIF;
 *  - every diagonal entry is present (structural zeros included).
 * The values are filled by coloured finite differences: columns whose row sets do not overlap
 * share one residual evaluation (greedy distance-2 colouring), with y and ẏ perturbed together
 * (y_j + h, ẏ_j + c_j h) so the quotient is the column of ∂F/∂y + c_j ∂F/∂ẏ.  dae_jac_fill
 * colours on the element-split pattern (below; the design is in jacobian.c's header), in which
 * the body rows are split into the shares of the elements that make them.  The same pattern
 * is written on every call (SUNDIALS zeroes the index arrays; KLU analyses once). */
#ifndef ADMRUN_JACOBIAN_H
#define ADMRUN_JACOBIAN_H

#include "solver/residual_split.h"
#include "solver/state.h"

/* The element-split colouring (solver/jacobian_split.c).  Virtual rows: every recorded share
 * value v (a body's own terms, one element or constraint piece, on one row of one body:
 * solver/residual_split.h), and per residual row i its remainder r_i − Σ_v c_v (the whole row
 * for the rows that are not split).  Columns that reach no common virtual row share a colour.
 * The entry (i, j) is then the sum of the differences of the virtual rows of i that column j
 * reaches:
 *     Σ_{v of i reached} Δc_v  [+ Δr_i − Σ_{v of i} Δc_v  when j reaches the remainder]. */
typedef struct dae_jac_split {
    int ncolors;                     /* 0: not used (it would not save residuals) */
    int *color_start, *color_cols;
    int nrec;                        /* recorded share values */
    int *force_off, *piece_off, *own_off;   /* where the residual records them */
    int *rec_start, *rec;            /* per residual row i: its values rec[rec_start[i] ..] */
    unsigned char *ent_self;         /* per matrix entry: its column reaches row i's remainder */
    int *ent_start, *ent_rec;        /* per matrix entry: the values of row i its column reaches */
    double *rec0, *rec1, *drow;      /* shares at (y, ẏ), perturbed; per row Σ Δc */
    unsigned char *clean_con, *clean_force;   /* per colour (NULL: no re-use): ncon, napplied */
    dae_split_rec recorder;
} dae_jac_split;

typedef struct dae_jac {
    int n, nnz;
    int *colptr, *rowind;      /* the pattern, CSC */
    int ncolors;               /* the plain colouring (the static analysis differences with it) */
    int *color_start, *color_cols;   /* columns of colour c: color_cols[color_start[c] .. +1) */
    double *y1, *yp1, *r1, *hcol;    /* workspace */
    dae_jac_split split;       /* what dae_jac_fill uses when split.ncolors > 0 */
} dae_jac;

/* Returns 0, or -1 when out of memory. */
int dae_jac_init(dae_jac *jac, const dae_data *d);
void dae_jac_free(dae_jac *jac);

/* Fills colptr/rowval/data (each at least n+1 / nnz / nnz long) at (t, y, ẏ) whose residual
 * is r.  Index types are long long to fit any sunindextype; the caller copies.  Returns 0, or
 * the residual's failure code. */
int dae_jac_fill(dae_jac *jac, dae_data *d, double t, double cj, const double *y,
                 const double *yp, const double *r, double *data);

/* The residual evaluations one dae_jac_fill costs (its colours, plus one for the shares at the
 * base point when the split colouring is used). */
int dae_jac_residuals_per_fill(const dae_jac *jac);

/* ---- internal to solver/jacobian*.c ---- */

/* Builds jac->split from the finished pattern (xs: the user-state entries, rows per column, as
 * dae_states_pattern gives them); leaves split.ncolors 0 when it would not pay.  Returns 0 or
 * -1 (memory). */
int dae_jac_split_init(dae_jac *jac, const dae_data *d, const int *xs_start, const int *xs_rows);
void dae_jac_split_free(dae_jac_split *s);
/* The split fill (as dae_jac_fill). */
int dae_jac_split_fill(dae_jac *jac, dae_data *d, double t, double cj, const double *y,
                       const double *yp, const double *r, double *data);
/* Moves the columns cols[k0..k1) of jac->y1/yp1 (copies of y, ẏ) by their steps h (recorded in
 * jac->hcol; ẏ by c_j h, as the Newton matrix dF/dy + c_j dF/dẏ needs), or back to y, ẏ. */
void dae_jac_perturb_columns(dae_jac *jac, const int *cols, int k0, int k1, const double *y,
                             const double *yp, double cj);
void dae_jac_restore_columns(dae_jac *jac, const int *cols, int k0, int k1, const double *y,
                             const double *yp);

#endif
