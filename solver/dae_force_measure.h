/* Force measures inside expressions: element forces evaluated on demand and the call tables
 * that let the residual evaluate expressions without a single id look-up.
 *
 * Element force functions (adams-language.md §5.4), comp 1 = |F|, 2..4 = Fx..Fz, 5 = |T|,
 * 6..8 = Tx..Tz, on the I (jflag 0) or J (jflag 1) marker, the torque about that marker's
 * origin, components in rm axes (0 = ground):
 *   JOINT, JPRIM, MOTION (id, jflag, comp, rm)   the constraint reaction, from the λ of the y
 *                                                being evaluated (exact inside the residual:
 *                                                the constraint stage runs before the forces)
 *   SFORCE, SPDP, BUSH, FIELD, BEAM, VFORCE, VTORQ, GFORCE (id, jflag, comp, rm)
 *                                                the element evaluated on demand from the
 *                                                current kinematics (its own expressions too)
 *   CONTACT (id, jflag, comp, rm)                the same, the torque about the I (J) body's
 *                                                centre of mass
 *   FX, FY, FZ, FM, TX, TY, TZ, TM (i [, j [, k]])
 *                                                the net force (torque about i) on marker i of
 *                                                every element, constraint or applied, whose
 *                                                markers are (i, j) or (j, i), components in k;
 *                                                j omitted or 0: the action-only elements on i.
 * An element whose force depends on itself (SFORCE/1 reading SFORCE(1, ...), or through others
 * or an FX between its own markers) is refused at set-up, naming the elements of the loop.
 *
 * Applied elements are numbered in one sequence (the "global index"): SFORCEs, SPRINGDAMPERs,
 * BUSHINGs, FIELDs, BEAMs, CONTACTs, VFORCEs, VTORQUEs, GFORCEs, each in model order. */
#ifndef ADMRUN_DAE_FORCE_MEASURE_H
#define ADMRUN_DAE_FORCE_MEASURE_H

#include "solver/force.h"
#include "solver/state.h"

typedef enum dae_applied_kind {
    DAE_AF_SFORCE, DAE_AF_SPDP, DAE_AF_BUSH, DAE_AF_FIELD, DAE_AF_BEAM, DAE_AF_CONTACT, DAE_AF_VFORCE, DAE_AF_VTORQ, DAE_AF_GFORCE,
    DAE_AF_KIND_COUNT
} dae_applied_kind;

/* One expression call resolved at set-up: marker[k] = the marker index of arg[k] read as a
 * marker id (-1 when it is not one), elem = what an element-force call names (a constraint
 * index into d->con for JOINT/JPRIM/MOTION, an applied global index for the others, -1
 * otherwise). */
typedef struct dae_call_index {
    int marker[EXPR_CALL_MAX_ARGS];
    int elem;
} dae_call_index;

/* Every call of one program resolved (indexed by call slot). */
typedef struct dae_call_table {
    const expr_program *p;
    int ncalls;
    dae_call_index *calls;
} dae_call_table;

/* ---- set-up (dae_data_create) ---- */

/* Builds d->ftab: the call tables of every applied element's expressions, the dependency
 * check (self-dependence is an error naming the element), whether any force reads a reaction.
 * Returns 0, or -1 with err set. */
int dae_force_tables_create(dae_data *d, char *err, size_t errlen);
void dae_force_tables_free(dae_data *d);

/* Resolves one program's calls (marker and element indices).  Returns 0 or -1 (memory). */
int dae_call_table_build(const dae_data *d, const expr_program *p, dae_call_table *out);
void dae_call_table_free(dae_call_table *t);
/* What an element-force call names (dae_call_index.elem); a binary search: set-up or output. */
int dae_resolve_element(const dae_data *d, const expr_model_call *c);

/* ---- queries ---- */

int dae_applied_count(const adm_model *m);
void dae_applied_locate(const adm_model *m, int g, dae_applied_kind *kind, int *k);
/* Marker indices where the element acts (J: the JFLOAT for VFORCE…; -1 when none). */
void dae_applied_markers(const adm_model *m, int g, int *mi, int *mj);
void dae_applied_name(const adm_model *m, int g, char *buf, size_t n);     /* "SFORCE/3" */
/* 1 while element g is deactivated (DEACTIVATE/ command): it applies no force and its force
 * measures read 0. */
int dae_applied_inactive(const adm_model *m, int g);
/* The expression programs of element g (up to 6; NULL entries skipped by the caller). */
int dae_applied_programs(const adm_model *m, int g, const expr_program *out[7]);
/* The call table of program slot q (0..6, as dae_applied_programs) of element g, or NULL. */
const dae_call_table *dae_applied_table(const dae_data *d, int g, int q);

/* 1 when some applied force reads a constraint reaction (the acceleration analysis then
 * iterates: the forces depend on the λ it solves for). */
int dae_forces_use_reactions(const dae_data *d);

/* The direct dependencies of applied element g through its expressions: fn(ctx, dep) with
 * dep >= 0 an applied global index, dep < 0 the constraint -(dep + 1) (index into d->con).
 * Stops and returns fn's nonzero return. */
typedef int (*dae_dep_fn)(void *ctx, int dep);
int dae_applied_dependencies(const dae_data *d, int g, dae_dep_fn fn, void *ctx);

/* ---- evaluation (residual path: no allocation, no search) ---- */

/* The force pair of applied element g at the current stage (y: for reactions its
 * expressions read; depth: nesting of on-demand evaluations).  Returns 0, or 1 with d->err
 * written when an expression fails. */
int dae_applied_force(const dae_data *d, const double *y, int g, int depth, force_pair *fp);

/* Force (0..2) and torque about the marker's origin (3..5) that applied element g exerts on
 * its I (jflag 0) or J (jflag 1) side, ground axes (0 for a deactivated element); for output
 * (the .res force entities).  Returns 0, or nonzero when its expression fails. */
int dae_applied_reaction(const dae_data *d, const double *y, int g, int jflag, double ft[6]);

/* The sum over the applied elements acting between markers i and j (either way round for
 * action-reaction elements; j < 0: the action-only elements on i) of the force on i and the
 * torque about i's origin, ground axes, added to ft.  Returns 0, or nonzero when an element's
 * expression fails.  FX…TM(i, j) and the FORCE request (solver/request_eval.c) read it. */
int dae_applied_between(const dae_data *d, const double *y, int i, int j, int depth, double ft[6]);

/* The value of an element-force or FX…TM call (ix: its resolved indices).  Returns 0, or
 * nonzero when it cannot be evaluated (no y, a failed nested expression, bad arguments). */
int dae_force_measure_call(const dae_data *d, const double *y, const expr_model_call *call,
                           const dae_call_index *ix, int depth, double *out);

/* 1 for the functions dae_force_measure_call serves. */
int dae_is_force_measure(expr_fn fn);

#endif
