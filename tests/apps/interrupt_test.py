#!/usr/bin/env python3
"""Interrupted (issue 17): SIGINT during `lintel simulate` and SIGTERM during `lintel map`,
once each has begun its frames. Each must stop (within the test's 10 s; the time is printed),
exit with 128 + the signal, print one line on stderr that says it was interrupted and that
nothing was written, leave no staging folder, and leave an earlier complete map as it was.
    interrupt_test.py LINTEL
Standard library only."""
import os, signal, subprocess, sys, tempfile, time

STAGING = ".lintel-staging."


def staging_in(folder):
    return [n for n in os.listdir(folder) if STAGING in n]


def interrupt(cmd, folder, sig):
    """Starts cmd, sends sig once a staging folder appears in folder (and half a second more,
    so that frames are under way), returns (exit code, stderr, seconds from signal to exit)."""
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not staging_in(folder) and time.monotonic() < deadline and p.poll() is None:
        time.sleep(0.02)
    time.sleep(0.5)
    sent = time.monotonic()
    p.send_signal(sig)
    try:
        _, err = p.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        p.kill()
        return None, "did not stop within 10 s", 10.0
    return p.returncode, err, time.monotonic() - sent


def check(name, rc, err, expected_rc, signal_name, problems):
    lines = [l for l in err.splitlines() if l.strip()]
    if rc != expected_rc:
        problems.append(f"{name}: exit code {rc}, expected {expected_rc}: {err.strip()}")
    if len(lines) != 1:
        problems.append(f"{name}: stderr is not one line: {err!r}")
    elif f"interrupted by {signal_name}" not in lines[0] or "nothing was written" not in lines[0]:
        problems.append(f"{name}: stderr does not say what happened: {lines[0]!r}")


def main():
    lintel = sys.argv[1]
    problems = []
    with tempfile.TemporaryDirectory() as tmp:
        # simulate: a 20 s office walk, interrupted early; nothing may be left of it.
        rc, err, took = interrupt([lintel, "simulate", "--preset", "office", "--seed", "5",
                                   "--duration", "20", "--out", os.path.join(tmp, "office"), "-q"],
                                  tmp, signal.SIGINT)
        check("simulate", rc, err, 128 + signal.SIGINT, "SIGINT", problems)
        if os.path.exists(os.path.join(tmp, "office")) or staging_in(tmp):
            problems.append(f"simulate: left {os.listdir(tmp)}")
        print(f"interrupt_test: simulate stopped {took:.2f} s after SIGINT")
        # map: over a complete earlier map, with the tracker (slow enough to be caught).
        sim, out = os.path.join(tmp, "room"), os.path.join(tmp, "map")
        subprocess.run([lintel, "simulate", "--preset", "single-room", "--seed", "3", "--duration",
                        "4", "--out", sim, "-q"], check=True, stdout=subprocess.DEVNULL)
        subprocess.run([lintel, "map", sim, "--poses", os.path.join(sim, "groundtruth.txt"), "--out",
                        out, "-q"], check=True, stdout=subprocess.DEVNULL)
        before = {n: open(os.path.join(out, n), "rb").read() for n in os.listdir(out)}
        rc, err, took = interrupt([lintel, "map", sim, "--track", "--out", out, "--force", "-q"],
                                  tmp, signal.SIGTERM)
        check("map", rc, err, 128 + signal.SIGTERM, "SIGTERM", problems)
        after = {n: open(os.path.join(out, n), "rb").read() for n in os.listdir(out)}
        if after != before:
            problems.append("map: the earlier map changed")
        if staging_in(tmp):
            problems.append(f"map: left {staging_in(tmp)}")
        print(f"interrupt_test: map stopped {took:.2f} s after SIGTERM")
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
