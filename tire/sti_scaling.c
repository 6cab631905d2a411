/* Online scaling of tire properties: a VARIABLE that sets a scaling factor during the run.
 *
 * The seed ("Online Scaling of Tire Properties", PAC2002): "For each scaling factor, a variable
 * should be introduced in the Adams .adm dataset", with the example
 *     !lfz0 scaling
 *     ! adams_view_name='TR_Front_Tires.til_wheel_lfz0_var'
 *     VARIABLE/53, IC = 1, FUNCTION = 1.0
 * What ties the VARIABLE to its tire and factor is only its Adams/View name (the rest is in a
 * knowledge-base article that is not public).  admrun reads that naming convention:
 *  - a VARIABLE whose adams_view_name ends in `_<factor>_var` (case-insensitive), <factor> one
 *    of the PAC2002 [SCALING_COEFFICIENTS] names (LFZ0 with a zero, as the seed writes it, is
 *    LFZO), is an online scaling factor;
 *  - its tire is the one whose GFORCE, ARRAY or DIFF adams_view_name is the rest of the name
 *    (`TR_Front_Tires.til_wheel`) or begins with it followed by '_' or '.'
 *    (`TR_Front_Tires.til_wheel_tire_forces`); a deck with a single tire needs no such match;
 *  - its value multiplies the file's factor at every evaluation (FUNCTION = 1.0, the seed's
 *    example, leaves the tire as its file says; a VARIABLE ramped from 1 to 0.5 halves it).
 * A scaling VARIABLE that names no tire, several tires, or a tire whose model has no such
 * factor (e.g. a Fiala tire) is an error naming the VARIABLE.  The VARIABLE indices are
 * resolved here, at set-up; the evaluation only reads their values (tire/sti.c). */
#include "tire/sti.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "tire/mf52_params.h"

/* The factor named by a view name `..._<factor>_var`: copies it (upper case, LFZ0 -> LFZO)
 * into factor and the length of the prefix before `_<factor>` into *prefix_len; 0 when the
 * name is not of that form or <factor> is no PAC2002 scaling factor. */
static int scaling_view_name(const char *vn, char *factor, size_t n, size_t *prefix_len)
{
    size_t len = strlen(vn);
    if (len < 6) return 0;
    const char *end = vn + len - 4;
    if (end[0] != '_' || tolower((unsigned char)end[1]) != 'v' || tolower((unsigned char)end[2]) != 'a'
        || tolower((unsigned char)end[3]) != 'r')
        return 0;
    const char *start = end;
    while (start > vn && start[-1] != '_' && start[-1] != '.') start--;
    size_t fl = (size_t)(end - start);
    if (fl == 0 || fl + 1 > n) return 0;
    for (size_t i = 0; i < fl; i++) factor[i] = (char)toupper((unsigned char)start[i]);
    factor[fl] = '\0';
    if (strcmp(factor, "LFZ0") == 0) factor[3] = 'O';
    int id = mf52_param_find(factor);
    if (id < 0 || strcmp(mf52_param_block((mf52_param_id)id), "SCALING_COEFFICIENTS") != 0) return 0;
    *prefix_len = start > vn ? (size_t)(start - vn) - 1 : 0;
    return 1;
}

static int view_name_matches(const char *vn, const char *prefix, size_t plen)
{
    if (!vn || strlen(vn) < plen || strncmp(vn, prefix, plen) != 0) return 0;
    return vn[plen] == '\0' || vn[plen] == '_' || vn[plen] == '.';
}

int sti_tire_view_named(const adm_deck *deck, const sti_tire *t, const adm_model *m, const char *prefix,
                        size_t plen)
{
    int n = adm_deck_statement_count(deck);
    for (int k = 0; k < n; k++) {
        const adm_stmt *st = adm_deck_statement(deck, k);
        const char *vn = adm_stmt_view_name(st);
        if (!vn || !view_name_matches(vn, prefix, plen)) continue;
        adm_stmt_type type = adm_stmt_get_type(st);
        long id = adm_stmt_id(st);
        if (type == ADM_STMT_GFORCE && id == t->gforce_id) return 1;
        if (type == ADM_STMT_ARRAY && id == t->array_id) return 1;
        if (type == ADM_STMT_DIFF)
            for (int j = 0; j < t->ndiff; j++)
                if (m->diffs[t->diff[j]].id == id) return 1;
    }
    return 0;
}

int sti_scaling_bind(const adm_model *m, sti_set *s, char *err, size_t errlen)
{
    for (int t = 0; t < s->n; t++) s->tire[t].nscale = 0;
    if (!m->deck || s->n == 0) return 0;
    int n = adm_deck_statement_count(m->deck);
    for (int k = 0; k < n; k++) {
        const adm_stmt *st = adm_deck_statement(m->deck, k);
        if (adm_stmt_get_type(st) != ADM_STMT_VARIABLE) continue;
        const char *vn = adm_stmt_view_name(st);
        char factor[32];
        size_t plen;
        if (!vn || !scaling_view_name(vn, factor, sizeof factor, &plen)) continue;
        long vid = adm_stmt_id(st);
        int var = model_lookup(m, ADM_REF_VARIABLE, vid);
        if (var < 0) continue; /* not compiled (the model reports it) */
        int owner = -1, owners = 0;
        for (int t = 0; t < s->n; t++)
            if (sti_tire_view_named(m->deck, &s->tire[t], m, vn, plen)) {
                owner = t;
                owners++;
            }
        if (owners == 0 && s->n == 1) owner = 0, owners = 1;
        if (owners != 1) {
            snprintf(err, errlen, "VARIABLE/%ld ('%s'): an online scaling factor %s of a tire, but %s "
                     "tire's GFORCE, ARRAY or DIFF has an adams_view_name beginning with '%.*s'", vid, vn,
                     factor, owners ? "more than one" : "no", (int)plen, vn);
            return -1;
        }
        sti_tire *tire = &s->tire[owner];
        const tire_model_ops *ops = tire->inst.ops;
        int index = ops->scaling_factor ? ops->scaling_factor(tire->inst.model, factor) : -1;
        if (index < 0) {
            snprintf(err, errlen, "VARIABLE/%ld ('%s'): online scaling of %s, but the %s tire of GFORCE/%ld "
                     "('%s') has no scaling factor %s that can change during a run", vid, vn, factor,
                     ops->name, tire->gforce_id, tire->tire_path, factor);
            return -1;
        }
        if (tire->nscale >= STI_MAX_SCALING) {
            snprintf(err, errlen, "VARIABLE/%ld ('%s'): tire GFORCE/%ld has more than %d online scaling "
                     "VARIABLEs", vid, vn, tire->gforce_id, STI_MAX_SCALING);
            return -1;
        }
        for (int i = 0; i < tire->nscale; i++)
            if (tire->scale_index[i] == index) {
                snprintf(err, errlen, "VARIABLE/%ld ('%s'): the online scaling factor %s of tire GFORCE/%ld "
                         "is already set by VARIABLE/%ld", vid, vn, factor, tire->gforce_id,
                         m->variables[tire->scale_var[i]].id);
                return -1;
            }
        tire->scale_var[tire->nscale] = var;
        tire->scale_index[tire->nscale] = index;
        tire->nscale++;
    }
    return 0;
}
