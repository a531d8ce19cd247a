#!/bin/sh
# Shows that the golden check can fail: one altered hash in the stored record, one changed
# byte in a run, a scenario without entries and an entry without a scenario each fail it,
# and a refresh prints what changed and makes it pass again. Runs golden.sh against a stand-in
# hribench (a shell function of the scenario's text) so it needs no build and takes no time.
#
# usage: golden_selftest.sh GOLDEN_SH SCENARIO_DIR GOLDEN WORK_DIR
set -u
golden_sh=$1 scenarios=$2 golden=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }

# expect_fail NAME PATTERN COMMAND...: the command must exit non-zero and print PATTERN
expect_fail() {
  name=$1 pattern=$2
  shift 2
  if out=$("$@" 2>&1); then
    fail "$name: passed, want a failure"
  elif ! echo "$out" | grep -q -- "$pattern"; then
    fail "$name: failed without saying '$pattern': $out"
  fi
}
expect_pass() {
  name=$1
  shift
  out=$("$@" 2>&1) || fail "$name: failed: $out"
}

# the stored record against itself passes; with one hash altered it fails on that file
expect_pass "stored record against itself" "$golden_sh" compare "$scenarios" \
  "$golden" "$golden"
row=$(sed -n 2p "$golden")
altered=$(echo "$row" | sed 's/.$/x/')
sed "2s/.*/$altered/" "$golden" > "$work/altered.csv"
what=$(echo "$row" | awk -F, '{ print $1 " under " $2 ": " $3 " changed" }')
expect_fail "one altered hash" "$what" "$golden_sh" compare "$scenarios" \
  "$golden" "$work/altered.csv"

# a stand-in hribench: its outputs are a function of the scenario's bytes and the algorithm
fake=$work/fake-hribench
cat > "$fake" <<'EOF'
#!/bin/sh
# fake-hribench run SCENARIO --algorithm A --out DIR ($2, $4, $6)
mkdir -p "$6"
{ cat "$2"; echo "$4"; } > "$6/trace.csv"
echo "{\"algorithm\": \"$4\"}" > "$6/summary.json"
echo "t_s,actuator,command" > "$6/events.csv"
echo "t_s,sensor,person_m,reported_m" > "$6/missed_pings.csv"
EOF
chmod +x "$fake"
mkdir -p "$work/scenarios"
echo "name: a" > "$work/scenarios/a.yaml"
echo "name: b" > "$work/scenarios/b.yaml"
record=$work/record.csv

expect_fail "no record" "scripts/refresh-golden" \
  "$golden_sh" check "$fake" "$work/scenarios" "$record" "$work/check"
expect_pass "first refresh" "$golden_sh" refresh "$fake" "$work/scenarios" "$record" "$work/refresh"
[ "$(wc -l < "$record")" -eq 17 ] || fail "record of 2 scenarios x 2 algorithms x 4 files: $(cat "$record")"
expect_pass "check after refresh" "$golden_sh" check "$fake" "$work/scenarios" "$record" "$work/check"

# one byte of one scenario's output changes (same size): only the hash can tell
echo "name: A" > "$work/scenarios/a.yaml"
expect_fail "one changed byte" "a under arm-first: trace.csv changed" \
  "$golden_sh" check "$fake" "$work/scenarios" "$record" "$work/check"
out=$("$golden_sh" refresh "$fake" "$work/scenarios" "$record" "$work/refresh")
echo "$out" | grep -q "changed: a under arm-first: trace.csv" ||
  fail "refresh does not say what changed: $out"
[ "$(echo "$out" | grep -c '^changed:')" -eq 2 ] ||
  fail "refresh names more or fewer than the two changed files: $out"
expect_pass "check after the second refresh" \
  "$golden_sh" check "$fake" "$work/scenarios" "$record" "$work/check"
out=$("$golden_sh" refresh "$fake" "$work/scenarios" "$record" "$work/refresh")
echo "$out" | grep -q "no change" || fail "a refresh with nothing to do says: $out"

# a new scenario without entries, and entries without a scenario
echo "name: c" > "$work/scenarios/c.yaml"
expect_fail "new scenario" "no entry for c under base-first: missed_pings.csv; run scripts/refresh-golden" \
  "$golden_sh" check "$fake" "$work/scenarios" "$record" "$work/check"
rm "$work/scenarios/c.yaml" "$work/scenarios/b.yaml"
expect_fail "removed scenario" "entry for b under arm-first: trace.csv names no shipped scenario" \
  "$golden_sh" check "$fake" "$work/scenarios" "$record" "$work/check"

# a run that leaves out a file
echo "name: b" > "$work/scenarios/b.yaml"
cat > "$fake" <<'EOF'
#!/bin/sh
mkdir -p "$6"
{ cat "$2"; echo "$4"; } > "$6/trace.csv"
echo "{\"algorithm\": \"$4\"}" > "$6/summary.json"
EOF
expect_fail "missing file" "the run wrote no a under arm-first: events.csv" \
  "$golden_sh" check "$fake" "$work/scenarios" "$record" "$work/check"

[ $status -eq 0 ] && echo "the golden check fails on every kind of change it must catch"
exit $status
