#!/usr/bin/env bash
# Tracking side by side (issue 13): frame-to-frame odometry of the peers (and Lintel's tracker
# when lintel_bench_odometry is built with it) on fresh simulated office and apartment walks and
# on the real clips of ../shared/data, scored with `lintel eval-trajectory` (ATE after a rigid
# alignment, RPE over 1 s; docs/evaluation.md). One table: sequence, method, frames, ATE, RPE,
# ms per pair, failed pairs; then, when a method ran on a prefix only, every method on that
# prefix, so that rows compare like with like.
# With Lintel's tracker: configure with -DLINTEL_BENCH_WITH_TRACKER=ON and add `lintel` to
# --methods (on 7-Scenes it runs with tracking.colour_registered false).
# Usage: bench/tracking/tracking_bench.sh [--lintel BIN] [--odometry BIN] [--work DIR] [--keep]
#        [--office-seeds "41 42 43"] [--apartment-seeds "41 42 43"] [--duration 60]
#        [--methods "opencv-rgbd opencv-rgbd-icp open3d-hybrid"] [--max-frames N]
#        [--open3d-max-frames 300] [--data DIR] [--no-real] [--no-sim] [--rerun]
# Simulated walks: noise on, ground-truth poses as the reference. A sequence already in
# WORK/NAME/seq is reused; sequences are deleted after the run unless --keep. A method's
# trajectory already in WORK/NAME/odometry, run with the same frame limit, is reused unless
# --rerun (so the table is cheap to print again). --max-frames N caps every method to the first
# N frames; --open3d-max-frames caps Open3D alone (about 0.5 s per pair single-threaded; 0 = all).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
lintel="$here/build/lintel"
odometry="$here/build/bench/lintel_bench_odometry"
work="${TMPDIR:-/tmp}/lintel-tracking-bench"
data="$here/../shared/data"
office="41 42 43"
apartment="41 42 43"
duration=60
methods="opencv-rgbd opencv-rgbd-icp open3d-hybrid"
max_frames=0
open3d_max=300
keep=0
real=1
sim=1
rerun=0
while [ $# -gt 0 ]; do
  case "$1" in
    --lintel) lintel=$2; shift 2 ;;
    --odometry) odometry=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --data) data=$2; shift 2 ;;
    --office-seeds) office=$2; shift 2 ;;
    --apartment-seeds) apartment=$2; shift 2 ;;
    --duration) duration=$2; shift 2 ;;
    --methods) methods=$2; shift 2 ;;
    --max-frames) max_frames=$2; shift 2 ;;
    --open3d-max-frames) open3d_max=$2; shift 2 ;;
    --keep) keep=1; shift ;;
    --no-real) real=0; shift ;;
    --no-sim) sim=0; shift ;;
    --rerun) rerun=1; shift ;;
    *) echo "tracking_bench: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$odometry" ] || { echo "tracking_bench: $odometry not found (build the benchmarks: scripts/setup --bench)" >&2; exit 1; }
mkdir -p "$work"
export OMP_NUM_THREADS=1  # the program pins every library to one thread; this too, for Open3D

# The frame limit of one method: the smaller non-zero of --max-frames and its own cap.
limit_of() {
  local m=$1 cap=0
  [ "$m" = open3d-hybrid ] && cap=$open3d_max
  if [ "$max_frames" -gt 0 ] && { [ "$cap" -eq 0 ] || [ "$max_frames" -lt "$cap" ]; }; then cap=$max_frames; fi
  echo "$cap"
}

# Runs the methods whose trajectory is missing (or run with another limit) on one dataset.
odometry_on() {  # name dataset-dir
  local name=$1 dataset=$2 out="$work/$1/odometry" todo=""
  mkdir -p "$out"
  for m in $methods; do
    local lim; lim=$(limit_of "$m")
    if [ "$rerun" = 0 ] && [ -f "$out/$m.json" ] && \
       python3 -c "import json,sys; sys.exit(json.load(open('$out/$m.json')).get('max_frames') != $lim)"; then
      continue
    fi
    todo="$todo${todo:+,}$m$([ "$lim" -gt 0 ] && echo ":$lim")"
  done
  if [ -n "$todo" ]; then
    # 7-Scenes' colour is not registered to its depth: Lintel's tracker must know (the peers
    # have no such option).
    local config=()
    case "$name" in 7scenes*) printf 'tracking:\n  colour_registered: false\n' >"$work/7scenes.yaml"; config=(--config "$work/7scenes.yaml") ;; esac
    "$odometry" "$dataset" --out "$out" --methods "$todo" "${config[@]}" > "$work/$name.odometry.txt"
  fi
  for m in $methods; do
    "$lintel" eval-trajectory "$out/$m.txt" "$out/reference.txt" --json > "$out/$m.eval.json"
  done
  echo "$name"
}

sim_run() {  # preset seed
  local name="$1-$2" dir="$work/$1-$2"
  if [ ! -f "$dir/seq/groundtruth.txt" ] && [ ! -f "$dir/odometry/reference.txt" ]; then
    "$lintel" simulate --preset "$1" --seed "$2" --duration "$duration" --out "$dir/seq" -q > "$work/$name.simulate.txt"
  fi
  if [ -d "$dir/seq" ]; then
    odometry_on "$name" "$dir/seq"
  else  # sequence deleted after an earlier run: only the kept trajectories can be re-scored
    for m in $methods; do
      [ -f "$dir/odometry/$m.txt" ] || { echo "tracking_bench: $dir/seq is gone and $m has no trajectory; delete $dir" >&2; exit 1; }
      "$lintel" eval-trajectory "$dir/odometry/$m.txt" "$dir/odometry/reference.txt" --json > "$dir/odometry/$m.eval.json"
    done
    echo "$name"
  fi
  [ "$keep" = 1 ] || rm -rf "$dir/seq"
}

runs=()
if [ "$sim" = 1 ]; then
  for s in $office; do runs+=("$(sim_run office "$s")"); done
  for s in $apartment; do runs+=("$(sim_run apartment "$s")"); done
fi
if [ "$real" = 1 ]; then
  for clip in 7scenes_redkitchen_50 sun3d_studyroom_3dmatch/fragment-1-rgbd-frames sun3d_studyroom_3dmatch/fragment-2-rgbd-frames; do
    if [ -d "$data/$clip" ]; then
      runs+=("$(odometry_on "$(echo "$clip" | sed 's|sun3d_studyroom_3dmatch/|sun3d-|; s|-rgbd-frames||')" "$data/$clip")")
    else
      echo "tracking_bench: $data/$clip not present, skipped" >&2
    fi
  done
fi

python3 - "$work" "$lintel" "$methods" "${runs[@]}" <<'PY'
import json, os, statistics, subprocess, sys
work, lintel, methods, runs = sys.argv[1], sys.argv[2], sys.argv[3].split(), sys.argv[4:]

def load(run, method):
    d = f"{work}/{run}/odometry"
    return json.load(open(f"{d}/{method}.json")), json.load(open(f"{d}/{method}.eval.json"))

# Columns: (header, width, format of a row dict). Later columns (map figures on each
# trajectory, structural factors, loop closure) are one more entry each.
columns = [
    ("sequence", 22, lambda r: f"{r['run']:22}"),
    ("method", 16, lambda r: f"{r['method']:16}"),
    ("frames", 11, lambda r: f"{r['frames']:>11}"),
    ("ATE RMSE m", 10, lambda r: f"{r['ate']:10.4f}"),
    ("RPE m", 7, lambda r: f"{r['rpe_t']:7.4f}"),
    ("RPE deg", 7, lambda r: f"{r['rpe_r']:7.3f}"),
    ("ms/pair", 7, lambda r: f"{r['cpu_ms']:7.1f}"),
    ("wall ms", 7, lambda r: f"{r['ms']:7.1f}"),
    ("failed", 6, lambda r: f"{r['failed']:6d}"),
]

def row(run, method, summary, ev, frames_label=None):
    n, total = summary["frames"], summary["dataset_frames"]
    label = frames_label or (f"{n}/{total}*" if n < total else f"{n}")
    return dict(run=run, method=method, frames=label, ate=ev["ate_rmse_m"], rpe_t=ev["rpe_trans_m"],
                rpe_r=ev["rpe_rot_deg"], cpu_ms=summary["cpu_ms_per_pair_median"],
                ms=summary["ms_per_pair_median"], failed=summary["failed_pairs"])

def show(rows):
    print(" ".join(f"{h:>{w}}" if i > 1 else f"{h:{w}}" for i, (h, w, _) in enumerate(columns)))
    for r in rows:
        print(" ".join(f(r) for _, _, f in columns))

rows, prefixed = [], []
for run in runs:
    for m in methods:
        s, ev = load(run, m)
        rows.append(row(run, m, s, ev))
        if s["frames"] < s["dataset_frames"]:
            prefixed.append((run, s["frames"]))
print("chained frame to frame from the first reference pose; ATE after a rigid alignment, RPE over 1 s")
print("(docs/evaluation.md); ms/pair: median CPU time of the method's thread, wall ms: median wall time")
print("per pair; failed: pairs the method reported as failed (pose held). * = a prefix of the sequence only")
show(rows)

# Every method on the same prefix as the one that ran on a prefix only (chained odometry's first
# N poses do not depend on what comes after, so a longer run's first N poses are that prefix).
if prefixed:
    print()
    print("on the same prefix (the first N frames of each sequence where a method ran on a prefix)")
    prefix_rows = []
    for run, n in sorted(set(prefixed)):
        d = f"{work}/{run}/odometry"
        for m in methods:
            s, _ = load(run, m)
            lines = [l for l in open(f"{d}/{m}.txt") if not l.startswith("#")][:n]
            cut = f"{d}/{m}.first{n}.txt"
            open(cut, "w").write("".join(lines))
            ev = json.loads(subprocess.run([lintel, "eval-trajectory", cut, f"{d}/reference.txt", "--json"],
                                           check=True, capture_output=True, text=True).stdout)
            prefix_rows.append(row(run, m, s, ev, f"{min(n, s['frames'])}/{s['dataset_frames']}"))
    show(prefix_rows)

# Medians over the seeds of each preset, full-length rows only.
groups = {}
for r in rows:
    preset = r["run"].rsplit("-", 1)[0] if r["run"].split("-")[0] in ("office", "apartment") else None
    if preset and "*" not in r["frames"]:
        groups.setdefault((preset, r["method"]), []).append(r)
if groups:
    print()
    print("median over seeds (full-length runs only)")
    print(f"{'preset':10} {'method':16} {'runs':>4} {'ATE RMSE m':>10} {'RPE m':>7} {'RPE deg':>7} {'ms/pair':>7}")
    for (preset, m), rs in groups.items():
        med = lambda k: statistics.median(x[k] for x in rs)
        print(f"{preset:10} {m:16} {len(rs):4d} {med('ate'):10.4f} {med('rpe_t'):7.4f} {med('rpe_r'):7.3f} {med('cpu_ms'):7.1f}")
PY
