/* PAC MC's cross-section contact (see pacmc_contact.h for the geometry). */
#include "tire/pacmc_contact.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MIN_ROWS 4 /* the not-a-knot spline is exact for cubics from four rows on */

int pacmc_crown_load(const teim_file *f, double r0, pacmc_crown *c, diag_list *d)
{
    memset(c, 0, sizeof *c);
    c->r0 = r0;
    const teim_block *b = teim_find_block(f, "SECTION_PROFILE_TABLE");
    if (!b) return 0;
    const teim_table *t = teim_block_table(b, 0);
    if (!t || t->nrows < MIN_ROWS) {
        diag_error(d, b->loc, "[SECTION_PROFILE_TABLE] needs an {x y} table of at least %d rows "
                   "(the section height y across the tread, from the crown x = 0 to the edge)",
                   MIN_ROWS);
        return -1;
    }
    int cx = teim_table_column(t, "x"), cy = teim_table_column(t, "y");
    if (cx < 0 && cy < 0 && t->ncols == 2) {
        cx = 0;
        cy = 1;
    }
    if (cx < 0 || cy < 0) {
        diag_error(d, t->loc, "[SECTION_PROFILE_TABLE] needs the columns {x y}");
        return -1;
    }
    double lf = teim_unit_factor(&f->units, "length");
    c->data = malloc(sizeof(double) * 2 * (size_t)t->nrows);
    if (!c->data) return -1;
    double *x = c->data, *y = c->data + t->nrows;
    for (int r = 0; r < t->nrows; r++) {
        double xv = teim_table_number(t, r, cx), yv = teim_table_number(t, r, cy);
        src_loc where = t->cells[r * t->ncols].loc;
        if (!isfinite(xv) || !isfinite(yv) || !isfinite(lf)) {
            diag_error(d, where, "[SECTION_PROFILE_TABLE] row %d: x and y must be numbers", r + 1);
            goto fail;
        }
        x[r] = xv * lf;
        y[r] = yv * lf;
        if (r == 0 && xv != 0.0) {
            diag_error(d, where, "[SECTION_PROFILE_TABLE] row 1: x = %g: the profile starts at the "
                       "wheel plane, x = 0 (it is symmetric: give x >= 0 only)", xv);
            goto fail;
        }
        if (r > 0 && !(x[r] > x[r - 1])) {
            diag_error(d, where, "[SECTION_PROFILE_TABLE] row %d: x must increase from row to row",
                       r + 1);
            goto fail;
        }
        if (r > 0 && !(y[r] > y[r - 1])) {
            diag_error(d, where, "[SECTION_PROFILE_TABLE] row %d: y = %g: the section height must "
                       "increase monotonically away from the crown", r + 1, yv);
            goto fail;
        }
    }
    for (int r = t->nrows - 1; r >= 0; r--) y[r] -= y[0]; /* from the crown */
    if (!(y[t->nrows - 1] < r0)) {
        diag_error(d, t->cells[(t->nrows - 1) * t->ncols].loc, "[SECTION_PROFILE_TABLE]: the "
                   "profile drops %g m, more than UNLOADED_RADIUS %g m", y[t->nrows - 1], r0);
        goto fail;
    }
    c->spline.nx = t->nrows;
    c->spline.x = x;
    c->spline.y = y;
    if (expr_spline_prepare(&c->spline) != 0) {
        diag_error(d, t->loc, "[SECTION_PROFILE_TABLE]: cannot build the cubic spline");
        goto fail;
    }
    c->x_max = x[t->nrows - 1];
    c->profile = 1;
    return 0;
fail:
    free(c->data);
    c->data = NULL;
    return -1;
}

void pacmc_crown_free(pacmc_crown *c)
{
    if (c->profile) expr_spline_release(&c->spline);
    free(c->data);
    memset(c, 0, sizeof *c);
}

static double profile(const pacmc_crown *c, double x, int order)
{
    double v = 0.0;
    expr_spline_cubic(&c->spline, x, 0.0, order, &v);
    return v;
}

/* The root of y'(x) = slope on [0, x_max] (y'(0) <= slope <= y'(x_max)): Newton's steps on
 * y' - slope kept inside a bracket that bisection shrinks whenever a step leaves it. */
static double where_slope(const pacmc_crown *c, double slope)
{
    double lo = 0.0, hi = c->x_max, x = 0.5 * (lo + hi);
    for (int it = 0; it < 100; it++) {
        double g = profile(c, x, 1) - slope, dg = profile(c, x, 2);
        if (g == 0.0) return x;
        if (g < 0.0) lo = x;
        else hi = x;
        double next = dg > 0.0 ? x - g / dg : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (fabs(next - x) <= 1e-15 * c->x_max || hi - lo <= 1e-15 * c->x_max) return next;
        x = next;
    }
    return x;
}

void pacmc_crown_at(const pacmc_crown *c, double gamma, pacmc_crown_point *pt)
{
    memset(pt, 0, sizeof *pt);
    double g = fabs(gamma), sg = gamma < 0.0 ? -1.0 : 1.0;
    double s = 0.0, drop = 0.0;
    if (c->profile && g > 0.0) {
        double slope = tan(g);
        if (profile(c, c->x_max, 1) <= slope) {
            s = c->x_max;
            pt->at_edge = 1;
        } else if (profile(c, 0.0, 1) < slope) {
            s = where_slope(c, slope);
        }
        drop = profile(c, s, 0);
    }
    pt->s = sg * s;
    pt->drop = drop;
    pt->depth = s * sin(g) + (c->r0 - drop) * cos(g);
    pt->y_foot = pt->s * cos(gamma) - (c->r0 - drop) * sin(gamma);
}

void pacmc_crown_geometry(const pacmc_crown *c, const pacmc_crown_point *pt, double gamma,
                          double rho, pacmc_geometry *g)
{
    if (!c->profile) { /* the disc: P = C, rho radial */
        g->rl = c->r0 - rho;
        g->height = g->rl * cos(gamma);
        g->contact_y = 0.0;
        return;
    }
    g->height = pt->depth - rho;
    g->rl = sqrt(pt->y_foot * pt->y_foot + g->height * g->height);
    g->contact_y = pt->y_foot + g->height * tan(gamma);
}
