/* Tread-block friction of the ring tire: the tangential (longitudinal and lateral) shear of
 * every block, sticking to the road up to mu N and sliding beyond.
 *
 * The block (see ring_model.h for where it sits): its base moves with the belt, its tip
 * touches the road; the tip is displaced from the base's undeflected tip point by the shear
 * s = (s_long, s_lat), measured in the road's tangent plane along t_long = the wheel's x axis
 * projected on that plane and t_lat = normal x t_long.  The block is massless, so the road's
 * tangential force on the tip equals the shear force and goes on to the belt:
 *     R = k s + c s',  k = k_blk_t, c = damping_tread_rubber * k_blk_t (the seed's definition),
 * and the road limits it by the regularised Coulomb law
 *     R = -mu N w / sqrt(|w|^2 + eps^2),   w = b + s' the tip's sliding velocity,
 * b the velocity of the undeflected tip point relative to the road (tangential), N the block's
 * normal force.  eps = 1 % of sliding_velocity: a sticking block creeps at most that fast.
 *
 * One step of the ring integrator (theta = BDF_parameter, h the step): with
 * s* = s0 + h (1 - theta) s0' the block's end state is s1 = s* + h theta s1', and the two
 * equations give, with a = c + k h theta and A = k s* - a b,
 *     a w + mu N w / sqrt(|w|^2 + eps^2) = -A,
 * so w = -u A / |A| with the one scalar u >= 0 of  a u + mu N u / sqrt(u^2 + eps^2) = |A|
 * (monotone in u: unique; solved by a safeguarded Newton).  Then s1' = w - b, s1 = s* +
 * h theta s1', R1 = k s1 + c s1' (= mu N u / sqrt(u^2 + eps^2) along A).  Sticking (|A| below
 * mu N) gives R1 = A: the tip stays put; sliding caps R1 at mu N.  A block off the road
 * (N = 0) relaxes freely: R1 = 0, s1 = s* c / a.
 *
 * mu = mu_scale * ring_friction_mu(p, ubar) at the ground pressure p = N / (rubber area of a
 * block) and a friction memory speed ubar.  Why a memory: the file's mu falls with the
 * sliding speed (adhesion 1.3 -> sliding 1.0 between 0 and 0.1 m/s for the seed's file), and
 * for a massless block a friction force that falls faster with the speed than the block
 * damper rises (N dmu/dv of about 60 N s/m against c = 0.27 N s/m) has up to three sliding
 * speeds for one shear force and makes sliding on the falling branch unstable.  So mu follows
 * the block's sliding speed with a lag over a sliding distance (the rate-and-state idea of
 * rubber friction): ubar' = (|w| - ubar) max(|w|, ubar) / l, l = 2 N / k (twice the block's
 * shear deflection at mu = 1; the linearised stick-slip loop of one step then has gain
 * below 0.3 for any N, k and step), updated once per accepted step by implicit Euler, reset
 * to 0 off the road.  A block entering the footprint therefore holds up to mu_adhesion N,
 * and once it slides its mu reaches the sliding value after sliding a few millimetres.
 *
 * What is left out (documented choices): the change of the tangent basis along a curved road
 * and with the wheel's own rotation over the ground within a step; the moment of the normal
 * force about the shear offset; the twist a lateral tip force puts on the belt (the basic
 * variant's belt has no torsion); the in-plane moment of the tangential force about the
 * block base is passed to the belt as a force couple on the segment's two nodes. */
#ifndef ADMRUN_RING_TREAD_H
#define ADMRUN_RING_TREAD_H

#include "tire/ring/ring_model.h"

struct ring_tread {
    int blocks;              /* n * n_blocks, block k of segment i at i * n_blocks + k */
    double eps;              /* m/s, regularisation of the sticking */
    double h, theta;         /* the step ring_tread_begin_step prepared */
    /* accepted states (start of the step) */
    double *s, *sdot;        /* 2 per block: m, m/s */
    double *ubar;            /* m/s, friction memory speed */
    /* the step's start: s* = s + h (1 - theta) sdot */
    double *s_star;
    /* results of the last trial evaluation */
    double *s1, *sdot1;      /* 2 per block */
    double *w1, *n1;         /* sliding speed |w| (m/s), normal force (N) */
    double *w;               /* accepted sliding speed |w| (m/s) */
};

/* Allocates the states of m's blocks, all at rest and unsheared.  0 or -1 (no memory). */
int ring_tread_init(ring_tread *t, const ring_model *m);
void ring_tread_free(ring_tread *t);

/* Prepares a step of size h with theta = BDF_parameter (s* from the accepted states). */
void ring_tread_begin_step(ring_tread *t, double h, double theta);

/* Keeps the states of the last trial evaluation (the step's end) and updates the friction
 * memory. */
void ring_tread_accept(ring_tread *t, const ring_model *m);

/* Friction and shear of one block in contact, for ring_model.c: the block index, the normal
 * force n_force (N, > 0 in contact, 0 off the road), b (m/s, the undeflected tip's velocity
 * relative to the road in (t_long, t_lat)), mu_scale of the road; trial selects the
 * end-of-step solve (1) or the stored state (0).  Writes the tangential force of the road
 * on the block (N, in (t_long, t_lat)) to r and returns 1 when the block slides faster than
 * sliding_velocity / 2, else 0. */
int ring_tread_block(ring_tread *t, const ring_model *m, int block, double n_force,
                     const double b[2], double mu_scale, int trial, double r[2]);

/* A block away from the road in a trial evaluation: free relaxation of its shear. */
void ring_tread_block_free(ring_tread *t, const ring_model *m, int block);

#endif
