#!/usr/bin/env bash
# End-to-end checks of the lintel CLI: results on stdout, one-line errors on stderr, exit codes.
# Usage: cli_test.sh LINTEL_BINARY FIXTURE_DIR
set -u
lintel=$1
data=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_error NAME EXPECTED_TEXT -- ARGS...: exit 1, nothing on stdout, exactly one stderr line.
expect_error() {
  local name=$1 text=$2; shift 3
  "$lintel" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  [ "$rc" -eq 1 ] || fail "$name: exit code $rc, expected 1"
  [ ! -s "$tmp/out" ] || fail "$name: wrote to stdout: $(cat "$tmp/out")"
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "$name: stderr is not one line: $(cat "$tmp/err")"
  grep -qF -- "$text" "$tmp/err" || fail "$name: stderr lacks '$text': $(cat "$tmp/err")"
}

# expect_output NAME EXPECTED_TEXT -- ARGS...: exit 0 and stdout contains the text.
expect_output() {
  local name=$1 text=$2; shift 3
  "$lintel" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  [ "$rc" -eq 0 ] || fail "$name: exit code $rc: $(cat "$tmp/err")"
  grep -qF -- "$text" "$tmp/out" || fail "$name: stdout lacks '$text': $(cat "$tmp/out")"
}

expect_output version "lintel 0.1.0" -- --version
expect_output info-tum "frames       5 (4.00 s)" -- info "$data/slambook2" -q
expect_output info-intrinsics "fx 518.000  fy 519.000  cx 325.500  cy 253.500  depth scale 1000" -- info "$data/slambook2" -q
expect_output info-override "fx 600.000  fy 601.000  cx 320.000  cy 240.000  depth scale 1000" -- info "$data/slambook2" -q --intrinsics 600,601,320,240
expect_output info-json '"format": "tum"' -- info "$data/tum_single" --json
expect_error missing-dataset "$tmp/none: dataset folder not found" -- info "$tmp/none"
expect_error bad-intrinsics "--intrinsics: expected fx,fy,cx,cy[,depth_scale], got 2 values" -- info "$data/slambook2" --intrinsics 1,2

"$lintel" config --dump >"$tmp/c.yaml" || fail "config --dump"
"$lintel" config --check "$tmp/c.yaml" >"$tmp/c2.yaml" || fail "config --check"
cmp -s "$tmp/c.yaml" "$tmp/c2.yaml" || fail "config --dump does not read back unchanged"
printf 'dataset:\n  fps: 3\n' >"$tmp/bad.yaml"
expect_error bad-config-key "$tmp/bad.yaml:2: unknown key 'dataset.fps'" -- info "$data/slambook2" --config "$tmp/bad.yaml"

expect_output demo "read back 31 frames" -- demo --out "$tmp/demo" -q --duration 1
expect_output simulate "31 frames (1.0 s of walk)" -- simulate --preset single-room --seed 4 --out "$tmp/sim" -q --duration 1 --no-noise
[ -f "$tmp/sim/ground_truth.json" ] || fail "simulate wrote no ground_truth.json"
expect_error bad-preset "--preset: unknown preset 'castle'" -- simulate --preset castle --out "$tmp/x"
printf '{"format": "lintel-floorplan", "version": 1, "walls": [], "doors": []}' >"$tmp/plan.json"
expect_error bad-floorplan "$tmp/plan.json: doors: unknown key" -- simulate --floorplan "$tmp/plan.json" --out "$tmp/y"
[ -f "$tmp/demo/groundtruth.txt" ] || fail "demo wrote no groundtruth.txt"
[ -z "$(find "$tmp/demo" -name '*.tmp.*')" ] || fail "demo left temporary files"

# Mapping and evaluation on a short, small simulated walk.
printf 'camera:\n  width: 160\n  height: 120\n  fx: 131.25\n  fy: 131.25\n  cx: 79.5\n  cy: 59.5\n' >"$tmp/small.yaml"
"$lintel" simulate --preset office --seed 2 --out "$tmp/office" -q --duration 6 --config "$tmp/small.yaml" >/dev/null || fail "simulate small office"
expect_output map "keyframes" -- map "$tmp/office" --out "$tmp/map" -q
for f in scene_graph.json scene_graph.dot floorplan.svg walls.ply trajectory.txt report.json; do
  [ -s "$tmp/map/$f" ] || fail "map wrote no $f"
done
expect_output eval "walls" -- eval "$tmp/map/scene_graph.json" "$tmp/office/ground_truth.json" --out "$tmp/metrics.json"
grep -q '"centroid_error_median_m"' "$tmp/metrics.json" || fail "metrics.json lacks doors.centroid_error_median_m"
grep -qF 'connectivity: edges precision' "$tmp/out" || fail "eval printed no connectivity line"
for key in '"rooms"' '"connectivity"' '"edge_f1"' '"exact"'; do
  grep -qF "$key" "$tmp/metrics.json" || fail "metrics.json lacks $key"
done
# The map's trajectory: on the simulator's own poses it is the truth (ATE 0 over every frame).
grep -qF 'trajectory: ' "$tmp/out" || fail "eval printed no trajectory line"
grep -qF '181 associated' "$tmp/out" || fail "eval's trajectory did not associate the 181 frames: $(cat "$tmp/out")"
for key in '"trajectory"' '"ate_rmse_m"' '"rpe_trans_m"' '"rpe_rot_deg"' '"frames_lost"'; do
  grep -qF "$key" "$tmp/metrics.json" || fail "metrics.json lacks $key"
done
# Without groundtruth.txt beside ground_truth.json the trajectory block is left out, no error.
mkdir -p "$tmp/gt_only" && cp "$tmp/office/ground_truth.json" "$tmp/gt_only/"
expect_output eval-no-trajectory "trajectory: not evaluated (no $tmp/gt_only/groundtruth.txt)" -- eval "$tmp/map/scene_graph.json" "$tmp/gt_only/ground_truth.json" --out "$tmp/m_nt.json"
grep -qF '"trajectory"' "$tmp/m_nt.json" && fail "metrics.json has a trajectory block without groundtruth.txt"
# frames_lost comes from report.json's tracking block.
mkdir -p "$tmp/tracked" && cp "$tmp/map/scene_graph.json" "$tmp/map/trajectory.txt" "$tmp/tracked/"
printf '{"tracking": {"frames_lost": 7}}' >"$tmp/tracked/report.json"
expect_output eval-frames-lost "7 frames lost" -- eval "$tmp/tracked/scene_graph.json" "$tmp/office/ground_truth.json" --out "$tmp/m_t.json"
grep -qF '"frames_lost": 7' "$tmp/m_t.json" || fail "metrics.json lacks frames_lost 7"
printf '{"tracking": {"frames_lost": -1}}' >"$tmp/tracked/report.json"
expect_error eval-bad-frames-lost "$tmp/tracked/report.json: tracking.frames_lost must be a count, got -1" -- eval "$tmp/tracked/scene_graph.json" "$tmp/office/ground_truth.json"

# eval-trajectory: the corners of a 2 m cube, two opposite ones 0.1 m off along x. The rigid
# alignment shares the offset out: errors 0.075 m (2 corners) and 0.025 m (6), RMSE 0.0433 m.
: >"$tmp/cube_gt.txt"; : >"$tmp/cube_est.txt"
k=0
for x in -1 1; do for y in -1 1; do for z in -1 1; do
  ex=$x; [ "$x" = "$y" ] && [ "$y" = "$z" ] && ex=$x.1 && [ "$x" = -1 ] && ex=-0.9
  echo "$k $x $y $z 0 0 0 1" >>"$tmp/cube_gt.txt"
  echo "$k $ex $y $z 0 0 0 1" >>"$tmp/cube_est.txt"
  k=$((k + 1))
done; done; done
expect_output eval-trajectory "ATE m         0.0433    0.0375    0.0250    0.0750" -- eval-trajectory "$tmp/cube_est.txt" "$tmp/cube_gt.txt"
grep -qF "8 estimated, 8 reference, 8 associated within 0.02 s" "$tmp/out" || fail "eval-trajectory pose counts: $(cat "$tmp/out")"
expect_output eval-trajectory-json '"ate_rmse_m": 0.0433012' -- eval-trajectory "$tmp/cube_est.txt" "$tmp/cube_gt.txt" --json
expect_output eval-trajectory-sim "181 associated" -- eval-trajectory "$tmp/map/trajectory.txt" "$tmp/office/groundtruth.txt"
expect_error eval-trajectory-missing "$tmp/none.txt: file not found" -- eval-trajectory "$tmp/none.txt" "$tmp/cube_gt.txt"
printf '0 0 0 0 0 0 0 1\n1 0 0 x 0 0 0 1\n' >"$tmp/bad_traj.txt"
expect_error eval-trajectory-malformed "$tmp/bad_traj.txt:2: value 'x' is not a number" -- eval-trajectory "$tmp/bad_traj.txt" "$tmp/cube_gt.txt"
printf '0.5 0 0 0 0 0 0 1\n1.5 0 0 0 0 0 0 1\n2.5 0 0 0 0 0 0 1\n3 0 0 0 0 0 0 1\n' >"$tmp/shifted.txt"
expect_error eval-trajectory-few "$tmp/shifted.txt and $tmp/cube_gt.txt: only 1 of 4 estimated poses have a reference pose within 0.02 s (need 3)" -- eval-trajectory "$tmp/shifted.txt" "$tmp/cube_gt.txt"
expect_output eval-trajectory-max-dt "4 associated within 0.6 s" -- eval-trajectory "$tmp/shifted.txt" "$tmp/cube_gt.txt" --max-dt 0.6
expect_error eval-trajectory-bad-dt "--max-dt must be positive" -- eval-trajectory "$tmp/cube_est.txt" "$tmp/cube_gt.txt" --max-dt 0

# Routes: a scene graph of two rooms joined by a doorway, and one with a closed door to a third.
cat >"$tmp/rooms.json" <<'JSON'
{"format": "lintel-scene-graph", "version": 1, "keyframes": [], "walls": [
  {"id": "w0", "plane": [1, 0, 0, -4], "segment": [[4, 0, 0], [4, 4, 0]], "bottom": 0, "top": 2.7, "length": 4, "support_cells": 1, "keyframes": 3},
  {"id": "w1", "plane": [1, 0, 0, -8], "segment": [[8, 0, 0], [8, 4, 0]], "bottom": 0, "top": 2.7, "length": 4, "support_cells": 1, "keyframes": 3}],
 "grounds": [], "doors": [], "windows": [], "floors": [],
 "passages": [
  {"id": "q0", "centroid": [4, 2, 1], "width": 1, "height": 2, "kind": "doorway", "traversable": true, "wall": "w0", "door": null, "confidence": 0.9},
  {"id": "q1", "centroid": [8, 2, 1], "width": 1, "height": 2, "kind": "doorway", "traversable": false, "wall": "w1", "door": null, "confidence": 0.9}],
 "rooms": [
  {"id": "r0", "polygon": [[0, 0], [4, 0], [4, 4], [0, 4]], "centroid": [2, 2], "area": 16, "kind": "room", "name": "office"},
  {"id": "r1", "polygon": [[4, 0], [8, 0], [8, 4], [4, 4]], "centroid": [6, 2], "area": 16, "kind": "room"},
  {"id": "r2", "polygon": [[8, 0], [12, 0], [12, 4], [8, 4]], "centroid": [10, 2], "area": 16, "kind": "room"}],
 "edges": [{"from": "q0", "to": "r0", "relation": "joins"}, {"from": "q0", "to": "r1", "relation": "joins"},
           {"from": "q1", "to": "r1", "relation": "joins"}, {"from": "q1", "to": "r2", "relation": "joins"}]}
JSON
expect_output route "r0 (office) -> q0 (doorway) -> r1 (room)" -- route "$tmp/rooms.json" --from office --to r1 --svg "$tmp/route.svg"
grep -q 'class="route"' "$tmp/route.svg" || fail "route.svg has no route"
expect_error route-unknown "no room 'kitchen' in the scene graph; its rooms are: r0 (office), r1, r2" -- route "$tmp/rooms.json" --from kitchen --to r1
expect_error route-closed "there is one through closed doors" -- route "$tmp/rooms.json" --from r0 --to r2
expect_output route-through "q1 (doorway, closed)" -- route "$tmp/rooms.json" --from r0 --to r2 --through-closed-doors
printf '# timestamp tx ty tz qx qy qz qw\n1000.0 0 0 0 0 0 0 1\n' >"$tmp/short.txt"
expect_error poses-uncovered "$tmp/short.txt: no pose within 0.020000 s of frame 1000.033333" -- map "$tmp/office" --out "$tmp/m2" --poses "$tmp/short.txt" -q
printf 'perception:\n  labels: required\n' >"$tmp/labels.yaml"
expect_error labels-required "perception.labels is 'required' but the dataset has no label images" -- map "$data/slambook2" --out "$tmp/m3" --config "$tmp/labels.yaml" -q
expect_error no-poses "frame 1.000000 has no pose; pass --poses FILE" -- map "$data/tum_single" --out "$tmp/m4" -q
expect_error eval-missing "$tmp/none.json: file not found" -- eval "$tmp/none.json" "$tmp/office/ground_truth.json"

if [ "$failures" -eq 0 ]; then echo "cli tests: all passed"; else echo "cli tests: $failures failed"; fi
[ "$failures" -eq 0 ]
