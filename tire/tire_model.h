/* The one interface every tire model implements (Fiala, PAC2002, PAC89/94, 5.2.1, UA, LuGre, ring).
 *
 * A model is a table of functions (tire_model_ops) and an opaque parameter set it builds from a
 * TeimOrbit property file.  The registry (tire_registry.c) picks the model from the file's
 * [MODEL] PROPERTY_FILE_FORMAT.  The STI (tire/sti.c) and `admrun tire eval` only talk to this
 * interface; they know nothing of any model's parameters.
 *
 * Units and axes (the contract between the STI and every model):
 *  - Everything crossing this interface is SI (m, N, s, rad, kg).  A model converts its own keys
 *    with the file's [UNITS] when it loads (teim_get_number_si), so nothing is converted while
 *    evaluating.  The STI converts the results to the deck's model units.
 *  - Inputs and outputs are in the ISO W (TYDEX W) contact-patch axes: origin at the contact
 *    point C on the road tangent plane, x along the intersection of the wheel plane and the road
 *    plane (wheel heading), z along the road normal, upward, y = z x x (to the left).
 *  - Slip as the seed (Fiala chapter, "Definition of Tire Slip Quantities") and ISO define it:
 *      Vsx = Vcx - Omega*Re      longitudinal slip velocity of the contact point
 *      kappa = -Vsx / |Vcx|      > 0 in traction, -1 for a locked wheel
 *      tan(alpha) = Vsy / |Vcx|  > 0 when the contact point moves to +y, giving Fy < 0
 *      gamma                     inclination, a rotation about x of W: > 0 when the wheel top
 *                                leans to -y of W (to the right seen from behind), as ISO and
 *                                TYDEX define it; the SAE inclination is the same number
 *      phit                      turn slip (1/m), Pacejka: -psidot/Vcx (yaw part only)
 *  - Forces are those of the road on the tire at C, in W: Fz > 0 is load (W z is up), Fx > 0
 *    drives the tire forward, My < 0 resists forward rolling.
 *
 * Evaluation is allocation-free and string-free (it runs inside the residual); load does the
 * allocation and all text work.
 *
 * Adapter for a model written as a plain API with its own input struct.  For the PAC2002 steady
 * state (tire/mf52_forces.h: mf52_load_teim, mf52_steady(params, mf52_inputs, mf52_outputs))
 * the whole adapter is one small file, tire/pac2002_model.c say:
 *
 *     static void *pac_load(const teim_file *f, diag_list *d)
 *     {
 *         mf52_params *p = calloc(1, sizeof *p);
 *         if (!p || mf52_load_teim(f, p, d) != 0) { free(p); return NULL; }
 *         return p;
 *     }
 *     static int pac_steady(const void *m, const tire_input *in, tire_output *out)
 *     {
 *         const mf52_params *p = m;
 *         double fz = in->vertical == TIRE_FZ_GIVEN ? in->fz : <Fz from in->rho, in->rho_dot>;
 *         mf52_inputs x = { .Fz = fz, .kappa = in->kappa, .alpha = in->alpha,
 *                           .gamma = in->gamma, .Vcx = in->vcx, .phit = in->phit,
 *                           .mu_road = in->mu_road,
 *                           .mount = in->side == TIRE_SIDE_RIGHT ? MF52_MOUNT_RIGHT
 *                                                                : MF52_MOUNT_LEFT };
 *         mf52_outputs y;
 *         mf52_steady(p, &x, &y);
 *         out->fx = y.Fx; out->fy = y.Fy; out->fz = y.Fz;
 *         out->mx = y.Mx; out->my = y.My; out->mz = y.Mz;
 *         out->re = ...; out->rl = ...;
 *         out->channel[0] = y.t; out->channel[1] = y.Mzr; ...  // names in channel_names
 *         return 0;
 *     }
 *     static const char *const pac_formats[] = {"PAC2002", "MF_05", "PAC-TIME", "USER", NULL};
 *     const tire_model_ops tire_model_pac2002 = { "PAC2002", pac_formats, pac_load, free,
 *         pac_nstates, pac_steady, pac_transient, pac_rolling_radius, pac_penetration_at_load,
 *         pac_channels };
 *
 * (the smoothing of the first 0.1 s with tire_startup_smoothing(in->time) and the USE_MODE
 * override in->use_mode, TIRE_USE_MODE_FILE = the file's, are the adapter's to apply),
 * and one line in tire_registry.c's table.  A model without transient states sets nstates to
 * return 0 and may leave eval_transient NULL (the STI then calls eval_steady). */
#ifndef ADMRUN_TIRE_MODEL_H
#define ADMRUN_TIRE_MODEL_H

#include <stddef.h>

#include "parser/diag.h"
#include "parser/teimorbit.h"

/* The seed's ARRAY side flag: 0 left, 1 right. */
typedef enum tire_side { TIRE_SIDE_LEFT = 0, TIRE_SIDE_RIGHT = 1 } tire_side;

/* How the vertical force is obtained. */
typedef enum tire_vertical_mode {
    TIRE_FZ_FROM_PENETRATION = 0, /* the model computes Fz from rho and rho_dot (dynamics) */
    TIRE_FZ_GIVEN = 1             /* Fz is imposed (tire eval, test rigs with a force input) */
} tire_vertical_mode;

/* Model inputs, SI, W axes (see the header comment). */
typedef struct tire_input {
    tire_vertical_mode vertical;
    double fz;        /* N, used when vertical == TIRE_FZ_GIVEN */
    double rho;       /* m, radial penetration of the tire into the road (> 0 in contact) */
    double rho_dot;   /* m/s, its rate (> 0 when penetrating further) */
    double kappa;     /* longitudinal slip, -Vsx/|Vcx| */
    double alpha;     /* rad, slip angle, atan(Vsy/|Vcx|) */
    double gamma;     /* rad, inclination */
    double phit;      /* 1/m, turn slip */
    double vcx;       /* m/s, longitudinal velocity of the wheel centre in W */
    double vsx, vsy;  /* m/s, slip velocities of the contact point in W */
    double omega;     /* rad/s, wheel spin about the spin axis (> 0 rolling forward) */
    double mu_road;   /* road friction scaling (the road's MU; 1 = the file's friction) */
    double pressure;  /* Pa, inflation pressure of a model with pressure terms (MF 6.x);
                         0 (zero-initialised): the property file's own (INFLPRES) */
    double time;      /* s, simulation time (start-up smoothing); INFINITY = none */
    tire_side side;   /* the side the tire is mounted on */
    int use_mode;     /* the USE_MODE to apply; TIRE_USE_MODE_FILE = the file's own */
    /* Online scaling (seed "Online Scaling of Tire Properties", tire/sti_scaling.c): nscale
     * factors, the i-th the model's scaling factor scale_index[i] (ops->scaling_factor) times
     * scale_value[i] at this evaluation.  0 (zero-initialised): the file's factors. */
    int nscale;
    const int *scale_index;
    const double *scale_value;
} tire_input;

#define TIRE_USE_MODE_FILE (-1000000)

/* Extra model outputs a request or `tire eval` can show; names in ops->channel_names. */
#define TIRE_MAX_CHANNELS 16

typedef struct tire_output {
    double fx, fy, fz;   /* N, road on tire, at C, in W */
    double mx, my, mz;   /* N*m, about the W axes through C */
    double re;           /* m, effective rolling radius used in Vsx = Vcx - Omega*Re */
    double rl;           /* m, loaded radius (unloaded radius - penetration) */
    double channel[TIRE_MAX_CHANNELS];
} tire_output;

/* How the road contact is to be made, when the property file says (the 5.2.1 tire's
 * VERTICAL_FORCE_METHOD): the point follower (the default), or the 5.2.1 equivalent plane over
 * the tire's subtended section (tire/tire_equivalent_plane.h). */
typedef enum tire_contact_method {
    TIRE_CONTACT_POINT_FOLLOWER = 0,
    TIRE_CONTACT_EQUIVALENT_PLANE = 1
} tire_contact_method;

typedef struct tire_contact_spec {
    tire_contact_method method;
    double plane_angle;     /* rad, EQUIVALENT_PLANE_ANGLE: the section bisected by the downward
                               vertical of the wheel plane */
    int plane_increments;   /* EQUIVALENT_PLANE_INCREMENTS: columns across the section's shadow */
} tire_contact_spec;

/* ---- Models with internal states (the flexible-ring tire, tire/ring/ring_tire.c) ----------
 *
 * The belt of a flexible-ring tire has hundreds of states and its own one-step integrator
 * (ring_integrator, the file's BDF_parameter and maximum_time_step); the solver sees only the
 * six wheel forces and moments.  Such a model implements eval_internal, which the STI calls in
 * place of eval_steady / eval_transient, and keeps its states inside its model object (which
 * belongs to one solver data set, tire/sti.h, so two sessions never share it).  The protocol
 * between the solver and the model:
 *
 *  - commit = TIRE_TRIAL (every residual evaluation, including the finite-difference columns
 *    of the Jacobian): the model integrates its states from the last COMMITTED (accepted)
 *    state at time t_c to in->time with the wheel state given, returns the forces at the end,
 *    and keeps nothing: the same (time, wheel state) always gives the same forces (to round-off:
 *    the ring's kept Newton matrix may differ between two trials, its Newton tolerance leaves
 *    ~1e-15 relative), so the Newton iteration and the finite-difference Jacobian of IDA see a
 *    function of (t, y) only.
 *    A time at or before t_c (the output row at an accepted time, a restart at an earlier
 *    SENSOR root) integrates nothing: the committed states at the wheel state given.
 *  - commit = TIRE_COMMIT: IDA accepted a step at in->time with this wheel state; the model
 *    integrates as for a trial and keeps the result as its new committed state.  The solver
 *    (solver/sim_session.c) runs IDA one step at a time (IDA_ONE_STEP) when a deck holds such
 *    a tire, since IDA_NORMAL has no accepted-step callback, and calls sti_step_accepted after
 *    every return of IDASolve; decks without one keep IDA_NORMAL (their numerics unchanged).
 *  - commit = TIRE_INITIAL: before the initial-conditions analysis, at the design pose: a
 *    model that has no states yet sets them to their equilibrium there (the ring: the belt's
 *    static shape on the road) and commits them at in->time; one that has them treats the call
 *    as a trial.  The solver calls it at the start of a session and before every restart after
 *    a model change, so a tire file loaded by a STRING command between analyses starts from
 *    its equilibrium too.  May allocate (it runs outside the residual).
 *  - the Jacobian with respect to the wheel states is the solver's coloured finite difference
 *    of the residual, i.e. of the six forces over the trial integration (tire/sti.h pattern:
 *    the wheel body's rows and columns, as for any tire).
 * Static analyses (SIMULATE/STATICS) are refused for such decks: the committed states do not
 * follow the Newton iterates of a static solve (solver/static.c says so in its message).
 * SAVE/RELOAD of a session does not save the model's internal states. */
struct road;
struct tire_wheel_state;
struct tire_contact;

typedef enum tire_commit { TIRE_TRIAL = 0, TIRE_COMMIT = 1, TIRE_INITIAL = 2 } tire_commit;

typedef struct tire_internal_input {
    const struct tire_wheel_state *wheel;  /* SI, road reference axes (tire/tire_kinematics.h) */
    const struct tire_contact *contact;    /* the STI's contact (C, W axes), NULL: none */
    const struct road *road;               /* the road, for the model's own queries (road.h) */
    const tire_input *in;                  /* the slip quantities at C, as for eval_steady */
    double time;                           /* s */
    tire_commit commit;
} tire_internal_input;

typedef struct tire_model_ops {
    const char *name;                 /* "FIALA" */
    const char *const *formats;       /* PROPERTY_FILE_FORMAT values accepted, NULL-terminated */
    /* Reads and checks the parameters of f (path = f->name).  Every problem goes to d as
     * file:line:col naming block and key; returns NULL on any error. */
    void *(*load)(const teim_file *f, diag_list *d);
    void (*free)(void *model);
    /* Number of transient states (relaxation deflections etc.), carried by the DIFFs. */
    int (*nstates)(const void *model);
    /* Steady-state response (no transients).  Returns 0, or -1 on an input the model cannot
     * evaluate (NaN); the outputs are then zero. */
    int (*eval_steady)(const void *model, const tire_input *in, tire_output *out);
    /* Response with the transient states; writes their time derivatives to state_dot. */
    int (*eval_transient)(const void *model, const tire_input *in, const double *state,
                          tire_output *out, double *state_dot);
    /* Effective rolling radius at a penetration (for Vsx = Vcx - Omega*Re in the kinematics). */
    double (*rolling_radius)(const void *model, double rho, double fz);
    /* Penetration that carries the load fz in steady state (static set-up, tire eval). */
    double (*penetration_at_load)(const void *model, double fz);
    /* Model channels after the six forces: names (NULL-terminated, at most TIRE_MAX_CHANNELS)
     * in the order of tire_output.channel. */
    const char *const *channel_names;
    /* Optional: the contact method the property file asks for (NULL: the point follower). */
    void (*contact_spec)(const void *model, tire_contact_spec *spec);
    /* Online scaling: the model's index of the scaling factor called name (e.g. "LMUY"), or -1
     * when it has no factor of that name that can change during a run.  NULL: none (set-up
     * only, may do string work). */
    int (*scaling_factor)(const void *model, const char *name);
    /* Optional: replaces the vertical spring's deflection -> load curve by n points (x the
     * deflection in m, strictly increasing; y the load in N), a not-a-knot cubic spline as the
     * property file's [DEFLECTION_LOAD_CURVE] (continued by the end tangent line when
     * linear_extrapolate is set).  The 5.2.1 tire's dataset SPLINE option (tire/sti_user_array.c).
     * Set-up only (allocates).  0, or -1 when the curve cannot be built (the model unchanged).
     * NULL: the model has no such option. */
    int (*set_load_curve)(void *model, const double *x, const double *y, int n, int linear_extrapolate);
    /* Optional: a model with states of its own, advanced by its own integrator (see "Models
     * with internal states" below).  NULL for every model whose states are DIFFs. */
    int (*eval_internal)(void *model, const struct tire_internal_input *in, tire_output *out);
    /* Optional: a message for the run's log (.msg) at set-up, e.g. the ring tire's CTI message
     * with the mass properties to add to the rim part; "" or NULL: none. */
    void (*setup_message)(const void *model, char *buf, size_t size);
} tire_model_ops;

/* A loaded tire: which model and its parameters. */
typedef struct tire_instance {
    const tire_model_ops *ops;
    void *model;
} tire_instance;

/* The model that accepts a PROPERTY_FILE_FORMAT value (case-insensitive), or NULL. */
const tire_model_ops *tire_model_for_format(const char *format);

/* The models known, NULL-terminated (for messages and tests). */
const tire_model_ops *const *tire_model_list(void);

/* Finds the model of an already read file and loads it.  Errors (missing [MODEL] or
 * PROPERTY_FILE_FORMAT, an unknown format naming the value and the formats known, the model's
 * own parameter errors) go to d; returns 0 on success, -1 on error (inst untouched). */
int tire_instance_load(const teim_file *f, diag_list *d, tire_instance *inst);

/* Reads path and loads it.  The teim_file is freed before returning (models copy what they
 * need); path must outlive d. */
int tire_instance_load_file(const char *path, diag_list *d, tire_instance *inst);

void tire_instance_free(tire_instance *inst);

/* The cubic STEP of Adams (STEP(t, 0, 0, 0.1, 1)) used by the start-up smoothing. */
double tire_startup_smoothing(double time);
/* The smoothing applied to a model's output: Fx, Fy and Mz scaled by tire_startup_smoothing. */
void tire_output_smooth_startup(tire_output *out, double time);
/* 0 when Fx, Fy, Fz and Mz are finite; otherwise clears out (no force rather than a NaN in the
 * residual) and returns -1, the evaluation's failure value. */
int tire_output_finite_or_clear(tire_output *out);

#endif
