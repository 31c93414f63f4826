#!/usr/bin/env bash
# Passage accuracy over simulated seeds: simulate -> map (with --ablation) -> eval, then a table
# per run, pooled figures per group, and the ablation of the strategies (docs/passages.md).
# Usage: bench/passages/passage_bench.sh [--lintel BIN] [--work DIR] [--keep]
#        [--office-seeds "16 17 18 19 20"] [--apartment-seeds "16 17 18"]
#        [--single-room-seeds "16 17 18"] [--imperfect] [--eval-only]
# --eval-only scores the maps already in WORK again (after a change to lintel eval).
# Noise is on; poses are ground truth; labels perfect, and with --imperfect also the office
# seeds with the segmentation-imperfection model at its default strength. Sequences are deleted
# after mapping unless --keep; a sequence already in WORK/NAME/seq is mapped, not re-simulated.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
lintel="$here/build/lintel"
work="${TMPDIR:-/tmp}/lintel-bench"
office="16 17 18 19 20"
apartment="16 17 18"
single="16 17 18"
imperfect=0
keep=0
eval_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --lintel) lintel=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --office-seeds) office=$2; shift 2 ;;
    --apartment-seeds) apartment=$2; shift 2 ;;
    --single-room-seeds) single=$2; shift 2 ;;
    --imperfect) imperfect=1; shift ;;
    --keep) keep=1; shift ;;
    --eval-only) eval_only=1; shift ;;
    *) echo "passage_bench: unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$work"

run() {  # preset seed label-mode
  local preset=$1 seed=$2 mode=$3 name="$1-$2-$3" flags=""
  [ "$mode" = imperfect ] && flags="--imperfect-labels"
  local dir="$work/$name"
  if [ ! -f "$dir/seq/ground_truth.json" ] && [ ! -f "$dir/ground_truth.json" ]; then
    "$lintel" simulate --preset "$preset" --seed "$seed" --out "$dir/seq" -q $flags > "$work/$name.simulate.txt"
  fi
  [ -f "$dir/seq/ground_truth.json" ] && cp "$dir/seq/ground_truth.json" "$dir/ground_truth.json"
  if [ -d "$dir/seq" ] && [ "$eval_only" = 0 ]; then
    "$lintel" map "$dir/seq" --out "$dir/map" --ablation -q > "$work/$name.map.txt"
  fi
  "$lintel" eval "$dir/map/scene_graph.json" "$dir/ground_truth.json" --out "$dir/metrics.json" > /dev/null
  for v in doors_only traversals_only openings_only traversals_openings; do
    "$lintel" eval "$dir/map/ablation/scene_graph.$v.json" "$dir/ground_truth.json" --out "$dir/metrics.$v.json" > /dev/null
  done
  [ "$keep" = 1 ] || rm -rf "$dir/seq"
  echo "$name"
}

runs=()
for s in $office; do runs+=("$(run office "$s" perfect)"); done
for s in $apartment; do runs+=("$(run apartment "$s" perfect)"); done
for s in $single; do runs+=("$(run single-room "$s" perfect)"); done
if [ "$imperfect" = 1 ]; then for s in $office; do runs+=("$(run office "$s" imperfect)"); done; fi

python3 - "$work" "${runs[@]}" <<'PY'
import json, statistics, sys
work, runs = sys.argv[1], sys.argv[2:]

# metrics.json holds null for a metric with nothing to measure (docs/evaluation.md): n/a here.
def fmt(v, width, digits=3):
    return f"{'n/a':>{width}}" if v is None else f"{v:{width}.{digits}f}"

def load(run, variant=""):
    return json.load(open(f"{work}/{run}/metrics{'.' + variant if variant else ''}.json"))

print(f"{'run':26} {'P':>6} {'R':>6} {'F1':>6} {'R trav':>6} {'R untr':>6} {'trav acc':>8} {'c err':>6} {'w err':>6} {'w II':>6} {'found':>5} {'gt':>4} {'distr':>5} {'false':>5} {'doorF1':>6} {'wallF1':>6} {'kf ms':>6} {'pass ms':>7}")
for r in runs:
    m = load(r); p, d = m["passages"], m["distractors"]
    rep = json.load(open(f"{work}/{r}/map/report.json"))["per_keyframe"]
    print(f"{r:26} {fmt(p['precision'], 6, 3)} {fmt(p['recall'], 6, 3)} {fmt(p['f1'], 6, 3)} {fmt(p['recall_traversed'], 6, 3)} {fmt(p['recall_observed_untraversed'], 6, 3)} "
          f"{fmt(p['traversable_accuracy'], 8, 3)} {fmt(p['centroid_error_median_m'], 6, 3)} {fmt(p['width_error_median_m'], 6, 3)} {fmt(p['width_error_median_opening_m'], 6, 3)} "
          f"{p['true_positives'] + p['false_positives']:5d} {p['ground_truth_observed']:4d} {d['count']:5d} {d['false_passages']:5d} "
          f"{fmt(m['doors']['f1'], 6, 3)} {fmt(m['walls']['f1'], 6, 3)} {rep['total']['median_ms']:6.1f} {rep['passages']['median_ms']:7.2f}")

def pooled(group, variant=""):
    sel = [r for r in runs if group(r)]
    if not sel: return None
    tp = fp = fn = ct = ft = cu = fu = 0; acc = []; cerr = []; werr = []; w2 = []; dc = df = 0; kk = kc = 0
    for r in sel:
        m = load(r, variant); p, d = m["passages"], m["distractors"]
        tp += p["true_positives"]; fp += p["false_positives"]; fn += p["false_negatives"]
        ct += p["ground_truth_crossed"]; ft += p["found_crossed"]; cu += p["ground_truth_uncrossed"]; fu += p["found_uncrossed"]
        if p["true_positives"]:
            acc.append((p["traversable_accuracy"], p["true_positives"])); cerr.append(p["centroid_error_median_m"]); werr.append(p["width_error_median_m"])
        if p["matched_with_opening"]: w2.append(p["width_error_median_opening_m"])
        dc += d["count"]; df += d["false_passages"]
        kk += p.get("kind_known", 0); kc += (p.get("kind_accuracy") or 0) * p.get("kind_known", 0)
    nan = float("nan")  # nothing to measure, as null in metrics.json
    P = tp / (tp + fp) if tp + fp else nan; R = tp / (tp + fn) if tp + fn else nan
    F = 2 * tp / (2 * tp + fp + fn) if tp + fp + fn else nan
    ta = sum(a * n for a, n in acc) / sum(n for _, n in acc) if acc else float("nan")
    med = lambda v: statistics.median(v) if v else float("nan")
    return dict(n=len(sel), P=P, R=R, F=F, Rt=ft / ct if ct else nan, Ru=fu / cu if cu else nan, ta=ta, c=med(cerr), w=med(werr),
                w2=med(w2), dc=dc, df=df, found=tp + fp, kind=kc / kk if kk else float("nan"), kk=kk)

groups = [("office perfect", lambda r: r.startswith("office-") and r.endswith("-perfect")),
          ("apartment perfect", lambda r: r.startswith("apartment-")),
          ("office+apartment", lambda r: (r.startswith("office-") or r.startswith("apartment-")) and r.endswith("-perfect")),
          ("single-room", lambda r: r.startswith("single-room-")),
          ("office imperfect", lambda r: r.endswith("-imperfect"))]
print()
print("pooled over runs (errors: median of per-run medians)")
print(f"{'group':22} {'runs':>4} {'P':>6} {'R':>6} {'F1':>6} {'R trav':>6} {'R untr':>6} {'trav acc':>8} {'c err':>6} {'w err':>6} {'w II':>6} {'distr':>5} {'false':>5} {'passages':>8} {'kind acc':>8}")
for name, g in groups:
    s = pooled(g)
    if s: print(f"{name:22} {s['n']:4d} {s['P']:6.3f} {s['R']:6.3f} {s['F']:6.3f} {s['Rt']:6.3f} {s['Ru']:6.3f} {s['ta']:8.3f} {s['c']:6.3f} {s['w']:6.3f} {s['w2']:6.3f} {s['dc']:5d} {s['df']:5d} {s['found']:8d} {s['kind']:8.3f}")
print()
print("rooms and connectivity (issue 6)")
print(f"{'run':26} {'room P':>6} {'room R':>6} {'room F1':>7} {'IoU':>5} {'edge P':>6} {'edge R':>6} {'edge F1':>7} {'exact':>5} {'rooms':>5} {'gt':>3} {'room ms':>7}")
room_rows = []
for r in runs:
    m = load(r); ro, c = m.get("rooms"), m.get("connectivity")
    if ro is None: continue
    rep = json.load(open(f"{work}/{r}/map/report.json"))
    ef = c["edge_f1"]
    room_rows.append((r, ro, c))
    print(f"{r:26} {fmt(ro['precision'], 6, 3)} {fmt(ro['recall'], 6, 3)} {fmt(ro['f1'], 7, 3)} {fmt(ro['iou_median'], 5, 2)} {fmt(c['edge_precision'], 6, 3)} {fmt(c['edge_recall'], 6, 3)} {fmt(ef, 7, 3)} {str(c['exact']):>5} "
          f"{ro['true_positives'] + ro['false_positives']:5d} {ro['ground_truth_observed']:3d} {rep.get('rooms_ms', float('nan')):7.1f}")
for name, g in groups[:3] + groups[4:]:
    sel = [x for x in room_rows if g(x[0])]
    if not sel: continue
    tp = sum(x[1]["true_positives"] for x in sel); fp = sum(x[1]["false_positives"] for x in sel); fn = sum(x[1]["false_negatives"] for x in sel)
    etp = sum(x[2]["edge_true_positives"] for x in sel); efp = sum(x[2]["edge_false_positives"] for x in sel); efn = sum(x[2]["edge_false_negatives"] for x in sel)
    f1 = lambda a, b, c: 2 * a / (2 * a + b + c) if a + b + c else float("nan")
    print(f"{name:26} pooled room F1 {f1(tp, fp, fn):.3f} (tp {tp} fp {fp} fn {fn}), edge F1 {f1(etp, efp, efn):.3f} (tp {etp} fp {efp} fn {efn}), exact {sum(x[2]['exact'] for x in sel)}/{len(sel)}")
print()
print("routes between observed rooms the truth connects (issue 6: all found, length within 20 %)")
print(f"{'group':26} {'pairs':>5} {'found':>5} {'<=20%':>5} {'median ratio':>12} {'worst err':>9}")
for name, g in groups[:3] + groups[4:]:
    sel = [load(r)["routes"] for r in runs if g(r) and "routes" in load(r)]
    if not sel: continue
    medians = [x["length_ratio_median"] for x in sel if x["found"]]
    worst = max((x["length_ratio_max_error"] for x in sel if x["found"]), default=float("nan"))
    print(f"{name:26} {sum(x['pairs'] for x in sel):5d} {sum(x['found'] for x in sel):5d} {sum(x['within_20_percent'] for x in sel):5d} "
          f"{statistics.median(medians) if medians else float('nan'):12.3f} {worst:9.3f}")
print()
print("ablation over office+apartment, perfect labels: which evidence the passages may come from")
print(f"{'strategies':32} {'P':>6} {'R':>6} {'F1':>6} {'R trav':>6} {'R untr':>6} {'trav acc':>8} {'c err':>6} {'w err':>6} {'false':>5}")
g = groups[2][1]
for label, variant in [("doors only", "doors_only"), ("I: traversals only", "traversals_only"),
                       ("II: openings only", "openings_only"), ("I + II", "traversals_openings"), ("I + II + doors (Lintel)", "")]:
    s = pooled(g, variant)
    if s: print(f"{label:32} {s['P']:6.3f} {s['R']:6.3f} {s['F']:6.3f} {s['Rt']:6.3f} {s['Ru']:6.3f} {s['ta']:8.3f} {s['c']:6.3f} {s['w']:6.3f} {s['df']:5d}")
PY
