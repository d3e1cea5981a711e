#!/usr/bin/env bash
# Determinism test: the same scene and seed built twice from clean, once with -j 1 into one
# --out folder and once with -j 2 into another, must give byte-identical files: every stage
# file, every frame, both videos and the unit records. Left out: what records how long things
# took (build.log, primary/timings.json, the report, the stamps' "seconds"), the lock file and the
# stat cache (.hash-cache.json: sizes, mtimes and inodes of this machine);
# the stamps are compared without their "seconds". Run from the repository root.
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
  cmp -s "$work/one/$stem/$f" "$work/two/$stem/$f" || { echo "FAIL: $f differs between -j 1 and -j 2"; fail=1; }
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
echo "$n files compared"
[ "$fail" = 0 ]
