/* PROPERTY_FILE_FORMAT -> tire model.  Adding a model: one extern and one table entry. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tire/tire_model.h"

extern const tire_model_ops tire_model_fiala;
extern const tire_model_ops tire_model_pac2002;
extern const tire_model_ops tire_model_lugre;
extern const tire_model_ops tire_model_uatire;
extern const tire_model_ops tire_model_pac89;
extern const tire_model_ops tire_model_pac94;
extern const tire_model_ops tire_model_521;
extern const tire_model_ops tire_model_pacmc;
extern const tire_model_ops tire_model_ring;

static const tire_model_ops *const known_models[] = {
    &tire_model_fiala,
    &tire_model_pac2002,
    &tire_model_lugre,
    &tire_model_uatire,
    &tire_model_pac89,
    &tire_model_pac94,
    &tire_model_521,
    &tire_model_pacmc,
    &tire_model_ring,
    NULL,
};

const tire_model_ops *const *tire_model_list(void) { return known_models; }

const tire_model_ops *tire_model_for_format(const char *format)
{
    if (!format) return NULL;
    for (int i = 0; known_models[i]; i++)
        for (int k = 0; known_models[i]->formats[k]; k++)
            if (teim_name_eq(format, known_models[i]->formats[k])) return known_models[i];
    return NULL;
}

int tire_instance_load(const teim_file *f, diag_list *d, tire_instance *inst)
{
    const teim_block *model = teim_find_block(f, "MODEL");
    /* Locations must point at the caller's path string (f->name is freed with f). */
    src_loc file_only = {f->nblocks > 0 ? f->blocks[0].loc.file : f->name, 0, 0};
    if (!model) {
        diag_error(d, file_only, "no [MODEL] block: the tire model is named by "
                                 "[MODEL] PROPERTY_FILE_FORMAT");
        return -1;
    }
    const teim_key *k = teim_find_key(model, "PROPERTY_FILE_FORMAT");
    if (!k) {
        diag_error(d, model->loc, "[MODEL] has no key PROPERTY_FILE_FORMAT (the tire model to use)");
        return -1;
    }
    const tire_model_ops *ops = tire_model_for_format(k->value.text);
    if (!ops) {
        char known[256] = "";
        size_t n = 0;
        for (int i = 0; known_models[i]; i++)
            for (int j = 0; known_models[i]->formats[j]; j++)
                n += (size_t)snprintf(known + n, n < sizeof known ? sizeof known - n : 0, "%s'%s'",
                                      n ? ", " : "", known_models[i]->formats[j]);
        diag_error(d, k->value.loc, "[MODEL] PROPERTY_FILE_FORMAT = '%.60s' is not a tire model "
                                    "admrun knows (known: %s)", k->value.text, known);
        return -1;
    }
    int errors_before = d->errors;
    void *m = ops->load(f, d);
    if (!m || d->errors > errors_before) {
        if (m) ops->free(m);
        return -1;
    }
    inst->ops = ops;
    inst->model = m;
    return 0;
}

int tire_instance_load_file(const char *path, diag_list *d, tire_instance *inst)
{
    int errors_before = d->errors;
    teim_file *f = teim_read_file(path, d);
    if (!f) return -1;
    int rc = -1;
    if (d->errors == errors_before) rc = tire_instance_load(f, d, inst);
    teim_free(f);
    return rc;
}

void tire_instance_free(tire_instance *inst)
{
    if (inst && inst->ops && inst->model) inst->ops->free(inst->model);
    if (inst) {
        inst->ops = NULL;
        inst->model = NULL;
    }
}

double tire_startup_smoothing(double time)
{
    /* STEP(t, 0, 0, 0.1, 1): h = t/0.1, h^2 (3 - 2h) between the ends. */
    const double t_end = 0.1;
    if (!(time > 0)) return 0.0;
    if (time >= t_end) return 1.0;
    double h = time / t_end;
    return h * h * (3.0 - 2.0 * h);
}

void tire_output_smooth_startup(tire_output *out, double time)
{
    double s = tire_startup_smoothing(time);
    out->fx *= s;
    out->fy *= s;
    out->mz *= s;
}

int tire_output_finite_or_clear(tire_output *out)
{
    if (isfinite(out->fx) && isfinite(out->fy) && isfinite(out->fz) && isfinite(out->mz)) return 0;
    memset(out, 0, sizeof *out);
    return -1;
}
