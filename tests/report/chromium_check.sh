#!/usr/bin/env bash
# Builds a small scene (the golden boiler variant) with every registered stage, then opens its
# report.html in headless Chromium: the page's script must run (body data-loaded="yes"), catch
# no error (#errors data-count="0"), Chromium's log must hold no "Uncaught" or console error,
# and the screenshot must not be one colour. Leaves report, DOM, log and screenshot in WORK.
# Usage: chromium_check.sh path/to/shadowplay path/to/chromium WORK [scene.yaml]
set -u
bin=${1:?shadowplay binary}; chromium=${2:?chromium binary}; work=${3:?work folder}
scene=${4:-tests/golden/scenes/boiler.yaml}
stem=$(basename "$scene" .yaml)
rm -rf "$work"; mkdir -p "$work/profile"
fail() { echo "FAIL: $*"; echo "files left in $work"; exit 1; }

"$bin" build "$scene" --out "$work/out" >"$work/build.txt" 2>&1 || fail "build failed: $(cat "$work/build.txt")"
report="$work/out/$stem/report.html"
[ -s "$report" ] || fail "no $report after the build"
url="file://$(realpath "$report")"
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
       --disable-component-update --disable-sync --user-data-dir="$work/profile" --enable-logging=stderr --v=0
       --virtual-time-budget=3000)
timeout 60 "$chromium" "${flags[@]}" --dump-dom "$url" >"$work/dom.html" 2>"$work/chromium-dom.log" ||
  fail "chromium --dump-dom failed: $(tail -5 "$work/chromium-dom.log")"
timeout 60 "$chromium" "${flags[@]}" --screenshot="$work/screenshot.png" --window-size=1200,900 "$url" \
  >"$work/chromium-shot.log" 2>&1 || fail "chromium --screenshot failed: $(tail -5 "$work/chromium-shot.log")"

grep -q 'data-loaded="yes"' "$work/dom.html" || fail "the page's script did not run (no data-loaded on body)"
grep -q 'id="errors" data-count="0"' "$work/dom.html" ||
  fail "script errors on the page: $(grep -o 'id="errors"[^<]*' "$work/dom.html")"
errors=$(grep -hE 'Uncaught|CONSOLE[:(]|console\(' "$work/chromium-dom.log" "$work/chromium-shot.log" | grep -iE 'error|uncaught')
[ -z "$errors" ] || fail "console errors: $errors"
grep -q '<polyline class="pelvis-path"' "$work/dom.html" || fail "the DOM has no pelvis path"
[ -s "$work/screenshot.png" ] || fail "no screenshot"
"$(dirname "$bin")/screenshot_check" "$work/screenshot.png" || fail "the screenshot looks blank"
echo "ok: $report loads without errors; screenshot $work/screenshot.png"
