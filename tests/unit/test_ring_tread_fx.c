/* Issue 13, must-show 3 (longitudinal): the ring tire with tread-block friction rolling at
 * 20 m/s on a flat road at the seed file's 20 mm static load (3600 N: the file's
 * stat_wheel_load_at_20_mm_defl, 60 % of its load index 91), the rim driven kinematically in a
 * standalone rig (tests/unit/ring_rolling.h), the seed's 0.2 ms step and BDF_parameter.
 *
 * Fx(kappa) (kappa relative to the rig's r_roll, which ring_rig_start puts near free
 * rolling; kappa_0 = where Fx = 0, from the small slips) must
 *  (a) start linearly through 0: the line through Fx(0.003) and Fx(0.009) crosses 0 within
 *      0.005 of free rolling, and Fx(0.009) / Fx(0.003) lies where a line through such a zero
 *      puts it;
 *  (b) have a slip stiffness C_kappa (that line's slope) in the passenger-car range: the two
 *      passenger-car Magic Formula files in the repository give, at Fz = 3600 N,
 *      Kx / Fz = (PKX1 + PKX2 dfz) exp(PKX3 dfz) = 21.0 (tests/data/tires/seed/
 *      pac2002_example.tir, 235/60 R16) and 19.6 (tests/data/tires/public/mf_185_80R14.tir);
 *      the test allows 14 .. 27 (those +-30 %);
 *  (c) stay below the brush model of the tread alone and within 35 % of it: C = 2 c_p a^2,
 *      c_p = k_blk_t / (block pitch on the road), 2a = the model's own contact length
 *      (blocks in contact x pitch); the belt stretching in the footprint and the tangential
 *      foundation are in series with the tread, so the ring tire is softer (0.76 of the brush
 *      value when this test was written);
 *  (d) peak and fall: Fx(0.1) above Fx(0.5) and below mu_adhesion Fz;
 *  (e) reach the sliding plateau governed by the file's mu values: at kappa = 0.5 (nearly
 *      every block sliding, at (0.5 - kappa_0) V = 10 m/s) Fx / Fz =
 *      ring_friction_mu(mean ground pressure Fz / (blocks in contact x block rubber area),
 *      that speed) within 4 %.
 * Each slip is ramped in over 20 ms (longer than the belt rotation mode's 16 ms period, so the
 * ramp hardly rings it) and averaged over 16 ms; the small slips are held 40 ms longer (the
 * belt's longitudinal relaxation).  Test time ~2 s. */
#include "tests/check.h"
#include "tests/unit/ring_rolling.h"

int main(void)
{
    ring_file_data p;
    ring_model m;
    ring_test_load_seed(&p, &m);
    ring_rig g;
    ring_rig_init(&g, &m, p.defl[1], 20.0, m.r_belt);
    ring_rig_start(&g);

    /* each slip ramped in over 20 ms (longer than the belt rotation mode's period, 16 ms, so
     * the ramp hardly rings it) and averaged over 16 ms (one period of what rings) */
    double kappas[] = {0.003, 0.009, 0.1, 0.5};
    double settle[] = {0.04, 0.04, 0.0, 0.0};
    ring_rig_result r[4];
    for (int k = 0; k < 4; k++) {
        ring_rig_slip(&g, kappas[k], 0.0);
        r[k] = ring_rig_run(&g, 0.02, settle[k], 0.016);
        printf("kappa %.3f: Fx %8.1f N  Fz %7.1f N  Fx/Fz %.4f  blocks in contact %.1f, "
               "sliding %.3f\n", kappas[k], r[k].fx, r[k].fz, r[k].fx / r[k].fz,
               r[k].contact_blocks, r[k].sliding_share);
    }
    /* (a), (b) */
    double c_kappa = (r[1].fx - r[0].fx) / (kappas[1] - kappas[0]);
    double kappa0 = kappas[0] - r[0].fx / c_kappa, fz = r[0].fz;
    printf("C_kappa = %.0f N = %.2f Fz; Fx = 0 at kappa %.5f\n", c_kappa, c_kappa / fz, kappa0);
    CHECK(fabs(kappa0) < 0.005);
    CHECK(r[0].fx > 0.0 && r[1].fx > r[0].fx);
    CHECK(c_kappa / fz > 14.0 && c_kappa / fz < 27.0);
    /* (c) */
    double pitch = m.chord0 / m.n_blocks, c_p = m.k_blk_t / pitch;
    double a = 0.5 * r[0].contact_blocks * pitch, brush = 2.0 * c_p * a * a;
    printf("brush: c_p = %.4g N/m^2, contact length %.1f mm, C = %.0f N; model / brush %.3f\n",
           c_p, 2e3 * a, brush, c_kappa / brush);
    CHECK(c_kappa <= brush && c_kappa >= 0.65 * brush);
    /* (d) */
    double peak = r[2].fx / r[2].fz, plateau = r[3].fx / r[3].fz;
    double p_mean = r[3].fz / (r[3].contact_blocks * m.blk_area);
    double mu_adh = ring_friction_mu(&m.friction, p_mean, 0.0);
    printf("Fx/Fz at kappa 0.1: %.4f (mu_adhesion %.3f), plateau %.4f\n", peak, mu_adh, plateau);
    CHECK(peak > plateau);
    CHECK(peak < mu_adh);
    /* (e) */
    double v_slide = (kappas[3] - kappa0) * g.speed;
    double mu_plateau = ring_friction_mu(&m.friction, p_mean, v_slide);
    printf("plateau: mean ground pressure %.3f bar, file mu there at %.2f m/s = %.4f\n",
           p_mean * 1e-5, v_slide, mu_plateau);
    CHECK_NEAR(plateau, mu_plateau, 0.0, 0.04);
    CHECK(r[3].sliding_share > 0.95);
    ring_rig_free(&g);
    ring_model_free_tables(&m);
    return check_finish("test_ring_tread_fx");
}
