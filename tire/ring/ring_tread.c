/* Tread-block friction of the ring tire (see ring_tread.h for the model). */
#include "tire/ring/ring_tread.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAX_ITER 40
/* A shear below this (m) is flushed to zero: a block off the road relaxes by c / a per step
 * and would otherwise creep into subnormal numbers. */
#define S_FLUSH 1e-15

int ring_tread_init(ring_tread *t, const ring_model *m)
{
    memset(t, 0, sizeof *t);
    t->blocks = m->n * m->n_blocks;
    t->eps = 0.01 * m->friction.v_sliding;
    size_t nb = (size_t)t->blocks;
    double **two[] = {&t->s, &t->sdot, &t->s_star, &t->s1, &t->sdot1};
    double **one[] = {&t->ubar, &t->w1, &t->n1, &t->w};
    for (size_t i = 0; i < sizeof two / sizeof two[0]; i++)
        if (!(*two[i] = calloc(2 * nb, sizeof(double)))) goto fail;
    for (size_t i = 0; i < sizeof one / sizeof one[0]; i++)
        if (!(*one[i] = calloc(nb, sizeof(double)))) goto fail;
    if (!(t->eps > 0.0)) t->eps = 1e-3;
    return 0;
fail:
    ring_tread_free(t);
    return -1;
}

void ring_tread_free(ring_tread *t)
{
    double *arrs[] = {t->s, t->sdot, t->s_star, t->s1, t->sdot1, t->ubar, t->w1, t->n1, t->w};
    for (size_t i = 0; i < sizeof arrs / sizeof arrs[0]; i++) free(arrs[i]);
    memset(t, 0, sizeof *t);
}

void ring_tread_begin_step(ring_tread *t, double h, double theta)
{
    t->h = h;
    t->theta = theta;
    double g = h * (1.0 - theta);
    for (int i = 0; i < 2 * t->blocks; i++) t->s_star[i] = t->s[i] + g * t->sdot[i];
}

/* The coefficient a = c + k h theta of the step; explicit Euler on an undamped tread would
 * make it 0 (an instantly snapping block), so a small floor keeps the solve defined. */
static double step_coefficient(const ring_tread *t, const ring_model *m)
{
    double k = m->k_blk_t;
    return fmax(m->c_blk_t + k * t->h * t->theta, 1e-3 * k * t->h);
}

void ring_tread_block_free(ring_tread *t, const ring_model *m, int block)
{
    /* R = k s1 + c s1' = 0 with s1 = s* + (a - c) / k s1' */
    double k = m->k_blk_t, a = step_coefficient(t, m), keep = m->c_blk_t / a;
    for (int d = 0; d < 2; d++) {
        double ss = t->s_star[2 * block + d], s1 = ss * keep;
        if (fabs(s1) < S_FLUSH) s1 = 0.0;
        t->s1[2 * block + d] = s1;
        t->sdot1[2 * block + d] = -k * ss / a;
    }
    t->w1[block] = 0.0;
    t->n1[block] = 0.0;
}

/* The u >= 0 of a u + f u / sqrt(u^2 + eps^2) = q (f = mu N >= 0, q >= 0).  The left side is
 * increasing and concave, so Newton from a lower bound climbs monotonically to the root. */
static double sliding_speed(double a, double f, double eps, double q)
{
    if (!(q > 0.0)) return 0.0;
    if (!(f > 0.0)) return q / a;
    /* lower bounds: the unregularised sliding speed, or the linearised sticking creep */
    double u = q > f ? (q - f) / a : q * eps / (f + a * eps);
    for (int it = 0; it < MAX_ITER; it++) {
        double r = sqrt(u * u + eps * eps);
        double g = a * u + f * u / r - q;
        double dg = a + f * eps * eps / (r * r * r);
        double du = -g / dg;
        u += du;
        if (fabs(du) <= 1e-13 * (u + eps)) break;
    }
    return u;
}

int ring_tread_block(ring_tread *t, const ring_model *m, int block, double n_force,
                     const double b[2], double mu_scale, int trial, double r[2])
{
    double k = m->k_blk_t, c = m->c_blk_t;
    double half_vs = 0.5 * m->friction.v_sliding;
    if (!trial) {
        for (int d = 0; d < 2; d++) r[d] = k * t->s[2 * block + d] + c * t->sdot[2 * block + d];
        return t->w[block] > half_vs;
    }
    if (!(n_force > 0.0)) {
        ring_tread_block_free(t, m, block);
        r[0] = r[1] = 0.0;
        return 0;
    }
    double a = step_coefficient(t, m), ht = a - c; /* = k h theta (or the floor) */
    const double *ss = t->s_star + 2 * block;
    double big_a[2] = {k * ss[0] - a * b[0], k * ss[1] - a * b[1]};
    double q = sqrt(big_a[0] * big_a[0] + big_a[1] * big_a[1]);
    double mu = mu_scale * ring_friction_mu(&m->friction, n_force / m->blk_area, t->ubar[block]);
    double u = sliding_speed(a, mu * n_force, t->eps, q);
    double *s1 = t->s1 + 2 * block, *sd1 = t->sdot1 + 2 * block;
    for (int d = 0; d < 2; d++) {
        double w = q > 0.0 ? -u * big_a[d] / q : 0.0;
        sd1[d] = w - b[d];
        s1[d] = ss[d] + ht / k * sd1[d];
        r[d] = k * s1[d] + c * sd1[d];
    }
    t->w1[block] = u;
    t->n1[block] = n_force;
    return u > half_vs;
}

void ring_tread_accept(ring_tread *t, const ring_model *m)
{
    size_t n2 = 2 * (size_t)t->blocks;
    memcpy(t->s, t->s1, n2 * sizeof *t->s);
    memcpy(t->sdot, t->sdot1, n2 * sizeof *t->sdot);
    for (int i = 0; i < t->blocks; i++) {
        double n = t->n1[i], u = t->w1[i];
        t->w[i] = u;
        if (!(n > 0.0)) {
            t->ubar[i] = 0.0;
            continue;
        }
        /* ubar' = (u - ubar) rate, rate = max(u, ubar) / l, l = 2 N / k: implicit Euler */
        double hr = t->h * fmax(u, t->ubar[i]) * m->k_blk_t / (2.0 * n);
        t->ubar[i] = (t->ubar[i] + hr * u) / (1.0 + hr);
    }
}
