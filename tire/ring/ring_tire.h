/* The flexible-ring tire's adapter to tire/tire_model.h (tire/ring/ring_tire.c): its ops table
 * is tire_model_ring in the registry; this header only gives its work counters (bench/). */
#ifndef ADMRUN_RING_TIRE_H
#define ADMRUN_RING_TIRE_H

typedef struct ring_tire_stats {
    long trials;             /* residual evaluations that integrated the belt */
    long repeated_trials;    /* evaluations at the last trial's wheel state and time (reused) */
    long commits;            /* accepted steps (and the initial state) */
    long belt_steps;         /* ring_integrator steps, trials and commits together */
    long newton_iterations;  /* the belt integrator's */
    int matrix_builds;
} ring_tire_stats;

/* The counters of a loaded ring tire (tire_instance.model of ops tire_model_ring). */
void ring_tire_get_stats(const void *model, ring_tire_stats *out);

#endif
