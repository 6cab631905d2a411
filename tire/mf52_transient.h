/* PAC2002 / MF 5.2 transient behaviour, USE_MODE 11-15: the stretched-string (first-order
 * relaxation) model of the seed's "Transient Behavior in PAC2002", in the form valid at zero
 * speed, and the low-speed handling (VXLOW) that makes it smooth through standstill.
 *
 * States (SI, carried by the tire's two DIFFs of the STI, tire/sti.h): the deflections of the
 * string at the first point of contact,
 *   u  longitudinal (m),  v  lateral (m).
 * Equations (seed eq. 92, 93: the relaxation equations multiplied by the speed, so that they
 * hold at Vx = 0), in the interface's ISO slip convention (tire/tire_model.h):
 *   sigma_kappa du/dt + |Vcx| u = -sigma_kappa Vsx      kappa' = u / sigma_kappa
 *   sigma_alpha dv/dt + |Vcx| v =  sigma_alpha Vsy      alpha' = atan(v / sigma_alpha)
 * (seed eq. 96, 97).  In steady state u/sigma = -Vsx/|Vcx| = kappa and v/sigma = tan(alpha), so
 * the lagged slips equal the steady ones.  The seed writes Vx and kappa' = u/sigma sgn(Vx); with
 * |Vcx| the decay term stays stable rolling backwards, the same steady state follows without the
 * sgn, and the sign of the longitudinal source term is the one that matches kappa = -Vsx/|Vcx|
 * (the seed's Fiala chapter writes it, -sigma Vsx; the PAC2002 chapter's copy lost the minus).
 * Rolling, the deflection follows the slip speed over a relaxation length of travel; at
 * standstill (Vcx = 0) du/dt = -Vsx, dv/dt = Vsy: the tire is a spring of stiffness
 * K/sigma, no division by the speed anywhere.
 *
 * Relaxation lengths (seed eq. 94, 95; tire-models.md §4.1), at the tire's load Fz:
 *   sigma_kappa = Fz (PTX1 + PTX2 dfz) exp(-PTX3 dfz) (R0/Fz0) LSGKP
 *   sigma_alpha = PTY1 sin(2 atan(Fz / (PTY2 Fz0 LFZO))) (1 - PKY3 |gamma_y|) R0 LFZO LSGAL
 * dfz = (Fz - Fz0')/Fz0', Fz0' = LFZO Fz0, gamma_y = gamma LGAY.  The seed prints eq. 94 with
 * exp(+PTX3 dfz); the MF-Tyre 5.2 equations the PAC2002 files are fitted with (and MFeval,
 * validated against TNO's model) have exp(-PTX3 dfz), which is taken here (PTX3 is small in
 * fitted files, 0.036 in datasets/pac2002_transient: 0.2 % at 5 % overload).
 *
 * MF-Tyre 6.1 / 6.2 files (p->mf6) have no PTX/PTY: their lengths are the slip stiffness over
 * the carcass stiffness (2010 paper eq. 17-19; MF-Tyre 6.1 A3.9, as MFeval's calculateRelax),
 *   sigma_kappa = |Kxk / Cx|,  Cx = LONGITUDINAL_STIFFNESS (1 + PCFX1 dfz + PCFX2 dfz^2)(1 + PCFX3 dpi)
 *   sigma_alpha = |Kya / Cy|,  Cy = LATERAL_STIFFNESS (1 + PCFY1 dfz + PCFY2 dfz^2)(1 + PCFY3 dpi)
 * with Kxk, Kya the 6.1 steady stiffnesses (pressure terms PPX1-2, PPY1-2, camber PKY3, PKY5)
 * of tire/mf61_forces.c at the load, the inclination and the file's INFLPRES (p->dpi); LSGKP,
 * LSGAL are MF 5.2 factors and do not apply.  The Kya is the one without turn slip (zeta3 = 1):
 * the relaxation length is a property of the carcass, not of the spin.  The load check asks
 * for [STRUCTURAL] LONGITUDINAL_STIFFNESS (modes 11, 13-15) and LATERAL_STIFFNESS (12-15)
 * giving positive lengths at FNOMIN.
 *
 * USE_MODE 11-15 (seed table "USE_MODE Values of PAC2002"): the units digit picks the outputs
 * and the slip combination as in steady state (1 Fx My, 2 Fy Mx Mz, 3 uncombined, 4 combined,
 * 5 combined + turn slip); the tens digit 1 replaces kappa and alpha by the lagged kappa',
 * alpha'.  A state whose force the mode does not give (v in mode 11, u in mode 12) is not
 * needed: it decays (du/dt = -u / 1 s), so it stays zero.  The lengths a mode needs must be
 * positive at FNOMIN: PTX1 > 0 for 11, 13-15; PTY1 > 0 and PTY2 > 0 for 12-15
 * (mf52_transient_check, at load: a clear error naming the file and the key).
 *
 * Low speed, |Vcx| < VXLOW (tire-models.md §4.5; the seed: "VXLOW ... Threshold for scaling
 * down forces and moments").  The lagged slips need no low-speed limiting (they are deflections,
 * finite at standstill), but what the Magic Formula gives at zero slip -- the shifts SHx, SVx,
 * SHy, SVy (conicity, ply-steer), the rolling resistance My -- comes from rolling and would
 * push a standing tire.  With the smooth factor of MFeval's low-speed model
 *   r = 1 - W,  W = 0.5 (1 + cos(pi Vcx / VXLOW))  (r = 0 at standstill, 1 from VXLOW up, C1)
 * the tire gives F(kappa', alpha') - (1 - r) F(0, 0) for Fx, Fy, Mz (at standstill it is a pure
 * spring about its undeflected state) and r My (no rolling resistance without rolling, and no
 * jump of sgn(Vcx) through zero).  Mx and Fz are not reduced.  VXLOW absent or <= 0: the seed's
 * "approximately 1 m/s". */
#ifndef ADMRUN_TIRE_MF52_TRANSIENT_H
#define ADMRUN_TIRE_MF52_TRANSIENT_H

#include "parser/diag.h"
#include "parser/teimorbit.h"
#include "tire/mf52_params.h"

enum { MF52_STRING_U = 0, MF52_STRING_V = 1, MF52_STRING_NSTATES = 2 };

/* 1 when |use_mode| is 10..15 (the stretched-string modes). */
int mf52_is_string_mode(int use_mode);

/* The relaxation lengths (m) at load fz (N) and inclination gamma (rad); 0 where the
 * coefficients give no positive length (no contact, PTX1 = 0, ...). */
void mf52_relaxation_lengths(const mf52_params *p, double fz, double gamma, double *sigma_kappa,
                             double *sigma_alpha);

/* For a stretched-string USE_MODE (the file's): the relaxation coefficients that mode needs
 * must be present and give positive lengths at FNOMIN.  Each problem is an error in d naming
 * file:line:col (or the file) and [BLOCK] KEY.  Returns 0, or -1 on an error. */
int mf52_transient_check(const teim_file *f, const mf52_params *p, diag_list *d);

/* The low-speed factor r of the header comment (0 at Vcx = 0, 1 for |Vcx| >= VXLOW). */
double mf52_low_speed_factor(const mf52_params *p, double vcx);

/* The string at one evaluation: from the states (u, v) and the slip speeds, the lagged slips
 * kappa', alpha' and the state derivatives (m/s).  use_mode's units digit tells which states
 * are needed (the others decay).  fz is the load the lengths are taken at; below 1 % of their
 * FNOMIN value the lengths are held there, so that the string stays a (fast) first-order lag
 * through lift-off instead of dividing by a zero length.  A length that is zero at FNOMIN too
 * (e.g. LSGKP scaled to 0 online) means no lag: the steady slip (kappa, alpha) is used and the
 * state decays. */
typedef struct mf52_string_slip {
    double sigma_kappa, sigma_alpha; /* m */
    double kappa, alpha;             /* lagged slips (rad for alpha) */
} mf52_string_slip;

void mf52_string_rates(const mf52_params *p, int use_mode, double fz, double gamma, double vcx,
                       double vsx, double vsy, double kappa, double alpha, const double *state,
                       double *state_dot, mf52_string_slip *out);

#endif
