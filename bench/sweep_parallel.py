#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Issue 13 benchmark: parallel efficiency of railnoise sweep on this machine's cores.

A study of P points (default 8: the bundled flat case at 8 speeds, one wheel revolution each,
the default path of every point) is run R times (alternating) with --jobs 1 and --jobs 2, and with
mpirun -np 1 and -np 2; each run into a fresh folder (no point reused). Efficiency of k workers =
T(1) / (k T(k)), medians. Run after `make`:

    /usr/bin/python3 bench/sweep_parallel.py [R] [P]
"""
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXE = os.path.join(ROOT, "build", "railnoise")

STUDY = """name = "bench_parallel"
case = "wheel_flat_150kmh"
[set]
"run.travel_distance" = "2.639 m"
"sound.compare_without_flats" = false
[[vary]]
key = "run.speed"
from = "60 km/h"
to = "200 km/h"
count = {points}
"""

MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def seconds(cmd, env=None):
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    return time.perf_counter() - t0


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    points = int(sys.argv[2]) if len(sys.argv) > 2 else 8
    work = tempfile.mkdtemp(prefix="railnoise-bench-sweep-")
    study = os.path.join(work, "study.toml")
    with open(study, "w") as f:
        f.write(STUDY.format(points=points))
    variants = {
        "jobs 1": lambda out: [EXE, "sweep", study, "--out", out, "--jobs", "1", "--quiet"],
        "jobs 2": lambda out: [EXE, "sweep", study, "--out", out, "--jobs", "2", "--quiet"],
    }
    if shutil.which("mpirun"):
        variants["mpirun -np 1"] = lambda out: ["mpirun", "-np", "1", EXE, "sweep", study, "--out", out, "--quiet"]
        variants["mpirun -np 2"] = lambda out: ["mpirun", "-np", "2", EXE, "sweep", study, "--out", out, "--quiet"]
    times = {k: [] for k in variants}
    for r in range(repeats):
        for name, cmd in variants.items():
            out = os.path.join(work, f"{name.replace(' ', '_')}_{r}")
            times[name].append(seconds(cmd(out), MPI_ENV if name.startswith("mpirun") else None))
            shutil.rmtree(out)
    med = {k: statistics.median(v) for k, v in times.items()}
    print(f"# railnoise sweep, {points} points (wheel_flat_150kmh, one revolution, 60-200 km/h), "
          f"median of {repeats}, {os.cpu_count()} cores")
    print("| variant | median s | runs s | efficiency |")
    print("|---|---|---|---|")
    for name in variants:
        base = "jobs 1" if name.startswith("jobs") else "mpirun -np 1"
        k = int(name.split()[-1])
        eff = med[base] / (k * med[name])
        print(f"| {name} | {med[name]:.2f} | {', '.join(f'{t:.2f}' for t in times[name])} | {100 * eff:.0f} % |")
    shutil.rmtree(work)


if __name__ == "__main__":
    main()
