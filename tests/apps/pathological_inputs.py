#!/usr/bin/env python3
"""Pathological but well-formed input (issue 17): each case is a file that is valid but huge, run
through the command that reads it, with its peak resident memory measured. A case passes when
the command either works or stops with exit 1 and one error line naming the file and the limit,
and its memory stays under the case's bound (never an out-of-memory kill):

  - a 20,000 x 20,000 16-bit depth PNG in a dataset (`lintel map`): refused before decoding;
  - a trajectory of 1,000,000 poses (`lintel map --poses` on a short walk);
  - a scene graph of 100,000 walls (`lintel view`, `lintel route`);
  - a dataset of 50,000 frames (`lintel info`, `lintel map` on its true poses).

    pathological_inputs.py LINTEL [--scale 1.0]

--scale shrinks the big counts (the trajectory, the walls, the frames) for a quick run; the
PNG is always 20,000 x 20,000. Prints a table: case, command, exit, seconds, peak MiB, bound,
what it said. Standard library only (the PNG is written with zlib, row by row)."""
import argparse, json, os, shutil, struct, subprocess, sys, tempfile, time, zlib


def png(path, width, height, colour_type, bit_depth, row_pixels=None):
    """A PNG whose every row is `row_pixels` (zeros when None), compressed row by row: a
    20,000 x 20,000 image is never whole in memory. Colour type 0 is grey, 2 RGB."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    channels = 3 if colour_type == 2 else 1
    row = b"\0" + (row_pixels or b"\0" * (width * channels * bit_depth // 8))
    z = zlib.compressobj(9)
    idat = b"".join(z.compress(row) for _ in range(height)) + z.flush()
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)))
        f.write(chunk(b"IDAT", idat))
        f.write(chunk(b"IEND", b""))


def measured(cmd):
    """Runs `cmd`; returns (exit, seconds, peak MiB, stderr lines). The peak is the child's own
    (wait4's rusage; Linux gives ru_maxrss in KiB); a signal is exit 128 + its number."""
    with tempfile.TemporaryFile("w+") as err:
        start = time.monotonic()
        child = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err, text=True)
        _, status, usage = os.wait4(child.pid, 0)
        child.returncode = os.waitstatus_to_exitcode(status)
        seconds = time.monotonic() - start
        code = child.returncode if child.returncode >= 0 else 128 - child.returncode
        err.seek(0)
        lines = [l for l in err.read().splitlines() if l.strip()]
    return code, seconds, usage.ru_maxrss / 1024, lines


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("lintel")
    ap.add_argument("--scale", type=float, default=1.0)
    args = ap.parse_args()
    lintel = os.path.abspath(args.lintel)
    rows, problems = [], []

    def case(name, cmd, bound_mib, must_fail_naming=None, must_work=False):
        code, seconds, peak, lines = measured(cmd)
        said = lines[-1] if lines else ""
        rows.append((name, " ".join([os.path.basename(cmd[0])] + cmd[1:2]), code, seconds, peak,
                     bound_mib, said))
        if code not in (0, 1):
            problems.append(f"{name}: exit {code} (a crash or a signal): {said}")
        if peak > bound_mib:
            problems.append(f"{name}: peak memory {peak:.0f} MiB over {bound_mib} MiB")
        if must_work and code != 0:
            problems.append(f"{name}: failed: {said}")
        if must_fail_naming is not None:
            if code != 1 or len(lines) != 1 or not all(n in lines[0] for n in must_fail_naming):
                problems.append(f"{name}: expected one error line naming {must_fail_naming}, "
                                f"got exit {code}: {lines[:3]}")
        if code == 1 and len(lines) > 1:
            problems.append(f"{name}: {len(lines)} error lines: {lines[:3]}")

    with tempfile.TemporaryDirectory() as tmp:
        walk = os.path.join(tmp, "walk")
        subprocess.run([lintel, "simulate", "--preset", "single-room", "--seed", "3", "--duration",
                        "1", "--out", walk, "-q"], check=True, stdout=subprocess.DEVNULL)
        gt = [l for l in open(os.path.join(walk, "groundtruth.txt")) if not l.startswith("#")]

        # A 20,000 x 20,000 depth frame: as the first frame (read when the dataset is opened,
        # for its size), then as a later one (skipped like any unreadable frame, or the end of
        # a --strict run).
        for position, name in ((0, "first"), (2, "third")):
            big = os.path.join(tmp, f"big-{name}")
            shutil.copytree(walk, big)
            depth = sorted(os.listdir(os.path.join(big, "depth")))[position]
            huge = os.path.join(big, "depth", depth)
            png(huge, 20000, 20000, 0, 16)
            case(f"20000 x 20000 PNG, {name} frame, --strict",
                 [lintel, "map", big, "--out", os.path.join(tmp, f"m1-{name}"), "-q", "--strict"],
                 300, must_fail_naming=[huge, "20000 x 20000"])
            if position:
                out = os.path.join(tmp, "m1-skipped")
                case(f"20000 x 20000 PNG, {name} frame", [lintel, "map", big, "--out", out, "-q"],
                     300, must_work=True)
                report = json.load(open(os.path.join(out, "report.json")))
                skipped = report["skipped_frames"]["unreadable"]
                if len(skipped) != 1 or huge not in skipped[0]:
                    problems.append(f"the oversized {name} frame is not the one listed as "
                                    f"unreadable in report.json: {skipped}")

        # A million poses: the walk's own, then the same poses again at later timestamps.
        n_poses = int(1_000_000 * args.scale)
        traj = os.path.join(tmp, "million.txt")
        with open(traj, "w") as f:
            t0 = float(gt[0].split()[0])
            for i in range(n_poses):
                fields = gt[i % len(gt)].split()
                f.write(f"{t0 + i / 30.0:.6f} " + " ".join(fields[1:]) + "\n")
        case(f"{n_poses:,}-pose trajectory",
             [lintel, "map", walk, "--poses", traj, "--out", os.path.join(tmp, "m2"), "-q"], 800,
             must_work=True)

        # A scene graph of 100,000 walls: the walk's map, its walls repeated along x.
        m0 = os.path.join(tmp, "m0")
        subprocess.run([lintel, "map", walk, "--out", m0, "-q"], check=True, stdout=subprocess.DEVNULL)
        g = json.load(open(os.path.join(m0, "scene_graph.json")))
        n_walls = int(100_000 * args.scale)
        graph = os.path.join(tmp, "walls.json")
        write_many_walls(g, n_walls, graph)
        case(f"{n_walls:,}-wall scene graph (view)",
             [lintel, "view", graph, "-o", os.path.join(tmp, "walls.html")], 2000, must_work=True)
        case(f"{n_walls:,}-wall scene graph (route)",
             [lintel, "route", graph, "--from", "r0", "--to", "r0"], 1000, must_work=True)

        # 50,000 frames of 64 x 48 (a small camera: the count is what is tested, not decoding),
        # one wall 2 m ahead, standing still.
        n_frames = int(50_000 * args.scale)
        many = os.path.join(tmp, "many")
        for sub in ("rgb", "depth"):
            os.makedirs(os.path.join(many, sub))
        png(os.path.join(many, "rgb", "0.png"), 64, 48, 2, 8, b"\x80\x70\x60" * 64)
        png(os.path.join(many, "depth", "0.png"), 64, 48, 0, 16, struct.pack(">H", 10000) * 64)
        with open(os.path.join(many, "camera.yaml"), "w") as f:
            f.write("width: 64\nheight: 48\nfx: 52.5\nfy: 52.5\ncx: 31.5\ncy: 23.5\n"
                    "depth_scale: 5000\n")
        with open(os.path.join(many, "rgb.txt"), "w") as r, \
                open(os.path.join(many, "depth.txt"), "w") as d, \
                open(os.path.join(many, "groundtruth.txt"), "w") as p:
            for i in range(n_frames):
                t = f"{1000 + i / 30.0:.6f}"
                r.write(f"{t} rgb/0.png\n")
                d.write(f"{t} depth/0.png\n")
                p.write(f"{t} 0 0 1.4 0 0 0 1\n")
        case(f"{n_frames:,}-frame dataset (info)", [lintel, "info", many], 500, must_work=True)
        case(f"{n_frames:,}-frame dataset (map)",
             [lintel, "map", many, "--out", os.path.join(tmp, "m3"), "-q"], 500, must_work=True)

    print(f"{'case':36s} {'command':12s} {'exit':>4s} {'s':>7s} {'peak MiB':>8s} {'bound':>6s}  said")
    for name, cmd, code, seconds, peak, bound, said in rows:
        print(f"{name:36s} {cmd:12s} {code:4d} {seconds:7.1f} {peak:8.0f} {bound:6d}  {said[:110]}")
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


def write_many_walls(graph, n, path):
    """`graph` with its walls copied until there are n, copy k shifted on a 10 m grid (a building
    of 300 x 300 m and more): plane [a, b, c, d] moved by (dx, dy) has d - a dx - b dy."""
    original = graph["walls"]
    walls = []
    for k in range(n):
        w = dict(original[k % len(original)])
        copy = k // len(original)
        dx, dy = (copy % 300) * 10.0, (copy // 300) * 10.0
        a, b, c, d = w["plane"]
        w["plane"] = [a, b, c, d - a * dx - b * dy]
        w["segment"] = [[p[0] + dx, p[1] + dy, p[2]] for p in w["segment"]]
        w["id"] = w["id"] if copy == 0 else f"w{len(original) + k}"
        walls.append(w)
    graph = dict(graph, walls=walls)
    with open(path, "w") as f:
        json.dump(graph, f)


if __name__ == "__main__":
    sys.exit(main())
