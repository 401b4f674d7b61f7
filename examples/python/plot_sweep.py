# SPDX-License-Identifier: GPL-3.0-or-later
"""Plot a sweep: figures of sweep.csv against a varied input, with the fits of sweep_fits.csv.

After `railnoise sweep STUDY --out DIR` (or rn.sweep), for example

    build/railnoise sweep flat_length --out results/flat_length
    PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_sweep.py results/flat_length

plots, against the first numeric input (or --x COLUMN), the figures named by --y (columns of
sweep.csv, repeatable; default: every A-weighted level at the first receiver: the pass-by's
L_pAeq,Tp with and without the flats when the case has a train, else L_Aeq per model), with the
linear or log-linear fit of each (the one of smaller residual) where sweep_fits.csv has it, one
marker style per group of the other inputs. Saves DIR/sweep_plot.png and prints the plotted table.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def default_y(columns):
    passby = [c for c in columns if c.startswith("passby_LpAeq_Tp_dBA[")]
    if passby:
        return passby
    receiver = next((c.split("[")[1].split("/")[0] for c in columns if c.startswith("LAeq_dBA[")), None)
    return [c for c in columns if c.startswith(f"LAeq_dBA[{receiver}/") and c.count("/") == 1 and c.endswith("]")]


def best_fits(fits, x_key, figure):
    """group -> (model, intercept, slope) of the smaller rms residual."""
    out = {}
    for f in fits:
        if f["parameter"] != x_key or f["figure"] != figure:
            continue
        best = out.get(f["group"])
        if best is None or float(f["rms_residual"]) < best[3]:
            out[f["group"]] = (f["model"], float(f["intercept"]), float(f["slope_per_unit_or_per_decade"]),
                               float(f["rms_residual"]), float(f["parameter_unit_in_si"]))
    return out


def plot(rows, fits, x_col, ys, path):
    import matplotlib.pyplot as plt

    x_key = x_col.split(" [")[0]
    fig, ax = plt.subplots(figsize=(8, 5), constrained_layout=True)
    for k, y in enumerate(ys):
        colour = f"C{k}"
        pts = sorted((float(r[x_col]), float(r[y])) for r in rows if r.get(y))
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o", color=colour, label=y)
        for group, (model, a, b, rms, unit_in_si) in best_fits(fits, x_key, y).items():
            xs = [pts[0][0] + (pts[-1][0] - pts[0][0]) * i / 50 for i in range(51)]
            xu = [x / unit_in_si for x in xs]  # the fit's x is in its [[fit]] unit
            if model == "log10" and min(xu) <= 0:
                continue
            fit = [a + b * (math.log10(v) if model == "log10" else v) for v in xu]
            ax.plot(xs, fit, "-", color=colour, alpha=0.6,
                    label=f"{model} fit ({group}), rms {rms:.2f}" if len(ys) < 4 else None)
    ax.set_xlabel(x_col)
    ax.set_ylabel("dB(A) re 20 µPa" if all("dBA" in y for y in ys) else "value")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    fig.savefig(path, dpi=120)
    if "agg" not in matplotlib.get_backend().lower():
        plt.show()
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sweep", help="the sweep's folder (sweep.csv, sweep_fits.csv)")
    parser.add_argument("--x", help="input column of sweep.csv (default: the first numeric one)")
    parser.add_argument("--y", action="append", help="figure column of sweep.csv (repeatable)")
    args = parser.parse_args(argv)
    rows = read_csv(os.path.join(args.sweep, "sweep.csv"))
    fits = read_csv(os.path.join(args.sweep, "sweep_fits.csv"))
    if not rows:
        sys.exit(f"{args.sweep}/sweep.csv has no points")
    columns = list(rows[0])
    x_col = args.x or next((c for c in columns[1:] if c.endswith("]") and " [" in c), None)
    if x_col not in columns:
        sys.exit(f"no numeric input column to plot against (columns: {', '.join(columns[:6])}, ...); give --x")
    ys = args.y or default_y(columns)
    missing = [y for y in ys if y not in columns]
    if missing or not ys:
        sys.exit(f"not columns of sweep.csv: {', '.join(missing) or '(none chosen)'}")
    path = os.path.join(args.sweep, "sweep_plot.png")
    plot(rows, fits, x_col, ys, path)
    print(" ".join(["point", x_col.replace(" ", "")] + [f"y{k + 1}" for k in range(len(ys))]))
    for r in rows:
        print(" ".join([str(int(r["point"].split("_")[1])), f"{float(r[x_col]):.6g}"] + [f"{float(r[y]):.2f}" if r.get(y) else "-" for y in ys]))
    for k, y in enumerate(ys):
        print(f"y{k + 1} = {y}")
    print(f"saved {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
