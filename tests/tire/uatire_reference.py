#!/usr/bin/env python3
"""Independent steady-state UA-Tire (Gim / Nikravesh) for tests/unit/test_uatire_vs_reference.c.

Written from the seed's chapter "Using the UA-Tire Model" (../shared/seeds/adams-tire-reference.txt,
"Force Evaluation in UA-Tire" and "Tire Forces and Moments in the SAE Coordinate System") and the
reconstruction decisions documented in tire/uatire.c; it shares no code with tire/.  It works in the
seed's own SAE axes (alpha, Fy, Mz of the opposite sign to ISO; the inclination is the same
number in both, positive with the top leaning to the right seen from behind) and converts at the
end, where the C code works in ISO throughout.

usage: uatire_reference.py FILE.tir < points
  each input line: fz kappa alpha gamma vx [rho]   (SI, radians, ISO inputs as `tire eval` takes
  them; rho optional: the penetration, else fz / VERTICAL_STIFFNESS)
  each output line: fx fy mz my (ISO W, %.17g)
"""
import math
import sys


def read_tir(path):
    blocks, block = {}, None
    units = {}
    for raw in open(path):
        line = raw.split('$')[0].strip()
        if not line or line.startswith('!'):
            continue
        if line.startswith('['):
            block = line.strip('[]').strip().upper()
            blocks.setdefault(block, {})
            continue
        if '=' in line and block is not None:
            key, val = line.split('=', 1)
            val = val.strip().strip("'").strip()
            try:
                blocks[block][key.strip().upper()] = float(val)
            except ValueError:
                blocks[block][key.strip().upper()] = val
    for k, v in blocks.get('UNITS', {}).items():
        units[k] = str(v).lower()
    if units.get('LENGTH', 'meter') not in ('meter', 'm') or \
       units.get('FORCE', 'newton') not in ('newton', 'n') or \
       units.get('ANGLE', 'rad') not in ('rad', 'radian', 'radians'):
        raise SystemExit('uatire_reference.py: only SI files (meter, newton, rad)')
    return blocks


def sign(x):
    return (x > 0) - (x < 0)


class UATire:
    def __init__(self, blocks):
        d, p = blocks['DIMENSION'], blocks['PARAMETER']
        self.r1 = d['UNLOADED_RADIUS']
        self.kz = p['VERTICAL_STIFFNESS']
        self.cr = p['ROLLING_RESISTANCE']
        self.Cs, self.Ca, self.Cg = p['CSLIP'], p['CALPHA'], p['CGAMMA']
        self.umin, self.umax = p['UMIN'], p['UMAX']

    def sae_forces(self, Fz, rho, Vx, Vsx, Vsy_sae, gamma_sae, omega):
        """The seed's equations in SAE: returns Fx, Fy, Mz, My (SAE)."""
        # slips: braking Vx, traction Vr = Re Omega = Vx - Vsx
        if Vsx >= 0:
            D = abs(Vx)
        else:
            D = abs(Vx - Vsx)
        D = max(D, 1e-3)
        kappa = -Vsx / D                      # SAE kappa: negative braking
        tan_a = Vsy_sae / D                   # SAE alpha
        l = math.sqrt(8.0 * self.r1 * rho)
        rl = self.r1 - rho
        Ss = min(1.0, abs(kappa))
        Sa = min(1.0, abs(tan_a))
        Sg = abs(math.sin(gamma_sae))
        Sag = min(1.0, abs(tan_a - l * math.sin(gamma_sae) / (2.0 * rl)))
        S_star = math.hypot(Ss, Sag)
        mu = self.umax - (self.umax - self.umin) * min(1.0, S_star)
        if S_star > 0:
            mux, muy = mu * Ss / S_star, mu * Sag / S_star
        else:
            mux, muy = mu, 0.0
        Cs, Ca, Cg = self.Cs, self.Ca, self.Cg
        if tan_a * math.sin(gamma_sae) < 0:
            case = 1
        elif Ca * Sa >= Cg * Sg:
            case = 2
        else:
            case = 3
        B1 = (3 * mu * Fz) ** 2 - (3 * Cg * Sg) ** 2
        B2 = 2 * Ca * Sa * Cg * Sg
        B3 = -((Cs * Ss) ** 2 + (Ca * Sa) ** 2)
        if B1 > 0 and B2 * B2 - B1 * B3 >= 0:
            Sn = (B2 + math.sqrt(B2 * B2 - B1 * B3)) / B1
        else:
            Sn = 1.0
        ln = min(1.0, max(0.0, 1.0 - Sn))
        if case == 1:
            Ssc = 3 * mu * Fz / Cs
            Sgc = mu * Fz / Cg if Cg > 0 else math.inf
            Sac = (Cs / Ca) * math.sqrt(Ssc ** 2 - Ss ** 2) - 3 * Cg * Sg / Ca if Ss <= Ssc else -math.inf
            elastic = Sg < Sgc and Ss < Ssc and Sa < Sac
        elif case == 2:
            Ssc = 3 * mu * Fz / Cs
            Sac = (Cs / Ca) * math.sqrt(Ssc ** 2 - Ss ** 2) + 3 * Cg * Sg / Ca if Ss <= Ssc else -math.inf
            elastic = Ss < Ssc and Sa < Sac
        else:
            Sgc = (3 * mu * Fz + Ca * Sa) / (3 * Cg) if Cg > 0 else math.inf
            r = (3 * mu * Fz) ** 2 - (Ca * Sa - 3 * Cg * Sg) ** 2
            Ssc = math.sqrt(r) / Cs if r >= 0 else -1.0
            elastic = Sg < Sgc and Ss < Ssc
        eta = Sg * math.sqrt(rl * rl - l * l / 4) if rl * rl - l * l / 4 > 0 else 0.0
        if elastic:
            P = 1 - 3 * ln ** 2 + 2 * ln ** 3
            F_xi = Cs * Ss * ln ** 2 + mux * Fz * P
            if case == 1:
                muym = max(0.0, muy - Cg * Sg / Fz)
                F_eta = Ca * Sa * ln ** 2 + muym * Fz * P + Cg * Sg
            elif case == 2:
                muym = muy + Cg * Sg / Fz
                F_eta = Ca * Sa * ln ** 2 + muym * Fz * P - Cg * Sg
            else:
                muym = max(0.0, muy - Cg * Sg / Fz)
                F_eta = -Ca * Sa * ln ** 2 + muym * Fz * P + Cg * Sg
            Sn_c = 1.0 - ln
            Mz_a = (Ca * Sa * (-0.5 + 2.0 / 3.0 * ln) + 1.5 * muym * Fz * Sn_c ** 2) * l * ln ** 2
            Mzs_a = (2.0 / 3.0) * Cs * Ss * Sa * l * ln ** 3 + \
                3 * mux * muy * Fz ** 2 * l / (5 * Ca) * (1 - 10 * ln ** 3 + 15 * ln ** 4 - 6 * ln ** 5)
        else:
            F_xi, F_eta = mux * Fz, muy * Fz
            Mz_a = 0.0
            Mzs_a = 3 * mux * muy * Fz ** 2 * l / (5 * Ca)
        Mzs_g = eta * F_xi
        Fx = sign(kappa) * F_xi
        Fy = -sign(tan_a) * F_eta if case in (1, 2) else sign(gamma_sae) * F_eta
        Mz = sign(tan_a) * Mz_a - sign(kappa) * (-sign(tan_a) * Mzs_a + sign(gamma_sae) * Mzs_g)
        My = -self.cr * Fz if omega > 0 else (self.cr * Fz if omega < 0 else 0.0)
        return Fx, Fy, Mz, My


def main():
    tire = UATire(read_tir(sys.argv[1]))
    for line in sys.stdin:
        v = [float(x) for x in line.split()]
        if not v:
            continue
        fz, kappa, alpha, gamma, vx = v[:5]
        rho = v[5] if len(v) > 5 else fz / tire.kz
        vsx = -kappa * abs(vx)                 # the same in SAE and ISO
        vsy_iso = math.tan(alpha) * abs(vx)
        omega = (vx - vsx) / (tire.r1 - rho)
        fx, fy, mz, my = tire.sae_forces(fz, rho, vx, vsx, -vsy_iso, gamma, omega)
        # SAE -> ISO: y and z reversed (Fy, Mz change sign; My: the seed's "-Cr Fz forward" is
        # the resisting moment, which ISO W writes as My < 0 for forward rolling too)
        print('%.17g %.17g %.17g %.17g' % (fx, -fy, -mz, my))


if __name__ == '__main__':
    main()
