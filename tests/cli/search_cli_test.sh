#!/bin/sh
# hribench search end to end: a bad file exits 2 at its line and column and writes nothing;
# a search leaves worst.yaml (runnable as is: `hribench run` of it gives the worst run's
# summary.json byte for byte), its run directory (checked by the output checker) with
# figures, progress.csv and its figure, report.md; a search killed by SIGKILL and run again
# leaves the same files as one run through.
# usage: search_cli_test.sh HRIBENCH SOURCE_DIR CHECK_OUTPUTS WORK_DIR
set -eu
hribench=$1 src=$2 checker=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
tiny=$src/tests/search/data/tiny.yaml
fail() { echo "FAIL: $*"; exit 1; }

# bad input: exit 2, FILE:LINE:COL, nothing written
sed 's/budget: 24/budget: -3/' "$tiny" >"$work/bad.yaml"
status=0
"$hribench" search "$work/bad.yaml" --out "$work/never" 2>"$work/bad.txt" || status=$?
[ $status -eq 2 ] || fail "bad file: exit $status"
grep -q "bad.yaml:16:9: " "$work/bad.txt" || fail "bad file: $(cat "$work/bad.txt")"
[ ! -e "$work/never" ] || fail "bad file: wrote $work/never"

# a whole search
"$hribench" search "$tiny" --out "$work/whole" --jobs 2 >"$work/whole.txt"
for f in worst.yaml worst-arm-first.yaml worst/summary.json worst/trace.csv progress.csv \
         report.md runs.csv search.expanded.yaml; do
  [ -s "$work/whole/$f" ] || fail "no $f"
done
"$hribench" run "$work/whole/worst.yaml" --out "$work/again" >/dev/null
cmp "$work/again/summary.json" "$work/whole/worst/summary.json" ||
  fail "worst.yaml does not run to the worst run"
[ "$(wc -l <"$work/whole/progress.csv")" -eq 4 ] || fail "progress.csv: not 3 iterations"

# killed part way (SIGKILL), then run again: the same files
"$hribench" search "$tiny" --out "$work/long-whole" --budget 120 --jobs 2 >/dev/null
"$hribench" search "$tiny" --out "$work/killed" --budget 120 --jobs 2 >/dev/null 2>&1 &
pid=$!
sleep 0.4
kill -KILL $pid 2>/dev/null || true
wait $pid 2>/dev/null || true
rows=$(($(wc -l <"$work/killed/runs.csv") - 1))
"$hribench" search "$tiny" --out "$work/killed" --budget 120 --jobs 2 >"$work/resumed.txt"
for f in runs.csv progress.csv report.md worst.yaml worst/summary.json; do
  cmp "$work/killed/$f" "$work/long-whole/$f" || fail "resumed $f differs"
done
echo "killed after $rows of 240 runs; resumed: $(head -1 "$work/resumed.txt")"

if [ ! -x "$checker" ]; then
  echo "check-outputs not found at $checker: contract not checked"
  exit 77
fi
for d in worst worst-arm-first; do
  out=$("$checker" "$work/whole/$d" "$work/whole/worst.yaml") || fail "$d: $out"
done
[ -s "$work/whole/progress.png" ] || echo "note: no progress.png (gnuplot missing?)"
echo "search end to end: ok"
