#!/usr/bin/env python3
"""Walks through real buildings: every storey with doors of each IFC model, a few seeds, simulated
with noise (ground-truth poses, semantic labels), mapped, scored against the simulator's truth and
checked against the model (lintel bim check, automatic alignment). Prints one row per walk and the
medians; the targets of issue 16 are passage F1 >= 0.95 and room F1 >= 0.90.

  bench/bim/ifc_walk_bench.py --lintel build/lintel --work /tmp/ifcwalk \\
      --model ../shared/data/ifc/AC20-FZK-Haus.ifc:Erdgeschoss \\
      --model "../shared/data/ifc/duplex.ifc:Level 1" --model "../shared/data/ifc/duplex.ifc:Level 2" \\
      --seeds 1 2 3
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from lintel_runs import run  # noqa: E402

WHO = "ifc_walk_bench"


def walk_and_score(lintel, work, model, storey, seed):
    name = f"{os.path.splitext(os.path.basename(model))[0]}-{storey.replace(' ', '_')}-{seed}"
    seq, out = os.path.join(work, name), os.path.join(work, name + "-map")
    metrics = os.path.join(work, name + "-metrics.json")
    if not os.path.exists(os.path.join(seq, "ground_truth.json")):
        done = subprocess.run([lintel, "simulate", "--ifc", model, "--storey", storey, "--seed",
                               str(seed), "--out", seq, "-q", "--force"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:  # no walkable arrangement of this seed: reported, not fatal
            return name, None, done.stderr.strip().splitlines()[-1]
    if not os.path.exists(metrics):
        run([lintel, "map", seq, "--out", out, "-q", "--force"], WHO, 400)
        run([lintel, "eval", os.path.join(out, "scene_graph.json"),
             os.path.join(seq, "ground_truth.json"), "--out", metrics], WHO, 400)
    check = os.path.join(work, name + "-check")
    if not os.path.exists(os.path.join(check, "bim_check.json")):
        run([lintel, "bim", "check", os.path.join(out, "scene_graph.json"), "--ifc", model,
             "--storey", storey, "--out", check], WHO, 400)
    with open(metrics) as f, open(os.path.join(check, "bim_check.json")) as g:
        return name, json.load(f), json.load(g)


def f1(m, key):
    return m[key]["f1"] if key in m and m[key].get("f1") is not None else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--lintel", default="build/lintel")
    ap.add_argument("--work", required=True)
    ap.add_argument("--model", action="append", required=True, help="FILE.ifc:STOREY")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    keys = ["walls", "doors", "passages", "rooms"]
    print(f"{'walk':36s} " + " ".join(f"{k + ' F1':>12s}" for k in keys) +
          "   bim check: residual m, openings matched / misaligned / missing / unexpected")
    columns = {k: [] for k in keys}
    for spec in args.model:
        model, storey = spec.rsplit(":", 1)
        for seed in args.seeds:
            name, m, c = walk_and_score(args.lintel, args.work, model, storey, seed)
            if m is None:
                print(f"{name:36s} no walk: {c}", flush=True)
                continue
            values = [f1(m, k) for k in keys]
            for k, v in zip(keys, values):
                columns[k].append(v)
            o = c["summary"]["openings"]
            check = (f"{c['alignment']['residual_m']:8.3f}   {o['matched']} / {o['misaligned']} / "
                     f"{o['missing']} / {o['unexpected']}")
            print(f"{name:36s} " + " ".join(f"{v:12.3f}" for v in values) + "   " + check,
                  flush=True)
    print(f"{'median':36s} " + " ".join(f"{statistics.median(columns[k]):12.3f}" for k in keys))


if __name__ == "__main__":
    main()
