/* PAC2002 / MF 5.x vertical model (see mf52_vertical.h for the equations and choices). */
#include "tire/mf52_vertical.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define P(name) (p->v[MF52_##name])

/* A key of any block (for the unsuffixed aliases QFCX, QFCY, QFCG). */
static const teim_key *find_any(const teim_file *f, const char *name)
{
    for (int i = 0; i < f->nblocks; i++) {
        const teim_key *k = teim_find_key(&f->blocks[i], name);
        if (k) return k;
    }
    return NULL;
}

static double with_alias(const teim_file *f, const mf52_params *p, mf52_param_id id,
                         const char *alias, diag_list *d, int *ok)
{
    if (p->present[id]) return p->v[id];
    const teim_key *k = find_any(f, alias);
    if (!k) return 0.0;
    if (!k->value.is_number) {
        diag_error(d, k->value.loc, "%s: expected a number, found '%.40s'", k->name, k->value.text);
        *ok = 0;
        return 0.0;
    }
    return k->value.number;
}

/* A {pen fz} table into a not-a-knot spline (lengths and forces by [UNITS]); an absent block is
 * no curve.  The MF files' curves need two rows and may go negative. */
static int load_curve(const teim_file *f, const char *block, tire_load_curve *c, diag_list *d)
{
    memset(c, 0, sizeof *c);
    const teim_block *b = teim_find_block(f, block);
    return !b || tire_load_curve_read(f, b, 2, 0, c, d);
}

void mf52_vertical_free(mf52_vertical *v)
{
    tire_load_curve_free(&v->load_curve);
    tire_load_curve_free(&v->bottoming_curve);
}

int mf52_vertical_load(const teim_file *f, const mf52_params *p, mf52_vertical *v, diag_list *d)
{
    memset(v, 0, sizeof *v);
    int ok = 1;
    src_loc file_only = {f->nblocks > 0 ? f->blocks[0].loc.file : f->name, 0, 0};
    v->r0 = P(UNLOADED_RADIUS);
    v->fz0 = P(FNOMIN);
    v->v0 = P(LONGVL);
    v->lcz = P(LCZ);
    v->kz = P(VERTICAL_DAMPING);
    double cz = P(VERTICAL_STIFFNESS);
    if (P(QFZ1) == 0.0 && !(cz > 0.0)) {
        const teim_block *vb = teim_find_block(f, "VERTICAL");
        diag_error(d, vb ? vb->loc : file_only, "[VERTICAL] VERTICAL_STIFFNESS: a positive vertical "
                   "stiffness is required (QFZ1 is zero or absent)");
        ok = 0;
    }
    if (p->mf6) {
        /* MF 6.x names (tire-models.md §3.8): Q_V1, Q_V2, Q_FZ2, Q_FCX, Q_FCY */
        v->qfz2 = with_alias(f, p, MF52_QFZ2, "Q_FZ2", d, &ok);
        v->qv1 = with_alias(f, p, MF52_QV1, "Q_V1", d, &ok);
        v->qv2 = with_alias(f, p, MF52_QV2, "Q_V2", d, &ok);
        v->qfcx = with_alias(f, p, MF52_QFCX1, "Q_FCX", d, &ok);
        v->qfcy = with_alias(f, p, MF52_QFCY1, "Q_FCY", d, &ok);
    } else {
        v->qfz2 = P(QFZ2);
        v->qv1 = P(QV1);
        v->qv2 = P(QV2);
        v->qfcx = with_alias(f, p, MF52_QFCX1, "QFCX", d, &ok);
        v->qfcy = with_alias(f, p, MF52_QFCY1, "QFCY", d, &ok);
    }
    double c0 = cz * v->r0 / v->fz0;
    if (P(QFZ1) != 0.0) {
        v->qfz1 = P(QFZ1);
    } else if (p->mf6) {
        /* MF 6.x: Q_FZ1 = sqrt((Cz R0/Fz0)^2 - 4 Q_FZ2), so that the quadratic load law has the
         * stiffness VERTICAL_STIFFNESS at the nominal load (MFeval calculateRhoRl61) */
        double disc = c0 * c0 - 4.0 * v->qfz2;
        if (!(disc > 0.0)) {
            diag_error(d, file_only, "[VERTICAL] Q_FZ2 = %g is too large for VERTICAL_STIFFNESS "
                       "%g N/m: (Cz R0/Fz0)^2 - 4 Q_FZ2 must be positive", v->qfz2, cz);
            ok = 0;
        }
        v->qfz1 = disc > 0.0 ? sqrt(disc) : c0;
    } else {
        v->qfz1 = c0;
    }
    v->qfcg = with_alias(f, p, MF52_QFCG1, "QFCG", d, &ok);
    v->forces_in_load = v->qfcx != 0.0 || v->qfcy != 0.0;
    v->breff = P(BREFF);
    v->dreff = P(DREFF);
    v->freff = P(FREFF);
    if (!(v->lcz > 0.0)) {
        diag_error(d, file_only, "[SCALING_COEFFICIENTS] LCZ = %g: the vertical stiffness scale "
                   "must be positive", v->lcz);
        ok = 0;
    }
    if (p->mf6) {
        /* MF 6.x: the stiffness grows with the pressure, Cz = Cz0 (1 + PFZ1 dpi) (tire-models.md
         * §3.8); folded into the load scale, it acts on Fe and on rho_Fz0 of Re alike */
        double pressure_factor = 1.0 + P(PFZ1) * p->dpi;
        if (!(pressure_factor > 0.0)) {
            const teim_key *k = find_any(f, "PFZ1");
            diag_error(d, k ? k->value.loc : file_only, "[VERTICAL] PFZ1 = %g: at INFLPRES the "
                       "vertical stiffness factor 1 + PFZ1 dpi = %g is not positive", P(PFZ1),
                       pressure_factor);
            ok = 0;
        } else {
            v->lcz *= pressure_factor;
        }
    }
    v->rho_fz0 = v->fz0 / (v->qfz1 * v->fz0 / v->r0 * v->lcz);
    if ((v->qv1 != 0.0 || v->qv2 != 0.0) && !(v->v0 > 0.0)) {
        diag_error(d, file_only, "[MODEL] LONGVL: a positive reference speed is required because "
                   "QV1 or QV2 is not zero");
        ok = 0;
    }
    v->rim_width = P(RIM_WIDTH) > 0.0 ? P(RIM_WIDTH) : P(WIDTH);
    v->bottoming_radius = p->present[MF52_BOTTOMING_RADIUS] ? P(BOTTOMING_RADIUS) : P(RIM_RADIUS);
    if (!load_curve(f, "DEFLECTION_LOAD_CURVE", &v->load_curve, d)) ok = 0;
    if (!load_curve(f, "BOTTOMING_CURVE", &v->bottoming_curve, d)) ok = 0;
    if (ok && v->bottoming_curve.present && !(v->bottoming_radius > 0.0))
        diag_warning(d, teim_find_block(f, "BOTTOMING_CURVE")->loc,
                     "[BOTTOMING_CURVE] is not used: no positive BOTTOMING_RADIUS or RIM_RADIUS "
                     "says where the rim is");
    if (!ok) {
        mf52_vertical_free(v);
        return 1;
    }
    return 0;
}

double mf52_radius_growth(const mf52_vertical *v, double omega)
{
    if (v->qv1 == 0.0) return 0.0;
    double u = omega * v->r0 / v->v0;
    return v->qv1 * v->r0 * u * u;
}

double mf52_load_factor(const mf52_vertical *v, double omega, double fx, double fy, double gamma)
{
    double s = 1.0;
    if (v->qv2 != 0.0) s += v->qv2 * fabs(omega) * v->r0 / v->v0;
    double ux = v->qfcx * fx / v->fz0, uy = v->qfcy * fy / v->fz0;
    return s - ux * ux - uy * uy + v->qfcg * gamma * gamma;
}

double mf52_elastic_load(const mf52_vertical *v, double rho)
{
    if (!(rho > 0.0)) return 0.0;
    if (v->load_curve.present) return v->lcz * tire_load_curve_at(&v->load_curve, rho);
    double x = rho / v->r0;
    return v->lcz * v->fz0 * (v->qfz1 * x + v->qfz2 * x * x);
}

double mf52_deflection_at_load(const mf52_vertical *v, double fz, double S)
{
    if (!(fz > 0.0) || !(S > 0.0)) return 0.0;
    double target = fz / S;
    if (!v->load_curve.present) {
        /* LCZ Fz0 (q1 x + q2 x^2) = target: the root that is 0 at zero load, in the form
         * without cancellation */
        double c = target / (v->lcz * v->fz0);
        double disc = v->qfz1 * v->qfz1 + 4.0 * v->qfz2 * c;
        if (disc < 0.0) return NAN; /* a softening quadratic that never carries the load */
        return v->r0 * 2.0 * c / (v->qfz1 + sqrt(disc));
    }
    /* the curve: bracket from the linear guess, then bisect (the curve must rise) */
    return tire_load_curve_invert(&v->load_curve, v->lcz, target,
                                  target / (v->qfz1 * v->fz0 / v->r0 * v->lcz));
}

double mf52_effective_radius(const mf52_vertical *v, double rho, double omega)
{
    double rd = (rho > 0.0 ? rho : 0.0) / v->rho_fz0;
    return v->r0 + mf52_radius_growth(v, omega) -
           v->rho_fz0 * (v->dreff * atan(v->breff * rd) + v->freff * rd);
}

double mf52_bottoming_load(const mf52_vertical *v, double pen, double gamma, double *offset)
{
    *offset = 0.0;
    if (!v->bottoming_curve.present || !(v->bottoming_radius > 0.0)) return 0.0;
    double w = v->rim_width, tg = fabs(tan(gamma)), h = 0.5 * w * tg;
    double c = pen - (v->r0 - v->bottoming_radius);
    if (!(c + h > 0.0)) return 0.0;
    double pen_rim;
    if (c - h < 0.0) {
        double depth = h + c;  /* tg > 0 here, since c < h and c > -h */
        pen_rim = depth * depth / (2.0 * w * tg);
        double length = depth / tg;
        *offset = 0.5 * w - (length < w ? length : w) / 3.0;
    } else {
        pen_rim = c;
        *offset = c > 0.0 ? w * w * tg / (12.0 * c) : 0.0;
    }
    double fz = tire_load_curve_at(&v->bottoming_curve, pen_rim);
    if (!(fz > 0.0)) {
        *offset = 0.0;
        return isnan(fz) ? NAN : 0.0;
    }
    return fz;
}
