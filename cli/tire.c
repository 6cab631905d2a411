/* `admrun tire eval` (and `admrun tire plot`): a tire model's steady-state response over a grid
 * of loads and slips, without a deck.  The grid is the cartesian product of the value lists;
 * rows are ordered fz outermost, then kappa, alpha, gamma, vx innermost.  Inputs are SI and
 * radians (a value ending in d or D is in degrees, for the angles alpha and gamma), ISO W axes.
 *
 * The evaluation is the model's steady state after the start-up: time = infinity, so the
 * USE_MODE smoothing of the first 0.1 s has no effect here.  The slip velocities follow from the
 * slips: Vsx = -kappa |vx|, Vsy = tan(alpha) |vx|, and the spin from Vsx = vx - Omega Re with the
 * model's Re at the penetration that carries fz. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cli/cli.h"
#include "cli/tire_cli.h"
#include "parser/teimorbit.h"
#include "road/road.h"
#include "tire/file_lookup.h"
#include "tire/tire_model.h"

#define DEG 0.017453292519943295769 /* pi / 180 */
#define MAX_VALUES 100000

static void tire_usage(FILE *out)
{
    fputs("usage: admrun tire eval FILE.tir [--road FILE.rdf] --fz LIST [--kappa LIST]\n"
          "                        [--alpha LIST] [--gamma LIST] [--vx LIST] [--phit VALUE]\n"
          "                        [--side left|right] [--use-mode N]\n"
          "       LIST is a,b,c or START:STOP:COUNT (COUNT points, both ends included); SI and\n"
          "       radians, degrees when an angle ends in d or D.  CSV to stdout, columns\n"
          "       fz,kappa,alpha,gamma,vx,fx,fy,mz,mx,my and the model's channels.\n"
          "       admrun tire plot FILE.tir [--road FILE.rdf] [--fz LIST] [--gamma G] [--vx V]\n"
          "                        -o OUT.svg   Fx-kappa, Fy-alpha, Mz-alpha, friction ellipse\n",
          out);
}

/* One number of a list; *deg set when it ends in d/D. */
static int parse_number(const char *text, size_t len, int angle, const char *option, double *out)
{
    char buf[64];
    if (len == 0 || len >= sizeof buf) {
        fprintf(stderr, "admrun: error: %s: '%.*s' is not a number\n", option, (int)len, text);
        return 0;
    }
    memcpy(buf, text, len);
    buf[len] = '\0';
    double scale = 1.0;
    if (buf[len - 1] == 'd' || buf[len - 1] == 'D') {
        if (!angle) {
            fprintf(stderr, "admrun: error: %s: '%s': degrees (a trailing d) only for --alpha and "
                            "--gamma\n", option, buf);
            return 0;
        }
        buf[len - 1] = '\0';
        scale = DEG;
    }
    char *end;
    errno = 0;
    double v = strtod(buf, &end);
    if (end == buf || *end != '\0' || errno == ERANGE || !isfinite(v)) {
        fprintf(stderr, "admrun: error: %s: '%.*s' is not a number\n", option, (int)len, text);
        return 0;
    }
    *out = v * scale;
    return 1;
}

int tire_cli_parse_list(const char *option, const char *text, int angle, value_list *l)
{
    l->option = option;
    l->n = 0;
    const char *c1 = strchr(text, ':');
    if (c1) {
        const char *c2 = strchr(c1 + 1, ':');
        if (!c2 || strchr(c2 + 1, ':') || strchr(text, ',')) {
            fprintf(stderr, "admrun: error: %s: a range is START:STOP:COUNT, got '%s'\n", option, text);
            return 0;
        }
        double a, b;
        if (!parse_number(text, (size_t)(c1 - text), angle, option, &a)) return 0;
        if (!parse_number(c1 + 1, (size_t)(c2 - c1 - 1), angle, option, &b)) return 0;
        char *end;
        long count = strtol(c2 + 1, &end, 10);
        if (end == c2 + 1 || *end != '\0' || count < 1 || count > MAX_VALUES) {
            fprintf(stderr, "admrun: error: %s: COUNT must be an integer 1..%d, got '%s'\n", option,
                    MAX_VALUES, c2 + 1);
            return 0;
        }
        if (count == 1 && a != b) {
            fprintf(stderr, "admrun: error: %s: COUNT 1 needs START = STOP\n", option);
            return 0;
        }
        l->v = malloc(sizeof(double) * (size_t)count);
        if (!l->v) return 0;
        for (long i = 0; i < count; i++)
            l->v[i] = count == 1 ? a : (i == count - 1 ? b : a + (b - a) * (double)i / (double)(count - 1));
        l->n = (int)count;
        return 1;
    }
    int n = 1;
    for (const char *p = text; *p; p++) n += *p == ',';
    if (n > MAX_VALUES) {
        fprintf(stderr, "admrun: error: %s: more than %d values\n", option, MAX_VALUES);
        return 0;
    }
    l->v = malloc(sizeof(double) * (size_t)n);
    if (!l->v) return 0;
    const char *p = text;
    for (int i = 0; i < n; i++) {
        const char *e = strchr(p, ',');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        if (!parse_number(p, len, angle, option, &l->v[i])) return 0;
        p = e ? e + 1 : p + len;
    }
    l->n = n;
    return 1;
}

int tire_cli_single(value_list *l, const char *option, double v)
{
    l->option = option;
    l->v = malloc(sizeof(double));
    if (!l->v) return 0;
    l->v[0] = v;
    l->n = 1;
    return 1;
}

int tire_cli_parse_args(int argc, char **argv, int first, int plot, eval_args *a)
{
    memset(a, 0, sizeof *a);
    for (int i = first; i < argc; i++) {
        /* `--opt value` or `--opt=value` (the second form for lists that start with '-'). */
        char name[32];
        const char *o = argv[i], *inline_value = NULL;
        const char *eq = strncmp(o, "--", 2) == 0 ? strchr(o, '=') : NULL;
        if (eq && (size_t)(eq - o) < sizeof name) {
            memcpy(name, o, (size_t)(eq - o));
            name[eq - o] = '\0';
            o = name;
            inline_value = eq + 1;
        }
        const char **slot = NULL;
        if (strcmp(o, "--road") == 0) slot = &a->rdf;
        else if (strcmp(o, "--fz") == 0) slot = &a->fz;
        else if (strcmp(o, "--kappa") == 0 && !plot) slot = &a->kappa;
        else if (strcmp(o, "--alpha") == 0 && !plot) slot = &a->alpha;
        else if (strcmp(o, "--gamma") == 0) slot = &a->gamma;
        else if (strcmp(o, "--vx") == 0) slot = &a->vx;
        else if (strcmp(o, "--phit") == 0) slot = &a->phit;
        else if (strcmp(o, "--side") == 0) slot = &a->side;
        else if (strcmp(o, "-o") == 0 && plot) slot = &a->out_svg;
        else if (strcmp(o, "--use-mode") == 0) {
            char *end;
            if (!inline_value && i + 1 >= argc) { fprintf(stderr, "admrun: error: --use-mode needs a value\n"); return 0; }
            const char *text = inline_value ? inline_value : argv[++i];
            long v = strtol(text, &end, 10);
            if (*text == '\0' || *end != '\0' || v < -1000 || v > 1000) {
                fprintf(stderr, "admrun: error: --use-mode: '%s' is not an integer\n", text);
                return 0;
            }
            a->use_mode = (int)v;
            a->have_use_mode = 1;
            continue;
        } else if (o[0] == '-' && o[1] != '\0') {
            fprintf(stderr, "admrun: error: tire %s: unknown option '%s'\n", plot ? "plot" : "eval", o);
            return 0;
        } else if (inline_value) {
            fprintf(stderr, "admrun: error: tire: unknown option '%s'\n", argv[i]);
            return 0;
        } else if (a->tir) {
            fprintf(stderr, "admrun: error: more than one tire property file ('%s' and '%s')\n", a->tir, o);
            return 0;
        } else {
            a->tir = o;
            continue;
        }
        if (inline_value) {
            *slot = inline_value;
            continue;
        }
        if (i + 1 >= argc) {
            fprintf(stderr, "admrun: error: %s needs a value\n", o);
            return 0;
        }
        *slot = argv[++i];
    }
    if (!a->tir) { fprintf(stderr, "admrun: error: tire: no tire property file given\n"); return 0; }
    if (!a->fz && !plot) { fprintf(stderr, "admrun: error: tire eval: --fz is required\n"); return 0; }
    if (plot && !a->out_svg) { fprintf(stderr, "admrun: error: tire plot: -o OUT.svg is required\n"); return 0; }
    if (a->side && strcmp(a->side, "left") != 0 && strcmp(a->side, "right") != 0) {
        fprintf(stderr, "admrun: error: --side is left or right, got '%s'\n", a->side);
        return 0;
    }
    return 1;
}

/* A property file named on the command line is looked for as a deck's STRING would be
   (tire/file_lookup.h: the current directory, then --path, then $ADMRUN_PATH); when it is
   nowhere, the name as given, so the reader's own "cannot open" error names it. */
static const char *find_property_file(const char *name, char *path, size_t n)
{
    char why[1024];
    return file_lookup_find(name, NULL, path, n, why, sizeof why) == 0 ? path : name;
}

int tire_cli_load(const eval_args *a, loaded_tire *t, diag_list *d)
{
    char tir_path[4096], rdf_path[4096];
    teim_file *f = teim_read_file(find_property_file(a->tir, tir_path, sizeof tir_path), d);
    if (!f) return 0;
    int ok = d->errors == 0 && tire_instance_load(f, d, &t->inst) == 0;
    if (ok) {
        const teim_block *model = teim_find_block(f, "MODEL");
        t->longvl = teim_get_number_si(f, model, "LONGVL", "length/time", 10.0, NULL);
        t->side = TIRE_SIDE_LEFT;
        const char *ts = teim_get_string(model, "TYRESIDE", NULL);
        if (ts && teim_name_eq(ts, "RIGHT")) t->side = TIRE_SIDE_RIGHT;
    }
    teim_free(f);
    if (ok && t->inst.ops->eval_internal) {
        /* tire/tire_model.h "Models with internal states": no steady state without a run */
        src_loc file_only = {a->tir, 0, 0};
        diag_error(d, file_only, "the %s tire has states of its own (its belt), which only a deck run "
                   "integrates: `tire eval` and `tire plot` evaluate steady states; run the tire in a "
                   "deck (e.g. datasets/ring_rig/ring_rig.adm)", t->inst.ops->name);
        tire_instance_free(&t->inst);
        return 0;
    }
    if (!ok) return 0;
    if (a->side) t->side = strcmp(a->side, "right") == 0 ? TIRE_SIDE_RIGHT : TIRE_SIDE_LEFT;
    t->mu_road = 1.0;
    if (a->rdf) {
        road r;
        if (road_load_file(find_property_file(a->rdf, rdf_path, sizeof rdf_path), d, &r) != 0) {
            tire_instance_free(&t->inst);
            return 0;
        }
        road_point p;
        /* The road's MU under the tire: at the reference origin (a rig has no position). */
        if (road_query(&r, 0.0, 0.0, &p) == 0) t->mu_road = p.mu;
        road_free(&r);
    }
    return 1;
}

/* The model's input at one grid point. */
void tire_cli_input(const loaded_tire *t, const eval_args *a, double fz, double kappa,
                       double alpha, double gamma, double vx, double phit, tire_input *in)
{
    const tire_model_ops *ops = t->inst.ops;
    memset(in, 0, sizeof *in);
    in->vertical = TIRE_FZ_GIVEN;
    in->fz = fz;
    in->rho = ops->penetration_at_load(t->inst.model, fz);
    in->kappa = kappa;
    in->alpha = alpha;
    in->gamma = gamma;
    in->phit = phit;
    in->vcx = vx;
    in->vsx = -kappa * fabs(vx);
    in->vsy = tan(alpha) * fabs(vx);
    double re = ops->rolling_radius(t->inst.model, in->rho, fz);
    in->omega = re > 0 ? (vx - in->vsx) / re : 0.0;
    in->mu_road = t->mu_road;
    in->time = INFINITY;
    in->side = t->side;
    in->use_mode = a->have_use_mode ? a->use_mode : TIRE_USE_MODE_FILE;
}

static int tire_eval(int argc, char **argv, int first)
{
    eval_args a;
    if (!tire_cli_parse_args(argc, argv, first, 0, &a)) return 2;
    value_list fz = {0}, kappa = {0}, alpha = {0}, gamma = {0}, vx = {0}, phit = {0};
    int rc = 2;
    diag_list d;
    diag_init(&d, stderr);
    loaded_tire t;
    memset(&t, 0, sizeof t);
    if (!tire_cli_parse_list("--fz", a.fz, 0, &fz)) goto done;
    if (!(a.kappa ? tire_cli_parse_list("--kappa", a.kappa, 0, &kappa) : tire_cli_single(&kappa, "--kappa", 0))) goto done;
    if (!(a.alpha ? tire_cli_parse_list("--alpha", a.alpha, 1, &alpha) : tire_cli_single(&alpha, "--alpha", 0))) goto done;
    if (!(a.gamma ? tire_cli_parse_list("--gamma", a.gamma, 1, &gamma) : tire_cli_single(&gamma, "--gamma", 0))) goto done;
    if (!(a.phit ? tire_cli_parse_list("--phit", a.phit, 0, &phit) : tire_cli_single(&phit, "--phit", 0))) goto done;
    if (phit.n != 1) {
        fprintf(stderr, "admrun: error: --phit takes one value (it is not a column of the output)\n");
        goto done;
    }
    rc = 1;
    if (!tire_cli_load(&a, &t, &d)) goto done;
    rc = 2;
    if (!(a.vx ? tire_cli_parse_list("--vx", a.vx, 0, &vx) : tire_cli_single(&vx, "--vx", t.longvl))) goto loaded;
    double rows = (double)fz.n * kappa.n * alpha.n * gamma.n * vx.n;
    if (rows > 1e7) {
        fprintf(stderr, "admrun: error: tire eval: %.0f grid points is too many (at most 1e7)\n", rows);
        goto loaded;
    }
    const tire_model_ops *ops = t.inst.ops;
    printf("fz,kappa,alpha,gamma,vx,fx,fy,mz,mx,my");
    int nch = 0;
    for (; ops->channel_names && ops->channel_names[nch] && nch < TIRE_MAX_CHANNELS; nch++)
        printf(",%s", ops->channel_names[nch]);
    printf("\n");
    rc = 0;
    for (int i = 0; i < fz.n; i++)
        for (int j = 0; j < kappa.n; j++)
            for (int k = 0; k < alpha.n; k++)
                for (int g = 0; g < gamma.n; g++)
                    for (int v = 0; v < vx.n; v++) {
                        tire_input in;
                        tire_output out;
                        tire_cli_input(&t, &a, fz.v[i], kappa.v[j], alpha.v[k], gamma.v[g], vx.v[v],
                                   phit.v[0], &in);
                        if (ops->eval_steady(t.inst.model, &in, &out) != 0) {
                            fprintf(stderr, "admrun: error: %s: the model cannot evaluate fz=%.17g "
                                    "kappa=%.17g alpha=%.17g gamma=%.17g vx=%.17g\n", a.tir,
                                    fz.v[i], kappa.v[j], alpha.v[k], gamma.v[g], vx.v[v]);
                            rc = 1;
                        }
                        printf("%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", fz.v[i],
                               kappa.v[j], alpha.v[k], gamma.v[g], vx.v[v], out.fx, out.fy, out.mz,
                               out.mx, out.my);
                        for (int c = 0; c < nch; c++) printf(",%.17g", out.channel[c]);
                        printf("\n");
                    }
    if (fflush(stdout) != 0) rc = 1;
loaded:
    tire_instance_free(&t.inst);
done:
    free(fz.v);
    free(kappa.v);
    free(alpha.v);
    free(gamma.v);
    free(vx.v);
    free(phit.v);
    diag_free(&d);
    return rc;
}

int cli_tire_main(int argc, char **argv, int first)
{
    if (first >= argc || strcmp(argv[first], "--help") == 0 || strcmp(argv[first], "-h") == 0) {
        tire_usage(first >= argc ? stderr : stdout);
        return first >= argc ? 2 : 0;
    }
    if (strcmp(argv[first], "eval") == 0) return tire_eval(argc, argv, first + 1);
    if (strcmp(argv[first], "plot") == 0) return cli_tire_plot(argc, argv, first + 1);
    fprintf(stderr, "admrun: error: tire: unknown sub-command '%s' (eval, plot)\n", argv[first]);
    tire_usage(stderr);
    return 2;
}
