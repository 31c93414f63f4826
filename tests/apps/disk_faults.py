#!/usr/bin/env python3
"""Disk full and an output folder that cannot be written (issue 17): `lintel simulate`,
`lintel map` and `lintel view` writing onto a 2 MiB tmpfs that fills up, and onto a read-only
one. Each must exit 1 (never a crash or a signal) with one error line that names what it could
not write, leave no temporary file or staging folder behind, and leave an earlier complete map
byte-identical.
    disk_faults.py LINTEL
Mounting needs root or an unprivileged user namespace (unshare -rm): the script re-runs itself
inside one when it is not root; where neither is allowed it exits 77 (skipped).
Standard library only."""
import os, shutil, subprocess, sys, tempfile

OUTPUTS = ["scene_graph.json", "scene_graph.dot", "floorplan.svg", "walls.ply", "trajectory.txt",
           "report.json"]


def run(cmd):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def mount_tmpfs(path, size):
    os.makedirs(path, exist_ok=True)
    return subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", path],
                          stderr=subprocess.DEVNULL).returncode == 0


def expect_one_line_failure(what, done, names, problems):
    """`done` must have failed with exit 1 and one stderr line mentioning every one of `names`."""
    lines = [l for l in done.stderr.splitlines() if l.strip()]
    if done.returncode != 1:
        problems.append(f"{what}: exit {done.returncode}, expected 1; stderr: {done.stderr[-300:]}")
    elif len(lines) != 1:
        problems.append(f"{what}: {len(lines)} error lines, expected 1: {lines[:4]}")
    elif not all(n in lines[0] for n in names):
        problems.append(f"{what}: the error does not name {names}: {lines[0]}")
    else:
        print(f"  {what}: {lines[0]}")


def leftovers(folder, keep):
    return sorted(n for n in os.listdir(folder) if n not in keep)


def fill(folder):
    """Fills the file system of `folder` up (a filler file that grows until ENOSPC)."""
    # Unbuffered: a buffered file's close() would raise on the bytes left when the disk filled.
    with open(os.path.join(folder, "filler"), "wb", buffering=0) as f:
        try:
            while True:
                f.write(b"\0" * 65536)
        except OSError:
            pass


def check(lintel, tmp):
    problems = []
    seq = os.path.join(tmp, "walk")
    done = run([lintel, "simulate", "--preset", "single-room", "--seed", "4", "--duration", "1.5",
                "--out", seq, "-q"])
    if done.returncode:
        sys.exit(f"disk_faults: simulate failed: {done.stderr}")
    # The map of this walk takes a few hundred kB; the sequence about 1.5 MB.
    small = os.path.join(tmp, "small")
    if not mount_tmpfs(small, "2M"):
        return None
    try:
        # 1. simulate onto a disk that fills up halfway through the frames.
        expect_one_line_failure("simulate, disk full",
                                run([lintel, "simulate", "--preset", "office", "--seed", "1",
                                     "--duration", "3", "--out", os.path.join(small, "seq"), "-q"]),
                                ["No space left", os.path.join(small, "seq") + "/"], problems)
        if leftovers(small, []):
            problems.append(f"simulate, disk full: left {leftovers(small, [])} on the full disk")

        # 2. map: a complete map first, then the disk filled, then a new map over it.
        out = os.path.join(small, "map")
        done = run([lintel, "map", seq, "--out", out, "-q"])
        if done.returncode:
            problems.append(f"map onto the empty tmpfs failed: {done.stderr.strip()}")
            return problems
        before = {n: open(os.path.join(out, n), "rb").read() for n in OUTPUTS}
        fill(small)
        expect_one_line_failure("map, disk full", run([lintel, "map", seq, "--out", out, "-q"]),
                                ["No space left", out], problems)
        after = {n: open(os.path.join(out, n), "rb").read() for n in OUTPUTS
                 if os.path.exists(os.path.join(out, n))}
        if after != before:
            problems.append("map, disk full: the earlier map changed")
        if leftovers(small, ["map", "filler"]):
            problems.append(f"map, disk full: left {leftovers(small, ['map', 'filler'])}")
        if leftovers(out, OUTPUTS):
            problems.append(f"map, disk full: left {leftovers(out, OUTPUTS)} in the map folder")

        # 3. view onto the full disk: the page is a few MB, never a torn one.
        page = os.path.join(small, "map.html")
        expect_one_line_failure("view, disk full",
                                run([lintel, "view", os.path.join(out, "scene_graph.json"), "-o",
                                     page]),
                                ["No space left", page], problems)
        if leftovers(small, ["map", "filler"]):
            problems.append(f"view, disk full: left {leftovers(small, ['map', 'filler'])}")

        # 4. read-only: nothing can be written, the map stays.
        os.remove(os.path.join(small, "filler"))
        subprocess.run(["mount", "-o", "remount,ro", small], check=True)
        expect_one_line_failure("map, read-only folder",
                                run([lintel, "map", seq, "--out", out, "-q"]),
                                ["Read-only", out], problems)
        expect_one_line_failure("map, read-only new folder",
                                run([lintel, "map", seq, "--out", os.path.join(small, "new"), "-q"]),
                                ["Read-only", os.path.join(small, "new")], problems)
        expect_one_line_failure("simulate, read-only folder",
                                run([lintel, "simulate", "--preset", "single-room", "--duration", "1",
                                     "--out", os.path.join(small, "seq2"), "-q"]),
                                ["Read-only", os.path.join(small, "seq2")], problems)
        expect_one_line_failure("view, read-only folder",
                                run([lintel, "view", os.path.join(out, "scene_graph.json"), "-o",
                                     page]),
                                ["Read-only", page], problems)
        after = {n: open(os.path.join(out, n), "rb").read() for n in OUTPUTS}
        if after != before:
            problems.append("read-only: the earlier map changed")
    finally:
        subprocess.run(["umount", small], stderr=subprocess.DEVNULL)
    return problems


def main():
    lintel = os.path.abspath(sys.argv[1])
    if os.geteuid() != 0 and os.environ.get("DISK_FAULTS_INNER") != "1":
        # Root inside a user and mount namespace of our own, where tmpfs can be mounted.
        if not shutil.which("unshare") or subprocess.run(
                ["unshare", "-rm", "true"], stderr=subprocess.DEVNULL).returncode != 0:
            print("disk_faults: skipped: not root and no user namespaces (unshare -rm)")
            return 77
        env = dict(os.environ, DISK_FAULTS_INNER="1")
        done = subprocess.run(["unshare", "-rm", sys.executable, os.path.abspath(__file__), lintel],
                              env=env)
        if done.returncode not in (0, 1):
            print("disk_faults: skipped: cannot mount a tmpfs here (not root, no user namespaces)")
            return 77
        return done.returncode
    with tempfile.TemporaryDirectory() as tmp:
        problems = check(lintel, tmp)
    if problems is None:
        print("disk_faults: skipped: cannot mount a tmpfs here")
        return 77
    for p in problems:
        print("FAIL:", p)
    print(f"disk_faults: {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
