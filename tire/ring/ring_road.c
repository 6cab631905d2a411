/* The belt's road: wheel frame and road plane (see ring_road.h). */
#include "tire/ring/ring_road.h"

#include <math.h>

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross3(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static int unit3(double *v)
{
    double l = sqrt(dot3(v, v));
    if (!(l > 1e-12)) return -1;
    for (int k = 0; k < 3; k++) v[k] /= l;
    return 0;
}

int ring_wheel_frame_make(const tire_wheel_state *w, const tire_contact *c, ring_wheel_frame *f)
{
    double ey[3] = {w->spin_axis[0], w->spin_axis[1], w->spin_axis[2]}, ex[3], ez[3];
    if (unit3(ey)) return -1;
    if (c) {
        for (int k = 0; k < 3; k++) ex[k] = c->w_axes[0][k];
    } else {
        static const double up[3] = {0.0, 0.0, 1.0};
        cross3(ey, up, ex);
    }
    if (unit3(ex)) return -1;
    cross3(ex, ey, ez);
    for (int k = 0; k < 3; k++) {
        f->origin[k] = w->centre[k];
        f->axis[0][k] = ex[k];
        f->axis[1][k] = ey[k];
        f->axis[2][k] = ez[k];
    }
    return 0;
}

void ring_frame_to_wheel(const ring_wheel_frame *f, const double v[3], double out[3])
{
    for (int a = 0; a < 3; a++) out[a] = dot3(f->axis[a], v);
}

void ring_frame_to_road(const ring_wheel_frame *f, const double v[3], double out[3])
{
    for (int k = 0; k < 3; k++) out[k] = v[0] * f->axis[0][k] + v[1] * f->axis[1][k] + v[2] * f->axis[2][k];
}

int ring_road_plane_at_contact(const road *r, const tire_contact *c, const ring_wheel_frame *f,
                               ring_road_plane *out)
{
    if (!c || !r) return -1;
    road_point rp;
    if (road_query(r, c->point[0], c->point[1], &rp) != 0) return -1;
    double n[3] = {rp.normal[0], rp.normal[1], rp.normal[2]};
    if (unit3(n)) return -1;
    double arm[3] = {c->point[0] - f->origin[0], c->point[1] - f->origin[1], rp.z - f->origin[2]};
    ring_frame_to_wheel(f, n, out->normal);
    out->height = dot3(n, arm);
    out->mu_scale = rp.mu;
    return 0;
}
