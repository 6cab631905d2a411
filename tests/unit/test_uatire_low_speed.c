/* The UA-Tire's low-speed damping terms (tire/uatire.c, ua_transient): with the relaxation
 * states at zero the lagged slips are the damping terms alone,
 *   tan(alpha') = ky Vsy,  kappa' = -kx Vsx,  kx = 100 ky,  ky = LOW_SPEED_DAMPING w(|Vx|),
 * and the weight w is Adams' cubic STEP(|Vx|, 0, 1, LOW_SPEED_THRESHOLD, 0), written here:
 * the model's "salpha" and "ss" channels equal ky |Vsy| and kx |Vsx| at speeds across the
 * threshold (1e-12), and the weight has no kink at the threshold (its one-sided slopes there are
 * below 1e-3 of a linear fade's), which is what keeps the integrator's steps when a wheel
 * crosses it. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "parser/teimorbit.h"
#include "tests/check.h"
#include "tire/tire_model.h"

#define V_LOW 1.0      /* m/s */
#define K_LOW 0.05     /* s/m */
#define VSY 0.1        /* m/s */
#define VSX (-0.001)   /* m/s, traction */

static const char tir[] =
    "[UNITS]\n LENGTH = 'meter'\n FORCE = 'newton'\n ANGLE = 'rad'\n MASS = 'kg'\n TIME = 'sec'\n"
    "[MODEL]\n PROPERTY_FILE_FORMAT = 'UATIRE'\n USE_MODE = 1\n"
    "[DIMENSION]\n UNLOADED_RADIUS = 0.295\n WIDTH = 0.195\n"
    "[PARAMETER]\n VERTICAL_STIFFNESS = 190000\n VERTICAL_DAMPING = 2000\n ROLLING_RESISTANCE = 0\n"
    " CSLIP = 80000\n CALPHA = 60000\n CGAMMA = 3000\n UMIN = 0.8\n UMAX = 1.1\n"
    " REL_LEN_LON = 0.6\n REL_LEN_LAT = 0.5\n"
    " LOW_SPEED_THRESHOLD = 1.0\n LOW_SPEED_DAMPING = 0.05\n";

static double step_weight(double v)
{
    double u = fabs(v) / V_LOW;
    return u >= 1.0 ? 0.0 : 1.0 - u * u * (3.0 - 2.0 * u);
}

static int channel_index(const tire_instance *t, const char *name)
{
    for (int k = 0; t->ops->channel_names[k]; k++)
        if (strcmp(t->ops->channel_names[k], name) == 0) return k;
    return -1;
}

/* The lagged slips' magnitudes at wheel speed vx with zero relaxation states. */
static void lagged(const tire_instance *t, double vx, double *salpha, double *ss)
{
    tire_input in;
    memset(&in, 0, sizeof in);
    in.vertical = TIRE_FZ_GIVEN;
    in.fz = 4000.0;
    in.rho = t->ops->penetration_at_load(t->model, in.fz);
    in.vcx = vx;
    in.vsx = VSX;
    in.vsy = VSY;
    in.omega = (vx - VSX) / t->ops->rolling_radius(t->model, in.rho, in.fz);
    in.mu_road = 1.0;
    in.time = INFINITY;
    in.use_mode = TIRE_USE_MODE_FILE;
    double state[2] = {0.0, 0.0}, state_dot[2];
    tire_output out;
    CHECK(t->ops->eval_transient(t->model, &in, state, &out, state_dot) == 0);
    *salpha = out.channel[channel_index(t, "salpha")];
    *ss = out.channel[channel_index(t, "ss")];
}

int main(void)
{
    diag_list d;
    diag_init(&d, NULL);
    teim_file *f = teim_read_buffer("low_speed.tir", tir, strlen(tir), &d);
    tire_instance t = {0};
    CHECK(f && tire_instance_load(f, &d, &t) == 0);
    teim_free(f);
    if (!t.model) return check_finish("test_uatire_low_speed");
    CHECK(channel_index(&t, "salpha") >= 0 && channel_index(&t, "ss") >= 0);

    const double speeds[] = {0.0, 0.1, 0.25, 0.5, 0.8, 0.999, 1.0, 1.5, -0.25};
    for (size_t k = 0; k < sizeof speeds / sizeof speeds[0]; k++) {
        double sa, ss, w = step_weight(speeds[k]);
        lagged(&t, speeds[k], &sa, &ss);
        CHECK_NEAR(sa, K_LOW * w * VSY, 1e-12, 0);
        CHECK_NEAR(ss, 100.0 * K_LOW * w * fabs(VSX), 1e-12, 0);
    }
    /* no kink at the threshold: one-sided slopes of tan(alpha') against a linear fade's
       K_LOW VSY / V_LOW */
    double h = 1e-4, sa0, sam, sap, dummy;
    lagged(&t, V_LOW, &sa0, &dummy);
    lagged(&t, V_LOW - h, &sam, &dummy);
    lagged(&t, V_LOW + h, &sap, &dummy);
    double linear_slope = K_LOW * VSY / V_LOW;
    CHECK(fabs((sa0 - sam) / h) < 1e-3 * linear_slope);
    CHECK(fabs((sap - sa0) / h) < 1e-3 * linear_slope);
    tire_instance_free(&t);
    diag_free(&d);
    return check_finish("test_uatire_low_speed");
}
