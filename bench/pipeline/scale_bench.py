#!/usr/bin/env python3
"""The scale walk (issue 17): an office storey of about 100 rooms and 100 doors (preset `storey`,
about 50 x 37 m) walked for 10 minutes at 30 frames/s (about 18,000 frames), simulated with noise
(ground-truth poses, semantic labels), mapped with `lintel map --keyframe-log`, scored against
the simulator's truth. Prints, per seed:

  - the whole keyframe step's median and p99 (ms) over keyframes 100-200 and over a late window
    (4000-4100 when the walk has that many keyframes, else its last 100), and their ratio;
  - the mapping process's peak resident memory (its own getrusage, read by wait4);
  - the room segmentation, the scene graph's construction and the outputs' export (report.json);
  - walls, doors, passages and rooms F1, connectivity F1 and whether the room graph is exact;

then the curve of keyframe time against the map's size (walls in the map), in bins.

  bench/pipeline/scale_bench.py --lintel build/lintel --work /tmp/scale --seeds 1 [--duration 600]

A walk's frames take about 0.7 MB each (13 GB for 18,000): --drop-frames removes each sequence
once it is mapped (the metrics and the keyframe log stay).
"""
import argparse
import csv
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from lintel_runs import run  # noqa: E402

WHO = "scale_bench"


def percentile(values, q):
    """Nearest rank, as report.json's p99."""
    v = sorted(values)
    return v[int(q * (len(v) - 1) + 0.5)] if v else float("nan")


def map_with_peak_memory(cmd):
    """Runs `cmd`; returns its own peak resident memory in MiB (wait4's rusage, in KiB)."""
    with tempfile.TemporaryFile("w+") as err:
        child = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err, text=True)
        _, status, usage = os.wait4(child.pid, 0)
        child.returncode = os.waitstatus_to_exitcode(status)
        if child.returncode != 0:
            err.seek(0)
            sys.exit(f"{WHO}: {' '.join(cmd)} failed: {err.read().strip()[-400:]}")
    return usage.ru_maxrss / 1024


def walk(args, seed):
    name = f"storey-{seed}-{int(args.duration)}s"
    seq = os.path.join(args.work, name)
    out = seq + "-map"
    metrics = seq + "-metrics.json"
    memory = seq + "-memory.json"
    if not os.path.exists(metrics):
        if not os.path.exists(os.path.join(seq, "ground_truth.json")):
            run([args.lintel, "simulate", "--preset", "storey", "--seed", str(seed), "--duration",
                 str(args.duration), "--out", seq, "-q", "--force"], WHO, 400)
        peak_mib = map_with_peak_memory([args.lintel, "map", seq, "--out", out, "-q", "--force",
                                         "--keyframe-log"])
        with open(memory, "w") as f:
            json.dump({"peak_rss_mib": peak_mib}, f)
        run([args.lintel, "eval", os.path.join(out, "scene_graph.json"),
             os.path.join(seq, "ground_truth.json"), "--out", metrics], WHO, 400)
        if args.drop_frames:
            shutil.rmtree(seq)
    with open(metrics) as f, open(memory) as g, open(os.path.join(out, "report.json")) as h:
        m, mem, report = json.load(f), json.load(g), json.load(h)
    with open(os.path.join(out, "keyframes.csv")) as f:
        log = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    return name, m, mem, report, log


def window(log, lo, hi):
    return [r["total_ms"] for r in log[lo:hi]]


def f1(m, key):
    v = m.get(key, {}).get("f1")
    return float("nan") if v is None else v


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--lintel", default="build/lintel")
    ap.add_argument("--work", required=True)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1])
    ap.add_argument("--duration", type=float, default=600.0)
    ap.add_argument("--drop-frames", action="store_true")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)

    print(f"{'walk':18s} {'frames':>6s} {'kfs':>5s} {'walls':>5s} {'early med/p99':>14s} "
          f"{'late window':>11s} {'late med/p99':>14s} {'ratio':>5s} {'RSS MiB':>7s} "
          f"{'rooms ms':>8s} {'graph ms':>8s} {'export ms':>9s} {'walls':>5s} {'doors':>5s} "
          f"{'pass.':>5s} {'rooms':>5s} {'conn.':>5s} exact")
    logs = []
    for seed in args.seeds:
        name, m, mem, report, log = walk(args, seed)
        logs.append(log)
        early = window(log, 100, 200)
        late_lo = 4000 if len(log) >= 4100 else max(0, len(log) - 100)
        late = window(log, late_lo, late_lo + 100)
        ratio = statistics.median(late) / statistics.median(early)
        conn = m["connectivity"]
        print(f"{name:18s} {report['frames']:6d} {report['keyframes']:5d} "
              f"{report['counts']['walls']:5d} "
              f"{statistics.median(early):6.2f}/{percentile(early, 0.99):7.2f} "
              f"{late_lo:>5d}-{late_lo + 100:<5d} "
              f"{statistics.median(late):6.2f}/{percentile(late, 0.99):7.2f} {ratio:5.2f} "
              f"{mem['peak_rss_mib']:7.0f} {report['rooms_ms']:8.1f} "
              f"{report.get('scene_graph_ms', float('nan')):8.1f} "
              f"{report.get('export_ms', float('nan')):9.1f} "
              f"{f1(m, 'walls'):5.3f} {f1(m, 'doors'):5.3f} {f1(m, 'passages'):5.3f} "
              f"{f1(m, 'rooms'):5.3f} {conn['edge_f1']:5.3f} {conn['exact']}")

    # Keyframe cost against map size, every walk pooled.
    rows = [r for log in logs for r in log]
    if not rows:
        return
    top = int(max(r["map_walls"] for r in rows))
    step = max(5, (top // 8 + 4) // 5 * 5)
    print(f"\n{'map walls':>10s} {'keyframes':>9s} {'total med':>9s} {'p99':>7s} "
          f"{'integrate':>9s} {'passages':>8s} {'rays':>7s}")
    for lo in range(0, top + 1, step):
        b = [r for r in rows if lo <= r["map_walls"] < lo + step]
        if not b:
            continue
        med = lambda k: statistics.median(r[k] for r in b)  # noqa: E731
        print(f"{lo:4d}-{lo + step - 1:<5d} {len(b):9d} {med('total_ms'):9.2f} "
              f"{percentile([r['total_ms'] for r in b], 0.99):7.2f} {med('integrate_ms'):9.2f} "
              f"{med('passages_ms'):8.2f} {med('passage_rays_ms'):7.2f}")


if __name__ == "__main__":
    main()
