/* deck.ring_rig_long: datasets/ring_rig -- the flexible-ring tire (the seed's FTire example
 * file) through the whole deck path: STI statement set, tire registry, the ring adapter with
 * its belt integrated by ring_integrator in step with IDA (accepted steps committed), the
 * road through road.h.  Against independent numbers:
 *  (a) the static wheel load at 10 mm deflection (t = 0.01 s: 10 ms of dynamics from the
 *      belt's initial static shape, which ring_static made at the design pose; the check is
 *      that the trial/commit loop holds it) and at 20 mm (t = 0.08 s, reached by lowering the
 *      wheel 10 mm over 30 ms and letting the belt settle 40 ms: the belt's own dynamics bring
 *      the load there, no static solve) equal the file's stat_wheel_load_at_10/20_mm_defl
 *      within 2 % (issue 13, must-show 1), and ring_static's own in-plane static solution (the
 *      library, called here) within 0.5 %;
 *  (b) no fore-aft or lateral force and no moment about the spin axis at standstill (symmetric
 *      footprint, no friction), and the hub force (REQTYP 6) equals the contact force (REQTYP 3);
 *  (c) the .msg holds the CTI rim-mass message with the preprocessing's rim-fixed mass;
 *  (d) bad input: SIMULATE/STATICS of the deck is refused with a message naming the tire, a
 *      tire file with a bad value fails with file:line naming the key, `tire eval` of the ring
 *      says it has no steady state; all exit non-zero.
 * Release: about 2 s of CPU (the belt: 80 nodes, 240 states, 0.2 ms steps), hence `long`. */
#include "deck_check.h"

#include "tire/ring/ring_preprocess.h"
#include "tire/ring/ring_static.h"

static double at_time(const dc_csv *c, const char *name, double t)
{
    int k = dc_col(c, name);
    for (int r = 0; k >= 0 && r < c->nrow; r++)
        if (fabs(dc_at(c, r, 0) - t) < 1e-9) return dc_at(c, r, k);
    return NAN;
}

static double rel(double a, double b) { return fabs(a - b) / fmax(fabs(b), 1e-300); }

/* Reads the whole of a file into a malloc'd string (NULL when missing). */
static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) n = 0;
    if (s) s[n] = '\0';
    fclose(f);
    return s;
}

/* ring_static's load on the flat road at deflection defl (m), N; the rim-fixed mass in *mrim. */
static int library_static_load(const char *tir, double defl, double *load, double *mrim, double file_load[2])
{
    diag_list d;
    diag_init(&d, stderr);
    teim_file *f = teim_read_file(tir, &d);
    ring_file_data p;
    ring_model m;
    int rc = -1;
    if (f && !d.errors && ring_params_read(f, &p, &d) == 0 && ring_preprocess(&p, &m, &d) == 0) {
        double *x = malloc((size_t)ring_dofs(&m) * sizeof *x);
        ring_road_plane road = ring_flat_road_at_deflection(&m, defl);
        ring_loads loads;
        ring_reference_state(&m, 0.0, x);
        if (x && ring_static_inplane(&m, &road, x, &loads) >= 0) {
            *load = loads.rim_force[2];
            *mrim = m.rimfixed_mass;
            file_load[0] = p.load[0];
            file_load[1] = p.load[1];
            rc = 0;
        }
        free(x);
        ring_model_free_tables(&m);
    }
    if (f) teim_free(f);
    diag_free(&d);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: %s ADMRUN SOURCE_DIR WORK_DIR\n", argv[0]);
        return 2;
    }
    const char *admrun = argv[1], *src = argv[2], *work = argv[3];
    char dir[4096], tir[4096], path[8192];
    snprintf(dir, sizeof dir, "%s/ring_rig", work);
    snprintf(tir, sizeof tir, "%s/datasets/ring_rig/ftire_example.tir", src);

    double lib10 = NAN, lib20 = NAN, mrim = NAN, file_load[2] = {NAN, NAN};
    int lr = library_static_load(tir, 0.010, &lib10, &mrim, file_load);
    lr |= library_static_load(tir, 0.020, &lib20, &mrim, file_load);
    dc_require("ring_static solves the 10 and 20 mm equilibria", lr == 0, "status %d", lr);

    dc_csv csv;
    if (dc_run_and_read(admrun, src, dir, "datasets/ring_rig/ring_rig.adm", 0.08, 8, 1e-3, 0, &csv) == 0) {
        double f10 = at_time(&csv, "3.z", 0.01), f20 = at_time(&csv, "3.z", 0.08);
        printf("     deck Fz %.3f N at 10 mm, %.3f N at 20 mm; file %.0f / %.0f N; ring_static %.3f / %.3f N\n",
               f10, f20, file_load[0], file_load[1], lib10, lib20);
        dc_check("Fz at 10 mm vs stat_wheel_load_at_10_mm_defl (rel)", rel(f10, file_load[0]), 0.02);
        dc_check("Fz at 20 mm vs stat_wheel_load_at_20_mm_defl (rel)", rel(f20, file_load[1]), 0.02);
        dc_check("Fz at 10 mm vs ring_static (rel)", rel(f10, lib10), 0.005);
        dc_check("Fz at 20 mm vs ring_static (rel)", rel(f20, lib20), 0.005);
        dc_check("wheel centre at R0 - 20 mm at 0.08 s (mm)", fabs(at_time(&csv, "20.z", 0.08) - 306.0), 1e-6);
        double side = 0.0, hub = 0.0;
        for (int r = 0; r < csv.nrow; r++) {
            double t = dc_at(&csv, r, 0);
            side = fmax(side, fmax(fabs(at_time(&csv, "3.x", t)), fabs(at_time(&csv, "3.y", t))));
            side = fmax(side, fabs(at_time(&csv, "6.r2", t)) / 326.0);   /* N mm -> N at R0 */
            hub = fmax(hub, rel(at_time(&csv, "6.z", t), at_time(&csv, "3.z", t)));
        }
        dc_check("standstill: Fx, Fy and My / R0 below 1e-3 N", side, 1e-3);
        dc_check("REQTYP 6 hub Fz = REQTYP 3 contact Fz (rel)", hub, 1e-12);
    }
    dc_csv_free(&csv);

    /* (c) the CTI message */
    snprintf(path, sizeof path, "%s/ring_rig.msg", dir);
    char *msg = slurp(path);
    char want[128];
    snprintf(want, sizeof want, "CTI:   mass = %.4f kg", mrim);
    dc_require(".msg holds the CTI rim-mass message", msg && strstr(msg, "CTI: add the following mass properties to the rim"),
               "%s", path);
    dc_require(".msg CTI mass = the preprocessing's rim-fixed mass", msg && strstr(msg, want), "'%s'", want);
    free(msg);

    /* (d) statics refused, bad tire file */
    char cmd[40000], sdir[4096], log[8192];
    snprintf(sdir, sizeof sdir, "%s/ring_rig_static", work);
    dc_mkdirs(sdir);
    snprintf(log, sizeof log, "%s/run.log", sdir);
    snprintf(cmd, sizeof cmd, "'%s' '%s/datasets/ring_rig/ring_rig.adm' --static -o '%s' > '%s' 2>&1", admrun, src,
             sdir, log);
    int rc = system(cmd);
    char *text = slurp(log);
    dc_require("--static exits non-zero", rc != 0, "status %d", rc);
    dc_require("--static message names the flexible-ring tire", text && strstr(text, "flexible-ring (FTIRE) tire"),
               "%s", log);
    free(text);

    /* a copy of the deck's folder with a broken tire file (a negative number of belt segments) */
    char bdir[4096];
    snprintf(bdir, sizeof bdir, "%s/ring_rig_bad", work);
    dc_mkdirs(bdir);
    const char *files[] = {"ring_rig.adm", "ring_flat.rdf"};
    for (int i = 0; i < 2; i++) {
        snprintf(cmd, sizeof cmd, "cp '%s/datasets/ring_rig/%s' '%s/'", src, files[i], bdir);
        if (system(cmd) != 0) dc_require("copy the deck", 0, "%s", files[i]);
    }
    snprintf(cmd, sizeof cmd, "sed 's/number_belt_segments = 80/number_belt_segments = -5/' '%s' > '%s/ftire_example.tir'",
             tir, bdir);
    if (system(cmd) != 0) dc_require("write the bad tire file", 0, "%s", bdir);
    snprintf(log, sizeof log, "%s/run.log", bdir);
    snprintf(cmd, sizeof cmd, "'%s' '%s/ring_rig.adm' --end 0.01 --steps 1 -o '%s/out' > '%s' 2>&1", admrun, bdir, bdir, log);
    rc = system(cmd);
    text = slurp(log);
    dc_require("bad tire file exits non-zero", rc != 0, "status %d", rc);
    dc_require("bad tire file: file:line and the key named",
               text && strstr(text, "ftire_example.tir:") && strstr(text, "number_belt_segments"), "%s", log);
    if (text) printf("     %.*s", (int)strcspn(text, "\n") + 1, text);
    free(text);

    /* `tire eval` has no steady state of the ring to give: a clear refusal */
    snprintf(log, sizeof log, "%s/tire_eval.log", bdir);
    snprintf(cmd, sizeof cmd, "'%s' tire eval '%s' --fz 3000 > '%s' 2>&1", admrun, tir, log);
    rc = system(cmd);
    text = slurp(log);
    dc_require("tire eval of the ring exits non-zero", rc != 0, "status %d", rc);
    dc_require("tire eval says the belt's states need a deck run", text && strstr(text, "states of its own"), "%s", log);
    free(text);
    return dc_finish("deck.ring_rig_long");
}
