/* deck.uatire_rig: tests/data/tires/uatire/ua_rig.adm -- the single-tire rig of datasets/tire_rig
 * with the UA-Tire (ua_rig.tir: the seed example's parameters, linear 190 N/mm spring, damped
 * vertical, USE_MODE 1 relaxation) at 4000 N, 10 m/s, 3 deg slip angle and about 2 % traction
 * slip.  After the relaxation transient (t = 0.6 s, 12 relaxation time constants) the deck's
 * REQTYP 3 Fy and Fx equal the seed's Gim equations evaluated here, independently of
 * tire/uatire.c, at the deck's own REQTYP 2 slip and REQTYP 3 load (1e-4 relative):
 *   traction: the slips divide by |Vr| = |Vx| (1 + kappa): Ss = kappa / (1 + kappa),
 *   S_alpha = tan(alpha) / (1 + kappa); no camber, so case 2 with Cg Sg = 0:
 *   S* = hypot(Ss, S_alpha), mu = UMAX - (UMAX - UMIN) min(1, S*), mu_x = mu Ss/S*,
 *   mu_y = mu S_alpha/S*, Sn = hypot(Cs Ss, Ca S_alpha) / (3 mu Fz), ln = 1 - Sn (elastic),
 *   P = 1 - 3 ln^2 + 2 ln^3, Fx = Cs Ss ln^2 + mu_x Fz P, Fy = -(Ca S_alpha ln^2 + mu_y Fz P).
 * Two runs: 12 output steps with --hmax 2 ms, and a single output step (DTOUT 0.6 s, 12 times
 * longer) with IDA's own step choice.  The second used to stop at t = 0.0844 s with
 * IDA_CONV_FAIL: the wheel's spin MOTION (37 rad/s) turns it by pi then, and the MOTION's angle
 * was unwrapped against the angle committed at the last output (t = 0), so its constraint jumped
 * by 2 pi; the MOTION rows now unwrap against their prescribed f(t) (solver/constraint.c).  Both
 * runs must give the same closed-form steady forces. */
#include "deck_check.h"

#define CS 80000.0
#define CA 60000.0
#define UMIN 0.8
#define UMAX 1.1

static double last(const dc_csv *c, const char *name)
{
    int k = dc_col(c, name);
    return k >= 0 ? dc_at(c, c->nrow - 1, k) : NAN;
}

static double rel(double a, double b) { return fabs(a - b) / fmax(fabs(b), 1e-300); }

/* One run of the rig with `steps` output steps over 0.6 s (hmax <= 0: IDA's own step choice)
 * and its steady forces against the closed form. */
static void check_run(const char *admrun, const char *src, const char *dir, int steps, double hmax)
{
    dc_csv csv;
    if (dc_run_and_read(admrun, src, dir, "tests/data/tires/uatire/ua_rig.adm", 0.6, steps, 1e-7, hmax,
                        &csv) == 0) {
        double kappa = last(&csv, "2.x") / 100.0, alpha = last(&csv, "2.y") * M_PI / 180.0;
        double fx = last(&csv, "3.x"), fy = last(&csv, "3.y"), fz = last(&csv, "3.z");
        double ss = kappa / (1.0 + kappa), sa = tan(alpha) / (1.0 + kappa);
        double sstar = hypot(ss, sa);
        double mu = UMAX - (UMAX - UMIN) * fmin(1.0, sstar);
        double mux = mu * ss / sstar, muy = mu * sa / sstar;
        double sn = hypot(CS * ss, CA * sa) / (3.0 * mu * fz), ln = 1.0 - sn;
        double p = 1.0 - 3.0 * ln * ln + 2.0 * ln * ln * ln;
        double fx_ref = CS * ss * ln * ln + mux * fz * p;
        double fy_ref = -(CA * sa * ln * ln + muy * fz * p);
        dc_require("the rig runs in traction at a positive slip angle", kappa > 0.01 && alpha > 0.05,
                   "kappa %g alpha %g", kappa, alpha);
        dc_require("the operating point is elastic (Sn < 1)", sn > 0.1 && sn < 1.0, "Sn %g", sn);
        dc_check("REQTYP 3 Fz balances the 4000 N load (rel)", rel(fz, 4000.0), 1e-6);
        dc_check("REQTYP 3 Fy vs the seed's Gim equations (rel)", rel(fy, fy_ref), 1e-4);
        dc_check("REQTYP 3 Fx vs the seed's Gim equations (rel)", rel(fx, fx_ref), 1e-4);
        printf("     steady: kappa %.6f, alpha %.6f deg, Fz %.3f N, Sn %.4f; Fy %.4f / %.4f N, Fx %.4f / %.4f N "
               "(deck / equations)\n", kappa, alpha * 180.0 / M_PI, fz, sn, fy, fy_ref, fx, fx_ref);
        dc_csv_free(&csv);
    }
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: %s ADMRUN SOURCE_DIR WORK_DIR\n", argv[0]);
        return 2;
    }
    const char *admrun = argv[1], *src = argv[2], *work = argv[3];
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/uatire_rig", work);
    check_run(admrun, src, dir, 12, 2e-3);
    snprintf(dir, sizeof dir, "%s/uatire_rig_one_output", work);
    check_run(admrun, src, dir, 1, 0.0);
    return dc_finish("uatire_rig");
}
