/* Fitting the ring model to an FTire file's global data (see ring_preprocess.h). */
#include "tire/ring/ring_preprocess.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tire/ring/ring_static.h"

#define PI 3.14159265358979323846
#define SPEED_200KMH (200.0 / 3.6)

double ring_shore_a_modulus(double s)
{
    return 0.0981 * (56.0 + 7.62336 * s) / (0.137505 * (254.0 - 2.54 * s)) * 1e6;
}

/* Scratch of the fit: the reference state, shapes, forces, warm starts of the static solves. */
typedef struct fit {
    const ring_file_data *p;
    ring_model *m;
    diag_list *d;
    int dofs;
    double *x0, *xt, *fp, *fm, *shape_a, *shape_b, *kb;
    double *warm[2];
    double omega1, omega2, omega4;
} fit;

static void fit_free(fit *s)
{
    free(s->x0);
    free(s->xt);
    free(s->fp);
    free(s->fm);
    free(s->shape_a);
    free(s->shape_b);
    free(s->kb);
    free(s->warm[0]);
    free(s->warm[1]);
}

static int fit_alloc(fit *s)
{
    size_t n = (size_t)s->dofs;
    double **bufs[] = {&s->x0, &s->xt, &s->fp, &s->fm, &s->shape_a, &s->shape_b, &s->kb,
                       &s->warm[0], &s->warm[1]};
    for (size_t i = 0; i < sizeof bufs / sizeof bufs[0]; i++) {
        *bufs[i] = calloc(n, sizeof(double));
        if (!*bufs[i]) return -1;
    }
    return 0;
}

/* The stiffness along a shape: kb = -dF/dx . b at the unloaded, free state (central
 * differences; the free belt's forces are smooth). */
static void stiffness_along(fit *s, const double *b)
{
    const double eps = 1e-7;
    ring_rim rim = {0.0, 0.0};
    for (int k = 0; k < s->dofs; k++) s->xt[k] = s->x0[k] + eps * b[k];
    ring_belt_forces(s->m, &rim, NULL, s->xt, NULL, s->fp, NULL);
    for (int k = 0; k < s->dofs; k++) s->xt[k] = s->x0[k] - eps * b[k];
    ring_belt_forces(s->m, &rim, NULL, s->xt, NULL, s->fm, NULL);
    for (int k = 0; k < s->dofs; k++) s->kb[k] = -(s->fp[k] - s->fm[k]) / (2.0 * eps);
}

static double dot(const double *a, const double *b, int n)
{
    double sum = 0.0;
    for (int k = 0; k < n; k++) sum += a[k] * b[k];
    return sum;
}

/* Shapes of the unloaded ring: radial breathing e_r, translation along x, and the extensional
 * partner of the translation in the first harmonic (u_r = sin, u_t = -cos). */
static void shape_breathing(const ring_model *m, double *b)
{
    for (int i = 0; i < m->n; i++) {
        b[3 * i] = m->sin0[i];
        b[3 * i + 1] = 0.0;
        b[3 * i + 2] = m->cos0[i];
    }
}

static void shape_translation(const ring_model *m, double *b)
{
    for (int i = 0; i < m->n; i++) {
        b[3 * i] = 1.0;
        b[3 * i + 1] = b[3 * i + 2] = 0.0;
    }
}

static void shape_first_harmonic_extension(const ring_model *m, double *b)
{
    for (int i = 0; i < m->n; i++) {
        double c = m->cos0[i], sn = m->sin0[i];
        b[3 * i] = -(c * c - sn * sn);
        b[3 * i + 1] = 0.0;
        b[3 * i + 2] = 2.0 * sn * c;
    }
}

/* The chord stiffness that lets the belt grow by belt_extension_at_200_kmh under the
 * centrifugal load m v^2 / r at 200 km/h: the breathing stiffness per node must be
 * m v^2 / (eps r^2); the chords add 4 sin^2(pi/n) k_ext to what the rest gives. */
static void update_extension(fit *s)
{
    ring_model *m = s->m;
    m->k_ext = 0.0;
    shape_breathing(m, s->shape_a);
    stiffness_along(s, s->shape_a);
    double k_rest = dot(s->shape_a, s->kb, s->dofs) / m->n;
    double k_target = m->m_node * SPEED_200KMH * SPEED_200KMH
                      / (s->p->belt_extension_200kmh * m->r_belt * m->r_belt);
    double sn = sin(PI / m->n);
    /* a floor keeps the belt nearly inextensible when the foundation alone is stiffer than
     * the target (the growth is then smaller than the file's; the preprocessing warns) */
    double floor_ext = 10.0 * m->k_rad / (4.0 * sn * sn);
    m->k_ext = fmax((k_target - k_rest) / (4.0 * sn * sn), floor_ext);
}

static void set_tension(ring_model *m, double t0)
{
    m->t0 = t0;
    m->pressure_line = t0 / (m->r_belt * cos(PI / m->n));
}

static void set_mass(fit *s, double m_node)
{
    ring_model *m = s->m;
    m->m_node = m_node;
    m->k_tan = m_node * s->omega1 * s->omega1;
    m->k_lat = m_node * s->omega4 * s->omega4;
    update_extension(s);
}

/* omega^2 of the in-plane translation mode: the lower root of the first harmonic's 2 x 2
 * problem (translation and its extensional partner, both of modal mass n m). */
static double translation_omega_sq(fit *s)
{
    ring_model *m = s->m;
    shape_translation(m, s->shape_a);
    shape_first_harmonic_extension(m, s->shape_b);
    stiffness_along(s, s->shape_a);
    double ktt = dot(s->shape_a, s->kb, s->dofs), kte = dot(s->shape_b, s->kb, s->dofs);
    stiffness_along(s, s->shape_b);
    double kee = dot(s->shape_b, s->kb, s->dofs);
    kte = 0.5 * (kte + dot(s->shape_a, s->kb, s->dofs));
    double mean = 0.5 * (ktt + kee), half = 0.5 * (kee - ktt);
    double low = mean - sqrt(half * half + kte * kte);
    return low / (m->n * m->m_node);
}

/* The static loads at the file's two deflections (warm-started solves). */
static int static_loads(fit *s, double load[2], int keep_warm)
{
    for (int k = 0; k < 2; k++) {
        ring_road_plane road = ring_flat_road_at_deflection(s->m, s->p->defl[k]);
        double *x = keep_warm ? s->warm[k] : s->xt;
        if (!keep_warm) memcpy(x, s->warm[k], (size_t)s->dofs * sizeof *x);
        ring_loads loads;
        if (ring_static_inplane(s->m, &road, x, &loads) < 0) return -1;
        load[k] = loads.road_force[2];
    }
    return 0;
}

/* Fits k_rad and t0 to the two static loads: Newton on the relative errors in the unknowns
 * (ln k_rad, t0 / t_scale), the 2 x 2 Jacobian by finite differences. */
static int fit_static(fit *s)
{
    ring_model *m = s->m;
    const ring_file_data *p = s->p;
    double t_scale = p->inflation_pressure * p->tread_width * m->r_belt;
    double z[2] = {log(m->k_rad), m->t0 / t_scale}, z0_start = z[0];
    int at_zero_tension = 0;
    for (int it = 0; it < 40; it++) {
        /* the foundation fading away: the loads rise more slowly than a pressurised membrane
         * with these tangential and bending stiffnesses can follow */
        if (z[0] < z0_start - 8.0) return -3;
        double f[2], r[2], jac[2][2];
        m->k_rad = exp(z[0]);
        set_tension(m, z[1] * t_scale);
        update_extension(s);
        if (static_loads(s, f, 1) != 0) return -1;
        for (int k = 0; k < 2; k++) r[k] = f[k] / p->load[k] - 1.0;
        if (fabs(r[0]) < 1e-7 && fabs(r[1]) < 1e-7) return 0;
        for (int j = 0; j < 2; j++) {
            double h = 1e-5, zz[2] = {z[0], z[1]}, fj[2];
            zz[j] += h;
            m->k_rad = exp(zz[0]);
            set_tension(m, zz[1] * t_scale);
            update_extension(s);
            if (static_loads(s, fj, 0) != 0) return -1;
            for (int k = 0; k < 2; k++) jac[k][j] = (fj[k] / p->load[k] - 1.0 - r[k]) / h;
        }
        double det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
        if (!(fabs(det) > 0)) return -1;
        double dz0 = -(jac[1][1] * r[0] - jac[0][1] * r[1]) / det;
        double dz1 = -(-jac[1][0] * r[0] + jac[0][0] * r[1]) / det;
        double scale = fmax(1.0, fmax(fabs(dz0) / 0.5, fabs(dz1) / 0.5));
        z[0] += dz0 / scale;
        z[1] += dz1 / scale;
        if (z[1] < 0.0) {
            /* still wanting a negative tension after three tries at zero: the loads rise
             * faster than a bed of springs alone gives */
            if (++at_zero_tension >= 3) return -2;
            z[1] = 0.0;
        }
    }
    return -1;
}

/* The node mass that puts the translation mode at f2 (secant on m; omega^2 falls with m). */
static int fit_mass(fit *s)
{
    ring_model *m = s->m;
    double w2 = s->omega2 * s->omega2;
    double ma = m->m_node, mb = ma * 1.02;
    set_mass(s, ma);
    double ga = translation_omega_sq(s) / w2 - 1.0;
    for (int it = 0; it < 50; it++) {
        set_mass(s, mb);
        double gb = translation_omega_sq(s) / w2 - 1.0;
        if (fabs(gb) < 1e-12) return 0;
        if (gb == ga) return -1;
        double mc = mb - gb * (mb - ma) / (gb - ga);
        if (!(mc > 0)) mc = 0.5 * mb;
        ma = mb;
        ga = gb;
        mb = mc;
    }
    return -1;
}

static void setup_fixed(const ring_file_data *p, ring_model *m)
{
    m->n = p->n_segments;
    m->n_blocks = p->n_blocks;
    m->h_tread = p->tread_depth + p->tread_base_height;
    m->r_free = p->unloaded_radius;
    m->r_belt = m->r_free - m->h_tread;
    m->width = p->tread_width;
    m->chord0 = 2.0 * m->r_belt * sin(PI / m->n);
    m->k_bend_in = p->belt_in_plane_bend / m->chord0;
    m->k_bend_out = p->belt_out_of_plane_bend / (m->chord0 * m->chord0 * m->chord0);
    double pitch = 2.0 * PI * m->r_free / (m->n * m->n_blocks);
    double e = ring_shore_a_modulus(p->shore_a);
    m->blk_area = p->tread_positive * m->width * pitch;
    m->k_blk_n = e * m->blk_area / m->h_tread;
    m->k_blk_t = e / 3.0 * m->blk_area / m->h_tread;
    m->c_blk_n = p->damping_tread * m->k_blk_n;
    m->c_blk_t = p->damping_tread * m->k_blk_t;
    for (int i = 0; i < RING_NPRESSURE; i++) {
        m->friction.pressure[i] = p->ground_pressure[i];
        m->friction.adhesion[i] = p->mu_adhesion[i];
        m->friction.sliding[i] = p->mu_sliding[i];
        m->friction.blocking[i] = p->mu_blocking[i];
    }
    m->friction.v_sliding = p->v_sliding;
    m->friction.v_blocking = p->v_blocking;
    m->max_time_step = p->max_time_step;
    m->bdf_parameter = p->bdf_parameter;
}

/* Start values: a bed of radial springs alone carries F = k' R theta_c 4 d / 3 with
 * theta_c = sqrt(2 d / R) (k' per unit length); half the first load to the springs, half
 * to the membrane. */
static void start_values(fit *s)
{
    ring_model *m = s->m;
    const ring_file_data *p = s->p;
    double d = p->defl[0], r = m->r_belt, tc = sqrt(2.0 * d / r);
    double k_line = 0.5 * p->load[0] / (r * tc * 4.0 * d / 3.0);
    m->k_rad = k_line * 2.0 * PI * r / m->n;
    /* membrane: F ~ pressure_line * contact length = t0 / r * 2 r tc */
    set_tension(m, 0.5 * p->load[0] / (2.0 * tc));
    double w2 = s->omega2 * s->omega2, w1 = s->omega1 * s->omega1;
    m->m_node = m->k_rad / (2.0 * w2 - w1);
}

static void apply_operating_conditions(const ring_file_data *p, ring_model *m)
{
    /* Tread worn or deeper than measured: the blocks change height and stiffness; the belt
     * stays where it is. */
    double h_op = p->op_tread_depth + p->tread_base_height;
    m->k_blk_n *= m->h_tread / h_op;
    m->k_blk_t *= m->h_tread / h_op;
    m->c_blk_n = p->damping_tread * m->k_blk_n;
    m->c_blk_t = p->damping_tread * m->k_blk_t;
    m->h_tread = h_op;
    m->r_free = m->r_belt + h_op;
    /* Another inflation pressure than measured: the membrane tension follows the pressure
     * (with data at one pressure only, the foundation stays as fitted). */
    set_tension(m, m->t0 * p->op_inflation_pressure / p->inflation_pressure);
}

int ring_preprocess(const ring_file_data *p, ring_model *m, diag_list *d)
{
    memset(m, 0, sizeof *m);
    setup_fixed(p, m);
    if (ring_model_alloc_tables(m) != 0) return -1;
    fit s = {p, m, d, ring_dofs(m), NULL, NULL, NULL, NULL, NULL, NULL, NULL, {NULL, NULL},
             2.0 * PI * p->f1, 2.0 * PI * p->f2, 2.0 * PI * p->f4};
    int rc = -1;
    if (fit_alloc(&s) != 0) goto done;
    if (2.0 * p->f2 * p->f2 <= p->f1 * p->f1) {
        diag_error(d, p->f_loc[1], "[FTIRE_DATA] f2 = %g Hz with f1 = %g Hz: the in-plane "
                   "translation needs f2 > f1 / sqrt(2) (the radial foundation would be "
                   "negative)", p->f2, p->f1);
        goto done;
    }
    ring_reference_state(m, 0.0, s.x0);
    memcpy(s.warm[0], s.x0, (size_t)s.dofs * sizeof(double));
    start_values(&s);
    set_mass(&s, m->m_node);
    /* first solves from the unloaded belt: approach the deflections in steps */
    for (int k = 0; k < 2; k++) {
        if (k == 1) memcpy(s.warm[1], s.warm[0], (size_t)s.dofs * sizeof(double));
        for (int step = 1; step <= 4; step++) {
            ring_road_plane road = ring_flat_road_at_deflection(m, p->defl[k] * step / 4.0);
            if (ring_static_inplane(m, &road, s.warm[k], NULL) < 0) goto no_static;
        }
    }
    for (int outer = 0; outer < 20; outer++) {
        double before = m->m_node;
        int frc = fit_static(&s);
        if (frc == -2) {
            diag_error(d, p->load_loc[1], "[FTIRE_DATA] the static loads %g N at %g mm and %g N "
                       "at %g mm rise faster than the ring model can follow (it would need a "
                       "negative membrane tension); check the two loads", p->load[0],
                       p->defl[0] * 1e3, p->load[1], p->defl[1] * 1e3);
            goto done;
        }
        if (frc == -3) {
            diag_error(d, p->load_loc[1], "[FTIRE_DATA] the static loads %g N at %g mm and %g N "
                       "at %g mm (ratio %.3f) rise more slowly than the ring model can follow "
                       "(its radial foundation would vanish); check the two loads", p->load[0],
                       p->defl[0] * 1e3, p->load[1], p->defl[1] * 1e3, p->load[1] / p->load[0]);
            goto done;
        }
        if (frc != 0) goto no_static;
        if (fit_mass(&s) != 0) {
            diag_error(d, p->f_loc[1], "[FTIRE_DATA] no belt mass gives the in-plane "
                       "translation frequency f2 = %g Hz with these static loads", p->f2);
            goto done;
        }
        if (fabs(m->m_node - before) <= 1e-10 * before) break;
    }
    m->c_tan = 2.0 * m->m_node * s.omega1 * p->D1;
    m->c_rad = 4.0 * m->m_node * s.omega2 * p->D2 - m->c_tan;
    if (m->c_rad < 0.0) {
        diag_warning(d, p->f_loc[1], "[FTIRE_DATA] D2 = %g is below what D1 = %g gives the "
                     "translation mode; the radial damper is set to 0 (D2 comes out higher)",
                     p->D2, p->D1);
        m->c_rad = 0.0;
    }
    m->c_lat = 2.0 * m->m_node * s.omega4 * p->D4;
    m->c_ext = 0.0;

    m->belt_mass = m->n * m->m_node;
    m->rimfixed_mass = p->tire_mass - m->belt_mass;
    if (m->rimfixed_mass < 0.0) {
        diag_warning(d, p->f_loc[1], "[FTIRE_DATA] the belt mass that f1, f2 and the static "
                     "loads imply (%.3f kg) is above tire_mass (%.3f kg): no rim-fixed mass",
                     m->belt_mass, p->tire_mass);
        m->rimfixed_mass = 0.0;
    }
    double r_mid = 0.5 * (0.5 * p->rim_diameter + m->r_belt);
    m->rimfixed_iyy = m->rimfixed_mass * r_mid * r_mid;
    m->rimfixed_ixx = 0.5 * m->rimfixed_iyy;
    apply_operating_conditions(p, m);
    rc = 0;
    goto done;
no_static:
    diag_error(d, p->load_loc[0], "[FTIRE_DATA] preprocessing: the static equilibrium on the "
               "flat road did not converge while fitting the static loads");
done:
    fit_free(&s);
    if (rc != 0) ring_model_free_tables(m);
    return rc;
}

void ring_rim_mass_message(const ring_model *m, char *buf, size_t size)
{
    snprintf(buf, size,
             "CTI: add the following mass properties to the rim in your MBS model\n"
             "CTI: (the 'rim-fixed' tire parts which are not accounted for in FTire):\n"
             "CTI:   mass = %.4f kg\n"
             "CTI:   Ixx = Izz = %.6f kg*m^2 (about the wheel centre, in the wheel plane)\n"
             "CTI:   Iyy = %.6f kg*m^2 (about the spin axis)\n"
             "CTI: (the belt, %.4f kg in %d elements, is in the tire model)",
             m->rimfixed_mass, m->rimfixed_ixx, m->rimfixed_iyy, m->belt_mass, m->n);
}
