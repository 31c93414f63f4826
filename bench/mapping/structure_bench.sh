#!/usr/bin/env bash
# Structural-mapping accuracy over simulated seeds: simulate -> map -> eval, then one table.
# Usage: bench/mapping/structure_bench.sh [--lintel BIN] [--work DIR] [--keep] [--seeds "11 12 13 14 15"]
#        [--presets "office"] [--imperfect] [--single-room-seeds "11 12 13"]
# Noise is on; poses are ground truth; labels perfect unless --imperfect (also runs both).
# Sequences are deleted after mapping unless --keep (an office walk is about 1.8 GB).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
lintel="$here/build/lintel"
work="${TMPDIR:-/tmp}/lintel-structure-bench"
seeds="11 12 13 14 15"
single_seeds="11 12 13"
imperfect=0
keep=0
while [ $# -gt 0 ]; do
  case "$1" in
    --lintel) lintel=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --single-room-seeds) single_seeds=$2; shift 2 ;;
    --imperfect) imperfect=1; shift ;;
    --keep) keep=1; shift ;;
    *) echo "structure_bench: unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$work"

run() {  # preset seed label-mode
  local preset=$1 seed=$2 mode=$3 name="$1-$2-$3" flags=""
  [ "$mode" = imperfect ] && flags="--imperfect-labels"
  if [ ! -f "$work/$name/metrics.json" ]; then
    # A sequence already simulated (and kept) is mapped again rather than rendered again.
    if [ ! -f "$work/$name/seq/ground_truth.json" ]; then
      "$lintel" simulate --preset "$preset" --seed "$seed" --out "$work/$name/seq" -q $flags > "$work/$name.simulate.txt"
    fi
    "$lintel" map "$work/$name/seq" --out "$work/$name/map" -q > "$work/$name.map.txt"
    "$lintel" eval "$work/$name/map/scene_graph.json" "$work/$name/seq/ground_truth.json" --out "$work/$name/metrics.json" > /dev/null
    cp "$work/$name/seq/ground_truth.json" "$work/$name/ground_truth.json"
    cp "$work/$name/map/report.json" "$work/$name/report.json"
    [ "$keep" = 1 ] || rm -rf "$work/$name/seq"
  fi
  echo "$name"
}

runs=()
for s in $seeds; do runs+=("$(run office "$s" perfect)"); done
for s in $single_seeds; do runs+=("$(run single-room "$s" perfect)"); done
if [ "$imperfect" = 1 ]; then for s in $seeds; do runs+=("$(run office "$s" imperfect)"); done; fi

python3 - "$work" "${runs[@]}" <<'PY'
import json, statistics, sys
work, runs = sys.argv[1], sys.argv[2:]
rows = []
# metrics.json holds null for a metric with nothing to measure (docs/evaluation.md): print n/a,
# and leave it out of means and medians.
def fmt(v, width):
    return f"{'n/a':>{width}}" if v is None else f"{v:{width}.3f}"
def measured(values):
    return [v for v in values if v is not None]
def mean(values):
    v = measured(values)
    return statistics.mean(v) if v else None
def median(values):
    v = measured(values)
    return statistics.median(v) if v else None
print(f"{'run':28} {'wall P':>7} {'wall R':>7} {'wall F1':>7} {'door P':>7} {'door R':>7} {'door F1':>7} {'state':>6} {'c err':>6} {'w err':>6} {'h err':>6} {'doors':>5} {'kf ms':>6} {'p99':>6}")
for r in runs:
    m = json.load(open(f"{work}/{r}/metrics.json")); rep = json.load(open(f"{work}/{r}/report.json"))
    w, d = m["walls"], m["doors"]; t = rep["per_keyframe"]["total"]
    rows.append((r, w, d, t))
    print(f"{r:28} {fmt(w['precision'], 7)} {fmt(w['recall'], 7)} {fmt(w['f1'], 7)} {fmt(d['precision'], 7)} {fmt(d['recall'], 7)} {fmt(d['f1'], 7)} "
          f"{fmt(d['state_accuracy'], 6)} {fmt(d['centroid_error_median_m'], 6)} {fmt(d['width_error_median_m'], 6)} {fmt(d['height_error_median_m'], 6)} "
          f"{d['true_positives'] + d['false_positives']:5d} {t['median_ms']:6.1f} {t['p99_ms']:6.1f}")
def pooled(group):
    sel = [x for x in rows if group in x[0]]
    if not sel: return
    tp = sum(x[1]["true_positives"] for x in sel); fp = sum(x[1]["false_positives"] for x in sel); fn = sum(x[1]["false_negatives"] for x in sel)
    dtp = sum(x[2]["true_positives"] for x in sel); dfp = sum(x[2]["false_positives"] for x in sel); dfn = sum(x[2]["false_negatives"] for x in sel)
    f1 = lambda tp, fp, fn: 2 * tp / (2 * tp + fp + fn) if tp + fp + fn else None
    med = lambda k: median(x[2][k] for x in sel)
    print(f"{'mean F1 ' + group:28} walls F1 {fmt(mean(x[1]['f1'] for x in sel), 0)} (pooled {fmt(f1(tp, fp, fn), 0)}), "
          f"doors F1 {fmt(mean(x[2]['f1'] for x in sel), 0)} (pooled {fmt(f1(dtp, dfp, dfn), 0)}), "
          f"state {fmt(mean(x[2]['state_accuracy'] for x in sel), 0)}, medians of medians: centroid {fmt(med('centroid_error_median_m'), 0)} "
          f"width {fmt(med('width_error_median_m'), 0)} height {fmt(med('height_error_median_m'), 0)}")
for g in ("office-", "-perfect", "-imperfect", "single-room"):
    pooled(g)
PY
