/* The road as the ring tire's belt sees it: the wheel frame of ring_model.h placed in the road
 * reference axes, and the road plane in that frame.
 *
 * The wheel frame (ring_model.h: origin at the rim centre, x forward, y along the spin axis, z
 * up in the wheel plane; it does not spin with the rim) in the road reference (RM) axes:
 * ey = the spin axis, ex = the heading of ISO W at the contact (ey x road normal, normalised),
 * ez = ex x ey.  With camber the road normal has a y component in this frame.
 *
 * ring_road_plane_at_contact is the ONE place the belt's road is made: today the tangent
 * plane of the road (road.h road_query) at the point-follower contact point C that the STI
 * found; the block-level road query (every block against the road under it, no enveloping
 * pre-processing) replaces this function's body, its callers stay. */
#ifndef ADMRUN_RING_ROAD_H
#define ADMRUN_RING_ROAD_H

#include "road/road.h"
#include "tire/ring/ring_model.h"
#include "tire/tire_kinematics.h"

typedef struct ring_wheel_frame {
    double origin[3];    /* m, the rim centre in the road reference axes */
    double axis[3][3];   /* rows: ex, ey, ez in the road reference axes */
} ring_wheel_frame;

/* The wheel frame of wheel state w; c (may be NULL) gives the heading, else the road reference
 * z is taken as the normal.  0, or -1 when the spin axis is zero or along the normal. */
int ring_wheel_frame_make(const tire_wheel_state *w, const tire_contact *c, ring_wheel_frame *f);

/* The road plane under the tire in the wheel frame f: 0 with *out, or -1 when there is no
 * contact point (c NULL, or the road cannot be evaluated there). */
int ring_road_plane_at_contact(const road *r, const tire_contact *c, const ring_wheel_frame *f,
                               ring_road_plane *out);

/* A vector given in road reference axes, in the wheel frame's axes (and back). */
void ring_frame_to_wheel(const ring_wheel_frame *f, const double v[3], double out[3]);
void ring_frame_to_road(const ring_wheel_frame *f, const double v[3], double out[3]);

#endif
