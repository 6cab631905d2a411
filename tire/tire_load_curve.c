/* The {pen fz} load curve of a tire property file (see tire_load_curve.h). */
#include "tire/tire_load_curve.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int tire_load_curve_read(const teim_file *f, const teim_block *b, int min_rows, int nonneg_load,
                         tire_load_curve *c, diag_list *d)
{
    memset(c, 0, sizeof *c);
    const teim_table *t = teim_block_table(b, 0);
    if (!t || t->nrows < min_rows) {
        if (min_rows > 1)
            diag_error(d, b->loc, "[%s] needs a {pen fz} table of at least %d rows", b->name,
                       min_rows);
        else
            diag_error(d, b->loc, "[%s] has no {pen fz} table", b->name);
        return 0;
    }
    int cp = teim_table_column(t, "pen"), cf = teim_table_column(t, "fz");
    if (cp < 0 && cf < 0 && t->ncols == 2) {
        cp = 0;
        cf = 1;
    }
    if (cp < 0 || cf < 0) {
        diag_error(d, t->loc, "[%s] needs the columns {pen fz}", b->name);
        return 0;
    }
    double lf = teim_unit_factor(&f->units, "length"), ff = teim_unit_factor(&f->units, "force");
    c->data = malloc(sizeof(double) * 2 * (size_t)t->nrows);
    if (!c->data) return 0;
    double *x = c->data, *y = c->data + t->nrows;
    for (int r = 0; r < t->nrows; r++) {
        double pv = teim_table_number(t, r, cp), fv = teim_table_number(t, r, cf);
        src_loc where = t->cells[r * t->ncols].loc;
        if (!isfinite(pv) || !isfinite(fv)) {
            diag_error(d, where, "[%s] row %d: pen and fz must be numbers", b->name, r + 1);
            return 0;
        }
        x[r] = pv * lf;
        y[r] = fv * ff;
        if (r > 0 && !(x[r] > x[r - 1])) {
            diag_error(d, where, "[%s] row %d: pen must increase from row to row", b->name, r + 1);
            return 0;
        }
        if (nonneg_load && fv < 0) {
            diag_error(d, where, "[%s] row %d: fz = %g: a tire load must be >= 0", b->name, r + 1, fv);
            return 0;
        }
    }
    c->spline.nx = t->nrows;
    c->spline.x = x;
    c->spline.y = y;
    if (expr_spline_prepare(&c->spline) != 0) {
        diag_error(d, t->loc, "[%s]: cannot build the cubic spline", b->name);
        return 0;
    }
    c->present = 1;
    return 1;
}

int tire_load_curve_from_points(const double *x, const double *y, int n, int linear_extrapolate,
                                tire_load_curve *c)
{
    memset(c, 0, sizeof *c);
    if (n < 1) return 0;
    c->data = malloc(sizeof(double) * 2 * (size_t)n);
    if (!c->data) return 0;
    memcpy(c->data, x, sizeof(double) * (size_t)n);
    memcpy(c->data + n, y, sizeof(double) * (size_t)n);
    c->spline.nx = n;
    c->spline.x = c->data;
    c->spline.y = c->data + n;
    c->spline.linear_extrapolate = linear_extrapolate;
    if (expr_spline_prepare(&c->spline) != 0) {
        expr_spline_release(&c->spline);
        return 0;
    }
    c->present = 1;
    return 1;
}

double tire_load_curve_at(const tire_load_curve *c, double pen)
{
    double v = 0.0;
    if (expr_spline_cubic(&c->spline, pen, 0, 0, &v) != 0) return NAN;
    return v;
}

double tire_load_curve_elastic(const tire_load_curve *c, double kz, double rho)
{
    return c->present ? tire_load_curve_at(c, rho) : kz * rho;
}

/* No load without contact: the curve's extrapolation to pen <= 0 is never a bracket. */
static double load_in_contact(const tire_load_curve *c, double scale, double pen)
{
    return pen > 0.0 ? scale * tire_load_curve_at(c, pen) : 0.0;
}

double tire_load_curve_invert(const tire_load_curve *c, double scale, double target, double guess)
{
    double lo = 0.0, hi = guess;
    for (int i = 0; i < 60 && !(load_in_contact(c, scale, hi) >= target); i++) hi *= 2.0;
    for (int i = 0; i < 200; i++) {
        double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        if (load_in_contact(c, scale, mid) < target) lo = mid;
        else hi = mid;
    }
    return 0.5 * (lo + hi);
}

double tire_load_curve_penetration(const tire_load_curve *c, double kz, double fz)
{
    if (!(fz > 0)) return 0.0;
    if (!c->present) return fz / kz;
    return tire_load_curve_invert(c, 1.0, fz, fz / kz);
}

void tire_load_curve_free(tire_load_curve *c)
{
    if (c->present) expr_spline_release(&c->spline);
    free(c->data);
    memset(c, 0, sizeof *c);
}
