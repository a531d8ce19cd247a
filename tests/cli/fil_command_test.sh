#!/bin/sh
# hribench fil on good and bad input.
# usage: fil_command_test.sh HRIBENCH FIRMWARE_ELF SCENARIO_DIR CHECK_OUTPUTS WORK_DIR
# A good run writes trace.csv, summary.json and events.csv that keep the output contract
# (checked with check-outputs when it is there); a missing or invalid ELF and a bad scenario
# exit with status 2 and leave no output directory.
set -u
hribench=$1 elf=$2 scenarios=$3 checker=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }

"$hribench" fil "$elf" "$scenarios/paper-s1.yaml" --algorithm base-first --out "$work/good" \
  >"$work/good.log" 2>&1 || fail "good run exited $?: $(cat "$work/good.log")"
for f in trace.csv summary.json events.csv; do
  [ -s "$work/good/$f" ] || fail "good run: no $f"
done
grep -q '"algorithm": "base-first"' "$work/good/summary.json" || fail "--algorithm not honoured"
grep -q '"runner": "fil"' "$work/good/summary.json" || fail "summary.json does not say the firmware ran"
if [ -x "$checker" ]; then
  out=$("$checker" "$work/good" "$scenarios/paper-s1.yaml") || fail "contract: $out"
fi

expect_bad() {  # name, then the arguments after "fil"
  name=$1
  shift
  "$hribench" fil "$@" --out "$work/$name" >"$work/$name.log" 2>&1
  rc=$?
  [ $rc -eq 2 ] || fail "$name: exit status $rc, want 2"
  [ ! -e "$work/$name" ] || fail "$name: wrote $work/$name"
  grep -q "hribench:" "$work/$name.log" || fail "$name: no error message"
}
expect_bad missing-elf "$work/no-such.elf" "$scenarios/paper-s1.yaml"
printf 'not an ELF\n' >"$work/text.elf"
expect_bad text-elf "$work/text.elf" "$scenarios/paper-s1.yaml"
printf 'name: broken\nduration_s: -1\n' >"$work/broken.yaml"
expect_bad bad-scenario "$elf" "$work/broken.yaml"
expect_bad bad-algorithm "$elf" "$scenarios/paper-s1.yaml" --algorithm no-such

[ $status -eq 0 ] && echo "hribench fil: good and bad input handled"
exit $status
