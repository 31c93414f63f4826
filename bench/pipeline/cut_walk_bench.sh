#!/usr/bin/env bash
# Rooms, doors and passages on partial walks, which users make: every preset and seed simulated
# for each duration (the walk cut after that many seconds), mapped, scored, and printed as one
# row per walk (rooms F1, doors F1, passages F1), pooled rows per preset and duration, and the
# open doors' width and height errors. With --baseline BIN the same sequences are also mapped by
# BIN and every figure is printed before -> after (docs/benchmarks.md, "Cut walks").
# Usage: bench/pipeline/cut_walk_bench.sh [--lintel BIN] [--baseline BIN] [--work DIR]
#        [--presets "office apartment single-room"] [--seeds "201 202 203"]
#        [--durations "10 30 60"] [--slim] [--keep] [--reuse-maps] [--eval-only]
# Sequences go to WORK/seq/PRESET-SEED-DURATION (one already there is mapped, not simulated
# again), their ground truth to WORK/gt/NAME.json, maps to WORK/maps/{after,before}/NAME. --slim hard-links every colour frame of a new
# sequence to its first (mapping reads colour images but never uses them; a 60 s walk then
# takes 0.4 GB instead of 1.3 GB). Sequences are deleted after mapping unless --keep.
# --reuse-maps maps only the walks without a map in WORK (a baseline mapped before, say);
# --eval-only scores the maps already in WORK again.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
lintel="$here/build/lintel"
baseline=""
work="${TMPDIR:-/tmp}/lintel-cut-walks"
presets="office apartment single-room"
seeds="201 202 203"
durations="10 30 60"
slim=0
keep=0
eval_only=0
reuse=0
while [ $# -gt 0 ]; do
  case "$1" in
    --lintel) lintel=$2; shift 2 ;;
    --baseline) baseline=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --presets) presets=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --durations) durations=$2; shift 2 ;;
    --slim) slim=1; shift ;;
    --keep) keep=1; shift ;;
    --reuse-maps) reuse=1; shift ;;
    --eval-only) eval_only=1; shift ;;
    *) echo "cut_walk_bench: unknown option $1" >&2; exit 2 ;;
  esac
done
mkdir -p "$work/seq" "$work/maps" "$work/gt"

map_with() {  # binary label name
  local bin=$1 label=$2 name=$3 out="$work/maps/$2/$3"
  if [ "$eval_only" = 0 ] && { [ "$reuse" = 0 ] || [ ! -f "$out/scene_graph.json" ]; }; then
    rm -rf "$out"
    "$bin" map "$work/seq/$name" --out "$out" -q > /dev/null
  fi
  "$lintel" eval "$out/scene_graph.json" "$work/gt/$name.json" --out "$out/metrics.json" > /dev/null
}

runs=()
for preset in $presets; do
  for seed in $seeds; do
    for duration in $durations; do
      name="$preset-$seed-$duration"
      seq="$work/seq/$name"
      # With --reuse-maps a walk whose maps and ground truth are all in WORK is not simulated again.
      mapped=0
      if [ "$reuse" = 1 ] && [ -f "$work/gt/$name.json" ] && [ -f "$work/maps/after/$name/scene_graph.json" ] &&
        { [ -z "$baseline" ] || [ -f "$work/maps/before/$name/scene_graph.json" ]; }; then mapped=1; fi
      if [ "$eval_only" = 0 ] && [ "$mapped" = 0 ] && [ ! -f "$seq/ground_truth.json" ]; then
        rm -rf "$seq"
        "$lintel" simulate --preset "$preset" --seed "$seed" --duration "$duration" --out "$seq" -q > /dev/null
        if [ "$slim" = 1 ]; then
          first=$(cd "$seq/rgb" && set -- *.png && echo "$1")  # no pipe: pipefail and SIGPIPE
          for f in "$seq"/rgb/*.png; do [ "$(basename "$f")" = "$first" ] || ln -f "$seq/rgb/$first" "$f"; done
        fi
      fi
      # The ground truth stays in WORK/gt for --eval-only once the sequence is gone.
      [ -f "$seq/ground_truth.json" ] && cp "$seq/ground_truth.json" "$work/gt/$name.json"
      map_with "$lintel" after "$name"
      if [ -n "$baseline" ]; then map_with "$baseline" before "$name"; fi
      [ "$keep" = 1 ] || rm -rf "$seq"
      runs+=("$name")
    done
  done
done

python3 - "$work" "$([ -n "$baseline" ] && echo 1 || echo 0)" "${runs[@]}" <<'PY'
import json, os, statistics, sys
work, compare, runs = sys.argv[1], sys.argv[2] == "1", sys.argv[3:]
labels = ["before", "after"] if compare else ["after"]

def load(label, run):
    return json.load(open(f"{work}/maps/{label}/{run}/metrics.json"))

def f1(tp, fp, fn):
    return 2 * tp / (2 * tp + fp + fn) if tp + fp + fn else None

def fmt(v, width=5):
    return f"{'n/a':>{width}}" if v is None else f"{v:{width}.3f}"

def cell(values, width=5):  # one figure per label: "before -> after" or "after"
    return " -> ".join(fmt(v, width) for v in values)

kinds = [("rooms", "rooms"), ("doors", "doors"), ("passages", "passages")]
w = 14 if compare else 5
print(f"{'preset':12} {'seed':>4} {'s':>3} " + " ".join(f"{k + ' F1':>{w}}" for k, _ in kinds)
      + f" {'rooms':>{9 if compare else 5}} {'gt':>3}")
for r in runs:
    preset, seed, duration = r.rsplit("-", 2)
    ms = [load(l, r) for l in labels]
    rooms = [m["rooms"]["true_positives"] + m["rooms"]["false_positives"] for m in ms]
    print(f"{preset:12} {seed:>4} {duration:>3} "
          + " ".join(f"{cell([m[key]['f1'] for m in ms]):>{w}}" for _, key in kinds)
          + f" {' -> '.join(f'{n:2d}' for n in rooms):>{9 if compare else 5}} {ms[-1]['rooms']['ground_truth_observed']:3d}")

print()
print("pooled over seeds (F1 of the summed tp, fp, fn)")
groups = []
for preset in dict.fromkeys(r.rsplit("-", 2)[0] for r in runs):
    for duration in dict.fromkeys(r.rsplit("-", 2)[2] for r in runs):
        sel = [r for r in runs if r.rsplit("-", 2)[0] == preset and r.rsplit("-", 2)[2] == duration]
        if sel: groups.append((f"{preset} {duration} s", sel))
for duration in dict.fromkeys(r.rsplit("-", 2)[2] for r in runs):
    groups.append((f"all {duration} s", [r for r in runs if r.rsplit("-", 2)[2] == duration]))
groups.append(("all", runs))
print(f"{'group':22} {'runs':>4} " + " ".join(f"{k + ' F1':>{w}}" for k, _ in kinds))
for name, sel in groups:
    out = []
    for _, key in kinds:
        vals = []
        for l in labels:
            s = [load(l, r)[key] for r in sel]
            vals.append(f1(sum(x["true_positives"] for x in s), sum(x["false_positives"] for x in s), sum(x["false_negatives"] for x in s)))
        out.append(f"{cell(vals):>{w}}")
    print(f"{name:22} {len(sel):4d} " + " ".join(out))

# Open doors: the door node's and its passage's extent against the truth, per matched door.
print()
print("open doors (GT state open): width and height errors, m, of the door node and of its passage")
rows = {}
for r in runs:
    for l in labels:
        m = load(l, r)
        for e in m["doors"].get("extents", []):
            if e["truth_state"] == "open":
                rows.setdefault((r, e["truth"]), {})[(l, "door")] = e
        for e in m["passages"].get("extents", []):
            if e["truth_kind"] == "open door":
                rows.setdefault((r, e["truth"]), {})[(l, "passage")] = e
def err(e, key):
    return None if e is None else e[key]
summary = {(l, k, q): [] for l in labels for k in ("door", "passage") for q in ("width_error_m", "height_error_m")}
print(f"{'walk':22} {'gt':>4} " + " ".join(f"{h:>{w}}" for h in ("door w", "door h", "passage w", "passage h")))
for (r, gt), found in sorted(rows.items()):
    cells = []
    for k in ("door", "passage"):
        for q in ("width_error_m", "height_error_m"):
            vals = [err(found.get((l, k)), q) for l in labels]
            for l, v in zip(labels, vals):
                if v is not None: summary[(l, k, q)].append(v)
            cells.append(f"{cell(vals):>{w}}")
    print(f"{r:22} {gt:>4} " + " ".join(cells))
line = []
for k in ("door", "passage"):
    for q in ("width_error_m", "height_error_m"):
        vals = [statistics.median(summary[(l, k, q)]) if summary[(l, k, q)] else None for l in labels]
        line.append(f"{cell(vals):>{w}}")
counts = " / ".join(f"{l} {len(summary[(l, 'door', 'width_error_m')])} doors, {len(summary[(l, 'passage', 'width_error_m')])} passages" for l in labels)
print(f"{'median':22} {'':>4} " + " ".join(line) + f"   ({counts})")
PY
