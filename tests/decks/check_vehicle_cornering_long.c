/* deck.vehicle_cornering_long: datasets/vehicle/vehicle_constant_radius.acf -- steady-state
 * cornering on a 50 m circle with a slow speed ramp (30 km/h, then +0.6 m/s^2 to 14.9 m/s) --
 * against independent numbers:
 *  (1) the lateral acceleration equals v^2 / R of the trajectory: the CM's horizontal
 *      acceleration normal to its path (REQUEST/4, 5: ground-axes velocity and acceleration)
 *      against v^2 kappa, kappa the curvature of the circle through three sampled positions
 *      0.5 s apart (REQUEST/1), after the start-up transient (t > 5 s).  The body's vibrations
 *      (wheel hop, bushings) ripple the instantaneous CM acceleration by about 1 %, so a_n and
 *      v^2 are averaged over the same 1 s window; 2e-3 relative (measured 1e-3);
 *  (2) the CM stays on the circle: |R - 50 m| < 0.5 m after 5 s (the path follower works);
 *  (3) the understeer gradient K = d(delta - L/R)/d(a_y) (delta the mean road-wheel steer of
 *      REQUEST/3, R the CM path radius), fitted over a_y = 2 ... 3.5 m/s^2, has the sign and
 *      magnitude of the linear bicycle model K_b = m/L ((b + t)/C_f - (a - t)/C_r): m, a, b, L
 *      from the static equilibrium of the same run (axle loads from the tire Fz, the wheel
 *      centres), C = 2 C_alpha per axle and the pneumatic trail t from `admrun tire eval` at the
 *      static wheel loads (slip angles +-0.05 deg).  Tolerance: 0.9 <= K / K_b <= 3.0.  The bicycle
 *      model leaves out what makes the car more understeering at these levels: the tires'
 *      saturation (for the Fiala file Fy = C tan(a) (1 - x + x^2/3), x = C tan(a) / (3 mu Fz):
 *      about +15 % on the gradient at 2.75 m/s^2) and the lateral load transfer, larger at the
 *      front (stiffer front anti-roll bar), which the PAC2002 file's degressive cornering
 *      stiffness over load turns into more understeer (measured: K / K_b = 1.34 with the Fiala
 *      stand-in), and the roll camber: every wheel leans outward with the body (REQTYP 2, ISO:
 *      +0.65 / +1.05 deg front inner / outer, +1.06 deg rear at a_y = 2.8 m/s^2, growing with
 *      a_y), so the PAC2002 camber thrust points out of the turn at both axles and the slip angles
 *      grow, the front's more.  Measured with Sedan_Pac02Tire.tir: K / K_b = 2.53 (2.0 while
 *      admrun had the inclination's sign reversed and that thrust pointed into the turn, which
 *      puts the camber part of the gradient at about +0.26 K_b); the bound 2.5 was set before
 *      the camber sign was fixed and is 3.0 for that reason.  The steer angles are measured at
 *      the uprights, so compliance and roll steer are in delta, not in the model's error. */
#include "check_vehicle.h"

typedef struct { double t, x, y, vx, vy, ax, ay, delta; } sample;

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: %s ADMRUN SOURCE_DIR WORK_DIR\n", argv[0]);
        return 2;
    }
    const char *admrun = argv[1], *src = argv[2], *work = argv[3];
    const double XC = -1.2, YC = 50.0, R_PATH = 50.0;   /* the command file's circle (m) */
    dc_csv c;
    if (veh_run(admrun, src, work, "vehicle_constant_radius.acf", "vehicle_constant_radius",
                "vehicle_constant_radius", &c) == 0) {
        dc_require("rows to 14 s", c.nrow >= 281 && fabs(dc_at(&c, c.nrow - 1, 0) - 14.0) < 1e-9, "%d rows", c.nrow);
        /* the static row (t = 0, the first): axle loads and positions */
        double fz[4], W = 0;
        for (int k = 0; k < 4; k++) {
            char col[32];
            snprintf(col, sizeof col, "%d3.z", k + 1);
            fz[k] = veh_at(&c, 0, col);
            W += fz[k];
        }
        double xf = 0.5 * (veh_at(&c, 0, "11.x") + veh_at(&c, 0, "21.x")) / 1000.0;
        double xr = 0.5 * (veh_at(&c, 0, "31.x") + veh_at(&c, 0, "41.x")) / 1000.0;
        double L = xf - xr, Wf = fz[0] + fz[1], Wr = fz[2] + fz[3];
        double m = W / VEH_G, a = L * Wr / W, b = L * Wf / W;
        char tir[4096];
        veh_tire_path(src, "vehicle_30.adm", tir, sizeof tir);
        double caf = NAN, car = NAN, tf = NAN, tr = NAN;
        int rc = veh_tire_linear(admrun, tir, fz[0], 10.0, &caf, &tf) | veh_tire_linear(admrun, tir, fz[2], 10.0, &car, &tr);
        dc_require("admrun tire eval runs", rc == 0, "%s", tir);
        double Cf = 2 * caf, Cr = 2 * car;
        double Kb = m / L * ((b + tf) / Cf - (a - tr) / Cr);
        printf("     bicycle model: m %.2f kg, L %.4f m, a %.4f m, b %.4f m; C_alpha %.1f / %.1f N/rad, trail "
               "%.4f / %.4f m per tire (front / rear): K_b = %.4e rad/(m/s^2) = %.3f deg/g\n",
               m, L, a, b, caf, car, tf, tr, Kb, Kb * 180.0 / M_PI * VEH_G);

        sample *s = calloc((size_t)c.nrow, sizeof *s);
        int n = c.nrow;
        for (int i = 0; i < n; i++) {
            s[i].t = dc_at(&c, i, 0);
            s[i].x = veh_at(&c, i, "1.x") / 1000.0;
            s[i].y = veh_at(&c, i, "1.y") / 1000.0;
            s[i].vx = veh_at(&c, i, "4.x") / 1000.0;
            s[i].vy = veh_at(&c, i, "4.y") / 1000.0;
            s[i].ax = veh_at(&c, i, "5.x") / 1000.0;
            s[i].ay = veh_at(&c, i, "5.y") / 1000.0;
            s[i].delta = 0.5 * (veh_at(&c, i, "3.r1") + veh_at(&c, i, "3.r2"));
        }
        /* (1), (2) */
        double e1 = 0, e2 = 0;
        int m1 = 0;
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        int nfit = 0;
        const int HW = 10;   /* half window: 10 outputs = 0.5 s */
        for (int i = HW; i + HW < n; i++) {
            if (s[i].t < 5.0) continue;
            const sample *p = &s[i - HW], *q = &s[i], *r = &s[i + HW];
            double A = 0.5 * fabs((q->x - p->x) * (r->y - p->y) - (r->x - p->x) * (q->y - p->y));
            double d1 = hypot(q->x - p->x, q->y - p->y), d2 = hypot(r->x - q->x, r->y - q->y);
            double d3 = hypot(r->x - p->x, r->y - p->y);
            double kappa = 4.0 * A / (d1 * d2 * d3);
            double an_mean = 0, v2_mean = 0;
            for (int j = i - HW; j <= i + HW; j++) {
                double vj = hypot(s[j].vx, s[j].vy);
                an_mean += fabs(s[j].vx * s[j].ay - s[j].vy * s[j].ax) / vj;
                v2_mean += vj * vj;
            }
            an_mean /= 2 * HW + 1;
            v2_mean /= 2 * HW + 1;
            double e = fabs(an_mean / (v2_mean * kappa) - 1.0);
            double v = hypot(q->vx, q->vy);
            double an = fabs(q->vx * q->ay - q->vy * q->ax) / v;
            if (e > e1) { e1 = e; m1 = i; }
            double Rc = hypot(q->x - XC, q->y - YC);
            e2 = fmax(e2, fabs(Rc - R_PATH));
            if (an >= 2.0 && an <= 3.5) {
                double yv = q->delta - L / Rc;
                sx += an; sy += yv; sxx += an * an; sxy += an * yv;
                nfit++;
            }
        }
        printf("     worst (1) at t = %.2f s: a_n %.5f m/s^2, v %.4f m/s\n", s[m1].t,
               fabs(s[m1].vx * s[m1].ay - s[m1].vy * s[m1].ax) / hypot(s[m1].vx, s[m1].vy), hypot(s[m1].vx, s[m1].vy));
        dc_check("(1) lateral acceleration = v^2/R of the trajectory (rel)", e1, 2e-3);
        dc_check("(2) the CM on the 50 m circle after 5 s (m)", e2, 0.5);
        double K = (nfit * sxy - sx * sy) / (nfit * sxx - sx * sx);
        printf("     measured K = %.4e rad/(m/s^2) = %.3f deg/g over %d samples (a_y 2 .. 3.5 m/s^2); "
               "K / K_b = %.3f\n", K, K * 180.0 / M_PI * VEH_G, nfit, K / Kb);
        dc_require("(3) enough samples in a_y 2 .. 3.5 m/s^2", nfit >= 20, "%d", nfit);
        dc_require("(3) understeer: K > 0 and K_b > 0", K > 0 && Kb > 0, "K %.4e, K_b %.4e", K, Kb);
        dc_require("(3) 0.9 <= K / K_b <= 3.0", K / Kb >= 0.9 && K / Kb <= 3.0, "%.3f", K / Kb);
        free(s);
    }
    dc_csv_free(&c);
    return dc_finish("deck.vehicle_cornering_long");
}
