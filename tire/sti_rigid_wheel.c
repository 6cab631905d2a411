/* The RIGID_WHEEL "tire" of a SUSPENSION analysis (seed, "Defining Tires in Adams/Solver":
 * the tire property STRING may hold 'RIGID_WHEEL' instead of a file name "for use in a
 * suspension analysis", and the ARRAY's 9th value is then the "RIGID_WHEEL Radius").
 *
 * Adams does not publish what the rigid wheel computes.  The physically consistent choice made
 * here: a rigid disc of that radius in the point-follower contact of the STI, carrying only the
 * normal load of the road (a suspension test rig positions and loads the wheel; it does not
 * drive, brake or steer it against tire slip):
 *   Fz = max(0, K rho + C rho_dot)   for rho > 0 (penetration of the disc into the road), else 0
 *   Fx = Fy = Mx = My = Mz = 0       (no slip forces, no rolling resistance)
 *   Re = Rl = R - rho                (a rigid wheel rolls on its loaded radius)
 * "Rigid" is a stiff penalty contact: K = 1e7 N/m (0.4 mm under 4000 N) and C = 2e4 N s/m (a
 * well-damped contact for wheel masses of 10 to 50 kg, critical damping 2 sqrt(K m) = 2e4 to
 * 4.5e4 N s/m).  No transient states: the tire's DIFFs decay (tire/sti.h). */
#include <math.h>
#include <stdlib.h>

#include "tire/sti.h"

typedef struct rigid_wheel {
    double radius;   /* m */
} rigid_wheel;

static void rigid_free(void *m) { free(m); }

static int rigid_nstates(const void *m)
{
    (void)m;
    return 0;
}

static int rigid_steady(const void *model, const tire_input *in, tire_output *out)
{
    const rigid_wheel *w = model;
    double fz;
    if (in->vertical == TIRE_FZ_GIVEN) fz = in->fz;
    else fz = in->rho > 0 ? fmax(0.0, STI_RIGID_WHEEL_STIFFNESS * in->rho + STI_RIGID_WHEEL_DAMPING * in->rho_dot)
                          : 0.0;
    double rho = in->vertical == TIRE_FZ_GIVEN ? fz / STI_RIGID_WHEEL_STIFFNESS : fmax(in->rho, 0.0);
    *out = (tire_output){ .fz = fz, .re = w->radius - rho, .rl = w->radius - rho };
    return 0;
}

static double rigid_rolling_radius(const void *model, double rho, double fz)
{
    (void)fz;
    const rigid_wheel *w = model;
    return w->radius - fmax(rho, 0.0);
}

static double rigid_penetration_at_load(const void *model, double fz)
{
    (void)model;
    return fmax(fz, 0.0) / STI_RIGID_WHEEL_STIFFNESS;
}

static const char *const rigid_formats[] = { "RIGID_WHEEL", NULL };
static const char *const rigid_channels[] = { NULL };

const tire_model_ops sti_rigid_wheel_ops = {
    "RIGID_WHEEL", rigid_formats, NULL, rigid_free, rigid_nstates, rigid_steady, NULL,
    rigid_rolling_radius, rigid_penetration_at_load, rigid_channels, NULL, NULL, NULL, NULL, NULL,
};

int sti_rigid_wheel_load(double radius, tire_instance *inst)
{
    if (!(radius > 0) || !isfinite(radius)) return -1;
    rigid_wheel *w = malloc(sizeof *w);
    if (!w) return -1;
    w->radius = radius;
    inst->ops = &sti_rigid_wheel_ops;
    inst->model = w;
    return 0;
}
