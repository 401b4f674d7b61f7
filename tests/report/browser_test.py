#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The reports in a real browser: headless Chromium loads report.html of every bundled case (and of
a hammer test, an analysis, a comparison, a sweep and each speed of the speed study), and the test
fails on any console message, any error the page recorded, any expected plot that did not render
to a canvas, or a report over 5 MB.

    tests/report/browser_test.py --railnoise build/railnoise [--chromium chromium] [--keep DIR]

Exit 0: all passed; 1: a failure; 77: no Chromium on this machine (ctest reports it as skipped).
The expected plots are listed here from what the issue asks of each kind of folder, not read from
the report itself.
"""
import argparse
import csv
import json
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
MAX_BYTES = 5_000_000

# Every time-domain run: histories (raw and low-passed), the wavelet map, the band spectra, sound.
TIME_DOMAIN_RUN = ["contact_force", "axle_box_acceleration", "rail_acceleration", "wavelet_contact_force",
                   "signal_spectra", "sound_power", "radiation_efficiency", "level_history"]


def receivers(folder):
    """The receivers of a run, from its sound.csv (one sound_<receiver> plot each)."""
    with open(folder / "sound.csv") as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        return sorted({r["receiver"] for r in rows})


def run(cmd, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600, **kw)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} exited {p.returncode}:\n{p.stdout}\n{p.stderr}")
    return p


def load(chromium, page):
    """The page's DOM after its scripts ran, and the console lines Chromium logged."""
    p = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--enable-logging=stderr", "--v=0",
                        "--virtual-time-budget=60000", "--dump-dom", page.resolve().as_uri()],
                       capture_output=True, text=True, timeout=300)
    console = [line for line in p.stderr.splitlines() if ":CONSOLE" in line]
    return p.stdout, console


def check_page(chromium, page, expected):
    problems = []
    size = page.stat().st_size
    if size > MAX_BYTES:
        problems.append(f"{size / 1e6:.1f} MB, over {MAX_BYTES / 1e6:.0f} MB")
    dom, console = load(chromium, page)
    problems += [f"console: {c}" for c in console]
    if 'data-report-status="done"' not in dom:
        problems.append("the page did not finish rendering (data-report-status is not 'done')")
    errors = re.search(r'<ul id="report-errors">(.*?)</ul>', dom, re.S)
    if errors is None:
        problems.append("no #report-errors list in the page")
    elif errors.group(1).strip():
        problems.append(f"errors recorded by the page: {errors.group(1)[:2000]}")
    for plot in expected:
        m = re.search(r'<div class="plot[^"]*" data-plot="' + re.escape(plot) + r'"([^>]*)>(.*?)</div>\s*(<p|<h3|</section)',
                      dom, re.S)
        if m is None:
            problems.append(f"plot {plot}: not in the page")
        elif 'data-rendered="true"' not in m.group(1):
            problems.append(f"plot {plot}: not rendered")
        elif "<canvas" not in m.group(2):
            problems.append(f"plot {plot}: no canvas drawn")
    return problems


def make_folders(exe, work):
    """Runs railnoise as a user would and returns [(report.html, expected plots)]."""
    pages = []
    for case in sorted((ROOT / "cases").glob("*.toml")):
        out = work / case.stem
        run([exe, "run", str(case), "--out", str(out), "--quiet"])
        if (out / "speed_study.csv").exists():
            pages.append((out / "report.html", ["spl_vs_speed"]))
            for speed in sorted(out.glob("speed_*kmh")):
                pages.append((speed / "report.html", TIME_DOMAIN_RUN + [f"sound_{r}" for r in receivers(speed)]))
            continue
        expected = TIME_DOMAIN_RUN + [f"sound_{r}" for r in receivers(out)]
        if (out / "passby.csv").exists():
            expected += ["passby_history", "passby_spectra"]
        if (out / "sound_comparison.csv").exists():
            expected += ["flats_comparison"]
        pages.append((out / "report.html", expected))
    joint = work / "insulated_joint_100kmh"
    frf = work / "frf"
    run([exe, "frf", "insulated_joint_100kmh", "--out", str(frf)])
    pages.append((frf / "report.html", ["frf_magnitude", "frf_phase"]))
    freq = work / "frequency_domain"
    run([exe, "run", "wheel_flat_150kmh", "--set", "run.domain=frequency", "--out", str(freq), "--quiet"])
    pages.append((freq / "report.html", ["frequency_levels", "decay_rate", "sound_power", "radiation_efficiency"]))
    analysis = work / "analysis"
    run([exe, "analyze", str(joint / "time_history.csv"), "--column", "contact_force_N[wheel1]", "--wavelet",
         "--lowpass", "2 kHz", "--out", str(analysis)])
    pages.append((analysis / "report.html", ["analysis_bands", "analysis_fast_levels", "analysis_lowpass",
                                             "analysis_wavelet"]))
    measured = work / "measured_axlebox.csv"
    with open(joint / "time_history.csv") as f, open(measured, "w") as g:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        g.write("t_s,axlebox_acceleration_m_per_s2\n")
        for r in rows:  # a "measurement": the run's own axle box, 10 % louder
            g.write(f"{r['t_s']},{1.1 * float(r['wheel_acceleration_m_per_s2[wheel1]'])}\n")
    compare = work / "compare"
    run([exe, "compare", str(measured), str(joint), "--kind", "axlebox", "--run-column",
         "wheel_acceleration_m_per_s2[wheel1]", "--out", str(compare)])
    pages.append((compare / "report.html", ["compare_bands", "compare_time"]))
    study = work / "two_speeds.toml"
    study.write_text('case = "insulated_joint_100kmh"\n[set]\nrun.travel_distance = "0.6 m"\n'
                     'run.start_position = "-0.3 m"\n[[vary]]\nkey = "run.speed"\n'
                     'values = ["80 km/h", "120 km/h"]\n')
    sweep = work / "sweep"
    run([exe, "sweep", str(study), "--out", str(sweep), "--quiet"])
    pages.append((sweep / "report.html", ["sweep_run.speed"]))
    return pages


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--railnoise", required=True)
    ap.add_argument("--chromium", default=shutil.which("chromium") or shutil.which("chromium-browser"))
    ap.add_argument("--keep", help="make the folders here and keep them")
    a = ap.parse_args()
    if not a.chromium:
        print("browser_test: no chromium on PATH (scripts/install-deps.sh installs it): skipped")
        return 77
    work = Path(a.keep) if a.keep else Path(tempfile.mkdtemp(prefix="railnoise-report-"))
    work.mkdir(parents=True, exist_ok=True)
    try:
        pages = make_folders(a.railnoise, work)
        passed = failed = 0
        for page, expected in pages:
            problems = check_page(a.chromium, page, expected)
            name = page.parent.relative_to(work)
            if problems:
                failed += 1
                print(f"FAIL {name}/report.html:\n  " + "\n  ".join(problems))
            else:
                passed += 1
                print(f"ok   {name}/report.html: {len(expected)} plots rendered, {page.stat().st_size / 1e6:.1f} MB")
        print(f"{passed} passed, {failed} failed")
        return 0 if failed == 0 else 1
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
