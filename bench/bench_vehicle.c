/* How fast the full-vehicle lane change runs: datasets/vehicle/vehicle_lane_change.acf (static
 * equilibrium, then the ISO 3888-1 double lane change at 80 km/h, 10 s simulated, DTOUT = 0.01,
 * default integrator error 1e-3) run REPEATS times by the admrun program.  Prints per run the
 * wall time, the CPU time of the child, the real-time factor (simulated seconds per wall
 * second and per CPU second), the integrator's steps, residual evaluations and Jacobians as
 * admrun reports them, the share of the child's wall time spent in the tires, the Jacobian fill
 * (tires excluded) and KLU as admrun's phase timers report them (solver/phase_timers.h), the
 * rest, the child's peak resident memory (getrusage ru_maxrss of that child alone), and under
 * each run IDA's Newton iterations, Newton convergence failures and error test failures.
 *
 * With --all it then runs, each as its own child so that its peak memory is its own, the
 * PAC2002 evaluation rate (bench_mf52) and the N-pendulum chain (bench_chain) for N = 10, 100,
 * 1000 and, unless the 1000-link run took over 6 s of wall time (10000 is then well over a
 * minute), 10000; the two programs are looked for next to this one.
 *
 * usage: bench_vehicle [--all] ADMRUN [ACF (default datasets/vehicle/vehicle_lane_change.acf)]
 *                      [repeats (default 3)] [simulated seconds (default 10)]
 * e.g.   build/bench/bench_vehicle --all build/admrun */
#define _DEFAULT_SOURCE   /* wait4 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double tv_seconds(struct timeval tv) { return (double)tv.tv_sec + 1e-6 * (double)tv.tv_usec; }

typedef struct child_run {
    double wall, cpu, peak_mb;
    int ok;
} child_run;

/* runs argv[0] with its stdout and stderr into logpath; the child's own resource use */
static child_run run_child(char *const argv[], const char *logpath)
{
    child_run c = { 0, 0, 0, 0 };
    double t0 = now_seconds();
    pid_t pid = fork();
    if (pid < 0) { perror("fork"); return c; }
    if (pid == 0) {
        FILE *lf = fopen(logpath, "w");
        if (lf) { dup2(fileno(lf), 1); dup2(fileno(lf), 2); }
        execv(argv[0], argv);
        _exit(127);
    }
    int st = 0;
    struct rusage ru;
    memset(&ru, 0, sizeof ru);
    wait4(pid, &st, 0, &ru);
    c.wall = now_seconds() - t0;
    c.cpu = tv_seconds(ru.ru_utime) + tv_seconds(ru.ru_stime);
    c.peak_mb = (double)ru.ru_maxrss / 1024.0;
    c.ok = WIFEXITED(st) && WEXITSTATUS(st) == 0;
    if (!c.ok) fprintf(stderr, "%s failed (status %d); see %s\n", argv[0], WIFEXITED(st) ? WEXITSTATUS(st) : -1, logpath);
    return c;
}

static void print_log(const char *logpath, const char *prefix)
{
    FILE *lf = fopen(logpath, "r");
    char line[4096];
    while (lf && fgets(line, sizeof line, lf)) printf("%s%s", prefix, line);
    if (lf) fclose(lf);
}

/* the companion program `name` in the folder of this one */
static void sibling(const char *self, const char *name, char *out, size_t len)
{
    const char *slash = strrchr(self, '/');
    int dir = slash ? (int)(slash - self) + 1 : 0;
    snprintf(out, len, "%.*s%s", dir, self, name);
}

static void run_others(const char *self, const char *outdir)
{
    char prog[1024], logpath[1100];
    printf("\n%-34s %10s %10s %10s\n", "", "wall s", "cpu s", "peak MB");
    sibling(self, "bench_mf52", prog, sizeof prog);
    snprintf(logpath, sizeof logpath, "%s/mf52.log", outdir);
    char *mf[] = { prog, NULL };
    child_run c = run_child(mf, logpath);
    printf("%-34s %10.3f %10.3f %10.1f\n", "PAC2002 evaluations (bench_mf52)", c.wall, c.cpu, c.peak_mb);
    print_log(logpath, "    ");
    sibling(self, "bench_chain", prog, sizeof prog);
    const char *ns[4] = { "10", "100", "1000", "10000" };
    for (int k = 0; k < 4; k++) {
        snprintf(logpath, sizeof logpath, "%s/chain_%s.log", outdir, ns[k]);
        char *ch[] = { prog, (char *)ns[k], NULL };
        c = run_child(ch, logpath);
        char label[64];
        snprintf(label, sizeof label, "chain N = %s, 1 s (bench_chain)", ns[k]);
        printf("%-34s %10.3f %10.3f %10.1f\n", label, c.wall, c.cpu, c.peak_mb);
        print_log(logpath, "    ");
        fflush(stdout);
        if (k == 2 && c.wall > 6.0) {
            printf("%-34s skipped: N = 1000 took %.1f s, so 10000 would take well over a minute\n",
                   "chain N = 10000", c.wall);
            break;
        }
    }
}

int main(int argc, char **argv)
{
    int all = argc > 1 && strcmp(argv[1], "--all") == 0;
    char **arg = argv + all;
    int narg = argc - all;
    if (narg < 2) {
        fprintf(stderr, "usage: %s [--all] ADMRUN [ACF] [repeats] [simulated seconds]\n", argv[0]);
        return 2;
    }
    const char *admrun = arg[1];
    const char *acf = narg > 2 ? arg[2] : "datasets/vehicle/vehicle_lane_change.acf";
    int repeats = narg > 3 ? atoi(arg[3]) : 3;
    double simulated = narg > 4 ? atof(arg[4]) : 10.0;
    if (repeats < 1) repeats = 1;
    char outdir[] = "/tmp/bench_vehicle_XXXXXX";
    if (!mkdtemp(outdir)) { perror("mkdtemp"); return 1; }
    char logpath[256];
    snprintf(logpath, sizeof logpath, "%s/run.log", outdir);
    printf("bench_vehicle: %s, %d runs, %g s simulated each (output in %s)\n", acf, repeats, simulated, outdir);
    printf("shares are of the child's wall time (admrun's monotonic-clock phase timers)\n");
    printf("%4s %8s %8s %8s %8s %6s %9s %9s %6s %6s %6s %6s %7s\n", "run", "wall s", "cpu s", "RTF wall",
           "RTF cpu", "steps", "residuals", "jacobians", "tires", "jac", "KLU", "rest", "peak MB");
    for (int r = 0; r < repeats; r++) {
        char *av[] = { (char *)admrun, (char *)acf, "-o", outdir, NULL };
        child_run c = run_child(av, logpath);
        if (!c.ok) return 1;
        long steps = -1, res = -1, jac = -1, newton = -1, convfails = -1, errfails = -1;
        double tires = -1, jfill = -1, klu = -1;
        FILE *lf = fopen(logpath, "r");
        char line[4096];
        while (lf && fgets(line, sizeof line, lf)) {
            const char *p = strstr(line, "run ended at t =");
            if (p && (p = strchr(p, ':')))
                sscanf(p + 1, " %ld steps, %ld residual evaluations, %ld Jacobians", &steps, &res, &jac);
            p = strstr(line, "admrun: integrator:");
            if (p)
                sscanf(p, "admrun: integrator: %ld Newton iterations, %ld Newton convergence failures, %ld error",
                       &newton, &convfails, &errfails);
            p = strstr(line, "time in tires");
            if (p) sscanf(p, "time in tires %lf s, Jacobian fill %lf s (tires excluded), KLU %lf s", &tires, &jfill, &klu);
        }
        if (lf) fclose(lf);
        double pc = 100.0 / c.wall;
        printf("%4d %8.3f %8.3f %8.2f %8.2f %6ld %9ld %9ld %5.1f%% %5.1f%% %5.1f%% %5.1f%% %7.1f\n", r + 1, c.wall,
               c.cpu, simulated / c.wall, simulated / c.cpu, steps, res, jac, pc * tires, pc * jfill, pc * klu,
               pc * (c.wall - tires - jfill - klu), c.peak_mb);
        printf("     Newton iterations %ld, Newton convergence failures %ld, error test failures %ld\n", newton,
               convfails, errfails);
        fflush(stdout);
    }
    if (all) run_others(argv[0], outdir);
    return 0;
}
