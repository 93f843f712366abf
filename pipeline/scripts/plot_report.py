#!/usr/bin/env python3
"""Thermal figures of a `brake-judder run` report and the sweep plot, drawn from the CSVs the
C++ stages write (nothing is computed here beyond reshaping for the plots).

  plot_report.py RUN_DIR [REPORT_DIR]
                                thermal/sensors.csv, thermal/dtvT.csv, thermal/face_displacement.csv
                                -> REPORT_DIR (default RUN_DIR/report)/fig07_temperature.png,
                                   fig08_thickness_radii.png, fig10_dtvT.png
  plot_report.py sweep DIR      DIR/sweep.csv -> DIR/sweep.png

Exit status: 0 ok, 2 usage or missing file, 3 matplotlib/numpy not installed.
"""
import json
import os
import signal
import sys

try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:
    sys.stderr.write("plot_report.py: %s (install python3-matplotlib)\n" % e)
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


def read(path):
    if not os.path.isfile(path):
        sys.stderr.write("plot_report.py: missing %s\n" % path)
        sys.exit(2)
    with open(path) as f:
        lines = [l for l in f if l.strip() and not l.startswith("#")]
    header = [h.strip() for h in lines[0].split(",")]
    data = np.array([[float(v) for v in l.split(",")] for l in lines[1:]])
    return header, np.atleast_2d(data)


def angle_of(name):
    """Disc angle [deg] of a wide table's column: 'phi_006p500deg' (or '6.5', older files)."""
    if name.startswith("phi_") and name.endswith("deg"):
        name = name[4:-3].replace("p", ".")
    return float(name)


def save(fig, path):
    fig.tight_layout()
    savefig_atomically(fig, path, dpi=110)
    plt.close(fig)
    print("[plot] wrote %s" % path)


def nearest_time(times, t):
    return int(np.argmin(np.abs(times - t)))


def run_figures(run, rep=None):
    th = os.path.join(run, "thermal")
    rep = rep or os.path.join(run, "report")
    os.makedirs(rep, exist_ok=True)

    # Fig. 7-like: friction-face temperature under the thermocouples over the stop.
    h, d = read(os.path.join(th, "sensors.csv"))
    fig, ax = plt.subplots(figsize=(7, 4))
    for name, label in (("temp_inner_C", "inboard friction face"),
                        ("temp_outer_C", "outboard friction face")):
        if name in h:
            ax.plot(d[:, h.index("time_s")], d[:, h.index(name)], label=label)
    ax.axhspan(100, 300, color="0.9", label="paper: 100-300 C")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("temperature [C]")
    ax.set_title("Friction-face temperature at the thermocouple radius")
    ax.legend()
    save(fig, os.path.join(rep, "fig07_temperature.png"))

    # Fig. 10-like: DTV_T(phi) at R_e at several times, and the whole map.
    h, d = read(os.path.join(th, "dtvT.csv"))
    t = d[:, 0]
    phi = np.array([angle_of(x) for x in h[1:]])
    v = d[:, 1:]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))
    for tk in (1, 2, 3, 4, 5, 6):
        if tk <= t[-1] + 1e-9:
            i = nearest_time(t, tk)
            axes[0].plot(phi, v[i] - v[i].mean(), label="t = %.2f s" % t[i])
    axes[0].set_xlabel("disc angle [deg]")
    axes[0].set_ylabel("DTV_T minus its mean [um]")
    axes[0].set_title("Thermal thickness variation at R_e")
    axes[0].legend(fontsize=8)
    # The map without its circumferential mean (the uniform thickness growth, tens of um, that
    # would otherwise hide a pattern of a few um); symmetric colour scale around zero.
    dev = v - v.mean(axis=1, keepdims=True)
    lim = float(np.nanmax(np.abs(dev))) or 1.0
    m = axes[1].pcolormesh(phi, t, dev, shading="auto", cmap="RdBu_r", vmin=-lim, vmax=lim)
    fig.colorbar(m, ax=axes[1], label="DTV_T minus its circumferential mean [um]")
    axes[1].set_xlabel("disc angle [deg]")
    axes[1].set_ylabel("time [s]")
    axes[1].set_title("DTV_T(t, phi) minus its mean around the disc (mean at the end: %.1f um)"
                      % float(v[-1].mean()), fontsize=9)
    save(fig, os.path.join(rep, "fig10_dtvT.png"))

    # Fig. 8-like: thickness change (inner + outer face) around the disc at each radius, 4 s.
    path = os.path.join(th, "face_displacement.csv")
    if os.path.isfile(path):
        h, d = read(path)
        ang = np.array([angle_of(x) for x in h[3:]])
        times = np.unique(d[:, 0])
        t4 = times[nearest_time(times, 4.0)]
        fig, ax = plt.subplots(figsize=(7, 4))
        rows = d[d[:, 0] == t4]
        for r in np.unique(rows[:, 1]):
            inner = rows[(rows[:, 1] == r) & (rows[:, 2] < 0)]
            outer = rows[(rows[:, 1] == r) & (rows[:, 2] > 0)]
            if len(inner) and len(outer):
                ax.plot(ang, inner[0, 3:] + outer[0, 3:], label="r = %g mm" % r)
        ax.set_xlabel("disc angle [deg]")
        ax.set_ylabel("thermal thickness change [um]")
        ax.set_title("Thickness change at t = %.2f s" % t4)
        ax.legend()
        save(fig, os.path.join(rep, "fig08_thickness_radii.png"))


def sweep_figure(folder):
    h, d = read(os.path.join(folder, "sweep.csv"))
    c = {n: d[:, i] for i, n in enumerate(h)}
    x = c["value"]
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    axes[0].plot(x, c["max_bpv_without_bar"], "o-", label="without T-M")
    axes[0].plot(x, c["max_bpv_with_bar"], "s-", label="with T-M")
    axes[0].set_ylabel("max BPV [bar]")
    axes[1].plot(x, c["max_btv_without_Nm"], "o-", label="without T-M")
    axes[1].plot(x, c["max_btv_with_Nm"], "s-", label="with T-M")
    axes[1].set_ylabel("max BTV [N·m]")
    axes[2].plot(x, c["c_pressure_max_pct"], "o-", label="C_a on brake pressure")
    axes[2].plot(x, c["c_torque_max_pct"], "s-", label="C_a on brake torque")
    axes[2].set_ylabel("T-M contribution [%]")
    # The swept parameter's name from the table's sidecar (docs/formats.md), else generic.
    xlabel = "swept value"
    side = os.path.join(folder, "sweep.meta.json")
    if os.path.isfile(side):
        with open(side) as f:
            xlabel = json.load(f).get("properties", {}).get("parameter", xlabel)
    for a in axes:
        a.set_xlabel(xlabel)
        a.grid(alpha=0.3)
        a.legend()
    save(fig, os.path.join(folder, "sweep.png"))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "sweep":
        sweep_figure(sys.argv[2])
    elif len(sys.argv) in (2, 3):
        run_figures(*sys.argv[1:])
    else:
        sys.stderr.write(__doc__)
        sys.exit(2)
