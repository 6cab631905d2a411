/* The flexible-ring tire behind the common tire interface (tire/ring/ring_tire.c) and the
 * protocol of tire/tire_model.h "Models with internal states", on the flat road of
 * datasets/ring_rig:
 *  (a) the registry gives PROPERTY_FILE_FORMAT 'FTIRE' to the ring; it has no DIFF states, no
 *      steady state for `tire eval` (-1), and its set-up message is the seed's CTI message;
 *  (b) TIRE_INITIAL at 10 mm deflection: the belt's static shape, Fz = the file's 1690 N (the
 *      preprocessing's fit, 1e-4), no Fx, Fy, My at rest;
 *  (c) a trial keeps nothing: trial A, a different trial B, trial A again gives A's forces (to
 *      1e-9: the belt integrator's kept Newton matrix may differ between the two, its Newton
 *      tolerance leaves ~1e-15 today); deeper penetration gives more load; a later trial integrates
 *      from the same committed state;
 *  (d) a commit keeps the trial's result: the trial at the committed time afterwards (no
 *      integration) gives the commit's forces bit for bit, and the equilibrium holds (Fz
 *      1690 N after 2 ms, 1e-4);
 *  (e) penetration_at_load is the quadratic through the file's two static points (10 and 20 mm
 *      at 1690 and 3600 N, 1e-12 m); the rolling radius is R0 - deflection / 3. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "road/road.h"
#include "tests/check.h"
#include "tire/ring/ring_tire.h"
#include "tire/tire_kinematics.h"
#include "tire/tire_model.h"

#define TIR "datasets/ring_rig/ftire_example.tir"
#define RDF "datasets/ring_rig/ring_flat.rdf"
#define R0 0.326

/* One evaluation of the ring with the wheel centre dz below R0 above the flat road (SI). */
static int eval_at(const tire_instance *t, const road *r, double time, double deflection, tire_commit commit,
                   tire_output *out)
{
    tire_wheel_state w;
    memset(&w, 0, sizeof w);
    w.centre[2] = R0 - deflection;
    w.spin_axis[1] = 1.0;
    tire_contact c;
    if (tire_contact_point_follower(r, &w, R0, &c) != 0) return -1;
    tire_input in;
    memset(&in, 0, sizeof in);
    tire_input_from_contact(&c, R0, &in);
    tire_internal_input ii = {&w, &c, r, &in, time, commit};
    return t->ops->eval_internal(t->model, &ii, out);
}

int main(void)
{
    diag_list d;
    diag_init(&d, stderr);
    tire_instance t;
    road r;
    CHECK(tire_instance_load_file(TIR, &d, &t) == 0);
    CHECK(road_load_file(RDF, &d, &r) == 0);
    if (check_failures_) return check_finish("ring_tire");

    /* (a) */
    extern const tire_model_ops tire_model_ring;
    CHECK(tire_model_for_format("FTIRE") == &tire_model_ring && t.ops == &tire_model_ring);
    CHECK(t.ops->nstates(t.model) == 0 && t.ops->eval_internal && t.ops->setup_message);
    tire_input zero_in;
    tire_output o;
    memset(&zero_in, 0, sizeof zero_in);
    CHECK(t.ops->eval_steady(t.model, &zero_in, &o) == -1 && o.fz == 0.0);
    char msg[1024];
    t.ops->setup_message(t.model, msg, sizeof msg);
    CHECK(strstr(msg, "CTI: add the following mass properties to the rim") != NULL);

    /* (b) */
    tire_output init, a1, b, a2, deeper, com, after;
    CHECK(eval_at(&t, &r, 0.0, 0.010, TIRE_INITIAL, &init) == 0);
    printf("initial state at 10 mm: Fz %.4f N (file 1690), Fx %.2e, Fy %.2e N, My %.2e N m\n", init.fz, init.fx,
           init.fy, init.my);
    CHECK_NEAR(init.fz, 1690.0, 0.0, 1e-4);
    CHECK_NEAR(init.fx, 0.0, 1e-6, 0.0);
    CHECK_NEAR(init.fy, 0.0, 1e-6, 0.0);
    CHECK_NEAR(init.my, 0.0, 1e-6, 0.0);

    /* (c) */
    CHECK(eval_at(&t, &r, 0.002, 0.010, TIRE_TRIAL, &a1) == 0);
    CHECK(eval_at(&t, &r, 0.002, 0.012, TIRE_TRIAL, &b) == 0);
    CHECK(eval_at(&t, &r, 0.002, 0.010, TIRE_TRIAL, &a2) == 0);
    printf("A again - A: %.3e N\n", a2.fz - a1.fz);
    CHECK_NEAR(a2.fz, a1.fz, 0.0, 1e-9);
    CHECK_NEAR(a2.my, a1.my, 1e-6, 0.0);
    CHECK(b.fz > a1.fz + 100.0);
    CHECK(eval_at(&t, &r, 0.003, 0.012, TIRE_TRIAL, &deeper) == 0);   /* from t = 0 again */
    CHECK(deeper.channel[1] == 15.0);     /* 3 ms in 0.2 ms steps: every trial from t_c = 0 */
    printf("trials at 2 ms: 10 mm %.4f N, 12 mm %.4f N; at 3 ms, 12 mm: %.4f N\n", a1.fz, b.fz, deeper.fz);

    /* (d) */
    CHECK(eval_at(&t, &r, 0.002, 0.010, TIRE_COMMIT, &com) == 0);
    CHECK_NEAR(com.fz, a1.fz, 0.0, 1e-9);           /* the same integration as trial A */
    CHECK(eval_at(&t, &r, 0.002, 0.010, TIRE_TRIAL, &after) == 0);
    CHECK(after.channel[1] == 0.0 && after.fz == com.fz && after.fx == com.fx && after.my == com.my);
    CHECK_NEAR(com.fz, 1690.0, 0.0, 1e-4);
    CHECK(eval_at(&t, &r, 0.0022, 0.010, TIRE_TRIAL, &after) == 0);
    CHECK(after.channel[1] == 1.0);       /* from the commit at 2 ms: one 0.2 ms step */
    ring_tire_stats st;
    ring_tire_get_stats(t.model, &st);
    CHECK(st.commits == 2 && st.trials >= 5);
    CHECK(eval_at(&t, &r, 0.0022, 0.010, TIRE_INITIAL, &after) == 0);   /* has states: a trial */
    CHECK(after.channel[1] == 1.0);

    /* (e) */
    CHECK_NEAR(t.ops->penetration_at_load(t.model, 1690.0), 0.010, 1e-12, 0.0);
    CHECK_NEAR(t.ops->penetration_at_load(t.model, 3600.0), 0.020, 1e-12, 0.0);
    CHECK_NEAR(t.ops->rolling_radius(t.model, 0.009, 0.0), R0 - 0.003, 1e-12, 0.0);

    road_free(&r);
    tire_instance_free(&t);
    diag_free(&d);
    return check_finish("ring_tire");
}
