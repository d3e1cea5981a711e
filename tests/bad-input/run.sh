#!/usr/bin/env bash
# Runs every scene in tests/bad-input/ through `shadowplay build` and checks its exit code and
# the first line of its error (the `# expect-exit:` and `# expect:` header lines; `MATCH re`
# takes an extended regular expression). Also checks that a failing build writes nothing and
# leaves an earlier good build's outputs untouched. Run from the repository root.
set -u
bin=${1:?usage: run.sh path/to/shadowplay}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
pass=0 fail=0
check() { if [ "$1" = ok ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $2"; fi; }

for scene in tests/bad-input/*.yaml; do
  want_code=$(sed -n 's/^# expect-exit: //p' "$scene")
  want=$(sed -n 's/^# expect: //p' "$scene")
  stderr=$("$bin" build "$scene" --out "$out" 2>&1 >/dev/null)
  code=$?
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

# Usage errors exit 2.
"$bin" build >/dev/null 2>&1; [ $? = 2 ] && check ok || check no "build without a scene should exit 2"
msg=$("$bin" build scenes/bridge.yaml --until rendr --out "$out" 2>&1); code=$?
[ $code = 2 ] && [[ "$msg" == *"unknown stage 'rendr'; did you mean 'render'?"* ]] && check ok ||
  check no "--until rendr: exit $code, '$msg'"

# A bad edit after a good build: refused, and the good outputs stay as they were.
cp scenes/terrain.yaml "$out/good.yaml"
sed -i 's|\.\./puppets|'"$PWD"'/puppets|' "$out/good.yaml"
"$bin" build "$out/good.yaml" --out "$out" --until parse >/dev/null 2>&1 || check no "good scene did not build"
before=$(sha256sum "$out/good/scene.json" "$out/good/.stamps/parse.json")
sed -i 's/  fps: 25/  fps: -3/' "$out/good.yaml"
"$bin" build "$out/good.yaml" --out "$out" --until parse >/dev/null 2>&1; code=$?
after=$(sha256sum "$out/good/scene.json" "$out/good/.stamps/parse.json")
[ $code = 1 ] && [ "$before" = "$after" ] && check ok || check no "bad edit: exit $code, outputs changed: $before vs $after"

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
