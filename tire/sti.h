/* The Standard Tire Interface in a deck: the statement set of the seed's "Defining Tires in
 * Adams/Solver" run by the built-in tire and road modules (tire/tire_model.h, road/road.h).
 *
 * Per tire the deck holds (any ids, any number of tires):
 *   GFORCE/g, I = wheel-centre marker, JFLOAT = road floating marker, RM = road reference marker,
 *             FUNCTION = USER(900, g, a) [, ROUTINE = abgTire::gfo900]
 *   DIFF/d1, DIFF/d2, FUNCTION = USER(900, g, a) [, ROUTINE = abgTire::dif900]
 *   ARRAY/a, IC, SIZE = 9, NUM = d1, d2, side (0 left, 1 right), STRING ids of the minor role,
 *             the tire property file, the simulation type, the road property file, the road
 *             contact type, and the RIGID_WHEEL radius (the 9th value may be left out, except
 *             for a RIGID_WHEEL tire, which also needs the simulation type SUSPENSION)
 *   STRING/s, S = text (or STRING = text)
 *   REQUEST/r, FUNCTION = USER(902, reqtyp, g) [, ROUTINE = abgTire::req902]
 *
 * Frames (seed, "MARKER Locations and Orientations"): the wheel-centre marker's x is the wheel
 * heading, its y the spin axis pointing to the LEFT of the vehicle (for both sides), z up in the
 * wheel plane; the road reference marker's z is up and the road file's points are in its axes.
 * The road is taken at rest in the RM frame: the wheel's velocity relative to the road is its
 * velocity relative to the RM marker (moving RM parts are allowed, their motion is subtracted).
 *
 * Units: the tire and road modules are SI; the STI converts positions, velocities, forces, DIFF
 * states (string deflections: model length) and request values to and from the deck's UNITS.
 *
 * The DIFFs carry the model's transient states in the order of the ARRAY (tire_model_ops.
 * eval_transient); a DIFF beyond the model's count decays (ẏ = -y).  A model with more than two
 * states (the LuGre tire's bristles) takes states 3..n from DIFFs whose FUNCTION is
 * USER(900, gforce_id, array_id, slot), slot = 3..n (at most STI_MAX_STATES in all).  Their
 * residual rows are ẏ - (the model's state derivative).  In statics these states keep their IC: at rest the
 * relaxation equations of a stretched-string lag have no restoring term (|Vx| = 0), so there is
 * nothing to solve for (documented choice; Adams' own static behaviour is not published).
 *
 * Online scaling (seed "Online Scaling of Tire Properties"): a VARIABLE named
 * `<tire>_<factor>_var` (its adams_view_name) multiplies that scaling factor of the tire's model
 * at every evaluation; tire/sti_scaling.c binds them at set-up, sti_evaluate passes their values
 * (tire_input.scale_*), and the Jacobian pattern gives the tire's rows the VARIABLEs' columns.
 *
 * User ARRAY (seed, 521-Tire "Normal Force"): an ARRAY named `<tire>_user_array` whose values
 * are 5215, spline_id gives the tire its vertical deflection -> load curve from SPLINE/spline_id
 * (tire/sti_user_array.c), resolved in sti_create.
 *
 * Everything text-related (lookups, files) happens in sti_create; the evaluation functions are
 * allocation- and string-free. */
#ifndef ADMRUN_TIRE_STI_H
#define ADMRUN_TIRE_STI_H

#include <stddef.h>
#include <stdio.h>

#include "road/road.h"
#include "solver/force.h"
#include "solver/model.h"
#include "tire/tire_kinematics.h"
#include "tire/tire_model.h"
#include "tire/tire_shape.h"

struct dae_data;

#define STI_MAX_STATES 64
/* Online scaling VARIABLEs per tire at most (tire/sti_scaling.c). */
#define STI_MAX_SCALING 32

/* The RIGID_WHEEL tire of a SUSPENSION analysis (tire/sti_rigid_wheel.c): a rigid disc of the
 * ARRAY's 9th value as radius, normal contact force only, this stiff penalty contact (SI). */
#define STI_RIGID_WHEEL_STIFFNESS 1.0e7   /* N/m */
#define STI_RIGID_WHEEL_DAMPING 2.0e4     /* N s/m */
extern const tire_model_ops sti_rigid_wheel_ops;
/* 0, or -1 (radius not positive, out of memory). */
int sti_rigid_wheel_load(double radius_m, tire_instance *inst);

/* One tire of the deck, resolved at set-up. */
typedef struct sti_tire {
    int gforce;                  /* model GFORCE index */
    long gforce_id, array_id;
    int wheel, jfloat, rm;       /* marker indices (rm -1: ground frame) */
    int ndiff;                   /* DIFFs named by the ARRAY */
    int diff[STI_MAX_STATES];    /* their model DIFF indices */
    int nstates;                 /* the model's transient states (<= ndiff) */
    tire_side side;
    tire_instance inst;
    double r0;                   /* m, unloaded radius (the model's radius at zero penetration) */
    tire_contact_spec contact;   /* the contact method the tire property file asks for */
    road road;
    int road_loaded;             /* road_free needed */
    /* where the tire file asks for no method (contact.method the point follower): the road's
       contact method (road.h), except that the RIGID_WHEEL disc always uses the point
       follower; the volume contact's tire section (unloaded radius, [DIMENSION] WIDTH,
       [SHAPE]) is read at set-up (tire/tire_shape.h) */
    road_contact_method road_contact;
    tire_shape shape;
    char tire_path[1024], road_path[1024];
    /* REQTYP 14 distance travelled: the path length of the contact point, integrated by the
       trapezoidal rule between the request evaluations (workspace, not model data) */
    double travelled, travelled_time, travelled_speed;
    int travelled_started;
    /* online scaling (tire/sti_scaling.c): VARIABLE indices and the model's factor indices */
    int nscale;
    int scale_var[STI_MAX_SCALING];
    int scale_index[STI_MAX_SCALING];
    /* the dataset SPLINE that gives the vertical load curve (tire/sti_user_array.c), 0: none */
    long load_spline_id;
    /* the model's set-up message (tire_model_ops.setup_message, e.g. the ring tire's CTI
       rim-mass message): written to the run's log (.msg) by sti_log_notes */
    char note[1024];
} sti_tire;

struct sti_eval_cache;

typedef struct sti_set {
    int n;
    sti_tire *tire;
    struct sti_eval_cache *cache;/* per tire: its evaluation in the current residual (sti.c) */
    int *tire_of_gforce;         /* per GFORCE: tire index or -1 */
    int *tire_of_diff;           /* per DIFF: tire index or -1 */
    int *slot_of_diff;           /* per DIFF: its position among the tire's DIFFs */
    double len, force, time;     /* SI size of the model units */
} sti_set;

/* One evaluation of a tire at the current kinematics (SI, road reference axes). */
typedef struct sti_eval {
    int ok;                      /* the contact could be computed */
    tire_contact c;
    tire_input in;
    tire_output out;
    double centre[3];            /* wheel centre W */
    double velocity[3];          /* dW/dt relative to the road */
    double state_dot[STI_MAX_STATES];
    double scale_value[STI_MAX_SCALING]; /* the online scaling VARIABLEs' values (in.scale_value) */
    double force[3], torque[3];  /* road on wheel, at W, road axes */
} sti_eval;

/* The last evaluation of one tire in the residual, reused by its GFORCE and its DIFF rows
 * (a tire with two DIFFs was evaluated three times per residual): valid while the
 * kinematics stamp (dae_data.kin_stamp), the time and the tire's DIFF states are those it was
 * computed with. */
typedef struct sti_eval_cache {
    int valid;
    unsigned long stamp;
    double t;
    double state[STI_MAX_STATES];
    sti_eval e;
} sti_eval_cache;

/* Static recognition (set-up only: they evaluate the USER arguments): a GFORCE/DIFF whose
 * FUNCTION is USER(900, ...), a REQUEST whose FUNCTION is USER(902, ...). */
int sti_gforce_is_tire(const adm_model *m, int k);
int sti_diff_is_tire(const adm_model *m, int k);
int sti_request_is_tire(const adm_model *m, int k);

/* Recognises every tire of m and loads its property and road files (found as
 * tire/file_lookup.h says: the deck's folder, the command file's, the current directory,
 * --path, $ADMRUN_PATH, mdids:// databases); RIGID_WHEEL and BEDPLATE need no file.  A deck
 * with the GSE-based tire statement set (a GSE or VARIABLE with ROUTINE = abgTire::..., not
 * publicly documented) is an error.  Returns the set (n = 0 when the deck has no tire), or
 * NULL with a message naming the statement (and the paths tried) in err. */
sti_set *sti_create(const adm_model *m, char *err, size_t errlen);
void sti_free(sti_set *s);

/* After a STRING command changed the text of a STRING (between analyses): every tire whose
 * property-file or road-file STRING now names another file than the one loaded re-reads it
 * (the same search as sti_create).  reset[t] is set to 1 when tire t's model type (the
 * registry model, tire_model_ops) changed, so its DIFF states must be re-initialised to their
 * IC; 0 when it is the same type (the states are kept) or nothing was reloaded.  On an error
 * (the file missing or invalid) nothing is changed: -1 with err naming the STRING and the
 * paths tried.  Returns the number of tires reloaded. */
int sti_reload(sti_set *s, const adm_model *m, int *reset, char *err, size_t errlen);

/* Binds the online scaling VARIABLEs of the deck to their tires and factors (tire/sti_scaling.c
 * says how they are recognised).  Set-up only (sti_create, and again after sti_reload).
 * Returns 0, or -1 with err naming the VARIABLE. */
int sti_scaling_bind(const adm_model *m, sti_set *s, char *err, size_t errlen);

/* Whether a statement of tire t (its GFORCE, its ARRAY or one of its DIFFs) has an
 * adams_view_name that is prefix[0..plen) or begins with it followed by '_' or '.'
 * (`TR_Front_Tires.til_wheel` names `TR_Front_Tires.til_wheel_tire_forces`): how the online
 * scaling VARIABLEs and the user ARRAYs, tied to their tire by view name only, find it. */
int sti_tire_view_named(const adm_deck *deck, const sti_tire *t, const adm_model *m, const char *prefix,
                        size_t plen);

/* Applies the tires' user ARRAYs (adams_view_name `<tire>_user_array`; tire/sti_user_array.c):
 * first value 5215 and second a SPLINE id replace the tire's vertical deflection -> load curve
 * by that SPLINE (the 5.2.1 tire's dataset SPLINE option).  Set-up only (sti_create, and again
 * after sti_reload).  Returns 0, or -1 with err naming the ARRAY or the SPLINE. */
int sti_user_array_bind(const adm_model *m, sti_set *s, char *err, size_t errlen);

/* Evaluates tire t at the current kinematics stage of d with the DIFF states of y. */
void sti_evaluate(const struct dae_data *d, const double *y, int t, sti_eval *e);

/* The force pair of tire GFORCE k with the DIFF states of y (model units, ground axes): on I at the wheel centre, the
 * reaction on JFLOAT.  0, or 1 when GFORCE k is not a tire. */
int sti_gforce_eval(const struct dae_data *d, const double *y, int k, force_pair *fp);

/* The state derivative (model units) of tire DIFF k at the current evaluation. */
double sti_diff_rate(const struct dae_data *d, int k);

/* The 8 request columns of tire request q (USER(902, reqtyp, gforce_id)); returns 0, or -1
 * when q is not a tire request of a known tire or reqtyp is unknown (columns zero). */
int sti_request_values(const struct dae_data *d, const double *y, const model_request *q, double v[8]);

/* Models with internal states (tire/tire_model.h "Models with internal states"): 1 when a
 * tire of s has one (the solver then runs IDA step by step and reports accepted steps). */
int sti_has_internal_states(const sti_set *s);
/* IDA accepted a step at t with (y, yp): every such tire commits its states there.  Runs the
 * kinematics stage of d at (t, y). */
void sti_step_accepted(struct dae_data *d, double t, const double *y, const double *yp);
/* Before the initial-conditions analysis at the design pose (t, y): every such tire sets its
 * states to their equilibrium there (may allocate: not in the residual path). */
void sti_initial_internal_states(struct dae_data *d, double t, const double *y, const double *yp);
/* The set-up messages of the tires' models (sti_tire.note) on log, one block per tire. */
void sti_log_notes(const sti_set *s, FILE *log);

/* Jacobian pattern entries of the tires: every tire DIFF row in the columns of the wheel, RM
 * and JFLOAT bodies and of the tire's DIFFs; the dynamic rows of the wheel and JFLOAT bodies
 * in the tire's DIFF columns.  push(ctx, column, row); returns 0 or -1 (push failed). */
int sti_pattern(const struct dae_data *d, int (*push)(void *ctx, int col, int row), void *ctx);

#endif
