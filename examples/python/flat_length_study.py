# SPDX-License-Identifier: GPL-3.0-or-later
"""Wheel-flat length study: peak contact force and L_Aeq at the ISO 3095 receiver against flat length.

Runs the bundled case wheel_flat_150kmh (a rounded flat on a freight wheel, 10 t per wheel,
150 km/h, 60E1 ballasted track) for flat lengths of 20, 30, 40 and 50 mm, and plots

  * the peak wheel-rail contact force (kN), with the static load for reference, and
  * the A-weighted equivalent level L_Aeq at the ISO 3095 receiver (7.5 m from the track centre,
    1.2 m above the rail head), with and without the flat, for each radiation model,

against the flat length. By default each run is shortened to the first impact (0.6 m of travel
around the flat, results valid to 3 kHz), which takes about a second per length; --full runs
the case as it is (3.3 m, two impacts, valid to 10 kHz). L_Aeq is over the simulated passage, so
the shortened and full runs give different levels; the trend with flat length is the point.

Run it from the repository root with the built package:

    PYTHONPATH=build/python /usr/bin/python3 examples/python/flat_length_study.py [OUT_DIR] [--full]

It saves OUT_DIR/flat_length_study.png (default results/examples) and prints a table.
"""
import argparse
import os
import sys

import matplotlib

import railnoise as rn

RECEIVER = "iso3095_7.5m_1.2m"
SHORT = {"run.travel_distance": "0.6 m", "run.start_position": "-0.3 m", "run.max_frequency": "3 kHz"}


def study(lengths_mm, full=False):
    """One run per flat length: a list of dicts (length, peak and static force, levels per model)."""
    base = rn.load_case("wheel_flat_150kmh", set=None if full else SHORT)
    rows = []
    for length in lengths_mm:
        case = base.copy()
        case["vehicle.flats[0].length"] = f"{length:g} mm"
        result = rn.run(case)
        wheel = result.wheels[0]
        with_flat = {m: r[RECEIVER].LAeq_dBA for m, r in result.sound.receivers_by_model.items()}
        without = result.sound_without_defects
        smooth = {m: r[RECEIVER].LAeq_dBA for m, r in without.receivers_by_model.items()} if without else {}
        rows.append({"length_mm": length, "peak_kN": wheel.peak_contact_force_N / 1e3,
                     "static_kN": wheel.static_contact_force_N / 1e3,
                     "min_kN": wheel.min_contact_force_N / 1e3,
                     "loss_ms": wheel.contact_loss_duration_s * 1e3, "LAeq": with_flat, "LAeq_smooth": smooth})
    return rows


def plot(rows, path, title):
    import matplotlib.pyplot as plt

    lengths = [r["length_mm"] for r in rows]
    fig, (ax_f, ax_l) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    ax_f.plot(lengths, [r["peak_kN"] for r in rows], "o-", color="tab:red", label="peak contact force")
    ax_f.plot(lengths, [r["min_kN"] for r in rows], "s--", color="tab:purple", label="minimum contact force")
    ax_f.axhline(rows[0]["static_kN"], color="0.4", ls=":", label=f"static load ({rows[0]['static_kN']:.1f} kN)")
    ax_f.set_xlabel("flat length (mm)")
    ax_f.set_ylabel("contact force (kN)")
    ax_f.set_title("Wheel-rail contact force")
    ax_f.grid(True, alpha=0.3)
    ax_f.legend()

    models = list(rows[0]["LAeq"])
    colours = dict(zip(models, ["tab:blue", "tab:green", "tab:orange", "tab:brown"]))
    for m in models:
        ax_l.plot(lengths, [r["LAeq"][m] for r in rows], "o-", color=colours[m], label=f"with flat ({m})")
        if m in rows[0]["LAeq_smooth"]:
            ax_l.plot(lengths, [r["LAeq_smooth"][m] for r in rows], "x:", color=colours[m],
                      label=f"without flat ({m})")
    ax_l.set_xlabel("flat length (mm)")
    ax_l.set_ylabel(r"$L_{\mathrm{Aeq}}$ (dB(A) re 20 µPa)")
    ax_l.set_title(r"$L_{\mathrm{Aeq}}$" + f" at {RECEIVER} (ISO 3095: 7.5 m, 1.2 m)")
    ax_l.grid(True, alpha=0.3)
    ax_l.legend(fontsize="small")
    fig.suptitle(title)
    fig.savefig(path, dpi=120)
    if "agg" not in matplotlib.get_backend().lower():
        plt.show()
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out", nargs="?", default=os.path.join("results", "examples"), help="folder for the PNG")
    parser.add_argument("--full", action="store_true", help="run the whole case (3.3 m, 10 kHz) instead of 0.6 m")
    parser.add_argument("--lengths", default="20,30,40,50", help="flat lengths in mm, comma-separated")
    args = parser.parse_args(argv)
    lengths = [float(x) for x in args.lengths.split(",")]
    rows = study(lengths, full=args.full)

    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "flat_length_study.png")
    span = "whole case" if args.full else "first impact, 0.6 m, to 3 kHz"
    plot(rows, path, f"wheel_flat_150kmh: rounded flat, 150 km/h, 10 t per wheel ({span})")

    models = list(rows[0]["LAeq"])
    header = ["flat_mm", "peak_kN", "min_kN", "loss_ms"] + [f"LAeq_{m}" for m in models]
    header += [f"LAeq_{models[0]}_no_flat"]
    widths = [max(8, len(h)) for h in header]
    print(" ".join(f"{h:>{w}}" for h, w in zip(header, widths)))
    for r in rows:
        values = [f"{r['length_mm']:.0f}", f"{r['peak_kN']:.1f}", f"{r['min_kN']:.1f}", f"{r['loss_ms']:.2f}"]
        values += [f"{r['LAeq'][m]:.1f}" for m in models]
        values += [f"{r['LAeq_smooth'].get(models[0], float('nan')):.1f}"]
        print(" ".join(f"{v:>{w}}" for v, w in zip(values, widths)))
    print(f"saved {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
