/* Recognising the tire statement set of a deck and loading its files (see tire/sti.h). */
#include "tire/sti.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parser/expr.h"
#include "tire/file_lookup.h"

/* The integer USER arguments of a program (constants: evaluated without a model). */
static int user_args(const expr_program *p, double par[EXPR_USER_MAX_ARGS], int *npar)
{
    if (!p || !(expr_program_flags(p) & EXPR_IS_USER)) return -1;
    expr_eval_env env;
    memset(&env, 0, sizeof env);
    return expr_eval_user_args(p, &env, par, npar) == EXPR_OK ? 0 : -1;
}

static int user_branch(const expr_program *p, int branch)
{
    double par[EXPR_USER_MAX_ARGS];
    int n = 0;
    return user_args(p, par, &n) == 0 && n >= 1 && par[0] == branch;
}

int sti_gforce_is_tire(const adm_model *m, int k)
{
    return k >= 0 && k < m->ngforces && user_branch(m->gforces[k].user, 900);
}

int sti_diff_is_tire(const adm_model *m, int k)
{
    return k >= 0 && k < m->ndiffs && user_branch(m->diffs[k].fn, 900);
}

int sti_request_is_tire(const adm_model *m, int k)
{
    return k >= 0 && k < m->nrequests && m->requests[k].type == MODEL_REQ_USER
           && user_branch(m->requests[k].user, 902);
}

void sti_free(sti_set *s)
{
    if (!s) return;
    for (int t = 0; t < s->n; t++) {
        tire_instance_free(&s->tire[t].inst);
        if (s->tire[t].road_loaded) road_free(&s->tire[t].road);
    }
    free(s->cache);
    free(s->tire); free(s->tire_of_gforce); free(s->tire_of_diff); free(s->slot_of_diff);
    free(s);
}

/* ---- BEDPLATE: the flat rigid road of a suspension analysis, z = 0 of the RM frame ---------- */

static int bedplate_query(const void *r, double x, double y, road_point *out)
{
    (void)r; (void)x; (void)y;
    out->z = 0.0;
    out->normal[0] = out->normal[1] = 0.0;
    out->normal[2] = 1.0;
    out->mu = 1.0;
    return 0;
}

static const road_ops bedplate_ops = { "BEDPLATE", NULL, NULL, bedplate_query };

/* ---- files ------------------------------------------------------------------------------- */

/* Finds a property file the way users' decks name it (tire/file_lookup.h): 0 with path, or -1
 * with why naming every path tried. */
static int locate_file(const adm_model *m, const char *name, char *path, size_t n, char *why, size_t wn)
{
    char trimmed[1024];     /* the STRING's text without the blanks around it */
    while (*name == ' ' || *name == '\t') name++;
    snprintf(trimmed, sizeof trimmed, "%s", name);
    for (size_t k = strlen(trimmed); k > 0 && (trimmed[k - 1] == ' ' || trimmed[k - 1] == '\t'); k--)
        trimmed[k - 1] = '\0';
    return file_lookup_find(trimmed, m->deck ? adm_deck_file(m->deck) : NULL, path, n, why, wn);
}

/* The first error of d as "file:line:col: text". */
static void first_error(const diag_list *d, char *err, size_t errlen, const char *what)
{
    for (int k = 0; k < d->count; k++)
        if (d->items[k].severity == DIAG_ERROR) {
            const diag *e = &d->items[k];
            snprintf(err, errlen, "%s: %s:%d:%d: %s", what, e->loc.file ? e->loc.file : "?", e->loc.line,
                     e->loc.col, e->text);
            return;
        }
    snprintf(err, errlen, "%s: could not be loaded", what);
}

/* The warnings of a tire, road or shape file that loaded: on stderr, like the road's off-extent
 * warning, so a deck run shows what the file left to defaults (sti_create has no diagnostics
 * list of its own to hand them to). */
static void print_warnings(const diag_list *d, const char *what)
{
    for (int k = 0; k < d->count; k++)
        if (d->items[k].severity == DIAG_WARNING) {
            const diag *e = &d->items[k];
            fprintf(stderr, "admrun: warning: %s: %s:%d:%d: %s\n", what,
                    e->loc.file ? e->loc.file : "?", e->loc.line, e->loc.col, e->text);
        }
}

/* The text of the STRING an ARRAY entry names, or NULL with err set. */
static const char *array_string(const adm_model *m, const model_array *a, int entry, const char *role,
                                long *sid, char *err, size_t errlen)
{
    double v = a->numbers[entry - 1];
    *sid = (long)v;
    int s = (v == floor(v)) ? model_lookup(m, ADM_REF_STRING, (long)v) : -1;
    if (s < 0 || !m->strings[s].text) {
        snprintf(err, errlen, "ARRAY/%ld: entry %d (%s) is %g, which is not the id of a STRING statement",
                 a->id, entry, role, v);
        return NULL;
    }
    return m->strings[s].text;
}

static int is_word(const char *text, const char *word)
{
    while (*text == ' ') text++;
    size_t n = strlen(word);
    for (size_t k = 0; k < n; k++)
        if (!text[k] || (text[k] | 0x20) != (word[k] | 0x20)) return 0;
    for (const char *p = text + n; *p; p++)
        if (*p != ' ') return 0;
    return 1;
}

/* A model with more transient states than the ARRAY's two DIFFs (the LuGre tire's bristle
 * cells): states 3..ns are carried by DIFFs with FUNCTION = USER(900, gforce_id, array_id, slot),
 * slot = 3..ns, which the ARRAY does not name (its layout is the seed's, fixed).  0, or -1 with
 * err naming the statement. */
static int extra_diffs(const adm_model *m, const sti_set *s, const model_vecforce *g,
                       const model_array *ar, int ns, sti_tire *t, char *err, size_t errlen)
{
    if (ns > STI_MAX_STATES) {
        snprintf(err, errlen, "GFORCE/%ld: the %s model of '%s' has %d transient states; a tire "
                 "carries at most %d", g->id, t->inst.ops->name, t->tire_path, ns, STI_MAX_STATES);
        return -1;
    }
    int have[STI_MAX_STATES] = {0};
    for (int k = 0; k < m->ndiffs; k++) {
        double dp[EXPR_USER_MAX_ARGS];
        int nd = 0;
        if (user_args(m->diffs[k].fn, dp, &nd) || nd != 4 || dp[0] != 900
            || dp[1] != (double)g->id || dp[2] != (double)ar->id)
            continue;
        int slot = dp[3] == floor(dp[3]) && dp[3] >= 3 && dp[3] <= ns ? (int)dp[3] : -1;
        if (slot < 0) {
            snprintf(err, errlen, "DIFF/%ld: USER(900, %ld, %ld, %g): the state slot must be a whole "
                     "number from 3 to %d (the %s model of '%s' has %d states)", m->diffs[k].id,
                     g->id, ar->id, dp[3], ns, t->inst.ops->name, t->tire_path, ns);
            return -1;
        }
        if (have[slot - 1] || s->tire_of_diff[k] >= 0) {
            snprintf(err, errlen, "DIFF/%ld: state slot %d of GFORCE/%ld is given twice", m->diffs[k].id,
                     slot, g->id);
            return -1;
        }
        have[slot - 1] = 1;
        t->diff[slot - 1] = k;
    }
    for (int j = 2; j < ns; j++)
        if (!have[j]) {
            snprintf(err, errlen, "GFORCE/%ld: the %s model of '%s' has %d transient states: besides "
                     "the ARRAY's 2 DIFFs it needs DIFFs with FUNCTION = USER(900, %ld, %ld, slot) for "
                     "slot = 3..%d; slot %d is missing", g->id, t->inst.ops->name, t->tire_path, ns,
                     g->id, ar->id, ns, j + 1);
            return -1;
        }
    t->ndiff = ns;
    return 0;
}

/* Resolves GFORCE k (a tire) into t.  0, or -1 with err naming the statement. */
static int build_tire(const adm_model *m, sti_set *s, int k, sti_tire *t, char *err, size_t errlen)
{
    const model_vecforce *g = &m->gforces[k];
    double par[EXPR_USER_MAX_ARGS];
    int npar = 0;
    user_args(g->user, par, &npar);
    if (npar != 3) {
        snprintf(err, errlen, "GFORCE/%ld: the tire GFORCE's FUNCTION is USER(900, gforce_id, array_id): "
                 "%d arguments given", g->id, npar);
        return -1;
    }
    if (par[1] != (double)g->id) {
        snprintf(err, errlen, "GFORCE/%ld: USER(900, %g, %g): the second argument must be this GFORCE's "
                 "id, %ld", g->id, par[1], par[2], g->id);
        return -1;
    }
    t->gforce = k;
    t->gforce_id = g->id;
    t->array_id = (long)par[2];
    t->wheel = g->i;
    t->jfloat = g->jfloat;
    t->rm = g->rm;
    if (t->wheel < 0 || m->markers[t->wheel].floating) {
        snprintf(err, errlen, "GFORCE/%ld: I must be the wheel-centre marker (fixed on the wheel part)", g->id);
        return -1;
    }
    int a = par[2] == floor(par[2]) ? model_lookup(m, ADM_REF_ARRAY, (long)par[2]) : -1;
    if (a < 0) {
        snprintf(err, errlen, "GFORCE/%ld: USER(900, %g, %g): ARRAY/%g (the tire's input array) does not exist",
                 g->id, par[1], par[2], par[2]);
        return -1;
    }
    const model_array *ar = &m->arrays[a];
    if (ar->kind != MODEL_ARRAY_IC || !ar->numbers || (ar->size != 8 && ar->size != 9)) {
        snprintf(err, errlen, "ARRAY/%ld: the tire input array of GFORCE/%ld must be an IC array of 9 "
                 "numbers (2 DIFF ids, side flag, 5 STRING ids, rigid-wheel radius); it has %d",
                 ar->id, g->id, ar->kind == MODEL_ARRAY_IC ? ar->size : 0);
        return -1;
    }
    /* DIFFs */
    t->ndiff = 2;
    for (int e = 0; e < 2; e++) {
        double v = ar->numbers[e];
        int dk = v == floor(v) ? model_lookup(m, ADM_REF_DIFF, (long)v) : -1;
        if (dk < 0) {
            snprintf(err, errlen, "ARRAY/%ld: entry %d (DIFF id of tire GFORCE/%ld) is %g, which is not the "
                     "id of a DIFF statement", ar->id, e + 1, g->id, v);
            return -1;
        }
        double dp[EXPR_USER_MAX_ARGS];
        int nd = 0;
        if (user_args(m->diffs[dk].fn, dp, &nd) || nd != 3 || dp[0] != 900 || dp[1] != par[1] || dp[2] != par[2]) {
            snprintf(err, errlen, "DIFF/%ld: a tire DIFF of GFORCE/%ld needs FUNCTION = USER(900, %ld, %ld)",
                     m->diffs[dk].id, g->id, g->id, ar->id);
            return -1;
        }
        if (s->tire_of_diff[dk] >= 0) {
            snprintf(err, errlen, "DIFF/%ld: named by two tire ARRAYs", m->diffs[dk].id);
            return -1;
        }
        t->diff[e] = dk;
    }
    double side = ar->numbers[2];
    if (side != 0 && side != 1) {
        snprintf(err, errlen, "ARRAY/%ld: entry 3 (side flag) is %g; it must be 0 (left) or 1 (right)", ar->id, side);
        return -1;
    }
    t->side = side == 1 ? TIRE_SIDE_RIGHT : TIRE_SIDE_LEFT;

    long sid;
    if (!array_string(m, ar, 4, "tire minor role", &sid, err, errlen)) return -1;
    const char *tire_file = array_string(m, ar, 5, "tire property file", &sid, err, errlen);
    if (!tire_file) return -1;
    long tire_sid = sid;
    const char *sim_type = array_string(m, ar, 6, "simulation type", &sid, err, errlen);
    if (!sim_type) return -1;
    const char *road_file = array_string(m, ar, 7, "road property file", &sid, err, errlen);
    if (!road_file) return -1;
    long road_sid = sid;
    if (!array_string(m, ar, 8, "road contact type", &sid, err, errlen)) return -1;
    while (*tire_file == ' ') tire_file++;
    while (*road_file == ' ') road_file++;

    char tried[8000], what[2400];
    if (is_word(tire_file, "RIGID_WHEEL")) {
        /* the seed: 'RIGID_WHEEL' "for use in a suspension analysis", radius in ARRAY entry 9 */
        if (!is_word(sim_type, "SUSPENSION")) {
            snprintf(err, errlen, "STRING/%ld (tire property file of GFORCE/%ld): RIGID_WHEEL is the tire of a "
                     "SUSPENSION analysis, but the simulation type STRING/%ld is '%s'", tire_sid, g->id,
                     (long)ar->numbers[5], sim_type);
            return -1;
        }
        double radius = ar->size >= 9 ? ar->numbers[8] : 0.0;
        if (!(radius > 0)) {
            snprintf(err, errlen, "ARRAY/%ld: entry 9 (RIGID_WHEEL radius of GFORCE/%ld) is %s; the RIGID_WHEEL "
                     "tire needs a positive radius (model length units)", ar->id, g->id,
                     ar->size >= 9 ? "not positive" : "missing");
            return -1;
        }
        if (sti_rigid_wheel_load(radius * s->len, &t->inst) != 0) {
            snprintf(err, errlen, "GFORCE/%ld: out of memory", g->id);
            return -1;
        }
        snprintf(t->tire_path, sizeof t->tire_path, "RIGID_WHEEL");
    } else {
        if (locate_file(m, tire_file, t->tire_path, sizeof t->tire_path, tried, sizeof tried)) {
            snprintf(err, errlen, "STRING/%ld (tire property file of GFORCE/%ld): %s", tire_sid, g->id, tried);
            return -1;
        }
        diag_list d;
        diag_init(&d, NULL);
        if (tire_instance_load_file(t->tire_path, &d, &t->inst) != 0) {
            snprintf(what, sizeof what, "STRING/%ld (tire property file of GFORCE/%ld)", tire_sid, g->id);
            first_error(&d, err, errlen, what);
            diag_free(&d);
            return -1;
        }
        snprintf(what, sizeof what, "STRING/%ld (tire property file of GFORCE/%ld)", tire_sid, g->id);
        print_warnings(&d, what);
        diag_free(&d);
    }
    int ns = t->inst.ops->nstates ? t->inst.ops->nstates(t->inst.model) : 0;
    if (ns > t->ndiff && extra_diffs(m, s, g, ar, ns, t, err, errlen)) return -1;
    if (ns > t->ndiff) {
        snprintf(err, errlen, "GFORCE/%ld: the %s model of '%s' has %d transient states, the ARRAY names %d DIFFs",
                 g->id, t->inst.ops->name, t->tire_path, ns, t->ndiff);
        return -1;
    }
    t->nstates = ns;
    t->note[0] = '\0';
    if (t->inst.ops->setup_message) t->inst.ops->setup_message(t->inst.model, t->note, sizeof t->note);
    /* The unloaded radius: the model's rolling radius at zero penetration and load. */
    t->r0 = t->inst.ops->rolling_radius(t->inst.model, 0.0, 0.0);
    memset(&t->contact, 0, sizeof t->contact);
    if (t->inst.ops->contact_spec) t->inst.ops->contact_spec(t->inst.model, &t->contact);

    if (is_word(road_file, "BEDPLATE")) {
        memset(&t->road, 0, sizeof t->road);
        t->road.ops = &bedplate_ops;
        t->road.frame.mu = 1.0;
        snprintf(t->road_path, sizeof t->road_path, "BEDPLATE");
    } else {
        if (locate_file(m, road_file, t->road_path, sizeof t->road_path, tried, sizeof tried)) {
            snprintf(err, errlen, "STRING/%ld (road property file of GFORCE/%ld): %s", road_sid, g->id, tried);
            return -1;
        }
        diag_list d;
        diag_init(&d, NULL);
        if (road_load_file(t->road_path, &d, &t->road) != 0) {
            snprintf(what, sizeof what, "STRING/%ld (road property file of GFORCE/%ld)", road_sid, g->id);
            first_error(&d, err, errlen, what);
            diag_free(&d);
            return -1;
        }
        snprintf(what, sizeof what, "STRING/%ld (road property file of GFORCE/%ld)", road_sid, g->id);
        print_warnings(&d, what);
        diag_free(&d);
        t->road_loaded = 1;
    }
    t->road_contact = t->road.contact;
    if (t->road_contact == ROAD_CONTACT_EQUIVALENT_VOLUME
        && t->contact.method == TIRE_CONTACT_POINT_FOLLOWER) {
        if (strcmp(t->tire_path, "RIGID_WHEEL") == 0) {
            /* the rigid disc has no width: its contact is the disc's point follower */
            t->road_contact = ROAD_CONTACT_POINT_FOLLOWER;
            return 0;
        }
        diag_list d;
        diag_init(&d, NULL);
        int rc = tire_shape_read_file(t->tire_path, t->r0, &t->shape, &d);
        if (rc != 0) {
            snprintf(what, sizeof what, "STRING/%ld (tire property file of GFORCE/%ld)", tire_sid, g->id);
            first_error(&d, err, errlen, what);
        } else if (!(t->shape.width > 0)) {
            snprintf(err, errlen, "STRING/%ld (tire property file of GFORCE/%ld): '%s' has no [DIMENSION] "
                     "WIDTH, which the 3D equivalent-volume contact of the road '%s' needs (the tire "
                     "section is the rectangle of radius and width, or the [SHAPE] table)", tire_sid,
                     g->id, t->tire_path, t->road_path);
            rc = -1;
        }
        diag_free(&d);
        if (rc) return -1;
    }
    return 0;
}

/* ---- the GSE-based tire statement set -------------------------------------------------- */

static int contains_nocase(const char *text, const char *word)
{
    size_t n = strlen(word);
    for (const char *p = text; *p; p++) {
        size_t k = 0;
        while (k < n && p[k] && (p[k] | 0x20) == (word[k] | 0x20)) k++;
        if (k == n) return 1;
    }
    return 0;
}

/* Adams/View's tire dialog and newer Adams/Car versions write tires as a GSE (the seed: "This
 * dialog box generates a tire interface based on the general-state equation subroutine") with
 * companion VARIABLEs (e.g. `VARIABLE … USER(906, …), ROUTINE = abgTire::var906`).  What is
 * public stops at that: the USER arguments of the GSE, which ARRAY holds the tire's DIFF/STRING
 * ids (the tire input array grew beyond the 9 values of the seed: Adams/Tire's DOE support names
 * its 17th element), which states the GSE carries and what its outputs mean are not documented.
 * Rather than run such a deck without its tires (the GSE would be left out with a warning and
 * the VARIABLEs never called), every statement of that set is an error naming it.  Returns 0,
 * or -1 with err set. */
static int reject_gse_tire_statements(const adm_model *m, char *err, size_t errlen)
{
    if (!m->deck) return 0;
    static const char *const stmt_routines[][2] = {
        { "GFORCE", "gfo900" }, { "DIFF", "dif900" }, { "REQUEST", "req902" },
    };
    int n = adm_deck_statement_count(m->deck);
    for (int k = 0; k < n; k++) {
        const adm_stmt *st = adm_deck_statement(m->deck, k);
        adm_stmt_type type = adm_stmt_get_type(st);
        const char *tname = adm_stmt_type_name(type);
        const char *routine = adm_stmt_has(st, "ROUTINE") ? adm_stmt_text(st, "ROUTINE") : NULL;
        int tire_routine = routine && contains_nocase(routine, "abgTire");
        int gse_branch = 0;
        if (type == ADM_STMT_GSE && adm_stmt_has(st, "FUNCTION")) {
            double par[EXPR_USER_MAX_ARGS];
            int np = 0;
            gse_branch = user_args(adm_stmt_expr(st, "FUNCTION"), par, &np) == 0 && np >= 1 && par[0] >= 900
                         && par[0] < 1000;
        }
        if (!tire_routine && !gse_branch) continue;
        int known = 0;
        for (size_t r = 0; r < sizeof stmt_routines / sizeof stmt_routines[0]; r++)
            if (strcmp(tname, stmt_routines[r][0]) == 0 && routine && contains_nocase(routine, stmt_routines[r][1]))
                known = 1;
        if (known) continue;
        snprintf(err, errlen, "%s/%ld: %s%s%sbelongs to the GSE-based tire statement set (Adams/View's tire "
                 "dialog, newer Adams/Car), which admrun does not run: the layout of its USER arguments, "
                 "input arrays, states and outputs is not publicly documented.  Write the tire as the "
                 "GFORCE/DIFF/ARRAY/STRING/REQUEST set of \"Defining Tires in Adams/Solver\" "
                 "(GFORCE ... USER(900, gforce, array), datasets/tire_rig/tire_rig.adm)",
                 tname, adm_stmt_id(st), routine ? "ROUTINE = " : "FUNCTION = USER(9xx, ...) ",
                 routine ? routine : "", routine ? " " : "");
        return -1;
    }
    return 0;
}

sti_set *sti_create(const adm_model *m, char *err, size_t errlen)
{
    err[0] = '\0';
    if (reject_gse_tire_statements(m, err, errlen)) return NULL;
    sti_set *s = calloc(1, sizeof *s);
    if (!s) goto oom;
    s->tire_of_gforce = malloc(sizeof(int) * (size_t)(m->ngforces + 1));
    s->tire_of_diff = malloc(sizeof(int) * (size_t)(m->ndiffs + 1));
    s->slot_of_diff = malloc(sizeof(int) * (size_t)(m->ndiffs + 1));
    s->tire = calloc((size_t)m->ngforces + 1, sizeof *s->tire);
    s->cache = calloc((size_t)m->ngforces + 1, sizeof *s->cache);
    if (!s->tire_of_gforce || !s->tire_of_diff || !s->slot_of_diff || !s->tire || !s->cache) goto oom;
    for (int k = 0; k < m->ngforces; k++) s->tire_of_gforce[k] = -1;
    for (int k = 0; k < m->ndiffs; k++) s->tire_of_diff[k] = s->slot_of_diff[k] = -1;
    double mass;
    adm_deck_units_si(m->deck, &s->force, &mass, &s->len, &s->time);
    for (int k = 0; k < m->ngforces; k++) {
        if (!sti_gforce_is_tire(m, k)) continue;
        sti_tire *t = &s->tire[s->n];
        if (build_tire(m, s, k, t, err, errlen)) {
            s->n++;                       /* free what this one loaded */
            sti_free(s);
            return NULL;
        }
        s->tire_of_gforce[k] = s->n;
        for (int e = 0; e < t->ndiff; e++) {
            s->tire_of_diff[t->diff[e]] = s->n;
            s->slot_of_diff[t->diff[e]] = e;
        }
        s->n++;
    }
    for (int k = 0; k < m->ndiffs; k++)
        if (sti_diff_is_tire(m, k) && s->tire_of_diff[k] < 0) {
            snprintf(err, errlen, "DIFF/%ld: FUNCTION = USER(900, ...) is a tire DIFF, but no tire GFORCE's "
                     "ARRAY names it", m->diffs[k].id);
            sti_free(s);
            return NULL;
        }
    if (sti_scaling_bind(m, s, err, errlen) || sti_user_array_bind(m, s, err, errlen)) {
        sti_free(s);
        return NULL;
    }
    for (int k = 0; k < m->nrequests; k++) {
        if (!sti_request_is_tire(m, k)) continue;
        double par[EXPR_USER_MAX_ARGS];
        int npar = 0;
        user_args(m->requests[k].user, par, &npar);
        int g = npar == 3 && par[2] == floor(par[2]) ? model_lookup(m, ADM_REF_GFORCE, (long)par[2]) : -1;
        int rt = npar == 3 ? (int)par[1] : 0;
        if (g < 0 || s->tire_of_gforce[g] < 0) {
            snprintf(err, errlen, "REQUEST/%ld: USER(902, reqtyp, tire): the third argument must be the id of "
                     "a tire GFORCE", m->requests[k].id);
            sti_free(s);
            return NULL;
        }
        if (par[1] != rt || rt < 1 || (rt > 11 && rt != 14)) {
            snprintf(err, errlen, "REQUEST/%ld: USER(902, %g, %g): REQTYP must be 1 to 11 or 14",
                     m->requests[k].id, par[1], par[2]);
            sti_free(s);
            return NULL;
        }
    }
    return s;
oom:
    snprintf(err, errlen, "out of memory");
    sti_free(s);
    return NULL;
}

/* ---- reloading after a STRING command ---------------------------------------------------- */

/* The text of the STRING an ARRAY entry names, spaces at the front skipped, or NULL. */
static const char *entry_text(const adm_model *m, const model_array *a, int entry)
{
    long sid;
    char scratch[160];   /* the message is not used: set-up already reported a bad entry */
    const char *t = array_string(m, a, entry, "", &sid, scratch, sizeof scratch);
    if (t) while (*t == ' ') t++;
    return t;
}

int sti_reload(sti_set *s, const adm_model *m, int *reset, char *err, size_t errlen)
{
    err[0] = '\0';
    int reloaded = 0;
    for (int t = 0; t < s->n; t++) {
        reset[t] = 0;
        sti_tire *old = &s->tire[t];
        int a = model_lookup(m, ADM_REF_ARRAY, old->array_id);
        if (a < 0) continue;
        const char *tire_file = entry_text(m, &m->arrays[a], 5);
        const char *road_file = entry_text(m, &m->arrays[a], 7);
        if (!tire_file || !road_file) continue;
        /* unchanged when both texts still find the files loaded (the path found is compared,
           so the same file written another way is not re-read) */
        char path[1024], tried[8000];
        int same_tire = is_word(tire_file, "RIGID_WHEEL") ? strcmp(old->tire_path, "RIGID_WHEEL") == 0
                        : !locate_file(m, tire_file, path, sizeof path, tried, sizeof tried)
                          && strcmp(path, old->tire_path) == 0;
        int same_road = is_word(road_file, "BEDPLATE") ? strcmp(old->road_path, "BEDPLATE") == 0
                        : !locate_file(m, road_file, path, sizeof path, tried, sizeof tried)
                          && strcmp(path, old->road_path) == 0;
        if (same_tire && same_road) continue;
        /* a fresh tire built from the changed strings; the old one is kept until it succeeded.
           build_tire checks the DIFFs are not named twice: this tire's entries cleared for it */
        sti_tire fresh;
        memset(&fresh, 0, sizeof fresh);
        for (int e = 0; e < old->ndiff; e++) s->tire_of_diff[old->diff[e]] = -1;
        int rc = build_tire(m, s, old->gforce, &fresh, err, errlen);
        for (int e = 0; e < old->ndiff; e++) s->tire_of_diff[old->diff[e]] = t;
        if (rc) {
            tire_instance_free(&fresh.inst);
            if (fresh.road_loaded) road_free(&fresh.road);
            return -1;
        }
        reset[t] = fresh.inst.ops != old->inst.ops;
        /* the distance travelled (REQTYP 14) goes on across the change of files */
        fresh.travelled = old->travelled;
        fresh.travelled_time = old->travelled_time;
        fresh.travelled_speed = old->travelled_speed;
        fresh.travelled_started = old->travelled_started;
        tire_instance_free(&old->inst);
        if (old->road_loaded) road_free(&old->road);
        *old = fresh;
        for (int e = 0; e < old->ndiff; e++) {   /* a model with more states: its extra DIFFs */
            s->tire_of_diff[old->diff[e]] = t;
            s->slot_of_diff[old->diff[e]] = e;
        }
        reloaded++;
    }
    /* a reloaded tire may have another model: its scaling factors are looked up again */
    if (reloaded > 0 && sti_scaling_bind(m, s, err, errlen)) return -1;
    /* a reloaded tire's model is fresh: its dataset SPLINE load curve is applied again */
    if (reloaded > 0 && sti_user_array_bind(m, s, err, errlen)) return -1;
    return reloaded;
}
