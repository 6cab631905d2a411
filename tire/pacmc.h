/* PAC MC, the motorcycle Magic Formula (seed chapter "PAC MC"; tire-models.md §9), behind the
 * common tire interface as tire_model_pacmc (tire/pacmc.c, PROPERTY_FILE_FORMAT 'PAC_MC' or
 * 'PAC-MC').
 *
 * Pieces:
 *   tire/pacmc_forces.c   the steady-state equations (pacmc_forces, run by mf52_steady for a
 *                         file with p->pacmc): MF 5.2 with a camber Magic Formula in Fy0 and its
 *                         own Fx0 shift, Mz0 and combined-slip camber terms;
 *   tire/pacmc_contact.c  the tire cross-section ([SECTION_PROFILE_TABLE]): where the crown
 *                         touches the road at an inclination, loaded radius, contact point;
 *   tire/pacmc.c          the adapter: load checks, USE_MODE, vertical load, transient
 *                         (stretched string with PAC MC's lateral relaxation length, gyroscopic
 *                         couple), outputs moved to the STI's contact point.
 * Reading the file, clamping to the validity ranges, mirroring and the USE_MODE output masks are
 * MF 5.2's (tire/mf52_params.c, tire/mf52_forces.c), as are the vertical spring, effective
 * rolling radius (tire/mf52_vertical.c) and the string's lag (tire/tire_relaxation.h). */
#ifndef ADMRUN_TIRE_PACMC_H
#define ADMRUN_TIRE_PACMC_H

#include "tire/mf52_internal.h"

/* The pure-side-slip quantities of PAC MC at scaled inclination gy (gamma LGAY). */
typedef struct pacmc_lateral {
    double Cy, muy, Dy, Ky, Ey, By, SHy; /* the slip-angle Magic Formula */
    double Cg, Kg, Eg, Bg;               /* the camber Magic Formula (Kg: camber stiffness) */
    double Fy0;
} pacmc_lateral;

void pacmc_lateral_pure(const mf52_params *p, const mf52_point *pt, double gy, pacmc_lateral *l);

/* atan(fz / (den fz0p)) for den > 0, and its limit pi/2 for den <= 0 (see pacmc_forces.c: the
 * load term of the cornering stiffness and of the lateral relaxation length). */
double pacmc_load_atan(double fz, double den, double fz0p);

/* The lateral relaxation length (seed eq. 96), m, at load fz and inclination gamma:
 *   sigma_alpha = PTY1 sin(PTY2 atan(Fz / ((PTY3 + PKY4 gy^2) Fz0'))) (1 - PKY5 gy^2) R0 LFZO LSGAL
 * (0 when not positive). */
double pacmc_sigma_alpha(const mf52_params *p, double fz, double gamma);

#endif
