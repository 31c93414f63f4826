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
# A duplicate key: the config kept the first value, a class map the last.
printf 'dataset:\n  tum_depth_scale: 5000\n  tum_depth_scale: 1000\n' >"$tmp/twice.yaml"
expect_error config-duplicate-key "$tmp/twice.yaml:3: duplicate key 'tum_depth_scale' (first on line 2)" -- config --check "$tmp/twice.yaml"
cp -r "$data/slambook2" "$tmp/labelled"
mkdir -p "$tmp/labelled/semantic"
for f in "$tmp/labelled"/rgb/*.png; do cp "$f" "$tmp/labelled/semantic/"; done
printf '0: wall\n1: floor\n0: floor\n' >"$tmp/labelled/semantic/class_map.yaml"
expect_error class-map-duplicate-key "class_map.yaml:3: duplicate key '0' (first on line 1)" -- info "$tmp/labelled" -q

expect_output demo "read back 31 frames" -- demo --out "$tmp/demo" -q --duration 1
# Its last lines say what to open and where the outputs are.
grep -qF "Open $tmp/demo/map/floorplan.svg in a web browser" "$tmp/out" || fail "demo: does not say where floorplan.svg is: $(tail -3 "$tmp/out")"
grep -qF "also in $tmp/demo/map: scene_graph.json" "$tmp/out" || fail "demo: does not list the other outputs: $(tail -3 "$tmp/out")"
[ -s "$tmp/demo/map/floorplan.svg" ] || fail "demo: no floorplan.svg where it says"
expect_output simulate "31 frames (1.0 s of walk)" -- simulate --preset single-room --seed 4 --out "$tmp/sim" -q --duration 1 --no-noise
[ -f "$tmp/sim/ground_truth.json" ] || fail "simulate wrote no ground_truth.json"
expect_error bad-preset "--preset: unknown preset 'castle'" -- simulate --preset castle --out "$tmp/x"
printf '{"format": "lintel-floorplan", "version": 1, "walls": [], "doors": []}' >"$tmp/plan.json"
expect_error bad-floorplan "$tmp/plan.json: doors: unknown key" -- simulate --floorplan "$tmp/plan.json" --out "$tmp/y"
# A room vertex at -1e308 aborted inside Embree (exit 134): every number of a plan has a range.
python3 -c 'import json, sys; p = json.load(open(sys.argv[1])); p["rooms"][0]["polygon"][1] = [-1e308, 0]; json.dump(p, open(sys.argv[2], "w"))' \
  "$data/../../docs/floorplan_example.json" "$tmp/huge.json"
expect_error floorplan-huge-vertex "$tmp/huge.json: rooms[0].polygon[1]: coordinates must be within +/- 10000 m, got [-1e+308, 0]" -- simulate --floorplan "$tmp/huge.json" --out "$tmp/y" --duration 0.2
# A simulated camera that could not exist: its principal point at 1e308 aborted inside Embree
# (exit 134), 1e9 frames a second never ended.
printf 'camera:\n  cx: 1e308\n' >"$tmp/cx.yaml"
expect_error simulate-impossible-camera "$tmp/cx.yaml:2: camera: not a camera that could exist: cx 1e+308 is off the 640 x 480 image" -- simulate --preset single-room --out "$tmp/y" --duration 0.2 --config "$tmp/cx.yaml"
printf 'camera:\n  fps: 1e9\n' >"$tmp/fps.yaml"
expect_error simulate-fps "$tmp/fps.yaml:2: camera.fps must be at most 1000" -- simulate --preset single-room --out "$tmp/y" --duration 0.2 --config "$tmp/fps.yaml"
[ -f "$tmp/demo/groundtruth.txt" ] || fail "demo wrote no groundtruth.txt"
[ -z "$(find "$tmp/demo" -name '*.tmp.*')" ] || fail "demo left temporary files"

# Mapping and evaluation on a short, small simulated walk.
printf 'camera:\n  width: 160\n  height: 120\n  fx: 131.25\n  fy: 131.25\n  cx: 79.5\n  cy: 59.5\n' >"$tmp/small.yaml"
"$lintel" simulate --preset office --seed 2 --out "$tmp/office" -q --duration 6 --config "$tmp/small.yaml" >/dev/null || fail "simulate small office"
expect_output map "keyframes" -- map "$tmp/office" --out "$tmp/map" -q
for f in scene_graph.json scene_graph.dot floorplan.svg walls.ply trajectory.txt report.json; do
  [ -s "$tmp/map/$f" ] || fail "map wrote no $f"
done
# One RGB-D pair, a frame of that walk: mapped alone at the identity pose; what a user gets
# wrong is one line (no dataset was found for a single pair before --rgb/--depth).
rgb=$(ls "$tmp/office/rgb" | head -1); depth=$(ls "$tmp/office/depth" | head -1)
expect_output map-pair "map: 1 frames, 1 keyframes" -- map --rgb "$tmp/office/rgb/$rgb" --depth "$tmp/office/depth/$depth" --intrinsics 131.25,131.25,79.5,59.5,5000 --out "$tmp/pair" -q
grep -qF "map: 1 walls, 1 grounds" "$tmp/out" || fail "map-pair: not the wall and ground in view: $(cat "$tmp/out")"
[ -s "$tmp/pair/floorplan.svg" ] || fail "map-pair wrote no floorplan.svg"
expect_error map-pair-no-intrinsics "--rgb/--depth need --intrinsics fx,fy,cx,cy[,depth_scale]" -- map --rgb "$tmp/office/rgb/$rgb" --depth "$tmp/office/depth/$depth" --out "$tmp/pair2" -q
expect_error map-pair-missing "$tmp/none.png: file not found (--depth)" -- map --rgb "$tmp/office/rgb/$rgb" --depth "$tmp/none.png" --intrinsics 131.25,131.25,79.5,59.5 --out "$tmp/pair2" -q
expect_error map-pair-sizes "depth image is 160x120 but colour image $tmp/demo/rgb/" -- map --rgb "$tmp/demo/rgb/$(ls "$tmp/demo/rgb" | head -1)" --depth "$tmp/office/depth/$depth" --intrinsics 131.25,131.25,79.5,59.5 --out "$tmp/pair2" -q
expect_error map-pair-half "--rgb needs --depth" -- map --rgb "$tmp/office/rgb/$rgb" --intrinsics 131.25,131.25,79.5,59.5 --out "$tmp/pair2" -q
expect_error map-pair-and-dataset "give DATASET or --rgb/--depth, not both" -- map "$tmp/office" --rgb "$tmp/office/rgb/$rgb" --depth "$tmp/office/depth/$depth" --out "$tmp/pair2" -q
expect_error map-pair-encoding "unknown depth encoding 'kinect'" -- map --rgb "$tmp/office/rgb/$rgb" --depth "$tmp/office/depth/$depth" --intrinsics 131.25,131.25,79.5,59.5 --depth-encoding kinect --out "$tmp/pair2" -q
expect_error map-no-dataset "DATASET is required (or --rgb FILE --depth FILE for a single frame)" -- map --out "$tmp/pair2" -q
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
# Lintel's own tracker: with --track on the walk, and by itself on a copy without poses; a map
# on given poses has no tracking block; --track and --poses together are refused.
# (At 160 x 120 the tracker loses a few frames: they are counted, and left out of the map.)
expect_output map-track "poses from Lintel's tracker: " -- map "$tmp/office" --track --out "$tmp/tmap" -q
grep -qF '"frames_lost": ' "$tmp/tmap/report.json" || fail "map --track: report.json lacks tracking.frames_lost"
grep -qF '"tracking"' "$tmp/map/report.json" && fail "a map on the dataset's poses has a tracking block"
expect_output eval-tracked " frames lost" -- eval "$tmp/tmap/scene_graph.json" "$tmp/office/ground_truth.json"
# The structural factors are on unless --no-structure-factors says otherwise (CLI11 once turned
# them off whenever neither flag was given).
walls_factors() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["tracking"]["factors"]["wall"])' "$1"; }
[ "$(walls_factors "$tmp/tmap/report.json")" -gt 0 ] || fail "map --track: no wall factors by default"
expect_output map-track-ablation "poses from Lintel's tracker: " -- map "$tmp/office" --track --no-structure-factors --no-loop-closure --out "$tmp/tmap-plain" -q --force
[ "$(walls_factors "$tmp/tmap-plain/report.json")" -eq 0 ] || fail "map --track --no-structure-factors: wall factors"
mkdir -p "$tmp/noposes"
for entry in rgb depth semantic rgb.txt depth.txt camera.yaml; do ln -s "$tmp/office/$entry" "$tmp/noposes/$entry"; done
expect_output map-no-poses "poses from Lintel's tracker" -- map "$tmp/noposes" --out "$tmp/npmap" -q
python3 -c 'import json, sys; n = sum(1 for l in open(sys.argv[1]) if not l.startswith("#")); sys.exit(n != json.load(open(sys.argv[2]))["tracking"]["tracked"] or n < 100)' \
  "$tmp/npmap/trajectory.txt" "$tmp/npmap/report.json" || fail "map without poses: trajectory.txt does not hold every tracked frame"
expect_error map-track-and-poses "--track and --poses exclude each other" -- map "$tmp/office" --track --poses "$tmp/office/groundtruth.txt" --out "$tmp/x" -q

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
# Closed in by outer walls, with q1 1 m off its wall w1: nothing cuts w1 for it, so the metric
# path's leg from q1 finds no cells (that crashed in vector::insert, exit 2); the route falls back
# to straight lines. With q1 on a wall that does not exist, the reader refuses the file.
python3 - "$tmp/rooms.json" "$tmp/enclosed.json" "$tmp/dangling.json" <<'PY'
import json, sys
g = json.load(open(sys.argv[1]))
def wall(id, a, b, n):
    return {"id": id, "plane": [n[0], n[1], 0, -(n[0] * a[0] + n[1] * a[1])], "segment": [[*a, 0], [*b, 0]],
            "bottom": 0, "top": 2.7, "length": abs(b[0] - a[0]) + abs(b[1] - a[1]), "support_cells": 1, "keyframes": 3}
g["walls"] += [wall("w2", (0, 0), (12, 0), (0, 1)), wall("w3", (0, 4), (12, 4), (0, 1)),
               wall("w4", (0, 0), (0, 4), (-1, 0)), wall("w5", (12, 0), (12, 4), (-1, 0))]
g["passages"][1].update(traversable=True, centroid=[9.0, 2, 1])
json.dump(g, open(sys.argv[2], "w"))
g["passages"][1]["wall"] = "w9"
json.dump(g, open(sys.argv[3], "w"))
PY
expect_output route-leg-without-cells "route: 8.00 m along the path (4 points)" -- route "$tmp/enclosed.json" --from r0 --to r2
expect_output route-leg-without-cells-back "route: 8.00 m along the path (4 points)" -- route "$tmp/enclosed.json" --from r2 --to r0
expect_error route-dangling-wall "$tmp/dangling.json: passages[1].wall: no wall 'w9' in the graph" -- route "$tmp/dangling.json" --from r0 --to r2

# lintel view: the page with its data and every pair's route, or (built without node) one line
# saying how to get the viewer; bad inputs are one line each and leave no page.
if "$lintel" view "$tmp/rooms.json" -o "$tmp/rooms.html" >"$tmp/out" 2>"$tmp/err"; then
  grep -qF "view: wrote $tmp/rooms.html" "$tmp/out" || fail "view: $(cat "$tmp/out")"
  grep -qF '<script type="application/json" id="lintel-view-data">' "$tmp/rooms.html" || fail "view: the page holds no data"
  grep -qF '"r1\u003er0":{"found":true' "$tmp/rooms.html" || fail "view: the page lacks the route r1 -> r0"
  expect_error view-dangling-wall "$tmp/dangling.json: passages[1].wall: no wall 'w9' in the graph" -- view "$tmp/dangling.json" -o "$tmp/dangling.html"
  [ ! -e "$tmp/dangling.html" ] || fail "view: a bad scene graph left a page"
  expect_error view-bad-ply "$tmp/c.yaml" -- view "$tmp/rooms.json" --ply "$tmp/c.yaml" -o "$tmp/x.html"
  expect_error view-missing-trajectory "$tmp/none.txt" -- view "$tmp/rooms.json" --trajectory "$tmp/none.txt" -o "$tmp/x.html"
  expect_error view-unwritable "$tmp/rooms.json" -- view "$tmp/rooms.json" -o "$tmp/rooms.json/x.html"
else
  grep -qF "this lintel was built without the 3D viewer" "$tmp/err" || fail "view: $(cat "$tmp/err")"
fi
expect_error eval-dangling-wall "$tmp/dangling.json: passages[1].wall: no wall 'w9' in the graph" -- eval "$tmp/dangling.json" "$tmp/office/ground_truth.json"
# Every edge of scene_graph.dot names declared nodes (windows and floors were not declared).
awk '/^  [a-z0-9]+ \[/ { declared[$1] = 1 }
     / -> / { ends[$1] = 1; ends[$3] = 1 }
     END { for (e in ends) if (!(e in declared)) { print "undeclared " e; bad = 1 }; exit bad }' \
  "$tmp/map/scene_graph.dot" >"$tmp/dot.txt" || fail "scene_graph.dot: $(cat "$tmp/dot.txt")"

printf '# timestamp tx ty tz qx qy qz qw\n1000.0 0 0 0 0 0 0 1\n' >"$tmp/short.txt"
expect_error poses-uncovered "$tmp/short.txt: no pose within 0.020000 s of frame 1000.033333" -- map "$tmp/office" --out "$tmp/m2" --poses "$tmp/short.txt" -q
expect_error poses-uncovered-range "its 1 poses span 1000.000000 to 1000.000000 s" -- map "$tmp/office" --out "$tmp/m2" --poses "$tmp/short.txt" -q
printf '# timestamp tx ty tz qx qy qz qw\n' >"$tmp/empty.txt"
expect_error poses-empty "$tmp/empty.txt: empty trajectory" -- map "$tmp/office" --out "$tmp/m2" --poses "$tmp/empty.txt" -q
printf '1000.0 0 0 0 0 0 0 1\n1000.1 0 0 0 0 0 0 1\n1000.0 1 0 0 0 0 0 1\n' >"$tmp/twice.txt"
expect_error poses-twice "$tmp/twice.txt:3: a second, different pose at timestamp 1000.000000 (first on line 1)" -- map "$tmp/office" --out "$tmp/m2" --poses "$tmp/twice.txt" -q
printf 'perception:\n  labels: required\n' >"$tmp/labels.yaml"
expect_error labels-required "perception.labels is 'required' but the dataset has no label images" -- map "$data/slambook2" --out "$tmp/m3" --config "$tmp/labels.yaml" -q
# A segmenter (docs/segmentation.md): the tiny model of tests/data/segmenter labels the
# keyframes; --save-labels writes them in the label format, and mapping with them as --labels
# gives the same map without the model.
seg=$data/segmenter/colour_classes.yaml
expect_output segmenter "map: segmenter $seg on 5 keyframes" -- map "$data/slambook2" --out "$tmp/ms" --segmenter "$seg" --save-labels "$tmp/saved" -q
for f in 1.png 5.png class_map.yaml keyframes.txt; do [ -s "$tmp/saved/$f" ] || fail "--save-labels wrote no $f"; done
grep -qF '"segmentation"' "$tmp/ms/report.json" || fail "report.json lacks per_keyframe.segmentation"
expect_output segmenter-labels-reused "map: 5 frames, 5 keyframes" -- map "$data/slambook2" --out "$tmp/mr" --labels "$tmp/saved" -q
cmp -s "$tmp/ms/scene_graph.json" "$tmp/mr/scene_graph.json" || fail "the saved labels do not map as the segmenter did"
expect_output segmenter-wins "map: segmenter" -- map "$data/slambook2" --out "$tmp/mw" --labels "$tmp/saved" --segmenter "$seg" -q
grep -qF "the dataset's own label images are not used" "$tmp/err" || fail "segmenter-wins: no log line: $(cat "$tmp/err")"
mkdir -p "$tmp/seg"
cp "$data/segmenter/colour_classes.onnx" "$tmp/seg/"
sed -e 's/^num_classes: 4/num_classes: 5/' -e 's/^class_names: .*/class_names: [red, green, blue, dark, grey]/' "$seg" >"$tmp/seg/classes.yaml"
expect_error segmenter-class-count "$tmp/seg/classes.yaml: key 'num_classes' is 5 but the model colour_classes.onnx outputs 4 classes" -- map "$data/slambook2" --out "$tmp/mx" --segmenter "$tmp/seg/classes.yaml" -q
sed 's/^model: .*/model: gone.onnx/' "$seg" >"$tmp/seg/gone.yaml"
expect_error segmenter-model-missing "$tmp/seg/gone.yaml:3: key 'model': model file $tmp/seg/gone.onnx not found" -- map "$data/slambook2" --out "$tmp/mx" --segmenter "$tmp/seg/gone.yaml" -q
printf 'not a model' >"$tmp/seg/junk.onnx"
sed 's/^model: .*/model: junk.onnx/' "$seg" >"$tmp/seg/junk.yaml"
expect_error segmenter-model-unreadable "$tmp/seg/junk.onnx: not an ONNX model OpenCV's DNN module can read" -- map "$data/slambook2" --out "$tmp/mx" --segmenter "$tmp/seg/junk.yaml" -q
grep -v '^mean:' "$seg" >"$tmp/seg/nomean.yaml"
expect_error segmenter-missing-key "$tmp/seg/nomean.yaml: missing required key 'mean'" -- map "$data/slambook2" --out "$tmp/mx" --segmenter "$tmp/seg/nomean.yaml" -q
sed 's/^  dark: other/  dark: sofa/' "$seg" >"$tmp/seg/sofa.yaml"
expect_error segmenter-unknown-class "$tmp/seg/sofa.yaml:16: key 'classes': unknown Lintel class 'sofa'" -- map "$data/slambook2" --out "$tmp/mx" --segmenter "$tmp/seg/sofa.yaml" -q
expect_error segmenter-file-missing "$tmp/seg/none.yaml: file not found" -- map "$data/slambook2" --out "$tmp/mx" --segmenter "$tmp/seg/none.yaml" -q
expect_error save-labels-alone "--save-labels needs --segmenter" -- map "$data/slambook2" --out "$tmp/mx" --save-labels "$tmp/mx_labels" -q
# The demo checks its segmenter before minutes of simulation.
expect_error demo-segmenter "$tmp/seg/classes.yaml: key 'num_classes' is 5" -- demo --out "$tmp/demo_seg" --segmenter "$tmp/seg/classes.yaml" -q
[ ! -e "$tmp/demo_seg" ] || fail "demo simulated with a bad segmenter"
# A dataset without poses is tracked (it was an error before Lintel had a tracker).
expect_output no-poses "poses from Lintel's tracker: 1 of 1 frames tracked" -- map "$data/tum_single" --out "$tmp/m4" -q
expect_error eval-missing "$tmp/none.json: file not found" -- eval "$tmp/none.json" "$tmp/office/ground_truth.json"

# eval: a metric with nothing to measure is n/a (null in metrics.json), not 0 or 1: the rooms
# graph has no doors and no windows.
expect_output eval-nothing-to-measure "doors          n/a     0.000     0.000     0     0" -- eval "$tmp/rooms.json" "$tmp/office/ground_truth.json" --out "$tmp/m-none.json"
grep -qF "doors: state accuracy n/a, median errors: centroid n/a m" "$tmp/out" || fail "eval-nothing-to-measure: $(cat "$tmp/out")"
python3 -c 'import json, sys; d = json.load(open(sys.argv[1]))["doors"]; sys.exit(not (d["precision"] is None and d["state_accuracy"] is None and d["recall"] == 0.0))' \
  "$tmp/m-none.json" || fail "eval-nothing-to-measure: metrics.json doors: $(cat "$tmp/m-none.json")"

# Parser errors: one line, exit 1, the unknown word named with the closest known one.
expect_error typo-command "unknown command 'mpa'; did you mean 'map'?" -- mpa "$tmp/office" --out "$tmp/x"
expect_error unknown-command "unknown command 'frobnicate'; the commands are info, config, demo, simulate, map, eval, eval-trajectory, route" -- frobnicate
expect_error typo-option "unknown option '--outt' for 'map'; did you mean '--out'?" -- map "$tmp/office" --outt "$tmp/x"
expect_error typo-option-value "unknown option '--sampel' for 'info'; did you mean '--sample'?" -- info "$data/slambook2" --sampel=3
expect_error no-command "a command is required; see lintel --help" --
expect_error missing-out "--out is required" -- map "$tmp/office"
expect_error extra-argument "The following argument was not expected: extra" -- info "$data/slambook2" extra
expect_error not-a-number "--seed" -- simulate --seed abc --out "$tmp/x"
expect_output help "Usage:" -- map --help
expect_output help-main "Subcommands:" -- --help
# Option values that were read as something else.
expect_error duration-negative "--duration: must be a finite number >= 0, got '-3'" -- simulate --duration -3 --out "$tmp/x"
expect_error duration-nan "--duration: must be a finite number >= 0, got 'nan'" -- simulate --duration nan --out "$tmp/x"
expect_error seed-negative "--seed: must be an integer >= 0, got '-1'" -- simulate --seed -1 --out "$tmp/x"
expect_error out-empty "--out: must not be empty" -- simulate --out "" --duration 0.1
expect_error sample-negative "--sample: must be an integer >= 0, got '-1'" -- info "$data/slambook2" --sample -1
[ ! -e "$tmp/x" ] || fail "a refused command wrote $tmp/x"

# Intrinsics: impossible ones are refused; --intrinsics takes precedence over camera.yaml, whose
# distortion coefficients are accepted (ignored with a warning).
expect_error intrinsics-off-image "--intrinsics: intrinsics that cannot belong to the images: cx 900 is off the 640 x 480 image" -- info "$data/slambook2" -q --intrinsics 518,519,900,253.5
expect_error intrinsics-tiny-focal "--intrinsics: intrinsics that cannot belong to the images: fx 1e-09 gives a field of view of 180 degrees" -- info "$data/slambook2" -q --intrinsics 1e-9,519,325.5,253.5
cp -r "$data/slambook2" "$tmp/calibrated"
printf 'fx: 518.0\nfy: 519.0\ncx: 325.5\ncy: 253.5\ndepth_scale: 1000\ndistortion_model: plumb_bob\ndistortion: [0.26, -0.95, -0.005, 0.003, 1.16]\n' >"$tmp/calibrated/camera.yaml"
expect_output distortion "fx 518.000  fy 519.000" -- info "$tmp/calibrated" -q
grep -qF "camera.yaml: distortion coefficients ignored: Lintel takes the images as rectified" "$tmp/err" || fail "distortion: no warning: $(cat "$tmp/err")"
printf 'fx: 500\nfy: 500\ncx: 320\ncy: 240\nfocal: 3\n' >"$tmp/calibrated/camera.yaml"
expect_output intrinsics-over-camera-yaml "fx 600.000  fy 601.000  cx 320.000  cy 240.000  depth scale 1000" -- info "$tmp/calibrated" -q --intrinsics 600,601,320,240,1000

# A truncated and a bit-flipped PNG: Lintel's line only (libpng printed its own beside it).
cp -r "$data/tum_single" "$tmp/truncated"
png="$tmp/truncated/depth/1.000000.png"
head -c 60000 "$data/tum_single/depth/1.000000.png" >"$png"
expect_error png-truncated "$png: not a readable image: truncated PNG: chunk 'IDAT' at byte 57461 runs past the end of the file" -- info "$tmp/truncated" -q
cp "$data/tum_single/depth/1.000000.png" "$png"
printf '\x55' | dd of="$png" bs=1 seek=50000 conv=notrunc status=none
expect_error png-bit-flipped "$png: not a readable image: corrupt PNG: chunk 'IDAT' at byte 49257: CRC mismatch" -- info "$tmp/truncated" -q
# Every chunk intact, one IDAT dropped: the CRCs hold, the image data does not.
python3 - "$data/tum_single/depth/1.000000.png" "$png" <<'PY'
import struct, sys
b = open(sys.argv[1], "rb").read()
at, out, idats = 8, b[:8], 0
while at < len(b):
    n = struct.unpack(">I", b[at:at + 4])[0]
    idats += b[at + 4:at + 8] == b"IDAT"
    if idats != 3 or b[at + 4:at + 8] != b"IDAT":
        out += b[at:at + 12 + n]
    at += 12 + n
open(sys.argv[2], "wb").write(out)
PY
expect_error png-idat-dropped "$png: not a readable image: corrupt PNG data (libpng error: " -- info "$tmp/truncated" -q

# Outputs are never a mix of two runs: simulate refuses a non-empty folder unless --force; map
# replaces its own earlier map as a whole and refuses somebody else's folder.
expect_error simulate-non-empty "$tmp/office: the folder is not empty; choose an empty folder or pass --force" -- simulate --preset office --seed 3 --out "$tmp/office" -q --duration 0.2
expect_output simulate-force "7 frames" -- simulate --preset single-room --seed 3 --out "$tmp/resim" -q --duration 0.2 --config "$tmp/small.yaml"
expect_output simulate-force "7 frames" -- simulate --preset single-room --seed 4 --out "$tmp/resim" -q --duration 0.2 --config "$tmp/small.yaml" --force
[ -z "$(ls -A "$tmp" | grep lintel-staging)" ] || fail "a staging folder was left behind: $(ls -A "$tmp")"
mkdir -p "$tmp/photos" && echo precious >"$tmp/photos/cat.txt"
expect_error map-foreign "$tmp/photos: the folder is not empty and holds no report.json of an earlier run; choose an empty folder or pass --force" -- map "$tmp/resim" --out "$tmp/photos" -q
[ -f "$tmp/photos/cat.txt" ] || fail "map-foreign touched the folder"
expect_output map-again "keyframes" -- map "$tmp/resim" --out "$tmp/remap" -q
echo stale >"$tmp/remap/stale.txt"
expect_output map-again "keyframes" -- map "$tmp/resim" --out "$tmp/remap" -q
[ ! -e "$tmp/remap/stale.txt" ] || fail "map-again kept a file of the earlier run beside the new ones"
expect_error map-unwritable "$tmp/photos/cat.txt: exists and is not a folder" -- map "$tmp/resim" --out "$tmp/photos/cat.txt" -q
# An unreadable frame is skipped, warned about and named in report.json; --strict stops there.
cp -r "$tmp/resim" "$tmp/corrupt"
bad=$(ls "$tmp/corrupt/rgb" | sed -n 3p)
echo "not a png" >"$tmp/corrupt/rgb/$bad"
expect_output map-unreadable-frame "1 unreadable" -- map "$tmp/corrupt" --out "$tmp/mcorrupt" -q
grep -qF "frame 2 skipped: $tmp/corrupt/rgb/$bad" "$tmp/err" || fail "map-unreadable-frame: no warning: $(cat "$tmp/err")"
grep -qF "rgb/$bad" "$tmp/mcorrupt/report.json" || fail "report.json does not name the unreadable frame"
expect_error map-strict "$tmp/corrupt/rgb/$bad" -- map "$tmp/corrupt" --out "$tmp/mstrict" --strict -q
# A simulated folder without ground_truth.json (written last) is half-written.
cp -r "$tmp/resim" "$tmp/half" && rm "$tmp/half/ground_truth.json"
expect_error half-written "$tmp/half: a simulated dataset without ground_truth.json" -- info "$tmp/half" -q

# Building models: what bim info reads, and one line for a file that is not a model.
expect_output bim-info "door         'Ground' inner door: hole 0.900 x 2.000 m" -- bim info "$data/bim/two_rooms_mm.ifc"
echo "solid cube" >"$tmp/cube.ifc"
expect_error bim-not-step "$tmp/cube.ifc: not an IFC STEP file (it does not start with ISO-10303-21;)" -- bim info "$tmp/cube.ifc"
expect_error bim-typo "unknown command 'inof' for 'bim'; did you mean 'info'?" -- bim inof x.ifc
expect_error bim-option-typo "unknown option '--jsno' for 'bim info'; did you mean '--json'?" -- bim info x.ifc --jsno

expect_error simulate-ifc-storey "no storey 'Attic' (the model has 'Ground', 'Upper')" -- simulate --ifc "$data/bim/two_rooms_mm.ifc" --storey Attic --out "$tmp/attic"
expect_error simulate-storey-alone "--storey needs --ifc" -- simulate --storey Ground --out "$tmp/attic"
expect_error simulate-ifc-no-walls "storey 'Upper' has no walls" -- simulate --ifc "$data/bim/two_rooms_mm.ifc" --storey Upper --out "$tmp/attic"
# bim check: a map too small to align with, a bad alignment file.
printf '{"format":"lintel-scene-graph","version":2,"keyframes":[],"walls":[],"grounds":[],"doors":[],"passages":[],"windows":[],"rooms":[],"floors":[],"edges":[]}' >"$tmp/empty_sg.json"
expect_error bim-check-no-walls "the map has too few walls to align with" -- bim check "$tmp/empty_sg.json" --ifc "$data/bim/two_rooms_mm.ifc"
expect_error map-bad-bim "$tmp/cube.ifc: not an IFC STEP file" -- map "$tmp/resim" --out "$tmp/mbim" --bim "$tmp/cube.ifc" -q
expect_error bim-check-storey-without-walls "storey 'Upper' has no walls to check a map against" -- bim check "$tmp/empty_sg.json" --ifc "$data/bim/two_rooms_mm.ifc" --storey Upper
echo '{"T_model_map": [[1,0,0,0]]}' >"$tmp/align.json"
expect_error bim-check-bad-align "$tmp/align.json: T_model_map: expected 4 rows of 4 numbers" -- bim check "$tmp/empty_sg.json" --ifc "$data/bim/two_rooms_mm.ifc" --align "$tmp/align.json"

if [ "$failures" -eq 0 ]; then echo "cli tests: all passed"; else echo "cli tests: $failures failed"; fi
[ "$failures" -eq 0 ]
