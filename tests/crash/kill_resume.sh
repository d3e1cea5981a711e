#!/usr/bin/env bash
# Kill-and-resume test. Builds a scene once uninterrupted (the reference), then many times
# killed with SIGKILL at moments spread over the whole build (log-spaced, so the short early
# stages get their share), each time resuming the build to the end. Checks that
#  - every resumed build ends with stage outputs byte-identical to the reference,
#  - no stage whose record was complete at the kill ran again,
#  - no temporary file is left behind.
# Then checks that SIGINT stops a build within a second, with exit code 130, no temp files,
# and a message saying what was kept. Run from the repository root.
set -u
bin=${1:?usage: kill_resume.sh path/to/shadowplay [scene] [kills]}
scene=${2:-tests/crash/small.yaml}
kills=${3:-24}
stem=$(basename "$scene" .yaml)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0 fail=0
check() { if [ "$1" = ok ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $2"; fi; }
now_ms() { date +%s%3N; }

# Output hashes as recorded in the stamps: "stage path hash" lines, sorted, videos included.
# Left out: the report, which records how long each stage took and which ran, so it differs
# between runs by design.
outputs_of() {
  for stamp in "$1"/.stamps/*.json; do
    [ -e "$stamp" ] || continue
    python3 - "$stamp" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
if s["stage"] != "report":
    for path, h in sorted(s["outputs"].items()):
        print(s["stage"], path, h)
PY
  done | sort
}
# Stages whose stamp is complete and whose outputs all match it.
finished_stages() {
  for stamp in "$1"/.stamps/*.json; do
    [ -e "$stamp" ] || continue
    python3 - "$1" "$stamp" <<'PY'
import hashlib, json, os, sys
out, stamp = sys.argv[1], sys.argv[2]
try:
    s = json.load(open(stamp))
    ok = all(os.path.exists(os.path.join(out, p)) and
             hashlib.sha256(open(os.path.join(out, p), "rb").read()).hexdigest() == h
             for p, h in s["outputs"].items())
    if ok: print(s["stage"])
except Exception:
    pass
PY
  done
}

t0=$(now_ms)
"$bin" build "$scene" --out "$work/ref" -j 1 >/dev/null 2>&1 || { echo "reference build failed"; exit 1; }
total=$(( $(now_ms) - t0 ))
reference=$(outputs_of "$work/ref/$stem")
echo "reference build: ${total} ms, $(wc -l <<<"$reference") output files"

# Log-spaced kill times from 5 ms to the full build time, in seconds.
delays=($(python3 -c "
n, total = $kills, max($total, 5)
print(' '.join('%.3f' % (0.005 * (total / 5.0) ** (i / max(1, n - 1))) for i in range(n)))"))
for i in $(seq 1 "$kills"); do
  delay=${delays[$((i - 1))]}
  out="$work/k$i"
  "$bin" build "$scene" --out "$out" -j 1 >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  before=$(finished_stages "$out/$stem" | sort)
  log=$("$bin" build "$scene" --out "$out" -j 1 --explain 2>&1) || { check no "kill $i (${delay} s): resume failed: $log"; continue; }
  for stage in $before; do
    grep -q "^$stem: $stage ran:" <<<"$log" && check no "kill $i (${delay} s): stage $stage had finished but ran again"
  done
  check ok
  resumed=$(outputs_of "$out/$stem")
  [ "$resumed" = "$reference" ] && check ok ||
    check no "kill $i (${delay} s): outputs differ from the reference (< reference, > resumed):
$(diff <(echo "$reference") <(echo "$resumed") | grep '^[<>]' | head -8)"
  find "$out" -name "*.tmp.*" | grep -q . && check no "kill $i: temp files left: $(find "$out" -name '*.tmp.*')" || check ok
  echo "kill $i at ${delay} s: finished before: $(echo $before)"
done

# SIGINT: stops within a second, exit 130, no temp files, says what was kept. The stop is timed
# to the message saying what was kept (the build has stopped and cleaned up by then); the exit
# that follows is timed too and printed. Under LeakSanitizer the exit includes its leak scan of
# the whole heap, which took 0.4-1.4 s on its own, so the exit time is not held to the second.
out="$work/int"
"$bin" build "$scene" --out "$out" -j 1 >"$work/int.out" 2>"$work/int.err" &
pid=$!
sleep "$(python3 -c "print($total / 2000)")"
t_int=$(now_ms)
kill -INT "$pid"
took=""
while kill -0 "$pid" 2>/dev/null; do
  if [ -z "$took" ] && grep -q "kept finished stages" "$work/int.err"; then took=$(( $(now_ms) - t_int )); fi
  sleep 0.005
done
wait "$pid"
code=$?
exited=$(( $(now_ms) - t_int ))
[ -n "$took" ] || { grep -q "kept finished stages" "$work/int.err" && took=$exited; }
if [ "$code" = 0 ]; then
  echo "SIGINT came after the build finished (${total} ms build); skipped"
else
  [ "$code" = 130 ] && check ok || check no "SIGINT: exit code $code, expected 130"
  [ -n "$took" ] && check ok || check no "SIGINT: no word of what was kept: $(cat "$work/int.err")"
  [ -n "$took" ] && [ "$took" -le 1000 ] && check ok || check no "SIGINT: took ${took:-?} ms to stop"
  find "$out" -name "*.tmp.*" | grep -q . && check no "SIGINT: temp files left" || check ok
  echo "SIGINT: stopped in ${took:-?} ms, exited after ${exited} ms: $(grep "kept finished stages" "$work/int.err")"
fi
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
