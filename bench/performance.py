#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Issue 14 benchmark: every bundled case and the benchmark case on the default path.

Per case: the wall time of `railnoise run CASE` end to end (process start, every default output
written; median of N alternating runs), and from one run through the Python stages (build, solve,
vibration_field + sound, write) each stage's share, the scheme chosen and the loop's time per DOF
and step. The stages run one after the other there, while `railnoise run` overlaps the rail's
BEM with the time loop, so the shares are of the staged run. Run after `make`:

    PYTHONPATH=build/python /usr/bin/python3 bench/performance.py [N] > /tmp/performance.md
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "build", "python"))
import railnoise as rn  # noqa: E402

CASES = [
    ("bench/cases/reference_flat.toml", []),
    ("cases/insulated_joint_100kmh.toml", []),
    ("cases/wheel_flat_150kmh.toml", []),
    ("cases/urban_rolling_noise.toml", []),
    ("cases/urban_rolling_noise.toml", ["run.domain=frequency"]),
]


def cli_seconds(case, sets, out):
    cmd = [os.path.join(ROOT, "build", "railnoise"), "run", os.path.join(ROOT, case), "--out", out, "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def staged(case, sets, out):
    """One run through the stages; a speed study's first point stands for its points."""
    overrides = dict(s.split("=", 1) for s in sets)
    c = rn.load_case(os.path.join(ROOT, case), set=overrides)
    if len(c["run.speeds"]):
        c["run.speeds"] = "[]"
    t = [time.perf_counter()]
    model = rn.build(c)
    t.append(time.perf_counter())
    solution = rn.solve(model)
    t.append(time.perf_counter())
    field = rn.vibration_field(model, solution) if model.domain == "frequency" or c["sound.enabled"] else None
    sound = rn.sound(model, solution, field) if field is not None else None
    t.append(time.perf_counter())
    rn.RunResult.from_stages(model, solution, field, sound).write(out)
    t.append(time.perf_counter())
    stages = [b - a for a, b in zip(t, t[1:])]
    return model, solution, stages


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    print("| case | scheme | DOFs | steps | wall, `railnoise run` (median of %d) | loop, ns per DOF-step | "
          "setup | loop | sound | output |" % n)
    print("|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for case, sets in CASES:
            out = os.path.join(tmp, "out")
            cli_seconds(case, sets, out)  # warm the file cache
            walls = [cli_seconds(case, sets, out) for _ in range(n)]
            model, solution, stages = staged(case, sets, os.path.join(tmp, "staged"))
            total = sum(stages)
            per_dof_step = ("%.1f" % (1e9 * stages[1] / (model.steps * model.dofs))
                            if model.domain == "time" else "–")
            name = os.path.basename(case) + ("".join(" `--set %s`" % s for s in sets))
            shares = " | ".join("%.0f %%" % (100 * s / total) for s in stages)
            print(f"| {name} | {model.scheme if model.domain == 'time' else 'frequency domain'} | {model.dofs} | "
                  f"{model.steps if model.domain == 'time' else '–'} | {statistics.median(walls):.2f} s | "
                  f"{per_dof_step} | {shares} |")


if __name__ == "__main__":
    main()
