/* The command-file interpreter: files (the two styles, FILE/COMMAND nesting), the model and
 * its session, and the output (see acf/acf.h). */
#include "acf/acf_internal.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "parser/expr.h"
#include "solver/integrator_settings.h"
#include "solver/phase_timers.h"

#define ACF_MAX_DEPTH 16

char *acf_keep_string(acf_interp *in, char *s)
{
    if (!s) return NULL;
    if (in->nowned == in->cap_owned) {
        int cap = in->cap_owned ? 2 * in->cap_owned : 16;
        char **n = realloc(in->owned, sizeof *n * (size_t)cap);
        if (!n) { free(s); return NULL; }
        in->owned = n;
        in->cap_owned = cap;
    }
    in->owned[in->nowned++] = s;
    return s;
}

int acf_keep_program(acf_interp *in, expr_program *p)
{
    if (in->nprogs == in->cap_progs) {
        int cap = in->cap_progs ? 2 * in->cap_progs : 16;
        expr_program **n = realloc(in->progs, sizeof *n * (size_t)cap);
        if (!n) { expr_program_free(p); return -1; }
        in->progs = n;
        in->cap_progs = cap;
    }
    in->progs[in->nprogs++] = p;
    return 0;
}

static char *dup_str(const char *s)
{
    size_t n = strlen(s);
    char *c = malloc(n + 1);
    if (c) memcpy(c, s, n + 1);
    return c;
}

static double wall_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* The folder part of path ("" for none), with its trailing slash. */
static void dir_of(const char *path, char *out, size_t n)
{
    const char *slash = strrchr(path, '/');
    size_t len = slash ? (size_t)(slash - path) + 1 : 0;
    if (len >= n) len = n - 1;
    memcpy(out, path, len);
    out[len] = '\0';
}

static int has_extension(const char *name)
{
    const char *slash = strrchr(name, '/'), *dot = strrchr(name, '.');
    return dot && (!slash || dot > slash) && dot[1] != '\0' && dot != name;
}

/* name[.ext] next to dir first, then as given (relative to the current directory). */
static int find_file(const char *name, const char *ext, const char *dir, char *out, size_t n)
{
    char with_ext[1024];
    snprintf(with_ext, sizeof with_ext, "%s%s", name, has_extension(name) ? "" : ext);
    if (with_ext[0] != '/' && dir[0]) {
        snprintf(out, n, "%s%s", dir, with_ext);
        if (file_exists(out)) return 1;
    }
    snprintf(out, n, "%s", with_ext);
    return file_exists(out);
}

static void close_output(acf_interp *in, int ok)
{
    if (!in->of) return;
    if (output_files_close(in->of, ok) && ok)
        fprintf(stderr, "admrun: error: the output files %s.* could not be completed\n", in->prefix);
    in->of = NULL;
    in->log = in->opt->log;
    in->so.log = in->log;
}

static void unload_model(acf_interp *in, int ok)
{
    close_output(in, ok);
    sim_session_free(in->s);
    in->s = NULL;
    model_free(in->m);
    in->m = NULL;
    for (int k = 0; k < in->nprogs; k++) expr_program_free(in->progs[k]);
    in->nprogs = 0;
    adm_deck_free(in->deck);
    in->deck = NULL;
}

int acf_load_model(acf_interp *in, const char *name, const char *dir, const char *prefix, src_loc loc)
{
    char path[1100];
    if (!find_file(name, ".adm", dir, path, sizeof path)) {
        char tried[1100];
        snprintf(tried, sizeof tried, "%s%s", name, has_extension(name) ? "" : ".adm");
        if (dir[0] && tried[0] != '/')
            diag_error(in->d, loc, "dataset '%s' not found (looked in '%s' next to the command file "
                       "and in the current directory)", tried, dir);
        else
            diag_error(in->d, loc, "dataset '%s' not found", tried);
        return -1;
    }
    unload_model(in, 1);
    int before = in->d->errors;
    in->deck = adm_deck_read_file(path, in->d);
    if (!in->deck) { diag_error(in->d, loc, "out of memory reading '%s'", path); return -1; }
    if (in->d->errors > before) {
        diag_error(in->d, loc, "the dataset '%s' has errors (above)", path);
        return -1;
    }
    in->m = model_compile(in->deck, in->d);
    if (!in->m) {
        diag_error(in->d, loc, "the dataset '%s' could not be compiled (above)", path);
        return -1;
    }
    /* the dataset's own INTEGRATOR statement applies before the commands' settings */
    sim_options_from_deck(in->deck, &in->so, in->so.log);
    char err[512] = "";
    static_settings_default(&in->st);
    if (static_settings_from_deck(in->deck, &in->st, err, sizeof err)) {
        diag_error(in->d, loc, "%s", err);
        return -1;
    }
    kinematic_settings_default(&in->ks);
    if (kinematic_settings_from_deck(in->deck, &in->ks, err, sizeof err)) {
        diag_error(in->d, loc, "%s", err);
        return -1;
    }
    snprintf(in->model_name, sizeof in->model_name, "%s", path);
    /* output prefix: as given, else the dataset's base name; in output_dir or the current one */
    if (prefix && prefix[0]) {
        snprintf(in->base, sizeof in->base, "%s", prefix);
    } else {
        const char *slash = strrchr(name, '/');
        snprintf(in->base, sizeof in->base, "%s", slash ? slash + 1 : name);
        size_t bl = strlen(in->base);
        if (bl > 4 && (strcmp(in->base + bl - 4, ".adm") == 0 || strcmp(in->base + bl - 4, ".ADM") == 0))
            in->base[bl - 4] = '\0';
    }
    const char *od = in->opt->output_dir;
    snprintf(in->prefix, sizeof in->prefix, "%s%s%s", od ? od : "", od ? "/" : "", in->base);
    if (in->opt->log) fprintf(in->opt->log, "admrun: model %s, output prefix %s\n", path, in->prefix);
    /* the output files open with the model, so a run that fails before its first analysis
       still leaves them (headers, the .msg with the commands) */
    in->of = output_files_open(in->m, od, in->base, in->opt->log, err, sizeof err);
    if (!in->of) {
        diag_error(in->d, loc, "%s", err);
        return -1;
    }
    in->log = output_files_log(in->of);
    in->so.log = in->log;
    return 0;
}

int acf_need_model(acf_interp *in, const acf_command *c)
{
    if (in->m) return 0;
    diag_error(in->d, c->loc, "%s: no model is loaded (name the dataset on line 1 of the command "
               "file or with FILE/MODEL=)", c->name);
    return -1;
}

sim_session *acf_session(acf_interp *in, const acf_command *c, const sim_run *first)
{
    if (in->s) return in->s;
    sim_options o = in->so;
    /* the first analysis' output rate sets the multiplier scaling (dae_data.mult_scale) */
    if (first) {
        double end = first->end > 0 ? first->end : first->duration;
        o.t_end = end;
        o.steps = first->steps > 0 ? first->steps : first->dtout > 0 ? (int)(end / first->dtout + 0.5) : 0;
    }
    char err[512] = "";
    in->s = sim_session_create(in->m, &o, err, sizeof err);
    if (!in->s) diag_error(in->d, c->loc, "%s: %s", c->name, err);
    return in->s;
}

void acf_model_changed(acf_interp *in)
{
    if (in->s) sim_session_model_changed(in->s);
}

int acf_output_row(void *ctx, dae_data *d, double t, const double *y, const double *yp)
{
    (void)yp;
    acf_interp *in = ctx;
    if (output_files_step(in->of, d, t, y, yp)) return -1;
    if (in->opt->progress) {
        double now = wall_seconds();
        if (now - in->last_progress > 0.2) {
            sim_stats st;
            sim_session_stats(in->s, &st);
            fprintf(stderr, "\r  simulated time %-12.6g  %8ld steps  %8.1f s wall   ", t, st.steps,
                    now - in->wall_start);
            in->last_progress = now;
            in->progress_shown = 1;
        }
    }
    return 0;
}

int acf_execute(acf_interp *in, const acf_line *l)
{
    acf_command c;
    if (acf_parse_command(l, &c, in->d)) return -1;
    int before = in->d->errors;
    int rc = acf_dispatch(in, &c);
    if (in->progress_shown) { fputc('\n', stderr); in->progress_shown = 0; }
    return rc || in->d->errors > before ? -1 : 0;
}

int acf_run_commands(acf_interp *in, const char *path, src_loc from)
{
    if (in->depth >= ACF_MAX_DEPTH) {
        diag_error(in->d, from, "FILE/COMMAND= nested more than %d deep (a file including itself?)", ACF_MAX_DEPTH);
        return -1;
    }
    char *name = acf_keep_string(in, dup_str(path));
    if (!name) { diag_error(in->d, from, "out of memory"); return -1; }
    acf_lexer lx;
    if (acf_lexer_open(&lx, path, name)) {
        diag_error(in->d, from, "cannot read command file '%s': %s", path, strerror(errno));
        return -1;
    }
    in->depth++;
    int rc = 0;
    acf_line l;
    while (!in->stopped && acf_lexer_next(&lx, &l)) {
        rc = acf_execute(in, &l);
        acf_line_free(&l);
        if (rc) break;
    }
    in->depth--;
    acf_lexer_close(&lx);
    return rc;
}

/* Line 1 (and 2) of the top-level file: the names of the classic style, or a command. */
static int run_top_file(acf_interp *in, const char *path)
{
    char *name = acf_keep_string(in, dup_str(path));
    if (!name) { fprintf(stderr, "admrun: out of memory\n"); return -1; }
    src_loc file_loc = { name, 0, 0 };
    acf_lexer lx;
    if (acf_lexer_open(&lx, path, name)) {
        diag_error(in->d, file_loc, "cannot read the command file: %s", strerror(errno));
        return -1;
    }
    char dir[1024];
    dir_of(path, dir, sizeof dir);
    int rc = 0;
    acf_line l1;
    if (!acf_lexer_raw_line(&lx, &l1)) {
        diag_error(in->d, file_loc, "the command file is empty (line 1 names the dataset)");
        acf_lexer_close(&lx);
        return -1;
    }
    char word[ACF_WORD_MAX];
    size_t w = acf_leading_word(l1.text, word, sizeof word);
    size_t after = w;
    while (l1.text[after] == ' ' || l1.text[after] == '\t') after++;
    int is_command = w > 0 && (l1.text[after] == '/' || l1.text[after] == ',' || l1.text[after] == '\0')
                     && acf_is_command_name(word) && (l1.text[after] != '\0' || strcmp(word, "STOP") == 0);
    if (l1.len == 0) {
        /* Adams View style: no model named yet, FILE/MODEL= follows */
    } else if (is_command) {
        rc = acf_execute(in, &l1);
    } else {
        acf_line l2;
        int has2 = acf_lexer_raw_line(&lx, &l2);
        char *prefix = has2 && l2.len ? dup_str(l2.text) : NULL;
        rc = acf_load_model(in, l1.text, dir, prefix, l1.loc[0]);
        free(prefix);
        if (has2) acf_line_free(&l2);
    }
    acf_line_free(&l1);
    acf_line l;
    in->depth = 1;
    while (rc == 0 && !in->stopped && acf_lexer_next(&lx, &l)) {
        rc = acf_execute(in, &l);
        acf_line_free(&l);
    }
    acf_lexer_close(&lx);
    return rc;
}

int acf_run_file(const char *acf_path, const acf_options *opt)
{
    diag_list d;
    diag_init(&d, stderr);
    acf_interp in;
    memset(&in, 0, sizeof in);
    in.opt = opt;
    in.d = &d;
    in.log = opt->log;
    in.so.log = opt->log;
    in.wall_start = wall_seconds();
    int rc = run_top_file(&in, acf_path);
    if (rc == 0 && in.s && in.log) {
        sim_stats st;
        sim_session_stats(in.s, &st);
        fprintf(in.log, "admrun: run ended at t = %g: %ld steps, %ld residual evaluations, %ld Jacobians; "
                "wrote %s.{csv,req,res,out,msg}\n", st.t_reached, st.steps, st.resevals, st.jacevals, in.prefix);
        fprintf(in.log, "admrun: integrator: %ld Newton iterations, %ld Newton convergence failures, "
                "%ld error test failures\n", st.nliters, st.convfails, st.errfails);
        phase_timers_print(in.log);
    } else if (rc && in.of) {
        fprintf(stderr, "admrun: the output written so far is kept in %s.{csv,req,res,out,msg}\n", in.prefix);
    }
    unload_model(&in, rc == 0 && d.errors == 0);
    free(in.progs);
    for (int k = 0; k < in.nowned; k++) free(in.owned[k]);
    free(in.owned);
    int errors = d.errors;
    diag_free(&d);
    return rc || errors ? 1 : 0;
}
