#!/bin/sh
# scripts/league end to end on a tiny variant of sweeps/league.yaml (two bearings, one
# speed, one repetition; one shipped scenario): the page it writes has a ranked row and a
# paired-difference row for every algorithm of the sweep, the baseline's Δ is "–", and the
# per-scenario table has a column for each; a bad sweep file exits non-zero and writes no page.
# usage: league_test.sh HRIBENCH SOURCE_DIR CHECK_OUTPUTS WORK_DIR
set -eu
hribench=$1 src=$2 work=$4  # $3, the output checker: a sweep writes no run directory
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

# the league's sweep with a tiny grid: same algorithms and baseline
sed -e 's/^runs_per_point: .*/runs_per_point: 1/' \
    -e 's/^  duration_s: .*/  duration_s: 3/' \
    -e 's/{grid: \[0.1, 0.2, 0.4, 0.8, 1.2, 1.6\]}/{grid: [1.2]}/' \
    "$src/sweeps/league.yaml" | awk '
  /^    grid: \[$/ { print "    grid: [[1.5, 0.0], [0.0, 1.5]]"; skip = 1; next }
  skip && /^    \]$/ { skip = 0; next }
  !skip' > "$work/tiny.yaml"
grep -q 'grid: \[\[1.5, 0.0\], \[0.0, 1.5\]\]' "$work/tiny.yaml" || fail "tiny variant: $(cat "$work/tiny.yaml")"

"$src/scripts/league" "$hribench" --sweep "$work/tiny.yaml" \
  --scenarios "$src/scenarios/standing-person.yaml" --runs 2 \
  --out "$work/out" --doc "$work/league.md" > "$work/stdout.txt"
[ -s "$work/league.md" ] || fail "no page"

algorithms=$(sed -n 's/^algorithms: *\[\(.*\)\].*/\1/p' "$work/tiny.yaml" | tr ',' ' ')
count=0
for a in $algorithms; do
  count=$((count + 1))
  grep -Eq "^\| [0-9]+ \| $a \| " "$work/league.md" || fail "no ranked row for $a"
  grep -Eq "^\| $a \| " "$work/league.md" || fail "no paired row for $a"
done
[ "$count" -ge 4 ] || fail "only $count algorithms in the sweep"
ranked=$(grep -Ec '^\| [0-9]+ \| ' "$work/league.md")
[ "$ranked" -eq "$count" ] || fail "$ranked ranked rows for $count algorithms"
grep -Eq '^\| arm-first \| – \|' "$work/league.md" || fail "baseline row"
header=$(grep '^| scenario |' "$work/league.md")
for a in $algorithms; do
  echo "$header" | grep -q " $a |" || fail "no scenario column for $a"
done
grep -q '^| standing-person |' "$work/league.md" || fail "no standing-person row"

# a bad sweep: exit 2 and no page
sed 's/^baseline: .*/baseline: arm-frist/' "$work/tiny.yaml" > "$work/bad.yaml"
status=0
"$src/scripts/league" "$hribench" --sweep "$work/bad.yaml" --scenarios "" \
  --out "$work/bad-out" --doc "$work/bad.md" 2> "$work/bad.txt" || status=$?
[ $status -ne 0 ] || fail "bad sweep: exit 0"
[ ! -e "$work/bad.md" ] || fail "bad sweep: wrote a page"
echo "league: $count algorithms listed"
