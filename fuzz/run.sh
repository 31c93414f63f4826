#!/usr/bin/env bash
# Runs every libFuzzer harness of fuzz/ for SECONDS (default 20) and prints a table: harness,
# executions, coverage (libFuzzer's cov: edges reached), corpus size and crashes. Builds the
# harnesses first (clang, ASan + UBSan) into BUILD_DIR (default build-fuzz). Each harness keeps
# its corpus in BUILD_DIR/fuzz-corpus/NAME (seeded from fuzz/seeds/NAME), so runs add up; what
# it finds goes to BUILD_DIR/fuzz-crashes/NAME/. Exit 1 when any harness found something new
# in this run, or did not run. Harnesses run side by side, one per core (FUZZ_JOBS=N to change).
#   fuzz/run.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
build=${2:-build-fuzz}
harnesses=(fuzz_scene_graph_json fuzz_floorplan_json fuzz_ground_truth_json fuzz_tum_trajectory fuzz_tum_lists
           fuzz_associations fuzz_matrix_files fuzz_camera_yaml fuzz_class_map fuzz_config_yaml
           fuzz_segmenter_yaml fuzz_ply fuzz_png fuzz_alignment_json fuzz_ifc)

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DLINTEL_FUZZ=ON -DLINTEL_BUILD_TESTS=OFF -DLINTEL_BUILD_BENCH=OFF -DLINTEL_BUILD_VIEWER=OFF >/dev/null
fi
cmake --build "$build" --target lintel_fuzzers -j "$(nproc)" >/dev/null

dictionary() {
  case $1 in
    *_json) echo fuzz/dict/json.dict ;;
    *_yaml | fuzz_class_map) echo fuzz/dict/yaml.dict ;;
    fuzz_tum_trajectory | fuzz_tum_lists | fuzz_associations | fuzz_matrix_files) echo fuzz/dict/tum.dict ;;
    fuzz_ifc) echo fuzz/dict/ifc.dict ;;
    fuzz_ply) echo fuzz/dict/ply.dict ;;
    fuzz_png) echo fuzz/dict/png.dict ;;
  esac
}

stamp=$(mktemp)  # findings are the files newer than this: an old crash file is not a new finding
trap 'rm -f "$stamp"' EXIT

# One harness for $seconds; its table row goes to BUILD_DIR/fuzz-crashes/NAME.row, and
# NAME.failed marks a crash found in this run or a harness that did not run.
fuzz_one() {
  local name=$1 corpus=$build/fuzz-corpus/$1 crashes=$build/fuzz-crashes/$1
  local log=$build/fuzz-crashes/$1.log
  mkdir -p "$corpus" "$crashes"
  rm -f "$crashes.failed" "$crashes.row"
  cp -n fuzz/seeds/"$name"/* "$corpus"/ 2>/dev/null || true
  # -timeout: an input that takes 10 s is a hang; -rss_limit_mb: 2 GiB is a memory bug here.
  # fuzz/lsan.supp: leaks inside third-party libraries (IfcPlusPlus), each documented there.
  LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}" "$build/fuzz/$name" -max_total_time="$seconds" -dict="$(dictionary "$name")" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashes/" "$corpus" >"$log" 2>&1 || true
  local executions coverage corpus_size n
  executions=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  coverage=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo 0)
  corpus_size=$(find "$corpus" -type f | wc -l)
  n=$(find "$crashes" -type f -newer "$stamp" \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  [ "$n" -eq 0 ] || touch "$crashes.failed"
  # A harness that did not run (no binary, a bad option) is a failure, not a clean run.
  if [ "${executions:-0}" -eq 0 ]; then
    echo "fuzz: $name did not run: $(tail -2 "$log")" >&2
    touch "$crashes.failed"
  fi
  printf '| %s | %s | %s | %s | %s | %s |\n' "$name" "$seconds" "${executions:-0}" "${coverage:-0}" \
    "$corpus_size" "$n" >"$crashes.row"
}

# As many harnesses at a time as there are cores (FUZZ_JOBS to change it): each is one process.
jobs_max=${FUZZ_JOBS:-$(nproc)}
[ "$jobs_max" -ge 1 ] 2>/dev/null || jobs_max=1
for name in "${harnesses[@]}"; do
  fuzz_one "$name" &
  while [ "$(jobs -rp | wc -l)" -ge "$jobs_max" ]; do wait -n || true; done
done
wait

found=0
printf '| harness | seconds | executions | coverage | corpus | crashes |\n|---|---|---|---|---|---|\n'
for name in "${harnesses[@]}"; do
  # No row: the harness's run died before it could say how it went.
  cat "$build/fuzz-crashes/$name.row" 2>/dev/null || { echo "| $name | did not report |"; found=1; }
  [ ! -e "$build/fuzz-crashes/$name.failed" ] || found=1
done
[ "$found" -eq 0 ] || { echo "fuzz: crashes in $build/fuzz-crashes (the logs beside them say where)" >&2; exit 1; }
