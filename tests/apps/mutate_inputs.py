#!/usr/bin/env python3
"""Mutation check of every input format Lintel reads (issue 11).

Takes valid inputs of each format and mutates one file at a time:
  - a tiny simulated TUM sequence (80 x 60): camera.yaml, class_map.yaml, rgb.txt, depth.txt,
    associations.txt, groundtruth.txt and PNG frames (rgb, depth, semantic) -> info, map;
  - the same frames as a 3DMatch / 7-Scenes folder: frame-*.pose.txt, camera-intrinsics.txt
    -> info, map;
  - the tiny map's trajectory -> map --poses; --intrinsics values -> info;
  - configs (config --dump, a small camera section) -> config --check, info, map, simulate;
  - a segmenter file and its tiny ONNX model (tests/data/segmenter) -> map --segmenter;
  - floor plans (docs/floorplan_example.json, the simulated office's) -> simulate --floorplan
    (0.2 s, the small camera);
  - scene graphs (a 6 s office walk's map, a hand-written three-room graph) -> eval, route; the
    walk's ground_truth.json -> eval.
Mutations: numbers made huge, tiny, negative, 0, nan or inf; values of the wrong type; keys
deleted, added or given twice; array items deleted, duplicated or emptied; ids swapped; strings
and tokens truncated; bits flipped; lines dropped, duplicated or swapped; files truncated or
emptied; PNG chunks dropped (CRCs kept right) or the image replaced by another size or type.
A run is flagged when it
  - exits with a code other than 0 or 1 (a crash, an abort, an internal error),
  - fails (exit 1) with a stderr that is not exactly one "lintel: error: ..." line,
  - lets a library print its own line ("libpng ..."), or
  - takes longer than --timeout seconds.
Deterministic for a seed. Python 3 standard library only.

Usage: mutate_inputs.py --lintel BUILD/lintel [--count N] [--seed S] [--work DIR] [--keep]
                        [--timeout S] [--budget S] [--only I,J] [--source-dir REPO]
Exit code 0 when no run was flagged, 1 otherwise (the flagged runs' inputs are kept in
WORK/failures/).
"""
import argparse
import collections
import json
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))

# A camera small enough that a simulated walk renders and maps in a fraction of a second, and
# one large enough that a 6 s walk maps walls, doors, passages and rooms (for the scene graph).
SMALL_CAMERA = "camera:\n  width: 80\n  height: 60\n  fx: 65.625\n  fy: 65.625\n  cx: 39.5\n  cy: 29.5\n"
MEDIUM_CAMERA = "camera:\n  width: 160\n  height: 120\n  fx: 131.25\n  fy: 131.25\n  cx: 79.5\n  cy: 59.5\n"

# Three rooms in a row, r0 - q0 - r1 - q1 (a closed door) - r2, closed in by outer walls.
ROOMS_GRAPH = {
    "format": "lintel-scene-graph", "version": 1, "keyframes": [],
    "walls": [
        {"id": "w0", "plane": [1, 0, 0, -4], "segment": [[4, 0, 0], [4, 4, 0]], "bottom": 0, "top": 2.7,
         "length": 4, "support_cells": 1, "keyframes": 3},
        {"id": "w1", "plane": [1, 0, 0, -8], "segment": [[8, 0, 0], [8, 4, 0]], "bottom": 0, "top": 2.7,
         "length": 4, "support_cells": 1, "keyframes": 3},
        {"id": "w2", "plane": [0, 1, 0, 0], "segment": [[0, 0, 0], [12, 0, 0]], "bottom": 0, "top": 2.7,
         "length": 12, "support_cells": 1, "keyframes": 3},
        {"id": "w3", "plane": [0, 1, 0, -4], "segment": [[0, 4, 0], [12, 4, 0]], "bottom": 0, "top": 2.7,
         "length": 12, "support_cells": 1, "keyframes": 3}],
    "grounds": [{"id": "g0", "plane": [0, 0, 1, 0], "height": 0, "area": 40, "keyframes": 3}],
    "doors": [{"id": "d0", "centroid": [8, 2, 1], "width": 0.9, "height": 2, "state": "closed", "wall": "w1",
               "plane": [1, 0, 0, -8], "closed_votes": 3, "open_votes": 0, "keyframes": 3}],
    "windows": [{"id": "n0", "centroid": [2, 4, 1.5], "width": 1, "height": 1, "wall": "w3"}],
    "floors": [{"id": "f0", "height": 0}],
    "passages": [
        {"id": "q0", "centroid": [4, 2, 1], "width": 1, "height": 2, "kind": "doorway", "traversable": True,
         "wall": "w0", "door": None, "confidence": 0.9,
         "evidence": {"traversals": 1, "opening": True, "door": False}},
        {"id": "q1", "centroid": [8, 2, 1], "width": 0.9, "height": 2, "kind": "doorway", "traversable": False,
         "wall": "w1", "door": "d0", "confidence": 0.9}],
    "rooms": [
        {"id": "r0", "polygon": [[0, 0], [4, 0], [4, 4], [0, 4]], "centroid": [2, 2], "area": 16, "kind": "room",
         "name": "office"},
        {"id": "r1", "polygon": [[4, 0], [8, 0], [8, 4], [4, 4]], "centroid": [6, 2], "area": 16,
         "kind": "corridor"},
        {"id": "r2", "polygon": [[8, 0], [12, 0], [12, 4], [8, 4]], "centroid": [10, 2], "area": 16,
         "kind": "room"}],
    "edges": [{"from": "q0", "to": "r0", "relation": "joins"}, {"from": "q0", "to": "r1", "relation": "joins"},
              {"from": "q1", "to": "r1", "relation": "joins"}, {"from": "q1", "to": "r2", "relation": "joins"},
              {"from": "q0", "to": "w0", "relation": "passage_in_wall"},
              {"from": "n0", "to": "w3", "relation": "window_in_wall"},
              {"from": "f0", "to": "r0", "relation": "floor_has_room"}]}

# Values a number is replaced by.
EXTREME_NUMBERS = ["1e308", "-1e308", "1e-308", "0", "-0", "-1", "1e9", "-1e9", "1e-9", "2147483648",
                   "-2147483649", "18446744073709551616", "0.5", "3", "nan", "inf", "-inf", "1e999"]
JSON_EXTREMES = [1e308, -1e308, 1e-308, 0, -1, 1e9, -1e9, 1e-9, 2147483648, -2147483649,
                 18446744073709551616, 0.5, 3, 1e300, -1e300, 10001, -10001, 101]
WRONG_TYPES = [None, "x", "", [], {}, True, [1, 2], {"a": 1}]
NUMBER = re.compile(r"(?<![A-Za-z_\d.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


# ---------------------------------------------------------------------------------------------
# Mutations. Each takes the file's bytes and a Random and returns (new bytes, description).

def flip_bits(data, rng):
    if not data:
        return b"\x00", "empty file -> one zero byte"
    out = bytearray(data)
    n = rng.choice([1, 1, 1, 2, 8])
    for _ in range(n):
        i = rng.randrange(len(out))
        out[i] ^= 1 << rng.randrange(8)
    return bytes(out), f"{n} bit(s) flipped"


def truncate(data, rng):
    if not data:
        return data, "empty file"
    cut = rng.choice([0, rng.randrange(len(data)), len(data) // 2, max(0, len(data) - rng.randrange(1, 40))])
    return data[:cut], f"truncated to {cut} of {len(data)} bytes"


def mutate_bytes(data, rng):
    return rng.choice([flip_bits, flip_bits, truncate])(data, rng)


def lines_of(data):
    return data.decode("utf-8", "replace").splitlines(keepends=True)


def drop_line(data, rng):
    lines = lines_of(data)
    if not lines:
        return data, "no line to drop"
    i = rng.randrange(len(lines))
    del lines[i]
    return "".join(lines).encode(), f"line {i + 1} dropped"


def duplicate_line(data, rng):
    lines = lines_of(data)
    if not lines:
        return data, "no line to duplicate"
    i = rng.randrange(len(lines))
    line = lines[i] if lines[i].endswith("\n") else lines[i] + "\n"
    j = rng.randrange(len(lines) + 1)
    lines.insert(j, line)
    return "".join(lines).encode(), f"line {i + 1} duplicated at {j + 1}"


def swap_lines(data, rng):
    lines = lines_of(data)
    if len(lines) < 2:
        return data, "no lines to swap"
    i, j = rng.sample(range(len(lines)), 2)
    lines[i], lines[j] = lines[j], lines[i]
    return "".join(lines).encode(), f"lines {i + 1} and {j + 1} swapped"


def replace_number(data, rng):
    text = data.decode("utf-8", "replace")
    spans = [m.span() for m in NUMBER.finditer(text)]
    if not spans:
        return data, "no number"
    a, b = rng.choice(spans)
    value = rng.choice(EXTREME_NUMBERS)
    return (text[:a] + value + text[b:]).encode(), f"number '{text[a:b]}' at char {a} -> {value}"


def truncate_token(data, rng):
    text = data.decode("utf-8", "replace")
    tokens = [m.span() for m in re.finditer(r"[^\s,:\[\]{}\"]{2,}", text)]
    if not tokens:
        return data, "no token"
    a, b = rng.choice(tokens)
    cut = rng.randrange(a, b)
    return (text[:cut] + text[b:]).encode(), f"token '{text[a:b]}' truncated to '{text[a:cut]}'"


TEXT_MUTATIONS = [flip_bits, truncate, drop_line, duplicate_line, swap_lines, replace_number, replace_number,
                  replace_number, truncate_token]


# JSON: structural mutations on the parsed document.
def json_paths(node, path=()):
    yield path, node
    if isinstance(node, dict):
        for k, v in node.items():
            yield from json_paths(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from json_paths(v, path + (i,))


def json_get(doc, path):
    for p in path:
        doc = doc[p]
    return doc


def path_text(path):
    return "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in path) or "."


def mutate_json_doc(doc, rng):
    entries = list(json_paths(doc))
    numbers = [(p, v) for p, v in entries if isinstance(v, (int, float)) and not isinstance(v, bool) and p]
    strings = [(p, v) for p, v in entries if isinstance(v, str) and p]
    containers = [(p, v) for p, v in entries if isinstance(v, (dict, list)) and v]
    ids = [v for p, v in strings if p[-1] in ("id", "wall", "door", "from", "to", "storey")]
    kind = rng.choice(["number", "number", "number", "wrong_type", "delete", "duplicate_item", "clear",
                       "truncate_string", "swap_id", "add_key"])
    if kind == "number" and numbers:
        p, v = rng.choice(numbers)
        new = rng.choice(JSON_EXTREMES)
        json_get(doc, p[:-1])[p[-1]] = new
        return f"{path_text(p)}: {v} -> {new}"
    if kind == "wrong_type" and len(entries) > 1:
        p, v = rng.choice(entries[1:])
        new = rng.choice(WRONG_TYPES)
        json_get(doc, p[:-1])[p[-1]] = new
        return f"{path_text(p)}: -> {json.dumps(new)}"
    if kind == "delete" and containers:
        p, v = rng.choice(containers)
        key = rng.choice(list(v.keys())) if isinstance(v, dict) else rng.randrange(len(v))
        del v[key]
        return f"{path_text(p + (key,))} deleted"
    if kind == "duplicate_item":
        lists = [(p, v) for p, v in containers if isinstance(v, list)]
        if lists:
            p, v = rng.choice(lists)
            i = rng.randrange(len(v))
            v.insert(rng.randrange(len(v) + 1), json.loads(json.dumps(v[i])))
            return f"{path_text(p + (i,))} duplicated"
    if kind == "clear" and containers:
        p, v = rng.choice(containers)
        v.clear()
        return f"{path_text(p)} emptied"
    if kind == "truncate_string" and strings:
        p, v = rng.choice(strings)
        new = v[:rng.randrange(len(v) + 1)]
        json_get(doc, p[:-1])[p[-1]] = new
        return f"{path_text(p)}: '{v}' -> '{new}'"
    if kind == "swap_id" and strings and ids:
        p, v = rng.choice([(p, v) for p, v in strings if p[-1] in ("id", "wall", "door", "from", "to", "storey")]
                          or strings)
        new = rng.choice(ids + ["w99", "q99", "r99", "d99", ""])
        json_get(doc, p[:-1])[p[-1]] = new
        return f"{path_text(p)}: '{v}' -> '{new}'"
    if kind == "add_key":
        dicts = [(p, v) for p, v in entries if isinstance(v, dict)]
        p, v = rng.choice(dicts)
        v["extra_key"] = 1
        return f"{path_text(p)}.extra_key added"
    p, v = rng.choice(numbers) if numbers else (None, None)
    if p is None:
        return "unchanged"
    json_get(doc, p[:-1])[p[-1]] = -v if v else 1e308
    return f"{path_text(p)}: {v} -> negated"


def duplicate_json_key(data, rng):
    text = data.decode("utf-8", "replace")
    pairs = [m for m in re.finditer(r'"([A-Za-z_]+)": ("[^"]*"|-?[\d.eE+-]+|true|false|null)', text)]
    if not pairs:
        return data, "no key"
    m = rng.choice(pairs)
    value = rng.choice(['"x"', "0", "-1", "1e308", "null", m.group(2)])
    return (text[:m.end()] + f', "{m.group(1)}": {value}' + text[m.end():]).encode(), \
        f"key '{m.group(1)}' given twice (second {value})"


def mutate_json(data, rng):
    if rng.random() < 0.1:
        return duplicate_json_key(data, rng)
    if rng.random() < 0.2:
        return rng.choice(TEXT_MUTATIONS)(data, rng)
    try:
        doc = json.loads(data)
    except ValueError:
        return rng.choice(TEXT_MUTATIONS)(data, rng)
    what = mutate_json_doc(doc, rng)
    return json.dumps(doc, indent=1).encode(), what


def duplicate_yaml_key(data, rng):
    lines = lines_of(data)
    keyed = [i for i, l in enumerate(lines) if re.match(r"\s*[^#\s][^:]*:", l)]
    if not keyed:
        return data, "no key"
    i = rng.choice(keyed)
    line = lines[i] if lines[i].endswith("\n") else lines[i] + "\n"
    lines.insert(i + 1, re.sub(r":.*", ": " + rng.choice(["1", "wall", "0", "-5", "x"]), line.rstrip("\n")) + "\n")
    return "".join(lines).encode(), f"key on line {i + 1} repeated"


def mutate_yaml(data, rng):
    return rng.choice(TEXT_MUTATIONS + [duplicate_yaml_key, duplicate_yaml_key])(data, rng)


# PNG: chunk-aware mutations as well as raw bytes.
def png_chunks(data):
    chunks, at = [], 8
    while at + 12 <= len(data):
        length = struct.unpack(">I", data[at:at + 4])[0]
        chunks.append((data[at + 4:at + 8], data[at + 8:at + 8 + length]))
        at += 12 + length
    return chunks


def png_bytes(chunks):
    out = b"\x89PNG\r\n\x1a\n"
    for kind, body in chunks:
        out += struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    return out


def encode_png(width, height, depth, colour, rng):
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[colour]
    row = width * channels * depth // 8
    raw = b"".join(b"\x00" + bytes(rng.randrange(256) for _ in range(row)) for _ in range(height))
    ihdr = struct.pack(">IIBBBBB", width, height, depth, colour, 0, 0, 0)
    return png_bytes([(b"IHDR", ihdr), (b"IDAT", zlib.compress(raw)), (b"IEND", b"")])


def mutate_png(data, rng):
    kind = rng.choice(["flip", "flip", "truncate", "drop_chunk", "other_image", "other_image", "empty"])
    if kind == "flip":
        return flip_bits(data, rng)
    if kind == "truncate":
        return truncate(data, rng)
    if kind == "empty":
        return b"", "empty file"
    chunks = png_chunks(data)
    if kind == "drop_chunk" and len(chunks) > 1:
        i = rng.randrange(len(chunks))
        return png_bytes(chunks[:i] + chunks[i + 1:]), f"chunk {chunks[i][0].decode('latin1')} dropped"
    width, height = struct.unpack(">II", chunks[0][1][:8]) if chunks else (8, 6)
    w, h = rng.choice([(width, height), (width + 1, height), (1, 1), (width, height // 2)])
    depth, colour = rng.choice([(8, 0), (16, 0), (8, 2), (16, 2), (8, 6), (8, 4)])
    return encode_png(w, h, depth, colour, rng), f"a valid {w}x{h} PNG, {depth}-bit colour type {colour}"


# ---------------------------------------------------------------------------------------------
# The inputs and how each is read.

class Lintel:
    def __init__(self, binary, timeout):
        self.binary, self.timeout = binary, timeout

    def run(self, args, cwd):
        start = time.monotonic()
        try:
            p = subprocess.run([self.binary] + args, cwd=cwd, capture_output=True, timeout=self.timeout)
            return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace"), \
                time.monotonic() - start
        except subprocess.TimeoutExpired:
            return None, "", "", time.monotonic() - start


def simulate_and_map(lintel, base, name, camera, seed, duration):
    """A simulated office walk and its map, made once (kept in the work folder)."""
    config = os.path.join(base, f"{name}.yaml")
    with open(config, "w") as f:
        f.write(camera)
    seq, mapped = os.path.join(base, name), os.path.join(base, name + "-map")
    if not os.path.exists(os.path.join(seq, "ground_truth.json")):
        rc, _, err, _ = lintel.run(["simulate", "--preset", "office", "--seed", str(seed), "--duration", str(duration),
                                    "--config", config, "--out", seq, "-q"], base)
        if rc != 0:
            sys.exit(f"mutate_inputs: simulate failed: {err}")
    if not os.path.exists(os.path.join(mapped, "scene_graph.json")):
        rc, _, err, _ = lintel.run(["map", seq, "--out", mapped, "-q"], base)
        if rc != 0:
            sys.exit(f"mutate_inputs: map failed: {err}")
    return seq, mapped


def make_frame_folder(seq, dest):
    """The tiny sequence as a 3DMatch / 7-Scenes frame folder: frame-XXXXXX.{color,depth}.png
    (links), .pose.txt from the ground truth, camera-intrinsics.txt from camera.yaml."""
    os.makedirs(dest, exist_ok=True)
    with open(os.path.join(seq, "associations.txt")) as f:
        pairs = [l.split() for l in f if l.strip() and not l.startswith("#")]
    with open(os.path.join(seq, "groundtruth.txt")) as f:
        poses = [list(map(float, l.split())) for l in f if l.strip() and not l.startswith("#")]
    for i, (t_rgb, rgb, t_depth, depth) in enumerate(pairs):
        stem = os.path.join(dest, f"frame-{i:06d}")
        for src, suffix in ((rgb, ".color.png"), (depth, ".depth.png")):
            if not os.path.lexists(stem + suffix):
                os.symlink(os.path.join(seq, src), stem + suffix)
        t, x, y, z, qx, qy, qz, qw = min(poses, key=lambda p: abs(p[0] - float(t_rgb)))
        r = [[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
             [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
             [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)]]
        with open(stem + ".pose.txt", "w") as f:
            for row, tr in zip(r, (x, y, z)):
                f.write(" ".join(f"{v:.9f}" for v in row) + f" {tr:.9f}\n")
            f.write("0 0 0 1\n")
    with open(os.path.join(dest, "camera-intrinsics.txt"), "w") as f:
        f.write("65.625 0 39.5\n0 65.625 29.5\n0 0 1\n")


def setup_base(lintel, base, source_dir):
    """The valid inputs: a tiny simulated sequence (to map on every run), a richer walk's scene
    graph and ground truth, a hand-written scene graph, configs and floor plans."""
    os.makedirs(base, exist_ok=True)
    tiny, _ = simulate_and_map(lintel, base, "tiny", SMALL_CAMERA, 3, 0.6)
    rich, rich_map = simulate_and_map(lintel, base, "rich", MEDIUM_CAMERA, 2, 6)
    make_frame_folder(tiny, os.path.join(base, "frames"))
    with open(os.path.join(base, "rooms.json"), "w") as f:
        json.dump(ROOMS_GRAPH, f, indent=1)
    rc, out, err, _ = lintel.run(["config", "--dump"], base)
    with open(os.path.join(base, "config.yaml"), "w") as f:
        f.write(out)
    shutil.copy(os.path.join(source_dir, "docs", "floorplan_example.json"), os.path.join(base, "floorplan_example.json"))
    shutil.copytree(os.path.join(source_dir, "tests", "data", "segmenter"), os.path.join(base, "segmenter"),
                    dirs_exist_ok=True)
    return tiny


def first_png(seq, folder):
    names = sorted(n for n in os.listdir(os.path.join(seq, folder)) if n.endswith(".png"))
    return os.path.join(folder, names[len(names) // 2])


def make_dataset(seq, dest, mutated_rel, data, leave_out=()):
    """A copy of the sequence made of links, with the one file at mutated_rel replaced by data."""
    os.makedirs(dest)
    for entry in sorted(os.listdir(seq)):
        if entry in leave_out:
            continue
        src = os.path.join(seq, entry)
        if os.path.isdir(src):
            inside = mutated_rel is not None and mutated_rel.startswith(entry + "/")
            if not inside:
                os.symlink(src, os.path.join(dest, entry))
                continue
            os.makedirs(os.path.join(dest, entry))
            for name in os.listdir(src):
                os.symlink(os.path.join(src, name), os.path.join(dest, entry, name))
        elif entry.endswith(".txt") or entry.endswith(".yaml"):
            shutil.copy(src, os.path.join(dest, entry))  # small; a mutated copy replaces one
        else:
            os.symlink(src, os.path.join(dest, entry))
    if mutated_rel is not None:
        target = os.path.join(dest, mutated_rel)
        if os.path.lexists(target):
            os.remove(target)
        with open(target, "wb") as f:
            f.write(data)


def targets(base, seq):
    """(name, original file, mutator, build(run_dir, mutated_path, data) -> argument lists)."""
    small = os.path.join(base, "tiny.yaml")
    gt = os.path.join(base, "rich", "ground_truth.json")
    sg = os.path.join(base, "rich-map", "scene_graph.json")
    rooms = os.path.join(base, "rooms.json")
    frames = os.path.join(base, "frames")

    def in_dataset(rel, leave_out=()):
        def build(run, path, data):
            ds = os.path.join(run, "ds")
            make_dataset(seq, ds, rel, data, leave_out)
            return [["info", ds, "-q", "--sample", "0"], ["map", ds, "--out", os.path.join(run, "m"), "-q"]]
        return build

    def in_frame_folder(rel):
        def build(run, path, data):
            ds = os.path.join(run, "ds")
            make_dataset(frames, ds, rel, data)
            return [["info", ds, "-q", "--sample", "0"], ["map", ds, "--out", os.path.join(run, "m"), "-q"]]
        return build

    def simulate(run, path, data):
        return [["simulate", "--floorplan", path, "--out", os.path.join(run, "s"), "--duration", "0.2",
                 "--config", small, "-q", "--no-noise"]]

    def scene_graph(run, path, data):
        return [["eval", path, gt, "--out", os.path.join(run, "metrics.json")],
                ["route", path, "--from", "r0", "--to", "r2", "--through-closed-doors",
                 "--svg", os.path.join(run, "route.svg")]]

    def truth(run, path, data):
        return [["eval", sg, path], ["eval", rooms, path]]

    def with_dataset(make_commands):
        def build(run, path, data):
            ds = os.path.join(run, "ds")
            make_dataset(seq, ds, None, None)
            return make_commands(run, ds, path, data)
        return build

    config = with_dataset(lambda run, ds, path, data: [
        ["config", "--check", path], ["info", ds, "-q", "--config", path],
        ["map", ds, "--out", os.path.join(run, "m"), "-q", "--config", path],
        ["simulate", "--preset", "single-room", "--duration", "0.2", "--config", path,
         "--out", os.path.join(run, "s"), "-q"]])
    class_map = with_dataset(lambda run, ds, path, data: [
        ["info", ds, "-q", "--labels", os.path.join(seq, "semantic"), "--class-map", path],
        ["map", ds, "--out", os.path.join(run, "m"), "-q", "--class-map", path]])
    poses = with_dataset(lambda run, ds, path, data: [
        ["map", ds, "--out", os.path.join(run, "m"), "-q", "--poses", path]])
    def segmenter(run, ds, path, data):
        # The file and its model side by side in the run folder: one of them is the mutated one.
        for name in ("colour_classes.yaml", "colour_classes.onnx"):
            if not os.path.exists(os.path.join(run, name)):
                shutil.copy(os.path.join(base, "segmenter", name), os.path.join(run, name))
        return [["map", ds, "--out", os.path.join(run, "m"), "-q",
                 "--segmenter", os.path.join(run, "colour_classes.yaml")]]
    segmenter = with_dataset(segmenter)
    intrinsics = with_dataset(lambda run, ds, path, data: [
        ["info", ds, "-q", "--intrinsics", data.decode("utf-8", "replace").strip().replace("\n", ",")]])

    lists = ("associations.txt",)  # without it rgb.txt and depth.txt are read
    out = [
        ("floorplan.json (example)", os.path.join(base, "floorplan_example.json"), mutate_json, simulate),
        ("floorplan.json (office)", os.path.join(seq, "floorplan.json"), mutate_json, simulate),
        ("scene_graph.json (rooms)", rooms, mutate_json, scene_graph),
        ("scene_graph.json (map)", sg, mutate_json, scene_graph),
        ("ground_truth.json", gt, mutate_json, truth),
        ("camera.yaml", os.path.join(seq, "camera.yaml"), mutate_yaml, in_dataset("camera.yaml")),
        ("class_map.yaml", os.path.join(seq, "semantic", "class_map.yaml"), mutate_yaml, class_map),
        ("config.yaml (dump)", os.path.join(base, "config.yaml"), mutate_yaml, config),
        ("config.yaml (camera)", small, mutate_yaml, config),
        ("segmenter .yaml", os.path.join(base, "segmenter", "colour_classes.yaml"), mutate_yaml, segmenter),
        ("segmenter .onnx", os.path.join(base, "segmenter", "colour_classes.onnx"), mutate_bytes, segmenter),
        ("rgb.txt", os.path.join(seq, "rgb.txt"), rng_text, in_dataset("rgb.txt", lists)),
        ("depth.txt", os.path.join(seq, "depth.txt"), rng_text, in_dataset("depth.txt", lists)),
        ("associations.txt", os.path.join(seq, "associations.txt"), rng_text, in_dataset("associations.txt")),
        ("groundtruth.txt", os.path.join(seq, "groundtruth.txt"), rng_text, in_dataset("groundtruth.txt")),
        ("trajectory (--poses)", os.path.join(base, "tiny-map", "trajectory.txt"), rng_text, poses),
        ("--intrinsics", None, None, intrinsics),
        ("frame-*.pose.txt", os.path.join(frames, "frame-000004.pose.txt"), rng_text,
         in_frame_folder("frame-000004.pose.txt")),
        ("camera-intrinsics.txt", os.path.join(frames, "camera-intrinsics.txt"), rng_text,
         in_frame_folder("camera-intrinsics.txt")),
    ]
    for folder in ("rgb", "depth", "semantic"):
        rel = first_png(seq, folder)
        out.append((f"PNG ({folder})", os.path.join(seq, rel), mutate_png, in_dataset(rel)))
    return out


def rng_text(data, rng):
    return rng.choice(TEXT_MUTATIONS)(data, rng)


def intrinsics_text(rng):
    values = ["65.625", "65.625", "39.5", "29.5"]
    if rng.random() < 0.3:
        values.append("5000")
    i = rng.randrange(len(values))
    values[i] = rng.choice(EXTREME_NUMBERS + ["", "x", "1,2"])
    return ("\n".join(values)).encode(), f"--intrinsics value {i} -> {values[i]!r}"


# ---------------------------------------------------------------------------------------------

def classify(rc, err, seconds, timeout):
    """The problems of one run, as short kinds; empty when the run behaved."""
    problems = []
    lines = err.splitlines()
    if rc is None:
        return [f"took longer than {timeout:g} s"]
    if rc not in (0, 1):
        problems.append(f"exit code {rc}" + (" (internal error)" if "internal error" in err else ""))
    if rc == 1 and (len(lines) != 1 or not lines[0].startswith("lintel: error: ")):
        warnings = sum(1 for l in lines if l.startswith("warning: "))
        problems.append("stderr is not one error line" + (f" ({warnings} warning line(s) before it)" if warnings else ""))
    if any(l.startswith("libpng") for l in lines):
        problems.append("libpng printed its own line")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lintel", required=True)
    ap.add_argument("--count", type=int, default=200, help="mutations to run")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--work", help="work folder (default: a temporary one, removed unless --keep)")
    ap.add_argument("--keep", action="store_true")
    ap.add_argument("--timeout", type=float, default=30.0, help="seconds a run may take")
    ap.add_argument("--budget", type=float, default=0, help="stop after this many seconds (0: no limit)")
    ap.add_argument("--source-dir", default=os.path.normpath(os.path.join(HERE, "..", "..")))
    ap.add_argument("--only", help="run only these mutations (comma-separated indices, as flagged)")
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args()

    lintel = Lintel(os.path.abspath(args.lintel), args.timeout)
    work = args.work or tempfile.mkdtemp(prefix="lintel-mutate-")
    os.makedirs(work, exist_ok=True)
    base = os.path.join(work, "base")
    seq = setup_base(lintel, base, args.source_dir)
    all_targets = targets(base, seq)
    rng = random.Random(args.seed)
    only = {int(x) for x in args.only.split(",")} if args.only else None
    failures_dir = os.path.join(work, "failures")
    shutil.rmtree(failures_dir, ignore_errors=True)
    shutil.rmtree(os.path.join(work, "runs"), ignore_errors=True)

    start = time.monotonic()
    runs, mutations = 0, 0
    failures = []
    by_kind = collections.Counter()
    per_target = collections.Counter()
    exits = collections.Counter()
    for i in range(args.count):
        if args.budget and time.monotonic() - start > args.budget:
            break
        name, original, mutator, build = all_targets[i % len(all_targets)]
        if original is None:
            data, what = intrinsics_text(rng)
        else:
            with open(original, "rb") as f:
                data, what = mutator(f.read(), rng)
        if only is not None and i not in only:
            continue  # the mutation was drawn (the same random sequence), not run
        run_dir = os.path.join(work, "runs", str(i))
        os.makedirs(run_dir)
        path = os.path.join(run_dir, os.path.basename(original) if original else "intrinsics.txt")
        with open(path, "wb") as f:
            f.write(data)
        mutations += 1
        per_target[name] += 1
        for cmd in build(run_dir, path, data):
            rc, out, err, seconds = lintel.run(cmd, run_dir)
            runs += 1
            exits[rc] += 1
            problems = classify(rc, err, seconds, args.timeout)
            if args.verbose:
                print(f"[{i}] {name}: {what}: lintel {' '.join(cmd[:1])} -> {rc} {err.strip()[:160]}")
            if problems:
                keep = os.path.join(failures_dir, f"{i:05d}")
                os.makedirs(keep, exist_ok=True)
                shutil.copy(path, keep)
                with open(os.path.join(keep, "run.txt"), "w") as f:
                    f.write(f"{name}: {what}\nlintel {' '.join(cmd)}\nexit {rc}, {seconds:.1f} s\n--- stderr\n{err}")
                for p in problems:
                    by_kind[p] += 1
                failures.append((i, name, what, cmd, rc, problems, err))
        shutil.rmtree(run_dir, ignore_errors=True)
        if (i + 1) % 100 == 0:
            print(f"mutate_inputs: {i + 1} mutations, {runs} runs, {len(failures)} flagged, "
                  f"{time.monotonic() - start:.0f} s", flush=True)

    elapsed = time.monotonic() - start
    print(f"mutate_inputs: seed {args.seed}: {mutations} mutations, {runs} runs in {elapsed:.0f} s; "
          f"exit codes {dict(sorted(exits.items(), key=lambda kv: str(kv[0])))}")
    print("mutate_inputs: mutations per input: " + ", ".join(f"{k} {v}" for k, v in per_target.items()))
    if not failures:
        print("mutate_inputs: no run flagged")
    else:
        print(f"mutate_inputs: {len(failures)} runs flagged:")
        for kind, n in by_kind.most_common():
            print(f"  {n:5d}  {kind}")
        for i, name, what, cmd, rc, problems, err in failures[:40]:
            first = err.strip().splitlines()[:3]
            print(f"  [{i}] {name}: {what}: lintel {cmd[0]}: {'; '.join(problems)}: {' | '.join(first)[:300]}")
        print(f"mutate_inputs: inputs of flagged runs in {failures_dir}")
    if not args.work and not args.keep and not failures:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
