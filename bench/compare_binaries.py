#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Paired comparison of two railnoise binaries (e.g. before and after a change, or a portable and
a native build) on the default path of `railnoise run CASE`, end to end, alternating A and B, the
median of N runs each. The machine may be shared: read the ratio, not the absolute times.

    /usr/bin/python3 bench/compare_binaries.py BIN_A BIN_B [N] CASE [CASE ...]
"""
import statistics
import subprocess
import sys
import tempfile
import time


def seconds(binary, case, out):
    t0 = time.perf_counter()
    subprocess.run([binary, "run", case, "--out", out, "--quiet"], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main():
    a, b = sys.argv[1], sys.argv[2]
    rest = sys.argv[3:]
    n = int(rest.pop(0)) if rest and rest[0].isdigit() else 5
    print(f"| case | A: {a} | B: {b} | A / B |")
    print("|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for case in rest:
            seconds(a, case, tmp + "/a"), seconds(b, case, tmp + "/b")  # warm the file cache
            ta, tb = [], []
            for _ in range(n):
                ta.append(seconds(a, case, tmp + "/a"))
                tb.append(seconds(b, case, tmp + "/b"))
            ma, mb = statistics.median(ta), statistics.median(tb)
            print(f"| {case} | {ma:.2f} s | {mb:.2f} s | {ma / mb:.2f} |")


if __name__ == "__main__":
    main()
