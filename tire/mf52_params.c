/* Reading PAC2002 / MF 5.x / PAC-TIME property files into mf52_params (see mf52_params.h). */
#include "tire/mf52_params.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct param_entry {
    const char *name;
    const char *block;
    double def;
    const char *dims;
} param_entry;

/* The one table of parameters and defaults.  Defaults other than 0, and why:
 *  - scaling factors L* = 1: the seed ("User Scaling Factors": "The default value of these
 *    factors is 1");
 *  - PKY4 = 2: PAC2002's cornering-stiffness law has the constant 2 where PAC-TIME has PKY4
 *    (seed PAC2002 eq. 39 vs PAC-TIME eq. 38), so a PAC-TIME file without PKY4 is PAC2002's law;
 *  - validity ranges: an absent [*_RANGE] key means "no limit" (+-1e300), FZMIN 0; a zero
 *    default would clamp every slip to 0. */
#define MF52_TABLE_ENTRY_(name, block, def, dims) {#name, block, def, dims},
static const param_entry param_table[MF52_NPARAMS] = {MF52_PARAMETER_TABLE(MF52_TABLE_ENTRY_)};
#undef MF52_TABLE_ENTRY_

/* Coefficients that make a tire behave differently to the left and to the right at zero slip
 * (conicity, ply-steer and the odd parts of the shape): under the mirror (alpha, gamma) ->
 * (-alpha, -gamma) every equation term with one of these changes sign relative to the rest.
 * Derived term by term from the MF 5.2 equations (even shifts of odd outputs, odd terms of
 * curvature/trail factors that must be even); the same list as Chrono's ChPac02Tire mirroring.
 * TYRESIDE = 'SYMMETRIC' sets them to zero.  PAC-TIME's Bt has QBZ4 on gamma_z^2 (even), so
 * there QBZ4 is not asymmetric and stays. */
static const mf52_param_id asymmetric_params[] = {
    MF52_RHX1, MF52_QSX1, MF52_PEY3, MF52_PHY1, MF52_PHY2, MF52_PVY1, MF52_PVY2, MF52_RBY3,
    MF52_RVY1, MF52_RVY2, MF52_QBZ4, MF52_QDZ3, MF52_QDZ6, MF52_QDZ7, MF52_QEZ4, MF52_QHZ1,
    MF52_QHZ2, MF52_SSZ1};

/* The combined-slip coefficients.  When a file gives none of them the friction ellipse is used
 * (seed: "If no coefficients are supplied, the so-called friction ellipse is used"). */
static const mf52_param_id combined_params[] = {
    MF52_RBX1, MF52_RBX2, MF52_RCX1, MF52_REX1, MF52_REX2, MF52_RHX1, MF52_RBY1,
    MF52_RBY2, MF52_RBY3, MF52_RCY1, MF52_REY1, MF52_REY2, MF52_RHY1, MF52_RHY2,
    MF52_RVY1, MF52_RVY2, MF52_RVY3, MF52_RVY4, MF52_RVY5, MF52_RVY6};

/* Keys only MF-Tyre 6.x equations read (the table's tail from INFLPRES to PFZ1). */
static int mf6_only(mf52_param_id id) { return id >= MF52_INFLPRES && id < MF52_PCY2; }

/* Keys only PAC MC reads (the table's last entries, from PCY2 on). */
static int pacmc_only(mf52_param_id id) { return id >= MF52_PCY2; }

/* Which keys a PAC MC file's equations (tire/pacmc_forces.c) read: its own, the MF 6.x camber
 * terms it shares (PKY4-7, PEY5, RBX3, RBY4, QDZ10, QDZ11), and the MF 5.2 keys except those
 * its equations replace (SHx comes from the rolling resistance, SHy is PHY1 alone, no SVy, no
 * QBZ10 in Br, no speed terms in the vertical model). */
static int pacmc_used(mf52_param_id id)
{
    if (pacmc_only(id)) return 1;
    switch (id) {
    case MF52_PKY4: case MF52_PKY5: case MF52_PKY6: case MF52_PKY7: case MF52_PEY5:
    case MF52_RBX3: case MF52_RBY4: case MF52_QDZ10: case MF52_QDZ11:
        return 1;
    case MF52_PHX1: case MF52_PHX2: case MF52_LHX: case MF52_PHY2: case MF52_PHY3:
    case MF52_PVY1: case MF52_PVY2: case MF52_PVY3: case MF52_PVY4: case MF52_LVY:
    case MF52_QBZ10: case MF52_QV1: case MF52_QV2:
        return 0;
    default:
        return !mf6_only(id);
    }
}

/* PAC2002 / MF 5.x names an MF 6.x file has no use for: its camber enters through PKY6-7,
 * LKYC, LKZC (no PHY3, LGA*, LKC) and its vertical keys are spelt Q_V1, Q_FZ2, Q_FCX, ...
 * (mf52_vertical.c reads those). */
static int mf5_only(mf52_param_id id)
{
    switch (id) {
    case MF52_PHY3: case MF52_LGAX: case MF52_LGAY: case MF52_LGAZ: case MF52_LKC:
    case MF52_QV1: case MF52_QV2: case MF52_QFZ1: case MF52_QFZ2: case MF52_QFCX1:
    case MF52_QFCY1: case MF52_QFCG1:
        return 1;
    default:
        return 0;
    }
}

int mf52_param_used(const mf52_params *p, mf52_param_id id)
{
    if (p->pacmc) return pacmc_used(id);
    if (pacmc_only(id)) return 0;
    if (mf6_only(id)) return p->mf6;
    if (p->mf6 && mf5_only(id)) return 0;
    if (id == MF52_PKY4 || id == MF52_PKY5 || id == MF52_PKY6)
        return p->format == MF52_FORMAT_PACTIME || p->mf6;
    return 1;
}

const char *mf52_param_name(mf52_param_id id) { return param_table[id].name; }
const char *mf52_param_block(mf52_param_id id) { return param_table[id].block; }
double mf52_param_default(mf52_param_id id) { return param_table[id].def; }

int mf52_param_find(const char *name)
{
    for (int i = 0; i < MF52_NPARAMS; i++)
        if (teim_name_eq(name, param_table[i].name)) return i;
    return -1;
}

const char *mf52_format_name(mf52_format f)
{
    switch (f) {
    case MF52_FORMAT_PAC2002: return "PAC2002";
    case MF52_FORMAT_MF05: return "MF_05";
    case MF52_FORMAT_USER_MF5: return "USER (MF-Tyre 5.x)";
    case MF52_FORMAT_PACTIME: return "PAC-TIME";
    case MF52_FORMAT_USER_MF6: return "USER (MF-Tyre 6.x)";
    case MF52_FORMAT_PACMC: return "PAC_MC";
    }
    return "?";
}

const char *mf52_tyreside_name(mf52_tyreside s)
{
    switch (s) {
    case MF52_TYRESIDE_ABSENT: return "absent";
    case MF52_TYRESIDE_UNKNOWN: return "UNKNOWN";
    case MF52_TYRESIDE_LEFT: return "LEFT";
    case MF52_TYRESIDE_RIGHT: return "RIGHT";
    case MF52_TYRESIDE_SYMMETRIC: return "SYMMETRIC";
    }
    return "?";
}

/* A location naming only the file.  Diagnostics must point at the caller's file-name string
 * (teim_file.name is freed with the file), which every block location carries. */
static src_loc file_loc(const teim_file *f)
{
    src_loc loc = {f->nblocks > 0 ? f->blocks[0].loc.file : f->name, 0, 0};
    return loc;
}

/* The key in its documented block, else in any block (files move keys around, e.g. the
 * singular [LATERAL_COEFFICIENT] of pitfall 17.9).  *where gets the block it was found in. */
static const teim_key *find_param_key(const teim_file *f, const param_entry *e,
                                      const teim_block **where)
{
    const teim_block *b = teim_find_block(f, e->block);
    const teim_key *k = teim_find_key(b, e->name);
    if (k) {
        *where = b;
        return k;
    }
    for (int i = 0; i < f->nblocks; i++) {
        k = teim_find_key(&f->blocks[i], e->name);
        if (k) {
            *where = &f->blocks[i];
            return k;
        }
    }
    *where = NULL;
    return NULL;
}

static int read_format(const teim_file *f, mf52_params *p, diag_list *d)
{
    const teim_block *model = teim_find_block(f, "MODEL");
    const teim_key *fmt = teim_find_key(model, "PROPERTY_FILE_FORMAT");
    if (!model) {
        diag_error(d, file_loc(f), "no [MODEL] block: cannot tell the tire model (PROPERTY_FILE_FORMAT)");
        return 0;
    }
    if (!fmt) {
        diag_error(d, model->loc, "[MODEL] has no key PROPERTY_FILE_FORMAT");
        return 0;
    }
    const teim_key *ft = teim_find_key(model, "FITTYP");
    p->fittyp = 0;
    if (ft) {
        if (!ft->value.is_number || ft->value.number != floor(ft->value.number)) {
            diag_error(d, ft->value.loc, "[MODEL] FITTYP: expected an integer, found '%.40s'",
                       ft->value.text);
            return 0;
        }
        p->fittyp = (int)ft->value.number;
    }
    const char *text = fmt->value.text;
    if (teim_name_eq(text, "PAC2002")) {
        p->format = MF52_FORMAT_PAC2002;
    } else if (teim_name_eq(text, "MF_05")) {
        p->format = MF52_FORMAT_MF05;
    } else if (teim_name_eq(text, "PAC-TIME")) {
        p->format = MF52_FORMAT_PACTIME;
    } else if (teim_name_eq(text, "PAC_MC") || teim_name_eq(text, "PAC-MC")) {
        p->format = MF52_FORMAT_PACMC; /* the FITTYP of MF-MCTyre files is not checked */
        p->pacmc = 1;
        return 1;
    } else if (teim_name_eq(text, "USER")) {
        int mf5 = p->fittyp == 5 || p->fittyp == 6 || p->fittyp == 21;
        int mf6 = p->fittyp == 61 || p->fittyp == 62;
        if (!mf5 && !mf6) {
            diag_error(d, ft ? ft->value.loc : fmt->value.loc,
                       "[MODEL] %s: 'USER' files are read as MF-Tyre 5.x (FITTYP 5, 6, 21) or "
                       "6.x (FITTYP 61, 62); this file has %s%d",
                       ft ? "FITTYP" : "PROPERTY_FILE_FORMAT",
                       ft ? "FITTYP = " : "no FITTYP, ", p->fittyp);
            return 0;
        }
        p->format = mf6 ? MF52_FORMAT_USER_MF6 : MF52_FORMAT_USER_MF5;
        p->mf6 = mf6;
    } else {
        diag_error(d, fmt->value.loc,
                   "[MODEL] PROPERTY_FILE_FORMAT: '%.40s' is not a PAC2002 / MF 5.x / PAC-TIME "
                   "format (expected 'PAC2002', 'MF_05', 'PAC-TIME' or 'USER' with FITTYP 5, 6, 21)",
                   text);
        return 0;
    }
    if (p->fittyp != 0 && p->fittyp != 5 && p->fittyp != 6 && p->fittyp != 21 && !p->mf6) {
        diag_error(d, ft->value.loc,
                   "[MODEL] FITTYP: %d is not an MF-Tyre 5.x fit (5, 6 or 21)%s", p->fittyp,
                   p->fittyp == 61 || p->fittyp == 62
                       ? "; MF 6.x files (61, 62) need PROPERTY_FILE_FORMAT = 'USER'" : "");
        return 0;
    }
    return 1;
}

static int read_tyreside(const teim_file *f, mf52_params *p, diag_list *d)
{
    const teim_key *k = teim_find_key(teim_find_block(f, "MODEL"), "TYRESIDE");
    if (!k) k = teim_find_key(teim_find_block(f, "MODEL"), "TIRESIDE"); /* seed spells both */
    if (!k) {
        p->tyreside = MF52_TYRESIDE_ABSENT;
        return 1;
    }
    const char *s = k->value.text;
    if (teim_name_eq(s, "LEFT")) p->tyreside = MF52_TYRESIDE_LEFT;
    else if (teim_name_eq(s, "RIGHT")) p->tyreside = MF52_TYRESIDE_RIGHT;
    else if (teim_name_eq(s, "SYMMETRIC")) p->tyreside = MF52_TYRESIDE_SYMMETRIC;
    else if (teim_name_eq(s, "UNKNOWN")) p->tyreside = MF52_TYRESIDE_UNKNOWN;
    else {
        diag_error(d, k->value.loc,
                   "[MODEL] %s: '%.40s' is not LEFT, RIGHT, SYMMETRIC or UNKNOWN", k->name, s);
        return 0;
    }
    return 1;
}

static int read_use_mode(const teim_file *f, mf52_params *p, diag_list *d)
{
    const teim_block *model = teim_find_block(f, "MODEL");
    const teim_key *k = teim_find_key(model, "USE_MODE");
    if (!k) {
        /* Not in the seed's defaults; 0 would silently give a tire without forces, so the
         * complete steady-state model (combined slip) is assumed and said. */
        p->use_mode = 4;
        p->use_mode_defaulted = 1;
        diag_warning(d, model ? model->loc : file_loc(f),
                     "[MODEL] has no USE_MODE; using 4 (combined slip, steady state)");
        return 1;
    }
    double u = k->value.number;
    if (!k->value.is_number || u != floor(u)) {
        diag_error(d, k->value.loc, "[MODEL] USE_MODE: expected an integer, found '%.40s'",
                   k->value.text);
        return 0;
    }
    int mode = (int)u, a = mode < 0 ? -mode : mode;
    if (p->mf6 && a >= 100 && a < 600) {
        /* TNO MF-Tyre 6.x: the hundreds digit picks MF-Tyre's own road contact (1 smooth road,
         * 2 motorcycle cross-section, 4 2D road, 5 3D road).  Here the contact is the STI's, so
         * only the units and tens digits are kept. */
        diag_warning(d, k->value.loc,
                     "[MODEL] USE_MODE %d: the hundreds digit (MF-Tyre's road contact method) is "
                     "not used; the contact is admrun's, evaluated as USE_MODE %d", mode,
                     (mode < 0 ? -1 : 1) * (a % 100));
        a %= 100;
        mode = mode < 0 ? -a : a;
    }
    if (a % 10 > 5 || a > 25) {
        diag_error(d, k->value.loc,
                   "[MODEL] USE_MODE: %d is not a PAC2002 use mode (0-5, +10 or +20 transient, "
                   "negative = mirrored)", mode);
        return 0;
    }
    p->use_mode = mode;
    if (a % 10 == 5 && p->format == MF52_FORMAT_PACTIME)
        diag_warning(d, k->value.loc,
                     "[MODEL] USE_MODE %d: turn slip is not modelled for PAC-TIME; evaluated as "
                     "combined slip (units digit 4)", mode);
    return 1;
}

static int read_parameters(const teim_file *f, mf52_params *p, diag_list *d)
{
    int ok = 1;
    for (int i = 0; i < MF52_NPARAMS; i++) {
        const param_entry *e = &param_table[i];
        const teim_block *b;
        const teim_key *k = find_param_key(f, e, &b);
        p->v[i] = e->def;
        p->present[i] = 0;
        if (!k) continue;
        if (!k->value.is_number) {
            diag_error(d, k->value.loc, "[%s] %s: expected a number, found '%.40s'", b->name,
                       k->name, k->value.text);
            ok = 0;
            continue;
        }
        double scale = e->dims ? teim_unit_factor(&f->units, e->dims) : 1.0;
        if (!isfinite(scale) || !isfinite(k->value.number)) {
            diag_error(d, k->value.loc, "[%s] %s: value %.40s cannot be converted to SI", b->name,
                       k->name, k->value.text);
            ok = 0;
            continue;
        }
        p->v[i] = k->value.number * scale;
        p->present[i] = 1;
    }
    return ok;
}

/* FNOMIN and UNLOADED_RADIUS make every coefficient dimensionless: required and positive. */
static int check_required(const teim_file *f, const mf52_params *p, diag_list *d)
{
    static const mf52_param_id required[] = {MF52_FNOMIN, MF52_UNLOADED_RADIUS};
    int ok = 1;
    for (size_t i = 0; i < sizeof required / sizeof required[0]; i++) {
        mf52_param_id id = required[i];
        const param_entry *e = &param_table[id];
        const teim_block *b;
        const teim_key *k = find_param_key(f, e, &b);
        if (!k) {
            const teim_block *home = teim_find_block(f, e->block);
            if (home)
                diag_error(d, home->loc, "[%s] has no key %s (required)", e->block, e->name);
            else
                diag_error(d, file_loc(f), "no [%s] block with the required key %s", e->block,
                           e->name);
            ok = 0;
        } else if (k->value.is_number && !(p->v[id] > 0.0)) {
            diag_error(d, k->value.loc, "[%s] %s: must be positive, found %.40s", b->name,
                       k->name, k->value.text);
            ok = 0;
        }
    }
    /* Rolling resistance divides Vcx by LONGVL when QSY3 or QSY4 is used. */
    if ((p->v[MF52_QSY3] != 0.0 || p->v[MF52_QSY4] != 0.0) && !(p->v[MF52_LONGVL] > 0.0)) {
        const teim_block *model = teim_find_block(f, "MODEL");
        diag_error(d, model ? model->loc : file_loc(f),
                   "[MODEL] LONGVL: a positive reference speed is required because QSY3 or QSY4 "
                   "is not zero");
        ok = 0;
    }
    return ok;
}

/* The key of parameter id in f (for messages), or NULL. */
static const teim_key *param_key(const teim_file *f, mf52_param_id id, const teim_block **b)
{
    return find_param_key(f, &param_table[id], b);
}

/* MF 6.x: dpi from [OPERATING_CONDITIONS] INFLPRES and NOMPRES (see mf52_params.h). */
static int read_pressure(const teim_file *f, mf52_params *p, diag_list *d)
{
    const teim_block *bi, *bn;
    const teim_key *ki = param_key(f, MF52_INFLPRES, &bi), *kn = param_key(f, MF52_NOMPRES, &bn);
    int ok = 1;
    if (ki && !(p->v[MF52_INFLPRES] > 0.0)) {
        diag_error(d, ki->value.loc, "[%s] INFLPRES: the inflation pressure of an MF 6.x tire "
                   "must be positive, found %.40s", bi->name, ki->value.text);
        ok = 0;
    }
    if (kn && !(p->v[MF52_NOMPRES] > 0.0)) {
        diag_error(d, kn->value.loc, "[%s] NOMPRES: the nominal pressure of an MF 6.x tire "
                   "must be positive, found %.40s", bn->name, kn->value.text);
        ok = 0;
    }
    if (ki && !kn) {
        diag_error(d, ki->value.loc, "[%s] INFLPRES is given but NOMPRES is not: the pressure "
                   "terms of an MF 6.x tire need the nominal pressure", bi->name);
        ok = 0;
    }
    if (!ok) return 0;
    p->dpi = 0.0;
    if (!ki && !kn) {
        const teim_block *model = teim_find_block(f, "MODEL");
        diag_warning(d, model ? model->loc : file_loc(f),
                     "MF 6.x file without [OPERATING_CONDITIONS] INFLPRES and NOMPRES: evaluated "
                     "at the nominal pressure (pressure terms inactive)");
        return 1;
    }
    if (!ki) { /* NOMPRES alone: the tire runs at its nominal pressure */
        p->v[MF52_INFLPRES] = p->v[MF52_NOMPRES];
        return 1;
    }
    double pr = p->v[MF52_INFLPRES];
    if (pr < p->v[MF52_PRESMIN]) pr = p->v[MF52_PRESMIN];
    if (pr > p->v[MF52_PRESMAX]) pr = p->v[MF52_PRESMAX];
    if (pr != p->v[MF52_INFLPRES])
        diag_warning(d, ki->value.loc, "[%s] INFLPRES %g Pa is outside [INFLATION_PRESSURE_RANGE] "
                     "%g..%g Pa: %g Pa is used", bi->name, p->v[MF52_INFLPRES],
                     p->v[MF52_PRESMIN], p->v[MF52_PRESMAX], pr);
    p->dpi = (pr - p->v[MF52_NOMPRES]) / p->v[MF52_NOMPRES];
    return 1;
}

static void apply_tyreside(mf52_params *p)
{
    memset(p->zeroed_symmetric, 0, sizeof p->zeroed_symmetric);
    if (p->tyreside != MF52_TYRESIDE_SYMMETRIC) return;
    for (size_t i = 0; i < sizeof asymmetric_params / sizeof asymmetric_params[0]; i++) {
        mf52_param_id id = asymmetric_params[i];
        if (id == MF52_QBZ4 && p->format == MF52_FORMAT_PACTIME) continue;
        if (p->v[id] != 0.0) p->zeroed_symmetric[id] = 1;
        p->v[id] = 0.0;
    }
}

int mf52_load_teim(const teim_file *f, mf52_params *p, diag_list *d)
{
    memset(p, 0, sizeof *p);
    snprintf(p->source, sizeof p->source, "%s", f->name ? f->name : "(unnamed)");
    int ok = read_format(f, p, d);
    ok = read_tyreside(f, p, d) && ok;
    ok = read_use_mode(f, p, d) && ok;
    ok = read_parameters(f, p, d) && ok;
    if (!ok) return 1;
    if (!check_required(f, p, d)) return 1;
    if (p->mf6 && !read_pressure(f, p, d)) return 1;
    /* FITTYP 62: the forces and moments are 6.1's; its vertical model is mf52_vertical.c's */
    p->combined_weighting = p->mf6; /* MF 6.x has no friction-ellipse alternative */
    for (size_t i = 0; i < sizeof combined_params / sizeof combined_params[0]; i++)
        if (p->present[combined_params[i]]) p->combined_weighting = 1;
    if (p->format == MF52_FORMAT_PACTIME && p->v[MF52_PKY4] > 2.0) {
        const teim_block *b;
        const teim_key *k = find_param_key(f, &param_table[MF52_PKY4], &b);
        diag_warning(d, k->value.loc,
                     "[%s] PKY4 = %g: PAC-TIME requires PKY4 <= 2; 2 is used", b->name,
                     p->v[MF52_PKY4]);
    }
    p->old_rolling_resistance =
        !p->pacmc && p->fittyp == 5 && p->v[MF52_QSY1] == 0.0 && p->v[MF52_QSY2] == 0.0;
    apply_tyreside(p);
    return 0;
}

int mf52_load(const char *path, mf52_params *p, diag_list *d)
{
    int errors_before = d->errors;
    teim_file *f = teim_read_file(path, d);
    if (!f) return 1;
    int rc = 1;
    if (d->errors == errors_before) rc = mf52_load_teim(f, p, d);
    teim_free(f);
    return rc;
}

int mf52_print_defaults(const mf52_params *p, FILE *out)
{
    int n = 0;
    fprintf(out, "%s: %s, TYRESIDE %s, USE_MODE %d%s, combined slip by %s%s\n", p->source,
            mf52_format_name(p->format), mf52_tyreside_name(p->tyreside), p->use_mode,
            p->use_mode_defaulted ? " (default)" : "",
            p->combined_weighting ? "weighting functions" : "friction ellipse",
            p->old_rolling_resistance ? ", FITTYP 5 rolling resistance R0*(SVx + Kx*SHx)" : "");
    for (int i = 0; i < MF52_NPARAMS; i++) {
        if (p->present[i]) continue;
        /* PAC2002 has no PKY4-6 (PKY4 = 2 is its built-in law) and no MF 6.x keys: not
         * defaults it relies on. */
        if (!mf52_param_used(p, (mf52_param_id)i)) continue;
        fprintf(out, "  default %-24s [%s] = %g\n", param_table[i].name, param_table[i].block,
                param_table[i].def);
        n++;
    }
    for (int i = 0; i < MF52_NPARAMS; i++)
        if (p->zeroed_symmetric[i])
            fprintf(out, "  TYRESIDE = 'SYMMETRIC': %s set to 0\n", param_table[i].name);
    fprintf(out, "  %d parameters from defaults\n", n);
    return n;
}
