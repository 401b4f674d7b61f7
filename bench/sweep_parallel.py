#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Issue 13 benchmark: parallel efficiency of railnoise sweep on this machine's cores.

Two studies of P points each (default 8), the default path of every point:
  reference  the benchmark flat case (bench/cases/reference_flat.toml), 24 m at 60-200 km/h, no
             sound: the time loop, compute-bound;
  flat       the bundled flat case (sound on: the rail's vibration field recorded at every step),
             one wheel revolution at 60-200 km/h: much of it memory traffic.
Each is run R times (alternating) with --jobs 1 and --jobs 2, and with mpirun -np 1 and -np 2,
into fresh folders (no point reused). Efficiency of k workers = T(1) / (k T(k)), medians. For
the machine's own ceiling, one point is also run alone and as two processes at once.

    /usr/bin/python3 bench/sweep_parallel.py [R] [P]
"""
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXE = os.path.join(ROOT, "build", "railnoise")

STUDIES = {
    "reference": """case = "{root}/bench/cases/reference_flat.toml"
[[vary]]
key = "run.speed"
from = "60 km/h"
to = "200 km/h"
count = {points}
""",
    "flat": """case = "wheel_flat_150kmh"
[set]
"run.travel_distance" = "2.639 m"
"sound.compare_without_flats" = false
[[vary]]
key = "run.speed"
from = "60 km/h"
to = "200 km/h"
count = {points}
""",
}

MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def seconds(cmd, env=None):
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    return time.perf_counter() - t0


def ceiling(study, work):
    """One single-threaded point alone, then two such processes at once: the machine's own limit."""
    one = os.path.join(work, "one.toml")
    with open(study) as f, open(one, "w") as g:
        g.write(re.sub(r'from = "60 km/h"\nto = "200 km/h"\ncount = \d+', 'values = ["100 km/h"]', f.read()))
    alone = seconds([EXE, "sweep", one, "--out", os.path.join(work, "c1"), "--jobs", "1", "--quiet"])
    t0 = time.perf_counter()
    procs = [subprocess.Popen([EXE, "sweep", one, "--out", os.path.join(work, f"c{k}"), "--jobs", "1", "--quiet"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) for k in (2, 3)]
    for p in procs:
        p.wait()
    both = time.perf_counter() - t0
    for k in (1, 2, 3):
        shutil.rmtree(os.path.join(work, f"c{k}"))
    return alone / both


def bench(name, text, repeats, points, work):
    study = os.path.join(work, f"{name}.toml")
    with open(study, "w") as f:
        f.write(text.format(points=points, root=ROOT))
    variants = {
        "jobs 1": lambda out: [EXE, "sweep", study, "--out", out, "--jobs", "1", "--quiet"],
        "jobs 2": lambda out: [EXE, "sweep", study, "--out", out, "--jobs", "2", "--quiet"],
    }
    if shutil.which("mpirun"):
        variants["mpirun -np 1"] = lambda out: ["mpirun", "-np", "1", EXE, "sweep", study, "--out", out, "--quiet"]
        variants["mpirun -np 2"] = lambda out: ["mpirun", "-np", "2", EXE, "sweep", study, "--out", out, "--quiet"]
    times = {k: [] for k in variants}
    for r in range(repeats):
        for variant, cmd in variants.items():
            out = os.path.join(work, f"{name}_{variant.replace(' ', '_')}_{r}")
            times[variant].append(seconds(cmd(out), MPI_ENV if variant.startswith("mpirun") else None))
            shutil.rmtree(out)
    med = {k: statistics.median(v) for k, v in times.items()}
    rows = []
    for variant in variants:
        base = "jobs 1" if variant.startswith("jobs") else "mpirun -np 1"
        k = int(variant.split()[-1])
        rows.append(f"| {name} | {variant} | {med[variant]:.2f} | {', '.join(f'{t:.2f}' for t in times[variant])} | "
                    f"{100 * med[base] / (k * med[variant]):.0f} % |")
    return rows, ceiling(study, work)


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    points = int(sys.argv[2]) if len(sys.argv) > 2 else 8
    work = tempfile.mkdtemp(prefix="railnoise-bench-sweep-")
    print(f"# railnoise sweep, {points} points per study, median of {repeats}, {os.cpu_count()} cores")
    print("| study | variant | median s | runs s | efficiency |")
    print("|---|---|---|---|---|")
    ceilings = {}
    for name, text in STUDIES.items():
        rows, ceilings[name] = bench(name, text, repeats, points, work)
        print("\n".join(rows))
    for name, c in ceilings.items():
        print(f"machine ceiling ({name}: one point alone / two such processes at once): {100 * c:.0f} %")
    shutil.rmtree(work)


if __name__ == "__main__":
    main()
