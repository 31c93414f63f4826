#!/usr/bin/env bash
# Runs every libFuzzer harness of fuzz/ for SECONDS (default 20) and prints a table: harness,
# executions, coverage (libFuzzer's cov: edges reached), corpus size and crashes. Builds the
# harnesses first (clang, ASan + UBSan) into BUILD_DIR (default build-fuzz). Each harness keeps
# its corpus in BUILD_DIR/fuzz-corpus/NAME (seeded from fuzz/seeds/NAME), so runs add up; what
# it finds goes to BUILD_DIR/fuzz-crashes/NAME/. Exit 1 when any harness found something new
# in this run, or did not run.
#   fuzz/run.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
build=${2:-build-fuzz}
harnesses=(fuzz_scene_graph_json fuzz_floorplan_json fuzz_ground_truth_json fuzz_tum_trajectory fuzz_tum_lists
           fuzz_camera_yaml fuzz_class_map fuzz_config_yaml fuzz_segmenter_yaml fuzz_ply fuzz_png)

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DLINTEL_FUZZ=ON -DLINTEL_BUILD_TESTS=OFF -DLINTEL_BUILD_BENCH=OFF -DLINTEL_BUILD_VIEWER=OFF >/dev/null
fi
cmake --build "$build" --target lintel_fuzzers -j "$(nproc)" >/dev/null

dictionary() {
  case $1 in
    *_json) echo fuzz/dict/json.dict ;;
    *_yaml | fuzz_class_map) echo fuzz/dict/yaml.dict ;;
    fuzz_tum_trajectory | fuzz_tum_lists) echo fuzz/dict/tum.dict ;;
    fuzz_ply) echo fuzz/dict/ply.dict ;;
    fuzz_png) echo fuzz/dict/png.dict ;;
  esac
}

found=0
stamp=$(mktemp)  # findings are the files newer than this: an old crash file is not a new finding
trap 'rm -f "$stamp"' EXIT
printf '| harness | seconds | executions | coverage | corpus | crashes |\n|---|---|---|---|---|---|\n'
for name in "${harnesses[@]}"; do
  corpus=$build/fuzz-corpus/$name
  crashes=$build/fuzz-crashes/$name
  mkdir -p "$corpus" "$crashes"
  cp -n fuzz/seeds/"$name"/* "$corpus"/ 2>/dev/null || true
  log=$build/fuzz-crashes/$name.log
  # -timeout: an input that takes 10 s is a hang; -rss_limit_mb: 2 GiB is a memory bug here.
  "$build/fuzz/$name" -max_total_time="$seconds" -dict="$(dictionary "$name")" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashes/" "$corpus" >"$log" 2>&1 || true
  executions=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  coverage=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
  corpus_size=$(find "$corpus" -type f | wc -l)
  n=$(find "$crashes" -type f -newer "$stamp" \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  [ "$n" -eq 0 ] || found=1
  # A harness that did not run (no binary, a bad option) is a failure, not a clean run.
  [ "${executions:-0}" -gt 0 ] || { echo "fuzz: $name did not run: $(tail -2 "$log")" >&2; found=1; }
  printf '| %s | %s | %s | %s | %s | %s |\n' "$name" "$seconds" "${executions:-0}" "${coverage:-0}" "$corpus_size" "$n"
done
[ "$found" -eq 0 ] || { echo "fuzz: crashes in $build/fuzz-crashes (the logs beside them say where)" >&2; exit 1; }
