#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Issue 8 benchmark: the cost of a Python run against the CLI run of the same case.

Both do the whole default path of `railnoise run CASE`: read the case, build, solve, write the
results folder. Measured end to end as separate processes (start-up included: `railnoise run`
against `python3 -c "import railnoise; railnoise.run(CASE).write(DIR)"`), alternating, median of
N runs each. Run after `make`:

    PYTHONPATH=build/python /usr/bin/python3 bench/python_vs_cli.py [CASE] [N]
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def timed(cmd, env=None):
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    return time.perf_counter() - t0


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "bench", "cases", "reference_flat.toml")
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 7
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "build", "python"))
    cli, py = [], []
    with tempfile.TemporaryDirectory() as tmp:
        cli_cmd = [os.path.join(ROOT, "build", "railnoise"), "run", case, "--out", os.path.join(tmp, "cli"), "--quiet"]
        py_cmd = [sys.executable, "-c",
                  f"import railnoise as rn; rn.run({case!r}).write({os.path.join(tmp, 'py')!r})"]
        timed(cli_cmd), timed(py_cmd, env)  # warm the file cache
        for _ in range(n):
            cli.append(timed(cli_cmd))
            py.append(timed(py_cmd, env))
    mc, mp = statistics.median(cli), statistics.median(py)
    print(f"case {os.path.relpath(case, ROOT)}, {n} runs each, alternating, end to end (process start included)")
    print(f"CLI    median {mc:.3f} s  (min {min(cli):.3f}, max {max(cli):.3f})")
    print(f"Python median {mp:.3f} s  (min {min(py):.3f}, max {max(py):.3f})")
    print(f"Python / CLI = {mp / mc:.3f}")


if __name__ == "__main__":
    main()
