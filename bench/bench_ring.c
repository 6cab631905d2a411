/* Cost of the flexible-ring tire (issue 13, must-show 5): 1 s simulated of the seed's FTire
 * example file rolling at 20 km/h under 3000 N on the flat road of datasets/ring_rig
 * (ring_rig_rolling.adm), through the programmatic API (deck -> model_compile ->
 * simulate_dynamics, 100 output steps, ERROR = 1e-3).  Prints the CPU seconds of the process
 * per simulated second (and wall), IDA's steps, residuals and Jacobians, the belt's work
 * (trial integrations, committed steps, ring_integrator steps and Newton iterations, from
 * tire/ring/ring_tire.h) and the peak resident memory (getrusage).
 *
 * usage (from the source folder): build/bench/bench_ring [simulated s (default 1)] [deck] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "parser/deck.h"
#include "solver/model.h"
#include "solver/simulate.h"
#include "solver/state.h"
#include "tire/ring/ring_tire.h"
#include "tire/sti.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double cpu(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

typedef struct watch {
    ring_tire_stats ring;
    int have_ring;
    double fz_last, t_last;
} watch;

/* At every output: the tire's counters (the last call leaves the run's totals). */
static int on_output(void *ctx, dae_data *d, double t, const double *y, const double *yp)
{
    (void)y; (void)yp;
    watch *w = ctx;
    const sti_set *s = d->tires;
    extern const tire_model_ops tire_model_ring;
    if (s && s->n > 0 && s->tire[0].inst.ops == &tire_model_ring) {
        ring_tire_get_stats(s->tire[0].inst.model, &w->ring);
        w->have_ring = 1;
        w->fz_last = s->cache[0].e.out.fz;
    }
    w->t_last = t;
    return 0;
}

int main(int argc, char **argv)
{
    double t_end = argc > 1 ? atof(argv[1]) : 1.0;
    const char *path = argc > 2 ? argv[2] : "datasets/ring_rig/ring_rig_rolling.adm";
    diag_list d;
    diag_init(&d, stderr);
    double c0 = cpu(), w0 = now();
    adm_deck *deck = adm_deck_read_file(path, &d);
    adm_model *m = deck && d.errors == 0 ? model_compile(deck, &d) : NULL;
    if (!m) {
        fprintf(stderr, "bench_ring: cannot read %s (run from the source folder)\n", path);
        return 1;
    }
    sim_options o;
    memset(&o, 0, sizeof o);
    o.t_end = t_end;
    o.steps = (int)(100 * t_end + 0.5) > 0 ? (int)(100 * t_end + 0.5) : 1;
    o.error = 1e-3;
    sim_stats st;
    watch w;
    memset(&w, 0, sizeof w);
    char err[1024] = "";
    double c1 = cpu(), w1 = now();
    int rc = simulate_dynamics(m, &o, on_output, &w, &st, err, sizeof err);
    double c2 = cpu(), w2 = now();
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    if (rc) printf("bench_ring: failed at %g s: %s\n", st.t_reached, err);
    double span = st.t_reached > 0 ? st.t_reached : 1.0;
    printf("bench_ring: %s, %g s simulated (set-up %.3f s CPU, %.3f s wall)\n", path, span, c1 - c0, w1 - w0);
    printf("  CPU %.3f s per simulated s (wall %.3f s per simulated s; the machine may be shared)\n",
           (c2 - c1) / span, (w2 - w1) / span);
    printf("  IDA: %ld steps, %ld residuals, %ld Jacobians (%d colours), %ld error-test and %ld "
           "convergence failures, %d equations\n", st.steps, st.resevals, st.jacevals, st.ncolors,
           st.errfails, st.convfails, st.n);
    if (w.have_ring)
        printf("  belt: %ld trial integrations (%ld repeated, reused), %ld commits, %ld internal "
               "steps (%.0f per simulated s, %.1f per IDA step), %ld Newton iterations, %d "
               "matrices; last Fz %.1f N\n", w.ring.trials, w.ring.repeated_trials, w.ring.commits,
               w.ring.belt_steps, w.ring.belt_steps / span,
               (double)w.ring.belt_steps / (double)(st.steps ? st.steps : 1), w.ring.newton_iterations,
               w.ring.matrix_builds, w.fz_last);
    printf("  peak memory %.1f MB\n", ru.ru_maxrss / 1024.0);
    model_free(m);
    adm_deck_free(deck);
    diag_free(&d);
    return rc ? 1 : 0;
}
