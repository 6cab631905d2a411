/* The flexible-ring belt: forces on its nodes (see ring_model.h for the model). */
#include "tire/ring/ring_model.h"

#include "tire/ring/ring_tread.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

int ring_model_alloc_tables(ring_model *m)
{
    m->cos0 = malloc((size_t)m->n * sizeof *m->cos0);
    m->sin0 = malloc((size_t)m->n * sizeof *m->sin0);
    m->blk_s = malloc((size_t)m->n_blocks * sizeof *m->blk_s);
    if (!m->cos0 || !m->sin0 || !m->blk_s) {
        ring_model_free_tables(m);
        return -1;
    }
    for (int i = 0; i < m->n; i++) {
        double a = 2.0 * PI * i / m->n;
        m->cos0[i] = cos(a);
        m->sin0[i] = sin(a);
    }
    for (int k = 0; k < m->n_blocks; k++) m->blk_s[k] = (k + 0.5) / m->n_blocks;
    return 0;
}

void ring_model_free_tables(ring_model *m)
{
    free(m->cos0);
    free(m->sin0);
    free(m->blk_s);
    m->cos0 = m->sin0 = m->blk_s = NULL;
}

void ring_reference_state(const ring_model *m, double phi, double *x)
{
    double cp = cos(phi), sp = sin(phi);
    for (int i = 0; i < m->n; i++) {
        double ct = m->cos0[i] * cp - m->sin0[i] * sp, st = m->sin0[i] * cp + m->cos0[i] * sp;
        x[3 * i + 0] = m->r_belt * st;
        x[3 * i + 1] = 0.0;
        x[3 * i + 2] = m->r_belt * ct;
    }
}

static inline int wrap(int i, int n) { return i < 0 ? i + n : (i >= n ? i - n : i); }

/* Turning angle of the belt at node i, in the mid-plane: the angle from chord i-1 -> i to chord
 * i -> i+1 (2 pi / n on the unloaded belt). */
static double turning_angle(const double *x, int n, int i)
{
    const double *pk = x + 3 * wrap(i - 1, n), *pi = x + 3 * i, *pj = x + 3 * wrap(i + 1, n);
    double ax = pi[0] - pk[0], az = pi[2] - pk[2], bx = pj[0] - pi[0], bz = pj[2] - pi[2];
    return atan2(az * bx - ax * bz, ax * bx + az * bz);
}

/* Foundation of node i on the rim; adds the node force to f and the reaction to loads. */
static void foundation(const ring_model *m, const ring_rim *rim, int i, double cp, double sp,
                       const double *x, const double *v, double *f, ring_loads *loads)
{
    double ct = m->cos0[i] * cp - m->sin0[i] * sp, st = m->sin0[i] * cp + m->cos0[i] * sp;
    const double *p = x + 3 * i;
    double dx = p[0] - m->r_belt * st, dy = p[1], dz = p[2] - m->r_belt * ct;
    double ur = dx * st + dz * ct, ut = dx * ct - dz * st;
    double vx = v ? v[3 * i] : 0.0, vy = v ? v[3 * i + 1] : 0.0, vz = v ? v[3 * i + 2] : 0.0;
    /* rates in the turning rim directions: d(e_r)/dt = omega e_t, d(e_t)/dt = -omega e_r */
    double urd = vx * st + vz * ct + rim->omega * ut;
    double utd = vx * ct - vz * st - rim->omega * (m->r_belt + ur);
    double fr = -(m->k_rad * ur + m->c_rad * urd);
    double ft = -(m->k_tan * ut + m->c_tan * utd);
    double fy = -(m->k_lat * dy + m->c_lat * vy);
    double fx = fr * st + ft * ct, fz = fr * ct - ft * st;
    f[3 * i] += fx;
    f[3 * i + 1] += fy;
    f[3 * i + 2] += fz;
    if (loads) {
        /* the rim carries -F at its attachment point r_belt e_r */
        double ax = m->r_belt * st, az = m->r_belt * ct;
        loads->rim_force[0] -= fx;
        loads->rim_force[1] -= fy;
        loads->rim_force[2] -= fz;
        loads->rim_moment[0] -= -az * fy;          /* (a x F)_x = a_y F_z - a_z F_y, a_y = 0 */
        loads->rim_moment[1] -= az * fx - ax * fz;
        loads->rim_moment[2] -= ax * fy;
    }
}

/* Extension, pre-tension and inflation pressure of the chord i -> i+1. */
static void chord(const ring_model *m, int i, const double *x, const double *v, double *f)
{
    int j = wrap(i + 1, m->n);
    const double *pi = x + 3 * i, *pj = x + 3 * j;
    double c[3] = {pj[0] - pi[0], pj[1] - pi[1], pj[2] - pi[2]};
    double len = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    double lxz = sqrt(c[0] * c[0] + c[2] * c[2]);
    if (!(len > 0) || !(lxz > 0)) return;
    double rate = 0.0;
    if (v)
        rate = ((v[3 * j] - v[3 * i]) * c[0] + (v[3 * j + 1] - v[3 * i + 1]) * c[1]
                + (v[3 * j + 2] - v[3 * i + 2]) * c[2]) / len;
    double ext = (m->k_ext * (len - m->chord0) + m->c_ext * rate) / len;
    double tx = m->t0 * c[0] / lxz, tz = m->t0 * c[2] / lxz;
    /* pressure on the chord, outward normal (-c_z, c_x) in the mid-plane, half to each end */
    double px = -0.5 * m->pressure_line * c[2], pz = 0.5 * m->pressure_line * c[0];
    f[3 * i] += ext * c[0] + tx + px;
    f[3 * i + 1] += ext * c[1];
    f[3 * i + 2] += ext * c[2] + tz + pz;
    f[3 * j] += -ext * c[0] - tx + px;
    f[3 * j + 1] += -ext * c[1];
    f[3 * j + 2] += -ext * c[2] - tz + pz;
}

/* In-plane bending spring at node i. */
static void bend_in_plane(const ring_model *m, int i, const double *x, double *f)
{
    int n = m->n, k = wrap(i - 1, n), j = wrap(i + 1, n);
    const double *pk = x + 3 * k, *pi = x + 3 * i, *pj = x + 3 * j;
    double ax = pi[0] - pk[0], az = pi[2] - pk[2], bx = pj[0] - pi[0], bz = pj[2] - pi[2];
    double a2 = ax * ax + az * az, b2 = bx * bx + bz * bz;
    if (!(a2 > 0) || !(b2 > 0)) return;
    double phi = atan2(az * bx - ax * bz, ax * bx + az * bz);
    double moment = m->k_bend_in * (phi - 2.0 * PI / n);
    /* phi = angle(a) - angle(b) with angle(u) = atan2(u_z, u_x):
     * d angle(u)/du = (-u_z, u_x) / |u|^2 */
    double gax = -az / a2, gaz = ax / a2, gbx = -bz / b2, gbz = bx / b2;
    f[3 * k] -= moment * -gax;
    f[3 * k + 2] -= moment * -gaz;
    f[3 * i] -= moment * (gax + gbx);
    f[3 * i + 2] -= moment * (gaz + gbz);
    f[3 * j] -= moment * -gbx;
    f[3 * j + 2] -= moment * -gbz;
}

/* Out-of-plane bending: q_i = w_{i+1} - 2 w_i + w_{i-1} + lambda (w_i - mean w). */
static double lateral_curvature(const double *x, int n, int i, double lambda, double mean)
{
    double w = x[3 * i + 1];
    return x[3 * wrap(i + 1, n) + 1] - 2.0 * w + x[3 * wrap(i - 1, n) + 1] + lambda * (w - mean);
}

static void bend_out_of_plane(const ring_model *m, const double *x, double *f)
{
    int n = m->n;
    double s = sin(PI / n), lambda = 4.0 * s * s, mean = 0.0;
    for (int i = 0; i < n; i++) mean += x[3 * i + 1];
    mean /= n;
    /* dE/dw_l = K (q_{l-1} - 2 q_l + q_{l+1} + lambda q_l); the mean's share sums q, = 0 */
    double q_prev = lateral_curvature(x, n, n - 1, lambda, mean);
    double q_here = lateral_curvature(x, n, 0, lambda, mean);
    double q_first = q_here;
    for (int l = 0; l < n; l++) {
        double q_next = l + 1 < n ? lateral_curvature(x, n, l + 1, lambda, mean) : q_first;
        f[3 * l + 1] -= m->k_bend_out * (q_prev - 2.0 * q_here + q_next + lambda * q_here);
        q_prev = q_here;
        q_here = q_next;
    }
}

ring_road_query ring_road_query_plane(const ring_road_plane *plane)
{
    ring_road_query q;
    memset(&q, 0, sizeof q);
    q.local = ring_road_plane_local;
    q.ctx = plane;
    return q;
}

int ring_road_plane_local(const void *plane, const double q[3], ring_road_local *out)
{
    const ring_road_plane *pl = plane;
    (void)q;
    for (int d = 0; d < 3; d++) {
        out->normal[d] = pl->normal[d];
        out->surface_velocity[d] = 0.0;
    }
    out->height = pl->height;
    out->mu_scale = pl->mu_scale;
    return 0;
}

/* Signed distance of p above the local plane l. */
static inline double plane_gap(const ring_road_local *l, const double *p)
{
    return l->normal[0] * p[0] + l->normal[1] * p[1] + l->normal[2] * p[2] - l->height;
}

/* The road's tangential force r (in t_long, t_lat) on block k of segment i -> i+1 at s along
 * it, standing w_s along the chord normal e: to the two nodes with the weights of its place,
 * and its moment about the block base (w_s e x R, in the mid-plane) as a couple on the
 * segment (forces -+ M / L along e at j and i). */
static void apply_tangential(int i, int j, double s, double w_s, double lxz, double ex, double ez,
                             const double t1[3], const double t2[3], const double r[2], double *f,
                             ring_loads *loads)
{
    double rv[3];
    for (int d = 0; d < 3; d++) rv[d] = r[0] * t1[d] + r[1] * t2[d];
    double couple = w_s * (ez * rv[0] - ex * rv[2]) / lxz;
    for (int d = 0; d < 3; d++) {
        f[3 * i + d] += (1.0 - s) * rv[d];
        f[3 * j + d] += s * rv[d];
        if (loads) loads->road_force[d] += rv[d];
    }
    f[3 * i] += couple * ex;
    f[3 * i + 2] += couple * ez;
    f[3 * j] -= couple * ex;
    f[3 * j + 2] -= couple * ez;
}

/* The friction of one block in contact (ring_tread.c does the block itself): its tangent
 * basis on the local road, the velocity of its undeflected tip relative to the road. */
static void block_friction(const ring_model *m, const ring_road_query *road, ring_tread *tread,
                           int trial, int i, int j, int k, double s, double w_s, double lxz,
                           double ex, double ez, const double tip[3], const double edot[3],
                           const ring_road_local *l, double fn, const double *v, double *f,
                           ring_loads *loads)
{
    const double *nr = l->normal;
    /* t_long: the wheel's x axis in the tangent plane; t_lat = normal x t_long */
    double t1[3] = {1.0 - nr[0] * nr[0], -nr[0] * nr[1], -nr[0] * nr[2]};
    double t1n = sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
    if (!(t1n > 1e-9)) return; /* a road standing across the wheel's travel: no basis */
    for (int d = 0; d < 3; d++) t1[d] /= t1n;
    double t2[3] = {nr[1] * t1[2] - nr[2] * t1[1], nr[2] * t1[0] - nr[0] * t1[2],
                    nr[0] * t1[1] - nr[1] * t1[0]};
    const double *go = road->ground_omega;
    double rel[3], vg[3] = {road->ground_velocity[0] + go[1] * tip[2] - go[2] * tip[1],
                            road->ground_velocity[1] + go[2] * tip[0] - go[0] * tip[2],
                            road->ground_velocity[2] + go[0] * tip[1] - go[1] * tip[0]};
    for (int d = 0; d < 3; d++) {
        double vt = v ? (1.0 - s) * v[3 * i + d] + s * v[3 * j + d] + w_s * edot[d] : 0.0;
        rel[d] = vt - vg[d] - l->surface_velocity[d];
    }
    double b[2] = {t1[0] * rel[0] + t1[1] * rel[1] + t1[2] * rel[2],
                   t2[0] * rel[0] + t2[1] * rel[1] + t2[2] * rel[2]};
    double r[2];
    int sliding = ring_tread_block(tread, m, i * m->n_blocks + k, fn, b, l->mu_scale, trial, r);
    if (loads) loads->blocks_sliding += sliding;
    apply_tangential(i, j, s, w_s, lxz, ex, ez, t1, t2, r, f, loads);
}

/* The blocks of segment i -> i+1 against the road.  The normal forces are summed per road
 * normal and applied when the normal changes (once per segment on a plane: the arithmetic of
 * a single plane, bit for bit). */
static void tread_segment(const ring_model *m, int i, const ring_road_query *road,
                          ring_tread *tread, int trial, const double *x, const double *v,
                          double *f, ring_loads *loads)
{
    int n = m->n, j = wrap(i + 1, n), nb = m->n_blocks;
    int with_friction = tread != NULL;
    const double *pi = x + 3 * i, *pj = x + 3 * j;
    ring_road_local li, lj;
    double gi = road->local(road->ctx, pi, &li) == 0 ? plane_gap(&li, pi) : INFINITY;
    double gj = road->local(road->ctx, pj, &lj) == 0 ? plane_gap(&lj, pj) : INFINITY;
    double c[3] = {pj[0] - pi[0], pj[1] - pi[1], pj[2] - pi[2]};
    double lxz = sqrt(c[0] * c[0] + c[2] * c[2]);
    /* far from the road: a block tip is at most h_tread + the arc's rise below the chord */
    if ((gi > m->h_tread + m->chord0 && gj > m->h_tread + m->chord0) || !(lxz > 0)) {
        if (with_friction && trial)
            for (int k = 0; k < nb; k++) ring_tread_block_free(tread, m, i * nb + k);
        return;
    }
    double ex = -c[2] / lxz, ez = c[0] / lxz; /* outward normal of the chord, mid-plane */
    /* rise of the arc over the chord at s: phi_mean L s (1 - s) / 2 (a circle's sagitta) */
    double rise = 0.25 * (turning_angle(x, n, i) + turning_angle(x, n, j)) * lxz;
    double edot[3] = {0.0, 0.0, 0.0};
    if (v && with_friction) {
        /* e = (-c_z, 0, c_x) / lxz turns with the chord */
        double cdx = v[3 * j] - v[3 * i], cdz = v[3 * j + 2] - v[3 * i + 2];
        double along = (c[0] * cdx + c[2] * cdz) / (lxz * lxz);
        edot[0] = -cdz / lxz - ex * along;
        edot[2] = cdx / lxz - ez * along;
    }
    ring_road_local l, acc_l;
    int have_acc = 0;
    double fi = 0.0, fj = 0.0;
    for (int k = 0; k < nb; k++) {
        double s = m->blk_s[k], w_s = rise * s * (1.0 - s) + m->h_tread;
        double tip[3] = {pi[0] + s * c[0] + w_s * ex, pi[1] + s * c[1], pi[2] + s * c[2] + w_s * ez};
        if (road->local(road->ctx, tip, &l) != 0) {
            if (with_friction && trial) ring_tread_block_free(tread, m, i * nb + k);
            continue;
        }
        const double *nr = l.normal;
        if (have_acc && memcmp(nr, acc_l.normal, sizeof acc_l.normal) != 0) {
            for (int d = 0; d < 3; d++) {
                f[3 * i + d] += fi * acc_l.normal[d];
                f[3 * j + d] += fj * acc_l.normal[d];
                if (loads) loads->road_force[d] += (fi + fj) * acc_l.normal[d];
            }
            fi = fj = 0.0;
        }
        acc_l = l;
        have_acc = 1;
        double gk = nr[0] * pi[0] + nr[1] * pi[1] + nr[2] * pi[2] - l.height;
        double en = nr[0] * ex + nr[2] * ez;
        double cn = nr[0] * c[0] + nr[1] * c[1] + nr[2] * c[2];
        double gap = gk + s * cn + (rise * s * (1.0 - s) + m->h_tread) * en;
        double fn = 0.0;
        if (gap < 0.0) {
            double vin = 0.0, vjn = 0.0;
            if (v) {
                vin = nr[0] * v[3 * i] + nr[1] * v[3 * i + 1] + nr[2] * v[3 * i + 2];
                vjn = nr[0] * v[3 * j] + nr[1] * v[3 * j + 1] + nr[2] * v[3 * j + 2];
            }
            double rate = (1.0 - s) * vin + s * vjn; /* d(gap)/dt; compression rate is -rate */
            /* the damper's share is limited to the spring's, so the force starts from 0 at
             * touch-down (a plain spring-damper would jump by c times the approach speed:
             * a discontinuity the integrator's Newton iterations cycle on at speed) */
            double elastic = m->k_blk_n * -gap, damper = m->c_blk_n * -rate;
            fn = elastic + fmax(-elastic, fmin(elastic, damper));
        }
        if (!(fn > 0.0)) {
            if (with_friction && trial) ring_tread_block_free(tread, m, i * nb + k);
            continue;
        }
        fi += (1.0 - s) * fn;
        fj += s * fn;
        if (loads) loads->blocks_in_contact++;
        if (with_friction)
            block_friction(m, road, tread, trial, i, j, k, s, w_s, lxz, ex, ez, tip, edot, &l, fn,
                           v, f, loads);
    }
    if (!have_acc) return;
    for (int d = 0; d < 3; d++) {
        f[3 * i + d] += fi * acc_l.normal[d];
        f[3 * j + d] += fj * acc_l.normal[d];
        if (loads) loads->road_force[d] += (fi + fj) * acc_l.normal[d];
    }
}

void ring_belt_forces_road(const ring_model *m, const ring_rim *rim, const ring_road_query *road,
                           ring_tread *tread, int trial, const double *x, const double *v,
                           double *f, ring_loads *loads)
{
    int n = m->n;
    memset(f, 0, (size_t)(3 * n) * sizeof *f);
    if (loads) memset(loads, 0, sizeof *loads);
    double cp = cos(rim->phi), sp = sin(rim->phi);
    for (int i = 0; i < n; i++) {
        foundation(m, rim, i, cp, sp, x, v, f, loads);
        chord(m, i, x, v, f);
        bend_in_plane(m, i, x, f);
    }
    bend_out_of_plane(m, x, f);
    if (road)
        for (int i = 0; i < n; i++) tread_segment(m, i, road, tread, trial, x, v, f, loads);
    else if (tread && trial)
        for (int b = 0; b < tread->blocks; b++) ring_tread_block_free(tread, m, b);
}

void ring_belt_forces(const ring_model *m, const ring_rim *rim, const ring_road_plane *road,
                      const double *x, const double *v, double *f, ring_loads *loads)
{
    if (!road) {
        ring_belt_forces_road(m, rim, NULL, NULL, 0, x, v, f, loads);
        return;
    }
    ring_road_query q = ring_road_query_plane(road);
    ring_belt_forces_road(m, rim, &q, NULL, 0, x, v, f, loads);
}

/* Linear interpolation in a table of three rising abscissae, constant outside. */
static double interp3(const double *xs, const double *ys, double x)
{
    if (x <= xs[0]) return ys[0];
    if (x >= xs[2]) return ys[2];
    int k = x < xs[1] ? 0 : 1;
    double t = (x - xs[k]) / (xs[k + 1] - xs[k]);
    return ys[k] + t * (ys[k + 1] - ys[k]);
}

/* 3 t^2 - 2 t^3 on [0, 1]: 0 and 1 at the ends with zero slope there. */
static double smoothstep(double t)
{
    return t * t * (3.0 - 2.0 * t);
}

double ring_friction_mu(const ring_friction *fr, double p, double vs)
{
    double adh = interp3(fr->pressure, fr->adhesion, p);
    double sli = interp3(fr->pressure, fr->sliding, p);
    double blo = interp3(fr->pressure, fr->blocking, p);
    vs = fabs(vs);
    if (vs <= fr->v_sliding) return adh + (sli - adh) * smoothstep(vs / fr->v_sliding);
    if (vs >= fr->v_blocking) return blo;
    double t = log(vs / fr->v_sliding) / log(fr->v_blocking / fr->v_sliding);
    return sli + (blo - sli) * smoothstep(t);
}
