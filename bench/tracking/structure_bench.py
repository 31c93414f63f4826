#!/usr/bin/env python3
"""The tracker's back end with and without the structural factors and loop closure (issue 14),
in one run.

  bench/tracking/structure_bench.py --work /tmp/sf --walks office:341 apartment:341 \
      [--duration 60] [--lintel build/lintel] [--jobs 2] [--real DIR ...]

Per walk (simulated with noise on; reused when already under --work; --duration 0 is the whole
tour, which ends where it started) four maps: on the true poses (`gt`), on Lintel's tracker with
its point and odometry back end only (`track-plain`, `--track --no-structure-factors
--no-loop-closure`), with walls, grounds and doors in the adjustment (`track-sf`,
`--structure-factors --no-loop-closure`) and with loop closure as well (`track-loop`). Besides
ATE and RPE it prints the final position error (the last tracked frame against the truth, not
aligned: the tracker starts at the true first pose) and the loops closed. Prints ATE RMSE and RPE (1 s) of each tracked trajectory (trajectory.txt: the back
end's refined poses, at which the keyframes were mapped again; tracking.remap_refined), the structural factors used, the tracker's median ms per
frame, and the door / passage / room F1 and exact room graph of each map against the ground
truth; then the ATE ratio track-sf / track-plain per walk and its median. --real runs the two
tracked variants on real sequences (ATE against their own ground truth, when they have one).
Every figure comes from `lintel eval` (metrics.json) and report.json.
"""
import argparse
import concurrent.futures
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import lintel_runs  # noqa: E402

VARIANTS = {
    "gt": [],
    "track-plain": ["--track", "--no-structure-factors", "--no-loop-closure"],
    "track-sf": ["--track", "--structure-factors", "--no-loop-closure"],
    "track-loop": ["--track", "--structure-factors", "--loop-closure"],
}
TRACKED = [v for v in VARIANTS if v != "gt"]


WHO = "structure_bench"


def run(cmd):
    lintel_runs.run(cmd, WHO, stderr_tail=500)


def simulate(lintel, work, walk, duration):
    return lintel_runs.simulate(lintel, work, walk, duration, "{preset}-{seed}-{duration}s", WHO, stderr_tail=500)


def map_and_eval(lintel, seq, variant):
    out = f"{seq}.{variant}"
    if not os.path.exists(os.path.join(out, "metrics.json")):
        run([lintel, "map", seq, "--out", out, "-q", "--force"] + VARIANTS[variant])
        gt = os.path.join(seq, "ground_truth.json")
        if os.path.exists(gt):
            run([lintel, "eval", os.path.join(out, "scene_graph.json"), gt,
                 "--out", os.path.join(out, "metrics.json")])
    return out


def read_tum(path):
    """timestamp -> (x, y, z) of a TUM trajectory file."""
    out = {}
    for line in open(path):
        f = line.split()
        if len(f) == 8 and not line.startswith("#"):
            out[round(float(f[0]), 4)] = tuple(map(float, f[1:4]))
    return out


def final_error(seq, out):
    """Distance of the last tracked position from the true one at the same timestamp."""
    est, truth = os.path.join(out, "trajectory.txt"), os.path.join(seq, "groundtruth.txt")
    if not (os.path.exists(est) and os.path.exists(truth)):
        return None
    e, t = read_tum(est), read_tum(truth)
    common = sorted(set(e) & set(t))
    if not common:
        return None
    a, b = e[common[-1]], t[common[-1]]
    return sum((x - y) ** 2 for x, y in zip(a, b)) ** 0.5


def load(path):
    return json.load(open(path)) if os.path.exists(path) else {}


def f1(m, key):
    v = (m.get(key) or {}).get("f1")
    return "  n/a" if v is None else f"{v:5.3f}"


def exact(m):
    v = (m.get("connectivity") or {}).get("exact")
    return "  n/a" if v is None else ("  yes" if v else "   no")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--work", required=True)
    p.add_argument("--walks", nargs="*", default=[], help="preset:seed ...")
    p.add_argument("--duration", type=float, default=60)
    p.add_argument("--lintel", default="build/lintel")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--real", nargs="*", default=[], help="real sequence folders")
    a = p.parse_args()
    lintel = os.path.realpath(a.lintel)
    os.makedirs(a.work, exist_ok=True)
    seqs = [simulate(lintel, a.work, w, a.duration) for w in a.walks]
    jobs = [(s, v) for s in seqs for v in VARIANTS]
    for r in a.real:
        link = os.path.join(a.work, os.path.basename(os.path.normpath(r)))
        if not os.path.exists(link):
            os.symlink(os.path.realpath(r), link)
        seqs.append(link)
        jobs += [(link, v) for v in TRACKED]
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        list(pool.map(lambda j: map_and_eval(lintel, *j), jobs))

    print(f"{'sequence':22} {'variant':11} {'ATE m':>7} {'RPE m':>7} {'RPE deg':>7} {'final m':>7} "
          f"{'wall/ground/door f.':>20} {'loops':>5} {'track ms':>8} {'walls':>6} {'doors':>6} {'pass.':>6} {'rooms':>6} {'exact':>5}")
    ratios, loop_ratios = [], []
    for s in seqs:
        ate = {}
        for v in VARIANTS:
            out = f"{s}.{v}"
            if not os.path.exists(out):
                continue
            m, r = load(os.path.join(out, "metrics.json")), load(os.path.join(out, "report.json"))
            t = m.get("trajectory") or {}
            k = r.get("tracking") or {}
            fac = k.get("factors") or {}
            ate[v] = t.get("ate_rmse_m")
            cell = lambda x, w=7, d=4: f"{x:{w}.{d}f}" if isinstance(x, (int, float)) else f"{'n/a':>{w}}"
            factors = f"{fac.get('wall', 0)}/{fac.get('ground', 0)}/{fac.get('door', 0)}" if k else "-"
            loops = k.get("loops_closed", "-") if k else "-"
            print(f"{os.path.basename(s):22} {v:11} {cell(t.get('ate_rmse_m'))} {cell(t.get('rpe_trans_m'))} "
                  f"{cell(t.get('rpe_rot_deg'), 7, 3)} {cell(final_error(s, out) if k else None)} {factors:>20} {loops!s:>5} "
                  f"{cell((k.get('ms') or {}).get('per_frame_median'), 8, 1)} "
                  f"{f1(m, 'walls'):>6} {f1(m, 'doors'):>6} {f1(m, 'passages'):>6} {f1(m, 'rooms'):>6} {exact(m):>5}")
        if ate.get("track-plain") and ate.get("track-sf") is not None:
            ratios.append((os.path.basename(s), ate["track-sf"] / ate["track-plain"]))
        if ate.get("track-plain") and ate.get("track-loop") is not None:
            loop_ratios.append((os.path.basename(s), ate["track-loop"] / ate["track-plain"]))
    for name, rs in (("track-sf", ratios), ("track-loop", loop_ratios)):
        if not rs:
            continue
        print()
        print(f"ATE {name} / track-plain: " + "  ".join(f"{n} {x:.3f}" for n, x in rs))
        print(f"median {statistics.median(x for _, x in rs):.3f}, worst {max(x for _, x in rs):.3f}")


if __name__ == "__main__":
    main()
