#!/usr/bin/env python3
"""Killed mid-write (issue 17): `lintel map` SIGKILLed at random moments, 50 times, over a
folder that holds a complete earlier map. After every kill the folder must hold either the
previous complete outputs or the new complete ones, never a torn file or a mix: every output is
byte-identical to a complete run's (the same input maps to the same bytes), but report.json,
whose timings differ, which must be whole JSON with its format.
    kill_outputs.py LINTEL [--kills 50] [--seed 1]
Standard library only."""
import argparse, json, os, random, shutil, signal, subprocess, sys, tempfile, time

OUTPUTS = ["scene_graph.json", "scene_graph.dot", "floorplan.svg", "walls.ply", "trajectory.txt"]


def run(cmd):
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def check_folder(out, reference, kill):
    problems = []
    for name in OUTPUTS:
        path = os.path.join(out, name)
        if not os.path.isfile(path):
            problems.append(f"kill {kill}: {name} is missing")
        elif open(path, "rb").read() != reference[name]:
            problems.append(f"kill {kill}: {name} differs from a complete run's ({os.path.getsize(path)} bytes)")
    try:
        report = json.load(open(os.path.join(out, "report.json")))
        if report.get("format") != "lintel-map-report":
            problems.append(f"kill {kill}: report.json has format {report.get('format')!r}")
    except (OSError, ValueError) as e:
        problems.append(f"kill {kill}: report.json: {e}")
    return problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("lintel")
    ap.add_argument("--kills", type=int, default=50)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    with tempfile.TemporaryDirectory() as tmp:
        sim, out = os.path.join(tmp, "sim"), os.path.join(tmp, "map")
        run([args.lintel, "simulate", "--preset", "single-room", "--seed", "3", "--duration", "1.5",
             "--out", sim, "-q"])
        cmd = [args.lintel, "map", sim, "--poses", os.path.join(sim, "groundtruth.txt"), "--out", out,
               "--force", "-q"]
        start = time.monotonic()
        run(cmd)
        full = time.monotonic() - start
        reference = {name: open(os.path.join(out, name), "rb").read() for name in OUTPUTS}
        problems, finished = [], 0
        for kill in range(args.kills):
            # Anywhere in a whole run, a little past its end too (then it finished).
            delay = rng.uniform(0, 1.1 * full)
            p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            time.sleep(delay)
            p.send_signal(signal.SIGKILL)
            if p.wait() == 0:
                finished += 1
            problems += check_folder(out, reference, kill)
        leftovers = [n for n in os.listdir(tmp) if n not in ("sim", "map")]
    print(f"kill_outputs: {args.kills} kills over {full:.2f} s runs ({finished} had finished); "
          f"{len(leftovers)} staging folders left beside the map by killed runs")
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
