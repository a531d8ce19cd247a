#!/bin/sh
# Runs every shipped scenario under every algorithm and checks each run directory with
# the project's output-contract checker (check-outputs), scenario included.
# usage: check_scenarios.sh HRIBENCH SCENARIO_DIR CHECK_OUTPUTS WORK_DIR
# Exits 77 (ctest: skipped) when the checker is not there, after still running everything.
set -eu
hribench=$1 scenarios=$2 checker=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
status=0
for scenario in "$scenarios"/*.yaml "$scenarios"/*/*.yaml; do
  [ -f "$scenario" ] || continue
  name=$(echo "${scenario#"$scenarios"/}" | sed 's/\.yaml$//; s|/|-|g')
  for algorithm in arm-first base-first; do
    dir="$work/$name-$algorithm"
    "$hribench" run "$scenario" --algorithm "$algorithm" --out "$dir" >/dev/null
    for f in trace.csv summary.json events.csv; do
      [ -s "$dir/$f" ] || { echo "$dir: no $f"; status=1; }
    done
    if [ -x "$checker" ]; then
      if ! out=$("$checker" "$dir" "$scenario"); then
        echo "$name $algorithm: $out"
        status=1
      fi
    fi
  done
done
if [ ! -x "$checker" ]; then
  echo "check-outputs not found at $checker: ran every scenario, contract not checked"
  exit 77
fi
[ $status -eq 0 ] && echo "all scenarios keep the output contract"
exit $status
