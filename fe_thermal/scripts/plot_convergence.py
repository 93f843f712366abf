#!/usr/bin/env python3
"""The mesh-convergence figure of docs/fe_thermal.md ("Mesh convergence of the default") from the
study's table (docs/data/mesh_convergence-<commit>.csv: the numbers convergence_study.py
collected, copied from its JSON into the docs table). Nothing is computed here but the plot.

usage: plot_convergence.py TABLE.csv OUT.png [limit_peak_T limit_dtvT]
"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(argv):
    if len(argv) not in (3, 5):
        sys.exit(__doc__)
    rows = list(csv.DictReader(open(argv[1])))
    limits = (float(argv[3]), float(argv[4])) if len(argv) == 5 else None
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for ladder in dict.fromkeys(r["ladder"] for r in rows):
        rs = [r for r in rows if r["ladder"] == ladder]
        cells = [int(r["cells"]) for r in rs]
        style = "*" if ladder.startswith("default") else "o-"
        ms = 14 if ladder.startswith("default") else 5
        axes[0].plot(cells, [float(r["peak_T_C"]) for r in rs], style, ms=ms, label=ladder)
        axes[1].plot(cells, [float(r["dtvT2_pp_um"]) for r in rs], style, ms=ms, label=ladder)
    if limits:
        for ax, lim, name in zip(axes, limits, ("peak T", "DTV_T")):
            ax.axhspan(lim * 0.99, lim * 1.01, color="0.85", label="limit estimate ± 1 %% (%s)" % name)
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel("cells of the disc mesh")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    axes[0].set_ylabel("peak friction-face temperature [°C]")
    axes[1].set_ylabel("2nd-order DTV_T at the end [µm peak-to-peak]")
    fig.suptitle("Mesh convergence of the default T-M stop, one direction refined at a time")
    fig.tight_layout()
    tmp = argv[2] + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
