#!/usr/bin/env bash
# DIFF states in a kinematic analysis (solver/kinematic_states.h): a zero-DOF crank turned by
# MOTION θ = 2t carries
#   DIFF/1  y1' = −y1 + DX(20, 1) = −y1 + 0.5 cos 2t      y1 = 0.1 cos 2t + 0.2 sin 2t − 0.1 e^−t
#   DIFF/2  IMPLICIT y2' + 2 y2 − t = 0                    y2 = t/2 − 1/4 + e^(−2t)/4
#   SFORCE/3 a torque 10·y1 on the crank, so the MOTION's torque (MOTION(1, 0, 8, 0), REQUEST/3)
#            is m g (L/2) cos θ − 10 y1 (θ̈ = 0), and the FORCE request between the revolute's
#            markers, which sums the motion and the SFORCE, is m g (L/2) cos θ
# `--kinematic` (and a command file's SIMULATE/KINEMATIC after a first one, continuing the
# states) must follow the closed forms at every output; the dynamics of the same deck too.
#
# usage: bash tests/cli/kinematic_states.sh PATH/TO/admrun SOURCE_DIR
set -u
source "$(dirname "$0")/../lib/cli_test_setup.sh" kinematic_states "$@"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); echo "ok   $1"; }
bad() { failed=$((failed + 1)); echo "FAIL $1"; sed 's/^/  | /' "$work/err" | head -n 6; }

# check CSV TOL ROWS
check() {
  python3 - "$1" "$2" "$3" <<'PY'
import math, sys
sys.path.insert(0, "tests/lib")
from adams_results import read_csv
hdr, rows = read_csv(sys.argv[1])
tol, nrows = float(sys.argv[2]), int(sys.argv[3])
c = lambda r, n: r[hdr.index(n)]
w1 = w2 = wt = 0.0
for r in rows:
    t = r[0]
    y1 = 0.1 * math.cos(2 * t) + 0.2 * math.sin(2 * t) - 0.1 * math.exp(-t)
    y2 = t / 2 - 0.25 + 0.25 * math.exp(-2 * t)
    w1 = max(w1, abs(c(r, "2.x") - y1), abs(c(r, "2.z") - (-y1 + 0.5 * math.cos(2 * t))))
    w2 = max(w2, abs(c(r, "2.y") - y2), abs(c(r, "2.r1") - (0.5 - 0.5 * math.exp(-2 * t))))
    wt = max(wt, abs(c(r, "3.r3") - (3 * 9.80665 * 0.5 * math.cos(2 * t) - 10 * y1)),
             abs(c(r, "1.r3") - 3 * 9.80665 * 0.5 * math.cos(2 * t)))
print("     %d rows to t = %g: |y1 - closed form| %.2g, |y2 - closed form| %.2g, |motion torque - closed form| %.2g N m"
      % (len(rows), rows[-1][0], w1, w2, wt))
sys.exit(0 if len(rows) == nrows and w1 < tol and w2 < tol and wt < 10 * tol else 1)
PY
}

d=tests/data/output/kinematic_diff.adm
if "$admrun" "$d" --kinematic --end 3 --steps 30 -o "$work/k" 2>"$work/err" && check "$work/k/kinematic_diff.csv" 1e-7 31; then
  ok "--kinematic: DIFF (explicit and IMPLICIT) states and the torque that reads one follow the closed forms"
else bad "--kinematic with DIFF states"; fi
if "$admrun" "$d" --end 3 --steps 30 --error 1e-6 -o "$work/dyn" 2>"$work/err" && check "$work/dyn/kinematic_diff.csv" 1e-4 31; then
  ok "dynamics of the same deck (ERROR 1e-6): the same closed forms to 1e-4"
else bad "dynamics with DIFF states"; fi
cp "$d" "$work/kd.adm"
printf 'kd\nkd\nSIMULATE/KINEMATIC, END=1, STEPS=10\nSIMULATE/KINEMATIC, END=3, STEPS=20\nSTOP\n' >"$work/kd.acf"
if (cd "$work" && "$admrun" kd.acf >out 2>err) && check "$work/kd.csv" 1e-7 31; then
  ok "command file: two SIMULATE/KINEMATIC (0-1 s, 1-3 s) continue the states"
else bad "command file SIMULATE/KINEMATIC twice"; fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
