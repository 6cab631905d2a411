/* PAC2002 / MF-Tyre 5.x / PAC-TIME property files: reading the parameters and their defaults.
 *
 * What this reads (tire-models.md §2.3, §15, pitfall 17.9):
 *  - [MODEL] PROPERTY_FILE_FORMAT 'PAC2002', 'MF_05', 'PAC-TIME', or 'USER' with FITTYP 5, 6 or 21
 *    (MF-Tyre 5.x exports, e.g. MFeval's MF 5.2 example) or FITTYP 61, 62 (MF-Tyre 6.1 / 6.2, the
 *    files suppliers deliver today: p->mf6 = 1).  'USER' with another FITTYP, a FITTYP that is
 *    none of 5, 6, 21, 61, 62, and every other format are errors.
 *  - MF 6.x only: [OPERATING_CONDITIONS] INFLPRES (the pressure the tire runs at) and NOMPRES
 *    (the nominal pressure of the fit), both following [UNITS] PRESSURE, give
 *    dpi = (INFLPRES - NOMPRES)/NOMPRES, INFLPRES first limited to [INFLATION_PRESSURE_RANGE]
 *    PRESMIN..PRESMAX.  A given INFLPRES or NOMPRES must be positive (error naming file, line
 *    and key); INFLPRES without NOMPRES is an error; both absent means the nominal pressure
 *    (dpi = 0, with a warning).
 *  - TYRESIDE 'LEFT', 'RIGHT', 'SYMMETRIC', 'UNKNOWN' or absent.  SYMMETRIC removes the
 *    asymmetric (conicity / ply-steer) coefficients at load time, as the seed says Adams does
 *    during initialisation; LEFT/RIGHT let mf52_steady mirror the tire when it sits on the other
 *    side; UNKNOWN or absent means "use as measured".
 *  - [UNITS] applies to the dimensional keys (FNOMIN, UNLOADED_RADIUS, VERTICAL_STIFFNESS, LONGVL,
 *    the angle and load ranges, ...); the Magic Formula coefficients are dimensionless and are
 *    taken as written.
 *  - Every coefficient missing from a file takes the default of the one table in mf52_params.c
 *    (zero, except the scaling factors L* = 1 and the few the table documents), and the file's
 *    reliance on defaults is recorded per parameter (mf52_print_defaults).
 *
 * Values live in one array indexed by the MF52_<NAME> enum, so the equations read
 * `p->v[MF52_PDX1]`, and the table that names, places and defaults each key is the only list of
 * parameters in the code. */
#ifndef ADMRUN_TIRE_MF52_PARAMS_H
#define ADMRUN_TIRE_MF52_PARAMS_H

#include <stdio.h>

#include "parser/diag.h"
#include "parser/teimorbit.h"

/* X(NAME, BLOCK, DEFAULT, DIMS): DIMS is a teim_unit_factor expression for keys that follow
 * [UNITS], NULL for dimensionless ones.  Order = the order mf52_print_defaults lists them. */
#define MF52_PARAMETER_TABLE(X)                                                     \
    /* [MODEL] */                                                                   \
    X(FITTYP, "MODEL", 0.0, NULL)                                                   \
    X(LONGVL, "MODEL", 0.0, "length/time")                                          \
    X(VXLOW, "MODEL", 0.0, "length/time")                                           \
    /* [DIMENSION] */                                                               \
    X(UNLOADED_RADIUS, "DIMENSION", 0.0, "length")                                  \
    X(WIDTH, "DIMENSION", 0.0, "length")                                            \
    X(ASPECT_RATIO, "DIMENSION", 0.0, NULL)                                         \
    X(RIM_RADIUS, "DIMENSION", 0.0, "length")                                       \
    X(RIM_WIDTH, "DIMENSION", 0.0, "length")                                        \
    /* [VERTICAL] (read for the vertical model; the steady equations use FNOMIN) */ \
    X(FNOMIN, "VERTICAL", 0.0, "force")                                             \
    X(VERTICAL_STIFFNESS, "VERTICAL", 0.0, "force/length")                          \
    X(VERTICAL_DAMPING, "VERTICAL", 0.0, "force*time/length")                       \
    X(BREFF, "VERTICAL", 0.0, NULL)                                                 \
    X(DREFF, "VERTICAL", 0.0, NULL)                                                 \
    X(FREFF, "VERTICAL", 0.0, NULL)                                                 \
    X(QV1, "VERTICAL", 0.0, NULL)                                                   \
    X(QV2, "VERTICAL", 0.0, NULL)                                                   \
    X(QFZ1, "VERTICAL", 0.0, NULL)                                                  \
    X(QFZ2, "VERTICAL", 0.0, NULL)                                                  \
    X(QFCX1, "VERTICAL", 0.0, NULL)                                                 \
    X(QFCY1, "VERTICAL", 0.0, NULL)                                                 \
    X(QFCG1, "VERTICAL", 0.0, NULL)                                                 \
    X(BOTTOMING_RADIUS, "DIMENSION", 0.0, "length")                                 \
    /* validity ranges: absent = no limit (see mf52_params.c) */                    \
    X(KPUMIN, "LONG_SLIP_RANGE", -1e300, NULL)                                      \
    X(KPUMAX, "LONG_SLIP_RANGE", 1e300, NULL)                                       \
    X(ALPMIN, "SLIP_ANGLE_RANGE", -1e300, "angle")                                  \
    X(ALPMAX, "SLIP_ANGLE_RANGE", 1e300, "angle")                                   \
    X(CAMMIN, "INCLINATION_ANGLE_RANGE", -1e300, "angle")                           \
    X(CAMMAX, "INCLINATION_ANGLE_RANGE", 1e300, "angle")                            \
    X(FZMIN, "VERTICAL_FORCE_RANGE", 0.0, "force")                                  \
    X(FZMAX, "VERTICAL_FORCE_RANGE", 1e300, "force")                                \
    /* [SCALING_COEFFICIENTS]: 1 = unscaled (seed: "The default value of these factors is 1") */ \
    X(LFZO, "SCALING_COEFFICIENTS", 1.0, NULL)                                      \
    X(LCX, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LMUX, "SCALING_COEFFICIENTS", 1.0, NULL)                                      \
    X(LEX, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LKX, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LHX, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LVX, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LGAX, "SCALING_COEFFICIENTS", 1.0, NULL)                                      \
    X(LCY, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LMUY, "SCALING_COEFFICIENTS", 1.0, NULL)                                      \
    X(LEY, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LKY, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LHY, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LVY, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LGAY, "SCALING_COEFFICIENTS", 1.0, NULL)                                      \
    X(LKC, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LTR, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LRES, "SCALING_COEFFICIENTS", 1.0, NULL)                                      \
    X(LGAZ, "SCALING_COEFFICIENTS", 1.0, NULL)                                      \
    X(LXAL, "SCALING_COEFFICIENTS", 1.0, NULL)                                      \
    X(LYKA, "SCALING_COEFFICIENTS", 1.0, NULL)                                      \
    X(LVYKA, "SCALING_COEFFICIENTS", 1.0, NULL)                                     \
    X(LS, "SCALING_COEFFICIENTS", 1.0, NULL)                                        \
    X(LSGKP, "SCALING_COEFFICIENTS", 1.0, NULL)                                     \
    X(LSGAL, "SCALING_COEFFICIENTS", 1.0, NULL)                                     \
    X(LGYR, "SCALING_COEFFICIENTS", 1.0, NULL)                                      \
    X(LMX, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LVMX, "SCALING_COEFFICIENTS", 1.0, NULL)                                      \
    X(LMY, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LCZ, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    /* [LONGITUDINAL_COEFFICIENTS] */                                               \
    X(PCX1, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PDX1, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PDX2, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PDX3, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PEX1, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PEX2, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PEX3, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PEX4, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PKX1, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PKX2, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PKX3, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PHX1, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PHX2, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PVX1, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PVX2, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(RBX1, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(RBX2, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(RCX1, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(REX1, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(REX2, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(RHX1, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PTX1, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PTX2, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PTX3, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    /* [OVERTURNING_COEFFICIENTS]: QSX1-3 are PAC2002's; QSX4-14 (TNO / MF 6 terms that some \
       PAC2002 files carry) default to 0, which gives the PAC2002 equation exactly */ \
    X(QSX1, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                  \
    X(QSX2, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                  \
    X(QSX3, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                  \
    X(QSX4, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                  \
    X(QSX5, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                  \
    X(QSX6, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                  \
    X(QSX7, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                  \
    X(QSX8, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                  \
    X(QSX9, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                  \
    X(QSX10, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                 \
    X(QSX11, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                 \
    X(QSX12, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                 \
    X(QSX13, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                 \
    X(QSX14, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                 \
    /* [LATERAL_COEFFICIENTS] */                                                    \
    X(PCY1, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PDY1, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PDY2, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PDY3, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PEY1, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PEY2, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PEY3, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PEY4, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PKY1, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PKY2, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PKY3, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    /* PKY4: PAC-TIME only; PAC2002 has the constant 2 in its place (seed eq. 39) */ \
    X(PKY4, "LATERAL_COEFFICIENTS", 2.0, NULL)                                      \
    X(PKY5, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PKY6, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PHY1, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PHY2, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PHY3, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PVY1, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PVY2, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PVY3, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PVY4, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(RBY1, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(RBY2, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(RBY3, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(RCY1, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(REY1, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(REY2, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(RHY1, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(RHY2, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(RVY1, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(RVY2, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(RVY3, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(RVY4, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(RVY5, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(RVY6, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PTY1, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PTY2, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    /* [ROLLING_COEFFICIENTS] */                                                    \
    X(QSY1, "ROLLING_COEFFICIENTS", 0.0, NULL)                                      \
    X(QSY2, "ROLLING_COEFFICIENTS", 0.0, NULL)                                      \
    X(QSY3, "ROLLING_COEFFICIENTS", 0.0, NULL)                                      \
    X(QSY4, "ROLLING_COEFFICIENTS", 0.0, NULL)                                      \
    /* [ALIGNING_COEFFICIENTS] */                                                   \
    X(QBZ1, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QBZ2, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QBZ3, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QBZ4, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QBZ5, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QBZ9, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QBZ10, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                    \
    X(QCZ1, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QDZ1, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QDZ2, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QDZ3, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QDZ4, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QDZ6, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QDZ7, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QDZ8, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QDZ9, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QEZ1, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QEZ2, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QEZ3, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QEZ4, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QEZ5, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QHZ1, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QHZ2, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QHZ3, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QHZ4, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(SSZ1, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(SSZ2, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(SSZ3, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(SSZ4, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QTZ1, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(MBELT, "ALIGNING_COEFFICIENTS", 0.0, "mass")                                  \
    /* MF-Tyre 6.1 / 6.2 only (FITTYP 61, 62; tire-models.md §5, mf61_forces.c).  A 5.x or     \
       PAC2002 file never reads them into its equations. */                         \
    X(INFLPRES, "OPERATING_CONDITIONS", 0.0, "pressure")                            \
    X(NOMPRES, "OPERATING_CONDITIONS", 0.0, "pressure")                             \
    X(PRESMIN, "INFLATION_PRESSURE_RANGE", -1e300, "pressure")                      \
    X(PRESMAX, "INFLATION_PRESSURE_RANGE", 1e300, "pressure")                       \
    X(LKYC, "SCALING_COEFFICIENTS", 1.0, NULL)                                      \
    X(LKZC, "SCALING_COEFFICIENTS", 1.0, NULL)                                      \
    X(LMP, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(PPX1, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PPX2, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PPX3, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PPX4, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(RBX3, "LONGITUDINAL_COEFFICIENTS", 0.0, NULL)                                 \
    X(PPY1, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PPY2, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PPY3, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PPY4, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PPY5, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PKY7, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PEY5, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(RBY4, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PPZ1, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(PPZ2, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                     \
    X(QDZ10, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                    \
    X(QDZ11, "ALIGNING_COEFFICIENTS", 0.0, NULL)                                    \
    X(PPMX1, "OVERTURNING_COEFFICIENTS", 0.0, NULL)                                 \
    X(QSY5, "ROLLING_COEFFICIENTS", 0.0, NULL)                                      \
    X(QSY6, "ROLLING_COEFFICIENTS", 0.0, NULL)                                      \
    /* QSY7 = 1 when absent: My then grows with Fz as MF 5.2's law does */          \
    X(QSY7, "ROLLING_COEFFICIENTS", 1.0, NULL)                                      \
    X(QSY8, "ROLLING_COEFFICIENTS", 0.0, NULL)                                      \
    X(PFZ1, "VERTICAL", 0.0, NULL)                                                  \
    /* PAC MC (motorcycle, tire/pacmc_forces.c) only: the camber shape factor, the lateral \
       relaxation length's load, and the scaling factors of the camber Magic Formula */ \
    X(PCY2, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(PTY3, "LATERAL_COEFFICIENTS", 0.0, NULL)                                      \
    X(LCC, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    X(LEC, "SCALING_COEFFICIENTS", 1.0, NULL)                                       \
    /* MF 6.x relaxation lengths (USE_MODE 11-15): sigma = |K/C| with the carcass         \
       stiffnesses C at the load and pressure (tire/mf52_transient.h) */                  \
    X(LONGITUDINAL_STIFFNESS, "STRUCTURAL", 0.0, "force/length")                    \
    X(LATERAL_STIFFNESS, "STRUCTURAL", 0.0, "force/length")                         \
    X(PCFX1, "STRUCTURAL", 0.0, NULL)                                               \
    X(PCFX2, "STRUCTURAL", 0.0, NULL)                                               \
    X(PCFX3, "STRUCTURAL", 0.0, NULL)                                               \
    X(PCFY1, "STRUCTURAL", 0.0, NULL)                                               \
    X(PCFY2, "STRUCTURAL", 0.0, NULL)                                               \
    X(PCFY3, "STRUCTURAL", 0.0, NULL)

#define MF52_ENUM_ENTRY_(name, block, def, dims) MF52_##name,
typedef enum mf52_param_id { MF52_PARAMETER_TABLE(MF52_ENUM_ENTRY_) MF52_NPARAMS } mf52_param_id;
#undef MF52_ENUM_ENTRY_

typedef enum mf52_format {
    MF52_FORMAT_PAC2002,   /* 'PAC2002' */
    MF52_FORMAT_MF05,      /* 'MF_05' (MF-Tyre 5.0 files, e.g. the FEDA fits) */
    MF52_FORMAT_USER_MF5,  /* 'USER' with FITTYP 5, 6 or 21 (TNO MF-Tyre 5.x export) */
    MF52_FORMAT_PACTIME,   /* 'PAC-TIME' */
    MF52_FORMAT_USER_MF6,  /* 'USER' with FITTYP 61 or 62 (TNO MF-Tyre 6.1 / 6.2 export) */
    MF52_FORMAT_PACMC      /* 'PAC_MC' / 'PAC-MC' (motorcycle, tire/pacmc.c) */
} mf52_format;

typedef enum mf52_tyreside {
    MF52_TYRESIDE_ABSENT,    /* no TYRESIDE key: as measured */
    MF52_TYRESIDE_UNKNOWN,   /* 'UNKNOWN': as measured */
    MF52_TYRESIDE_LEFT,
    MF52_TYRESIDE_RIGHT,
    MF52_TYRESIDE_SYMMETRIC  /* asymmetric coefficients zeroed at load */
} mf52_tyreside;

typedef struct mf52_params {
    double v[MF52_NPARAMS];              /* SI where the key follows [UNITS] */
    unsigned char present[MF52_NPARAMS]; /* 1 = read from the file, 0 = the table's default */
    unsigned char zeroed_symmetric[MF52_NPARAMS]; /* 1 = set to 0 because TYRESIDE=SYMMETRIC */
    mf52_format format;
    mf52_tyreside tyreside;
    int fittyp;                  /* 0 when the file gives none */
    int use_mode;                /* USE_MODE as written (sign = mirroring, tens = transient);
                                    the caller may change it after loading */
    int combined_weighting;      /* 1: the file supplies combined-slip coefficients (R*X*, R*Y*),
                                    so the cosine weighting functions are used; 0: friction
                                    ellipse (seed "Combined Slip with friction ellipse") */
    int old_rolling_resistance;  /* 1: FITTYP 5 with QSY1 = QSY2 = 0 -> My = R0*(SVx + Kx*SHx) */
    int use_mode_defaulted;      /* 1: the file has no USE_MODE (4 assumed) */
    int mf6;                     /* 1: MF-Tyre 6.1 / 6.2 file (FITTYP 61, 62): mf52_steady runs
                                    the 6.1 equations of tire/mf61_forces.c */
    int pacmc;                   /* 1: PAC MC (motorcycle) file: mf52_steady runs the equations
                                    of tire/pacmc_forces.c */
    double dpi;                  /* MF 6.x (INFLPRES - NOMPRES)/NOMPRES, INFLPRES limited to
                                    [PRESMIN, PRESMAX]; 0 for every other file */
    char source[512];            /* the file name, for messages */
} mf52_params;

/* Reads a property file.  Returns 0 on success; otherwise non-zero with every problem reported
 * in d as `file:line:col: error: [BLOCK] KEY: ...` (unknown format, missing or non-positive
 * FNOMIN / UNLOADED_RADIUS, a coefficient that is not a number, a unit the [UNITS] block does not
 * know, ...).  Warnings (e.g. a missing USE_MODE) also go to d. */
int mf52_load(const char *path, mf52_params *p, diag_list *d);

/* Same, from a file already read by the TeimOrbit reader (its diagnostics are the caller's). */
int mf52_load_teim(const teim_file *f, mf52_params *p, diag_list *d);

/* The key name, block and default of one parameter. */
const char *mf52_param_name(mf52_param_id id);
const char *mf52_param_block(mf52_param_id id);
double mf52_param_default(mf52_param_id id);
/* The parameter whose key is `name` (case-insensitive), or -1. */
int mf52_param_find(const char *name);

/* Lists, for this tire, every parameter the file did not give and the default it got, and every
 * coefficient TYRESIDE=SYMMETRIC zeroed; returns how many defaults were used. */
int mf52_print_defaults(const mf52_params *p, FILE *out);

/* 0 when parameter id plays no part in this file's equations (the MF 6.x-only keys in a 5.x or
 * PAC2002 file, PKY4-PKY7 where the law has none), so default listings can leave it out. */
int mf52_param_used(const mf52_params *p, mf52_param_id id);

/* Short names for messages ("PAC2002", "MF_05", "USER (FITTYP 6)", "PAC-TIME"). */
const char *mf52_format_name(mf52_format f);
const char *mf52_tyreside_name(mf52_tyreside s);

#endif
