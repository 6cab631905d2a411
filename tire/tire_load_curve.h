/* A tire's {pen fz} load curve ([DEFLECTION_LOAD_CURVE], [BOTTOMING_CURVE]): read from a teim
 * block into a not-a-knot cubic spline (inter- and extrapolated), evaluated, and inverted.
 * Shared by the Fiala, UA, LuGre and MF 5.x models so the table checks and their error texts
 * are the same in every model. */
#ifndef ADMRUN_TIRE_LOAD_CURVE_H
#define ADMRUN_TIRE_LOAD_CURVE_H

#include "parser/diag.h"
#include "parser/expr_spline.h"
#include "parser/teimorbit.h"

typedef struct tire_load_curve {
    int present;        /* the spline is built */
    expr_spline spline; /* pen (m) -> fz (N) */
    double *data;       /* x then y, owned */
} tire_load_curve;

/* Reads block b's {pen fz} table (columns by name, or the two columns in order when unnamed),
 * pen in the file's [UNITS] LENGTH and fz in its FORCE.  min_rows: fewer rows is an error
 * ("has no {pen fz} table" for 1, "needs a {pen fz} table of at least N rows" above 1).
 * nonneg_load: a negative fz is an error.  Errors name the cell and the block.  1 on success,
 * 0 on error (then c->present is 0; tire_load_curve_free still releases what was read). */
int tire_load_curve_read(const teim_file *f, const teim_block *b, int min_rows, int nonneg_load,
                         tire_load_curve *c, diag_list *d);

/* Builds c from n points given in SI (pen in m, strictly increasing; fz in N), copied: the
 * dataset SPLINE of the 5.2.1 tire.  linear_extrapolate: continue the end tangent lines rather
 * than the end cubics.  1 on success, 0 when the points cannot make a spline or memory runs out
 * (then c->present is 0; tire_load_curve_free still releases c). */
int tire_load_curve_from_points(const double *x, const double *y, int n, int linear_extrapolate,
                                tire_load_curve *c);

/* The curve at pen (NAN when the spline cannot be evaluated). */
double tire_load_curve_at(const tire_load_curve *c, double pen);

/* The elastic load at penetration rho: the curve when present, else kz * rho. */
double tire_load_curve_elastic(const tire_load_curve *c, double kz, double rho);

/* The penetration where scale * curve(pen) reaches target (> 0): bracketed by doubling from
 * guess (> 0, e.g. the linear-stiffness estimate), then bisected to machine precision.  The
 * curve must rise. */
double tire_load_curve_invert(const tire_load_curve *c, double scale, double target, double guess);

/* The penetration at load fz for the models whose elastic load is tire_load_curve_elastic:
 * 0 for fz <= 0, fz / kz without a curve, else the inverse of the curve. */
double tire_load_curve_penetration(const tire_load_curve *c, double kz, double fz);

void tire_load_curve_free(tire_load_curve *c);

#endif
