#!/usr/bin/env bash
# record and replay end to end without hardware: `hribench fil --pty` runs the firmware on
# simavr behind a pseudo-terminal, `hribench record` records it as it would the Mega, and
# the recording is held to the FIL run's own outputs (commands, readings, events, the
# dead-reckoned pose within 2 cm), replayed to identical files, and, with the FIL run's
# ground truth as a track file, scored to the same clearance metrics. Then bad input.
#
# usage: lab_record_test.sh HRIBENCH FIRMWARE.elf SCENARIO_DIR CHECK_OUTPUTS WORK_DIR
set -euo pipefail
exe=$1 elf=$2 scenarios=$3 checker=$4 work=$5
scenario=$scenarios/paper-s1.yaml
rm -rf "$work"
mkdir -p "$work"
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# the clearance metrics of a tracked recording (DIR2) against those of the FIL run (DIR1)
same_tracked_metrics() {
  python3 - "$1" "$2" <<'PY'
import json, sys
sa, sb = (json.load(open(f"{d}/summary.json")) for d in sys.argv[1:])
assert sb["people"] == "tracked" and sb["pose"] == "tracked"
assert abs(sa["min_clearance_m"] - sb["min_clearance_m"]) <= 0.002, (sa, sb)
# the arm tip follows the servos, which the recording moves from the firmware's Arm frames,
# up to a servo frame (20 ms) before FIL's pulses do: a few mm of tip at 300 deg/s
assert abs(sa["min_arm_clearance_m"] - sb["min_arm_clearance_m"]) <= 0.01, (sa, sb)
for k in ("contact_time_s", "time_unsafe_s"):
    assert abs(sa[k] - sb[k]) <= 0.03, f"{k}: FIL {sa[k]}, tracked {sb[k]}"
for k in ("contacts", "intrusions", "unanswered_intrusions"):
    assert sa[k] == sb[k], f"{k}: FIL {sa[k]}, tracked {sb[k]}"
print(f"  tracked: min clearance {sb['min_clearance_m']:.4f} m (FIL {sa['min_clearance_m']:.4f}), "
      f"arm {sb['min_arm_clearance_m']:.4f} m (FIL {sa['min_arm_clearance_m']:.4f}), "
      f"{sb['contacts']} contact(s), {sb['intrusions']} intrusion(s)")
PY

}

# starts `hribench fil --pty` on the scenario with its run directory under DIR, under the
# algorithm ALG (the scenario's own when none is given), and waits for the path of its
# pseudo-terminal, the first line fil prints; sets fil_pid and pty
start_fil_pty() {
  local d=$1
  local alg_args=()
  if [ $# -ge 2 ]; then alg_args=(--algorithm "$2"); fi
  "$exe" fil "$elf" "$scenario" "${alg_args[@]}" --pty --out "$d/fil" >"$d/fil.out" 2>"$d/fil.err" &
  fil_pid=$!
  for _ in $(seq 100); do
    [ -s "$d/fil.out" ] && break
    sleep 0.1
  done
  pty=$(head -n1 "$d/fil.out")
  [[ $pty == /dev/* ]] || fail "fil --pty printed no pty path: $(cat "$d/fil.out" "$d/fil.err")"
}

for alg in arm-first base-first; do
  d=$work/$alg
  mkdir -p "$d"
  start_fil_pty "$d" "$alg"
  "$exe" record "$pty" "$scenario" --algorithm "$alg" --out "$d/rec" >"$d/rec.out" 2>&1 ||
    fail "record from $pty: $(cat "$d/rec.out")"
  wait "$fil_pid" || fail "fil --pty: $(cat "$d/fil.err")"
  grep -q "stopped: duration" "$d/rec.out" || fail "record did not stop at the duration: $(cat "$d/rec.out")"

  # the recording against the FIL run's own outputs
  python3 - "$d/fil" "$d/rec" "$alg" <<'PY' || fail "$alg: recorded trace differs from the FIL run"
import csv, json, math, sys
fil, rec, sb_alg = sys.argv[1], sys.argv[2], sys.argv[3]
def rows(d):
    with open(f"{d}/trace.csv") as f:
        return list(csv.DictReader(f))
def events(d):
    with open(f"{d}/events.csv") as f:
        return list(csv.DictReader(f))
a, b = rows(fil), rows(rec)
assert len(a) == len(b), f"{len(a)} FIL rows, {len(b)} recorded"
ea, eb = events(fil), events(rec)
# an arm command in the last servo frames is in the recording, but its pulses come too late
# for the FIL run (below: FIL applies a pose up to two servo frames after the command)
end_s = float(a[-1]["t_s"])
while len(eb) > len(ea) and eb[-1]["actuator"] == "arm" and float(eb[-1]["t_s"]) > end_s - 0.045:
    eb.pop()
assert [(e["actuator"], e["command"]) for e in ea] == [(e["actuator"], e["command"]) for e in eb], \
    f"event sequences differ:\n{ea}\n{eb}"
# the recording has the firmware's command times; FIL applies a wheel command 20 µs after the
# pins settle, and an arm pose when a whole servo frame (20 ms) of both pulses has ended
def worst(kind):
    return max((abs(float(x["t_s"]) - float(y["t_s"])) for x, y in zip(ea, eb)
                if x["actuator"] == kind), default=0.0)
worst_dt = worst("base")
assert worst_dt <= 0.001, f"a base event is {worst_dt:.4f} s off"
assert worst("arm") <= 0.045, f"an arm event is {worst('arm'):.4f} s off"
# a command a row apart where it changes near a row boundary, nowhere else
wheel_off = sum(any(x[w] != y[w] for w in ("wheel1", "wheel2", "wheel3")) for x, y in zip(a, b))
base_events = sum(e["actuator"] == "base" for e in ea)
assert wheel_off <= base_events, f"wheels differ on {wheel_off} rows ({base_events} base events)"
# the recording has the echo the firmware measured, FIL's trace the model's range: they may
# differ by the harness's own echo tolerance (20 us, 3.4 mm; its echo mismatches count more)
def same_reading(x, y):
    return (x == "" and y == "") or (x != "" and y != "" and abs(float(x) - float(y)) <= 0.0035)
reading_off = sum(not same_reading(x[f"s{k}_m"], y[f"s{k}_m"]) for x, y in zip(a, b) for k in range(1, 7))
assert reading_off <= len(a) * 6 // 100, f"{reading_off} readings differ"
pose = max(math.hypot(float(x["robot_x_m"]) - float(y["robot_x_m"]),
                      float(x["robot_y_m"]) - float(y["robot_y_m"])) for x, y in zip(a, b))
assert pose <= 0.02, f"dead-reckoned pose {pose:.4f} m from the simulated one"
assert all(y["clearance_m"] == "" and y["h1_x_m"] == "" for y in b), "a recorded run knows no clearance"
# the controller's phase, from its State frames: idle from the start, and the algorithm's
# first move while it answers a reading (arm-first holds its arm, base-first its base)
phases = [y["phase"] for y in b]
assert set(phases) <= {"", "idle", "sensing", "arm-hold", "base-hold"}, set(phases)
assert phases[1] == "idle", phases[:5]
hold = "arm-hold" if sb_alg == "arm-first" else "base-hold"
assert hold in phases, f"no {hold} row: {sorted(set(phases))}"
sa, sb = (json.load(open(f"{d}/summary.json")) for d in (fil, rec))
assert sb["pose"] == "dead-reckoned" and sb["runner"] == "robot" and sb["min_clearance_m"] is None
assert sb["bad_frames"] == 0 and sb["dropped_frames"] == 0 and sb["time_gaps"] == 0, sb
for k in ("arm_reactions", "base_moves"):
    assert sa[k] == sb[k], f"{k}: FIL {sa[k]}, recorded {sb[k]}"
for k in ("pings", "loops"):
    assert abs(sa[k] - sb[k]) <= 1, f"{k}: FIL {sa[k]}, recorded {sb[k]}"
print(f"  {len(a)} rows, {len(ea)} events (base {worst_dt * 1e3:.3f} ms, arm "
      f"{worst('arm') * 1e3:.1f} ms off at worst), wheels differ on "
      f"{wheel_off} rows, {reading_off} readings differ, pose within {pose * 1e3:.2f} mm")
PY

  # replay gives the same files
  "$exe" replay "$d/rec/serial.bin" --out "$d/rep" >"$d/rep.out" 2>&1 || fail "replay: $(cat "$d/rep.out")"
  diff -r "$d/rec" "$d/rep" >/dev/null || fail "replay differs from the recording: $(diff -r "$d/rec" "$d/rep" | head)"

  # the FIL run's ground truth as a track: the same clearance metrics
  python3 - "$d/fil/trace.csv" "$d/track.csv" <<'PY'
import csv, sys
with open(sys.argv[1]) as f, open(sys.argv[2], "w") as out:
    out.write("t_s,body,x_m,y_m\n")
    for r in csv.DictReader(f):
        out.write(f"{r['t_s']},robot,{r['robot_x_m']},{r['robot_y_m']}\n")
        k = 1
        while f"h{k}_x_m" in r:
            out.write(f"{r['t_s']},person{k},{r[f'h{k}_x_m']},{r[f'h{k}_y_m']}\n")
            k += 1
PY
  "$exe" replay "$d/rec/serial.bin" --out "$d/trk" --track "$d/track.csv" >"$d/trk.out" 2>&1 ||
    fail "replay --track: $(cat "$d/trk.out")"
  [ "$("$checker" "$d/trk" "$scenario")" = ok ] || fail "checker on $d/trk: $("$checker" "$d/trk" "$scenario")"
  same_tracked_metrics "$d/fil" "$d/trk" || fail "$alg: tracked metrics differ from the FIL run's"
  echo "$alg: ok"
done

# figures of a recording: without a track the commands, the arm, the readings and the
# dead-reckoned path, marked as such; with one, the clearance as for a simulated run
rec=$work/arm-first/rec
"$exe" figures "$rec" --scenario "$scenario" --out "$work/fig" >"$work/fig.out" 2>&1 ||
  fail "figures of a recording: $(cat "$work/fig.out")"
for f in paths readings reaction; do
  [ -s "$work/fig/$f.png" ] && [ -s "$work/fig/$f.gp" ] || fail "figures of a recording: no $f.png"
done
[ ! -e "$work/fig/clearance.png" ] || fail "figures drew a clearance the recording does not know"
grep -q "title 'robot (dead-reckoned)'" "$work/fig/paths.gp" || fail "paths.gp: the pose is not marked"
grep -q "title 'person not tracked'" "$work/fig/paths.gp" || fail "paths.gp: the person is not marked"
for k in 1 2 3 4 5 6; do
  grep -q "'s${k}_m'" "$work/fig/readings.gp" || fail "readings.gp: no sensor $k"
done
"$exe" figures "$work/arm-first/trk" --scenario "$scenario" --out "$work/fig-trk" >"$work/fig.out" 2>&1 ||
  fail "figures of a tracked recording: $(cat "$work/fig.out")"
[ -s "$work/fig-trk/clearance.png" ] || fail "figures of a tracked recording: no clearance.png"
grep -q "title 'robot (tracked)'" "$work/fig-trk/paths.gp" || fail "paths.gp: the tracked pose is not marked"
echo "figures: ok"

# record --track through the live pty: the FIL run is deterministic, so the ground truth of
# the run above, written as a track, is that of this one too; the recording scored against it
# while it is made has the FIL run's clearance metrics
d=$work/live-track
mkdir -p "$d"
start_fil_pty "$d" arm-first
"$exe" record "$pty" "$scenario" --algorithm arm-first --track "$work/arm-first/track.csv" \
  --out "$d/rec" >"$d/rec.out" 2>&1 || fail "record --track from $pty: $(cat "$d/rec.out")"
wait "$fil_pid" || fail "fil --pty: $(cat "$d/fil.err")"
[ "$("$checker" "$d/rec" "$scenario")" = ok ] || fail "checker on $d/rec: $("$checker" "$d/rec" "$scenario")"
same_tracked_metrics "$d/fil" "$d/rec" || fail "record --track: metrics differ from the FIL run's"
echo "record --track: ok"

# Ctrl-C, and a port that vanishes (fil killed): the recording ends with its data kept
for ending in interrupted vanished; do
  d=$work/$ending
  mkdir -p "$d"
  start_fil_pty "$d"
  "$exe" record "$pty" "$scenario" --duration 600 --out "$d/rec" >"$d/rec.out" 2>&1 &
  rec_pid=$!
  for _ in $(seq 100); do
    grep -q "started" "$d/rec.out" && break
    sleep 0.1
  done
  sleep 0.5
  if [ $ending = interrupted ]; then kill -INT $rec_pid; else kill $fil_pid; fi
  wait $rec_pid || fail "$ending: record failed: $(cat "$d/rec.out")"
  wait $fil_pid || true
  want=$([ $ending = interrupted ] && echo interrupted || echo "port vanished")
  grep -q "\"stopped\": \"$want\"" "$d/rec/summary.json" || fail "$ending: $(cat "$d/rec.out")"
  [ -s "$d/rec/serial.bin" ] && [ -s "$d/rec/trace.csv" ] || fail "$ending: the data was not kept"
  echo "$ending: ok ($(grep -o '[0-9.]* s (stopped[^)]*)' "$d/rec.out"))"
done

# refused WHAT EXPECTED OUT -- COMMAND...: COMMAND exits with status 2, prints EXPECTED (a
# grep pattern) on stderr and leaves nothing at OUT
refused() {
  local what=$1 expected=$2 out=$3 status=0
  shift 4
  "$@" 2>"$work/refused.err" || status=$?
  [ $status -eq 2 ] || fail "$what: exit status $status, not 2"
  grep -q "$expected" "$work/refused.err" || fail "$what: $(cat "$work/refused.err")"
  [ ! -e "$out" ] || fail "$what: $out was written"
}

# a bad track file: FILE:LINE:COL, exit status 2, nothing written
printf 't_s,body,x_m,y_m\n0,robot,0,0\n0,persn1,1,1\n' >"$work/bad.csv"
refused "bad track" "bad.csv:3:3: body 'persn1' is not robot or person1" "$work/bad" -- \
  "$exe" replay "$work/arm-first/rec/serial.bin" --out "$work/bad" --track "$work/bad.csv"
# record checks a track file that exists before it opens the port
refused "record, bad track" "bad.csv:3:3: body" "$work/bad" -- \
  "$exe" record /dev/ttyNO_SUCH_PORT "$scenario" --track "$work/bad.csv" --out "$work/bad"
# a port that does not exist: a clear message, exit status 2, nothing written
refused "missing port" "no such port" "$work/none" -- \
  "$exe" record /dev/ttyNO_SUCH_PORT "$scenario" --out "$work/none"
echo ok
