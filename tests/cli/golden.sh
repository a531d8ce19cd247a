#!/bin/sh
# The golden determinism record: the size and SHA-256 of trace.csv, summary.json,
# events.csv and missed_pings.csv of every shipped scenario under both algorithms, kept in
# tests/cli/golden/runs.csv. A change that moves one byte of any of them (physics, metrics,
# formatting, the version in summary.json) fails `check` until the record is refreshed on
# purpose (scripts/refresh-golden; the rule is in docs/testing.md).
#
#   golden.sh run HRIBENCH SCENARIO_DIR WORK_DIR   runs every scenario into WORK_DIR/NAME/ALGORITHM
#   golden.sh hash WORK_DIR                        prints the record of the runs in WORK_DIR
#   golden.sh compare SCENARIO_DIR GOLDEN ACTUAL   exit 0 only when ACTUAL matches GOLDEN and
#                                                  GOLDEN covers every scenario x algorithm
#   golden.sh check HRIBENCH SCENARIO_DIR GOLDEN WORK_DIR   run, hash and compare
#   golden.sh refresh HRIBENCH SCENARIO_DIR GOLDEN WORK_DIR run, hash, print what changed
#                                                  and rewrite GOLDEN (scripts/refresh-golden)
#
# Record format (CSV, one row per file, in scenario, algorithm, file order):
#   scenario,algorithm,file,bytes,sha256
set -eu
export LC_ALL=C  # one glob and sort order everywhere

algorithms="arm-first base-first"
files="trace.csv summary.json events.csv missed_pings.csv"
header="scenario,algorithm,file,bytes,sha256"
refresh_hint="run scripts/refresh-golden (docs/testing.md says when that is right)"

usage() {
  sed -n '8,14p' "$0" >&2
  exit 2
}

# Shipped scenarios: SCENARIO_DIR/*.yaml and one folder down (scenarios/people/*.yaml); a
# scenario in a folder is named FOLDER-NAME (people-crowd).
scenario_files() {
  for f in "$1"/*.yaml "$1"/*/*.yaml; do [ -f "$f" ] && echo "$f"; done
}
scenario_name() {
  rel=${1#"$2"/}
  echo "$rel" | sed 's/\.yaml$//; s|/|-|g'
}

# The functions run in subshells, ( ) not { }: sh has no local variables, and the
# commands below reuse their names.

# run HRIBENCH SCENARIO_DIR WORK_DIR
run_all() (
  hribench=$1 scenarios=$2 work=$3
  rm -rf "$work" && mkdir -p "$work"
  for scenario in $(scenario_files "$scenarios"); do
    name=$(scenario_name "$scenario" "$scenarios")
    for algorithm in $algorithms; do
      "$hribench" run "$scenario" --algorithm "$algorithm" --out "$work/$name/$algorithm" \
        > /dev/null
    done
  done
)

# hash WORK_DIR: one row per file that exists, in scenario, algorithm, file order
hash_all() (
  work=$1
  echo "$header"
  for dir in "$work"/*/; do
    name=$(basename "$dir")
    for algorithm in $algorithms; do
      for f in $files; do
        p="$work/$name/$algorithm/$f"
        [ -f "$p" ] || continue
        bytes=$(wc -c < "$p" | tr -d ' ')
        sum=$(sha256sum < "$p" | cut -d' ' -f1)
        echo "$name,$algorithm,$f,$bytes,$sum"
      done
    done
  done
)

# compare SCENARIO_DIR GOLDEN ACTUAL
compare() (
  scenarios=$1 golden=$2 actual=$3
  [ -f "$golden" ] || { echo "golden: no record at $golden; $refresh_hint"; exit 1; }
  [ "$(head -n 1 "$golden")" = "$header" ] ||
    { echo "golden: $golden does not start with the header $header"; exit 1; }
  # the keys every shipped scenario must have
  expected=$(for scenario in $(scenario_files "$scenarios"); do
    name=$(scenario_name "$scenario" "$scenarios")
    for algorithm in $algorithms; do
      for f in $files; do echo "$name,$algorithm,$f"; done
    done
  done)
  echo "$expected" | awk -F, -v hint="$refresh_hint" '
    FNR == 1 { ++file }
    file == 1 { if (FNR > 1) golden[$1 "," $2 "," $3] = $4 " bytes, sha256 " $5; next }
    file == 2 { if (FNR > 1) actual[$1 "," $2 "," $3] = $4 " bytes, sha256 " $5; next }
    {
      key = $0
      wanted[key] = 1
      split(key, k, ",")
      what = k[1] " under " k[2] ": " k[3]
      if (!(key in golden)) { print "golden: no entry for " what "; " hint; bad = 1; next }
      if (!(key in actual)) { print "golden: the run wrote no " what; bad = 1; next }
      if (golden[key] != actual[key]) {
        print "golden: " what " changed: stored " golden[key] ", now " actual[key]
        bad = 1
      }
    }
    END {
      for (key in golden) {
        if (!(key in wanted)) {
          split(key, k, ",")
          print "golden: entry for " k[1] " under " k[2] ": " k[3] " names no shipped scenario; " hint
          bad = 1
        }
      }
      exit bad
    }' "$golden" "$actual" -
)

# changes OLD NEW: what a refresh changes, one line per file
changes() (
  awk -F, '
    FNR == 1 { ++file; next }
    file == 1 { old[$1 "," $2 "," $3] = $4 " bytes, sha256 " $5; next }
    {
      key = $1 "," $2 "," $3
      now = $4 " bytes, sha256 " $5
      seen[key] = 1
      what = $1 " under " $2 ": " $3
      if (!(key in old)) { print "new:     " what " (" now ")"; n++ }
      else if (old[key] != now) { print "changed: " what " (was " old[key] ", now " now ")"; n++ }
    }
    END {
      for (key in old) {
        if (!(key in seen)) { split(key, k, ","); print "gone:    " k[1] " under " k[2] ": " k[3]; n++ }
      }
      if (n == 0) print "no change: the record already matches every run"
    }' "$1" "$2"
)

[ $# -ge 1 ] || usage
command=$1
shift
case "$command" in
  run)
    [ $# -eq 3 ] || usage
    run_all "$@"
    ;;
  hash)
    [ $# -eq 1 ] || usage
    hash_all "$1"
    ;;
  compare)
    [ $# -eq 3 ] || usage
    compare "$@"
    ;;
  check)
    [ $# -eq 4 ] || usage
    hribench=$1 scenarios=$2 golden=$3 work=$4
    run_all "$hribench" "$scenarios" "$work/runs"
    hash_all "$work/runs" > "$work/actual.csv"
    if compare "$scenarios" "$golden" "$work/actual.csv"; then
      echo "golden: every shipped scenario under both algorithms matches $(basename "$golden") byte for byte"
    else
      echo "golden: outputs differ from the record. If the change is meant to alter results, $refresh_hint"
      exit 1
    fi
    ;;
  refresh)
    [ $# -eq 4 ] || usage
    hribench=$1 scenarios=$2 golden=$3 work=$4
    run_all "$hribench" "$scenarios" "$work/runs"
    hash_all "$work/runs" > "$work/actual.csv"
    if [ -f "$golden" ]; then
      changes "$golden" "$work/actual.csv"
    else
      echo "no record at $golden: writing a new one"
    fi
    cp "$work/actual.csv" "$golden"
    echo "wrote $golden ($(($(wc -l < "$golden") - 1)) files)"
    ;;
  *) usage ;;
esac
