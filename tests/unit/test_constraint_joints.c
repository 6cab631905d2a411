/* Joint semantics, independent of the derivative formulas:
 *  - assembled configurations built from each joint's definition (relative rotation/offset of I
 *    in J) give Φ = 0, also after finite motions the joint allows, while small forbidden motions
 *    do not;
 *  - at generic assembled poses G (12 columns) and Φ_q (14) have full row rank (Gaussian
 *    elimination with complete pivoting, here in the test);
 *  - joint coordinates (translation, rotation with unwrapping), MOTION, RACKPIN and SCREW at
 *    configurations made from their stated geometry;
 *  - CONVEL: solving the twist row for the output shaft angle over a turn of the input gives the
 *    input angle back (equal and opposite rotations about z_I and z_J) and equal speeds from the
 *    velocity rows, while HOOKE under the same shafts follows the textbook Cardan ratio
 *    cos β / (1 − sin²β cos²ψ). */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "solver/constraint.h"
#include "solver/rotation.h"
#include "tests/check.h"

static const double PI = 3.14159265358979323846;

static uint64_t rng_state = 0x2545F4914F6CDD1Dull;

static double urand(void) /* in [-1, 1) */
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (double)(rng_state >> 11) / 4503599627370496.0 - 1.0;
}

static void rand_quat(double q[4])
{
    for (int k = 0; k < 4; k++) q[k] = urand();
    quat_normalize(q);
}

static void rot(const double axis[3], double angle, double R[9])
{
    double q[4], u[3] = { axis[0], axis[1], axis[2] };
    vec3_normalize(u);
    quat_from_axis_angle(u, angle, q);
    quat_to_mat(q, R);
}

static void rotx(double a, double R[9]) { rot((const double[3]){ 1, 0, 0 }, a, R); }
static void roty(double a, double R[9]) { rot((const double[3]){ 0, 1, 0 }, a, R); }
static void rotz(double a, double R[9]) { rot((const double[3]){ 0, 0, 1 }, a, R); }

static void mul3(const double A[9], const double B[9], const double C[9], double out[9])
{
    double t[9];
    mat3_mul(A, B, t);
    mat3_mul(t, C, out);
}

/* Rank by Gaussian elimination with complete pivoting; entries below tol·(largest) count as 0. */
static int rank_of(const double *M, int rows, int cols)
{
    double a[CONSTRAINT_MAX_ROWS * 14];
    memcpy(a, M, sizeof(double) * rows * cols);
    double big = 0;
    for (int k = 0; k < rows * cols; k++) big = fmax(big, fabs(a[k]));
    int rank = 0;
    for (int r = 0; r < rows; r++) {
        int pr = -1, pc = -1;
        double best = 0;
        for (int i = r; i < rows; i++)
            for (int j = 0; j < cols; j++)
                if (fabs(a[i * cols + j]) > best) { best = fabs(a[i * cols + j]); pr = i; pc = j; }
        if (pr < 0 || best <= 1e-9 * big) break;
        for (int j = 0; j < cols; j++) {
            double t = a[r * cols + j];
            a[r * cols + j] = a[pr * cols + j];
            a[pr * cols + j] = t;
        }
        for (int i = r + 1; i < rows; i++) {
            double f = a[i * cols + pc] / a[r * cols + pc];
            for (int j = 0; j < cols; j++) a[i * cols + j] -= f * a[r * cols + j];
        }
        rank++;
    }
    return rank;
}

typedef struct config {
    body_pose pi, pj;
    marker_on_body mi, mj;
    double RJ[9], rJ[3]; /* marker J in ground */
} config;

static void rand_marker(marker_on_body *m)
{
    double q[4];
    for (int k = 0; k < 3; k++) m->s[k] = urand();
    rand_quat(q);
    quat_to_mat(q, m->C);
}

/* Random body j and markers; body i placed so that marker I sits at Rrel, prel (rotation and
 * offset in J's axes) relative to marker J. */
static void place(config *c, const double Rrel[9], const double prel[3])
{
    double A[9], RI[9], rI[3], Ct[9], As[3];
    quat_to_mat(c->pj.q, A);
    mat3_mul(A, c->mj.C, c->RJ);
    mat3_vec(A, c->mj.s, As);
    for (int k = 0; k < 3; k++) c->rJ[k] = c->pj.x[k] + As[k];
    mat3_mul(c->RJ, Rrel, RI);
    mat3_vec(c->RJ, prel, rI);
    for (int k = 0; k < 3; k++) rI[k] += c->rJ[k];
    mat3_transpose(c->mi.C, Ct);
    mat3_mul(RI, Ct, A);
    quat_from_mat(A, c->pi.q);
    mat3_vec(A, c->mi.s, As);
    for (int k = 0; k < 3; k++) c->pi.x[k] = rI[k] - As[k];
}

static void new_config(config *c, const double Rrel[9], const double prel[3])
{
    for (int k = 0; k < 3; k++) c->pj.x[k] = 2 * urand();
    rand_quat(c->pj.q);
    rand_marker(&c->mi);
    rand_marker(&c->mj);
    place(c, Rrel, prel);
}

/* Marker I origin and axis k in ground. */
static void marker_i(const config *c, double r[3], double ax[3][3])
{
    double A[9], As[3], R[9];
    quat_to_mat(c->pi.q, A);
    mat3_vec(A, c->mi.s, As);
    for (int k = 0; k < 3; k++) r[k] = c->pi.x[k] + As[k];
    mat3_mul(A, c->mi.C, R);
    for (int k = 0; k < 3; k++)
        for (int m = 0; m < 3; m++) ax[k][m] = R[3 * m + k];
}

/* Moves body i: rotation by angle about a ground axis through the I origin, then translation. */
static void move_i(config *c, const double axis[3], double angle, const double t[3])
{
    double r[3], ax[3][3], R[9], A[9], A2[9], d[3], d2[3];
    marker_i(c, r, ax);
    rot(axis, angle, R);
    quat_to_mat(c->pi.q, A);
    mat3_mul(R, A, A2);
    quat_from_mat(A2, c->pi.q);
    for (int k = 0; k < 3; k++) d[k] = c->pi.x[k] - r[k];
    mat3_vec(R, d, d2);
    for (int k = 0; k < 3; k++) c->pi.x[k] = r[k] + d2[k] + t[k];
}

static double phi_max(constraint_type t, const constraint_params *p, const config *c)
{
    double phi[CONSTRAINT_MAX_ROWS];
    int n = constraint_eval(t, p, &c->pi, NULL, &c->mi, &c->pj, NULL, &c->mj, phi, NULL, NULL,
                            NULL, NULL);
    double m = 0;
    for (int r = 0; r < n; r++) m = fmax(m, fabs(phi[r]));
    return m;
}

static void check_rank(constraint_type t, const constraint_params *p, const config *c)
{
    double G[CONSTRAINT_MAX_ROWS * 12], Pq[CONSTRAINT_MAX_ROWS * 14];
    int n = constraint_eval(t, p, &c->pi, NULL, &c->mi, &c->pj, NULL, &c->mj, NULL, G, Pq, NULL,
                            NULL);
    CHECK(rank_of(G, n, 12) == n);
    CHECK(rank_of(Pq, n, 14) == n);
}

/* Direction kinds for the motion lists: J axes, I axes, or a computed ground vector. */
enum { JX, JY, JZ, IX, IY, IZ, NXJ_ZI, NXJ_YJ_XI, NONE };

static void dir_of(const config *c, int kind, double u[3])
{
    double r[3], ax[3][3];
    marker_i(c, r, ax);
    if (kind <= JZ) for (int k = 0; k < 3; k++) u[k] = c->RJ[3 * k + kind];
    else if (kind <= IZ) memcpy(u, ax[kind - IX], sizeof(double) * 3);
    else if (kind == NXJ_ZI) { /* z_J × z_I */
        double zj[3] = { c->RJ[2], c->RJ[5], c->RJ[8] };
        vec3_cross(zj, ax[2], u);
    } else { /* y_J × x_I */
        double yj[3] = { c->RJ[1], c->RJ[4], c->RJ[7] };
        vec3_cross(yj, ax[0], u);
    }
    vec3_normalize(u);
}

typedef struct joint_case {
    constraint_type type;
    int allowed_rot[3], allowed_trans[3]; /* finite motions that keep Φ = 0 (NONE ends) */
    int forbidden_rot[3], forbidden_trans[3];
} joint_case;

/* Relative placement (I in J) of an assembled configuration with random joint freedoms. */
static void assembled(constraint_type t, double Rrel[9], double prel[3])
{
    double a = PI * urand(), b = 0.9 * urand(), R1[9], R2[9], R3[9];
    double p3[3] = { urand(), urand(), urand() };
    mat3_identity(Rrel);
    memset(prel, 0, sizeof(double) * 3);
    switch (t) {
    case CONSTRAINT_ATPOINT:
    case CONSTRAINT_SPHERICAL: {
        double q[4];
        rand_quat(q);
        quat_to_mat(q, Rrel);
        break;
    }
    case CONSTRAINT_INLINE: {
        double q[4];
        rand_quat(q);
        quat_to_mat(q, Rrel);
        prel[2] = p3[2];
        break;
    }
    case CONSTRAINT_INPLANE: {
        double q[4];
        rand_quat(q);
        quat_to_mat(q, Rrel);
        prel[0] = p3[0];
        prel[1] = p3[1];
        break;
    }
    case CONSTRAINT_ORIENTATION: memcpy(prel, p3, sizeof p3); break;
    case CONSTRAINT_PARALLEL_AXES: rotz(a, Rrel); memcpy(prel, p3, sizeof p3); break;
    case CONSTRAINT_PERPENDICULAR:
        rotz(a, R1); roty(PI / 2, R2); rotz(b, R3); mul3(R1, R2, R3, Rrel);
        memcpy(prel, p3, sizeof p3);
        break;
    case CONSTRAINT_REVOLUTE: rotz(a, Rrel); break;
    case CONSTRAINT_TRANSLATIONAL: prel[2] = p3[2]; break;
    case CONSTRAINT_CYLINDRICAL: rotz(a, Rrel); prel[2] = p3[2]; break;
    case CONSTRAINT_PLANAR: rotz(a, Rrel); prel[0] = p3[0]; prel[1] = p3[1]; break;
    case CONSTRAINT_FIXED: break;
    case CONSTRAINT_UNIVERSAL:
        rotz(a, R1); roty(PI / 2, R2); rotz(b, R3); mul3(R1, R2, R3, Rrel);
        break;
    case CONSTRAINT_HOOKE: roty(a, R1); rotx(b, R2); mat3_mul(R1, R2, Rrel); break;
    case CONSTRAINT_CONVEL: {
        /* I·diag(1,−1,−1) is J tilted about an axis in J's xy plane. */
        double n[3] = { cos(a), sin(a), 0 };
        rot(n, b, R1);
        rotx(PI, R2);
        mat3_mul(R1, R2, Rrel);
        break;
    }
    default: break;
    }
}

static void check_joint(const joint_case *jc)
{
    for (int trial = 0; trial < 10; trial++) {
        config c;
        double Rrel[9], prel[3];
        assembled(jc->type, Rrel, prel);
        new_config(&c, Rrel, prel);
        CHECK(phi_max(jc->type, NULL, &c) < 1e-12);
        check_rank(jc->type, NULL, &c);

        const double zero[3] = { 0, 0, 0 };
        for (int k = 0; k < 3 && jc->allowed_rot[k] != NONE; k++) {
            config m = c;
            double u[3];
            dir_of(&m, jc->allowed_rot[k], u);
            move_i(&m, u, 0.4 * urand(), zero);
            CHECK(phi_max(jc->type, NULL, &m) < 1e-12);
        }
        for (int k = 0; k < 3 && jc->allowed_trans[k] != NONE; k++) {
            config m = c;
            double u[3];
            dir_of(&m, jc->allowed_trans[k], u);
            double len = 0.7 * urand();
            for (int i = 0; i < 3; i++) u[i] *= len;
            move_i(&m, u, 0.0, u);
            CHECK(phi_max(jc->type, NULL, &m) < 1e-12);
        }
        for (int k = 0; k < 3 && jc->forbidden_rot[k] != NONE; k++) {
            config m = c;
            double u[3];
            dir_of(&m, jc->forbidden_rot[k], u);
            move_i(&m, u, 1e-3, zero);
            CHECK(phi_max(jc->type, NULL, &m) > 1e-4);
        }
        for (int k = 0; k < 3 && jc->forbidden_trans[k] != NONE; k++) {
            config m = c;
            double u[3];
            dir_of(&m, jc->forbidden_trans[k], u);
            for (int i = 0; i < 3; i++) u[i] *= 1e-3;
            move_i(&m, u, 0.0, u);
            CHECK(phi_max(jc->type, NULL, &m) > 1e-4);
        }
    }
}

/* Newton on the one free angle chi of the output shaft: row `row` of the joint = 0. */
static double solve_shaft(constraint_type t, config *c, const double Ai0[9], double chi)
{
    for (int it = 0; it < 50; it++) {
        double R[9], A[9], phi[CONSTRAINT_MAX_ROWS], G[CONSTRAINT_MAX_ROWS * 12];
        rotz(chi, R);
        mat3_mul(Ai0, R, A);
        quat_from_mat(A, c->pi.q);
        constraint_eval(t, NULL, &c->pi, NULL, &c->mi, &c->pj, NULL, &c->mj, phi, G, NULL, NULL,
                        NULL);
        /* A_i = A_i0 Rz(chi): d/dchi is a body-axis angular velocity (0, 0, 1). */
        double step = phi[3] / G[12 * 3 + 5];
        chi -= step;
        if (fabs(step) < 1e-15) break;
    }
    return chi;
}

static void check_shafts(void)
{
    const double beta = 0.5;
    double Rb[9], Rx[9], Ai0[9];
    rotx(beta, Rb);
    rotx(PI, Rx);
    mat3_mul(Rb, Rx, Ai0); /* straight: z_I = −z_J, x_I = x_J; then bent by beta about x */
    config c;
    memset(&c, 0, sizeof c);
    mat3_identity(c.mi.C);
    mat3_identity(c.mj.C);
    double chi_cv = 0, chi_hk = 0;
    for (int step = 0; step <= 72; step++) {
        double psi = step * (2 * PI / 72), R[9];
        rotz(psi, R);
        quat_from_mat(R, c.pj.q);

        double phi[CONSTRAINT_MAX_ROWS], G[CONSTRAINT_MAX_ROWS * 12];
        /* CONVEL: rotation about z_I equal and opposite to that about z_J. */
        chi_cv = solve_shaft(CONSTRAINT_CONVEL, &c, Ai0, chi_cv - 2 * PI / 72);
        CHECK_NEAR(chi_cv, -psi, 1e-10, 0);
        constraint_eval(CONSTRAINT_CONVEL, NULL, &c.pi, NULL, &c.mi, &c.pj, NULL, &c.mj, phi, G,
                        NULL, NULL, NULL);
        CHECK(fabs(phi[0]) + fabs(phi[1]) + fabs(phi[2]) + fabs(phi[3]) < 1e-12);
        /* Shaft speeds from the velocity row: w_i = (0,0,w2), w_j = (0,0,w1) in body axes. */
        CHECK_NEAR(-G[12 * 3 + 11] / G[12 * 3 + 5], -1.0, 1e-12, 0);
        CHECK(rank_of(G, 4, 12) == 4);

        /* HOOKE on the same shafts: Cardan ratio, input yoke pin y_J in the shafts' plane at 0. */
        chi_hk = solve_shaft(CONSTRAINT_HOOKE, &c, Ai0, chi_hk - 2 * PI / 72);
        constraint_eval(CONSTRAINT_HOOKE, NULL, &c.pi, NULL, &c.mi, &c.pj, NULL, &c.mj, phi, G,
                        NULL, NULL, NULL);
        double ratio = fabs(G[12 * 3 + 11] / G[12 * 3 + 5]);
        double want = cos(beta) / (1 - sin(beta) * sin(beta) * cos(psi) * cos(psi));
        CHECK_NEAR(ratio, want, 1e-12, 1e-12);
    }
    /* Over a full turn the output made a full turn too (no slip of the solution). */
    CHECK_NEAR(chi_cv, -2 * PI, 1e-10, 0);
    CHECK_NEAR(chi_hk, -2 * PI, 1e-10, 0);
}

static void check_coordinates(void)
{
    /* REVOLUTE/CYLINDRICAL angle and translation, unwrapped past π. */
    double Rrel[9], prel[3] = { 0, 0, 0.37 };
    config c;
    for (int i = 0; i < 3; i++) c.pj.x[i] = urand();
    rand_quat(c.pj.q);
    rand_marker(&c.mi);
    rand_marker(&c.mj);
    const double angles[] = { 0.3, -2.9, 3.3, 7.0, -4.0 };
    for (int k = 0; k < 5; k++) {
        double th = angles[k];
        rotz(th, Rrel);
        place(&c, Rrel, prel);
        CHECK(phi_max(CONSTRAINT_CYLINDRICAL, NULL, &c) < 1e-12);
        joint_coord jc;
        joint_coord_eval(JOINT_COORD_ROTATION, th - 0.2, &c.pi, NULL, &c.mi, &c.pj, NULL, &c.mj, &jc);
        CHECK_NEAR(jc.value, th, 1e-12, 0);
        joint_coord_eval(JOINT_COORD_TRANSLATION, 0, &c.pi, NULL, &c.mi, &c.pj, NULL, &c.mj, &jc);
        CHECK_NEAR(jc.value, 0.37, 1e-12, 0);

        /* MOTION rows vanish when f equals the coordinate; ν = ḟ. */
        constraint_params p = { 0, 0, th + 0.1, th, 0.25, -0.5 };
        double phi[1], nu[1], gamma[1];
        constraint_eval(CONSTRAINT_MOTION_ROTATION, &p, &c.pi, NULL, &c.mi, &c.pj, NULL, &c.mj,
                        phi, NULL, NULL, gamma, nu);
        CHECK_NEAR(phi[0], 0, 1e-12, 0);
        CHECK_NEAR(nu[0], 0.25, 0, 0);
        CHECK_NEAR(gamma[0], -0.5, 1e-15, 0); /* zero twists: γ = −Φ_tt = f̈ */
        /* ... also when the angle committed at the last output is more than π behind (a wheel
           spun by a MOTION over a long output step): the branch follows f(t), so Φ is the
           small constraint error, not a 2π jump. */
        p.theta_ref = 0.0;
        p.f = th + 0.05;
        constraint_eval(CONSTRAINT_MOTION_ROTATION, &p, &c.pi, NULL, &c.mi, &c.pj, NULL, &c.mj,
                        phi, NULL, NULL, NULL, NULL);
        CHECK_NEAR(phi[0], -0.05, 1e-12, 0);
        p.f = 0.37;
        constraint_eval(CONSTRAINT_MOTION_TRANSLATION, &p, &c.pi, NULL, &c.mi, &c.pj, NULL, &c.mj,
                        phi, NULL, NULL, NULL, NULL);
        CHECK_NEAR(phi[0], 0, 1e-12, 0);

        /* SCREW: translation PITCH per turn along z_J with the right-handed angle. */
        const double pitch = 0.21;
        double pz[3] = { 0, 0, pitch * th / (2 * PI) };
        place(&c, Rrel, pz);
        constraint_params ps = { 0, pitch, th - 0.3, 0, 0, 0 };
        CHECK(phi_max(CONSTRAINT_SCREW, &ps, &c) < 1e-12);
        CHECK(phi_max(CONSTRAINT_CYLINDRICAL, NULL, &c) < 1e-12);
        pz[2] += 1e-3;
        place(&c, Rrel, pz);
        CHECK(phi_max(CONSTRAINT_SCREW, &ps, &c) > 9e-4);
    }

    /* MOTION X/Y/Z: displacement of I from J along J's axes. */
    double pxyz[3] = { 0.3, -0.2, 0.5 }, R[9];
    rotx(0.4, R);
    place(&c, R, pxyz);
    constraint_params p = { 0, 0, 0, 0, 0, 0 };
    const constraint_type mt[3] = { CONSTRAINT_MOTION_X, CONSTRAINT_MOTION_Y, CONSTRAINT_MOTION_Z };
    for (int k = 0; k < 3; k++) {
        p.f = pxyz[k];
        CHECK(phi_max(mt[k], &p, &c) < 1e-12);
    }

    /* MOTION B1/B2/B3: body-fixed 1-2-3 angles, A_Jᵀ A_I = Rx(b1) Ry(b2) Rz(b3), b1 and b3
     * past ±π by unwrapping. */
    const double b[3][3] = { { 0.3, -0.4, 1.2 }, { 3.5, 1.1, -3.6 }, { -2.0, -1.3, 6.5 } };
    for (int k = 0; k < 3; k++) {
        double R1[9], R2[9], R3[9], Rb[9];
        rotx(b[k][0], R1);
        roty(b[k][1], R2);
        rotz(b[k][2], R3);
        mul3(R1, R2, R3, Rb);
        place(&c, Rb, pxyz);
        const constraint_type bt[3] = { CONSTRAINT_MOTION_B1, CONSTRAINT_MOTION_B2,
                                        CONSTRAINT_MOTION_B3 };
        const joint_coord_kind bk[3] = { JOINT_COORD_B1, JOINT_COORD_B2, JOINT_COORD_B3 };
        for (int m = 0; m < 3; m++) {
            constraint_params pb = { 0, 0, b[k][m] + 0.25, b[k][m], 0, 0 };
            CHECK(phi_max(bt[m], &pb, &c) < 1e-12);
            joint_coord jc;
            joint_coord_eval(bk[m], b[k][m] - 0.25, &c.pi, NULL, &c.mi, &c.pj, NULL, &c.mj, &jc);
            CHECK_NEAR(jc.value, b[k][m], 1e-12, 0);
        }
    }

    /* RACKPIN: pinion I with x_I ∥ z_J at θ = 0, rotation θ about z_I; rack pitch line on the
     * +y_I side at PD/2, so rolling moves I by +PD/2·θ along z_J. */
    const double pd = 0.8;
    for (int k = 0; k < 5; k++) {
        double th = angles[k], R0[9], Rt[9];
        roty(-PI / 2, R0);
        rotz(th, Rt);
        mat3_mul(R0, Rt, Rrel);
        double pr[3] = { 0, -pd / 2, pd / 2 * th };
        place(&c, Rrel, pr);
        constraint_params pp = { pd, 0, th + 0.2, 0, 0, 0 };
        CHECK(phi_max(CONSTRAINT_RACKPIN, &pp, &c) < 1e-12);
        joint_coord jc;
        joint_coord_eval(JOINT_COORD_RACKPIN_ANGLE, th + 0.2, &c.pi, NULL, &c.mi, &c.pj, NULL,
                         &c.mj, &jc);
        CHECK_NEAR(jc.value, th, 1e-12, 0);
        /* Rolling kinematics by hand: pinion spinning at 1 rad/s about z_I (body-axis w = C_I z),
         * rack still: the I origin must move at +PD/2 along z_J for the row to stay satisfied. */
        double G[12];
        constraint_eval(CONSTRAINT_RACKPIN, &pp, &c.pi, NULL, &c.mi, &c.pj, NULL, &c.mj, NULL, G,
                        NULL, NULL, NULL);
        double wb[3] = { c.mi.C[2], c.mi.C[5], c.mi.C[8] };
        double zj[3] = { c.RJ[2], c.RJ[5], c.RJ[8] };
        double rate = 0;
        for (int i = 0; i < 3; i++) rate += G[3 + i] * wb[i] + G[i] * (pd / 2) * zj[i];
        /* (ω about the I origin does not move it: the body's v must carry the lever arm.) */
        double A[9], As[3], lever[3];
        quat_to_mat(c.pi.q, A);
        double wg[3];
        mat3_vec(A, wb, wg);
        mat3_vec(A, c.mi.s, As);
        vec3_cross(wg, As, lever); /* origin velocity v = v_I − w × (A s) */
        for (int i = 0; i < 3; i++) rate -= G[i] * lever[i];
        CHECK_NEAR(rate, 0, 1e-12, 0);
    }
}

int main(void)
{
    static const joint_case cases[] = {
        { CONSTRAINT_ATPOINT, { JX, JY, JZ }, { NONE }, { NONE }, { JX, JY, JZ } },
        { CONSTRAINT_INLINE, { JX, JY, JZ }, { JZ, NONE }, { NONE }, { JX, JY, NONE } },
        { CONSTRAINT_INPLANE, { JX, JY, JZ }, { JX, JY, NONE }, { NONE }, { JZ, NONE } },
        { CONSTRAINT_ORIENTATION, { NONE }, { JX, JY, JZ }, { JX, JY, JZ }, { NONE } },
        { CONSTRAINT_PARALLEL_AXES, { JZ, NONE }, { JX, JY, JZ }, { JX, JY, NONE }, { NONE } },
        { CONSTRAINT_PERPENDICULAR, { JZ, IZ, NONE }, { JX, JY, JZ }, { NXJ_ZI, NONE }, { NONE } },
        { CONSTRAINT_SPHERICAL, { JX, JY, JZ }, { NONE }, { NONE }, { JX, JY, JZ } },
        { CONSTRAINT_REVOLUTE, { JZ, NONE }, { NONE }, { JX, JY, NONE }, { JX, JY, JZ } },
        { CONSTRAINT_TRANSLATIONAL, { NONE }, { JZ, NONE }, { JX, JY, JZ }, { JX, JY, NONE } },
        { CONSTRAINT_CYLINDRICAL, { JZ, NONE }, { JZ, NONE }, { JX, JY, NONE }, { JX, JY, NONE } },
        { CONSTRAINT_PLANAR, { JZ, NONE }, { JX, JY, NONE }, { JX, JY, NONE }, { JZ, NONE } },
        { CONSTRAINT_FIXED, { NONE }, { NONE }, { JX, JY, JZ }, { JX, JY, JZ } },
        { CONSTRAINT_UNIVERSAL, { JZ, IZ, NONE }, { NONE }, { NXJ_ZI, NONE }, { JX, JY, JZ } },
        { CONSTRAINT_HOOKE, { JY, IX, NONE }, { NONE }, { NXJ_YJ_XI, NONE }, { JX, JY, JZ } },
        /* CONVEL: a twist of I about its own shaft or about J's is forbidden. */
        { CONSTRAINT_CONVEL, { NONE }, { NONE }, { JZ, IZ, NONE }, { JX, JY, JZ } },
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        check_joint(&cases[k]);
        CHECK(constraint_rows(cases[k].type) > 0);
    }

    /* Row counts of the joint table. */
    CHECK(constraint_rows(CONSTRAINT_SPHERICAL) == 3);
    CHECK(constraint_rows(CONSTRAINT_REVOLUTE) == 5);
    CHECK(constraint_rows(CONSTRAINT_TRANSLATIONAL) == 5);
    CHECK(constraint_rows(CONSTRAINT_CYLINDRICAL) == 4);
    CHECK(constraint_rows(CONSTRAINT_PLANAR) == 3);
    CHECK(constraint_rows(CONSTRAINT_FIXED) == 6);
    CHECK(constraint_rows(CONSTRAINT_UNIVERSAL) == 4);
    CHECK(constraint_rows(CONSTRAINT_HOOKE) == 4);
    CHECK(constraint_rows(CONSTRAINT_CONVEL) == 4);
    CHECK(constraint_rows(CONSTRAINT_RACKPIN) == 1);
    CHECK(constraint_rows(CONSTRAINT_SCREW) == 1);

    check_coordinates();
    check_shafts();
    return check_finish("constraint_joints");
}
