#!/usr/bin/env python3
"""Killed mid-write (issue 17): `lintel map` SIGKILLed at random moments, 50 times, over a
folder that holds a complete map of another walk. After every kill the folder must hold either
that earlier map or the new one, whole: every output byte-identical to one complete run's and
all of them to the same run's (never a torn file, never a mix), report.json whole JSON. Half the
kills fall in the last tenth of a run, where the outputs are written and swapped in.
    kill_outputs.py LINTEL [--kills 50] [--seed 1]
Standard library only."""
import argparse, json, os, random, shutil, signal, subprocess, sys, tempfile, time

OUTPUTS = ["scene_graph.json", "scene_graph.dot", "floorplan.svg", "walls.ply", "trajectory.txt"]


def run(cmd):
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def check_folder(out, references, kill):
    problems = []
    found = set()
    for name in OUTPUTS:
        path = os.path.join(out, name)
        if not os.path.isfile(path):
            problems.append(f"kill {kill}: {name} is missing")
            continue
        data = open(path, "rb").read()
        which = [k for k, ref in references.items() if ref[name] == data]
        if not which:
            problems.append(f"kill {kill}: {name} is no complete run's ({len(data)} bytes)")
        found.update(which)
    if len(found) > 1:
        problems.append(f"kill {kill}: the folder mixes the outputs of two runs")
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
        out = os.path.join(tmp, "map")
        references, cmds = {}, {}
        for walk, seed in (("earlier", "4"), ("new", "3")):
            sim = os.path.join(tmp, walk)
            run([args.lintel, "simulate", "--preset", "single-room", "--seed", seed, "--duration",
                 "1.5", "--out", sim, "-q"])
            cmds[walk] = [args.lintel, "map", sim, "--poses", os.path.join(sim, "groundtruth.txt"),
                          "--out", out, "--force", "-q"]
            start = time.monotonic()
            run(cmds[walk])
            full = time.monotonic() - start
            references[walk] = {n: open(os.path.join(out, n), "rb").read() for n in OUTPUTS}
        run(cmds["earlier"])  # the folder holds the earlier walk's map when the kills begin
        cmd = cmds["new"]
        problems, finished = [], 0
        for kill in range(args.kills):
            # Half anywhere in a whole run, half in its last tenth (writing and swapping), a
            # little past its end too (then it finished).
            delay = rng.uniform(0, 1.1 * full) if kill % 2 else rng.uniform(0.9 * full, 1.05 * full)
            p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            time.sleep(delay)
            p.send_signal(signal.SIGKILL)
            if p.wait() == 0:
                finished += 1
            problems += check_folder(out, references, kill)
        leftovers = [n for n in os.listdir(tmp) if n not in ("earlier", "new", "map")]
        if len(leftovers) > 1:
            problems.append(f"{len(leftovers)} staging folders left: a run does not replace its own")
    print(f"kill_outputs: {args.kills} kills over {full:.2f} s runs ({finished} had finished); "
          f"{len(leftovers)} staging folders left beside the map by killed runs")
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
