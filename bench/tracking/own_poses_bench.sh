#!/usr/bin/env bash
# Lintel's tracker inside `lintel map` (issue 13): fresh simulated walks (noise on, perfect
# labels) mapped on the tracker (`--track`, from the first true pose, so the map lies in the
# truth's world) and, for the office, on the true poses; `lintel eval` scores both. Two tables:
# the tracking of every walk (ATE, RPE, frames lost, relocalisations, re-initialisations, frames
# per second of the whole map run, the tracker's median ms per frame, the longest wait for a
# bundle adjustment), and the map on its own poses against the map on the true poses (door,
# passage and room F1).
# Usage: bench/tracking/own_poses_bench.sh [--lintel BIN] [--work DIR]
#        [--office-seeds "101 102 103"] [--apartment-seeds "101 102 103"] [--duration 60]
# A sequence or map already in WORK is reused (delete it to redo it), so the tables are cheap
# to print again.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
lintel="$here/build/lintel"
work="${TMPDIR:-/tmp}/lintel-own-poses"
office="101 102 103"
apartment="101 102 103"
duration=60
while [ $# -gt 0 ]; do
  case "$1" in
    --lintel) lintel=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --office-seeds) office=$2; shift 2 ;;
    --apartment-seeds) apartment=$2; shift 2 ;;
    --duration) duration=$2; shift 2 ;;
    *) echo "own_poses_bench: unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$work"
cd "$work"

map_and_eval() {  # sequence suffix [map options...]
  local n=$1 suffix=$2; shift 2
  if [ ! -f "$n.$suffix/metrics.json" ]; then
    "$lintel" map "$n" --out "$n.$suffix" -q --force "$@" >"$n.$suffix.txt" 2>"$n.$suffix.err"
    "$lintel" eval "$n.$suffix/scene_graph.json" "$n/ground_truth.json" --out "$n.$suffix/metrics.json" >"$n.$suffix.eval.txt"
  fi
}

runs=()
for preset in office apartment; do
  seeds=$office; [ "$preset" = apartment ] && seeds=$apartment
  for seed in $seeds; do
    n=$preset-$seed
    [ -f "$n/ground_truth.json" ] || "$lintel" simulate --preset "$preset" --seed "$seed" --duration "$duration" --out "$n" -q >"$n.simulate.txt"
    map_and_eval "$n" track --track
    [ "$preset" = office ] && map_and_eval "$n" gt
    runs+=("$n")
  done
done

python3 - "$work" "${runs[@]}" <<'PY'
import json, os, sys
work, runs = sys.argv[1], sys.argv[2:]
load = lambda *p: json.load(open(os.path.join(work, *p)))
f1 = lambda m, k: "n/a" if m[k]["f1"] is None else f"{m[k]['f1']:.3f}"

print("tracking inside lintel map --track (frames/s: the whole run, reading and mapping included)")
print(f"{'sequence':15} {'frames':>6} {'ATE m':>7} {'RPE m':>7} {'RPE deg':>7} {'lost':>4} {'reloc':>5} {'reinit':>6} "
      f"{'frames/s':>8} {'track ms':>8} {'BA wait max ms':>14}")
for n in runs:
    t, r = load(f"{n}.track", "metrics.json")["trajectory"], load(f"{n}.track", "report.json")
    k = r["tracking"]
    print(f"{n:15} {k['frames']:6d} {t['ate_rmse_m']:7.4f} {t['rpe_trans_m']:7.4f} {t['rpe_rot_deg']:7.3f} "
          f"{k['frames_lost']:4d} {k['relocalisations']:5d} {k['reinitialisations']:6d} "
          f"{r['frames'] / r['seconds']:8.1f} {k['ms']['per_frame_median']:8.1f} {k['ms']['ba_wait_max']:14.1f}")

gt_runs = [n for n in runs if os.path.exists(os.path.join(work, f"{n}.gt", "metrics.json"))]
if gt_runs:
    print()
    print("the map on its own poses (tracker) against the map on the true poses: F1")
    print(f"{'sequence':15} {'doors own':>9} {'doors true':>10} {'passages own':>12} {'passages true':>13} {'rooms own':>9} {'rooms true':>10}")
    for n in gt_runs:
        a, b = load(f"{n}.track", "metrics.json"), load(f"{n}.gt", "metrics.json")
        print(f"{n:15} {f1(a, 'doors'):>9} {f1(b, 'doors'):>10} {f1(a, 'passages'):>12} {f1(b, 'passages'):>13} "
              f"{f1(a, 'rooms'):>9} {f1(b, 'rooms'):>10}")
PY
