#!/usr/bin/env python3
"""Semantic path against the geometric path (no labels) on simulated walks, with the door-cue
ablation (mapping.door_cues both / depth / colour) and door recall per leaf finish.

  bench/pipeline/geometric_path_bench.py --work /tmp/geo --walks office:331 apartment:331
      [--duration 40] [--lintel build/lintel] [--jobs 2] [--variants geo-both ...]

Walks already simulated under --work are reused (the simulator is deterministic per seed). Prints
one row per walk and variant, then the pooled rows per preset and the per-finish recall; every
figure comes from `lintel eval` (metrics.json) and the walk's floorplan.json (leaf finishes).
"""
import argparse
import concurrent.futures
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import lintel_runs  # noqa: E402

VARIANTS = {
    "semantic": "",
    "geo-both": 'perception:\n  labels: "off"\n',
    "geo-depth": 'perception:\n  labels: "off"\nmapping:\n  door_cues: depth\n',
    "geo-colour": 'perception:\n  labels: "off"\nmapping:\n  door_cues: colour\n',
    "geo-off": 'perception:\n  labels: "off"\nmapping:\n  door_cues: "off"\n',
    "geo-leaves": 'perception:\n  labels: "off"\nmapping:\n  door_open_leaves: true\n',
}


WHO = "geometric_path_bench"


def run(cmd):
    lintel_runs.run(cmd, WHO)


def simulate(lintel, work, walk, duration):
    return lintel_runs.simulate(lintel, work, walk, duration, "{preset}-{seed}", WHO)


def map_and_eval(lintel, work, seq, variant):
    out = f"{seq}.{variant}"
    cmd = [lintel, "map", seq, "--out", out, "-q"]
    if VARIANTS[variant]:
        config = os.path.join(work, f"{variant}.yaml")
        cmd += ["--config", config]
    run(cmd)
    run([lintel, "eval", os.path.join(out, "scene_graph.json"), os.path.join(seq, "ground_truth.json"),
         "--out", os.path.join(out, "metrics.json")])
    return out


def finishes(seq):
    plan = json.load(open(os.path.join(seq, "floorplan.json")))
    return {o["id"]: o.get("leaf", {}).get("finish", "wood")
            for o in plan["openings"] if o["kind"] == "door"}


def row(seq, out):
    m = json.load(open(os.path.join(out, "metrics.json")))
    r = json.load(open(os.path.join(out, "report.json")))
    gt = json.load(open(os.path.join(seq, "ground_truth.json")))
    matched = {g for _, g in m["matches"]["doors"]}
    seen = [d for d in gt["doors"] if d["observed_frames"] >= 15]  # as eval counts recall
    per_finish = {}
    for d in seen:
        f = finishes(seq).get(d["id"], "?")
        tp, n = per_finish.get(f, (0, 0))
        per_finish[f] = (tp + (d["id"] in matched), n + 1)
    counts = lambda k: (m[k]["true_positives"], m[k]["false_positives"], m[k]["false_negatives"])
    return {
        "walls": counts("walls"), "doors": counts("doors"), "passages": counts("passages"),
        "rooms": counts("rooms"), "state": m["doors"].get("state_accuracy"),
        "false_doors": (m["distractors"]["false_doors"], m["distractors"]["count"]),
        "finish": per_finish,
        "cue_ms": r["per_keyframe"].get("door_cues", {}).get("median_ms", 0.0),
        "total_ms": r["per_keyframe"]["total"]["median_ms"],
    }


def f1(tp, fp, fn):
    return 2 * tp / (2 * tp + fp + fn) if tp + fp + fn else float("nan")


def fmt(x):
    return "  n/a" if x is None or x != x else f"{x:5.3f}"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--work", required=True)
    p.add_argument("--walks", nargs="+", required=True, help="preset:seed ...")
    p.add_argument("--duration", type=float, default=40)
    p.add_argument("--lintel", default="build/lintel")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS),
                   help="a subset of the variants (default: all)")
    a = p.parse_args()
    variants = a.variants
    lintel = os.path.realpath(a.lintel)
    os.makedirs(a.work, exist_ok=True)
    for name, text in VARIANTS.items():
        if text:
            open(os.path.join(a.work, f"{name}.yaml"), "w").write(text)
    seqs = [simulate(lintel, a.work, w, a.duration) for w in a.walks]
    jobs = [(s, v) for s in seqs for v in variants]
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        outs = list(pool.map(lambda j: map_and_eval(lintel, a.work, *j), jobs))
    rows = {(s, v): row(s, o) for (s, v), o in zip(jobs, outs)}

    print(f"{'walk':16} {'variant':10} {'walls':>6} {'doors':>6} {'state':>6} {'pass.':>6} "
          f"{'rooms':>6} {'false doors':>11} {'cues ms':>7} {'kf ms':>6}")
    for (s, v), r in rows.items():
        print(f"{os.path.basename(s):16} {v:10} {fmt(f1(*r['walls']))} {fmt(f1(*r['doors']))} "
              f"{fmt(r['state'])} {fmt(f1(*r['passages']))} {fmt(f1(*r['rooms']))} "
              f"{r['false_doors'][0]:>5}/{r['false_doors'][1]:<5} {r['cue_ms']:7.2f} {r['total_ms']:6.1f}")
    print()
    print("pooled F1 (tp/fp/fn summed over the walks of a preset)")
    groups = sorted({os.path.basename(s).rsplit("-", 1)[0] for s in seqs})
    for g in groups:
        for v in variants:
            sel = [r for (s, vv), r in rows.items() if vv == v and os.path.basename(s).startswith(g + "-")]
            pooled = lambda k: f1(*[sum(r[k][i] for r in sel) for i in range(3)])
            fd = sum(r["false_doors"][0] for r in sel), sum(r["false_doors"][1] for r in sel)
            print(f"{g:16} {v:10} walls {fmt(pooled('walls'))} doors {fmt(pooled('doors'))} "
                  f"passages {fmt(pooled('passages'))} rooms {fmt(pooled('rooms'))} "
                  f"false doors {fd[0]}/{fd[1]}")
    print()
    print("door recall per leaf finish (GT doors seen in >= 15 frames, as eval counts recall), pooled over all walks")
    for v in variants:
        tally = {}
        for (s, vv), r in rows.items():
            if vv != v:
                continue
            for f, (tp, n) in r["finish"].items():
                t = tally.get(f, (0, 0))
                tally[f] = (t[0] + tp, t[1] + n)
        print(f"{v:10} " + "  ".join(f"{f} {tp}/{n}" for f, (tp, n) in sorted(tally.items())))


if __name__ == "__main__":
    main()
