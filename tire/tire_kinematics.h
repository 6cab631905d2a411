/* Wheel kinematics relative to the road (the seed's "About Axis Systems and Sign Conventions").
 *
 * Input: the wheel centre's position, spin axis, velocity and angular velocity, all in the road
 * reference marker's axes (SI; velocities relative to the road).  The spin axis is the wheel
 * centre marker's y axis, which the seed ("MARKER Locations and Orientations") puts along the
 * spin axis pointing to the LEFT of the vehicle for every wheel, left or right.
 *
 * Contact (the one point follower, road-models.md §8.1): the contact point C is the point of
 * the line where the wheel plane cuts the road tangent plane that is closest to the wheel centre
 * W; the road is asked for height and normal below W, then again below C (a few passes, exact
 * after one for a plane).
 *
 * Axes, all right-handed, written as unit vectors in road axes:
 *   W (ISO-W, TYDEX W) at C: x = unit(s x n) (wheel heading, in the road plane), z = n (road
 *     normal, up), y = z x x (left).
 *   C (ISO-C, TYDEX C) at W: x = the same heading, y = s (spin axis), z = x x y (in the wheel
 *     plane, up).
 * Quantities:
 *   rl       loaded radius |C - W|;  rho = R0 - rl the penetration (contact when > 0)
 *   rho_dot  d rho/dt, from the analytic time derivative of rl (the contact point slides along
 *            the road tangent plane)
 *   gamma    inclination, asin(s . n): the rotation of the wheel plane about x of W, > 0 when
 *            the top of the wheel leans to -y of W, to the right seen from behind (ISO 8855,
 *            TYDEX, MF-Tyre: for a left wheel leaning inward, for a right wheel outward).  ISO defines it by
 *            geometry, so it is not mirrored by the side flag; the side goes to the model (for
 *            the mirrored characteristics of a tire fitted on the other side).
 *   omega    spin rate: the angular velocity's component along s (> 0 rolling forward)
 *   vcx, vcy velocity of the contact point C along x and y of W (the geometric point, moving
 *            with the wheel), relative to the road surface's material (minus
 *            road_point.velocity: a drum rig's surface moves; 0 on fixed roads); vsy = vcy is the lateral slip velocity (seed: "Vsy = Vy"),
 *            vsx = vcx - omega * Re with the model's effective rolling radius Re
 *   kappa    -vsx / |vcx|,  alpha = atan2(vsy, |vcx|)  (ISO, the seed's Fiala chapter); |vcx| is
 *            floored at TIRE_KIN_VLOW in kappa so a wheel at rest gives finite slip
 *   psidot   yaw rate of the W axes about n;  phit = -psidot / vcx (Pacejka's turn slip, the yaw
 *            part; the camber part is -(-omega sin gamma)/vcx and models that want the total
 *            spin add it themselves), vcx floored at TIRE_KIN_VLOW keeping its sign. */
#ifndef ADMRUN_TIRE_KINEMATICS_H
#define ADMRUN_TIRE_KINEMATICS_H

#include "road/road.h"
#include "tire/tire_model.h"

#define TIRE_KIN_VLOW 1e-3 /* m/s, floor of |vcx| in the slip ratios */

typedef struct tire_wheel_state {
    double centre[3];    /* W, m */
    double spin_axis[3]; /* s, unit (normalised again here) */
    double velocity[3];  /* dW/dt, m/s */
    double omega[3];     /* wheel angular velocity, rad/s */
} tire_wheel_state;

typedef struct tire_contact {
    int in_contact;      /* rho > 0 */
    double point[3];     /* C */
    double w_axes[3][3]; /* rows: x, y, z of W */
    double c_axes[3][3]; /* rows: x, y, z of C */
    double rl, rho, rho_dot;
    double gamma;
    double omega;
    double vcx, vcy;
    double psidot;
    double mu;           /* road friction scaling at C */
} tire_contact;

/* The point-follower contact of a wheel of unloaded radius r0 on a road.  Returns 0, or -1 when
 * the road cannot answer or the wheel plane is parallel to the road (spin axis along the normal);
 * c is then zeroed with in_contact = 0. */
int tire_contact_point_follower(const road *r, const tire_wheel_state *w, double r0,
                                tire_contact *c);

/* The 3D equivalent-volume contact (road-models.md §8.4) where the road has one (the 3D shell
 * road, road_equivalent_contact): the point follower's geometry on the road's equivalent plane, with
 * rho_dot including the plane's own motion (a central difference along the wheel's motion over
 * about 1 mm); the plain point follower where the road has no equivalent contact or the tire does
 * not touch it.  Returns as tire_contact_point_follower. */
int tire_contact_equivalent_volume(const road *r, const tire_wheel_state *w,
                                   const road_tire_shape *tire, tire_contact *c);

/* The 5.2.1 tire's equivalent-plane contact (tire/tire_equivalent_plane.h) of a wheel of
 * unloaded radius r0 with the section angle and increments of spec: the point follower's
 * geometry on the equivalent plane, rho_dot including the plane's own motion (a central
 * difference along the wheel's motion over about 1 mm, as the volume contact); the plain point
 * follower where no part of the section is below the road.  Returns as
 * tire_contact_point_follower. */
int tire_contact_equivalent_plane(const road *r, const tire_wheel_state *w, double r0,
                                  const tire_contact_spec *spec, tire_contact *c);

/* Fills the kinematic inputs of a model from a contact (rho, rho_dot, kappa, alpha, gamma,
 * phit, vcx, vsx, vsy, omega, mu_road) with effective rolling radius re.  Leaves vertical,
 * fz, time, side and use_mode as they are. */
void tire_input_from_contact(const tire_contact *c, double re, tire_input *in);

/* The force and moment of the road on the wheel, moved from C (model output, W axes) to the
 * wheel centre W, in road axes: F = fx xW + fy yW + fz zW, M_W = M_C + (C - W) x F. */
void tire_force_at_centre(const tire_contact *c, const double centre[3], const tire_output *o,
                          double force[3], double torque[3]);

/* The same force and moment in the ISO-C axes at W (REQTYP 6 style): components along the rows
 * of c->c_axes. */
void tire_force_in_c_axes(const tire_contact *c, const double centre[3], const tire_output *o,
                          double force[3], double torque[3]);

#endif
