/* Wheel kinematics relative to the road (tire/tire_kinematics.c) against hand-derived cases:
 * a wheel rolling straight (kappa = 0 exactly when Omega Re = Vx, rl = height, rho = R0 - h),
 * a wheel yawed by 5 degrees moving straight (alpha = -5 degrees, ISO), a cambered wheel
 * (top leaning to +y by 3 degrees: gamma = -3 degrees, ISO's rotation about x; rl = h / cos gamma), braking and driving slip, turn slip of a
 * wheel on a circle, the penetration rate against a central difference of rho along the motion,
 * and the force transfer to the wheel centre against the moment balance M_W = M_C + (C - W) x F
 * written out by hand. */
#include <math.h>
#include <string.h>

#include "road/road.h"
#include "tests/check.h"
#include "tire/tire_kinematics.h"

#define DEG 0.017453292519943295769

static road flat_road_at(double offset)
{
    static char text[512];
    snprintf(text, sizeof text,
             "[UNITS]\n LENGTH = 'meter'\n ANGLE = 'radians'\n[MODEL]\n METHOD = '2D'\n"
             " ROAD_TYPE = 'flat'\n[PARAMETERS]\n OFFSET = %.17g\n MU = 0.9\n", offset);
    diag_list d;
    diag_init(&d, stderr);
    teim_file *f = teim_read_buffer("flat.rdf", text, strlen(text), &d);
    road r;
    memset(&r, 0, sizeof r);
    CHECK(f && road_load(f, &d, &r) == 0);
    teim_free(f);
    diag_free(&d);
    return r;
}

static tire_wheel_state wheel(double x, double y, double z, double sx, double sy, double sz)
{
    tire_wheel_state w;
    memset(&w, 0, sizeof w);
    w.centre[0] = x; w.centre[1] = y; w.centre[2] = z;
    w.spin_axis[0] = sx; w.spin_axis[1] = sy; w.spin_axis[2] = sz;
    return w;
}

static void test_straight_rolling(const road *r)
{
    const double r0 = 0.31, h = 0.3, re = 0.3, v = 20.0;
    tire_wheel_state w = wheel(1.0, 2.0, h, 0, 1, 0);
    w.velocity[0] = v;
    w.omega[1] = v / re;
    tire_contact c;
    CHECK(tire_contact_point_follower(r, &w, r0, &c) == 0);
    CHECK(c.in_contact);
    CHECK_NEAR(c.rl, h, 1e-15, 0);
    CHECK_NEAR(c.rho, r0 - h, 1e-15, 0);
    CHECK_NEAR(c.point[0], 1.0, 1e-15, 0);
    CHECK_NEAR(c.point[1], 2.0, 1e-15, 0);
    CHECK_NEAR(c.point[2], 0.0, 1e-15, 0);
    CHECK_NEAR(c.w_axes[0][0], 1, 1e-15, 0); /* x forward */
    CHECK_NEAR(c.w_axes[1][1], 1, 1e-15, 0); /* y left */
    CHECK_NEAR(c.w_axes[2][2], 1, 1e-15, 0); /* z up */
    CHECK_NEAR(c.c_axes[2][2], 1, 1e-15, 0);
    CHECK_NEAR(c.mu, 0.9, 0, 1e-15);
    tire_input in;
    memset(&in, 0, sizeof in);
    tire_input_from_contact(&c, re, &in);
    CHECK_NEAR(in.kappa, 0.0, 1e-15, 0);
    CHECK_NEAR(in.alpha, 0.0, 1e-15, 0);
    CHECK_NEAR(in.gamma, 0.0, 1e-15, 0);
    CHECK_NEAR(in.vcx, v, 0, 1e-15);
    CHECK_NEAR(in.omega, v / re, 0, 1e-15);
    CHECK_NEAR(in.rho_dot, 0.0, 1e-15, 0);
    CHECK_NEAR(in.phit, 0.0, 1e-15, 0);

    /* braking to 90 % of the rolling speed: kappa = -0.1; driving 110 %: +0.1 */
    w.omega[1] = 0.9 * v / re;
    tire_contact_point_follower(r, &w, r0, &c);
    tire_input_from_contact(&c, re, &in);
    CHECK_NEAR(in.kappa, -0.1, 1e-15, 0);
    CHECK_NEAR(in.vsx, 0.1 * v, 1e-13, 0);
    w.omega[1] = 1.1 * v / re;
    tire_contact_point_follower(r, &w, r0, &c);
    tire_input_from_contact(&c, re, &in);
    CHECK_NEAR(in.kappa, 0.1, 1e-15, 0);
    /* locked wheel: kappa = -1 */
    w.omega[1] = 0;
    tire_contact_point_follower(r, &w, r0, &c);
    tire_input_from_contact(&c, re, &in);
    CHECK_NEAR(in.kappa, -1.0, 1e-15, 0);
    /* lifted off: no contact */
    w = wheel(0, 0, 0.5, 0, 1, 0);
    tire_contact_point_follower(r, &w, r0, &c);
    CHECK(!c.in_contact);
    CHECK_NEAR(c.rho, r0 - 0.5, 1e-15, 0);
}

static void test_yawed_wheel(const road *r)
{
    /* heading turned +5 deg (to the left) about z, travelling along global x: the contact point
     * moves to -y of W, so alpha = -5 deg; and +5 deg when yawed to the right. */
    for (int sign = -1; sign <= 1; sign += 2) {
        double psi = sign * 5 * DEG, v = 15;
        tire_wheel_state w = wheel(0, 0, 0.29, -sin(psi), cos(psi), 0);
        w.velocity[0] = v;
        w.omega[0] = -sin(psi) * v / 0.29;
        w.omega[1] = cos(psi) * v / 0.29;
        tire_contact c;
        CHECK(tire_contact_point_follower(r, &w, 0.3, &c) == 0);
        tire_input in;
        memset(&in, 0, sizeof in);
        tire_input_from_contact(&c, 0.29, &in);
        CHECK_NEAR(in.alpha, -psi, 1e-15, 0);
        CHECK_NEAR(c.w_axes[0][0], cos(psi), 1e-15, 0);
        CHECK_NEAR(c.w_axes[0][1], sin(psi), 1e-15, 0);
        CHECK_NEAR(in.vcx, v * cos(psi), 1e-13, 0);
        CHECK_NEAR(in.vsy, -v * sin(psi), 1e-13, 0);
        /* spin matched to the heading component: kappa = -(vcx - Omega Re)/vcx with
         * Omega Re = v, so kappa = (v - v cos psi)/(v cos psi) */
        CHECK_NEAR(in.kappa, (1 - cos(psi)) / cos(psi), 1e-13, 0);
    }
}

static void test_cambered_wheel(const road *r)
{
    /* top leaning to +y by 3 deg: the spin axis (pointing left) tips down, s = (0, cos, -sin):
     * gamma = -3 deg (ISO 8855 / TYDEX: the rotation of the wheel plane about x of W, > 0 with
     * the top to -y); the contact point sits below and beside W at rl = h / cos(gamma). */
    const double g = 3 * DEG, h = 0.28;
    tire_wheel_state w = wheel(0, 0, h, 0, cos(g), -sin(g));
    w.velocity[0] = 10;
    tire_contact c;
    CHECK(tire_contact_point_follower(r, &w, 0.3, &c) == 0);
    CHECK_NEAR(c.gamma, -g, 1e-15, 0);
    CHECK_NEAR(c.rl, h / cos(g), 1e-15, 0);
    CHECK_NEAR(c.point[1], -h * tan(g), 1e-15, 0); /* the contact point is towards -y */
    CHECK_NEAR(c.point[2], 0, 1e-15, 0);
    /* a right-side wheel leaning outward (its top to -y): gamma = +3 deg (ISO, not mirrored) */
    w = wheel(0, 0, h, 0, cos(g), sin(g));
    CHECK(tire_contact_point_follower(r, &w, 0.3, &c) == 0);
    CHECK_NEAR(c.gamma, g, 1e-15, 0);
    /* bounce of a cambered wheel: rho_dot = -vz / cos(gamma) */
    w.velocity[2] = -0.5;
    tire_contact_point_follower(r, &w, 0.3, &c);
    CHECK_NEAR(c.rho_dot, 0.5 / cos(g), 1e-14, 0);
}

/* Rodrigues rotation of v by the rotation vector phi. */
static void rotate(const double phi[3], const double v[3], double out[3])
{
    double a = sqrt(phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2]);
    if (a == 0) { memcpy(out, v, 3 * sizeof *v); return; }
    double k[3] = {phi[0] / a, phi[1] / a, phi[2] / a};
    double kv[3] = {k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]};
    double kd = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
    for (int i = 0; i < 3; i++) out[i] = v[i] * cos(a) + kv[i] * sin(a) + k[i] * kd * (1 - cos(a));
}

static void test_rates_by_differences(const road *r)
{
    /* A general motion: camber, yaw, bounce, roll and yaw rates.  rho_dot, the contact point's
     * velocity and the yaw rate of the W axes against central differences over +-dt. */
    const double dt = 1e-6;
    tire_wheel_state w = wheel(0.2, -0.1, 0.29, 0.1, 0.98, -0.07);
    double vel[3] = {12.0, 0.8, -0.3}, om[3] = {0.4, 40.0, 0.6};
    memcpy(w.velocity, vel, sizeof vel);
    memcpy(w.omega, om, sizeof om);
    tire_contact c, cp, cm;
    CHECK(tire_contact_point_follower(r, &w, 0.31, &c) == 0);
    tire_wheel_state wp = w, wm = w;
    double php[3], phm[3];
    for (int i = 0; i < 3; i++) {
        wp.centre[i] += vel[i] * dt;
        wm.centre[i] -= vel[i] * dt;
        php[i] = om[i] * dt;
        phm[i] = -om[i] * dt;
    }
    double sl = sqrt(w.spin_axis[0] * w.spin_axis[0] + w.spin_axis[1] * w.spin_axis[1] + w.spin_axis[2] * w.spin_axis[2]);
    double s[3] = {w.spin_axis[0] / sl, w.spin_axis[1] / sl, w.spin_axis[2] / sl};
    rotate(php, s, wp.spin_axis);
    rotate(phm, s, wm.spin_axis);
    tire_contact_point_follower(r, &wp, 0.31, &cp);
    tire_contact_point_follower(r, &wm, 0.31, &cm);
    CHECK_NEAR(c.rho_dot, (cp.rho - cm.rho) / (2 * dt), 1e-7, 0);
    double vc[3];
    for (int i = 0; i < 3; i++) vc[i] = (cp.point[i] - cm.point[i]) / (2 * dt);
    CHECK_NEAR(c.vcx, vc[0] * c.w_axes[0][0] + vc[1] * c.w_axes[0][1] + vc[2] * c.w_axes[0][2], 1e-6, 0);
    CHECK_NEAR(c.vcy, vc[0] * c.w_axes[1][0] + vc[1] * c.w_axes[1][1] + vc[2] * c.w_axes[1][2], 1e-6, 0);
    double xd[3];
    for (int i = 0; i < 3; i++) xd[i] = (cp.w_axes[0][i] - cm.w_axes[0][i]) / (2 * dt);
    CHECK_NEAR(c.psidot, xd[0] * c.w_axes[1][0] + xd[1] * c.w_axes[1][1] + xd[2] * c.w_axes[1][2], 1e-7, 0);
}

static void test_turn_slip(const road *r)
{
    /* upright wheel on a left-hand circle of radius 20 m at 10 m/s: yaw rate 0.5 rad/s,
     * phit = -psidot / vcx = -1/20 1/m */
    tire_wheel_state w = wheel(0, 0, 0.3, 0, 1, 0);
    w.velocity[0] = 10;
    w.omega[1] = 10 / 0.3;
    w.omega[2] = 0.5;
    tire_contact c;
    tire_contact_point_follower(r, &w, 0.31, &c);
    tire_input in;
    memset(&in, 0, sizeof in);
    tire_input_from_contact(&c, 0.3, &in);
    CHECK_NEAR(c.psidot, 0.5, 1e-15, 0);
    CHECK_NEAR(in.phit, -1.0 / 20, 1e-15, 0);
}

static void test_force_transfer(const road *r)
{
    const double g = 4 * DEG, h = 0.28;
    tire_wheel_state w = wheel(0.5, 0.25, h + 0.1, 0, cos(g), -sin(g));
    tire_contact c;
    CHECK(tire_contact_point_follower(r, &w, 0.3, &c) == 0);
    tire_output o;
    memset(&o, 0, sizeof o);
    o.fx = 1200; o.fy = -2500; o.fz = 4100; o.mx = 15; o.my = -20; o.mz = 60;
    double f[3], m[3];
    tire_force_at_centre(&c, w.centre, &o, f, m);
    /* On the flat road W axes are the road axes; the arm C - W is (0, -h tan g, -h) / ... */
    double arm[3] = {c.point[0] - w.centre[0], c.point[1] - w.centre[1], c.point[2] - w.centre[2]};
    CHECK_NEAR(arm[2], -h, 1e-15, 0);
    CHECK_NEAR(arm[1], -h * tan(g), 1e-15, 0);
    CHECK_NEAR(f[0], 1200, 1e-12, 0);
    CHECK_NEAR(f[1], -2500, 1e-12, 0);
    CHECK_NEAR(f[2], 4100, 1e-12, 0);
    /* moment balance about W, written out: M_W = M_C + arm x F */
    CHECK_NEAR(m[0], 15 + (arm[1] * 4100 - arm[2] * -2500), 1e-10, 0);
    CHECK_NEAR(m[1], -20 + (arm[2] * 1200 - arm[0] * 4100), 1e-10, 0);
    CHECK_NEAR(m[2], 60 + (arm[0] * -2500 - arm[1] * 1200), 1e-10, 0);
    /* The same at an upright wheel: the textbook M_W = (Mx + Rl Fy, My - Rl Fx, Mz). */
    w = wheel(0, 0, h + 0.1, 0, 1, 0);
    tire_contact_point_follower(r, &w, 0.3, &c);
    tire_force_at_centre(&c, w.centre, &o, f, m);
    CHECK_NEAR(m[0], 15 + h * -2500, 1e-10, 0);
    CHECK_NEAR(m[1], -20 - h * 1200, 1e-10, 0);
    CHECK_NEAR(m[2], 60, 1e-10, 0);
    /* In the C axes (x heading, y spin axis, z up in the wheel plane) of the cambered wheel,
     * the force's components are its projections. */
    w = wheel(0.5, 0.25, h + 0.1, 0, cos(g), -sin(g));
    tire_contact_point_follower(r, &w, 0.3, &c);
    double fc[3], mc[3];
    tire_force_in_c_axes(&c, w.centre, &o, fc, mc);
    CHECK_NEAR(fc[0], 1200, 1e-10, 0);
    CHECK_NEAR(fc[1], -2500 * cos(g) - 4100 * sin(g), 1e-10, 0);
    CHECK_NEAR(fc[2], -2500 * sin(g) + 4100 * cos(g), 1e-10, 0); /* z_C = x x s = (0, sin g, cos g) */
}

int main(void)
{
    road r = flat_road_at(0.1);
    road r0 = flat_road_at(0.0);
    test_straight_rolling(&r0);
    test_yawed_wheel(&r0);
    test_cambered_wheel(&r0);
    test_rates_by_differences(&r0);
    test_turn_slip(&r0);
    test_force_transfer(&r);
    road_free(&r);
    road_free(&r0);
    return check_finish("tire_kinematics");
}
