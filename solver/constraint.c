/* Adams joint constraints: every row is built from three scalar kinds,
 *   point-on-direction  (r_I − r_J)·u   with u a fixed ground axis or an axis of J,
 *   axis-on-axis        a_I·b_J,
 *   angle               atan2 of two axis-on-axis scalars,
 * each carried with its value, velocity row, position row and quadratic velocity term, so the
 * joints are sums of these and the derivatives follow by the chain rule. */
#include "solver/constraint.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "solver/rotation.h"

static const double TWO_PI = 6.28318530717958647692;

/* One body with its marker, in ground. */
typedef struct side {
    double A[9];
    double q[4];
    double s[3];        /* marker offset, body frame */
    double c[3][3];     /* marker axes, body frame (columns of C) */
    double r[3];        /* marker origin, ground */
    double ax[3][3];    /* marker axes, ground */
    double w[3];        /* angular velocity, body axes */
    double rdot[3];     /* marker origin velocity */
    double axdot[3][3]; /* marker axis rates */
    double racc[3];     /* A (w × (w × s)): the velocity-quadratic part of r̈ */
    double axacc[3][3]; /* A (w × (w × c_k)) */
} side;

/* A scalar function of the two poses with its derivatives (see constraint.h for the layout). */
typedef struct scal {
    double f;
    double g[12];
    double pq[14];
    double h; /* Ġ·V: f̈ = g·V̇ + h */
} scal;

static void side_init(side *S, const body_pose *p, const body_twist *t, const marker_on_body *m)
{
    memcpy(S->q, p->q, sizeof S->q);
    quat_to_mat(p->q, S->A);
    memcpy(S->s, m->s, sizeof S->s);
    for (int k = 0; k < 3; k++)
        for (int r = 0; r < 3; r++) S->c[k][r] = m->C[3 * r + k];
    double As[3];
    mat3_vec(S->A, m->s, As);
    for (int r = 0; r < 3; r++) S->r[r] = p->x[r] + As[r];
    for (int k = 0; k < 3; k++) mat3_vec(S->A, S->c[k], S->ax[k]);

    static const double zero[3] = { 0, 0, 0 };
    const double *v = t ? t->v : zero, *w = t ? t->w : zero;
    memcpy(S->w, w, sizeof S->w);
    double wx[3], wwx[3];
    vec3_cross(w, m->s, wx);
    vec3_cross(w, wx, wwx);
    mat3_vec(S->A, wx, S->rdot);
    for (int r = 0; r < 3; r++) S->rdot[r] += v[r];
    mat3_vec(S->A, wwx, S->racc);
    for (int k = 0; k < 3; k++) {
        vec3_cross(w, S->c[k], wx);
        vec3_cross(w, wx, wwx);
        mat3_vec(S->A, wx, S->axdot[k]);
        mat3_vec(S->A, wwx, S->axacc[k]);
    }
}

/* ∂(A(q) c)/∂q for the formula A c = c + 2 e0 (e × c) + 2 e × (e × c) of quat_rotate and
 * quat_to_mat, contracted with u: out[m] = u · ∂(A c)/∂q_m. */
static void quat_row(const double q[4], const double c[3], const double u[3], double out[4])
{
    const double e[3] = { q[1], q[2], q[3] };
    double ec[3];
    vec3_cross(e, c, ec);
    out[0] = 2.0 * vec3_dot(u, ec);
    /* ∂/∂e δe = 2 e0 (δe × c) + 2 δe × (e × c) + 2 e × (δe × c); u·(δe × a) = δe·(a × u) and
     * u·(e × (δe × c)) = (u × e)·(δe × c) = δe·(c × (u × e)). */
    double t1[3], t2[3], ue[3], t3[3];
    vec3_cross(c, u, t1);
    vec3_cross(ec, u, t2);
    vec3_cross(u, e, ue);
    vec3_cross(c, ue, t3);
    for (int k = 0; k < 3; k++) out[1 + k] = 2.0 * (q[0] * t1[k] + t2[k] + t3[k]);
}

/* Coefficient of w (body axes) in u·(A (w × c)): c × (Aᵀ u). */
static void w_row(const double A[9], const double c[3], const double u[3], double out[3])
{
    double Au[3];
    mat3_tvec(A, u, Au);
    vec3_cross(c, Au, out);
}

/* g·V, the rate of s. */
static double rate(const scal *s, const body_twist *ti, const body_twist *tj)
{
    double V[12] = { 0 };
    if (ti) {
        memcpy(V, ti->v, 3 * sizeof(double));
        memcpy(V + 3, ti->w, 3 * sizeof(double));
    }
    if (tj) {
        memcpy(V + 6, tj->v, 3 * sizeof(double));
        memcpy(V + 9, tj->w, 3 * sizeof(double));
    }
    double r = 0;
    for (int k = 0; k < 12; k++) r += s->g[k] * V[k];
    return r;
}

/* (r_I − r_J)·u with u = e_axis (fixed ground axis) when jaxis < 0, else u = axis jaxis of J. */
static void point_dir(const side *I, const side *J, int ground_axis, int jaxis, scal *o)
{
    double d[3], dd[3], u[3] = { 0, 0, 0 };
    for (int r = 0; r < 3; r++) {
        d[r] = I->r[r] - J->r[r];
        dd[r] = I->rdot[r] - J->rdot[r];
    }
    if (jaxis < 0) u[ground_axis] = 1.0;
    else memcpy(u, J->ax[jaxis], sizeof u);

    o->f = vec3_dot(d, u);
    double tmp[4];
    for (int r = 0; r < 3; r++) {
        o->g[r] = u[r];
        o->g[6 + r] = -u[r];
        o->pq[r] = u[r];
        o->pq[7 + r] = -u[r];
    }
    w_row(I->A, I->s, u, o->g + 3);
    /* d depends on w_j through −A_j(w_j × s_J); u (a J axis) through A_j(w_j × c). */
    w_row(J->A, J->s, u, tmp);
    for (int r = 0; r < 3; r++) o->g[9 + r] = -tmp[r];
    quat_row(I->q, I->s, u, o->pq + 3);
    quat_row(J->q, J->s, u, tmp);
    for (int r = 0; r < 4; r++) o->pq[10 + r] = -tmp[r];

    double racc[3];
    for (int r = 0; r < 3; r++) racc[r] = I->racc[r] - J->racc[r];
    o->h = vec3_dot(u, racc);
    if (jaxis >= 0) {
        w_row(J->A, J->c[jaxis], d, tmp);
        for (int r = 0; r < 3; r++) o->g[9 + r] += tmp[r];
        quat_row(J->q, J->c[jaxis], d, tmp);
        for (int r = 0; r < 4; r++) o->pq[10 + r] += tmp[r];
        o->h += 2.0 * vec3_dot(dd, J->axdot[jaxis]) + vec3_dot(d, J->axacc[jaxis]);
    }
}

/* (axis ia of I)·(axis jb of J). */
static void axis_axis(const side *I, int ia, const side *J, int jb, scal *o)
{
    const double *a = I->ax[ia], *b = J->ax[jb];
    memset(o, 0, sizeof *o);
    o->f = vec3_dot(a, b);
    w_row(I->A, I->c[ia], b, o->g + 3);
    w_row(J->A, J->c[jb], a, o->g + 9);
    quat_row(I->q, I->c[ia], b, o->pq + 3);
    quat_row(J->q, J->c[jb], a, o->pq + 10);
    o->h = vec3_dot(I->axacc[ia], b) + 2.0 * vec3_dot(I->axdot[ia], J->axdot[jb]) +
           vec3_dot(a, J->axacc[jb]);
}

/* o = α·a + β·b (o may alias a). */
static void scal_lin(double alpha, const scal *a, double beta, const scal *b, scal *o)
{
    o->f = alpha * a->f + beta * b->f;
    for (int k = 0; k < 12; k++) o->g[k] = alpha * a->g[k] + beta * b->g[k];
    for (int k = 0; k < 14; k++) o->pq[k] = alpha * a->pq[k] + beta * b->pq[k];
    o->h = alpha * a->h + beta * b->h;
}

/* θ = atan2(sn, cs), unwrapped against theta_ref; sdot, cdot are the rates of sn and cs. */
static void scal_atan2(const scal *sn, double sdot, const scal *cs, double cdot, double theta_ref,
                       scal *o)
{
    /* ρ = 0 only when the angle is undefined (e.g. x_I ∥ z_J for the REVOLUTE angle); the floor
     * keeps a Newton iteration started there finite. */
    double S = sn->f, C = cs->f, rho = fmax(S * S + C * C, 1e-30);
    o->f = angle_unwrap(theta_ref, atan2(S, C));
    for (int k = 0; k < 12; k++) o->g[k] = (C * sn->g[k] - S * cs->g[k]) / rho;
    for (int k = 0; k < 14; k++) o->pq[k] = (C * sn->pq[k] - S * cs->pq[k]) / rho;
    double thdot = (C * sdot - S * cdot) / rho;
    o->h = (C * sn->h - S * cs->h) / rho - 2.0 * thdot * (C * cdot + S * sdot) / rho;
}

/* θ = asin(sn), sdot the rate of sn. */
static void scal_asin(const scal *sn, double sdot, scal *o)
{
    double S = fmin(1.0, fmax(-1.0, sn->f)), c = sqrt(fmax(1.0 - S * S, 1e-30));
    o->f = asin(S);
    for (int k = 0; k < 12; k++) o->g[k] = sn->g[k] / c;
    for (int k = 0; k < 14; k++) o->pq[k] = sn->pq[k] / c;
    o->h = sn->h / c + S * sdot * sdot / (c * c * c);
}

enum { AX_X = 0, AX_Y = 1, AX_Z = 2 };

static void coord(joint_coord_kind k, double theta_ref, const side *I, const side *J,
                  const body_twist *ti, const body_twist *tj, scal *o)
{
    scal a, b;
    switch (k) {
    case JOINT_COORD_TRANSLATION: point_dir(I, J, 0, AX_Z, o); break;
    case JOINT_COORD_X: point_dir(I, J, 0, AX_X, o); break;
    case JOINT_COORD_Y: point_dir(I, J, 0, AX_Y, o); break;
    case JOINT_COORD_ROTATION:
        axis_axis(I, AX_X, J, AX_Y, &a); /* sin */
        axis_axis(I, AX_X, J, AX_X, &b); /* cos */
        scal_atan2(&a, rate(&a, ti, tj), &b, rate(&b, ti, tj), theta_ref, o);
        break;
    case JOINT_COORD_RACKPIN_ANGLE:
        axis_axis(I, AX_Y, J, AX_Z, &a);
        scal_lin(-1.0, &a, 0.0, &a, &a); /* sin = −z_J·y_I */
        axis_axis(I, AX_X, J, AX_Z, &b); /* cos = z_J·x_I */
        scal_atan2(&a, rate(&a, ti, tj), &b, rate(&b, ti, tj), theta_ref, o);
        break;
    case JOINT_COORD_B1: /* A_Jᵀ A_I = Rx(b1) Ry(b2) Rz(b3): tan b1 = −R23 / R33 */
        axis_axis(I, AX_Z, J, AX_Y, &a);
        scal_lin(-1.0, &a, 0.0, &a, &a);
        axis_axis(I, AX_Z, J, AX_Z, &b);
        scal_atan2(&a, rate(&a, ti, tj), &b, rate(&b, ti, tj), theta_ref, o);
        break;
    case JOINT_COORD_B2: /* sin b2 = R13 */
        axis_axis(I, AX_Z, J, AX_X, &a);
        scal_asin(&a, rate(&a, ti, tj), o);
        break;
    case JOINT_COORD_B3: /* tan b3 = −R12 / R11 */
        axis_axis(I, AX_Y, J, AX_X, &a);
        scal_lin(-1.0, &a, 0.0, &a, &a);
        axis_axis(I, AX_X, J, AX_X, &b);
        scal_atan2(&a, rate(&a, ti, tj), &b, rate(&b, ti, tj), theta_ref, o);
        break;
    default: memset(o, 0, sizeof *o); break;
    }
}

int constraint_rows(constraint_type t)
{
    switch (t) {
    case CONSTRAINT_ATPOINT: return 3;
    case CONSTRAINT_INLINE: return 2;
    case CONSTRAINT_INPLANE: return 1;
    case CONSTRAINT_ORIENTATION: return 3;
    case CONSTRAINT_PARALLEL_AXES: return 2;
    case CONSTRAINT_PERPENDICULAR: return 1;
    case CONSTRAINT_SPHERICAL: return 3;
    case CONSTRAINT_REVOLUTE: return 5;
    case CONSTRAINT_TRANSLATIONAL: return 5;
    case CONSTRAINT_CYLINDRICAL: return 4;
    case CONSTRAINT_PLANAR: return 3;
    case CONSTRAINT_FIXED: return 6;
    case CONSTRAINT_UNIVERSAL: return 4;
    case CONSTRAINT_HOOKE: return 4;
    case CONSTRAINT_CONVEL: return 4;
    case CONSTRAINT_RACKPIN:
    case CONSTRAINT_SCREW:
    case CONSTRAINT_MOTION_TRANSLATION:
    case CONSTRAINT_MOTION_ROTATION:
    case CONSTRAINT_MOTION_X:
    case CONSTRAINT_MOTION_Y:
    case CONSTRAINT_MOTION_Z:
    case CONSTRAINT_MOTION_B1:
    case CONSTRAINT_MOTION_B2:
    case CONSTRAINT_MOTION_B3: return 1;
    default: return 0;
    }
}

/* Row builders: each appends its rows to rows[*n]. */
static void add_atpoint(const side *I, const side *J, scal *rows, int *n)
{
    for (int k = 0; k < 3; k++) point_dir(I, J, k, -1, &rows[(*n)++]);
}

static void add_inline(const side *I, const side *J, scal *rows, int *n)
{
    point_dir(I, J, 0, AX_X, &rows[(*n)++]);
    point_dir(I, J, 0, AX_Y, &rows[(*n)++]);
}

static void add_parallel(const side *I, const side *J, scal *rows, int *n)
{
    axis_axis(I, AX_Z, J, AX_X, &rows[(*n)++]);
    axis_axis(I, AX_Z, J, AX_Y, &rows[(*n)++]);
}

static void add_orientation(const side *I, const side *J, scal *rows, int *n)
{
    add_parallel(I, J, rows, n);
    axis_axis(I, AX_X, J, AX_Y, &rows[(*n)++]);
}

int constraint_eval(constraint_type t, const constraint_params *p,
                    const body_pose *pi, const body_twist *ti, const marker_on_body *mi,
                    const body_pose *pj, const body_twist *tj, const marker_on_body *mj,
                    double *phi, double *G, double *Phi_q, double *gamma, double *nu)
{
    int nrows = constraint_rows(t);
    if (nrows == 0) return 0;
    static const constraint_params none = { 0, 0, 0, 0, 0, 0 };
    if (!p) p = &none;

    side I, J;
    side_init(&I, pi, ti, mi);
    side_init(&J, pj, tj, mj);

    scal rows[CONSTRAINT_MAX_ROWS], a, b;
    double nus[CONSTRAINT_MAX_ROWS] = { 0 };
    int n = 0;
    switch (t) {
    case CONSTRAINT_ATPOINT:
    case CONSTRAINT_SPHERICAL: add_atpoint(&I, &J, rows, &n); break;
    case CONSTRAINT_INLINE: add_inline(&I, &J, rows, &n); break;
    case CONSTRAINT_INPLANE: point_dir(&I, &J, 0, AX_Z, &rows[n++]); break;
    case CONSTRAINT_ORIENTATION: add_orientation(&I, &J, rows, &n); break;
    case CONSTRAINT_PARALLEL_AXES: add_parallel(&I, &J, rows, &n); break;
    case CONSTRAINT_PERPENDICULAR: axis_axis(&I, AX_Z, &J, AX_Z, &rows[n++]); break;
    case CONSTRAINT_REVOLUTE:
        add_atpoint(&I, &J, rows, &n);
        add_parallel(&I, &J, rows, &n);
        break;
    case CONSTRAINT_TRANSLATIONAL:
        add_inline(&I, &J, rows, &n);
        add_orientation(&I, &J, rows, &n);
        break;
    case CONSTRAINT_CYLINDRICAL:
        add_inline(&I, &J, rows, &n);
        add_parallel(&I, &J, rows, &n);
        break;
    case CONSTRAINT_PLANAR:
        point_dir(&I, &J, 0, AX_Z, &rows[n++]);
        add_parallel(&I, &J, rows, &n);
        break;
    case CONSTRAINT_FIXED:
        add_atpoint(&I, &J, rows, &n);
        add_orientation(&I, &J, rows, &n);
        break;
    case CONSTRAINT_UNIVERSAL:
        add_atpoint(&I, &J, rows, &n);
        axis_axis(&I, AX_Z, &J, AX_Z, &rows[n++]);
        break;
    case CONSTRAINT_HOOKE:
        add_atpoint(&I, &J, rows, &n);
        axis_axis(&I, AX_X, &J, AX_Y, &rows[n++]);
        break;
    case CONSTRAINT_CONVEL:
        add_atpoint(&I, &J, rows, &n);
        axis_axis(&I, AX_X, &J, AX_Y, &a);
        axis_axis(&I, AX_Y, &J, AX_X, &b);
        scal_lin(1.0, &a, 1.0, &b, &rows[n++]);
        break;
    case CONSTRAINT_RACKPIN:
        point_dir(&I, &J, 0, AX_Z, &a);
        coord(JOINT_COORD_RACKPIN_ANGLE, p->theta_ref, &I, &J, ti, tj, &b);
        scal_lin(1.0, &a, -0.5 * p->pd, &b, &rows[n++]);
        break;
    case CONSTRAINT_SCREW:
        point_dir(&I, &J, 0, AX_Z, &a);
        coord(JOINT_COORD_ROTATION, p->theta_ref, &I, &J, ti, tj, &b);
        scal_lin(1.0, &a, -p->pitch / TWO_PI, &b, &rows[n++]);
        break;
    case CONSTRAINT_MOTION_TRANSLATION:
    case CONSTRAINT_MOTION_Z:
    case CONSTRAINT_MOTION_ROTATION:
    case CONSTRAINT_MOTION_X:
    case CONSTRAINT_MOTION_Y:
    case CONSTRAINT_MOTION_B1:
    case CONSTRAINT_MOTION_B2:
    case CONSTRAINT_MOTION_B3: {
        joint_coord_kind k = t == CONSTRAINT_MOTION_ROTATION ? JOINT_COORD_ROTATION
                             : t == CONSTRAINT_MOTION_X      ? JOINT_COORD_X
                             : t == CONSTRAINT_MOTION_Y      ? JOINT_COORD_Y
                             : t == CONSTRAINT_MOTION_B1     ? JOINT_COORD_B1
                             : t == CONSTRAINT_MOTION_B2     ? JOINT_COORD_B2
                             : t == CONSTRAINT_MOTION_B3     ? JOINT_COORD_B3
                                                             : JOINT_COORD_TRANSLATION;
        /* An angle is unwrapped against the prescribed f(t), not the angle committed at the last
         * output: a wheel spun by a MOTION turns by more than π between two output times when
         * the output step is long (a 10 m/s tire rig in 0.085 s), and a stale reference then
         * puts the measured angle on the wrong branch, a 2π jump of Φ that no step size
         * resolves (IDA_CONV_FAIL).  Against f(t) the branch is right while |Φ| < π. */
        coord(k, p->f, &I, &J, ti, tj, &rows[n]);
        /* Φ = c − f(t): Φ_t = −ḟ, Φ_tt = −f̈, folded into ν and γ via h. */
        rows[n].f -= p->f;
        rows[n].h -= p->f_ddot;
        nus[n] = p->f_dot;
        n++;
        break;
    }
    default: return 0;
    }

    for (int r = 0; r < n; r++) {
        if (phi) phi[r] = rows[r].f;
        if (G) memcpy(G + 12 * r, rows[r].g, sizeof rows[r].g);
        if (Phi_q) memcpy(Phi_q + 14 * r, rows[r].pq, sizeof rows[r].pq);
        if (gamma) gamma[r] = -rows[r].h;
        if (nu) nu[r] = nus[r];
    }
    return n;
}

void joint_coord_eval(joint_coord_kind k, double theta_ref,
                      const body_pose *pi, const body_twist *ti, const marker_on_body *mi,
                      const body_pose *pj, const body_twist *tj, const marker_on_body *mj,
                      joint_coord *out)
{
    side I, J;
    side_init(&I, pi, ti, mi);
    side_init(&J, pj, tj, mj);
    scal s;
    coord(k, theta_ref, &I, &J, ti, tj, &s);
    out->value = s.f;
    out->rate = rate(&s, ti, tj);
    memcpy(out->G, s.g, sizeof out->G);
    memcpy(out->Phi_q, s.pq, sizeof out->Phi_q);
    out->accel_v = s.h;
}
