/* Joint constraints of Adams (JOINT, JPRIM, joint MOTION) as pure functions of the two bodies'
 * poses and twists.  Each evaluates, for the rows of one constraint between marker I (on body i)
 * and marker J (on body j): the residuals Φ, the velocity Jacobian G, the position Jacobian Φ_q,
 * the acceleration right-hand side γ and the velocity right-hand side ν.  Nothing allocates and
 * nothing keeps state, so these run inside the DAE residual.
 *
 * Conventions (shared with the model, see solver/rotation.h):
 *  - body_pose: origin x in ground, unit quaternion q (scalar first), A(q) maps body to ground.
 *  - body_twist: v = velocity of the body origin in ground axes, w = angular velocity in BODY
 *    axes.  Kinematics: ẋ = v, q̇ = ½ q ⊗ (0, w).
 *  - marker_on_body: offset s and rotation C in the body frame (v_body = C v_marker), so the
 *    marker origin in ground is r = x + A s and its axes are the columns of A C.
 *  - Ground is a body with x = 0, q = identity, zero twist; the caller ignores its columns.
 *
 * Row layout (row-major, one row per equation):
 *  - G: rows × 12, columns [v_i(3), w_i(3), v_j(3), w_j(3)] =: V, so that Φ̇ = G·V − ν.
 *  - Phi_q: rows × 14, columns [x_i(3), q_i(4), x_j(3), q_j(4)]: the plain partial derivatives of
 *    Φ with respect to the four quaternion components (the formula of quat_to_mat, valid off
 *    the unit sphere too).  For unit q, Φ_q·[ẋ; q̇] = G·V.
 *  - gamma: Φ̈ = G·V̇ − γ, with V̇ = [v̇_i, ẇ_i, v̇_j, ẇ_j] (ẇ: derivative of the body-axis
 *    components).  So the acceleration-level constraint is G·V̇ = γ, and γ = −(Ġ·V) − Φ_tt:
 *    with V̇ = 0 along a motion of constant v and w, Φ̈ = −γ.
 *  - nu: G·V = ν is the velocity-level constraint; ν = −∂Φ/∂t (non-zero only for MOTION rows).
 * Every output pointer may be NULL.  The twists may be NULL (then taken as zero: γ is then only
 * the −Φ_tt part).
 *
 * Reactions: with the multipliers λ of M V̇ = Q − Gᵀλ, the constraint acts on body i with the
 * force −G[:, v_i]ᵀλ (ground axes, at the body origin) and the torque −G[:, w_i]ᵀλ (body axes,
 * about the body origin); likewise on body j.  Moving them to the I or J marker origin and the
 * RM axes Adams reports in is the caller's job.
 *
 * Equations, rows in the order listed (d = r_I − r_J; x_I, y_I, z_I and x_J, y_J, z_J the marker axes in ground;
 * e_x, e_y, e_z the ground axes):
 *   ATPOINT        3  d·e_x, d·e_y, d·e_z              (ground components: λ is the force in ground)
 *   INLINE         2  d·x_J, d·y_J
 *   INPLANE        1  d·z_J
 *   ORIENTATION    3  z_I·x_J, z_I·y_J, x_I·y_J       (Jacobian rows are y_J, −x_J, z_J times the
 *                                                     relative rotation at coincidence: full rank)
 *   PARALLEL_AXES  2  z_I·x_J, z_I·y_J
 *   PERPENDICULAR  1  z_I·z_J
 *   SPHERICAL      3  ATPOINT
 *   REVOLUTE       5  ATPOINT + PARALLEL_AXES
 *   TRANSLATIONAL  5  INLINE + ORIENTATION
 *   CYLINDRICAL    4  INLINE + PARALLEL_AXES
 *   PLANAR         3  INPLANE + PARALLEL_AXES
 *   FIXED          6  ATPOINT + ORIENTATION
 *   UNIVERSAL      4  ATPOINT + z_I·z_J               (z axes are the cross pins)
 *   HOOKE          4  ATPOINT + x_I·y_J               (x_I and y_J are the cross pins)
 *   CONVEL         4  ATPOINT + (x_I·y_J + y_I·x_J)   (z axes point down the shafts away from the
 *                     joint, so z_I = −z_J when straight; assembled with x_I ∥ x_J or y_I ∥ y_J.
 *                     The row is the z_J-component of the skew part of the rotation from J to
 *                     I·diag(1,−1,−1): it is zero exactly when that relative rotation is a pure
 *                     tilt about an axis ⟂ both shafts, which makes the shaft speeds equal.)
 *   RACKPIN        1  d·z_J − (PD/2)·θ_rp,  θ_rp = atan2(−z_J·y_I, z_J·x_I): the rotation of I
 *                     about z_I measured from z_J (Adams assembles the pinion with x_I ∥ z_J).
 *                     Positive rotation of the pinion about z_I moves I by +PD/2·θ along z_J
 *                     (for a rack whose pitch line is on the +y_I side of the pinion axis).
 *   SCREW          1  d·z_J − PITCH·θ/(2π),  θ = the REVOLUTE angle below (right-hand thread for
 *                     PITCH > 0).
 *   MOTION_TRANSLATION 1  d·z_J − f(t)      (joint MOTION of TRANSLATIONAL / CYLINDRICAL)
 *   MOTION_ROTATION    1  θ − f(t)          (joint MOTION of REVOLUTE / CYLINDRICAL)
 *   MOTION_X/Y/Z       1  d·x_J − f(t), d·y_J − f(t), d·z_J − f(t)   (MOTION I=, J=, X|Y|Z)
 *   MOTION_B1/B2/B3    1  b_k − f(t), with b1, b2, b3 the body-fixed 1-2-3 angles of I relative
 *                     to J: A_Jᵀ A_I = Rx(b1) Ry(b2) Rz(b3), so b1 = atan2(−y_J·z_I, z_J·z_I),
 *                     b2 = asin(x_J·z_I) in [−π/2, π/2], b3 = atan2(−x_J·y_I, x_J·x_I)
 *                     (b1, b3 unwrapped against theta_ref; singular at b2 = ±π/2)
 * Joint coordinates (I relative to J, as Adams measures them):
 *   translation = d·z_J;  rotation θ = atan2(x_I·y_J, x_I·x_J), the angle of x_I about z_J from
 *   x_J, right-handed.  Angles returned by atan2 lie in (−π, π]; every row that uses an angle
 *   (RACKPIN, SCREW) unwraps it against params->theta_ref with angle_unwrap(), so the caller
 *   keeps the cumulative angle of the last accepted state there; the MOTIONs (MOTION_ROTATION,
 *   MOTION_B1, MOTION_B3) unwrap it against their prescribed f(t), which stays right however
 *   far the angle turns between two output times.
 * ORIENTATION-type rows also vanish at some flipped orientations (e.g. a half turn about y_J);
 * position assembly must start near the intended configuration, as in Adams. */
#ifndef ADMRUN_CONSTRAINT_H
#define ADMRUN_CONSTRAINT_H

typedef struct body_pose {
    double x[3], q[4];
} body_pose;

typedef struct body_twist {
    double v[3], w[3];
} body_twist;

typedef struct marker_on_body {
    double s[3], C[9];
} marker_on_body;

typedef enum constraint_type {
    CONSTRAINT_ATPOINT,
    CONSTRAINT_INLINE,
    CONSTRAINT_INPLANE,
    CONSTRAINT_ORIENTATION,
    CONSTRAINT_PARALLEL_AXES,
    CONSTRAINT_PERPENDICULAR,
    CONSTRAINT_SPHERICAL,
    CONSTRAINT_REVOLUTE,
    CONSTRAINT_TRANSLATIONAL,
    CONSTRAINT_CYLINDRICAL,
    CONSTRAINT_PLANAR,
    CONSTRAINT_FIXED,
    CONSTRAINT_UNIVERSAL,
    CONSTRAINT_HOOKE,
    CONSTRAINT_CONVEL,
    CONSTRAINT_RACKPIN,
    CONSTRAINT_SCREW,
    CONSTRAINT_MOTION_TRANSLATION,
    CONSTRAINT_MOTION_ROTATION,
    CONSTRAINT_MOTION_X,
    CONSTRAINT_MOTION_Y,
    CONSTRAINT_MOTION_Z,
    CONSTRAINT_MOTION_B1,
    CONSTRAINT_MOTION_B2,
    CONSTRAINT_MOTION_B3,
    CONSTRAINT_TYPE_COUNT
} constraint_type;

/* The most rows any constraint type has (FIXED). */
#define CONSTRAINT_MAX_ROWS 6

typedef struct constraint_params {
    double pd;        /* RACKPIN pitch diameter */
    double pitch;     /* SCREW: translation per full turn */
    double theta_ref; /* cumulative angle of the last accepted state (rows with an angle) */
    double f, f_dot, f_ddot; /* MOTION: prescribed displacement and its time derivatives at t */
} constraint_params;

/* Number of equations of a type (0 for an invalid type). */
int constraint_rows(constraint_type t);

/* Evaluates every row of constraint t into the caller's buffers (see the layout above); returns
 * the row count, 0 for an invalid type.  p may be NULL for types without parameters. */
int constraint_eval(constraint_type t, const constraint_params *p,
                    const body_pose *pi, const body_twist *ti, const marker_on_body *mi,
                    const body_pose *pj, const body_twist *tj, const marker_on_body *mj,
                    double *phi, double *G, double *Phi_q, double *gamma, double *nu);

/* ---- Joint coordinates (MOTION, joint IC, reaction and request output) ---- */
typedef enum joint_coord_kind {
    JOINT_COORD_TRANSLATION, /* d·z_J */
    JOINT_COORD_ROTATION,    /* atan2(x_I·y_J, x_I·x_J), unwrapped against theta_ref */
    JOINT_COORD_X,           /* d·x_J */
    JOINT_COORD_Y,           /* d·y_J */
    JOINT_COORD_RACKPIN_ANGLE, /* atan2(−z_J·y_I, z_J·x_I), unwrapped against theta_ref */
    JOINT_COORD_B1,          /* body 1-2-3 angles of I relative to J (see MOTION_B1..B3) */
    JOINT_COORD_B2,
    JOINT_COORD_B3
} joint_coord_kind;

typedef struct joint_coord {
    double value;    /* the coordinate */
    double rate;     /* its time derivative, G·V */
    double G[12];    /* ∂rate/∂V */
    double Phi_q[14];/* ∂value/∂(x_i, q_i, x_j, q_j) */
    double accel_v;  /* Ġ·V: value¨ = G·V̇ + accel_v */
} joint_coord;

void joint_coord_eval(joint_coord_kind k, double theta_ref,
                      const body_pose *pi, const body_twist *ti, const marker_on_body *mi,
                      const body_pose *pj, const body_twist *tj, const marker_on_body *mj,
                      joint_coord *out);

#endif
