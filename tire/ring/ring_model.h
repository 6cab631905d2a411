/* admrun's flexible-ring tire (the basic variant, FTire model level 6): the belt and its forces.
 *
 * The belt is a closed chain of n point masses (the belt elements) around the rim.  Positions
 * and velocities are in the WHEEL frame: origin at the rim centre, x forward, y along the spin
 * axis (to the left), z up; the frame does not spin with the rim.  The rim turns about +y by
 * the angle phi (forward rolling: phi grows, the top moves to +x).  Node i is attached to the
 * rim point at the angle theta_i = 2 pi i / n + phi, radius r_belt:
 *     e_r = (sin theta, 0, cos theta),  e_t = (cos theta, 0, -sin theta),  e_y = (0, 1, 0).
 *
 * Forces on node i (all from ring_belt_forces):
 *  - foundation (sidewall and air, lumped): radial k_rad u_r, tangential k_tan u_t, lateral
 *    k_lat u_y, with dampers c_rad, c_tan, c_lat on the rates of these displacements in the
 *    rim-fixed (turning) directions; u = p_i - r_belt e_r(theta_i);
 *  - extension of the belt between neighbours: k_ext (L - L0) along each chord (nearly
 *    inextensible belt), plus a membrane pre-tension t0 balanced by the inflation pressure
 *    acting outward on every chord (the closed belt's pressure force is the gradient of
 *    pressure_line * enclosed area, so it is conservative); both act in the rim mid-plane;
 *  - in-plane bending: a torsion spring k_bend_in (phi_i - 2 pi / n) at every node, phi_i the
 *    angle between the chords i-1 -> i and i -> i+1 projected on the mid-plane;
 *  - out-of-plane bending of the lateral displacements w: energy
 *    k_bend_out / 2 * sum_i (w_{i+1} - 2 w_i + w_{i-1} + 4 sin^2(pi/n) (w_i - mean(w)))^2,
 *    the discrete form of (w'' + w - mean w) for a ring whose cross-sections do not twist
 *    relative to each other: it vanishes on the rigid motions of the ring (lateral shift, tilt
 *    about any diameter), as bending must;
 *  - tread blocks: n_blocks massless blocks per segment, spread evenly between node i and
 *    i+1; the block base lies on the segment with the belt's local curvature (no polygon
 *    facets in the ground pressure), the block stands h_tread high along the segment's outward
 *    normal; pressed into the road it pushes back along the road normal with k_blk_n times its
 *    compression plus c_blk_n times its rate, the damper's share limited to +-the spring's
 *    (so the force rises from 0 at touch-down and never pulls); the block force goes to the two
 *    nodes with the linear weights of its position;
 *  - tread friction (only with block states, ring_tread.h): the blocks' tangential shear
 *    springs k_blk_t with the tread damping, sticking to the road up to mu N and sliding
 *    beyond (ring_tread.c).
 *
 * The road is asked block by block through a ring_road_query (the road's tangent plane under
 * a point); ring_road_query_plane makes one of a ring_road_plane, whose forces are bit for bit
 * those of the plane itself.
 *
 * No allocation, no string work in ring_belt_forces: it runs in the solver's residual path. */
#ifndef ADMRUN_RING_MODEL_H
#define ADMRUN_RING_MODEL_H

#include "tire/ring/ring_params.h"

/* The friction table of the file: mu(ground pressure, sliding speed). */
typedef struct ring_friction {
    double pressure[RING_NPRESSURE];   /* Pa */
    double adhesion[RING_NPRESSURE], sliding[RING_NPRESSURE], blocking[RING_NPRESSURE];
    double v_sliding, v_blocking;      /* m/s */
} ring_friction;

typedef struct ring_model {
    int n;                 /* belt nodes (number_belt_segments) */
    int n_blocks;          /* blocks per segment */
    double r_belt;         /* m, radius of the node circle (unloaded radius - tread height) */
    double r_free;         /* m, unloaded radius (block tips of the unloaded tire) */
    double h_tread;        /* m, block height: tread depth + tread base height */
    double width;          /* m, tread width */
    double m_node;         /* kg, mass of one belt element */
    double k_rad, k_tan, k_lat;        /* N/m per node */
    double c_rad, c_tan, c_lat;        /* N*s/m per node */
    double k_ext, c_ext;               /* N/m, N*s/m of one chord */
    double chord0;                     /* m, unstretched chord */
    double t0;                         /* N, membrane pre-tension */
    double pressure_line;              /* N/m, inflation pressure times belt width (effective) */
    double k_bend_in;                  /* N*m/rad per node */
    double k_bend_out;                 /* N/m (energy coefficient of the lateral form) */
    double k_blk_n, c_blk_n;           /* N/m, N*s/m of one block, normal to the road */
    double k_blk_t, c_blk_t;           /* N/m, N*s/m of one block in shear (tread friction) */
    double blk_area;                   /* m^2 of rubber per block (ground pressure) */
    ring_friction friction;
    /* Mass properties, from preprocessing: the belt (in the model) and the tire's rim-fixed
     * share the user adds to the rim part (the seed's CTI message). */
    double belt_mass;
    double rimfixed_mass, rimfixed_ixx, rimfixed_iyy;
    /* Numerical data for the integrator stage. */
    double max_time_step, bdf_parameter;
    /* Unit vectors of the attachment angles at phi = 0 (cos, sin of 2 pi i / n), and the
     * block positions along a segment (n_blocks parameters in (0, 1)); owned. */
    double *cos0, *sin0;
    double *blk_s;
} ring_model;

/* The rim's state seen from the wheel frame. */
typedef struct ring_rim {
    double phi;    /* rad, rim rotation about +y */
    double omega;  /* rad/s, its rate */
} ring_rim;

/* A flat road in the wheel frame: the points p with normal . p = height (normal unit, pointing
 * out of the road, towards the wheel), mu_scale multiplies the file's friction. */
typedef struct ring_road_plane {
    double normal[3];
    double height;
    double mu_scale;
} ring_road_plane;

/* The road near one point, as the blocks see it: the tangent plane {p : normal . p = height}
 * (wheel frame, normal unit and out of the road), the friction scale, and the velocity of the
 * road material there relative to the road (a drum's surface; 0 for a fixed road). */
typedef struct ring_road_local {
    double normal[3];
    double height;
    double mu_scale;
    double surface_velocity[3];
} ring_road_local;

/* A road for the blocks.  local(ctx, q, out): the road under the wheel-frame point q; returns
 * 0, or nonzero when there is no road there (the point then has no contact).  The road as a
 * whole moves relative to the wheel frame: a road point p has the velocity
 * ground_velocity + ground_omega x p (wheel frame; for a wheel centre travelling at v over a
 * fixed road and not turning, ground_velocity = -v).  Queries run in the residual path: no
 * allocation, no strings. */
typedef struct ring_road_query {
    int (*local)(const void *ctx, const double q[3], ring_road_local *out);
    const void *ctx;
    double ground_velocity[3];  /* m/s */
    double ground_omega[3];     /* rad/s */
} ring_road_query;

/* The plane as a road query (ctx = plane, which must outlive the query), not moving relative
 * to the wheel frame (set ground_velocity for a rolling wheel). */
ring_road_query ring_road_query_plane(const ring_road_plane *plane);
/* Its local(): the plane itself wherever asked. */
int ring_road_plane_local(const void *plane, const double q[3], ring_road_local *out);

/* What the belt passes to the rim and the road, summed over the nodes. */
typedef struct ring_loads {
    double rim_force[3];    /* N, force of the belt on the rim (through the foundation), wheel frame */
    double rim_moment[3];   /* N*m, its moment about the rim centre */
    double road_force[3];   /* N, force of the road on the blocks */
    int blocks_in_contact;
    int blocks_sliding;     /* in contact and sliding faster than the file's sliding_velocity / 2
                               (with block states only) */
} ring_loads;

/* The tread blocks' friction states (ring_tread.h). */
typedef struct ring_tread ring_tread;

/* Number of position unknowns: 3 per node (x, y, z). */
static inline int ring_dofs(const ring_model *m) { return 3 * m->n; }

/* Allocates the per-node tables of a model whose n and n_blocks are set; 0 or -1 (no memory). */
int ring_model_alloc_tables(ring_model *m);
void ring_model_free_tables(ring_model *m);

/* The unloaded belt at rest on a rim turned by phi: positions x (3n). */
void ring_reference_state(const ring_model *m, double phi, double *x);

/* Forces on the n nodes (f, 3n) at positions x and velocities v (3n each; v may be NULL:
 * zero), rim state rim, road (NULL: no contact).  loads may be NULL. */
void ring_belt_forces(const ring_model *m, const ring_rim *rim, const ring_road_plane *road,
                      const double *x, const double *v, double *f, ring_loads *loads);

/* The same on a road query, with the tread blocks' friction when tread is not NULL: trial = 0
 * uses the blocks' stored states (the forces the tire carries now), trial = 1 solves the
 * blocks' end-of-step states of the step ring_tread_begin_step prepared (the integrator's
 * Newton iterations; the states go to the tread's trial arrays, ring_tread_accept keeps them).
 * Without tread the forces are those of ring_belt_forces on the same plane, bit for bit. */
void ring_belt_forces_road(const ring_model *m, const ring_rim *rim, const ring_road_query *road,
                           ring_tread *tread, int trial, const double *x, const double *v,
                           double *f, ring_loads *loads);

/* mu of the file's table at ground pressure p (Pa) and sliding speed vs (m/s): adhesion at
 * vs = 0, sliding at v_sliding, blocking at v_blocking and above (the seed's definitions of
 * the three values); in between a smoothstep 3t^2 - 2t^3 in t = vs / v_sliding up to
 * v_sliding and in t = log(vs / v_sliding) / log(v_blocking / v_sliding) from there to
 * v_blocking, so mu is continuously differentiable in vs (the block friction's Newton
 * iterations see no kinks; the midpoints are those of the linear blends); linear in p between
 * the three pressures and constant outside them. */
double ring_friction_mu(const ring_friction *fr, double p, double vs);

#endif
