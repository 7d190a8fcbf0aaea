#!/usr/bin/env python3
"""Runs one hostile-input case through the real sticky binary and checks its outcome.

usage: run_case.py MODE [--contains TEXT] -- COMMAND...
MODE: reject  exit 2, and the first error line reads "sticky: FILE:LINE: FIELD: WHAT"
      usage   exit 2 (a command-line error; --contains says what it must mention)
      ok      exit 0
      run     exit 0 or 1 (the scenario ran within its budgets; pass or fail)
Every case: peak memory (max RSS of the command) under 500 MB, wall time under 60 s,
and no terminal control bytes (ESC, C1, BEL...) in what it printed.
"""
import re
import resource
import subprocess
import sys
import time

LIMIT_MB, LIMIT_S = 500, 60
ERROR_LINE = re.compile(r"^sticky(?: \w+)?: (.+?):(\d+): ([^:]+): (.+)$")
CONTROL = re.compile(rb"[\x00-\x08\x0b-\x1f\x7f]|\xc2[\x80-\x9f]")


def main():
    args = sys.argv[1:]
    mode = args.pop(0)
    contains = None
    if args[0] == "--contains":
        contains = args[1]
        args = args[2:]
    assert args.pop(0) == "--"
    # A runaway case must not take the machine down with it: cap its address space.
    limit = lambda: resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))
    t0 = time.monotonic()
    try:
        p = subprocess.run(args, capture_output=True, timeout=LIMIT_S, preexec_fn=limit)
    except subprocess.TimeoutExpired:
        print(f"FAIL: over {LIMIT_S} s")
        return 1
    wall = time.monotonic() - t0
    peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    err = p.stderr.decode("utf-8", "replace")
    print(f"rc={p.returncode} peak_rss_mb={peak_mb:.1f} wall_s={wall:.2f}")
    print(err[-2000:])
    problems = []
    if peak_mb >= LIMIT_MB:
        problems.append(f"peak memory {peak_mb:.0f} MB >= {LIMIT_MB} MB")
    for name, data in (("stdout", p.stdout), ("stderr", p.stderr)):
        if CONTROL.search(data):
            problems.append(f"control bytes in {name}")
    if mode == "reject":
        lines = [l for l in err.splitlines() if l and "warning" not in l]
        m = ERROR_LINE.match(lines[0]) if lines else None
        if p.returncode != 2:
            problems.append(f"exit {p.returncode}, expected 2")
        if not m or int(m.group(2)) < 1:
            problems.append("no 'file:line: field: what' error line")
    elif mode == "usage":
        if p.returncode != 2:
            problems.append(f"exit {p.returncode}, expected 2")
    elif mode == "ok":
        if p.returncode != 0:
            problems.append(f"exit {p.returncode}, expected 0")
    elif mode == "run":
        if p.returncode not in (0, 1):
            problems.append(f"exit {p.returncode}, expected 0 or 1")
    if contains and contains not in err + p.stdout.decode("utf-8", "replace"):
        problems.append(f"output does not mention {contains!r}")
    for pr in problems:
        print("FAIL:", pr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
