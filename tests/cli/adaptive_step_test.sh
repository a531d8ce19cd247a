#!/bin/sh
# `hribench run --adaptive-step` as a user runs it: on two shipped scenarios the run
# directory keeps the output contract, its events.csv and trace.csv are byte for byte
# the reference's (--reference-step), and a run without either flag is the adaptive one
# (the default); both flags at once are refused with exit status 2.
# usage: adaptive_step_test.sh HRIBENCH SCENARIO_DIR CHECK_OUTPUTS WORK_DIR
set -eu
hribench=$1 scenarios=$2 checker=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
status=0
for name in paper-s1 two-people; do
  "$hribench" run "$scenarios/$name.yaml" --reference-step --out "$work/$name-ref" >/dev/null
  "$hribench" run "$scenarios/$name.yaml" --adaptive-step --out "$work/$name-fast" >/dev/null
  "$hribench" run "$scenarios/$name.yaml" --out "$work/$name-default" >/dev/null
  cmp -s "$work/$name-fast/summary.json" "$work/$name-default/summary.json" ||
    { echo "$name: the default is not the adaptive step"; status=1; }
  for f in events.csv trace.csv missed_pings.csv; do
    cmp -s "$work/$name-ref/$f" "$work/$name-fast/$f" || { echo "$name: $f differs"; status=1; }
  done
  if [ -x "$checker" ] && ! out=$("$checker" "$work/$name-fast" "$scenarios/$name.yaml"); then
    echo "$name --adaptive-step: $out"
    status=1
  fi
done
if "$hribench" run "$scenarios/paper-s1.yaml" --adaptive-step --reference-step \
  --out "$work/both" >/dev/null 2>"$work/both.err"; then
  echo "both flags were accepted"
  status=1
else
  code=$?
  [ $code -eq 2 ] || { echo "both flags: exit $code, not 2"; status=1; }
  grep -q "excludes" "$work/both.err" || { echo "both flags: no message"; status=1; }
  [ ! -e "$work/both" ] || { echo "both flags: wrote $work/both"; status=1; }
fi
[ $status -eq 0 ] && echo "--adaptive-step keeps the events and the trace"
exit $status
