#!/usr/bin/env bash
# Determinism test: the same scene and seed built twice from clean, once with -j 1 into one
# --out folder and once with -j 2 into another, must give byte-identical files: every stage
# file, every frame, both videos and the unit records. Left out: what records how long things
# took (build.log, primary/timings.json, the report, the stamps' "seconds"), the lock file and the
# stat cache (.hash-cache.json: sizes, mtimes and inodes of this machine);
# the stamps are compared without their "seconds". Then the first build's films are encoded
# again from its frame files and compared with the second's. Run from the repository root.
set -u
bin=${1:?usage: same_bytes.sh path/to/shadowplay [scene]}
scene=${2:-tests/crash/small.yaml}
stem=$(basename "$scene" .yaml)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$bin" build "$scene" --out "$work/one" -j 1 >/dev/null 2>&1 || { echo "FAIL: build with -j 1 failed"; exit 1; }
"$bin" build "$scene" --out "$work/two" -j 2 >/dev/null 2>&1 || { echo "FAIL: build with -j 2 failed"; exit 1; }

list() {
  (cd "$1" && find . -type f ! -name build.log ! -name timings.json ! -name report.html ! -name report.json \
    ! -name .lock ! -name .hash-cache.json ! -path "./.stamps/*" | sort)
}
a=$(list "$work/one/$stem")
b=$(list "$work/two/$stem")
fail=0
if [ "$a" != "$b" ]; then
  echo "FAIL: the two builds wrote different files:"
  diff <(echo "$a") <(echo "$b")
  fail=1
fi
n=0
while read -r f; do
  n=$((n + 1))
  if ! cmp -s "$work/one/$stem/$f" "$work/two/$stem/$f"; then
    echo "FAIL: $f differs between -j 1 and -j 2"
    fail=1
    # A frame: whether its pixels differ or only its PNG bytes, and by how much.
    case "$f" in
      ./frames/*.png) echo "  pixels: $("$bin" compare "$work/one/$stem/$f" "$work/two/$stem/$f" --min-psnr 1000 2>&1 | head -1)" ;;
    esac
  fi
done <<<"$a"
# The stamps (the output hashes they hold included), without the time each stage took.
stamps() {
  for s in "$1"/.stamps/*.json; do
    [ "$(basename "$s")" = report.json ] && continue  # it holds the report's hashes
    python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); s.pop("seconds", None); print(json.dumps(s, sort_keys=True))' "$s"
  done
}
[ "$(stamps "$work/one/$stem")" = "$(stamps "$work/two/$stem")" ] || { echo "FAIL: the stamps differ"; fail=1; }
[ -n "$(stamps "$work/one/$stem")" ] || { echo "FAIL: no stamps written"; fail=1; }
for f in "$stem.mp4" preview.mp4 motion.json trajectory.json scene.json frames/00001.png; do
  grep -qx "./$f" <<<"$a" || { echo "FAIL: $f was not built"; fail=1; }
done
# The encode stage takes the frames' pixels from memory where the render stage of the same
# build left them (pipeline/written_frames.h), and decodes the frame files otherwise: the film
# must not depend on which. Re-encoding the first build's frames from its files must give
# the same films as the second, cold build.
taken() { grep -o '[0-9]* of [0-9]* frames taken' "$1/$stem/build.log" | head -1; }
frames=$(ls "$work/two/$stem/frames" | wc -l)
[ "$(taken "$work/two")" = "$frames of $frames frames taken" ] ||
  { echo "FAIL: the cold build's encode did not take its $frames frames from memory: $(taken "$work/two")"; fail=1; }
rm "$work/one/$stem/$stem.mp4" "$work/one/$stem/preview.mp4"
"$bin" build "$scene" --out "$work/one" -j 2 >/dev/null 2>&1 || { echo "FAIL: the re-encode failed"; exit 1; }
[ "$(taken "$work/one")" = "0 of $frames frames taken" ] ||
  { echo "FAIL: the re-encode did not decode its frames from the files: $(taken "$work/one")"; fail=1; }
for f in "$stem.mp4" preview.mp4; do
  cmp -s "$work/one/$stem/$f" "$work/two/$stem/$f" ||
    { echo "FAIL: $f encoded from the frame files differs from $f encoded from memory"; fail=1; }
done
echo "$n files compared; the films encoded from memory and from the frame files are identical"
[ "$fail" = 0 ]
