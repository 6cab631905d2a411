/* deck.tire521_spline: tests/data/tires/t521/rig521_spline.adm -- the 5.2.1 rig of
 * deck.tire521_rig (the seed's 521_equation.tir, 4000 N, 10 m/s, 3 deg) with the seed's dataset
 * SPLINE vertical stiffness: ARRAY/102 ('wheel_user_array', NUM = 5215, 10) selects SPLINE/10,
 * a softer deflection -> load curve (mm, N) than the file's 206 rho^1.1.
 *
 * In the steady state (t = 0.3 s) the tire's load REQTYP 3 Fz (which balances the 4000 N) at
 * its own deflection REQTYP 10 r1 must be SPLINE/10's not-a-knot cubic spline at that
 * deflection (tire/sti_user_array.c: the SPLINE is interpolated as [DEFLECTION_LOAD_CURVE] is),
 * computed here independently: second derivatives M_i from the tridiagonal spline equations
 * with the two not-a-knot rows, solved by Gaussian elimination, then the cubic of the interval
 * (1e-6 relative).  It must also be far from the property file's curve at that deflection
 * (> 20 %), so the SPLINE, not the file, carried the load. */
#include "deck_check.h"

#define NPTS 7
/* SPLINE/10 of the deck, X deflection (mm), Y load (N) */
static const double SX[NPTS] = { -10.0, 0.0, 8.0, 16.0, 24.0, 32.0, 40.0 };
static const double SY[NPTS] = { 0.0, 0.0, 1100.0, 2500.0, 4200.0, 6200.0, 8500.0 };
#define KZ 206.0     /* N / mm^1.1, 521_equation.tir */
#define THETA 1.1

/* Not-a-knot cubic spline value at x (inside the data): M from
 *   h[i-1] M[i-1] + 2 (h[i-1] + h[i]) M[i] + h[i] M[i+1] = 6 (d[i] - d[i-1]),  i = 1..n-2,
 *   (M[1] - M[0]) / h[0] = (M[2] - M[1]) / h[1]  and the mirror at the right end
 * (the third derivative continuous at the second and last-but-one knot). */
static double not_a_knot(const double *x, const double *y, int n, double at)
{
    double A[NPTS][NPTS + 1] = {{0}};
    double h[NPTS], d[NPTS];
    for (int i = 0; i + 1 < n; i++) {
        h[i] = x[i + 1] - x[i];
        d[i] = (y[i + 1] - y[i]) / h[i];
    }
    A[0][0] = -1.0 / h[0];
    A[0][1] = 1.0 / h[0] + 1.0 / h[1];
    A[0][2] = -1.0 / h[1];
    for (int i = 1; i + 1 < n; i++) {
        A[i][i - 1] = h[i - 1];
        A[i][i] = 2.0 * (h[i - 1] + h[i]);
        A[i][i + 1] = h[i];
        A[i][n] = 6.0 * (d[i] - d[i - 1]);
    }
    A[n - 1][n - 3] = -1.0 / h[n - 3];
    A[n - 1][n - 2] = 1.0 / h[n - 3] + 1.0 / h[n - 2];
    A[n - 1][n - 1] = -1.0 / h[n - 2];
    for (int c = 0; c < n; c++) {          /* elimination with partial pivoting */
        int p = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(A[r][c]) > fabs(A[p][c])) p = r;
        for (int k = 0; k <= n; k++) {
            double tmp = A[c][k];
            A[c][k] = A[p][k];
            A[p][k] = tmp;
        }
        for (int r = c + 1; r < n; r++) {
            double f = A[r][c] / A[c][c];
            for (int k = c; k <= n; k++) A[r][k] -= f * A[c][k];
        }
    }
    double M[NPTS];
    for (int r = n - 1; r >= 0; r--) {
        double v = A[r][n];
        for (int k = r + 1; k < n; k++) v -= A[r][k] * M[k];
        M[r] = v / A[r][r];
    }
    int i = 0;
    while (i + 2 < n && at > x[i + 1]) i++;
    double a = (x[i + 1] - at) / h[i], b = (at - x[i]) / h[i];
    return a * y[i] + b * y[i + 1] + ((a * a * a - a) * M[i] + (b * b * b - b) * M[i + 1]) * h[i] * h[i] / 6.0;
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
    snprintf(dir, sizeof dir, "%s/tire521_spline", work);
    /* the reference spline reproduces its own points (a check of the check) */
    double self = 0.0;
    for (int i = 0; i < NPTS; i++) self = fmax(self, fabs(not_a_knot(SX, SY, NPTS, SX[i]) - SY[i]));
    dc_check("reference spline passes through SPLINE/10's points (N)", self, 1e-9);
    dc_csv csv;
    if (dc_run_and_read(admrun, src, dir, "tests/data/tires/t521/rig521_spline.adm", 0.3, 6, 1e-7, 2e-3, &csv) == 0) {
        double fz = last(&csv, "3.z"), rho = last(&csv, "10.r1"), rho_dot = last(&csv, "10.r2");
        double spline = not_a_knot(SX, SY, NPTS, rho), file = KZ * pow(rho, THETA);
        dc_require("deflection inside the SPLINE's interior points", rho > SX[2] && rho < SX[NPTS - 2],
                   "rho %g mm", rho);
        dc_check("steady: deflection rate (mm/s)", rho_dot, 1e-4);
        dc_check("REQTYP 3 Fz balances the 4000 N load (rel)", (fz - 4000.0) / 4000.0, 1e-6);
        dc_check("REQTYP 3 Fz = SPLINE/10 at REQTYP 10 deflection (rel)", (fz - spline) / spline, 1e-6);
        dc_require("the file's 206 rho^1.1 at that deflection is > 20 % off", fabs(file - fz) > 0.2 * fz,
                   "file curve %.1f N", file);
        printf("     steady: rho %.6f mm, Fz %.6f N, SPLINE %.6f N, file curve %.3f N\n", rho, fz, spline, file);
        dc_csv_free(&csv);
    }
    return dc_finish("tire521_spline");
}
