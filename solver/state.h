/* The DAE state layout and the mutable solver data (DESIGN.md "Model and data": the model is
 * read-only, everything that changes while solving lives in a dae_data).
 *
 * State vector y (and ẏ), in this order:
 *   positions   per moving body: x (3, ground) and q (4, scalar first) for a PART,
 *               x only (3) for a POINT_MASS                                   [differential]
 *   velocities  per moving body: v (3, ground axes) and ω (3, BODY axes) for a PART,
 *               v only for a POINT_MASS                                       [differential]
 *   DIFF states one per DIFF, in model order (DIF(id) = y, DIF1(id) = ẏ), then the  [differential]
 *               LSE/TFSISO states (solver/dae_lse.h), all counted in ndiff
 *   λ           one per constraint row (JOINT, JPRIM, MOTION, COUPLER, GCON rows in   [algebraic]
 *               that order; COUPLER and GCON rows are made of dae_term pieces, below)
 *   μ           one per constraint row, then one per PART for the unit norm of q  [algebraic]
 *   loop vars   one per VARIABLE on a VARVAL cycle (solver/dae_states.h)       [algebraic]
 *
 * Residual rows (solver/residual.c) pair with the variables: the kinematic equation of a
 * position, the dynamic equation of a velocity, the velocity-level constraint G V − ν of row k
 * at λ_k, the position-level constraint Φ_k at μ_k, and ½(qᵀq − 1) at the norm μ; a DIFF state
 * pairs with its equation (ẏ − f, or f when IMPLICIT), a loop variable with v − f(v, …).
 *
 * Scaling: y stores λ/S and μ/S with S = d->mult_scale (see below); λ means the physical value.
 * Reactions: λ is in model force units (the dynamic rows are M V̇ = ucf (Q − Gᵀλ) + M g), so
 * the constraint acts on its I body with −G_iᵀλ exactly as solver/constraint.h describes. */
#ifndef ADMRUN_STATE_H
#define ADMRUN_STATE_H

#include <stddef.h>
#include <stdio.h>

#include "solver/constraint.h"
#include "solver/measure.h"
#include "solver/model.h"
#include "solver/motion_profile.h"

typedef struct dae_body_slot {
    int pos;    /* offset of x in y; -1 for ground */
    int vel;    /* offset of v in y; -1 for ground */
    int nq;     /* 4 for a PART, 0 for a POINT_MASS or ground */
    int norm;   /* offset of the unit-norm μ (and residual row) in y, -1 if none */
} dae_body_slot;

typedef enum dae_con_kind { DAE_CON_JOINT, DAE_CON_JPRIM, DAE_CON_MOTION, DAE_CON_JOINT_IC,
                            DAE_CON_COUPLER, DAE_CON_GCON } dae_con_kind;

/* One constraint element (its rows are consecutive). */
typedef struct dae_con {
    constraint_type type;
    dae_con_kind kind;
    int index;                 /* index in the model array of its kind (joint for JOINT_IC) */
    int bi, bj;                /* body indices of the I and J markers */
    marker_on_body mi, mj;
    int row, nrows;            /* first row among all constraint rows, row count */
    constraint_params par;     /* theta_ref is updated at accepted output times */
    const expr_program *fn;    /* MOTION f(t), NULL otherwise */
    motion_profile prof;       /* MOTION: D(t) of any level (solver/motion_profile.h) */
    double ic_disp, ic_vel;    /* JOINT_IC: the prescribed joint coordinate and its rate */
    int ic_has_vel;
    int term0, nterms;         /* its coordinate terms d->term[term0 ..] (COUPLER, GCON), else 0 */
    int velocity_only;         /* 1: no position-level equation (a nonholonomic GCON): its μ is
                                  held at 0 and the position analysis skips the row */
    unsigned char held;        /* its element is deactivated (ACF DEACTIVATE): rows held like
                                  removed ones (row_active 0), see solver/sim_session.h */
} dae_con;

/* A row that spans more than two bodies (a COUPLER: Σ scale_k · coordinate_k of 2 or 3 joints)
 * is one constraint row whose own two-body part (d->G, d->Phi_q of the row, on bodies bi, bj) is
 * zero with bi = bj = ground, plus coordinate terms: each a two-body piece with its own 12 G and
 * 14 Φ_q columns on its bodies, added into the row.  Every consumer of the rows sums the terms
 * too: the residual assembly (Gᵀλ, Φ_qᵀμ, G V), the Jacobian pattern, the IC analyses, the
 * redundancy rank and the angle commit. */
typedef struct dae_term {
    int row;                   /* the constraint row it adds to */
    int con;                   /* index into d->con of its element */
    int bi, bj;
    marker_on_body mi, mj;
    joint_coord_kind coord;    /* the joint coordinate (J z translation or rotation) */
    double scale;
    double theta_ref;          /* cumulative angle of the last accepted state (rotations) */
    double G[12], Phi_q[14];   /* scale × the coordinate's G and Φ_q at the current stage */
} dae_term;

typedef struct dae_data {
    const adm_model *m;
    int n;                     /* length of y */
    int npos, nvel;            /* entries of positions and of velocities */
    int nrows;                 /* constraint rows used in dynamics */
    int nnorm;                 /* quaternion norm rows */
    int off_vel, off_lam, off_mu;
    dae_body_slot *slot;       /* per body (index 0 = ground) */
    int off_diff, ndiff;       /* DIFF states: y[off_diff + k] for model DIFF k */
    int off_var, nloopvar;     /* loop variables: y[off_var + l] (solver/dae_states.h) */
    struct dae_states *states; /* VARIABLE order and values, DIFF/ARYVAL access */
    struct sti_set *tires;     /* the deck's STI tires (tire/sti.h), NULL when none */

    dae_con *con; int ncon;    /* dynamic constraints (rows 0..nrows-1) */
    dae_con *iccon; int niccon;/* joint IC constraints used only by the IC analysis */
    int nicrows;
    int *joint_con;            /* per model joint: index into con, or -1 */
    int *jprim_con;            /* per model JPRIM: index into con, or -1 */
    int *motion_con;           /* per model MOTION: index into con, or -1 */
    dae_term *term; int nterm; /* coordinate terms of rows spanning several body pairs */

    /* ---- workspace of the current evaluation (filled by the residual stages) ---- */
    double t;
    body_pose *pose;           /* per body */
    body_twist *twist;         /* per body (ω in body axes) */
    double *A;                 /* per body 9: rotation matrix of the pose */
    double *acc;               /* per body 6: v̇ (ground axes), ω̇ (body axes), from ẏ */
    double *force;             /* per body 6: applied force (ground axes, at the body origin)
                                  and torque (body axes), model force units, without gravity */
    double *phi, *G, *Phi_q, *nu, *gamma; /* per constraint row (incl. IC rows): 1, 12, 14, 1, 1 */
    double mult_scale;         /* S: y holds λ/S and μ/S (default 1); the simulation sets S ≈
                                  1/h so that the multiplier columns of the Newton matrix have
                                  the magnitude of the others (fewer full KLU refactorisations) */
    unsigned char *row_active; /* per constraint row (incl. IC rows): 0 = removed as redundant
                                  (its λ and μ are held at 0) */
    int nremoved;
    FILE *log;                 /* messages of the analyses (may be NULL) */
    measure_angle_track *sd_angle;  /* per SPRINGDAMPER: cumulative AZ(I, J) (rotational) */
    const double *y_stage;     /* the y of the last dae_state_kinematics: the force stage reads
                                  reactions (JOINT(), FX…) from its λ */
    unsigned long kin_stamp;   /* counts the dae_state_kinematics calls: caches of values
                                  computed from one evaluation's kinematics key on it */
    struct dae_force_tables *ftab; /* expressions' calls resolved at set-up, force dependencies
                                  (solver/dae_force_measure.h) */
    struct dae_sparse_cache *acc_cache; /* the acceleration analysis' KLU analysis, kept between
                                  output times (solver/sparse_cache.h) */
    const double *senval;      /* per SENSOR: SENVAL(id), its EVALUATE= value at the last trigger
                                  (owned by the session's sensor set; NULL: all 0) */
    char err[256];             /* why the last stage failed */
    struct usersub_set *user;  /* the USER routines of the force elements (solver/usersub.h),
                                  NULL when there are none */
    struct dae_split_rec *split; /* set only while the Newton matrix is differenced: where the
                                  residual records each element's share of the body rows
                                  (solver/residual_split.h); NULL otherwise */
} dae_data;

/* Lays out the state for m and checks that every element is one the dynamics supports.
 * Returns NULL with a message in err (naming the element) otherwise. */
dae_data *dae_data_create(const adm_model *m, char *err, size_t errlen);
void dae_data_free(dae_data *d);

/* Writes the design pose and initial velocities of the model into y (λ, μ, ẏ zero). */
void dae_state_design(const dae_data *d, double *y);

/* Kinematics stage: body poses, twists and accelerations from (y, ẏ); ground at rest. */
void dae_state_kinematics(dae_data *d, double t, const double *y, const double *yp);

/* Kinematics of one marker (index into m->markers; -1 = ground) from the current stage. */
void dae_marker_kinematics(const dae_data *d, int marker, measure_marker *out);

/* Updates the angle references of the rows that unwrap an angle (call at accepted states). */
void dae_state_commit_angles(dae_data *d);

#endif
