#!/usr/bin/env bash
# Prints how fast the scene/puppet parser fuzzer runs, per seed and in all: each seed fuzzes a
# fresh copy of tests/fuzz/corpus for SECONDS (CI's share: 40), with CI's flags. A fuzzer's rate
# follows where its mutations lead, so one seed says little (the same binary varies by about
# ±20 % between seeds); judge a change by the minimum and median over several seeds, both
# binaries in one run (BIN=... for another build). "cov" is the edges the run covered as its
# binary counts them (our code only, tests/fuzz/coverage-ignorelist.txt). Needs build-fuzz
# (`make fuzz` makes it).
# Usage: tests/bench/fuzz_rate.sh [SEEDS (default 1 2 3 4 5 6)] ; env SECONDS_PER_SEED, BIN
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${BIN:-build-fuzz/parse_fuzzer}
seconds=${SECONDS_PER_SEED:-40}
seeds=${*:-1 2 3 4 5 6}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rates=()
printf '%-6s %10s %10s %8s\n' seed inputs inputs/s cov
for seed in $seeds; do
  rm -rf "$work/corpus"
  cp -r tests/fuzz/corpus "$work/corpus"
  log=$(SHADOWPLAY_SOURCE_DIR=$PWD "$bin" -seed="$seed" -max_total_time="$seconds" -max_len=16384 \
        -print_final_stats=1 "$work/corpus" 2>&1)
  runs=$(awk '/stat::number_of_executed_units/ {print $2}' <<<"$log")
  rate=$(awk '/stat::average_exec_per_sec/ {print $2}' <<<"$log")
  cov=$(grep -oE 'cov: [0-9]+' <<<"$log" | tail -1 | awk '{print $2}')
  printf '%-6s %10s %10s %8s\n' "$seed" "$runs" "$rate" "$cov"
  rates+=("$rate")
done
sorted=$(printf '%s\n' "${rates[@]}" | sort -n)
n=${#rates[@]}
printf 'inputs/s over %d seeds: min %s, median %s, max %s\n' "$n" "$(head -1 <<<"$sorted")" \
  "$(sed -n "$(( (n + 1) / 2 ))p" <<<"$sorted")" "$(tail -1 <<<"$sorted")"
