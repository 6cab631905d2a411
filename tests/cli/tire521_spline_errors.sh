#!/usr/bin/env bash
# The 5.2.1 tire's dataset SPLINE vertical stiffness (tire/sti_user_array.c) with bad input: each
# an error naming the statement, exit status 1, no crash.  The deck is
# tests/data/tires/t521/rig521_spline.adm (user ARRAY/102 'wheel_user_array' = 5215, 10), edited
# in a scratch folder (its relative file names made absolute):
#  - the ARRAY's second value names no SPLINE (11), or is missing;
#  - SPLINE/10's X does not increase (the deck reader names its line and column);
#  - SPLINE/10's Y falls (a load that drops as the deflection grows);
#  - the tire is a Fiala tire (the option is the 5.2.1 tire's);
#  - two tires and a user array whose view-name prefix names neither.
# And one that is not an error: a user array whose first value is not 5215 leaves the property
# file's stiffness in use (the seed), so the run goes on.
# usage: bash tests/cli/tire521_spline_errors.sh PATH/TO/admrun SOURCE_DIR
set -u
source "$(dirname "$0")/../lib/cli_test_setup.sh" tire521_spline_errors "$@"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); echo "ok   $1"; }
bad() { failed=$((failed + 1)); echo "FAIL $1"; sed 's/^/       stderr| /' "$work/err" | head -n 6; }

# expect NAME TEXT DECK: admrun DECK exits 1 with a message containing TEXT
expect() {
  local name=$1 text=$2 deck=$3
  timeout -k 2 60 "$admrun" "$deck" --end 0.01 --steps 1 -o "$work/out_$name" >"$work/out" 2>"$work/err" </dev/null
  local rc=$?
  if grep -qE 'Sanitizer|runtime error:|Segmentation fault' "$work/err"; then bad "$name: crash output"; return; fi
  if [ "$rc" -ne 1 ]; then bad "$name: exit status $rc, want 1"; return; fi
  if grep -qF -- "$text" "$work/err"; then ok "$name: exit 1, '$text'"; else bad "$name: no '$text' in the message"; fi
}

data=$PWD/tests/data
base=tests/data/tires/t521/rig521_spline.adm
edit() { sed -e "s#STRING = ../seed/#STRING = $data/tires/seed/#" -e "s#STRING = ../../roads/#STRING = $data/roads/#" "$@" "$base"; }

edit -e 's/NUM = 5215, 10/NUM = 5215, 11/' >"$work/missing.adm"
expect missing_spline "ARRAY/102 ('wheel_user_array'): 5215 selects the dataset SPLINE vertical stiffness of tire GFORCE/1, but the second value, 11, is not the id of a SPLINE statement" "$work/missing.adm"

edit -e 's/NUM = 5215, 10/NUM = 5215/' >"$work/one_value.adm"
expect one_value "ARRAY/102 ('wheel_user_array'): 5215 selects the dataset SPLINE vertical stiffness of tire GFORCE/1; the second value must be the SPLINE id" "$work/one_value.adm"

edit -e 's/, X = -10, 0, 8, 16/, X = -10, 0, 8, 8/' >"$work/x_order.adm"
expect x_not_increasing "x_order.adm:181:18: error: SPLINE/10: X values must increase (8 after 8)" "$work/x_order.adm"

edit -e 's/4200, 6200/4200, 4100/' >"$work/y_falls.adm"
expect y_falls "SPLINE/10 (the vertical deflection-load curve of tire GFORCE/1, by ARRAY/102): Y (load) must not fall as the deflection grows: point 6 has Y = 4100 after 4200" "$work/y_falls.adm"

edit -e "s#STRING = $data/tires/seed/521_equation.tir#STRING = $PWD/datasets/tire_rig/rig_fiala.tir#" >"$work/fiala.adm"
expect fiala_tire "ARRAY/102 ('wheel_user_array'): 5215 selects the dataset SPLINE vertical stiffness, an option of the 5.2.1 tire only, but tire GFORCE/1" "$work/fiala.adm"

{ sed '/^END/d' datasets/tire_rig/axle_two_tires.adm
  printf "SPLINE/10\n, X = 0, 10, 20\n, Y = 0, 2000, 4000\n! adams_view_name='rear_wheel_user_array'\nARRAY/102\n, NUM = 5215, 10\nEND\n"; } >"$work/two.adm"
cp datasets/tire_rig/*.tir datasets/tire_rig/*.rdf "$work/" 2>/dev/null
expect two_tires "ARRAY/102 ('rear_wheel_user_array'): a tire's user array (5215: dataset SPLINE vertical stiffness), but no tire's GFORCE, ARRAY or DIFF has an adams_view_name beginning with 'rear_wheel'" "$work/two.adm"

# not 5215: the property file's stiffness, no error, no note
edit -e 's/NUM = 5215, 10/NUM = 1, 10/' >"$work/other.adm"
timeout -k 2 60 "$admrun" "$work/other.adm" --end 0.01 --steps 1 -o "$work/out_other" >"$work/out" 2>"$work/err" </dev/null
rc=$?
if [ "$rc" -eq 0 ] && ! grep -q "Using spline data" "$work/err"; then ok "first value 1: runs on the file's stiffness"
else bad "first value 1: exit $rc or the SPLINE was used"; fi

echo "tire521_spline_errors: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
