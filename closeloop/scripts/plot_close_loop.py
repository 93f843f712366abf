#!/usr/bin/env python3
"""Figures of `brake-judder close-loop` (the numbers are computed in C++; this only draws).

usage: plot_close_loop.py OUTPUT_DIR
reads  channels_before_after.csv, residual_features.csv, summary.json
writes measured_vs_simulated.png, residuals.png, residual_orders.png
"""
import json
import os
import signal
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: E402
    import numpy as np  # noqa: E402
except ImportError as e:  # status 3: the caller reports "figures not drawn", not a failure
    sys.stderr.write("plot_close_loop.py: %s (install python3-matplotlib)\n" % e)
    sys.exit(3)


def savefig_atomically(fig, path, **kwargs):
    """Writes the figure under a temporary name in the same folder ("<stem>.tmp-<pid>.png", the
    project's convention) and renames it onto path only when complete, so that an interrupted
    or failing script never leaves a truncated PNG under the final name."""
    stem, ext = os.path.splitext(path)
    tmp = "%s.tmp-%d%s" % (stem, os.getpid(), ext)
    try:
        fig.savefig(tmp, **kwargs)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


# SIGTERM (brake-judder interrupted or gone) ends the script through SystemExit, so that the
# finally clauses remove the temporary files.
signal.signal(signal.SIGTERM, lambda sig, frame: sys.exit(128 + sig))


def read_csv(path):
    comments, header, rows = [], None, []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            if line.startswith("#"):
                comments.append(line[1:].strip())
                continue
            if header is None:
                header = [h.strip() for h in line.split(",")]
                continue
            rows.append([float(x) if x not in ("", "nan") else np.nan for x in line.split(",")])
    return comments, header, np.array(rows)


def main(out):
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    series = os.path.join(out, "channels_before_after.csv")
    _, header, data = read_csv(series)
    col = {h: i for i, h in enumerate(header)}
    # The columns of each channel (measured_<c>, before_<c>, after_<c>, kept portable) are in the
    # sidecar channels_before_after.meta.json.
    with open(os.path.splitext(series)[0] + ".meta.json") as f:
        columns_of = json.load(f)["properties"]["channel_columns"]
    for c, cols in columns_of.items():
        for kind, name in cols.items():
            col[c + ":" + kind] = col[name]
    channels = summary["channels"]
    t = data[:, col["time_s"]]
    n = len(channels)
    added = ", ".join(a["effect"] for a in summary["added"]) or "none"

    fig, axes = plt.subplots(n, 1, figsize=(10, 2.2 * n), sharex=True, squeeze=False)
    for ax, c in zip(axes[:, 0], channels):
        ax.plot(t, data[:, col[c + ":measured"]], lw=0.5, color="0.5", label="measured")
        ax.plot(t, data[:, col[c + ":before"]], lw=0.8, color="C0", label="baseline")
        ax.plot(t, data[:, col[c + ":after"]], lw=0.8, color="C3", ls="--",
                label="with " + added)
        ax.set_ylabel(c, fontsize=8)
    axes[0, 0].legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle("measured vs simulated: " + summary["run_name"])
    fig.tight_layout()
    savefig_atomically(fig, os.path.join(out, "measured_vs_simulated.png"), dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(n, 1, figsize=(10, 2.2 * n), sharex=True, squeeze=False)
    for ax, c in zip(axes[:, 0], channels):
        m = data[:, col[c + ":measured"]]
        ax.plot(t, m - data[:, col[c + ":before"]], lw=0.5, color="C0", label="before")
        ax.plot(t, m - data[:, col[c + ":after"]], lw=0.5, color="C3", label="after")
        ax.set_ylabel("res. " + c, fontsize=8)
    axes[0, 0].legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle("residual (measured - simulated) before and after")
    fig.tight_layout()
    savefig_atomically(fig, os.path.join(out, "residuals.png"), dpi=110)
    plt.close(fig)

    _, fh, fd = read_csv(os.path.join(out, "residual_features.csv"))
    fc = {h: i for i, h in enumerate(fh)}
    fig, axes = plt.subplots(n, 1, figsize=(10, 2.2 * n), sharex=True, squeeze=False)
    for ci, (ax, c) in enumerate(zip(axes[:, 0], channels)):
        sel = fd[:, fc["channel"]] == ci
        d = fd[sel]
        comp = d[:, fc["component"]]
        for k, name, color in ((0, "trend", "k"), (1, "order 1", "C0"), (2, "order 2", "C1"),
                               (3, "order 3", "C2")):
            for when, ls in (("before", "-"), ("after", "--")):
                if k == 0:
                    rows = d[comp == 0]
                    if len(rows) == 0:
                        continue
                    y = rows[:, fc[when]]
                    x = rows[:, fc["time_s"]]
                else:
                    a = d[comp == 2 * k - 1]
                    b = d[comp == 2 * k]
                    if len(a) == 0:
                        continue
                    y = np.hypot(a[:, fc[when]], b[:, fc[when]])
                    x = a[:, fc["time_s"]]
                ax.plot(x, y, ls=ls, color=color, marker=".", ms=3,
                        label=f"{name} {when}" if ci == 0 else None)
        ax.set_ylabel(c, fontsize=8)
    axes[0, 0].legend(fontsize=6, ncol=4, loc="upper left")
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle("residual per revolution: trend and order amplitudes (solid before, dashed after)")
    fig.tight_layout()
    savefig_atomically(fig, os.path.join(out, "residual_orders.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
