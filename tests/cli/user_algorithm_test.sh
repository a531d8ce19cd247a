#!/bin/sh
# An algorithm from outside the tree (examples/my-algorithm, `back-off`). The suite builds a
# hribench and a firmware with it (tests/cli/CMakeLists.txt: the same registry a
# -DHRIBENCH_USER_ALGORITHMS build uses). It must be listed by `hribench algorithms` with its
# parameters, run natively (with --param), run in firmware-in-the-loop on that firmware's
# ELF (when the build has one), and run in a small sweep; every run directory keeps the
# output contract (check-outputs). First, a tree configured the way a user configures it
# (-DHRIBENCH_USER_ALGORITHMS, configure only) must list back-off in its generated list.
# usage: user_algorithm_test.sh SOURCE_DIR CHECK_OUTPUTS WORK_DIR HRIBENCH [FIRMWARE_ELF]
set -u
src=$1 checker=$2 work=$3 hribench=$4 elf=${5:-}
mkdir -p "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }
scenario=$src/scenarios/paper-s1.yaml

user_tree=$work/user-tree
rm -rf "$user_tree"
cmake -S "$src" -B "$user_tree" -DHRIBENCH_USER_ALGORITHMS=examples/my-algorithm \
  -DHRIBENCH_BUILD_TESTS=OFF -DHRIBENCH_BUILD_BENCHMARKS=OFF >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; exit 1; }
list=$user_tree/controller/generated/include/hribench/controller/algorithm_list.h
grep -q 'X(5, my_algorithm::BackOff, "back-off"' "$list" ||
  fail "a -DHRIBENCH_USER_ALGORITHMS tree does not list back-off as id 5: $(cat "$list")"
rm -rf "$user_tree"

"$hribench" algorithms >"$work/algorithms.txt" 2>&1 || fail "hribench algorithms failed"
for word in back-off stop_distance_mm hold_ms arm-first; do
  grep -q "$word" "$work/algorithms.txt" || fail "hribench algorithms does not list $word"
done

check() {  # run directory
  [ -x "$checker" ] || return 0
  out=$("$checker" "$1" "$scenario") || fail "contract of $1: $out"
}

rm -rf "$work/native"
"$hribench" run --param stop_distance_mm=900 "$scenario" --algorithm back-off \
  --out "$work/native" >"$work/native.log" 2>&1 || fail "native run: $(cat "$work/native.log")"
grep -q '"algorithm": "back-off"' "$work/native/summary.json" || fail "native: not back-off"
check "$work/native"

if [ -n "$elf" ]; then
  rm -rf "$work/fil"
  "$hribench" fil "$elf" "$scenario" --algorithm back-off --out "$work/fil" \
    >"$work/fil.log" 2>&1 || fail "fil run: $(cat "$work/fil.log")"
  grep -q '"runner": "fil"' "$work/fil/summary.json" || fail "fil: the firmware did not run"
  check "$work/fil"
else
  echo "no firmware in this build (no avr-gcc): FIL part skipped"
fi

# a sweep's `vary: robot.params.NAME` is checked against its base scenario's algorithm, so
# the base names back-off (paper-s1 without the paper's safe_distance_m)
sed -e 's/algorithm: arm-first/algorithm: back-off/' -e '/safe_distance_m:/d' "$scenario" \
  >"$work/paper-s1-back-off.yaml"
cat >"$work/sweep.yaml" <<YAML
name: back-off-hold
base: $work/paper-s1-back-off.yaml
algorithms: [back-off]
runs_per_point: 2
seed: 1
vary:
  robot.params.hold_ms: {grid: [200, 600]}
YAML
rm -rf "$work/sweep"
"$hribench" sweep "$work/sweep.yaml" --replays --out "$work/sweep" >"$work/sweep.log" 2>&1 ||
  fail "sweep: $(cat "$work/sweep.log")"
rows=$(grep -c ',back-off,' "$work/sweep/results.csv")
[ "$rows" = 4 ] || fail "sweep: $rows back-off rows in results.csv, want 4"
for d in "$work"/sweep/worst/back-off-p*; do check "$d"; done

[ $status -eq 0 ] && echo "back-off from examples/my-algorithm: listed, native, fil, sweep"
exit $status
