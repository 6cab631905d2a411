/* The 5.2.1 tire (PROPERTY_FILE_FORMAT = '5.2.1'), the seed's chapter "521-Tire Model".  The
 * seed writes it in SAE axes; everything here is the interface's ISO W (tire_model.h): Fy, Mz
 * and alpha change sign between the two; Fx, kappa, Mx, Fz and the inclination gamma do not (SAE
 * and ISO both take gamma > 0 with the top leaning to the right seen from behind).  The equation
 * method's formulas have the same form in both axis systems.
 *
 * Keys: the seed's example files print no [PARAMETER] header, so their parameters fall in
 * [DIMENSION]; a key is looked up in [PARAMETER] (or [PARAMETERS]) first, then in [DIMENSION].
 * Key names are compared ignoring case (the seed writes `vertical_stiffness`, `Mu_Static`).
 *
 * Vertical (seed "Normal Force"): Fz = max(0, Fstiff + Cz' rho_dot) in contact,
 *   Fstiff = Kz rho^theta in the file's units (vertical_stiffness, vertical_stiffness_exponent,
 *   default 1.1 as the seed says), or the [DEFLECTION_LOAD_CURVE] (cubic spline) when the file
 *   has one;  Cz' = Cz min(1, rho / (0.05 R0)): the seed reduces the damping "for small tire
 *   deflections, below 5% of the unloaded tire radius" without saying how; admrun ramps it
 *   linearly from zero (no damping force at first touch, so Fz does not jump).
 * Longitudinal (seed "Traction/Braking Force"): Fx = -sgn(Vsx) mu(|Vsx|) Fz mu_road with
 *   mu(v) = STEP(v, 0, 0, Mu_Static_Velocity, Mu_Static)
 *         + STEP(v, Mu_Static_Velocity, 0, Mu_Dynamic_Velocity, Mu_Dynamic - Mu_Static)
 *   (Adams' cubic STEP; the two points of the seed's Figure 4, starting from mu = 0 at no slip).
 * Rolling resistance (seed: "My = coefrr Fz"): rolling_resistance_coefficient is read as the
 *   usual dimensionless coefficient (0.01 in the seed; as a length in mm it would be 10 um), and
 *   My = -sgn(Omega) coefrr Fz Rl: the moment of a resisting force coefrr Fz at the loaded radius.
 * Lateral, EQUATION method: Fy = -mu_stat Fz (1 - exp(-K_alpha |alpha|)) sgn(alpha),
 *   Mz = -t Fy, t = a exp(-K_alpha |alpha|) / 3, a = sqrt(R0^2 - Rl^2) (half the contact length),
 *   K_alpha = cornering_stiffness_coefficient (1/angle); camber is disregarded, as the seed says.
 * Lateral, INTERPOLATION method: Fy and Mz from the *_DATA_LIST tables (tire521_tables.c), SAE
 *   data looked up at alpha_sae = -alpha, gamma_sae = gamma.
 * Overturning: Mx = Fy Fz / Ky (the contact patch deflected by Fy / Ky, lateral_stiffness).
 * Combined slip (seed "Combined Slip of 5.2.1", a friction ellipse as the Pacejka '89/'94 one):
 *   beta = acos(|kappa| / sqrt(kappa^2 + sin^2 alpha)),  mu_x,act = |Fx| / Fz,
 *   mu_y,act = |Fy - Fy(alpha = 0)| / Fz,
 *   mu_x = 1 / sqrt((1/mu_x,act)^2 + (tan beta / mu_stat)^2),
 *   mu_y = tan beta / sqrt((1/mu_stat)^2 + (tan beta / mu_y,act)^2),
 *   Fx = mu_x / mu_x,act Fx,  Fy = mu_y / mu_y,act (Fy - Fy(alpha=0)) + Fy(alpha=0)
 *   (the seed prints "(Fy + Fy,a=0)" with a garbled layout; the camber shift is kept and only the
 *   slip part is reduced, which is continuous at alpha = 0 and kappa = 0), evaluated in the
 *   division-free form mu_x/mu_x,act = mu_stat |kappa| / sqrt((mu_stat kappa)^2 +
 *   (mu_x,act sin alpha)^2) and its mirror for y;
 *   Mz = Mz,pure + Fx Fy / Ky and Mx = Fy Fz / Ky with the combined forces.  The seed's Mz term has
 *   the sign printed (the same form in SAE and ISO); a force Fx at a patch shifted by Fy/Ky would
 *   give the opposite sign, but the seed's formula is what Adams documents, so it is kept.
 * USE_MODE (seed Table 1 and the [MODEL] comment's "transient X X X X" under 11-14):
 *   0 (or absent): start-up smoothing over 0.001 s, no combined slip (the seed: "compatible with
 *   the previous Adams/Solver implementation"; whether that had combined slip is not said);
 *   1 neither; 2 combined; 3 smoothing; 4 both; 11-14 the same with relaxation.  Smoothing
 *   multiplies Fx, Fy, Mx, Mz by STEP(time, 0, 0, 0.1, 1).
 * Relaxation (USE_MODE 11-14; seed "Lagged longitudinal and lateral slip quantities"): string
 *   deflections u1, v1 (m), du1/dt = -Vsx - |Vx| u1 / sigma_kappa, dv1/dt = Vsy - |Vx| v1 /
 *   sigma_alpha, kappa' = u1 / sigma_kappa, tan alpha' = v1 / sigma_alpha, and the slip velocity
 *   of the friction curve Vsx' = -kappa' max(|Vx|, 1 mm/s).  The seed names no keys for the
 *   relaxation lengths; admrun reads RELAX_LENGTH_X and RELAX_LENGTH_Y (the Fiala file's names),
 *   required in these modes.
 * Contact: VERTICAL_FORCE_METHOD = POINT_FOLLOWER or EQUIVALENT_PLANE (EQUIVALENT_PLANE_ANGLE in
 *   degrees, whatever [UNITS] ANGLE says, as the seed defines it; EQUIVALENT_PLANE_INCREMENTS),
 *   handed to the STI through contact_spec.
 * Dataset SPLINE vertical stiffness (seed: "If the first value in the user array is equal to
 *   '5215', the spline vertical stiffness is used"): the STI finds the tire's user ARRAY and its
 *   SPLINE at set-up (tire/sti_user_array.c) and hands the points to set_load_curve, which
 *   replaces the property file's Kz rho^theta or [DEFLECTION_LOAD_CURVE] by that curve (the same
 *   not-a-knot cubic spline as the file's curve); the residual path is unchanged. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tire/tire521_internal.h"
#include "tire/tire_load_curve.h"
#include "tire/tire_model.h"
#include "tire/tire_params.h"
#include "tire/tire_relaxation.h"

#define V_FLOOR 1e-3            /* m/s, as TIRE_KIN_VLOW */
#define DAMPING_RAMP_FRACTION 0.05
#define DEG_TO_RAD 0.017453292519943295769

typedef enum { LATERAL_EQUATION, LATERAL_INTERPOLATION } lateral_method;

typedef struct t521_model {
    double r0, width;
    double kz, exponent, len_unit, force_unit; /* Fstiff = force_unit kz (rho / len_unit)^exponent */
    double cz;                  /* N s/m */
    double ky;                  /* N/m */
    double k_alpha;             /* 1/rad */
    double mu_s, mu_d, v_s, v_d;
    double crr;
    double sigma_x, sigma_y;    /* m */
    int use_mode;
    lateral_method lateral;
    tire_contact_spec contact;
    tire_load_curve curve;
    t521_tables tables;
} t521_model;

enum { CH_MU, CH_KAPPA, CH_ALPHA, CH_RHO, CH_RL, CH_RE, CH_HALF_LENGTH, CH_TRAIL, CH_FY_ALPHA0,
       CH_COUNT };
static const char *const t521_channels[] = {"mu", "kappa_used", "alpha_used", "rho", "rl", "re",
                                            "half_contact_length", "trail", "fy_alpha0", NULL};
static const char *const t521_formats[] = {"5.2.1", NULL};

/* [PARAMETER] or [PARAMETERS] when it holds the key, else [DIMENSION] (the seed's files). */
static const teim_block *param_block(const teim_file *f, const char *key)
{
    static const char *const names[] = {"PARAMETER", "PARAMETERS", "DIMENSION"};
    for (int i = 0; i < 3; i++) {
        const teim_block *b = teim_find_block(f, names[i]);
        if (teim_find_key(b, key)) return b;
    }
    return NULL;
}

static void required(const teim_file *f, const char *key, const char *dims, tire_param_sign sign,
                     double *out, diag_list *d)
{
    const teim_block *b = param_block(f, key);
    if (!b) {
        const teim_block *dim = teim_find_block(f, "DIMENSION");
        src_loc where = dim ? dim->loc : (src_loc){f->nblocks > 0 ? f->blocks[0].loc.file : f->name, 0, 0};
        diag_error(d, where, "the 5.2.1 tire needs the key %s (in [PARAMETER] or, as the seed's "
                   "files write it, [DIMENSION])", key);
        return;
    }
    tire_get_param(f, b, b->name, key, dims, sign, out, d);
}

static void optional(const teim_file *f, const char *key, const char *dims, tire_param_sign sign,
                     double def, double *out, diag_list *d)
{
    *out = def;
    const teim_block *b = param_block(f, key);
    if (b) tire_get_param(f, b, b->name, key, dims, sign, out, d);
}

/* A word key (VERTICAL_FORCE_METHOD = EQUIVALENT_PLANE): the index of its value in words, the
 * default when missing, -1 with an error naming the value otherwise. */
static int word_key(const teim_file *f, const char *key, const char *const *words, int def, diag_list *d)
{
    const teim_block *b = param_block(f, key);
    if (!b) return def;
    const teim_key *k = teim_find_key(b, key);
    for (int i = 0; words[i]; i++)
        if (teim_name_eq(k->value.text, words[i])) return i;
    diag_error(d, k->value.loc, "[%s] %s = %.40s: expected %s or %s", b->name, k->name, k->value.text,
               words[0], words[1]);
    return -1;
}

static void t521_free(void *mv)
{
    t521_model *m = mv;
    if (!m) return;
    tire_load_curve_free(&m->curve);
    t521_tables_free(&m->tables);
    free(m);
}

static void read_use_mode(const teim_file *f, t521_model *m, diag_list *d)
{
    m->use_mode = 0;
    const teim_key *ku = teim_find_key(teim_find_block(f, "MODEL"), "USE_MODE");
    if (!ku) return;
    double v = ku->value.number;
    int ok = ku->value.is_number && v == floor(v) && ((v >= 0 && v <= 4) || (v >= 11 && v <= 14));
    if (!ok) {
        diag_error(d, ku->value.loc, "[MODEL] USE_MODE = %s: the 5.2.1 tire knows 0 to 4 (smoothing "
                   "and combined slip) and 11 to 14 (the same with relaxation)", ku->value.text);
        return;
    }
    m->use_mode = (int)v;
}

static void read_contact(const teim_file *f, t521_model *m, diag_list *d)
{
    static const char *const methods[] = {"POINT_FOLLOWER", "EQUIVALENT_PLANE", NULL};
    int method = word_key(f, "VERTICAL_FORCE_METHOD", methods, 0, d);
    m->contact.method = method == 1 ? TIRE_CONTACT_EQUIVALENT_PLANE : TIRE_CONTACT_POINT_FOLLOWER;
    if (method != 1) return;
    double angle_deg = 0, increments = 0;
    required(f, "EQUIVALENT_PLANE_ANGLE", "1", TIRE_PARAM_POSITIVE, &angle_deg, d);
    required(f, "EQUIVALENT_PLANE_INCREMENTS", "1", TIRE_PARAM_POSITIVE, &increments, d);
    const teim_block *b = param_block(f, "EQUIVALENT_PLANE_ANGLE");
    if (b && angle_deg > 180) {
        const teim_key *k = teim_find_key(b, "EQUIVALENT_PLANE_ANGLE");
        diag_error(d, k->value.loc, "EQUIVALENT_PLANE_ANGLE = %s: the subtended angle is in degrees, "
                   "between 0 and 180", k->value.text);
    }
    b = param_block(f, "EQUIVALENT_PLANE_INCREMENTS");
    if (b && (increments != floor(increments) || increments > 100000)) {
        const teim_key *k = teim_find_key(b, "EQUIVALENT_PLANE_INCREMENTS");
        diag_error(d, k->value.loc, "EQUIVALENT_PLANE_INCREMENTS = %s: a whole number from 1 to "
                   "100000", k->value.text);
    }
    m->contact.plane_angle = angle_deg * DEG_TO_RAD;
    m->contact.plane_increments = (int)increments;
}

static void *t521_load(const teim_file *f, diag_list *d)
{
    t521_model *m = calloc(1, sizeof *m);
    if (!m) return NULL;
    int e0 = d->errors;
    const teim_block *dim = teim_find_block(f, "DIMENSION");
    src_loc file_only = {f->nblocks > 0 ? f->blocks[0].loc.file : f->name, 0, 0};
    if (!dim) diag_error(d, file_only, "no [DIMENSION] block (UNLOADED_RADIUS, WIDTH)");
    tire_get_param(f, dim, "DIMENSION", "UNLOADED_RADIUS", "length", TIRE_PARAM_POSITIVE, &m->r0, d);
    tire_get_param(f, dim, "DIMENSION", "WIDTH", "length", TIRE_PARAM_POSITIVE, &m->width, d);
    /* the stiffness is in force / length^theta of the file's units: kept as written */
    required(f, "VERTICAL_STIFFNESS", "1", TIRE_PARAM_POSITIVE, &m->kz, d);
    optional(f, "VERTICAL_STIFFNESS_EXPONENT", "1", TIRE_PARAM_POSITIVE, 1.1, &m->exponent, d);
    m->len_unit = teim_unit_factor(&f->units, "length");
    m->force_unit = teim_unit_factor(&f->units, "force");
    required(f, "VERTICAL_DAMPING", "force*time/length", TIRE_PARAM_NONNEG, &m->cz, d);
    required(f, "LATERAL_STIFFNESS", "force/length", TIRE_PARAM_POSITIVE, &m->ky, d);
    required(f, "CORNERING_STIFFNESS_COEFFICIENT", "1/angle", TIRE_PARAM_NONNEG, &m->k_alpha, d);
    required(f, "MU_STATIC", "1", TIRE_PARAM_NONNEG, &m->mu_s, d);
    required(f, "MU_DYNAMIC", "1", TIRE_PARAM_NONNEG, &m->mu_d, d);
    required(f, "MU_STATIC_VELOCITY", "length/time", TIRE_PARAM_POSITIVE, &m->v_s, d);
    required(f, "MU_DYNAMIC_VELOCITY", "length/time", TIRE_PARAM_POSITIVE, &m->v_d, d);
    optional(f, "ROLLING_RESISTANCE_COEFFICIENT", "1", TIRE_PARAM_NONNEG, 0.0, &m->crr, d);
    if (d->errors == e0 && !(m->v_d > m->v_s)) {
        const teim_block *b = param_block(f, "MU_DYNAMIC_VELOCITY");
        diag_error(d, teim_find_key(b, "MU_DYNAMIC_VELOCITY")->value.loc, "Mu_Dynamic_Velocity must be "
                   "above Mu_Static_Velocity (the friction curve's two points, in order of slip velocity)");
    }
    read_use_mode(f, m, d);
    if (m->use_mode >= 11) {
        required(f, "RELAX_LENGTH_X", "length", TIRE_PARAM_POSITIVE, &m->sigma_x, d);
        required(f, "RELAX_LENGTH_Y", "length", TIRE_PARAM_POSITIVE, &m->sigma_y, d);
    }
    read_contact(f, m, d);
    static const char *const laterals[] = {"EQUATION", "INTERPOLATION", NULL};
    int lat = word_key(f, "LATERAL_FORCE_METHOD", laterals, 0, d);
    m->lateral = lat == 1 ? LATERAL_INTERPOLATION : LATERAL_EQUATION;
    if (lat == 1 && d->errors == e0) {
        const teim_block *b = param_block(f, "LATERAL_FORCE_METHOD");
        t521_tables_read(f, b, &m->tables, d);
    }
    const teim_block *curve = teim_find_block(f, "DEFLECTION_LOAD_CURVE");
    if (curve && d->errors == e0) tire_load_curve_read(f, curve, 1, 1, &m->curve, d);
    if (d->errors > e0) {
        t521_free(m);
        return NULL;
    }
    return m;
}

static int t521_nstates(const void *mv)
{
    const t521_model *m = mv;
    return m->use_mode >= 11 ? 2 : 0;
}

static double spring_force(const t521_model *m, double rho)
{
    if (m->curve.present) return tire_load_curve_at(&m->curve, rho);
    return rho > 0 ? m->force_unit * m->kz * pow(rho / m->len_unit, m->exponent) : 0.0;
}

static double t521_penetration_at_load(const void *mv, double fz)
{
    const t521_model *m = mv;
    if (!(fz > 0)) return 0.0;
    if (m->curve.present) return tire_load_curve_invert(&m->curve, 1.0, fz, fz / (m->kz * m->force_unit / m->len_unit));
    return m->len_unit * pow(fz / (m->force_unit * m->kz), 1.0 / m->exponent);
}

static double t521_rolling_radius(const void *mv, double rho, double fz)
{
    (void)fz;
    const t521_model *m = mv;
    return m->r0 - rho;
}

/* The dataset SPLINE's deflection -> load curve in place of the file's stiffness (see the
 * header comment). */
static int t521_set_load_curve(void *mv, const double *x, const double *y, int n, int linear_extrapolate)
{
    t521_model *m = mv;
    tire_load_curve fresh;
    if (!tire_load_curve_from_points(x, y, n, linear_extrapolate, &fresh)) {
        tire_load_curve_free(&fresh);
        return -1;
    }
    tire_load_curve_free(&m->curve);
    m->curve = fresh;
    return 0;
}

static void t521_contact_spec(const void *mv, tire_contact_spec *spec)
{
    const t521_model *m = mv;
    *spec = m->contact;
}

static double sgn(double v) { return (v > 0) - (v < 0); }

/* Adams' STEP(x, x0, h0, x1, h1). */
static double step(double x, double x0, double h0, double x1, double h1)
{
    if (x <= x0) return h0;
    if (x >= x1) return h1;
    double u = (x - x0) / (x1 - x0);
    return h0 + (h1 - h0) * u * u * (3.0 - 2.0 * u);
}

static double friction(const t521_model *m, double vs)
{
    double v = fabs(vs);
    return step(v, 0.0, 0.0, m->v_s, m->mu_s) + step(v, m->v_s, 0.0, m->v_d, m->mu_d - m->mu_s);
}

/* Pure-slip Fy and Mz (ISO) at slip angle alpha, and Fy at alpha = 0. */
static void lateral(const t521_model *m, double fz, double alpha, double gamma, double mu_road,
                    double half_length, double *fy, double *mz, double *fy0, double *trail)
{
    if (m->lateral == LATERAL_INTERPOLATION) {
        double fys, mzs, fy0s, mz0s;
        t521_tables_eval(&m->tables, -alpha, gamma, fz, &fys, &mzs);
        t521_tables_eval(&m->tables, 0.0, gamma, fz, &fy0s, &mz0s);
        *fy = -fys * mu_road;
        *mz = -mzs * mu_road;
        *fy0 = -fy0s * mu_road;
        *trail = fabs(*fy) > 0 ? -*mz / *fy : 0.0;
        return;
    }
    double decay = exp(-m->k_alpha * fabs(alpha));
    *fy = -m->mu_s * mu_road * fz * (1.0 - decay) * sgn(alpha);
    *trail = half_length * decay / 3.0;
    *mz = -*trail * *fy;
    *fy0 = 0.0;
}

/* The friction ellipse of the seed's combined slip, on Fx and the slip part of Fy. */
static void combine(double mu_s, double fz, double kappa, double alpha, double *fx, double *fy,
                    double fy0)
{
    double k = fabs(fmin(1.0, fmax(-1.0, kappa))), sa = fabs(sin(alpha));
    double mux_act = fabs(*fx) / fz, muy_act = fabs(*fy - fy0) / fz;
    double dx = hypot(mu_s * k, mux_act * sa), dy = hypot(mu_s * sa, muy_act * k);
    double rx = dx > 0 ? mu_s * k / dx : 1.0;
    double ry = dy > 0 ? mu_s * sa / dy : 1.0;
    *fx *= rx;
    *fy = ry * (*fy - fy0) + fy0;
}

/* Forces at the slip velocity vsx, slip kappa and slip angle alpha (ISO). */
static void evaluate(const t521_model *m, const tire_input *in, double vsx, double kappa,
                     double alpha, tire_output *out)
{
    memset(out, 0, sizeof *out);
    double rho, fz;
    if (in->vertical == TIRE_FZ_GIVEN) {
        fz = fmax(0.0, in->fz);
        rho = t521_penetration_at_load(m, fz);
    } else {
        rho = in->rho;
        double cz = m->cz * fmin(1.0, fmax(rho, 0.0) / (DAMPING_RAMP_FRACTION * m->r0));
        fz = rho > 0 ? fmax(0.0, spring_force(m, rho) + cz * in->rho_dot) : 0.0;
    }
    double rl = m->r0 - rho;
    double half = rho > 0 ? sqrt(fmax(0.0, m->r0 * m->r0 - rl * rl)) : 0.0;
    out->rl = out->re = rl;
    out->channel[CH_RHO] = rho;
    out->channel[CH_RL] = rl;
    out->channel[CH_RE] = rl;
    out->channel[CH_HALF_LENGTH] = half;
    out->channel[CH_KAPPA] = kappa;
    out->channel[CH_ALPHA] = alpha;
    if (!(fz > 0)) return;
    out->fz = fz;
    double a = fmin(fmax(alpha, -0.5 * 3.14159265358979323846), 0.5 * 3.14159265358979323846);
    double mu = friction(m, vsx) * in->mu_road;
    double fx = -sgn(vsx) * mu * fz;
    double fy, mz, fy0, trail;
    lateral(m, fz, a, in->gamma, in->mu_road, half, &fy, &mz, &fy0, &trail);
    int mode = in->use_mode == TIRE_USE_MODE_FILE ? m->use_mode : in->use_mode;
    int base = mode >= 11 ? mode - 10 : mode;
    if (base == 2 || base == 4) {
        combine(m->mu_s * in->mu_road, fz, kappa, a, &fx, &fy, fy0);
        mz += fx * fy / m->ky;
    }
    out->fx = fx;
    out->fy = fy;
    out->mz = mz;
    out->mx = fy * fz / m->ky;
    out->my = -sgn(in->omega) * m->crr * fz * rl;
    out->channel[CH_MU] = mu;
    out->channel[CH_TRAIL] = trail;
    out->channel[CH_FY_ALPHA0] = fy0;
    double t_smooth = base == 0 ? 0.001 : (base >= 3 ? 0.1 : 0.0);
    if (t_smooth > 0) {
        double s = step(in->time, 0.0, 0.0, t_smooth, 1.0);
        out->fx *= s;
        out->fy *= s;
        out->mx *= s;
        out->mz *= s;
    }
}

static int t521_steady(const void *mv, const tire_input *in, tire_output *out)
{
    /* the interface's kappa and alpha (tire_model.h), Vsx for the friction curve */
    evaluate(mv, in, in->vsx, in->kappa, in->alpha, out);
    return tire_output_finite_or_clear(out);
}

static int t521_transient(const void *mv, const tire_input *in, const double *state,
                          tire_output *out, double *state_dot)
{
    const t521_model *m = mv;
    int mode = in->use_mode == TIRE_USE_MODE_FILE ? m->use_mode : in->use_mode;
    if (mode < 11 || !(m->sigma_x > 0) || !(m->sigma_y > 0)) {
        state_dot[0] = -state[0];
        state_dot[1] = -state[1];
        return t521_steady(mv, in, out);
    }
    double vx = fabs(in->vcx);
    double kappa = tire_lag_kappa(m->sigma_x, vx, in->vsx, state[0], in->kappa, &state_dot[0]);
    double alpha = tire_lag_alpha(m->sigma_y, vx, in->vsy, state[1], in->alpha, &state_dot[1]);
    evaluate(m, in, -kappa * fmax(vx, V_FLOOR), kappa, alpha, out);
    return tire_output_finite_or_clear(out);
}

const tire_model_ops tire_model_521 = {
    .name = "5.2.1",
    .formats = t521_formats,
    .load = t521_load,
    .free = t521_free,
    .nstates = t521_nstates,
    .eval_steady = t521_steady,
    .eval_transient = t521_transient,
    .rolling_radius = t521_rolling_radius,
    .penetration_at_load = t521_penetration_at_load,
    .channel_names = t521_channels,
    .contact_spec = t521_contact_spec,
    .set_load_curve = t521_set_load_curve,
};
