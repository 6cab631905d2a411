/* PAC MC's contact with the road: the one-point (disc) contact of every handling tire, or the
 * seed's "Tire Cross-Section Profile Contact Method" when the file has a
 * [SECTION_PROFILE_TABLE].
 *
 * The profile (seed): the section height y as a function of the lateral coordinate x across the
 * tread, measured from the crown, continuous and monotone increasing, symmetric about the wheel
 * plane.  Here: a table {x y} (columns by name, or the two columns in order), lengths in the
 * file's [UNITS], x ascending from 0 (the wheel plane) to the tread's edge, y increasing; y is
 * taken relative to the first row, so the crown (x = 0) is at UNLOADED_RADIUS from the wheel
 * centre.  Between the rows a not-a-knot cubic spline (exact for a profile y = a x^2 + b x^3
 * sampled at four rows or more; the seed recommends fitting a polynomial and tabulating it).
 *
 * Geometry, in the plane through the wheel centre W normal to the heading (x of W): the surface
 * point at section coordinate s along the spin axis (s > 0 on the side the wheel top leans to) is
 * W + s a + (R0 - y(|s|)) r, a the spin axis, r the wheel plane's downward radius.  At
 * inclination gamma its depth below W along the road normal is
 *     D(s) = s sin|gamma| + (R0 - y(s)) cos(gamma),
 * largest where y'(s) = tan|gamma| (the tangent to the profile parallel to the road): that point
 * is P, the seed's point of largest penetration, and "the tire deformation will not influence
 * the position of P".  Beyond the table's last slope P stays at the tread's edge (a tire leaning
 * past its shoulder touches with the shoulder).  With the wheel centre h above the road plane:
 *     penetration    rho = D(sP) - h                 (normal to the road; Fz = Cz rho + Kz rho')
 *     contact point  P on the road below the crown point, at
 *                    yP = sP cos(gamma) - (R0 - y(sP)) sin|gamma|   (along W y from the foot of W,
 *                    for gamma > 0; mirrored for gamma < 0), i.e. yP + h tan(gamma) from the
 *                    STI's C (the wheel plane's intersection with the road)
 *     loaded radius  |P - W| = sqrt(yP^2 + h^2)  (the seed: "the distance of the wheel center to
 *                    the contact point")
 *     rolling radius the free radius at P is R0 - y(sP): Re = R0 - y(sP) - (the MF 5.2 law's
 *                    reduction at rho), the crown rolling on its smaller circle.
 * A circular crown of radius rc (y = rc - sqrt(rc^2 - s^2)) gives sP = rc sin|gamma|,
 * D = rc + (R0 - rc) cos(gamma), P - C = (rc - rho) tan(gamma) and yP = -(R0 - rc) sin|gamma|:
 * the classic torus.  Without a table: sP = 0, D = R0 cos(gamma), P = C and the penetration is the
 * STI's radial one (the seed's default, "similar to all the other Adams/Tire Handling models"). */
#ifndef ADMRUN_TIRE_PACMC_CONTACT_H
#define ADMRUN_TIRE_PACMC_CONTACT_H

#include "parser/diag.h"
#include "parser/expr_spline.h"
#include "parser/teimorbit.h"

typedef struct pacmc_crown {
    int profile;          /* 1: [SECTION_PROFILE_TABLE] given; 0: one-point (disc) contact */
    double r0;            /* m, UNLOADED_RADIUS */
    expr_spline spline;   /* x (m) -> y (m) */
    double *data;         /* x then y, owned */
    double x_max;         /* the tread's edge, m */
} pacmc_crown;

/* Where the tire touches the road at an inclination. */
typedef struct pacmc_crown_point {
    double s;        /* m, section coordinate of P along the spin axis from the wheel plane,
                        signed like gamma (> 0: towards +y of W for gamma > 0) */
    double drop;     /* m, y(|s|): P's radius is R0 - drop */
    double depth;    /* m, D(s): P's depth below the wheel centre, undeformed */
    double y_foot;   /* m, P's position along W y from the foot of the wheel centre */
    int at_edge;     /* 1: the inclination is beyond the profile's last slope */
} pacmc_crown_point;

/* Reads [SECTION_PROFILE_TABLE] if the file has one (errors at its file:line:col: not two
 * numeric columns, fewer than 4 rows, x not ascending from 0, y not increasing).  r0 is the
 * model's UNLOADED_RADIUS.  0 or -1. */
int pacmc_crown_load(const teim_file *f, double r0, pacmc_crown *c, diag_list *d);
void pacmc_crown_free(pacmc_crown *c);

/* P at inclination gamma (rad, |gamma| < pi/2).  No allocation (residual path). */
void pacmc_crown_at(const pacmc_crown *c, double gamma, pacmc_crown_point *pt);

/* The geometry at penetration rho (m, normal to the road; the radial penetration without a
 * profile): wheel-centre height h over the road, loaded radius |P - W| and P's offset from the
 * STI's contact point C along W y. */
typedef struct pacmc_geometry {
    double height, rl, contact_y;
} pacmc_geometry;

void pacmc_crown_geometry(const pacmc_crown *c, const pacmc_crown_point *pt, double gamma,
                          double rho, pacmc_geometry *g);

#endif
