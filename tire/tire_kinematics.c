/* Wheel kinematics relative to the road: contact point, W and C axes, slip, force transfer.
 * Definitions in tire_kinematics.h. */
#include <math.h>
#include <string.h>

#include "tire/tire_kinematics.h"
#include "tire/tire_equivalent_plane.h"

static double dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross(const double a[3], const double b[3], double out[3])
{
    double o0 = a[1] * b[2] - a[2] * b[1];
    double o1 = a[2] * b[0] - a[0] * b[2];
    double o2 = a[0] * b[1] - a[1] * b[0];
    out[0] = o0;
    out[1] = o1;
    out[2] = o2;
}

static double norm(const double a[3]) { return sqrt(dot(a, a)); }

/* Passes of the point follower: one is exact on a plane; curved roads converge quickly for
 * wavelengths longer than the tire (the method's stated range of validity). */
#define CONTACT_PASSES 4

int tire_contact_point_follower(const road *r, const tire_wheel_state *w, double r0,
                                tire_contact *c)
{
    memset(c, 0, sizeof *c);
    double s[3] = {w->spin_axis[0], w->spin_axis[1], w->spin_axis[2]};
    double sl = norm(s);
    if (!(sl > 0)) return -1;
    for (int i = 0; i < 3; i++) s[i] /= sl;

    road_point rp;
    if (road_query(r, w->centre[0], w->centre[1], &rp) != 0) return -1;
    double p[3] = {w->centre[0], w->centre[1], rp.z};
    double n[3], x[3], rdir[3], a[3], al = 0, nr = 0, t = 0, cpt[3];
    for (int pass = 0; pass < CONTACT_PASSES; pass++) {
        double nl = norm(rp.normal);
        for (int i = 0; i < 3; i++) n[i] = rp.normal[i] / nl;
        cross(s, n, a);
        al = norm(a);
        if (!(al > 1e-12)) return -1; /* wheel lying flat on the road */
        for (int i = 0; i < 3; i++) x[i] = a[i] / al;
        cross(s, x, rdir);            /* in the wheel plane, towards the road */
        nr = dot(n, rdir);
        if (!(nr < -1e-12)) return -1;
        double pw[3] = {p[0] - w->centre[0], p[1] - w->centre[1], p[2] - w->centre[2]};
        t = dot(n, pw) / nr;
        for (int i = 0; i < 3; i++) cpt[i] = w->centre[i] + t * rdir[i];
        if (pass + 1 == CONTACT_PASSES) break;
        if (road_query(r, cpt[0], cpt[1], &rp) != 0) return -1;
        p[0] = cpt[0];
        p[1] = cpt[1];
        p[2] = rp.z;
    }

    double y[3];
    cross(n, x, y);
    memcpy(c->point, cpt, sizeof cpt);
    memcpy(c->w_axes[0], x, sizeof x);
    memcpy(c->w_axes[1], y, sizeof y);
    memcpy(c->w_axes[2], n, sizeof n);
    memcpy(c->c_axes[0], x, sizeof x);
    memcpy(c->c_axes[1], s, sizeof s);
    cross(x, s, c->c_axes[2]);
    c->rl = t;
    c->rho = r0 - t;
    c->in_contact = c->rho > 0;
    /* ISO 8855 / TYDEX: the inclination is the wheel plane's rotation about x of W, positive with
     * the top leaning to -y (to the right seen from behind); the spin axis (to the wheel's left)
     * then points above the road plane, s . n = sin(gamma) > 0. */
    c->gamma = asin(fmax(-1.0, fmin(1.0, dot(s, n))));
    c->omega = dot(w->omega, s);
    c->mu = rp.mu;

    /* Rates.  The spin axis turns with the wheel: ds/dt = omega x s (the spin itself does not
     * move s).  The normal is taken as constant over the step (exact on a plane). */
    double sdot[3], adot[3], xdot[3], rdot[3], t1[3], t2[3];
    cross(w->omega, s, sdot);
    cross(sdot, n, adot);
    double xa = dot(x, adot);
    for (int i = 0; i < 3; i++) xdot[i] = (adot[i] - x[i] * xa) / al;
    cross(sdot, x, t1);
    cross(s, xdot, t2);
    for (int i = 0; i < 3; i++) rdot[i] = t1[i] + t2[i];
    double pw[3] = {p[0] - w->centre[0], p[1] - w->centre[1], p[2] - w->centre[2]};
    double tdot = -dot(n, w->velocity) / nr - dot(n, pw) * dot(n, rdot) / (nr * nr);
    c->rho_dot = -tdot;
    /* The slip velocity is relative to the surface material: a moving surface (a drum rig's,
     * road_point.velocity; 0 on a fixed road) is subtracted from the contact point's velocity. */
    double cdot[3];
    for (int i = 0; i < 3; i++)
        cdot[i] = w->velocity[i] + tdot * rdir[i] + t * rdot[i] - rp.velocity[i];
    c->vcx = dot(cdot, x);
    c->vcy = dot(cdot, y);
    c->psidot = dot(xdot, y);
    return 0;
}

/* The wheel state a short time h ahead (*ahead) and behind (*behind) along its motion: centre
 * moved with its velocity, spin axis turned with its angular velocity.  The contact methods that
 * fit a plane to the road difference rho over these to get rho_dot; h is chosen for about 1 mm
 * of travel of the rim.  Returns h. */
static double wheel_states_along_motion(const tire_wheel_state *w, double r0,
                                        tire_wheel_state *ahead, tire_wheel_state *behind)
{
    double s[3], ds[3];
    double sl = norm(w->spin_axis);
    for (int i = 0; i < 3; i++) s[i] = w->spin_axis[i] / sl;
    cross(w->omega, s, ds);
    double h = 1e-3 / fmax(norm(w->velocity) + norm(ds) * r0, 1e-3);
    *ahead = *w;
    *behind = *w;
    for (int i = 0; i < 3; i++) {
        ahead->centre[i] += h * w->velocity[i];
        behind->centre[i] -= h * w->velocity[i];
        ahead->spin_axis[i] = s[i] + h * ds[i];
        behind->spin_axis[i] = s[i] - h * ds[i];
    }
    return h;
}

/* rho of the equivalent-volume contact (or the point follower's where the tire is clear). */
static int equivalent_rho(const road *r, const tire_wheel_state *w, const road_tire_shape *tire,
                          double *rho)
{
    road_equivalent e;
    road plane;
    tire_contact c;
    int rc = road_equivalent_contact(r, w->centre, w->spin_axis, tire, &e);
    if (rc < 0) return -1;
    if (rc == 0) road_plane_from_equivalent(&plane, &e);
    if (tire_contact_point_follower(rc == 0 ? &plane : r, w, tire->r0, &c) != 0) return -1;
    *rho = c.rho;
    return 0;
}

int tire_contact_equivalent_volume(const road *r, const tire_wheel_state *w,
                                   const road_tire_shape *tire, tire_contact *c)
{
    road_equivalent e;
    if (road_equivalent_contact(r, w->centre, w->spin_axis, tire, &e) != 0)
        return tire_contact_point_follower(r, w, tire->r0, c);
    road plane;
    road_plane_from_equivalent(&plane, &e);
    if (tire_contact_point_follower(&plane, w, tire->r0, c) != 0) return -1;
    tire_wheel_state wp, wm;
    double h = wheel_states_along_motion(w, tire->r0, &wp, &wm);
    double rp, rm;
    if (equivalent_rho(r, &wp, tire, &rp) == 0 && equivalent_rho(r, &wm, tire, &rm) == 0)
        c->rho_dot = (rp - rm) / (2 * h);
    return 0;
}

/* rho of the equivalent-plane contact at a wheel state (the point follower's when clear). */
static int plane_rho(const road *r, const tire_wheel_state *w, double r0, const tire_contact_spec *spec,
                     double *rho)
{
    tire_plane_contact pc;
    road plane;
    tire_contact c;
    int rc = tire_equivalent_plane(r, w->centre, w->spin_axis, r0, spec->plane_angle,
                                   spec->plane_increments, &pc);
    if (rc < 0) return -1;
    if (rc == 0) road_plane_from_equivalent(&plane, &pc.plane);
    if (tire_contact_point_follower(rc == 0 ? &plane : r, w, r0, &c) != 0) return -1;
    *rho = c.rho;
    return 0;
}

int tire_contact_equivalent_plane(const road *r, const tire_wheel_state *w, double r0,
                                  const tire_contact_spec *spec, tire_contact *c)
{
    tire_plane_contact pc;
    int rc = tire_equivalent_plane(r, w->centre, w->spin_axis, r0, spec->plane_angle,
                                   spec->plane_increments, &pc);
    if (rc < 0) {
        memset(c, 0, sizeof *c);
        return -1;
    }
    if (rc == 1) return tire_contact_point_follower(r, w, r0, c);
    road plane;
    road_plane_from_equivalent(&plane, &pc.plane);
    if (tire_contact_point_follower(&plane, w, r0, c) != 0) return -1;
    /* the plane moves as the wheel rolls over an obstacle: rho_dot along the wheel's motion */
    tire_wheel_state wp, wm;
    double h = wheel_states_along_motion(w, r0, &wp, &wm);
    double rp, rm;
    if (plane_rho(r, &wp, r0, spec, &rp) == 0 && plane_rho(r, &wm, r0, spec, &rm) == 0)
        c->rho_dot = (rp - rm) / (2 * h);
    return 0;
}

void tire_input_from_contact(const tire_contact *c, double re, tire_input *in)
{
    double vabs = fabs(c->vcx);
    double vfloor = fmax(vabs, TIRE_KIN_VLOW);
    in->rho = c->rho;
    in->rho_dot = c->rho_dot;
    in->vcx = c->vcx;
    in->omega = c->omega;
    in->vsx = c->vcx - c->omega * re;
    in->vsy = c->vcy;
    in->kappa = -in->vsx / vfloor;
    in->alpha = atan2(in->vsy, vabs);
    in->gamma = c->gamma;
    in->phit = -c->psidot / (c->vcx < 0 ? -vfloor : vfloor);
    in->mu_road = c->mu;
}

void tire_force_at_centre(const tire_contact *c, const double centre[3], const tire_output *o,
                          double force[3], double torque[3])
{
    double f[3], m[3], arm[3], am[3];
    for (int i = 0; i < 3; i++) {
        f[i] = o->fx * c->w_axes[0][i] + o->fy * c->w_axes[1][i] + o->fz * c->w_axes[2][i];
        m[i] = o->mx * c->w_axes[0][i] + o->my * c->w_axes[1][i] + o->mz * c->w_axes[2][i];
        arm[i] = c->point[i] - centre[i];
    }
    cross(arm, f, am);
    for (int i = 0; i < 3; i++) {
        force[i] = f[i];
        torque[i] = m[i] + am[i];
    }
}

void tire_force_in_c_axes(const tire_contact *c, const double centre[3], const tire_output *o,
                          double force[3], double torque[3])
{
    double f[3], m[3];
    tire_force_at_centre(c, centre, o, f, m);
    for (int k = 0; k < 3; k++) {
        force[k] = dot(f, c->c_axes[k]);
        torque[k] = dot(m, c->c_axes[k]);
    }
}
