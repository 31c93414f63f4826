#!/usr/bin/env bash
# Refactors must not change what Lintel computes. This script simulates a fixed set of short walks,
# maps them on ground-truth poses (semantic path with the passage ablation, and the geometric path
# with the labels withheld), scores and routes them, and writes one checksum per output file.
# Timings are stripped from report.json first; every other byte counts.
#
#   scripts/check_byte_identity.sh --save before.sha    # at the commit before the change
#   scripts/check_byte_identity.sh --check before.sha   # after it: exit 1 and a diff when outputs moved
#
# Options: --lintel BIN (default build/lintel), --work DIR (default /tmp/lintel-identity; the
# sequences are simulated again every run, so the simulator is checked too).
set -euo pipefail
cd "$(dirname "$0")/.."

lintel=build/lintel
work=/tmp/lintel-identity
mode=""
manifest=""
while (($#)); do
  case "$1" in
    --save | --check) mode=${1#--}; manifest=$(realpath -m "$2"); shift 2 ;;
    --lintel) lintel=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    *) echo "check_byte_identity: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$mode" ] || { echo "usage: $0 --save FILE | --check FILE [--lintel BIN] [--work DIR]" >&2; exit 2; }
lintel=$(realpath "$lintel")

# preset seed seconds: short walks that still pass doors, archways and a corridor.
runs=("office 14 30" "apartment 3 30" "single-room 4 8")

rm -rf "$work"
mkdir -p "$work"
printf 'perception:\n  labels: "off"\n' >"$work/geometric.yaml"
for run in "${runs[@]}"; do
  read -r preset seed seconds <<<"$run"
  name=$preset-$seed
  seq=$work/$name
  echo "identity: $name ($seconds s)" >&2
  "$lintel" simulate --preset "$preset" --seed "$seed" --duration "$seconds" --out "$seq" -q >/dev/null
  "$lintel" map "$seq" --out "$work/$name.map" --ablation -q >/dev/null
  "$lintel" map "$seq" --out "$work/$name.geo" --config "$work/geometric.yaml" -q >/dev/null
  "$lintel" eval "$work/$name.map/scene_graph.json" "$seq/ground_truth.json" --out "$work/$name.map/metrics.json" >/dev/null
  "$lintel" eval "$work/$name.geo/scene_graph.json" "$seq/ground_truth.json" --out "$work/$name.geo/metrics.json" >/dev/null
  rooms=$(python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["rooms"]; print(r[0]["id"], r[-1]["id"]) if len(r) > 1 else print("")' \
    "$work/$name.map/scene_graph.json")
  if [ -n "$rooms" ]; then
    read -r from to <<<"$rooms"
    "$lintel" route "$work/$name.map/scene_graph.json" --from "$from" --to "$to" --svg "$work/$name.map/route.svg" \
      >"$work/$name.map/route.txt" || true
  fi
  for out in "$work/$name.map" "$work/$name.geo"; do
    python3 - "$out/report.json" <<'EOF'
import json, sys
path = sys.argv[1]
report = json.load(open(path))
def strip(node):
    if isinstance(node, dict):
        return {k: strip(v) for k, v in node.items()
                if k not in ("seconds", "per_keyframe", "dataset") and not k.endswith("_ms")}
    return node
json.dump(strip(report), open(path + ".stable", "w"), indent=1, sort_keys=True)
EOF
    rm "$out/report.json"
  done
done

# One checksum per map output; one per simulated sequence (its thousands of frames folded into one).
(
  cd "$work"
  find . -path './*.map/*' -type f -o -path './*.geo/*' -type f | LC_ALL=C sort | xargs sha256sum
  for run in "${runs[@]}"; do
    read -r preset seed _ <<<"$run"
    echo "$(cd "$preset-$seed" && find . -type f | LC_ALL=C sort | xargs sha256sum | sha256sum | cut -d' ' -f1)  ./$preset-$seed/"
  done
) >"$work/manifest.sha"
echo "identity: $(wc -l <"$work/manifest.sha") files" >&2
if [ "$mode" = save ]; then
  cp "$work/manifest.sha" "$manifest"
  echo "identity: saved $manifest" >&2
else
  if diff <(cat "$manifest") "$work/manifest.sha" >"$work/diff.txt"; then
    echo "identity: byte-identical to $manifest" >&2
  else
    echo "identity: outputs differ from $manifest:" >&2
    grep '^[<>]' "$work/diff.txt" | awk '{print $1, $3}' | sort -k2 | uniq >&2
    exit 1
  fi
fi
