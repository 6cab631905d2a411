/* Issue 13, must-show 3 (lateral): the ring tire with tread-block friction rolling freely
 * (kappa = 0 after ring_rig_start) at 20 m/s on a flat road at the seed file's 20 mm static
 * load (3600 N), the rim driven kinematically (tests/unit/ring_rolling.h), the seed's 0.2 ms
 * step and BDF_parameter, at slip angles alpha (the wheel centre moving at V (cos alpha,
 * -sin alpha, 0) in the wheel frame, ISO: Fy > 0 for alpha > 0).  Fy(alpha) must
 *  (a) start linearly through 0: the line through Fy(0.005) and Fy(0.015) crosses 0 within
 *      0.003 rad of alpha = 0;
 *  (b) have a cornering stiffness C_alpha (that line's slope) in the passenger-car range:
 *      the repository's passenger-car Magic Formula files give at Fz = 3600 N
 *      Ky = PKY1 FNOMIN sin(2 atan(Fz / (PKY2 FNOMIN))) = 19.3 Fz / rad (tests/data/tires/
 *      seed/pac2002_example.tir, 235/60 R16) and 12.3 Fz / rad (tests/data/tires/public/
 *      mf_185_80R14.tir); the test allows 8.6 .. 25 (those -30 % / +30 %);
 *  (c) stay below the brush model of the tread alone, C = 2 c_p a^2 (c_p = k_blk_t / block
 *      pitch, 2a = the model's contact length), and above 0.3 of it: laterally the belt on its
 *      foundation (k_lat / chord = 3.2e5 N/m^2 for the seed file) is about 40 times softer per
 *      length than the tread (1.4e7 N/m^2), so the carcass, not the tread, sets most of the
 *      cornering stiffness (0.5 of the brush value when this test was written);
 *  (d) peak and fall: the larger of Fy(0.1), Fy(0.2) above Fy(0.5), below mu_adhesion Fz;
 *  (e) reach the sliding plateau governed by the file's mu values: at alpha = 0.5 (every
 *      block sliding sideways at V sin alpha = 9.6 m/s) Fy / Fz = ring_friction_mu(mean
 *      ground pressure, that speed) within 5 % (the free-rolling offset adds a small
 *      longitudinal share to the sliding).
 * Ramps and averaging as in test_ring_tread_fx.c.  Test time ~2 s. */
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
    double alphas[] = {0.005, 0.015, 0.1, 0.5, 0.2};
    double settle[] = {0.04, 0.04, 0.0, 0.0, 0.0};
    ring_rig_result r[5];
    for (int k = 0; k < 5; k++) {
        ring_rig_slip(&g, 0.0, alphas[k]);
        r[k] = ring_rig_run(&g, 0.02, settle[k], 0.016);
        printf("alpha %.3f: Fy %8.1f N  Fx %7.1f N  Fz %7.1f N  Fy/Fz %.4f  blocks in contact "
               "%.1f, sliding %.3f\n", alphas[k], r[k].fy, r[k].fx, r[k].fz, r[k].fy / r[k].fz,
               r[k].contact_blocks, r[k].sliding_share);
    }
    /* (a), (b) */
    double c_alpha = (r[1].fy - r[0].fy) / (alphas[1] - alphas[0]);
    double alpha0 = alphas[0] - r[0].fy / c_alpha, fz = r[0].fz;
    printf("C_alpha = %.0f N/rad = %.2f Fz/rad; Fy = 0 at alpha %.5f\n", c_alpha, c_alpha / fz,
           alpha0);
    CHECK(fabs(alpha0) < 0.003);
    CHECK(r[0].fy > 0.0 && r[1].fy > r[0].fy);
    CHECK(c_alpha / fz > 8.6 && c_alpha / fz < 25.0);
    /* (c) */
    double pitch = m.chord0 / m.n_blocks, c_p = m.k_blk_t / pitch;
    double a = 0.5 * r[0].contact_blocks * pitch, brush = 2.0 * c_p * a * a;
    printf("brush: c_p = %.4g N/m^2 (belt lateral foundation %.4g N/m^2), contact length %.1f "
           "mm, C = %.0f N; model / brush %.3f\n", c_p, m.k_lat / m.chord0, 2e3 * a, brush,
           c_alpha / brush);
    CHECK(c_alpha <= brush && c_alpha >= 0.3 * brush);
    /* (d) */
    double peak = fmax(r[2].fy / r[2].fz, r[4].fy / r[4].fz), plateau = r[3].fy / r[3].fz;
    double p_mean = r[3].fz / (r[3].contact_blocks * m.blk_area);
    double mu_adh = ring_friction_mu(&m.friction, p_mean, 0.0);
    printf("peak Fy/Fz of alpha 0.1, 0.2: %.4f (mu_adhesion %.3f), plateau %.4f\n", peak, mu_adh,
           plateau);
    CHECK(peak > plateau);
    CHECK(peak < mu_adh);
    /* (e) */
    double v_slide = g.speed * sin(alphas[3]);
    double mu_plateau = ring_friction_mu(&m.friction, p_mean, v_slide);
    printf("plateau: mean ground pressure %.3f bar, file mu there at %.2f m/s = %.4f\n",
           p_mean * 1e-5, v_slide, mu_plateau);
    CHECK_NEAR(plateau, mu_plateau, 0.0, 0.05);
    CHECK(r[3].sliding_share > 0.95);
    ring_rig_free(&g);
    ring_model_free_tables(&m);
    return check_finish("test_ring_tread_fy");
}
