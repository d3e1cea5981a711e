#!/usr/bin/env bash
# Cold-build benchmark (issue 18: "a cold build of the bridge faster than the film's own
# 10 s"). Builds a scene from nothing RUNS times into fresh folders and prints, per run and as
# medians: the wall time, the CPU time (user + system, every thread), the CPU floor on this
# machine's cores (CPU / cores: no schedule of the same work can end sooner) and each stage's
# seconds from build.log. With a second binary the two alternate run by run, so a machine that
# speeds up or slows down during the benchmark affects both sides alike, and the ratio of their
# medians is printed. Each run also says how much CPU time the hypervisor took away from this
# machine meanwhile ("stolen"), which explains runs that are slow for no reason of their own.
# Nothing here asserts a time: it prints figures.
#
#   tests/bench/cold_build.sh BIN [SCENE] [RUNS] [BASELINE_BIN]
#   e.g. tests/bench/cold_build.sh build/shadowplay scenes/bridge.yaml 4 /tmp/old/shadowplay
# (a binary copied elsewhere needs its libsp_*.so beside it.)
set -euo pipefail
bin=${1:?usage: cold_build.sh BIN [SCENE] [RUNS] [BASELINE_BIN]}
scene=${2:-scenes/bridge.yaml}
runs=${3:-3}
baseline=${4:-}
stem=$(basename "$scene" .yaml)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cores=$(nproc)
sides=(new)
[ -n "$baseline" ] && sides+=(baseline)

# CPU time the hypervisor gave to other machines, all cores summed (/proc/stat's steal column):
# a run that lost some is slower for reasons outside the build.
steal() { awk '$1 == "cpu" { print $9 }' /proc/stat; }

echo "cold_build: $scene, $runs run(s) per side, $cores cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
for run in $(seq 1 "$runs"); do
  for side in "${sides[@]}"; do
    exe=$bin
    [ "$side" = baseline ] && exe=$baseline
    out="$work/$side-$run"
    steal0=$(steal)
    /usr/bin/time -f "%e %U %S" -o "$work/time" "$exe" build "$scene" --out "$out" >/dev/null 2>&1 ||
      { echo "cold_build: $exe failed on $scene"; exit 1; }
    stolen=$(awk -v a="$steal0" -v b="$(steal)" -v hz="$(getconf CLK_TCK)" 'BEGIN { printf "%.2f", (b - a) / hz }')
    read -r wall user sys <"$work/time"
    stages=$(awk -F'\t' '$2 == "ran" { printf "%s %.2f  ", $1, $3 }' "$out/$stem/build.log")
    echo "$side $run $wall $user $sys" >>"$work/rows"
    awk -v side="$side" -v run="$run" -v wall="$wall" -v cpu="$(awk "BEGIN { print $user + $sys }")" \
      -v cores="$cores" -v stages="$stages" -v stolen="$stolen" \
      'BEGIN { printf "  %-8s run %d: wall %6.2f s, CPU %6.2f s (floor %5.2f s), stolen %5.2f s | %s\n", side, run, wall, cpu, cpu / cores, stolen, stages }'
  done
done
film=$(python3 -c "
import json; f = json.load(open('$work/new-1/$stem/frames.json')); print('%.2f' % (len(f['files']) / f['fps']))")
python3 - "$work/rows" "$cores" "$film" <<'PY'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]
cores, film = int(sys.argv[2]), float(sys.argv[3])
medians = {}
for side in ("new", "baseline"):
    mine = [r for r in rows if r[0] == side]
    if not mine:
        continue
    wall = statistics.median(float(r[2]) for r in mine)
    cpu = statistics.median(float(r[3]) + float(r[4]) for r in mine)
    medians[side] = wall
    print(f"  {side:<8} median: wall {wall:6.2f} s, CPU {cpu:6.2f} s (floor {cpu / cores:5.2f} s); "
          f"the film lasts {film:.2f} s: wall / film {wall / film:.2f}")
if len(medians) == 2:
    print(f"  new / baseline wall: {medians['new'] / medians['baseline']:.3f}")
PY
