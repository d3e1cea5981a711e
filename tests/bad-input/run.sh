#!/usr/bin/env bash
# Runs every scene in tests/bad-input/ through `shadowplay build` and checks its exit code and
# the first line of its error (the `# expect-exit:` and `# expect:` header lines; `MATCH re`
# takes an extended regular expression). Also checks that a failing build writes nothing and
# leaves an earlier good build's outputs untouched. Run from the repository root.
#
# Hostile input (issue 19): every case runs under a memory limit (2 GiB of address space; not
# under AddressSanitizer, which reserves terabytes of it) and a time limit, and the scripted
# cases below add special files, oversized files and oversized outlines and meshes made here.
set -u
bin=${1:?usage: run.sh path/to/shadowplay}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pass=0 fail=0
check() { if [ "$1" = ok ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $2"; fi; }
if ldd "$bin" 2>/dev/null | grep -q libasan; then
  echo "note: $bin uses AddressSanitizer; no memory limit"
else
  ulimit -v $((2 * 1024 * 1024))
fi
limit_s=30  # far above the few seconds a case takes, so that a hang fails instead of blocking

for scene in tests/bad-input/*.yaml; do
  want_code=$(sed -n 's/^# expect-exit: //p' "$scene")
  want=$(sed -n 's/^# expect: //p' "$scene")
  stderr=$(timeout $limit_s "$bin" build "$scene" --out "$out" 2>&1 >/dev/null)
  code=$?
  # Stages that ran before the failing one report progress ("primary: 1/2 (50%)"); the error follows.
  stderr=$(printf '%s\n' "$stderr" | grep -v -E '^[a-z]+: [0-9]+/[0-9]+ \([0-9]+%\)$')
  first=$(printf '%s\n' "$stderr" | head -n 1)
  if [ "$code" != "$want_code" ]; then check no "$scene: exit $code, expected $want_code ($first)"; continue; fi
  if [[ "$want" == MATCH* ]]; then
    [[ "$first" =~ ${want#MATCH } ]] && check ok || check no "$scene: got '$first', expected to match '${want#MATCH }'"
  else
    [ "$first" = "$want" ] && check ok || check no "$scene: got
  '$first'
expected
  '$want'"
  fi
  # A located message is followed by the offending line and a caret.
  if [[ "$first" =~ \.yaml:[0-9]+:[0-9]+: ]]; then
    printf '%s\n' "$stderr" | sed -n 3p | grep -q '^ *\^$' && check ok || check no "$scene: no caret line under the message"
  fi
  stem=$(basename "$scene" .yaml)
  if ! grep -q '^# parses: yes' "$scene"; then
    [ ! -e "$out/$stem/scene.json" ] && check ok || check no "$scene: a failed parse left $out/$stem/scene.json"
  fi
done

# Scripted hostile files. Each scene is a copy of tests/bad-input/missing-puppet.yaml's scene
# (written to $out/hostile/) with one line changed; `expect NAME REGEX` builds it and checks the
# exit code (1), the first line of the error, that nothing was written and no temp file left.
hostile=$out/hostile
mkdir -p "$hostile"
template=$(sed '1,2d; s|\.\./\.\./puppets/nobody|'"$PWD"'/puppets/scholar|' tests/bad-input/missing-puppet.yaml)
scene_with() {  # scene_with NAME SED-EXPRESSION: writes $hostile/NAME.yaml
  printf '%s\n' "$template" | sed "$2" > "$hostile/$1.yaml"
}
expect() {  # expect NAME REGEX [SCENE-FILE]
  local file=${3:-$hostile/$1.yaml} stderr code first
  stderr=$(timeout $limit_s "$bin" build "$file" --out "$out" 2>&1 >/dev/null)
  code=$?
  first=$(printf '%s\n' "$stderr" | head -n 1)
  [ "$code" = 1 ] && [[ "$first" =~ $2 ]] && check ok || check no "$1: exit $code, got '$first', expected to match '$2'"
  [ ! -e "$out/$(basename "$file" .yaml)/scene.json" ] && check ok || check no "$1: a failed parse wrote scene.json"
}
puppet_line='s|puppet: .*|puppet: PUPPET|'
with_object() {  # with_object NAME KEYS: writes $hostile/NAME.yaml with one more object (line 36)
  printf '  - {name: extra, layer: stage, %s}\n' "$2" > "$hostile/$1.object"
  printf '%s\n' "$template" | awk -v f="$hostile/$1.object" '/^actors:/ { while ((getline l < f) > 0) print l } { print }' \
    > "$hostile/$1.yaml"
}

# A FIFO (named pipe) as the puppet and as the scene file: refused without waiting for a writer.
mkfifo "$hostile/pipe.yaml"
scene_with puppet-fifo "${puppet_line/PUPPET/$hostile/pipe.yaml}"
expect puppet-fifo '^.*/puppet-fifo\.yaml:38:13: error: puppet file .*pipe\.yaml.* cannot be read: it is a FIFO \(named pipe\), not a regular file$'
expect scene-fifo "^$hostile/pipe.yaml: error: cannot read the scene file: it is a FIFO \\(named pipe\\), not a regular file$" "$hostile/pipe.yaml"
# The scene file itself a device.
expect scene-dev-zero '^/dev/zero: error: cannot read the scene file: it is a character device, not a regular file$' /dev/zero

# Oversized files (sparse: no disk used): refused by their size before a byte is read.
truncate -s 100M "$hostile/huge-puppet.yaml"
scene_with puppet-huge "${puppet_line/PUPPET/$hostile/huge-puppet.yaml}"
expect puppet-huge ':38:13: error: puppet file .*huge-puppet\.yaml.* cannot be read: it is 105 MB; the limit for this file is 3\.0 MB$'
truncate -s 100M "$hostile/huge-scene.yaml"
expect scene-huge 'huge-scene\.yaml: error: cannot read the scene file: it is 105 MB; the limit for this file is 3\.0 MB$' "$hostile/huge-scene.yaml"
truncate -s 1G "$hostile/huge.obj"
with_object mesh-huge "mesh: $hostile/huge.obj"
expect mesh-huge ':36:39: error: mesh file .*huge\.obj.* cannot be read: it is 1\.1 GB; the limit for this file is 32 MB$'
truncate -s 1G "$hostile/huge.png"
with_object texture-huge "polygon: [[0.2, 1.2], [0.6, 1.2], [0.6, 1.6]], texture: $hostile/huge.png"
expect texture-huge ':36:[0-9]+: error: texture file .*huge\.png.* cannot be read: it is 1\.1 GB; the limit for this file is 128 MB$'

# Too many outline points: in one outline, and in the scene's outlines together.
ring() {  # ring N CX: N points on a circle about (CX, 1.2)
  awk -v n="$1" -v cx="$2" 'BEGIN { printf "["; for (i = 0; i < n; i++) { a = 6.283185307179586 * i / n;
    printf "%s[%.6f, %.6f]", (i ? ", " : ""), cx + 0.2 * cos(a), 1.2 + 0.2 * sin(a) } printf "]" }'
}
with_object outline-too-many-points "polygon: $(ring 100001 0.5)"
expect outline-too-many-points ':36:42: error: objects\[3\]\.polygon brings the scene.s outlines to 100029 points; the limit is 100000 '
with_object outlines-too-many-together "polygons: [$(ring 50000 0.5), $(ring 50001 1.5)]"
expect outlines-too-many-together ':36:[0-9]+: error: objects\[3\]\.polygons\[1\] brings the scene.s outlines to 100029 points; the limit is 100000 '

# A mesh of more triangles than the limit (one triangle repeated: 14 MB of OBJ).
{ printf 'v 0 0 0\nv 0.01 0 0\nv 0 0.01 0\n'; yes 'f 1 2 3' | head -n 1000001; } > "$hostile/many.obj"
with_object mesh-too-many-triangles "mesh: $hostile/many.obj"
expect mesh-too-many-triangles ':36:39: error: mesh file .*many\.obj.* has 1000001 triangles; the limit is 1000000 '

# No temp file anywhere after all the failures above.
leftovers=$(find "$out" -name '*.tmp.*' | head -n 3)
[ -z "$leftovers" ] && check ok || check no "temp files left: $leftovers"

# Usage errors exit 2.
"$bin" build >/dev/null 2>&1; [ $? = 2 ] && check ok || check no "build without a scene should exit 2"
msg=$("$bin" build scenes/bridge.yaml --until rendr --out "$out" 2>&1); code=$?
[ $code = 2 ] && [[ "$msg" == *"unknown stage 'rendr'; did you mean 'render'?"* ]] && check ok ||
  check no "--until rendr: exit $code, '$msg'"

# `compare` reads images through the same checks (its bad input exits 2).
msg=$(timeout $limit_s "$bin" compare /dev/zero /dev/zero 2>&1); code=$?
[ $code = 2 ] && [ "$msg" = "/dev/zero: error: it is a character device, not a regular file" ] && check ok ||
  check no "compare /dev/zero: exit $code, '$msg'"
bomb=tests/bad-input/assets/bomb-20000x20000.png
msg=$(timeout $limit_s "$bin" compare $bomb $bomb 2>&1); code=$?
[ $code = 2 ] && [[ "$msg" == "$bomb: error: the image is 20000 x 20000 pixels; the limit is 67 million pixels"* ]] &&
  check ok || check no "compare a decompression bomb: exit $code, '$msg'"

# A bad edit after a good build: refused, and the good outputs stay as they were.
cp scenes/terrain.yaml "$out/good.yaml"
sed -i 's|\.\./puppets|'"$PWD"'/puppets|; s|image: scenery/|image: '"$PWD"'/scenes/scenery/|' "$out/good.yaml"
"$bin" build "$out/good.yaml" --out "$out" --until parse >/dev/null 2>&1 || check no "good scene did not build"
before=$(sha256sum "$out/good/scene.json" "$out/good/.stamps/parse.json")
sed -i 's/  fps: 25/  fps: -3/' "$out/good.yaml"
"$bin" build "$out/good.yaml" --out "$out" --until parse >/dev/null 2>&1; code=$?
after=$(sha256sum "$out/good/scene.json" "$out/good/.stamps/parse.json")
[ $code = 1 ] && [ "$before" = "$after" ] && check ok || check no "bad edit: exit $code, outputs changed: $before vs $after"

# A hostile edit after a good build (the puppet becomes a device, a rock's outline a bow tie): refused,
# and the good outputs stay as they were.
cp "$out/good.yaml" "$out/good.yaml.keep"
for edit in 's|puppet: .*|puppet: /dev/zero|' 's|- \[\[0.95, 0.23\].*|- [[0, 0], [1, 1], [1, 0], [0, 1]]|'; do
  sed "$edit; s/  fps: -3/  fps: 25/" "$out/good.yaml.keep" > "$out/good.yaml"
  "$bin" build "$out/good.yaml" --out "$out" --until parse >/dev/null 2>&1; code=$?
  after=$(sha256sum "$out/good/scene.json" "$out/good/.stamps/parse.json")
  [ $code = 1 ] && [ "$before" = "$after" ] && check ok || check no "hostile edit '$edit': exit $code, outputs changed"
done
mv "$out/good.yaml.keep" "$out/good.yaml"

# An output folder that cannot be made.
msg=$("$bin" build scenes/bridge.yaml --out /etc/hostname/out 2>&1); code=$?
[ $code = 1 ] && [[ "$msg" == "cannot create folder '/etc/hostname/out/bridge': Not a directory" ]] && check ok ||
  check no "unwritable --out: exit $code, '$msg'"

# A full disk (a file-size limit): the write fails cleanly and the earlier outputs stay.
before=$(sha256sum "$out/good/scene.json")
echo "# one more comment" >> "$out/good.yaml"
sed -i 's/  fps: -3/  fps: 25/' "$out/good.yaml"
msg=$(ulimit -f 1; "$bin" build "$out/good.yaml" --out "$out" --until parse 2>&1); code=$?
after=$(sha256sum "$out/good/scene.json")
[ $code = 1 ] && [[ "$msg" == *"cannot write '$out/good/scene.json': File too large"* ]] && [ "$before" = "$after" ] &&
  ! ls "$out/good/"*.tmp.* >/dev/null 2>&1 && check ok || check no "full disk: exit $code, '$msg'"

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
