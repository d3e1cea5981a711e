#!/usr/bin/env bash
# Builds each shipped scene through the stages that exist, then checks make-style behaviour:
# a second build does nothing and says so; editing only a comment reruns parse and nothing
# past it; `status` reports every stage fresh. Run from the repository root.
set -u
bin=${1:?usage: build_scenes.sh path/to/shadowplay [scene...]}
shift
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(scenes/bridge.yaml scenes/boiler.yaml scenes/terrain.yaml)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pass=0 fail=0
check() { if [ "$1" = ok ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $2"; fi; }

for scene in "${scenes[@]}"; do
  stem=$(basename "$scene" .yaml)
  log=$("$bin" build "$scene" --out "$out" --explain 2>&1); code=$?
  [ $code = 0 ] && check ok || { check no "$scene: first build exited $code: $log"; continue; }
  [[ "$log" == *"$stem: parse ran: no record of an earlier run"* ]] && check ok || check no "$scene: first build: $log"

  log=$("$bin" build "$scene" --out "$out" --explain 2>&1)
  [[ "$log" == *"$stem: nothing to do;"* ]] && ! [[ "$log" == *" ran: "* ]] && check ok ||
    check no "$scene: second build did work: $log"

  # The sound and the captions, checked from outside with ffprobe and FFmpeg (tests/encode/sound_check.cpp).
  if grep -q '^audio:' "$scene"; then
    report=$("$(dirname "$bin")/sound_check" "$out/$stem" 2>&1) && check ok || check no "$scene: sound_check: $report"
    printf '%s\n' "$report" | grep -E 'correlation|difference|peak' | sed "s|^|$stem: |"
  fi

  st=$("$bin" status "$scene" --out "$out" 2>&1)
  ! grep -q 'stale' <<<"$st" && check ok || check no "$scene: status after a build: $st"

  # A small copy of the scene (320x180, so it renders fast), built, then given one more comment
  # line: only parse may rerun.
  mkdir -p "$out/edited"
  { echo "# a comment the puppeteer added"
    sed 's|\.\./puppets|'"$PWD"'/puppets|; s|textures/wood.png|'"$PWD"'/scenes/textures/wood.png|; s|image: scenery/|image: '"$PWD"'/scenes/scenery/|;
         s|resolution: \[1280, 720\]|resolution: [320, 180]|; s|file: sound/|file: '"$PWD"'/scenes/sound/|' "$scene"; } \
    > "$out/edited/$stem.yaml"
  "$bin" build "$out/edited/$stem.yaml" --out "$out/e" >/dev/null 2>&1
  echo "# and another" >> "$out/edited/$stem.yaml"
  log=$("$bin" build "$out/edited/$stem.yaml" --out "$out/e" --explain 2>&1)
  ran=$(grep -c ' ran: ' <<<"$log")
  [[ "$log" == *"$stem: parse ran: scene file"*"changed"* ]] && [ "$ran" = 1 ] && check ok ||
    check no "$scene: comment edit should rerun parse only: $log"
  ls "$out/$stem"/*.tmp.* >/dev/null 2>&1 && check no "$scene: temp files left" || check ok

  # A new video quality re-encodes (parse reads the file again) and renders nothing.
  before=$(cksum < "$out/e/$stem/$stem.mp4")
  echo "video: {quality: 40}" >> "$out/edited/$stem.yaml"
  log=$("$bin" build "$out/edited/$stem.yaml" --out "$out/e" --explain 2>&1)
  ran=$(grep ' ran: ' <<<"$log" | sed 's/^[^:]*: \([a-z]*\) ran:.*/\1/' | tr '\n' ' ')
  [ "$ran" = "parse encode report " ] && check ok || check no "$scene: a quality edit should rerun parse, encode and report only: $log"
  [ "$(cksum < "$out/e/$stem/$stem.mp4")" != "$before" ] && check ok || check no "$scene: the video did not change with its quality"
  grep -q '"crf": 34' "$out/e/$stem/encode.json" && check ok || check no "$scene: encode.json: $(cat "$out/e/$stem/encode.json")"

  # A clip's gain edit re-mixes and re-muxes, and renders nothing; so does a caption's text.
  if grep -q '^audio:' "$scene"; then
    before=$(cksum < "$out/e/$stem/mix.wav")
    sed -i '0,/gain: -\([0-9]*\)/s//gain: -1\1/' "$out/edited/$stem.yaml"
    log=$("$bin" build "$out/edited/$stem.yaml" --out "$out/e" --explain 2>&1)
    ran=$(grep ' ran: ' <<<"$log" | sed 's/^[^:]*: \([a-z]*\) ran:.*/\1/' | tr '\n' ' ')
    [ "$ran" = "parse mix encode report " ] && check ok || check no "$scene: a gain edit should rerun parse, mix, encode and report only: $log"
    [ "$(cksum < "$out/e/$stem/mix.wav")" != "$before" ] && check ok || check no "$scene: mix.wav did not change with the gain"
    grep -q '"audio_codec": "aac"' "$out/e/$stem/encode.json" && check ok || check no "$scene: encode.json: $(cat "$out/e/$stem/encode.json")"
  fi
  if grep -q '^captions:' "$scene"; then
    sed -i '0,/text: "/s//text: "新/' "$out/edited/$stem.yaml"
    log=$("$bin" build "$out/edited/$stem.yaml" --out "$out/e" --explain 2>&1)
    ran=$(grep ' ran: ' <<<"$log" | sed 's/^[^:]*: \([a-z]*\) ran:.*/\1/' | tr '\n' ' ')
    [ "$ran" = "parse encode report " ] && check ok || check no "$scene: a caption edit should rerun parse, encode and report only: $log"
    grep -q '新' "$out/e/$stem/$stem.vtt" && check ok || check no "$scene: the .vtt lacks the edited caption"
  fi
done
echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
