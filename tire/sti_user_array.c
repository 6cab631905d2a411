/* The tire's user ARRAY: the 5.2.1 tire's dataset SPLINE vertical stiffness.
 *
 * The seed (521-Tire, "Normal Force"): "The tire vertical stiffness can also be described using
 * a spline function (force versus deflection) in the Adams dataset.  The user array is used to
 * switch between tire property file stiffness and spline stiffness.  If the first value in the
 * user array is equal to '5215', the spline vertical stiffness is used.  The second value of the
 * user array refers to the ID of the spline", with the example
 *     ! adams_view_name='spline_vertical_stiffness'
 *     SPLINE/10, X = -1,0,10,30, Y = 0,0,2000,6000
 *     ! adams_view_name='wheel_user_array'
 *     ARRAY/102, NUM=5215,10
 * The tire's input ARRAY (the STI's 9 values, tire/sti.h) has no slot for it: the user ARRAY is
 * tied to its tire only by its Adams/View name.  admrun reads the same naming convention as the
 * online scaling VARIABLEs (tire/sti_scaling.c):
 *  - an ARRAY whose adams_view_name ends in `_user_array` (case-insensitive) is a tire's user
 *    array; its tire is the one whose GFORCE, ARRAY or DIFF adams_view_name is the rest of the
 *    name (`wheel`) or begins with it followed by '_' or '.' (`wheel_tire_forces`); a deck with
 *    a single tire needs no such match;
 *  - first value 5215: the second is the SPLINE id; any other first value leaves the property
 *    file's stiffness in use, as the seed says (nothing else of a user array is documented);
 *  - the SPLINE: X the tire deflection (radial penetration), Y the vertical load, both in the
 *    dataset's UNITS (like every other statement of the dataset; the seed's example, X up to 30
 *    and Y up to 6000, reads as mm and N, the Adams/Car model units: 200 N/mm), X strictly
 *    increasing, one curve (no Z), loads >= 0 and not falling with deflection (a tire spring does
 *    not soften into a negative stiffness; the inverse the static set-up needs, load ->
 *    deflection, would not be unique).  It is interpolated as the property file's
 *    [DEFLECTION_LOAD_CURVE] is ("a cubic spline for inter- and extrapolation"): CUBSPL's
 *    not-a-knot cubic, continued by the end tangent when the SPLINE says LINEAR_EXTRAPOLATE.
 *    Adams does not say which of its spline fits the tire uses; this keeps both options of the
 *    seed's chapter on the same curve type;
 *  - it replaces the property file's stiffness (Kz rho^theta) or its [DEFLECTION_LOAD_CURVE];
 *    the damping is the file's.  Only the 5.2.1 tire has the option: 5215 on another model's
 *    tire is an error, as are a SPLINE id that names no SPLINE, unusable SPLINE data, a user
 *    array that names no tire (or several), and two 5215 arrays for one tire.
 * The message the seed says Adams writes, 'Using spline data for the vertical spring', goes to
 * stderr as a note.  Everything here runs at set-up; the model keeps the curve in SI. */
#include "tire/sti.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define USER_ARRAY_SPLINE_STIFFNESS 5215.0

static const char user_array_suffix[] = "_user_array";

/* Whether vn ends in `_user_array` (case-insensitive), with the length of the prefix before it. */
static int user_array_view_name(const char *vn, size_t *prefix_len)
{
    size_t len = strlen(vn), sl = sizeof user_array_suffix - 1;
    if (len <= sl) return 0;
    for (size_t i = 0; i < sl; i++)
        if (tolower((unsigned char)vn[len - sl + i]) != user_array_suffix[i]) return 0;
    *prefix_len = len - sl;
    return 1;
}

static int is_tire_input_array(const sti_set *s, long id)
{
    for (int t = 0; t < s->n; t++)
        if (s->tire[t].array_id == id) return 1;
    return 0;
}

/* Checks the SPLINE's data as a deflection -> load curve and hands it, in SI, to the tire's
 * model.  0, or -1 with err naming the SPLINE. */
static int apply_spline(const sti_set *s, sti_tire *tire, const expr_spline *sp,
                        long aid, char *err, size_t errlen)
{
    const char *role_fmt = "SPLINE/%ld (the vertical deflection-load curve of tire GFORCE/%ld, by ARRAY/%ld): ";
    char role[200];
    snprintf(role, sizeof role, role_fmt, sp->id, tire->gforce_id, aid);
    if (sp->nz > 1) {
        snprintf(err, errlen, "%sa family of curves (Z =) cannot be a load curve; give one curve, X = "
                 "deflection, Y = load", role);
        return -1;
    }
    if (sp->nx < 2 || !sp->x || !sp->y) {
        snprintf(err, errlen, "%sneeds at least 2 points (X = deflection, Y = load)", role);
        return -1;
    }
    for (int i = 0; i < sp->nx; i++) {
        if (!isfinite(sp->x[i]) || !isfinite(sp->y[i])) {
            snprintf(err, errlen, "%spoint %d is not finite", role, i + 1);
            return -1;
        }
        if (i > 0 && !(sp->x[i] > sp->x[i - 1])) {
            snprintf(err, errlen, "%sX (deflection) must increase from point to point: point %d has "
                     "X = %g after %g", role, i + 1, sp->x[i], sp->x[i - 1]);
            return -1;
        }
        if (sp->y[i] < 0) {
            snprintf(err, errlen, "%spoint %d has Y = %g: a tire load must be >= 0", role, i + 1, sp->y[i]);
            return -1;
        }
        if (i > 0 && sp->y[i] < sp->y[i - 1]) {
            snprintf(err, errlen, "%sY (load) must not fall as the deflection grows: point %d has Y = %g "
                     "after %g", role, i + 1, sp->y[i], sp->y[i - 1]);
            return -1;
        }
    }
    double *xy = malloc(sizeof(double) * 2 * (size_t)sp->nx);
    if (!xy) {
        snprintf(err, errlen, "%sout of memory", role);
        return -1;
    }
    for (int i = 0; i < sp->nx; i++) {
        xy[i] = sp->x[i] * s->len;
        xy[sp->nx + i] = sp->y[i] * s->force;
    }
    int rc = tire->inst.ops->set_load_curve(tire->inst.model, xy, xy + sp->nx, sp->nx, sp->linear_extrapolate);
    free(xy);
    if (rc != 0) {
        snprintf(err, errlen, "%sthe cubic spline cannot be built from these points", role);
        return -1;
    }
    return 0;
}

int sti_user_array_bind(const adm_model *m, sti_set *s, char *err, size_t errlen)
{
    if (!m->deck || s->n == 0) return 0;
    long *bound_by = calloc((size_t)s->n, sizeof *bound_by);   /* each tire's user ARRAY here */
    if (!bound_by) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    int n = adm_deck_statement_count(m->deck);
    for (int k = 0; k < n; k++) {
        const adm_stmt *st = adm_deck_statement(m->deck, k);
        if (adm_stmt_get_type(st) != ADM_STMT_ARRAY) continue;
        const char *vn = adm_stmt_view_name(st);
        size_t plen;
        if (!vn || !user_array_view_name(vn, &plen)) continue;
        long aid = adm_stmt_id(st);
        if (is_tire_input_array(s, aid)) continue;
        int a = model_lookup(m, ADM_REF_ARRAY, aid);
        if (a < 0) continue;                         /* not compiled (the model reports it) */
        const model_array *ar = &m->arrays[a];
        if (ar->kind != MODEL_ARRAY_IC || !ar->numbers || ar->size < 1
            || ar->numbers[0] != USER_ARRAY_SPLINE_STIFFNESS)
            continue;                                /* the seed: the property file's stiffness */
        int owner = -1, owners = 0;
        for (int t = 0; t < s->n; t++)
            if (sti_tire_view_named(m->deck, &s->tire[t], m, vn, plen)) {
                owner = t;
                owners++;
            }
        if (owners == 0 && s->n == 1) owner = 0, owners = 1;
        if (owners != 1) {
            snprintf(err, errlen, "ARRAY/%ld ('%s'): a tire's user array (5215: dataset SPLINE vertical "
                     "stiffness), but %s tire's GFORCE, ARRAY or DIFF has an adams_view_name beginning "
                     "with '%.*s'", aid, vn, owners ? "more than one" : "no", (int)plen, vn);
            goto fail;
        }
        sti_tire *tire = &s->tire[owner];
        if (!tire->inst.ops->set_load_curve) {
            snprintf(err, errlen, "ARRAY/%ld ('%s'): 5215 selects the dataset SPLINE vertical stiffness, an "
                     "option of the 5.2.1 tire only, but tire GFORCE/%ld ('%s') is a %s tire", aid, vn,
                     tire->gforce_id, tire->tire_path, tire->inst.ops->name);
            goto fail;
        }
        if (bound_by[owner]) {
            snprintf(err, errlen, "ARRAY/%ld ('%s'): tire GFORCE/%ld already has its dataset SPLINE vertical "
                     "stiffness from ARRAY/%ld", aid, vn, tire->gforce_id, bound_by[owner]);
            goto fail;
        }
        double v = ar->size >= 2 ? ar->numbers[1] : NAN;
        int sk = v == floor(v) ? model_lookup(m, ADM_REF_SPLINE, (long)v) : -1;
        if (sk < 0) {
            if (ar->size < 2)
                snprintf(err, errlen, "ARRAY/%ld ('%s'): 5215 selects the dataset SPLINE vertical stiffness of "
                         "tire GFORCE/%ld; the second value must be the SPLINE id, but the array has one "
                         "value", aid, vn, tire->gforce_id);
            else
                snprintf(err, errlen, "ARRAY/%ld ('%s'): 5215 selects the dataset SPLINE vertical stiffness of "
                         "tire GFORCE/%ld, but the second value, %g, is not the id of a SPLINE statement",
                         aid, vn, tire->gforce_id, v);
            goto fail;
        }
        const expr_spline *sp = &m->splines[sk];
        bound_by[owner] = aid;
        if (tire->load_spline_id == sp->id) continue;     /* applied before (sti_reload kept it) */
        if (apply_spline(s, tire, sp, aid, err, errlen)) goto fail;
        tire->load_spline_id = sp->id;
        fprintf(stderr, "admrun: note: tire GFORCE/%ld: Using spline data for the vertical spring "
                "(SPLINE/%ld, selected by ARRAY/%ld)\n", tire->gforce_id, sp->id, aid);
    }
    free(bound_by);
    return 0;
fail:
    free(bound_by);
    return -1;
}
