#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Both rolling-noise domains on every bundled track (issue 10, item 4).

For each bundled case (its track and vehicle, the impacts removed: the frequency domain is a linear
rolling-noise model), the time domain is run for several roughness seeds and the frequency domain
once, on the same roughness spectrum. Per third-octave band (energy mean over the seeds), time
minus frequency in dB: the contact force and the rail velocity at the contact (wheel 1), the sound
power of the rail, the sleepers/slab and the wheels, and L_Aeq at the first receiver.

    /usr/bin/python3 bench/domains.py [--seeds 6] [--out /tmp/domains] [--cases urban,flat,joint] [--lateral]

Writes <out>/domains_bands.csv (one row per case and band) and <out>/domains_laeq.csv (one row per
case) and prints both. The wheel-flat pass-by case has the wheel-flat case's track and vehicle.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RN = os.path.join(ROOT, "build", "railnoise")
QUIET = ["--set", "output.report=false", "--set", "output.passby_wav=false", "--set", "output.vtk=\"none\""]
ROUGH = ["--set", "track.irregularity=\"fra5\"", "--set", "track.roughness=\"sato\""]
CASES = {
    "urban": ("cases/urban_rolling_noise.toml", ["--set", "run.speeds=[]"]),
    "flat": ("cases/wheel_flat_150kmh.toml",
             ["--set", "vehicle.flats=[]", "--set", "run.travel_distance=\"6 m\"", "--set", "run.start_position=\"-3 m\"",
              "--set", "sound.compare_without_flats=false"] + ROUGH),
    "joint": ("cases/insulated_joint_100kmh.toml",
              ["--set", "track.joint.enabled=false", "--set", "output.probes=[]", "--set", "track.support_overrides=[]",
               "--set", "run.travel_distance=\"6 m\"",
               "--set", "run.start_position=\"-3 m\""] + ROUGH),
}


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def run(case, sets, out):
    cmd = [RN, "run", os.path.join(ROOT, case), "--out", out, "--quiet"] + QUIET + sets
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    summary = json.load(open(os.path.join(out, "summary.json")))
    power = {r["band_nominal_Hz"]: r for r in rows(os.path.join(out, "sound_power.csv"))}
    # The first receiver's efficiency-model level (the model both domains share).
    rec = [r for r in summary["sound"]["receivers"] if r["model"] == "efficiency"]
    return summary, power, rec[0]["LAeq_dB"]


def lin(level):
    x = float(level)
    return 10 ** (x / 10) if math.isfinite(x) else 0.0


def db(x):
    return 10 * math.log10(x) if x > 0 else float("-inf")


COMPONENTS = ["LW_rail_dB", "LW_sleepers_dB", "LW_wheels_dB", "LW_rail_lateral_dB", "LW_wheels_axial_dB", "LW_total_dB"]


def time_domain(case, sets, seeds, out):
    acc, laeq = {}, 0.0
    for seed in range(1, seeds + 1):
        d = os.path.join(out, f"time_{seed}")
        summary, power, L = run(case, sets + ["--set", f"track.roughness_seed={seed}"], d)
        laeq += 10 ** (L / 10) / seeds
        spectra = {r["band_nominal_Hz"]: r for r in rows(os.path.join(d, "spectra.csv"))}
        for band, r in spectra.items():
            a = acc.setdefault(band, {})
            F = r["level_dB_re_1_N[contact_force_N[wheel1]]"]
            v = r["level_dB_re_1e-9_m_per_s[rail_velocity_m_per_s[wheel1]]"]
            a["F"] = a.get("F", 0) + lin(F) / seeds
            a["v"] = a.get("v", 0) + lin(v) / seeds
            for c in COMPONENTS:
                if band in power:
                    a[c] = a.get(c, 0) + lin(power[band][c]) / seeds
    return acc, db(laeq)


def frequency_domain(case, sets, out):
    d = os.path.join(out, "frequency")
    summary, power, L = run(case, sets + ["--set", "run.domain=\"frequency\""], d)
    f = summary["frequency"]
    acc = {}
    for i, band in enumerate(f["bands_Hz"]):
        a = acc.setdefault(band, {})
        a["F"] = lin(f["contact_force_dB_re_1N"][i])
        a["v"] = lin(f["rail_velocity_at_contact_dB_re_1e-9m_per_s"][i])
        for c in COMPONENTS:
            if band in power:
                a[c] = lin(power[band][c])
    return acc, L


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--seeds", type=int, default=6)
    p.add_argument("--out", default="/tmp/domains")
    p.add_argument("--cases", default=",".join(CASES))
    p.add_argument("--lateral", action="store_true",
                   help="the time domain with track.lateral = true (its default is vertical only)")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    band_rows, laeq_rows = [], []
    for name in a.cases.split(","):
        case, sets = CASES[name]
        out = os.path.join(a.out, name)
        t, Lt = time_domain(case, sets + (["--set", "track.lateral=true"] if a.lateral else []), a.seeds, out)
        f, Lf = frequency_domain(case, sets, out)
        laeq_rows.append({"case": name, "time_domain_lateral": a.lateral, "seeds": a.seeds, "LAeq_time_dB": f"{Lt:.2f}", "LAeq_frequency_dB": f"{Lf:.2f}",
                          "difference_dB": f"{Lt - Lf:.2f}"})
        for band in f:
            if band not in t or float(band) < 50:
                continue
            r = {"case": name, "time_domain_lateral": a.lateral, "band_nominal_Hz": band}
            for key, label in [("F", "contact_force"), ("v", "rail_velocity_at_contact")] + [(c, c[:-3]) for c in COMPONENTS]:
                x, y = t[band].get(key, 0), f[band].get(key, 0)
                r[f"{label}_time_minus_frequency_dB"] = f"{db(x) - db(y):.2f}" if x > 0 and y > 0 else "nan"
            band_rows.append(r)
    for rowset, fname in [(band_rows, "domains_bands.csv"), (laeq_rows, "domains_laeq.csv")]:
        with open(os.path.join(a.out, fname), "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rowset[0].keys()))
            w.writeheader()
            w.writerows(rowset)
        print(open(os.path.join(a.out, fname)).read())


if __name__ == "__main__":
    sys.exit(main())
