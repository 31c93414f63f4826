"""Running the lintel program from the bench scripts: one command that must succeed, and a
simulated walk that is made once and reused (the simulator is deterministic per seed)."""
import os
import subprocess
import sys


def run(cmd, who, stderr_tail=None):
    """Runs `cmd` quietly; on failure exits naming `who`, the command and its stderr (the last
    `stderr_tail` characters of it, when given)."""
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        err = done.stderr.strip()
        sys.exit(f"{who}: {' '.join(cmd)} failed: {err[-stderr_tail:] if stderr_tail else err}")


def simulate(lintel, work, walk, duration, name, who, stderr_tail=None):
    """The walk "preset:seed" of `duration` s simulated into work/name (name formatted with
    preset, seed and duration), unless its ground truth is there already; returns the folder."""
    preset, seed = walk.split(":")
    seq = os.path.join(work, name.format(preset=preset, seed=seed, duration=int(duration)))
    if not os.path.exists(os.path.join(seq, "ground_truth.json")):
        run([lintel, "simulate", "--preset", preset, "--seed", seed, "--duration", str(duration),
             "--out", seq, "-q"], who, stderr_tail)
    return seq
