#!/usr/bin/env bash
# Re-assembly between two SIMULATEs far from the origin (solver/ic.c position_analysis).
# The vehicle deck is in millimetres; 0.3 s after the start at 100 km/h the car is 8 m (8000 mm)
# down the road, where the joints' position residuals cannot get below a few ulp of 8000 mm
# (~1e-12 mm): the old absolute tolerance of 1e-12 refused to assemble the model there
# ("JOINT/103 is violated by 3.64e-12 after 60 iterations").  The tolerance now scales with the
# largest coordinate.
# Check: DEACTIVATE of the two front brake torques (their FUNCTION is 0, so nothing physical
# changes) between two SIMULATEs must (1) assemble without moving anything (no "re-assembled"
# line in the log) and (2) give the trajectory of the same 0.6 s run done in one SIMULATE, up to
# the integration error (ERROR = 1e-3 mm; the restart at order 1 differs from the uninterrupted
# steps, so the bound is 1e-2 mm on the chassis position and 1e-2 deg on its angles).
#
# usage: bash tests/cli/vehicle_reassembly_long.sh PATH/TO/admrun SOURCE_DIR
set -u
source "$(dirname "$0")/../lib/cli_test_setup.sh" vehicle_reassembly_long "$@"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp datasets/vehicle/vehicle_100.adm datasets/vehicle/*.tir datasets/vehicle/*.rdf "$work/"
common='DEACTIVATE/SFORCE, ID = 101, 201
SIMULATE/STATIC
DEACTIVATE/JPRIM, ID = 1, 2
DEACTIVATE/SPRINGDAMPER, ID = 911, 921, 931, 941'
printf 'vehicle_100\nsplit\n%s\nSIMULATE/DYNAMIC, END = 0.3, DTOUT = 0.01\nDEACTIVATE/SFORCE, ID = 102, 202\nSIMULATE/DYNAMIC, END = 0.6, DTOUT = 0.01\nSTOP\n' \
  "$common" >"$work/split.acf"
printf 'vehicle_100\nwhole\n%s\nSIMULATE/DYNAMIC, END = 0.6, DTOUT = 0.01\nSTOP\n' "$common" >"$work/whole.acf"
for run in split whole; do
  if ! (cd "$work" && "$admrun" $run.acf >$run.out 2>$run.err); then
    echo "FAIL the $run run"; sed 's/^/  | /' "$work/$run.err" | tail -n 5; exit 1
  fi
done
moved=$(grep -h "re-assembled" "$work/split.err" "$work/split.msg" | grep -v "at time 0:")
if [ -n "$moved" ]; then echo "FAIL the deactivation moved the model: $moved"; exit 1; fi
python3 - "$work/split.csv" "$work/whole.csv" <<'PY'
import csv, sys
def rows(path):
    r = list(csv.reader(open(path)))
    return r[0], {round(float(x[0]), 9): [float(v) for v in x[1:]] for x in r[1:]}
head, split = rows(sys.argv[1])
_, whole = rows(sys.argv[2])
cols = {c: head.index(c) - 1 for c in ("1.x", "1.y", "1.z", "1.r1", "1.r2", "1.r3")}
worst = {c: 0.0 for c in cols}
for t, v in split.items():
    for c, i in cols.items():
        worst[c] = max(worst[c], abs(v[i] - whole[t][i]))
print("     chassis (REQUEST/1) split vs whole run, largest differences over %d rows: %s"
      % (len(split), ", ".join("%s %.2g" % kv for kv in worst.items())))
far = split[0.6][cols["1.x"]]
print("     chassis x at 0.6 s: %.1f mm" % far)
ok = far > 8000 and all(worst[c] < 1e-2 for c in cols)
sys.exit(0 if ok else 1)
PY
rc=$?
[ $rc -eq 0 ] && echo "ok   re-assembly 8 m from the origin, trajectory as one SIMULATE" || echo "FAIL split run differs from the whole run"
exit $rc
