#!/usr/bin/env bash
# False walls: how many reported walls match no true wall, on the semantic and the geometric
# path, for any set of datasets; one table. Real clips (no ground_truth.json) get their wall
# counts and the walls off the building's dominant directions, for inspection.
# Usage: bench/mapping/false_walls.sh [--variant NAME:BIN[:CONFIG]]... [--work DIR] DATASET...
#   Each variant maps every dataset with its binary and, when given, an extra config (YAML with
#   sections other than perception), so that two builds or two settings compare in one run;
#   the default is one variant, build/lintel with the defaults.
# A dataset with label images (semantic/ or labels/) is mapped twice (labels auto, then perception.labels: off).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
variants=()
work="${TMPDIR:-/tmp}/lintel-false-walls"
datasets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --variant) variants+=("$2"); shift 2 ;;
    --work) work=$2; shift 2 ;;
    -*) echo "false_walls: unknown option $1" >&2; exit 2 ;;
    *) datasets+=("$1"); shift ;;
  esac
done
[ ${#variants[@]} -gt 0 ] || variants=("default:$here/build/lintel")
[ ${#datasets[@]} -gt 0 ] || { echo "false_walls: give at least one dataset folder" >&2; exit 2; }
mkdir -p "$work"

rows=()
for variant in "${variants[@]}"; do
  IFS=: read -r b bin extra <<< "$variant"
  mkdir -p "$work/$b"
  # The variant's settings, and the same with the geometric path forced.
  cat ${extra:+"$extra"} /dev/null > "$work/$b/semantic.yaml"
  { cat "$work/$b/semantic.yaml"; printf 'perception:\n  labels: "off"\n'; } > "$work/$b/geometric.yaml"
  for d in "${datasets[@]}"; do
    name="$(basename "$(dirname "$d")")-$(basename "$d")"
    modes=(geometric)
    { [ -d "$d/semantic" ] || [ -d "$d/labels" ]; } && modes=(semantic geometric)
    for mode in "${modes[@]}"; do
      out="$work/$b/$name.$mode"
      "$bin" map "$d" --out "$out" --force -q --config "$work/$b/$mode.yaml" > /dev/null 2> "$out.log" || { cat "$out.log" >&2; exit 1; }
      if [ -f "$d/ground_truth.json" ]; then
        "$bin" eval "$out/scene_graph.json" "$d/ground_truth.json" --out "$out.metrics.json" > /dev/null
      fi
      rows+=("$b|$name|$mode|$out")
    done
  done
done

python3 - "${rows[@]}" <<'PY'
import json, math, os, sys

def off_axis(walls, up):
    """Walls more than 15 degrees off the support-weighted dominant direction (modulo 90)."""
    def cross(a, b): return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]
    def dot(a, b): return sum(x*y for x, y in zip(a, b))
    ref = [1, 0, 0] if abs(up[0]) < 0.9 else [0, 1, 0]
    e1 = cross(up, ref); n1 = math.sqrt(dot(e1, e1)); e1 = [x/n1 for x in e1]; e2 = cross(up, e1)
    ang = [math.degrees(math.atan2(dot(w['plane'][:3], e2), dot(w['plane'][:3], e1))) % 90 for w in walls]
    def dist(a, b): return abs(((a - b + 45) % 90) - 45)
    best = max(range(90), key=lambda c: sum(w['support_cells'] * max(0, 1 - dist(x, c) / 10) for w, x in zip(walls, ang)))
    return sum(dist(x, best) > 15 for x in ang)

print(f"{'variant':<10} {'dataset':<34} {'path':<9} {'walls':>5} {'false':>5} {'off-axis':>8} {'grounds':>7} {'rooms':>5} {'recall':>6} {'pass.P':>6} {'rooms F1':>8}")
for row in sys.argv[1:]:
    b, name, mode, out = row.split('|')
    g = json.load(open(os.path.join(out, 'scene_graph.json')))
    walls = g['walls']
    up = g.get('up', [0, 0, 1])
    false = recall = pp = rf = 'n/a'
    mpath = out + '.metrics.json'
    if os.path.exists(mpath):
        m = json.load(open(mpath))
        matched = {a for a, _ in m['matches']['walls']}
        false = str(sum(w['id'] not in matched for w in walls))
        f = lambda v: 'n/a' if v is None else f"{v:.3f}"
        recall, pp, rf = f(m['walls']['recall']), f(m['passages']['precision']), f(m['rooms']['f1'])
    print(f"{b:<10} {name:<34} {mode:<9} {len(walls):>5} {false:>5} {off_axis(walls, up) if walls else 0:>8} {len(g['grounds']):>7} {len(g['rooms']):>5} {recall:>6} {pp:>6} {rf:>8}")
PY
