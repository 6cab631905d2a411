/* deck.tire_camber_sign: the sign of the inclination angle, independent of any model's own
 * conventions.  The single-tire rig of datasets/tire_rig (tire_rig.adm, 4000 N, 10 m/s) is
 * rewritten with the steer at 0 (zero slip angle) and the wheel's spin axis, MARKER/1's y and
 * the two spin-bearing markers' z, turned about ground x by +3 deg or -3 deg (REULER 0, g, 0 and
 * 0, g - 90, 0): for +3 deg the spin axis is (0, cos 3, sin 3), the top of the wheel leans to -y
 * (to the right seen from behind).  The rig holds this inclination exactly whatever the slider's
 * height, so:
 *   - ISO 8855 / TYDEX (a rotation about x of W): the request channel REQTYP 2 z = +3 deg and
 *     REQTYP 5 z (SAE, the same inclination, radians) = +3 deg in rad, to 1e-9 relative;
 *   - physics: the camber thrust of a tire points towards the side it leans to, so the part of
 *     Fy (REQTYP 3 y, ISO W) odd in the inclination, Fy(+3) - Fy(-3), is < 0 (the difference
 *     removes conicity and ply steer, which do not change sign with the lean, and any
 *     mirroring of a tire fitted on the other side: that flips gamma and Fy together).
 * For PAC2002 (the rig's 185/80 R14 file, ISO), Pacejka '89 (the seed's example, SAE),
 * UA-Tire (tests/data/tires/uatire/ua_rig.tir, SAE) and 5.2.1 (the seed's INTERPOLATION file,
 * SAE tables).  The spin is set near free rolling with each file's rolling radius at 4000 N. */
#include "deck_check.h"

typedef struct camber_case {
    const char *name;    /* deck basename */
    const char *tire;    /* property file, relative to the source directory */
    double height;       /* mm, wheel centre near the static loaded radius */
    double spin;         /* rad/s, about 10 m/s / Re at 4000 N */
} camber_case;

static const camber_case cases[] = {
    {"pac2002", "datasets/tire_rig/rig_pac2002_185_80R14.tir", 353.0, 10000.0 / 367.98},
    {"pac89", "tests/data/tires/seed/pac89_example.tir", 309.5, 10000.0 / 309.5},
    {"uatire", "tests/data/tires/uatire/ua_rig.tir", 274.0, 10000.0 / 274.0},
    {"t521", "tests/data/tires/seed/521_interpol.tir", 295.2, 10000.0 / 295.2},
};

/* Replaces the first occurrence of `from` by `to` in buf (size cap); 0 if not found. */
static int replace(char *buf, size_t cap, const char *from, const char *to)
{
    char *p = strstr(buf, from);
    if (!p) return 0;
    size_t lf = strlen(from), lt = strlen(to), rest = strlen(p + lf);
    if (strlen(buf) - lf + lt + 1 > cap) return 0;
    memmove(p + lt, p + lf, rest + 1);
    memcpy(p, to, lt);
    return 1;
}

static char *read_all(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 65536);
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) { free(b); b = NULL; }
    if (b) b[n] = '\0';
    fclose(f);
    return b;
}

/* Writes dir/NAME_{p,m}.adm: the rig with this tire at inclination gdeg; 0 on success. */
static int write_deck(const char *src, const char *dir, const camber_case *c, double gdeg,
                      char *base, size_t nbase)
{
    char path[8192], text[4096];
    snprintf(path, sizeof path, "%s/datasets/tire_rig/tire_rig.adm", src);
    char *deck = read_all(path);
    if (!deck) return -1;
    size_t cap = strlen(deck) + 65536;
    int ok = 1;
    char qp[64];
    snprintf(qp, sizeof qp, ", QP = 0, 0, %.3f", c->height);
    while (strstr(deck, ", QP = 0, 0, 297")) ok &= replace(deck, cap, ", QP = 0, 0, 297", qp);
    snprintf(text, sizeof text, "MARKER/1\n, PART = 5\n, QP = 0, 0, %.3f\n, REULER = 0D, %.1fD, 0D",
             c->height, gdeg);
    char old1[128];
    snprintf(old1, sizeof old1, "MARKER/1\n, PART = 5\n%s\n, REULER = 0D, 0D, 0D", qp);
    ok &= replace(deck, cap, old1, text);
    for (int m = 0; m < 2; m++) {
        const char *mk = m == 0 ? "MARKER/42\n, PART = 4\n" : "MARKER/51\n, PART = 5\n";
        char o[160], n[160];
        snprintf(o, sizeof o, "%s%s\n, REULER = 0D, -90D, 0D", mk, qp);
        snprintf(n, sizeof n, "%s%s\n, REULER = 0D, %.1fD, 0D", mk, qp, gdeg - 90.0);
        ok &= replace(deck, cap, o, n);
    }
    ok &= replace(deck, cap, ", FUNCTION = -3D", ", FUNCTION = 0D");
    snprintf(text, sizeof text, ", FUNCTION = %.12g", c->spin);
    ok &= replace(deck, cap, ", FUNCTION = 1.02 * 10000.0 / (309.9 - 4000.0 / 310.0)", text);
    snprintf(text, sizeof text, ", STRING = %s/%s", src, c->tire);
    ok &= replace(deck, cap, ", STRING = rig_fiala.tir", text);
    snprintf(text, sizeof text, ", STRING = %s/datasets/tire_rig/rig_flat.rdf", src);
    ok &= replace(deck, cap, ", STRING = rig_flat.rdf", text);
    snprintf(base, nbase, "camber_%s_%s.adm", c->name, gdeg > 0 ? "right" : "left");
    snprintf(path, sizeof path, "%s/%s", dir, base);
    FILE *f = ok && dc_mkdirs(dir) == 0 ? fopen(path, "w") : NULL;
    if (f) {
        fputs(deck, f);
        fclose(f);
    }
    free(deck);
    return f ? 0 : -1;
}

static double last(const dc_csv *c, const char *name)
{
    int k = dc_col(c, name);
    return k >= 0 ? dc_at(c, c->nrow - 1, k) : NAN;
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: %s ADMRUN SOURCE_DIR WORK_DIR\n", argv[0]);
        return 2;
    }
    const char *admrun = argv[1], *src = argv[2], *work = argv[3];
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/tire_camber_sign", work);
    const double g = 3.0, grad = g * M_PI / 180.0;
    char label[160];
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        const camber_case *c = &cases[k];
        double fy[2] = {NAN, NAN};
        for (int side = 0; side < 2; side++) {
            double gdeg = side == 0 ? g : -g;
            char base[256];
            if (write_deck(src, dir, c, gdeg, base, sizeof base) != 0) {
                dc_require("rig deck written", 0, "%s", c->name);
                continue;
            }
            dc_csv csv;
            if (dc_run_and_read(admrun, dir, dir, base, 0.3, 6, 1e-6, 0, &csv) != 0) continue;
            double g_iso = last(&csv, "2.z"), g_sae = last(&csv, "5.z"), fz = last(&csv, "3.z");
            fy[side] = last(&csv, "3.y");
            snprintf(label, sizeof label, "%s %+g deg: REQTYP 2 inclination (deg, rel)", c->name, gdeg);
            dc_check(label, (g_iso - gdeg) / g, 1e-9);
            snprintf(label, sizeof label, "%s %+g deg: REQTYP 5 inclination (rad, rel)", c->name, gdeg);
            dc_check(label, (g_sae - (side == 0 ? grad : -grad)) / grad, 1e-9);
            snprintf(label, sizeof label, "%s %+g deg: Fz carries the 4000 N load (rel)", c->name, gdeg);
            dc_check(label, (fz - 4000.0) / 4000.0, 1e-2);
            dc_csv_free(&csv);
        }
        snprintf(label, sizeof label, "%s: camber thrust towards the lean", c->name);
        dc_require(label, fy[0] - fy[1] < 0, "Fy(+3 deg, top to -y) %.2f N, Fy(-3 deg) %.2f N",
                   fy[0], fy[1]);
    }
    return dc_finish("tire_camber_sign");
}
