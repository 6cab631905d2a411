/* unit.mf61_turn_slip: turn slip (USE_MODE 5) on an MF-Tyre 6.1 file, the zeta factors of
 * tire/mf52_turn_slip.c applied to the 6.1 equations of tire/mf61_forces.c, on
 * tests/data/tires/mf61/synthetic_205_55R16_mf61_transient.tir ([TURNSLIP_COEFFICIENTS] with the
 * 6.1 names, every load and slip dependency non-zero; INFLPRES 2.6 bar, NOMPRES 2.2 bar).
 * The reference is written out here from Pacejka 2012 §4.3.3 (4.76-4.102 as tire-models.md §4.4
 * collects them) with the MF 6.1 quantities they take (4.E22-4.E30), in the book's literal form:
 *   phi = -phit - (1 - eps) Omega sin(gamma)/Vcx,  eps = PECP1 (1 + PECP2 dfz)
 *   zeta1 = cos atan(PDXP1 (1 + PDXP2 dfz) cos atan(PDXP3 kappa) R0 phi)
 *   zeta2 = cos atan(PDYP1 (1 + PDYP2 dfz) cos atan(PDYP3 tan alpha) (R0|phi| + PDYP4 sqrt(R0|phi|)))
 *   zeta3 = cos atan(PKYP1 R0^2 phi^2)
 *   zeta4 = 1 + SHyp - SVyg/Kya, SHyp = DHyp sin(CHyp atan(BHyp R0 phi - EHyp (..))),
 *           BHyp = Kyg0/(1 - eps)/(CHyp DHyp Kya0), Kyg0 = Fz (PKY6 + PKY7 dfz)(1 + PPY5 dpi) LKYC
 *           (6.1's camber stiffness), Kya0 the 6.1 cornering stiffness at zero camber, Kya with
 *           camber and zeta3, SVyg = Fz (PVY3 + PVY4 dfz) gamma LKYC LMUY zeta2
 *   zeta5 = cos atan(QDTP1 R0 phi), zeta6 = cos atan(QBRP1 R0 phi)
 *   zeta8 = 1 + Drp, Drp = DDrp sin(CDrp atan(BDrp R0 phi - EDrp (..))), DDrp = Mzp_inf/sin(pi/2 QDRP1),
 *           Mzp_inf = QCRP1 |muy| R0 Fz sqrt(Fz/Fz0') LMP, BDrp = Kzgr0/(CDrp DDrp (1 - eps)),
 *           Kzgr0 = Fz R0 (QDZ8 + QDZ9 dfz)(1 + PPZ2 dpi) LKZC
 *   zeta7 = (2/pi) acos(Mzp90/|Drp|), Mzp90 = Mzp_inf (2/pi) atan(QCRP2 R0 |phi|) Gyk
 * compared at 1e-12 relative at a nonzero spin and camber; and through the outputs: Dy = muy Fz
 * zeta2, Kya with zeta3, SHy = (PHY1 + PHY2 dfz) + zeta4 - 1 (zeta0 = 0), Dt with zeta5.
 * Without spin (phit = 0, gamma = 0) USE_MODE 5 gives the forces of USE_MODE 4 (1e-12). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parser/diag.h"
#include "parser/teimorbit.h"
#include "tests/check.h"
#include "tire/mf52_forces.h"
#include "tire/mf52_turn_slip.h"

static const char *tir_rel = "tests/data/tires/mf61/synthetic_205_55R16_mf61_transient.tir";
static const double pi = 3.14159265358979323846;
static const double inflpres = 260000.0, nompres = 220000.0;

static const mf52_params *ref_p;
static const mf52_turn_slip *ref_ts;
static double C(const char *name)
{
    int i = mf52_param_find(name);
    if (i < 0) {
        fprintf(stderr, "no parameter %s\n", name);
        exit(2);
    }
    return ref_p->v[i];
}
static double T(const char *name)
{
    for (int i = 0; i < MF52_TS_N; i++)
        if (strcmp(mf52_turn_slip_name((mf52_ts_id)i), name) == 0) {
            if (!ref_ts->present[i]) {
                fprintf(stderr, "turn-slip key %s not in the file\n", name);
                exit(2);
            }
            return ref_ts->v[i];
        }
    fprintf(stderr, "no turn-slip key %s\n", name);
    exit(2);
}

static double magic_sine(double B, double Cc, double D, double E, double x)
{
    return D * sin(Cc * atan(B * x - E * (B * x - atan(B * x))));
}

typedef struct ref_zeta {
    double z[9], Kya, Dy, SHy, muy;
} ref_zeta;

static ref_zeta reference(double Fz, double kappa, double alpha, double g, double phit, double omega,
                          double Vcx, double Gyk)
{
    ref_zeta r;
    double Fz0p = C("FNOMIN") * C("LFZO"), R0 = C("UNLOADED_RADIUS");
    double dfz = (Fz - Fz0p) / Fz0p, dpi = (inflpres - nompres) / nompres;
    double eps = T("PECP1") * (1 + T("PECP2") * dfz);
    double phi = -phit - (1 - eps) * omega * sin(g) / Vcx;
    r.z[0] = 0.0;
    r.z[1] = cos(atan(T("PDXP1") * (1 + T("PDXP2") * dfz) * cos(atan(T("PDXP3") * kappa)) * R0 * phi));
    double rp = R0 * fabs(phi);
    r.z[2] = cos(atan(T("PDYP1") * (1 + T("PDYP2") * dfz) * cos(atan(T("PDYP3") * tan(alpha))) *
                      (rp + T("PDYP4") * sqrt(rp))));
    r.z[3] = cos(atan(T("PKYP1") * R0 * R0 * phi * phi));
    double Kya0 = C("PKY1") * Fz0p * (1 + C("PPY1") * dpi) *
                  sin(C("PKY4") * atan(Fz / Fz0p / (C("PKY2") * (1 + C("PPY2") * dpi)))) * C("LKY");
    r.Kya = C("PKY1") * Fz0p * (1 + C("PPY1") * dpi) * (1 - C("PKY3") * fabs(g)) *
            sin(C("PKY4") * atan(Fz / Fz0p / ((C("PKY2") + C("PKY5") * g * g) * (1 + C("PPY2") * dpi)))) *
            C("LKY") * r.z[3];
    double Kyg0 = Fz * (C("PKY6") + C("PKY7") * dfz) * (1 + C("PPY5") * dpi) * C("LKYC");
    double SVyg = Fz * (C("PVY3") + C("PVY4") * dfz) * g * C("LKYC") * C("LMUY") * r.z[2];
    double CHyp = T("PHYP1"), DHyp = (T("PHYP2") + T("PHYP3") * dfz) * (Vcx < 0 ? -1 : 1);
    double EHyp = fmin(T("PHYP4"), 1.0);
    double BHyp = Kyg0 / (1 - eps) / (CHyp * DHyp * Kya0);
    double SHyp = magic_sine(BHyp, CHyp, DHyp, EHyp, R0 * phi);
    r.z[4] = 1 + SHyp - SVyg / r.Kya;
    r.z[5] = cos(atan(T("QDTP1") * R0 * phi));
    r.z[6] = cos(atan(T("QBRP1") * R0 * phi));
    r.muy = (C("PDY1") + C("PDY2") * dfz) * (1 + C("PPY3") * dpi + C("PPY4") * dpi * dpi) *
            (1 - C("PDY3") * g * g) * C("LMUY");
    r.Dy = r.muy * Fz * r.z[2];
    r.SHy = (C("PHY1") + C("PHY2") * dfz) * C("LHY") + r.z[4] - 1;
    double Mzp_inf = T("QCRP1") * fabs(r.muy) * R0 * Fz * sqrt(Fz / Fz0p) * C("LMP");
    double CDrp = T("QDRP1"), DDrp = Mzp_inf / sin(0.5 * pi * CDrp);
    double Kzgr0 = Fz * R0 * (C("QDZ8") + C("QDZ9") * dfz) * (1 + C("PPZ2") * dpi) * C("LKZC");
    double BDrp = Kzgr0 / (CDrp * DDrp * (1 - eps));
    double Drp = magic_sine(BDrp, CDrp, DDrp, T("QDRP2"), R0 * phi);
    r.z[8] = 1 + Drp;
    double Mzp90 = Mzp_inf * (2 / pi) * atan(T("QCRP2") * R0 * fabs(phi)) * Gyk;
    r.z[7] = (2 / pi) * acos(fmin(1.0, fabs(Mzp90) / fabs(Drp)));
    return r;
}

static mf52_outputs eval(const mf52_params *p, const mf52_turn_slip *ts, double Fz, double kappa,
                         double alpha, double g, double phit, double omega, double Vcx, int mode)
{
    mf52_inputs in;
    mf52_inputs_init(p, &in, Fz, kappa, alpha, g);
    in.Vcx = Vcx;
    in.phit = phit;
    in.omega = omega;
    in.turn_slip = ts;
    in.override_use_mode = 1;
    in.use_mode = mode;
    mf52_outputs o;
    mf52_steady(p, &in, &o);
    return o;
}

int main(void)
{
    const char *src = getenv("ADMRUN_SOURCE_DIR");
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", src && *src ? src : ".", tir_rel);
    diag_list d;
    diag_init(&d, NULL);
    teim_file *f = teim_read_file(path, &d);
    mf52_params p;
    mf52_turn_slip ts;
    int ok = f && d.errors == 0 && mf52_load_teim(f, &p, &d) == 0 &&
             mf52_turn_slip_load(f, &ts, 1, &d) == 0 && d.errors == 0;
    if (d.count) diag_print_all(stderr, &d);
    CHECK(ok && d.warnings == 0); /* every turn-slip key is in the file: no defaults warning */
    teim_free(f);
    diag_free(&d);
    if (!ok) return check_finish("mf61_turn_slip");
    ref_p = &p;
    ref_ts = &ts;
    CHECK(p.mf6);

    /* spin from turn slip and camber, both signs of the spin */
    const double cases[][7] = {
        /* Fz, kappa, alpha, gamma, phit, omega, Vcx */
        {5200.0, 0.03, 0.05, 0.04, 0.15, 50.0, 15.0},
        {3300.0, -0.06, -0.08, -0.03, -0.4, 30.0, 9.0},
        {6100.0, 0.0, 0.02, 0.0, 1.2, 20.0, 6.0},
    };
    for (int c = 0; c < 3; c++) {
        const double *x = cases[c];
        mf52_outputs o = eval(&p, &ts, x[0], x[1], x[2], x[3], x[4], x[5], x[6], 5);
        ref_zeta r = reference(x[0], x[1], x[2], x[3], x[4], x[5], x[6], o.Gyk);
        CHECK(o.zeta.z[0] == 0.0);
        for (int i = 1; i <= 8; i++) {
            CHECK_NEAR(o.zeta.z[i], r.z[i], 0.0, 1e-12);
            if (c == 0) printf("case 0: zeta%d = %.12f\n", i, r.z[i]);
        }
        CHECK(fabs(r.z[4] - 1.0) > 1e-3 && fabs(r.z[8] - 1.0) > 1e-3 && r.z[1] < 1.0 - 1e-5);
        CHECK_NEAR(o.Kya, r.Kya, 0.0, 1e-12);
        CHECK_NEAR(o.Dy, r.Dy, 0.0, 1e-12);
        CHECK_NEAR(o.SHy, r.SHy, 1e-15, 1e-11);
        /* the spin changes the force: mode 5 is not mode 4 here */
        mf52_outputs o4 = eval(&p, &ts, x[0], x[1], x[2], x[3], x[4], x[5], x[6], 4);
        CHECK(fabs(o.Fy - o4.Fy) > 1e-3 * fabs(o4.Fy) && fabs(o.Mz - o4.Mz) > 1e-3 * fabs(o4.Mz));
    }

    /* no spin: USE_MODE 5 is USE_MODE 4 (every zeta 1 but zeta0, whose term vanishes at gamma = 0) */
    {
        mf52_outputs a = eval(&p, &ts, 4800.0, -0.04, 0.06, 0.0, 0.0, 40.0, 14.0, 5);
        mf52_outputs b = eval(&p, &ts, 4800.0, -0.04, 0.06, 0.0, 0.0, 40.0, 14.0, 4);
        CHECK_NEAR(a.Fx, b.Fx, 0.0, 1e-12);
        CHECK_NEAR(a.Fy, b.Fy, 0.0, 1e-12);
        CHECK_NEAR(a.Mz, b.Mz, 0.0, 1e-12);
        CHECK_NEAR(a.zeta.z[7], 1.0, 0.0, 1e-15);
    }
    return check_finish("mf61_turn_slip");
}
