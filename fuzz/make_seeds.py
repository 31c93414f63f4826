#!/usr/bin/env python3
"""Writes fuzz/seeds/<harness>/: small valid inputs for each harness, cut from tests/data and
from what Lintel writes (a fuzzer mutates faster from small seeds). Run from the checkout:
    python3 fuzz/make_seeds.py build/lintel
Standard library only; the seeds are committed, so run it again only to change them."""
import json, os, struct, subprocess, sys, tempfile, zlib

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
seeds = os.path.join(root, "fuzz", "seeds")
lintel = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "lintel")


def put(harness, name, data):
    os.makedirs(os.path.join(seeds, harness), exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(seeds, harness, name), mode) as f:
        f.write(data)


def read(*path):
    with open(os.path.join(root, *path)) as f:
        return f.read()


# A scene graph: the office fixture with its first 4 keyframes and the edges that remain.
g = json.loads(read("tests", "data", "view", "office", "scene_graph.json"))
g["keyframes"] = g["keyframes"][:4]
kept = {k["id"] for k in g["keyframes"]}
g["edges"] = [e for e in g["edges"] if not (e["from"].startswith("k") and e["from"] not in kept)]
put("fuzz_scene_graph_json", "office_small.json", json.dumps(g, indent=1))

put("fuzz_tum_trajectory", "slambook2.txt", read("tests", "data", "slambook2", "groundtruth.txt"))
put("fuzz_tum_trajectory", "office_head.txt",
    "".join(read("tests", "data", "view", "office", "trajectory.txt").splitlines(True)[:12]))
put("fuzz_tum_lists", "one_frame.txt", "# color images\n# timestamp filename\n1.000000 rgb/1.png\n")
put("fuzz_tum_lists", "slambook2_rgb.txt", read("tests", "data", "slambook2", "rgb.txt"))
put("fuzz_associations", "two_frames.txt",
    "# t_rgb rgb t_depth depth\n1.000000 rgb/1.png 1.001000 depth/1.png\n"
    "1.033333 rgb/1.png 1.034000 depth/1.png\n")
put("fuzz_matrix_files", "intrinsics.txt", "525.0 0.0 319.5\n0.0 525.0 239.5\n0.0 0.0 1.0\n")
put("fuzz_matrix_files", "pose.txt",
    "0.0 -1.0 0.0 1.5\n1.0 0.0 0.0 -0.25\n0.0 0.0 1.0 1.4\n0.0 0.0 0.0 1.0\n")
put("fuzz_alignment_json", "alignment.json",
    json.dumps({"T_model_map": [[0, -1, 0, 2.5], [1, 0, 0, -1], [0, 0, 1, 0], [0, 0, 0, 1]]}))
put("fuzz_ifc", "two_rooms_mm.ifc", read("tests", "data", "bim", "two_rooms_mm.ifc"))
put("fuzz_camera_yaml", "slambook2.yaml", read("tests", "data", "slambook2", "camera.yaml"))
put("fuzz_class_map", "class_map.yaml",
    "# label value: class\n0: other\n1: wall\n2: floor\n3: ceiling\n12: door\n13: window\n")
put("fuzz_segmenter_yaml", "colour_classes.yaml",
    read("tests", "data", "segmenter", "colour_classes.yaml"))

# A PLY as lintel map writes it: x y z float, red green blue uchar, label ushort.
header = ("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
          "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
          "property uchar blue\nproperty ushort label\nend_header\n").encode()
body = b"".join(struct.pack("<fffBBBH", i, 0.5 * i, 1.0, 200, 100, i, 1) for i in range(3))
put("fuzz_ply", "three_points.ply", header + body)


def png(width, height, bit_depth, colour_type, channels):
    row = bytes([0]) + bytes(range(width * channels * bit_depth // 8))
    raw = row * height
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw))
            + chunk(b"IEND", b""))


put("fuzz_png", "rgb_4x3.png", png(4, 3, 8, 2, 3))
put("fuzz_png", "depth16_4x3.png", png(4, 3, 16, 0, 1))
put("fuzz_png", "labels8_4x3.png", png(4, 3, 8, 0, 1))

# A floor plan, a ground truth and a configuration as lintel simulate and config write them.
with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "sim")
    subprocess.run([lintel, "simulate", "--preset", "single-room", "--seed", "1", "--duration",
                    "0.2", "--no-noise", "-q", "--out", out], check=True)
    put("fuzz_floorplan_json", "single_room.json", open(os.path.join(out, "floorplan.json")).read())
    gt = json.load(open(os.path.join(out, "ground_truth.json")))
    put("fuzz_ground_truth_json", "single_room.json", json.dumps(gt, indent=1))
config = subprocess.run([lintel, "config", "--dump"], check=True, capture_output=True, text=True)
put("fuzz_config_yaml", "defaults.yaml", config.stdout)
put("fuzz_config_yaml", "small.yaml", "mapping:\n  wall_max_thickness: 0.4\nrooms:\n  cell: 0.05\n")
