#!/bin/bash
# Property-file lookup (tire/file_lookup.c, docs/file-lookup.md): the rig deck
# (datasets/tire_rig/tire_rig.adm) with its .tir and .rdf put where users' decks find them:
#   the deck's folder (reference), the command file's folder, the current directory, --path DIR
#   (dataset and command-file runs), $ADMRUN_PATH, mdids://DB/TABLE.tbl/FILE with --database,
#   with admrun.cfg next to the deck and with $HOME/.admrun.cfg.
# Each run must give the same request table, byte for byte, as the reference run with the files
# next to the deck (the same files were found).  Then the failures: a missing file names the
# STRING and every path tried (in search order), an unmapped database names the ways to map it,
# a malformed admrun.cfg line names file:line, an unreadable file says so.
# usage: bash tests/cli/tire_file_lookup.sh PATH/TO/admrun SOURCE_DIR
source "$(dirname "$0")/../lib/cli_test_setup.sh" tire_file_lookup "$@"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); echo "ok   $1"; }
bad() { failed=$((failed + 1)); echo "FAIL $1"; sed 's/^/       stderr| /' "$work/err" 2>/dev/null | head -n 8; }
rig=$PWD/datasets/tire_rig
unset ADMRUN_PATH
export HOME=$work/home
mkdir -p "$HOME"

# deck DIR TIRE ROAD: the rig deck in DIR naming TIRE and ROAD in its STRINGs 100 and 102
deck() {
  mkdir -p "$1"
  sed -e "s|^, STRING = rig_fiala.tir$|, STRING = $2|" -e "s|^, STRING = rig_flat.rdf$|, STRING = $3|" \
    "$rig/tire_rig.adm" >"$1/rig.adm"
}
# acf DIR DECKPATH: a command file in DIR running DECKPATH (relative to DIR) for 0.1 s
acf() {
  mkdir -p "$1"
  printf '%s\nrig\nSIMULATE/DYNAMIC, END = 0.1, STEPS = 2\nSTOP\n' "$2" >"$1/run.acf"
}
run_adm() { # OUTDIR DECK [options...]: exit status of a 0.1 s dynamic run
  local out=$1 d=$2
  shift 2
  timeout -k 2 60 "$admrun" "$d" --end 0.1 --steps 2 -o "$out" "$@" >"$work/out.txt" 2>"$work/err" </dev/null
}
run_acf() { # OUTDIR ACF [options...]
  local out=$1 a=$2
  shift 2
  timeout -k 2 60 "$admrun" -o "$out" "$@" "$a" >"$work/out.txt" 2>"$work/err" </dev/null
}
same() { # NAME CSV REFERENCE_CSV
  if [ -s "$2" ] && cmp -s "$2" "$3"; then ok "$1: the request table equals the reference run's"
  else bad "$1: request table differs from the reference (or missing)"; fi
}

# reference: the files next to the deck
deck "$work/ref" rig_fiala.tir rig_flat.rdf
cp "$rig/rig_fiala.tir" "$rig/rig_flat.rdf" "$work/ref/"
run_adm "$work/ref/out" "$work/ref/rig.adm" || bad "reference run"
acf "$work/ref" rig
run_acf "$work/ref/acfout" "$work/ref/run.acf" || bad "reference command-file run"
ref=$work/ref/out/rig.csv
refacf=$work/ref/acfout/rig.csv
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "3.z") c = i } END { exit !($c > 3000) }' "$ref" \
  && ok "reference run: REQTYP 3 Fz > 3000 N (the tire is loaded)" || bad "reference Fz"

# the command file's folder: deck in decks/, files and command file in cmd/
deck "$work/c/decks" rig_fiala.tir rig_flat.rdf
mkdir -p "$work/c/cmd"
cp "$rig/rig_fiala.tir" "$rig/rig_flat.rdf" "$work/c/cmd/"
acf "$work/c/cmd" ../decks/rig
run_acf "$work/c/out" "$work/c/cmd/run.acf" && same "command file's folder" "$work/c/out/rig.csv" "$refacf" \
  || bad "command file's folder: exit status"

# the current directory
deck "$work/w/decks" rig_fiala.tir rig_flat.rdf
mkdir -p "$work/w/cwd"
cp "$rig/rig_fiala.tir" "$rig/rig_flat.rdf" "$work/w/cwd/"
(cd "$work/w/cwd" && run_adm "$work/w/out" "$work/w/decks/rig.adm") && same "current directory" "$work/w/out/rig.csv" "$ref" \
  || bad "current directory: exit status"

# --path DIR (a dataset run and a command-file run; the second --path is the one that has them)
deck "$work/p/decks" rig_fiala.tir rig_flat.rdf
mkdir -p "$work/p/lib" "$work/p/empty"
cp "$rig/rig_fiala.tir" "$rig/rig_flat.rdf" "$work/p/lib/"
run_adm "$work/p/out" "$work/p/decks/rig.adm" --path "$work/p/empty" --path "$work/p/lib" \
  && same "--path DIR (dataset run)" "$work/p/out/rig.csv" "$ref" || bad "--path: exit status"
acf "$work/p/decks" rig
run_acf "$work/p/acfout" "$work/p/decks/run.acf" --path "$work/p/lib" \
  && same "--path DIR (command-file run)" "$work/p/acfout/rig.csv" "$refacf" || bad "--path (acf): exit status"

# $ADMRUN_PATH (':'-separated, the second folder has them)
mkdir -p "$work/e"
ADMRUN_PATH="$work/p/empty:$work/p/lib" run_adm "$work/e/out" "$work/p/decks/rig.adm" \
  && same "\$ADMRUN_PATH" "$work/e/out/rig.csv" "$ref" || bad "ADMRUN_PATH: exit status"

# mdids://DB/TABLE.tbl/FILE
mkdir -p "$work/db/mydb/tires.tbl" "$work/db/mydb/roads.tbl"
cp "$rig/rig_fiala.tir" "$work/db/mydb/tires.tbl/"
cp "$rig/rig_flat.rdf" "$work/db/mydb/roads.tbl/"
deck "$work/m/decks" mdids://mydb/tires.tbl/rig_fiala.tir mdids://MyDB/roads.tbl/rig_flat.rdf
run_adm "$work/m/out" "$work/m/decks/rig.adm" --database "mydb=$work/db/mydb" \
  && same "mdids:// with --database NAME=DIR" "$work/m/out/rig.csv" "$ref" || bad "--database: exit status"
printf '# admrun databases\ndatabase mydb ../../db/mydb\n' >"$work/m/decks/admrun.cfg"
run_adm "$work/m/out2" "$work/m/decks/rig.adm" \
  && same "mdids:// with admrun.cfg next to the deck (relative folder)" "$work/m/out2/rig.csv" "$ref" \
  || bad "admrun.cfg: exit status"
rm "$work/m/decks/admrun.cfg"
printf 'database mydb %s\n' "$work/db/mydb" >"$HOME/.admrun.cfg"
run_adm "$work/m/out3" "$work/m/decks/rig.adm" \
  && same "mdids:// with \$HOME/.admrun.cfg" "$work/m/out3/rig.csv" "$ref" || bad "HOME cfg: exit status"
rm "$HOME/.admrun.cfg"

# failures
fails() { # NAME PATTERN... (after a run that was just made)
  local name=$1 rc=$2
  shift 2
  if grep -qE 'Sanitizer|runtime error:|Segmentation fault' "$work/err"; then bad "$name: crash output"; return; fi
  if [ "$rc" -eq 0 ]; then bad "$name: exit status 0"; return; fi
  for p in "$@"; do
    if ! grep -qF -- "$p" "$work/err"; then bad "$name: message lacks '$p'"; return; fi
  done
  ok "$name (exit $rc): $(grep -m1 -F -- "$1" "$work/err" || head -c 300 "$work/err")"
}
deck "$work/f/decks" missing.tir rig_flat.rdf
cp "$rig/rig_flat.rdf" "$work/f/decks/"
acf "$work/f/cmd" ../decks/rig
mkdir -p "$work/f/cwd"
(cd "$work/f/cwd" && ADMRUN_PATH="$work/f/env" run_acf "$work/f/out" "$work/f/cmd/run.acf" --path "$work/f/lib")
fails "STRING/100" $? "STRING/100 (tire property file of GFORCE/1)" "cannot open 'missing.tir'" \
  "'$work/f/cmd/../decks/missing.tir' (deck folder), '$work/f/cmd/missing.tir' (command file folder), 'missing.tir' (current directory), '$work/f/lib/missing.tir' (--path), '$work/f/env/missing.tir' (\$ADMRUN_PATH)"
deck "$work/f2/decks" mdids://nodb/tires.tbl/rig_fiala.tir rig_flat.rdf
cp "$rig/rig_flat.rdf" "$work/f2/decks/"
run_adm "$work/f2/out" "$work/f2/decks/rig.adm"
fails "STRING/100" $? "STRING/100" "the Adams database 'nodb'" "--database nodb=DIR" "$work/f2/decks/admrun.cfg" \
  "$HOME/.admrun.cfg"
mkdir -p "$work/db/other"
run_adm "$work/f2/out" "$work/f2/decks/rig.adm" --database "nodb=$work/db/other"
fails "STRING/100" $? "STRING/100" "cannot open 'mdids://nodb/tires.tbl/rig_fiala.tir'" "$work/db/other/tires.tbl/rig_fiala.tir"
printf 'database nodb\n' >"$work/f2/decks/admrun.cfg"
run_adm "$work/f2/out" "$work/f2/decks/rig.adm"
fails "STRING/100" $? "STRING/100" "$work/f2/decks/admrun.cfg:1: expected 'database NAME DIR'"
rm "$work/f2/decks/admrun.cfg"
timeout 10 "$admrun" "$work/f2/decks/rig.adm" --end 0.1 --steps 2 --database nodb >"$work/out.txt" 2>"$work/err"
fails "--database" $? "--database needs NAME=DIR"
if [ "$(id -u)" -ne 0 ]; then
  deck "$work/u/decks" rig_fiala.tir rig_flat.rdf
  cp "$rig/rig_fiala.tir" "$rig/rig_flat.rdf" "$work/u/decks/"
  chmod 000 "$work/u/decks/rig_fiala.tir"
  run_adm "$work/u/out" "$work/u/decks/rig.adm"
  fails "STRING/100" $? "STRING/100" "exists but cannot be read"
  chmod 644 "$work/u/decks/rig_fiala.tir"
else
  echo "skip unreadable file by permissions (running as root: every file is readable)"
fi
deck "$work/u2/decks" rig_fiala.tir rig_flat.rdf
mkdir -p "$work/u2/decks/rig_fiala.tir"
cp "$rig/rig_flat.rdf" "$work/u2/decks/"
run_adm "$work/u2/out" "$work/u2/decks/rig.adm"
fails "STRING/100" $? "STRING/100" "'$work/u2/decks/rig_fiala.tir' exists but cannot be read: it is a folder"

# `admrun tire eval` finds its FILE.tir and --road FILE.rdf the way a deck's STRING does: a bare
# name through --path gives the same numbers as the full path, a name found nowhere the reader's
# own "cannot open" error and exit 1.
mkdir -p "$work/te"
(cd "$work/te" && "$admrun" tire eval "$rig/rig_fiala.tir" --road "$rig/rig_flat.rdf" \
   --fz 3000,5000 --alpha 0.05 >direct.csv 2>err1) \
  && (cd "$work/te" && "$admrun" --path "$rig" tire eval rig_fiala.tir --road rig_flat.rdf \
        --fz 3000,5000 --alpha 0.05 >found.csv 2>err2) \
  && cmp -s "$work/te/direct.csv" "$work/te/found.csv" && [ "$(wc -l <"$work/te/found.csv")" -eq 3 ] \
  && { passed=$((passed + 1)); echo "ok   tire eval: --path finds the .tir and the .rdf (same rows as the full paths)"; } \
  || { failed=$((failed + 1)); echo "FAIL tire eval through --path"; cat "$work/te/err1" "$work/te/err2" 2>/dev/null | head -4; }
(cd "$work/te" && "$admrun" tire eval nowhere.tir --fz 3000 >/dev/null 2>err3)
rc=$?
[ $rc -eq 1 ] && grep -q "nowhere.tir: error: cannot open" "$work/te/err3" \
  && { passed=$((passed + 1)); echo "ok   tire eval: a file found nowhere is named, exit 1"; } \
  || { failed=$((failed + 1)); echo "FAIL tire eval of a missing file (exit $rc)"; head -3 "$work/te/err3"; }

echo "tire_file_lookup: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
