# SPDX-License-Identifier: GPL-3.0-or-later
"""Rolling-noise speed study: L_Aeq at the ISO 3095 receiver against train speed, with the fit L = a + b V.

Runs the bundled case urban_rolling_noise (seed 002: a metro car on four wheelsets on slab track,
FRA class 5 irregularity plus Sato roughness) at each of its run.speeds (120, 140, 160 and
200 km/h) with railnoise.speed_study, and plots L_Aeq at the receiver 7.5 m from the track centre,
1.2 m above the rail head, against speed for each radiation model, with the least-squares line
L = a + b V (V in km/h) and the fit's equation in the legend. Seed 002's own fit is
L = 76.9 + 0.104 V.

By default the study runs in the frequency domain (band spectra from the receptances and the
roughness: under a second); --time runs the case's time-domain simulation at each speed
(some 15 s here), which also gives the first wheel's peak contact force.

Run it from the repository root with the built package:

    PYTHONPATH=build/python /usr/bin/python3 examples/python/speed_study.py [OUT_DIR] [--time]

It saves OUT_DIR/speed_study.png (default results/examples) and prints a table.
"""
import argparse
import os
import sys

import matplotlib
import numpy as np

import railnoise as rn

RECEIVER = "iso3095_7.5m_1.2m"
SEED002_FIT = (76.9, 0.104)   # seed 002: L = 76.9 + 0.104 V


def run_study(time_domain=False):
    case = rn.load_case("urban_rolling_noise")
    if not time_domain:
        case["run.domain"] = "frequency"
    return rn.speed_study(case)


def plot(study, path, title):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 5), constrained_layout=True)
    v = np.asarray(study.speeds_km_per_h)
    line = np.linspace(v.min() - 10, v.max() + 10, 50)
    colours = ["tab:blue", "tab:green", "tab:orange", "tab:red"]
    for s, colour in zip([s for s in study.series if s["receiver"] == RECEIVER], colours):
        fit = s["fit_linear"]
        a, b = fit["a_dB"], fit["b_dB_per_km_per_h"]
        ax.plot(s["speeds_km_per_h"], s["LAeq_dB"], "o", color=colour, ms=7, label=f"railnoise ({s['model']})")
        ax.plot(line, a + b * line, "-", color=colour, alpha=0.8,
                label=f"fit: L = {a:.1f} + {b:.3f} V (rms {fit['rms_residual_dB']:.2f} dB)")
    a, b = SEED002_FIT
    ax.plot(line, a + b * line, "k--", alpha=0.6, label=f"seed 002: L = {a:.1f} + {b:.3f} V")
    ax.set_xlabel("train speed V (km/h)")
    ax.set_ylabel(r"$L_{\mathrm{Aeq}}$ (dB(A) re 20 µPa)")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    fig.savefig(path, dpi=120)
    if "agg" not in matplotlib.get_backend().lower():
        plt.show()
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out", nargs="?", default=os.path.join("results", "examples"), help="folder for the PNG")
    parser.add_argument("--time", action="store_true", help="time-domain runs (slower) instead of frequency domain")
    args = parser.parse_args(argv)
    study = run_study(time_domain=args.time)

    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "speed_study.png")
    domain = "time" if args.time else "frequency"
    plot(study, path, f"urban_rolling_noise at {RECEIVER} ({domain} domain)")

    series = [s for s in study.series if s["receiver"] == RECEIVER]
    header = ["speed_km_h"] + [f"LAeq_{s['model']}" for s in series]
    if args.time:
        header.append("peak_kN_wheel1")   # SpeedStudy.peak_contact_force_N: the first wheel's
    widths = [max(10, len(h)) for h in header]
    print(" ".join(f"{h:>{w}}" for h, w in zip(header, widths)))
    for i, speed in enumerate(study.speeds_km_per_h):
        values = [f"{speed:.0f}"] + [f"{s['LAeq_dB'][i]:.1f}" for s in series]
        if args.time:
            values.append(f"{study.peak_contact_force_N[i] / 1e3:.1f}")
        print(" ".join(f"{v:>{w}}" for v, w in zip(values, widths)))
    for s in series:
        fit = s["fit_linear"]
        print(f"fit ({s['model']}): L = {fit['a_dB']:.2f} + {fit['b_dB_per_km_per_h']:.4f} V"
              f" (rms residual {fit['rms_residual_dB']:.2f} dB)")
    print(f"saved {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
