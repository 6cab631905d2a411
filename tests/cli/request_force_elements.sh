#!/usr/bin/env bash
# The FORCE request sums every element acting between its markers (solver/request_eval.c):
# constraints AND applied forces, as Adams' "action-reaction forces between I and J" and as
# FX…TZ(I, J).  It used to sum only joints, JPRIMs and MOTIONs, so a spring's request was 0.
# A 2 kg slider on a translational joint along z (ground marker 11, slider marker 21 at the
# same point), gravity (-3, 0, -9.81), a spring-damper between the same markers
# (K = 1000, C = 5, LENGTH = 0.5, starting stretched at 0.6): the joint holds x (reaction
# +6 N on the slider), the spring acts along z.  Closed form of the request at every output:
#   FX = -m gx = 6,  FY = 0,  FZ = -K (z - 0.5) - C vz   with z, vz from the DISPLACEMENT
# and VELOCITY requests of the same markers, torques 0 (both act through 21's origin).
# REQUEST/4 is the same through FX/FZ function expressions (the second route to the sum).
#
# usage: bash tests/cli/request_force_elements.sh PATH/TO/admrun SOURCE_DIR
set -u
source "$(dirname "$0")/../lib/cli_test_setup.sh" request_force_elements "$@"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/slider.adm" <<'ADM'
slider on a spring: the FORCE request of a joint and a spring between the same markers
UNITS/FORCE=NEWTON, MASS=KILOGRAM, LENGTH=METER, TIME=SECOND
PART/1, GROUND
MARKER/11, PART=1, QP=0,0,0
PART/2, MASS=2, CM=20, IP=0.1,0.1,0.1
MARKER/20, PART=2, QP=0,0,0.6
MARKER/21, PART=2, QP=0,0,0.6
JOINT/1, TRANSLATIONAL, I=21, J=11
SPRINGDAMPER/1, TRANSLATION, I=21, J=11, K=1000, C=5, LENGTH=0.5
ACCGRAV/IGRAV=-3, JGRAV=0, KGRAV=-9.81
REQUEST/1, FORCE, I=21, J=11
REQUEST/2, DISPLACEMENT, I=21, J=11
REQUEST/3, VELOCITY, I=21, J=11
REQUEST/4, F2=FX(21,11)\F3=FY(21,11)\F4=FZ(21,11)
END
ADM
if ! "$admrun" "$work/slider.adm" --end 0.5 --steps 25 -o "$work/out" >/dev/null 2>"$work/err"; then
  echo "FAIL run"; sed 's/^/  | /' "$work/err" | head; exit 1
fi
python3 - "$work/out/slider.csv" <<'PY'
import csv, sys
r = list(csv.reader(open(sys.argv[1])))
h = r[0]
rows = [[float(v) for v in x] for x in r[1:]]
col = lambda name: h.index(name)
worst, worst_fn, swing = 0.0, 0.0, 0.0
for x in rows:
    z, vz = x[col("2.z")], x[col("3.z")]
    want = {"x": 6.0, "y": 0.0, "z": -1000 * (z - 0.5) - 5 * vz, "r1": 0.0, "r2": 0.0, "r3": 0.0}
    for c, v in want.items():
        worst = max(worst, abs(x[col("1." + c)] - v))
    worst_fn = max(worst_fn, abs(x[col("4.x")] - want["x"]), abs(x[col("4.z")] - want["z"]))
    swing = max(swing, abs(want["z"]))
print("     %d rows: FORCE request vs closed form %.2g N, FX/FZ() %.2g N; spring force up to %.1f N"
      % (len(rows), worst, worst_fn, swing))
ok = worst < 1e-6 and worst_fn < 1e-6 and swing > 50
print(("ok   " if ok else "FAIL ") + "REQUEST FORCE = joint reaction + spring force between the markers")
sys.exit(0 if ok else 1)
PY
