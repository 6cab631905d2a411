/* Element force measures and the call tables (see solver/dae_force_measure.h). */
#include "solver/dae_force_measure.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "solver/dae_expr.h"
#include "solver/force_contact.h"
#include "solver/rotation.h"
#include "solver/usersub.h"
#include "tire/sti.h"

#define NPROG 7   /* programs per applied element: SFORCE 1, VFORCE… 6 components (+ xyz) */

struct dae_force_tables {
    int napplied;
    dae_call_table *tab;       /* napplied * NPROG (p == NULL: no program there) */
    int uses_reactions;
};

/* ---- the applied-element sequence ---------------------------------------------------------- */

static int kind_count(const adm_model *m, dae_applied_kind kind)
{
    switch (kind) {
    case DAE_AF_SFORCE: return m->nsforces;
    case DAE_AF_SPDP: return m->nspringdampers;
    case DAE_AF_BUSH: return m->nbushings;
    case DAE_AF_FIELD: return m->nfields;
    case DAE_AF_BEAM: return m->nbeams;
    case DAE_AF_CONTACT: return m->ncontacts;
    case DAE_AF_VFORCE: return m->nvforces;
    case DAE_AF_VTORQ: return m->nvtorques;
    case DAE_AF_GFORCE: return m->ngforces;
    default: return 0;
    }
}

int dae_applied_count(const adm_model *m)
{
    int n = 0;
    for (int k = 0; k < DAE_AF_KIND_COUNT; k++) n += kind_count(m, (dae_applied_kind)k);
    return n;
}

void dae_applied_locate(const adm_model *m, int g, dae_applied_kind *kind, int *k)
{
    for (int s = 0; s < DAE_AF_KIND_COUNT; s++) {
        int n = kind_count(m, (dae_applied_kind)s);
        if (g < n) { *kind = (dae_applied_kind)s; *k = g; return; }
        g -= n;
    }
    *kind = DAE_AF_KIND_COUNT;
    *k = -1;
}

static int global_index(const adm_model *m, dae_applied_kind kind, int k)
{
    if (k < 0) return -1;
    int g = 0;
    for (int s = 0; s < (int)kind; s++) g += kind_count(m, (dae_applied_kind)s);
    return g + k;
}

static const model_vecforce *vec_element(const adm_model *m, dae_applied_kind kind, int k)
{
    if (kind == DAE_AF_VFORCE) return &m->vforces[k];
    if (kind == DAE_AF_VTORQ) return &m->vtorques[k];
    return &m->gforces[k];
}

void dae_applied_markers(const adm_model *m, int g, int *mi, int *mj)
{
    dae_applied_kind kind;
    int k;
    dae_applied_locate(m, g, &kind, &k);
    *mi = *mj = -1;
    switch (kind) {
    case DAE_AF_SFORCE: *mi = m->sforces[k].i; *mj = m->sforces[k].j; break;
    case DAE_AF_SPDP: *mi = m->springdampers[k].i; *mj = m->springdampers[k].j; break;
    case DAE_AF_BUSH: *mi = m->bushings[k].i; *mj = m->bushings[k].j; break;
    case DAE_AF_FIELD: *mi = m->fields[k].i; *mj = m->fields[k].j; break;
    case DAE_AF_BEAM: *mi = m->beams[k].i; *mj = m->beams[k].j; break;
    case DAE_AF_CONTACT: *mi = m->contacts[k].i; *mj = m->contacts[k].j; break;
    case DAE_AF_KIND_COUNT: break;
    default: *mi = vec_element(m, kind, k)->i; *mj = vec_element(m, kind, k)->jfloat; break;
    }
}

void dae_applied_name(const adm_model *m, int g, char *buf, size_t n)
{
    static const char *names[DAE_AF_KIND_COUNT] = { "SFORCE", "SPRINGDAMPER", "BUSHING", "FIELD",
                                                    "BEAM", "CONTACT", "VFORCE", "VTORQUE", "GFORCE" };
    dae_applied_kind kind;
    int k;
    dae_applied_locate(m, g, &kind, &k);
    long id = 0;
    switch (kind) {
    case DAE_AF_SFORCE: id = m->sforces[k].id; break;
    case DAE_AF_SPDP: id = m->springdampers[k].id; break;
    case DAE_AF_BUSH: id = m->bushings[k].id; break;
    case DAE_AF_FIELD: id = m->fields[k].id; break;
    case DAE_AF_BEAM: id = m->beams[k].id; break;
    case DAE_AF_CONTACT: id = m->contacts[k].id; break;
    case DAE_AF_KIND_COUNT: snprintf(buf, n, "force %d", g); return;
    default: id = vec_element(m, kind, k)->id; break;
    }
    snprintf(buf, n, "%s/%ld", names[kind], id);
}

int dae_applied_inactive(const adm_model *m, int g)
{
    dae_applied_kind kind;
    int k;
    dae_applied_locate(m, g, &kind, &k);
    switch (kind) {
    case DAE_AF_SFORCE: return m->sforces[k].inactive;
    case DAE_AF_SPDP: return m->springdampers[k].inactive;
    case DAE_AF_BUSH: return m->bushings[k].inactive;
    case DAE_AF_FIELD: return m->fields[k].inactive;
    case DAE_AF_BEAM: return m->beams[k].inactive;
    case DAE_AF_CONTACT: return m->contacts[k].inactive;
    case DAE_AF_KIND_COUNT: return 1;
    default: return vec_element(m, kind, k)->inactive;
    }
}

int dae_applied_programs(const adm_model *m, int g, const expr_program *out[NPROG])
{
    dae_applied_kind kind;
    int k;
    dae_applied_locate(m, g, &kind, &k);
    for (int q = 0; q < NPROG; q++) out[q] = NULL;
    if (kind == DAE_AF_SFORCE) {
        out[0] = m->sforces[k].fn;
        return 1;
    }
    if (kind == DAE_AF_VFORCE || kind == DAE_AF_VTORQ || kind == DAE_AF_GFORCE) {
        const model_vecforce *e = vec_element(m, kind, k);
        for (int c = 0; c < 6; c++) out[c] = e->comp[c];
        return 6;
    }
    return 0;
}

const dae_call_table *dae_applied_table(const dae_data *d, int g, int q)
{
    const struct dae_force_tables *ft = d->ftab;
    if (!ft || g < 0 || g >= ft->napplied || q < 0 || q >= NPROG) return NULL;
    const dae_call_table *t = &ft->tab[g * NPROG + q];
    return t->p ? t : NULL;
}

int dae_forces_use_reactions(const dae_data *d) { return d->ftab ? d->ftab->uses_reactions : 0; }

/* ---- resolving calls ------------------------------------------------------------------- */

int dae_is_force_measure(expr_fn fn)
{
    switch (fn) {
    case EXPR_FN_FX: case EXPR_FN_FY: case EXPR_FN_FZ: case EXPR_FN_FM:
    case EXPR_FN_TX: case EXPR_FN_TY: case EXPR_FN_TZ: case EXPR_FN_TM:
    case EXPR_FN_JOINT: case EXPR_FN_JPRIM: case EXPR_FN_MOTION:
    case EXPR_FN_SFORCE: case EXPR_FN_SPDP: case EXPR_FN_BUSH: case EXPR_FN_FIELD: case EXPR_FN_BEAM:
    case EXPR_FN_CONTACT:
    case EXPR_FN_VFORCE: case EXPR_FN_VTORQ: case EXPR_FN_GFORCE:
        return 1;
    default: return 0;
    }
}

static int is_net_force(expr_fn fn)
{
    return fn == EXPR_FN_FX || fn == EXPR_FN_FY || fn == EXPR_FN_FZ || fn == EXPR_FN_FM
        || fn == EXPR_FN_TX || fn == EXPR_FN_TY || fn == EXPR_FN_TZ || fn == EXPR_FN_TM;
}

/* Constraint index (into d->con) of a JOINT, JPRIM or MOTION by model index, or -1. */
static int con_of(const dae_data *d, dae_con_kind kind, int index)
{
    if (index < 0) return -1;
    if (kind == DAE_CON_JOINT) return d->joint_con[index];
    if (kind == DAE_CON_JPRIM) return d->jprim_con[index];
    return d->motion_con[index];
}

int dae_resolve_element(const dae_data *d, const expr_model_call *c)
{
    const adm_model *m = d->m;
    long id = c->arg[0];
    switch (c->fn) {
    case EXPR_FN_JOINT: return con_of(d, DAE_CON_JOINT, model_lookup(m, ADM_REF_JOINT, id));
    case EXPR_FN_JPRIM: return con_of(d, DAE_CON_JPRIM, model_lookup(m, ADM_REF_JPRIM, id));
    case EXPR_FN_MOTION: return con_of(d, DAE_CON_MOTION, model_lookup(m, ADM_REF_MOTION, id));
    case EXPR_FN_SFORCE: return global_index(m, DAE_AF_SFORCE, model_lookup(m, ADM_REF_SFORCE, id));
    case EXPR_FN_SPDP: return global_index(m, DAE_AF_SPDP, model_lookup(m, ADM_REF_SPRINGDAMPER, id));
    case EXPR_FN_BUSH: return global_index(m, DAE_AF_BUSH, model_lookup(m, ADM_REF_BUSHING, id));
    case EXPR_FN_FIELD: return global_index(m, DAE_AF_FIELD, model_lookup(m, ADM_REF_FIELD, id));
    case EXPR_FN_BEAM: return global_index(m, DAE_AF_BEAM, model_lookup(m, ADM_REF_BEAM, id));
    case EXPR_FN_CONTACT: return global_index(m, DAE_AF_CONTACT, model_lookup(m, ADM_REF_CONTACT, id));
    case EXPR_FN_VFORCE: return global_index(m, DAE_AF_VFORCE, model_lookup(m, ADM_REF_VFORCE, id));
    case EXPR_FN_VTORQ: return global_index(m, DAE_AF_VTORQ, model_lookup(m, ADM_REF_VTORQUE, id));
    case EXPR_FN_GFORCE: return global_index(m, DAE_AF_GFORCE, model_lookup(m, ADM_REF_GFORCE, id));
    default: return -1;
    }
}

int dae_call_table_build(const dae_data *d, const expr_program *p, dae_call_table *out)
{
    memset(out, 0, sizeof *out);
    if (!p) return 0;
    int n = expr_program_call_count(p);
    const expr_model_call *calls = expr_program_calls(p);
    out->p = p;
    out->ncalls = n;
    out->calls = calloc((size_t)(n > 0 ? n : 1), sizeof *out->calls);
    if (!out->calls) return -1;
    for (int s = 0; s < n; s++) {
        const expr_model_call *c = &calls[s];
        dae_call_index *ix = &out->calls[c->slot >= 0 && c->slot < n ? c->slot : s];
        for (int a = 0; a < EXPR_CALL_MAX_ARGS; a++)
            ix->marker[a] = c->arg[a] > 0 ? model_lookup(d->m, ADM_REF_MARKER, c->arg[a]) : -1;
        ix->elem = dae_resolve_element(d, c);
    }
    return 0;
}

void dae_call_table_free(dae_call_table *t)
{
    free(t->calls);
    memset(t, 0, sizeof *t);
}

/* ---- dependencies ---------------------------------------------------------------------- */

/* Whether an element acting between markers (ei, ej) contributes to FX…TM(i, j): (i, j) or
   (j, i) for j given; j omitted: the action-only elements on i.  *jflag: the side that is i. */
static int acts_between(int ei, int ej, int has_reaction, int i, int j, int *jflag)
{
    if (j < 0) {
        if (!has_reaction && ei == i) { *jflag = 0; return 1; }
        return 0;
    }
    if (ei == i && ej == j) { *jflag = 0; return 1; }
    if (has_reaction && ei == j && ej == i) { *jflag = 1; return 1; }
    return 0;
}

static int applied_has_reaction(const adm_model *m, int g)
{
    dae_applied_kind kind;
    int k;
    dae_applied_locate(m, g, &kind, &k);
    if (kind == DAE_AF_SFORCE) return !m->sforces[k].actiononly;
    int mi, mj;
    dae_applied_markers(m, g, &mi, &mj);
    return mj >= 0;
}

static void con_markers(const dae_data *d, int ci, int *mi, int *mj)
{
    const dae_con *c = &d->con[ci];
    const adm_model *m = d->m;
    *mi = *mj = -1;
    if (c->kind == DAE_CON_JOINT) { *mi = m->joints[c->index].i; *mj = m->joints[c->index].j; }
    else if (c->kind == DAE_CON_JPRIM) { *mi = m->jprims[c->index].i; *mj = m->jprims[c->index].j; }
    else if (c->kind == DAE_CON_MOTION) { *mi = m->motions[c->index].i; *mj = m->motions[c->index].j; }
}

int dae_applied_dependencies(const dae_data *d, int g, dae_dep_fn fn, void *ctx)
{
    const adm_model *m = d->m;
    const expr_program *progs[NPROG];
    dae_applied_programs(m, g, progs);
    int na = dae_applied_count(m);
    for (int q = 0; q < NPROG; q++) {
        if (!progs[q]) continue;
        /* the table, unless a command replaced the function since it was built */
        const dae_call_table *t = dae_applied_table(d, g, q);
        if (t && t->p != progs[q]) t = NULL;
        const expr_model_call *calls = expr_program_calls(progs[q]);
        int ncalls = expr_program_call_count(progs[q]);
        for (int s = 0; s < ncalls; s++) {
            const expr_model_call *c = &calls[s];
            dae_call_index one;
            if (!t) {
                for (int a = 0; a < EXPR_CALL_MAX_ARGS; a++)
                    one.marker[a] = c->arg[a] > 0 ? model_lookup(m, ADM_REF_MARKER, c->arg[a]) : -1;
                one.elem = dae_resolve_element(d, c);
            }
            const dae_call_index *ix = t ? &t->calls[c->slot] : &one;
            int st = 0;
            if (is_net_force(c->fn)) {
                int i = ix->marker[0], j = c->nargs > 1 ? ix->marker[1] : -1, jf;
                for (int ci = 0; ci < d->ncon && !st; ci++) {
                    int a, b;
                    con_markers(d, ci, &a, &b);
                    if (acts_between(a, b, 1, i, j, &jf)) st = fn(ctx, -(ci + 1));
                }
                for (int h = 0; h < na && !st; h++) {
                    int a, b;
                    dae_applied_markers(m, h, &a, &b);
                    if (acts_between(a, b, applied_has_reaction(m, h), i, j, &jf)) st = fn(ctx, h);
                }
            } else if (dae_is_force_measure(c->fn) && ix->elem >= 0) {
                int con = c->fn == EXPR_FN_JOINT || c->fn == EXPR_FN_JPRIM || c->fn == EXPR_FN_MOTION;
                st = fn(ctx, con ? -(ix->elem + 1) : ix->elem);
            }
            if (st) return st;
        }
    }
    return 0;
}

/* ---- set-up ---------------------------------------------------------------------------- */

typedef struct cycle_search {
    const dae_data *d;
    unsigned char *state;   /* 0 new, 1 on the path, 2 done */
    int *path, npath;
    int found;              /* the element that closes the loop, or -1 */
} cycle_search;

static int visit(cycle_search *cs, int g);

static int visit_dep(void *ctx, int dep)
{
    cycle_search *cs = ctx;
    if (dep < 0) return 0;                    /* reactions come from λ: no evaluation loop */
    return visit(cs, dep);
}

static int visit(cycle_search *cs, int g)
{
    if (cs->state[g] == 2) return 0;
    if (cs->state[g] == 1) { cs->found = g; return 1; }
    cs->state[g] = 1;
    cs->path[cs->npath++] = g;
    if (dae_applied_dependencies(cs->d, g, visit_dep, cs)) return 1;
    cs->npath--;
    cs->state[g] = 2;
    return 0;
}

static int note_reaction(void *ctx, int dep)
{
    if (dep < 0) *(int *)ctx = 1;
    return 0;
}

int dae_force_tables_create(dae_data *d, char *err, size_t errlen)
{
    const adm_model *m = d->m;
    int na = dae_applied_count(m);
    struct dae_force_tables *ft = calloc(1, sizeof *ft);
    if (!ft) { snprintf(err, errlen, "out of memory"); return -1; }
    d->ftab = ft;
    ft->napplied = na;
    ft->tab = calloc((size_t)(na > 0 ? na : 1) * NPROG, sizeof *ft->tab);
    if (!ft->tab) { snprintf(err, errlen, "out of memory"); return -1; }
    for (int g = 0; g < na; g++) {
        const expr_program *progs[NPROG];
        dae_applied_programs(m, g, progs);
        for (int q = 0; q < NPROG; q++)
            if (progs[q] && dae_call_table_build(d, progs[q], &ft->tab[g * NPROG + q])) {
                snprintf(err, errlen, "out of memory");
                return -1;
            }
    }
    for (int g = 0; g < na; g++) dae_applied_dependencies(d, g, note_reaction, &ft->uses_reactions);

    /* an element whose force needs its own force: refused, the loop named */
    cycle_search cs = { d, calloc((size_t)(na > 0 ? na : 1), 1), malloc(sizeof(int) * (size_t)(na + 1)), 0, -1 };
    if (!cs.state || !cs.path) {
        free(cs.state); free(cs.path);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    int rc = 0;
    for (int g = 0; g < na && !rc; g++) {
        if (!visit(&cs, g)) continue;
        char name[64];
        dae_applied_name(m, cs.found, name, sizeof name);
        size_t used = (size_t)snprintf(err, errlen, "%s: its force depends on itself", name);
        int start = 0;
        while (start < cs.npath && cs.path[start] != cs.found) start++;
        if (cs.npath - start > 1) {
            used += (size_t)snprintf(err + used, used < errlen ? errlen - used : 0, " (through");
            for (int p = start + 1; p < cs.npath && used < errlen; p++) {
                dae_applied_name(m, cs.path[p], name, sizeof name);
                used += (size_t)snprintf(err + used, errlen - used, " %s", name);
            }
            if (used < errlen) snprintf(err + used, errlen - used, ")");
        }
        rc = -1;
    }
    free(cs.state);
    free(cs.path);
    return rc;
}

void dae_force_tables_free(dae_data *d)
{
    struct dae_force_tables *ft = d->ftab;
    if (!ft) return;
    if (ft->tab)
        for (int k = 0; k < ft->napplied * NPROG; k++) dae_call_table_free(&ft->tab[k]);
    free(ft->tab);
    free(ft);
    d->ftab = NULL;
}

/* ---- evaluation ------------------------------------------------------------------------ */

static int eval_program(const dae_data *d, const double *y, int g, int q, int depth, double *out)
{
    const expr_program *progs[NPROG];
    dae_applied_programs(d->m, g, progs);
    if (!progs[q]) { *out = 0.0; return 0; }
    /* the set-up table while the function is the one it was built for; a function replaced
       by a command (FUNCTION= in an .acf) is evaluated with its ids looked up */
    const dae_call_table *t = dae_applied_table(d, g, q);
    int st = dae_eval_expression_with(d, y, progs[q], t && t->p == progs[q] ? t : NULL, depth + 1, out);
    if (st == EXPR_OK) return 0;
    if (!d->err[0]) {
        char name[64];
        dae_applied_name(d->m, g, name, sizeof name);
        snprintf(((dae_data *)d)->err, sizeof d->err, "%s: expression failed at time %.9g: %s", name,
                 d->t, expr_status_text(st));
    }
    return 1;
}

int dae_applied_force(const dae_data *d, const double *y, int g, int depth, force_pair *fp)
{
    static const int vec_kinds[3] = { FORCE_VFORCE, FORCE_VTORQUE, FORCE_GFORCE };
    const adm_model *m = d->m;
    dae_applied_kind kind;
    int k;
    dae_applied_locate(m, g, &kind, &k);
    measure_marker mi, mj, mr;
    memset(fp, 0, sizeof *fp);
    if (dae_applied_inactive(m, g)) return 0;   /* deactivated: no force, measures read 0 */
    switch (kind) {
    case DAE_AF_SFORCE: {
        const model_sforce *e = &m->sforces[k];
        double value;
        /* a USER force calls its routine (solver/usersub.h), which sets the current-call
           context: the only place the stage is written through, hence the cast */
        int user = usersub_sforce((dae_data *)d, k, &value);   /* 1: not a USER force */
        if (user < 0) return -1;
        if (user > 0 && eval_program(d, y, g, 0, depth, &value)) return 1;
        dae_marker_kinematics(d, e->i, &mi);
        dae_marker_kinematics(d, e->j, &mj);
        force_sforce(e, &mi, &mj, value, fp);
        return 0;
    }
    case DAE_AF_SPDP: {
        const model_springdamper *e = &m->springdampers[k];
        dae_marker_kinematics(d, e->i, &mi);
        dae_marker_kinematics(d, e->j, &mj);
        double az = 0.0;
        if (e->rotational) {
            double ax[3];
            measure_rot_axes(&mi, &mj, ax);
            az = measure_angle_continue(&d->sd_angle[k], ax[2]);
        }
        force_springdamper(e, &mi, &mj, az, fp);
        return 0;
    }
    case DAE_AF_BUSH:
        dae_marker_kinematics(d, m->bushings[k].i, &mi);
        dae_marker_kinematics(d, m->bushings[k].j, &mj);
        force_bushing(&m->bushings[k], &mi, &mj, fp);
        return 0;
    case DAE_AF_FIELD:
        dae_marker_kinematics(d, m->fields[k].i, &mi);
        dae_marker_kinematics(d, m->fields[k].j, &mj);
        force_field(&m->fields[k], &mi, &mj, fp);
        return 0;
    case DAE_AF_BEAM:
        dae_marker_kinematics(d, m->beams[k].i, &mi);
        dae_marker_kinematics(d, m->beams[k].j, &mj);
        force_beam(&m->beams[k], &mi, &mj, fp);
        return 0;
    case DAE_AF_CONTACT:
        /* friction is velocity-based (force_contact.c): it vanishes at rest, so statics need
           no DYNAMICS_ONLY switch */
        dae_marker_kinematics(d, m->contacts[k].i, &mi);
        dae_marker_kinematics(d, m->contacts[k].j, &mj);
        force_contact(&m->contacts[k], &mi, &mj, 1, fp);
        return 0;
    case DAE_AF_VFORCE:
    case DAE_AF_VTORQ:
    case DAE_AF_GFORCE: {
        const model_vecforce *e = vec_element(m, kind, k);
        if (kind == DAE_AF_GFORCE && e->user && d->tires && sti_gforce_eval(d, y, k, fp) == 0)
            return 0;                                   /* STI tire (tire/sti.h) */
        double comp[6];
        int user = usersub_vecforce((dae_data *)d, vec_kinds[kind - DAE_AF_VFORCE], k, comp);
        if (user < 0) return -1;                           /* 1 above: not a USER force */
        for (int c = 0; c < 6 && user > 0; c++)
            if (eval_program(d, y, g, c, depth, &comp[c])) return 1;
        dae_marker_kinematics(d, e->i, &mi);
        if (e->rm >= 0) dae_marker_kinematics(d, e->rm, &mr);
        force_vecforce(e, vec_kinds[kind - DAE_AF_VFORCE], &mi, e->rm >= 0 ? &mr : NULL, comp, fp);
        return 0;
    }
    default: return 1;
    }
}

/* Force (0..2) and torque about the marker (3..5) of applied element g on its side jflag,
   ground axes. */
static int applied_at_marker(const dae_data *d, const double *y, int g, int jflag, int depth, double ft[6])
{
    force_pair fp;
    if (dae_applied_force(d, y, g, depth, &fp)) return 1;
    int mi, mj;
    dae_applied_markers(d->m, g, &mi, &mj);
    measure_marker pi, pj;
    dae_marker_kinematics(d, mi, &pi);
    dae_marker_kinematics(d, mj, &pj);
    dae_applied_kind kind;
    int k;
    dae_applied_locate(d->m, g, &kind, &k);
    /* VFORCE…: the reaction acts at the JFLOAT, which sits on I (force.h) */
    const double *point_i = pi.r, *point_j = kind >= DAE_AF_VFORCE ? pi.r : pj.r;
    if (kind == DAE_AF_CONTACT) {
        /* CONTACT(id, jflag, …): the torque about the centre of mass of the I or J body (the
           Adams-compatible definition MotionSolve documents for its CONTACT function) */
        point_i = d->pose[d->m->markers[mi].body].x;
        point_j = d->pose[d->m->markers[mj].body].x;
    }
    for (int c = 0; c < 6; c++)
        ft[c] = force_component(&fp, jflag, c < 3 ? 2 + c : 3 + c, NULL, point_i, point_j);
    return 0;
}

int dae_applied_reaction(const dae_data *d, const double *y, int g, int jflag, double ft[6])
{
    return applied_at_marker(d, y, g, jflag, 0, ft);
}

int dae_applied_between(const dae_data *d, const double *y, int i, int j, int depth, double ft[6])
{
    int na = dae_applied_count(d->m), jf;
    for (int g = 0; g < na; g++) {
        int a, b;
        dae_applied_markers(d->m, g, &a, &b);
        if (!acts_between(a, b, applied_has_reaction(d->m, g), i, j, &jf)) continue;
        double r[6];
        if (applied_at_marker(d, y, g, jf, depth, r)) return 1;
        for (int c = 0; c < 6; c++) ft[c] += r[c];
    }
    return 0;
}

static double component(const double ft[6], long comp, int rm_given, const measure_marker *rm)
{
    double v[6];
    if (rm_given) {
        mat3_tvec(rm->A, ft, v);
        mat3_tvec(rm->A, ft + 3, v + 3);
    } else {
        memcpy(v, ft, sizeof v);
    }
    if (comp == 1) return vec3_norm(v);
    if (comp == 5) return vec3_norm(v + 3);
    return v[comp < 5 ? comp - 2 : comp - 3];
}

int dae_force_measure_call(const dae_data *d, const double *y, const expr_model_call *call,
                           const dae_call_index *ix, int depth, double *out)
{
    *out = 0.0;
    if (depth > dae_applied_count(d->m) + 1) return 1;   /* a loop that escaped the set-up check */
    /* FX…TM scan the constraints and applied elements for those between their markers: linear
       in the model size per call, no search, no allocation */
    double ft[6] = { 0, 0, 0, 0, 0, 0 };
    if (is_net_force(call->fn)) {
        /* FX…TM(i [, j [, k]]): every element between i and j, torques about i */
        int i = ix->marker[0];
        int j = call->nargs > 1 ? ix->marker[1] : -1;
        int k = call->nargs > 2 ? ix->marker[2] : -1;
        if (i < 0) return 1;
        if ((call->nargs > 1 && call->arg[1] > 0 && j < 0) || (call->nargs > 2 && call->arg[2] > 0 && k < 0))
            return 1;
        measure_marker pi;
        dae_marker_kinematics(d, i, &pi);
        int jf;
        for (int ci = 0; ci < d->ncon; ci++) {
            int a, b;
            con_markers(d, ci, &a, &b);
            if (!acts_between(a, b, 1, i, j, &jf)) continue;
            if (!y) return 1;
            double r[6];
            dae_con_reaction(d, y, ci, jf, -1, r);
            for (int c = 0; c < 6; c++) ft[c] += r[c];
        }
        if (dae_applied_between(d, y, i, j, depth, ft)) return 1;
        measure_marker K;
        if (k >= 0) dae_marker_kinematics(d, k, &K);
        static const long comp_of[8] = { 2, 3, 4, 1, 6, 7, 8, 5 };   /* FX FY FZ FM TX TY TZ TM */
        int which = (int)(call->fn - EXPR_FN_FX);
        *out = component(ft, comp_of[which], k >= 0, &K);
        return 0;
    }
    long comp = call->arg[2];
    int jflag = call->arg[1] ? 1 : 0;
    int rm = ix->marker[3];
    if (ix->elem < 0 || comp < 1 || comp > 8 || (call->arg[3] > 0 && rm < 0)) return 1;
    if (call->fn == EXPR_FN_JOINT || call->fn == EXPR_FN_JPRIM || call->fn == EXPR_FN_MOTION) {
        if (!y) return 1;
        dae_con_reaction(d, y, ix->elem, jflag, -1, ft);
    } else if (applied_at_marker(d, y, ix->elem, jflag, depth, ft)) {
        return 1;
    }
    measure_marker R;
    if (rm >= 0) dae_marker_kinematics(d, rm, &R);
    *out = component(ft, comp, rm >= 0, &R);
    return 0;
}
