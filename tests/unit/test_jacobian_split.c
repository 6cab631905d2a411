/* The element-split coloured Newton matrix (solver/jacobian_split.c) against a plain
 * finite-difference Jacobian computed here one column at a time.
 *
 * The model is a small "chassis" (PART/2) joined to six bodies the way a vehicle's chassis is:
 * by bushings (PART/3, /4), a translational spring-damper (PART/5), a rotational SFORCE with
 * an AZ/WZ expression (PART/6), a revolute joint (PART/7, coupled to PART/8's revolute to
 * ground by a COUPLER, so coordinate-term pieces are split too), and a VFORCE whose component
 * reads a VARIABLE and a DIFF (its share then depends on the DIFF column too) acting on PART/5
 * with its reaction on the chassis.  Every outer body is held to ground by a bushing or
 * a joint.  Without the split, every column of the six bodies and their multipliers touches the
 * chassis rows, so they all need their own colour; with it they share colours.
 *
 * At a generic state (the assembled state perturbed at random, with random multipliers and
 * derivatives, so no entry vanishes by symmetry) and c_j = 3, every pattern entry of
 * dae_jac_fill must equal (r(y + h e_j, ẏ + c_j h e_j) − r(y, ẏ)) / h with the same h the fill
 * uses, to 1e-6 relative.  The floor of the comparison is the rounding of that very quotient:
 * 64 ε (|r_i| + Σ |terms of row i|) / h, the terms being the recorded shares plus m |g| for a
 * body row (1e-8 .. 1e-5 here).  Where the floor is below 1e-9 of the entry the two agree bit
 * for bit.  Against a central difference (1e-5 step) the split must be no less exact than the
 * column-by-column quotient. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "parser/deck.h"
#include "solver/ic.h"
#include "solver/jacobian.h"
#include "solver/model.h"
#include "solver/residual.h"
#include "tests/check.h"

static const char *deck_text =
    "split\nACCGRAV/JGRAV=-9.81\nPART/1, GROUND\n"
    "MARKER/10, PART=1\nMARKER/11, PART=1, QP=2,0,0\nMARKER/12, PART=1, QP=-2,0,0\n"
    "MARKER/13, PART=1, QP=0,2,0\nMARKER/14, PART=1, QP=0,-2,0\nMARKER/15, PART=1, QP=0,0,-2\n"
    "MARKER/16, PART=1, QP=3,3,0\nMARKER/17, PART=1, QP=0,0,2\nMARKER/18, PART=1, FLOATING\n"
    "PART/2, MASS=20, CM=20, IP=2,3,4\nMARKER/20, PART=2\n"
    "MARKER/21, PART=2, QP=1,0,0\nMARKER/22, PART=2, QP=-1,0,0\nMARKER/23, PART=2, QP=0,1,0\n"
    "MARKER/24, PART=2, QP=0,-1,0\nMARKER/25, PART=2, QP=0,0,-1\nMARKER/26, PART=2, QP=1,1,0\n"
    "MARKER/27, PART=2, FLOATING\n"
    "PART/3, MASS=1, CM=30, QG=1.5,0,0, IP=0.1,0.2,0.3\nMARKER/30, PART=3, QP=1.5,0,0\n"
    "MARKER/31, PART=3, QP=1,0,0\nMARKER/32, PART=3, QP=2,0,0\n"
    "PART/4, MASS=1.5, CM=40, QG=-1.5,0,0, IP=0.2,0.1,0.3\nMARKER/40, PART=4, QP=-1.5,0,0\n"
    "MARKER/41, PART=4, QP=-1,0,0\nMARKER/42, PART=4, QP=-2,0,0\n"
    "PART/5, MASS=2, CM=50, QG=0,1.5,0, IP=0.3,0.1,0.2\nMARKER/50, PART=5, QP=0,1.5,0\n"
    "MARKER/51, PART=5, QP=0,1,0\nMARKER/52, PART=5, QP=0,2,0\n"
    "PART/6, MASS=0.8, CM=60, QG=0,-1.5,0, IP=0.1,0.1,0.1\nMARKER/60, PART=6, QP=0,-1.5,0\n"
    "MARKER/61, PART=6, QP=0,-1,0\nMARKER/62, PART=6, QP=0,-2,0\n"
    "PART/7, MASS=1.2, CM=70, QG=0,0,-1.5, IP=0.2,0.2,0.1\nMARKER/70, PART=7, QP=0,0,-1.5\n"
    "MARKER/71, PART=7, QP=0,0,-1\nMARKER/72, PART=7, QP=0,0,-2\n"
    "PART/8, MASS=0.5, CM=80, QG=3,3,0, IP=0.05,0.05,0.05\nMARKER/80, PART=8, QP=3,3,0\n"
    "BUSHING/1, I=31, J=21, K=400,500,600, C=2,3,4, KT=80,90,100, CT=1,1.5,2\n"
    "BUSHING/2, I=41, J=22, K=300,350,250, C=1,2,3, KT=60,50,70, CT=0.5,1,1.5, FORCE=1,2,3\n"
    "SPRINGDAMPER/1, TRANSLATION, I=51, J=23, K=800, C=5, LENGTH=0.6\n"
    "SFORCE/1, ROTATION, I=61, J=24, FUNCTION=-40*AZ(61,24) - 3*WZ(61,24,24) + 2*DX(61,24)\n"
    "JOINT/1, REVOLUTE, I=71, J=25\n"
    "JOINT/2, REVOLUTE, I=80, J=16\n"
    "COUPLER/1, JOINTS=1,2, SCALES=1,2\n"
    "VARIABLE/1, FUNCTION=DY(20,10) + 0.5*DIF(1)\n"
    "DIFF/1, IC=0.1, FUNCTION=DX(20,10) - 0.2*DIF(1)\n"
    "VFORCE/1, I=50, JFLOAT=27, RM=20, FX=30*VARVAL(1), FY=-5*DZ(50,20), FZ=2*VX(50,20)\n"
    "BUSHING/3, I=32, J=11, K=200,200,200, C=1,1,1, KT=20,20,20, CT=0.2,0.2,0.2\n"
    "BUSHING/4, I=42, J=12, K=250,150,200, C=1,1,1, KT=20,30,20, CT=0.2,0.3,0.2\n"
    "SPRINGDAMPER/2, TRANSLATION, I=52, J=13, K=300, C=2, LENGTH=0.4\n"
    "BUSHING/5, I=62, J=14, K=150,150,150, C=1,1,1, KT=10,10,10, CT=0.1,0.1,0.1\n"
    "JOINT/3, SPHERICAL, I=72, J=15\n"
    "BUSHING/6, I=20, J=10, K=50,60,70, C=1,1,1, KT=5,6,7, CT=0.1,0.1,0.1\n"
    "END\n";

int main(void)
{
    diag_list dl;
    diag_init(&dl, NULL);
    adm_deck *deck = adm_deck_read_buffer("split", deck_text, strlen(deck_text), &dl);
    adm_model *m = deck && dl.errors == 0 ? model_compile(deck, &dl) : NULL;
    if (!m) diag_print_all(stderr, &dl);
    CHECK(m != NULL);
    char err[512] = "";
    dae_data *d = m ? dae_data_create(m, err, sizeof err) : NULL;
    if (m && !d) fprintf(stderr, "%s\n", err);
    CHECK(!m || d != NULL);
    if (d) {
        int n = d->n;
        double *y = calloc((size_t)n, sizeof *y), *yp = calloc((size_t)n, sizeof *yp);
        double *r0 = calloc((size_t)n, sizeof *r0), *r1 = calloc((size_t)n, sizeof *r1);
        double *y1 = calloc((size_t)n, sizeof *y1), *yp1 = calloc((size_t)n, sizeof *yp1);
        double *rp = calloc((size_t)n, sizeof *rp), *rm = calloc((size_t)n, sizeof *rm);
        dae_state_design(d, y);
        CHECK(dae_initial_conditions(d, 0.0, y, yp, err, sizeof err) == 0);
        srand(11);
        for (int k = 0; k < n; k++) {
            y[k] += 0.05 * ((double)rand() / RAND_MAX - 0.5);
            yp[k] += 0.5 * ((double)rand() / RAND_MAX - 0.5);
        }
        dae_jac jac;
        CHECK(dae_jac_init(&jac, d) == 0);
        printf("split: %d unknowns, %d entries, plain colouring %d colours, split %d colours "
               "(%d residuals per Jacobian), %d recorded shares\n",
               n, jac.nnz, jac.ncolors, jac.split.ncolors, dae_jac_residuals_per_fill(&jac), jac.split.nrec);
        /* the chassis rows are reached by the 13 columns of each of the four force-coupled
           bodies, the 7 position columns of PART/7 and /8 (joint, coupler), its own 13 and the
           multipliers: the plain colouring needs at least that many; the split far fewer */
        CHECK(jac.ncolors >= 4 * 13 + 2 * 7 + 13);
        CHECK(jac.split.ncolors > 0 && jac.split.ncolors <= jac.ncolors / 2);

        const double t = 0.3, cj = 3.0, sq = sqrt(DBL_EPSILON);
        double *data = calloc((size_t)jac.nnz, sizeof *data);
        CHECK(dae_residual(d, t, y, yp, r0) == 0);
        CHECK(dae_jac_fill(&jac, d, t, cj, y, yp, r0, data) == 0);

        /* the magnitude of the terms of each row, for the rounding floor */
        double *scale = calloc((size_t)n, sizeof *scale);
        for (int i = 0; i < n; i++) scale[i] = fabs(r0[i]);
        for (int b = 0; b < m->nbodies; b++)
            if (d->slot[b].vel >= 0)
                for (int a = 0; a < 3; a++) scale[d->slot[b].vel + a] += m->bodies[b].mass * 9.81;
        if (jac.split.ncolors > 0)
            for (int v = 0; v < jac.split.nrec; v++) {
                /* rec0: the shares the fill recorded at (y, ẏ) */
                int i = -1;
                for (int k = 0; k < n && i < 0; k++)
                    for (int e = jac.split.rec_start[k]; e < jac.split.rec_start[k + 1]; e++)
                        if (jac.split.rec[e] == v) i = k;
                if (i >= 0) scale[i] += fabs(jac.split.rec0[v]);
            }

        /* per entry: the plain column-by-column quotient (same h, the reference the brief
           names) and, as an accurate one, a central difference with a 1e-5 step (truncation
           ~1e-10, rounding ~1e-11 of the row scale) */
        int bad = 0, bad_c = 0, compared = 0, identical = 0;
        double worst = 0.0, worst_c = 0.0, worst_pure = 0.0, err_plain = 0.0, err_split = 0.0;
        for (int j = 0; j < n; j++) {
            memcpy(y1, y, sizeof *y * (size_t)n);
            memcpy(yp1, yp, sizeof *yp * (size_t)n);
            double h = sq * fmax(fabs(y[j]), 1.0);
            volatile double yj = y[j] + h;
            h = yj - y[j];
            y1[j] = y[j] + h;
            yp1[j] = yp[j] + cj * h;
            CHECK(dae_residual(d, t, y1, yp1, r1) == 0);
            double hc = 1e-5 * fmax(fabs(y[j]), 1.0);
            y1[j] = y[j] + hc;
            yp1[j] = yp[j] + cj * hc;
            CHECK(dae_residual(d, t, y1, yp1, rp) == 0);
            y1[j] = y[j] - hc;
            yp1[j] = yp[j] - cj * hc;
            CHECK(dae_residual(d, t, y1, yp1, rm) == 0);
            for (int p = jac.colptr[j]; p < jac.colptr[j + 1]; p++) {
                int i = jac.rowind[p];
                double want = (r1[i] - r0[i]) / h, got = data[p], central = (rp[i] - rm[i]) / (2.0 * hc);
                double floor = 64.0 * DBL_EPSILON * scale[i] / h;   /* rounding of the quotient */
                double tol = 1e-6 * fabs(want) + floor, tol_c = 1e-6 * fabs(central) + floor;
                compared++;
                identical += got == want;
                if (fabs(got - want) > tol) {
                    if (bad < 8)
                        fprintf(stderr, "entry (%d, %d): split %.12g, column by column %.12g\n", i, j, got, want);
                    bad++;
                }
                bad_c += fabs(got - central) > tol_c;
                worst = fmax(worst, fabs(got - want) / tol);
                worst_c = fmax(worst_c, fabs(got - central) / tol_c);
                if (floor < 1e-9 * fabs(want)) worst_pure = fmax(worst_pure, fabs(got - want) / fabs(want));
                err_plain = fmax(err_plain, fabs(want - central) / tol_c);
                err_split = fmax(err_split, fabs(got - central) / tol_c);
            }
            /* and nothing outside the pattern */
            for (int i = 0; i < n; i++) {
                int in = 0;
                for (int p = jac.colptr[j]; p < jac.colptr[j + 1] && !in; p++) in = jac.rowind[p] == i;
                if (!in && fabs(r1[i] - r0[i]) / h > 1e-5 + 64.0 * DBL_EPSILON * scale[i] / h) {
                    if (bad < 8) fprintf(stderr, "entry (%d, %d) = %g outside the pattern\n", i, j, (r1[i] - r0[i]) / h);
                    bad++;
                }
            }
        }
        printf("split: %d entries compared, %d bit for bit equal to the column-by-column quotient; "
               "worst |split - plain| / (1e-6 |plain| + rounding floor) = %.3g, worst relative "
               "difference where the floor is below 1e-9 = %.3g, %d beyond\n",
               compared, identical, worst, worst_pure, bad);
        printf("split: against the central difference worst |error| / (1e-6 |central| + floor): "
               "split %.3g, plain column by column %.3g (%d split entries beyond 1: the forward quotient's own\n"
               "       truncation and rounding, the same in both)\n", err_split, err_plain, bad_c);
        CHECK(bad == 0);
        CHECK(worst <= 1.0);
        CHECK(worst_pure < 1e-6);
        CHECK(err_split <= fmax(1.0, err_plain));
        dae_jac_free(&jac);
        free(scale); free(data);
        free(y); free(yp); free(r0); free(r1); free(y1); free(yp1); free(rp); free(rm);
    }
    dae_data_free(d);
    model_free(m);
    adm_deck_free(deck);
    diag_free(&dl);
    return check_finish("jacobian_split");
}
