#!/usr/bin/env bash
# PAC MC, the motorcycle Magic Formula (tire/pacmc.c), through `admrun tire eval`:
#  1. the seed's example (tests/data/tires/seed/pacmc_example.tir) evaluates; at 45 degrees of
#     lean and zero slip the camber thrust equals the seed's camber Magic Formula computed here
#     (awk, eq. 32-45 with the file's coefficients) to 1e-9, and the loaded radius is
#     R0 - Fz/Cz (no profile table: the seed's one-point contact);
#  2. an inclination beyond [INCLINATION_ANGLE_RANGE] is evaluated at CAMMAX (the 'clamped'
#     channel says so) instead of failing;
#  3. bad input: a missing required PAC MC key (PCY2), an inclination range beyond 90 degrees,
#     Cy + Cgamma >= 2, a USE_MODE PAC MC has not (15), a section profile that does not rise:
#     each a message naming file:line, exit status 1, no crash.
#
# usage: bash tests/cli/tire_pacmc.sh PATH/TO/admrun SOURCE_DIR
set -u
source "$(dirname "$0")/../lib/cli_test_setup.sh" tire_pacmc "$@"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); echo "ok   $1"; }
bad() { failed=$((failed + 1)); echo "FAIL $1"; sed 's/^/       stderr| /' "$work/err" | head -n 6; }

run() {
  local name=$1 want=$2
  shift 2
  timeout -k 2 60 "$admrun" "$@" >"$work/out" 2>"$work/err" </dev/null
  local rc=$?
  if grep -qE 'Sanitizer|runtime error:|Segmentation fault' "$work/err"; then bad "$name: crash output"; return 1; fi
  if [ "$rc" -ne "$want" ]; then bad "$name: exit status $rc, want $want"; return 1; fi
  return 0
}

# expect NAME TEXT FILE: tire eval of FILE fails (exit 1) with FILE:LINE: and TEXT in the message
expect() {
  local name=$1 text=$2 file=$3
  if run "$name" 1 tire eval "$file" --fz 1000; then
    if grep -qE -- "^$file:[0-9]+:[0-9]+: error: .*$text" "$work/err"; then ok "$name: exit 1, $file:line: '$text'"
    else bad "$name: no '$file:line: ... $text' in the message"; fi
  fi
}

seed=tests/data/tires/seed/pacmc_example.tir

# 1. the example, and the camber thrust by the seed's formula
if run example 0 tire eval "$seed" --fz 1475,2200 --alpha 0 --gamma 0,45d,70d,1.0996; then
  cp "$work/out" "$work/rows"
  # awk, not python: the check runs in milliseconds on a loaded machine
  if awk -F, '
    function atan(x) { return atan2(x, 1) }
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    {
      FZ0 = 1475; R0 = 0.322; CZ = 2e5
      fz = $col["fz"]; g = $col["gamma"]; dfz = (fz - FZ0) / FZ0
      if (g > 0.8) next  # the rows beyond 45 degrees: part 2
      Dy = 1.3898 * exp(-0.0044718 * dfz) * (1 - 0.21428 * g * g) * fz
      Kg = (-0.91343 + 0.2907 * dfz) * fz
      Bg = Kg / (0.66464 * Dy)
      fy = Dy * sin(0.66464 * atan(Bg * g - (-2.8159) * (Bg * g - atan(Bg * g))))
      got = $col["fy"]; d = got - fy; if (d < 0) d = -d
      if (d > 1e-9 * fz) { print "fy " got " want " fy; bad = 1 }
      d = $col["rl"] - (R0 - fz / CZ); if (d < 0) d = -d
      if (d > 1e-12) { print "rl " $col["rl"]; bad = 1 }
      if (g > 0 && -got < 0.6 * fz) { print "camber thrust " got " not > 0.6 Fz"; bad = 1 }
      rows++
    }
    END { exit bad || rows != 4 }' "$work/out" >"$work/err"
  then ok "example: camber thrust at 45 deg = the seed's camber Magic Formula, rl = R0 - Fz/Cz"
  else bad "example: forces differ from the seed's formula"; fi
fi

# 2. beyond CAMMAX (1.0996 rad): evaluated at CAMMAX, clamped bit 4 (the rows of part 1)
if [ -f "$work/rows" ] && awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    $col["gamma"] > 1.2 { c70[$col["fz"]] = $col["clamped"]; fy70[$col["fz"]] = $col["fy"]; mz70[$col["fz"]] = $col["mz"] }
    $col["gamma"] > 1.09 && $col["gamma"] < 1.1 { c[$col["fz"]] = $col["clamped"]; fy[$col["fz"]] = $col["fy"]; mz[$col["fz"]] = $col["mz"] }
    END { for (f in c) { n++; if (!(c70[f] == 4 && c[f] == 0 && fy70[f] == fy[f] && mz70[f] == mz[f])) bad = 1 }
          exit bad || n != 2 }' "$work/rows"
then ok "70 deg is evaluated at CAMMAX and flagged"; else bad "70 deg: not clamped to CAMMAX"; fi

# 3. bad input
sed '/^PCY2 /d' "$seed" >"$work/no_pcy2.tir"
expect missing-key "has no key PCY2 \(required by PAC MC\)" "$work/no_pcy2.tir"
sed 's/^CAMMAX = 1.0996/CAMMAX = 2.0/' "$seed" >"$work/cammax.tir"
expect camber-range "CAMMAX = 2 rad" "$work/cammax.tir"
sed 's/^PCY2 = 0.66464/PCY2 = 0.95/' "$seed" >"$work/cy_sum.tir"
expect shape-sum "Cy \+ Cgamma < 2" "$work/cy_sum.tir"
sed 's/^USE_MODE = 14/USE_MODE = 15/' "$seed" >"$work/mode15.tir"
expect use-mode "USE_MODE: 15 is not a PAC MC use mode" "$work/mode15.tir"
{ cat "$seed"; printf '[SECTION_PROFILE_TABLE]\n{x y}\n0 0\n0.03 0.009\n0.06 0.005\n0.09 0.08\n'; } >"$work/profile.tir"
expect profile "row 3: y = 0.005: the section height must increase" "$work/profile.tir"

echo "tire_pacmc: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
