#!/usr/bin/python3
"""Figures and figures-of-merit of `brake-judder thermal` runs for docs/fe_thermal.md.

Reads only the C++ outputs of one or two runs (dtvT.csv, face_maps.csv, energy.csv,
summary.json); computes nothing physical itself beyond Fourier amplitudes of the sampled rows.

  plot_thermal_results.py --run none=DIR_NONE --run tm=DIR_TM --out docs/img/fe_thermal \
      [--map-time 4] [--ring-radius 93] [--json results.json]

Figures (the paper's Figs. 7, 8, 10 and the DTV_T growth):
  fig7_temperature.png   outer-face temperature map at --map-time per run, and the
                         circumferential profile at --ring-radius (paper Fig. 7 a, b)
  fig8_thickness.png     thickness-change map and profile at the same time (Fig. 8 a, b)
  fig10_dtvT.png         DTV_T(phi) at R_e at several times per run (Fig. 10)
  dtvT_order2.png        2nd-order DTV_T peak-to-peak at R_e over time, all runs
  energy.png             energy balance over time (heat in, stored, convected, residual)
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_table(path):
    """Numeric CSV with '#' comments and a header line -> (header, 2-D array)."""
    with open(path) as f:
        lines = [l for l in f if l.strip() and not l.lstrip().startswith("#")]
    reader = csv.reader(lines)
    header = [h.strip() for h in next(reader)]
    rows = [[float(x) for x in r] for r in reader]
    return header, np.array(rows)


def harmonic_pp(values, order):
    """Peak-to-peak of harmonic `order` of uniformly spaced periodic samples (no closing point)."""
    n = len(values)
    phi = 2 * math.pi * np.arange(n) / n
    c = np.sum(values * np.exp(-1j * order * phi))
    return 4.0 * abs(c) / n


class Run:
    def __init__(self, label, folder):
        self.label = label
        self.folder = folder
        h, d = read_table(os.path.join(folder, "dtvT.csv"))
        # without the closing point; 'phi_006p500deg' = 6.5 deg ('6.5' in older files)
        self.angles = np.array([float(a[4:-3].replace("p", ".") if a.startswith("phi_") else a)
                                for a in h[1:-1]])
        self.times = d[:, 0]
        self.dtv = d[:, 1:-1]
        self.order2 = np.array([harmonic_pp(r, 2) for r in self.dtv])
        self.order1 = np.array([harmonic_pp(r, 1) for r in self.dtv])
        self.mean = self.dtv.mean(axis=1)
        self.maps = None
        mp = os.path.join(folder, "face_maps.csv")
        if os.path.exists(mp):
            self.map_header, self.maps = read_table(mp)
        self.energy_header, self.energy = read_table(os.path.join(folder, "energy.csv"))
        with open(os.path.join(folder, "summary.json")) as f:
            self.summary = json.load(f)

    def map_at(self, t, column):
        """(radii, angles, values[radius, angle]) of one map column at the map time nearest t."""
        h = self.map_header
        d = self.maps
        times = np.unique(d[:, h.index("time_s")])
        tm = times[np.argmin(abs(times - t))]
        sel = d[abs(d[:, h.index("time_s")] - tm) < 1e-9]
        radii = np.unique(sel[:, h.index("radius_mm")])
        angles = np.unique(sel[:, h.index("angle_deg")])
        v = sel[:, h.index(column)].reshape(len(radii), len(angles))
        return tm, radii, angles, v


def polar_map(ax, radii, angles, values, title, unit, cmap):
    th = np.radians(np.append(angles, 360.0))
    v = np.hstack([values, values[:, :1]])
    T, R = np.meshgrid(th, radii)
    pc = ax.pcolormesh(T, R, v, shading="gouraud", cmap=cmap)
    ax.set_ylim(0, radii.max() + 2)
    ax.set_yticks([radii.min(), 95.7, radii.max()])
    ax.set_title(title, fontsize=9)
    plt.colorbar(pc, ax=ax, shrink=0.7, label=unit)


def map_figure(runs, t, ring_radius, column, unit, name, what, out, cmap):
    fig = plt.figure(figsize=(4.2 * len(runs) + 4.5, 4.2))
    profile = fig.add_subplot(1, len(runs) + 1, len(runs) + 1)
    for k, run in enumerate(runs):
        tm, radii, angles, v = run.map_at(t, column)
        ax = fig.add_subplot(1, len(runs) + 1, k + 1, projection="polar")
        polar_map(ax, radii, angles, v, f"{what}, {run.label}, t = {tm:g} s", unit, cmap)
        i = int(np.argmin(abs(radii - ring_radius)))
        profile.plot(angles, v[i], label=f"{run.label} (r = {radii[i]:g} mm)")
    profile.set_xlabel("disc-frame angle [deg]")
    profile.set_ylabel(f"{what} [{unit}]")
    profile.set_xlim(0, 360)
    profile.grid(alpha=0.3)
    profile.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--run", action="append", required=True, help="label=folder")
    ap.add_argument("--out", required=True)
    ap.add_argument("--map-time", type=float, default=4.0)
    ap.add_argument("--ring-radius", type=float, default=93.0)
    ap.add_argument("--json", default=None, help="write the figures-of-merit here")
    a = ap.parse_args()
    runs = []
    for spec in a.run:
        if "=" not in spec:
            sys.exit(f"--run {spec}: expected label=folder")
        label, folder = spec.split("=", 1)
        runs.append(Run(label, folder))
    os.makedirs(a.out, exist_ok=True)

    with_maps = [r for r in runs if r.maps is not None]
    if with_maps:
        map_figure(with_maps, a.map_time, a.ring_radius, "temp_outer_C", "C",
                   "fig7_temperature.png", "outer-face temperature", a.out, "inferno")
        map_figure(with_maps, a.map_time, a.ring_radius, "thickness_change_um", "um",
                   "fig8_thickness.png", "thickness change", a.out, "viridis")

    fig, axes = plt.subplots(1, len(runs), figsize=(5.2 * len(runs), 4), squeeze=False)
    for ax, run in zip(axes[0], runs):
        for t in (1, 2, 3, 4, 5, 6):
            i = int(np.argmin(abs(run.times - t)))
            if abs(run.times[i] - t) < 0.02:
                ax.plot(run.angles, run.dtv[i], label=f"t = {run.times[i]:g} s")
        ax.set_title(f"thickness change at R_e, {run.label}")
        ax.set_xlabel("disc-frame angle [deg]")
        ax.set_ylabel("DTV_T [um]")
        ax.set_xlim(0, 360)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "fig10_dtvT.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 4))
    for run in runs:
        ax.plot(run.times, run.order2, label=f"{run.label}: 2nd order")
        ax.plot(run.times, run.order1, "--", label=f"{run.label}: 1st order")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("DTV_T harmonic peak-to-peak at R_e [um]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "dtvT_order2.png"), dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(1, len(runs), figsize=(5.2 * len(runs), 4), squeeze=False)
    for ax, run in zip(axes[0], runs):
        h, e = run.energy_header, run.energy
        t = e[:, 0]
        for col in ("heat_in_J", "stored_J", "convected_J", "residual_J"):
            ax.plot(t, e[:, h.index(col)] / 1e3, label=col.replace("_J", ""))
        ax.set_title(f"energy balance, {run.label}")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("cumulative energy [kJ]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "energy.png"), dpi=110)
    plt.close(fig)

    merit = {}
    for run in runs:
        h, e = run.energy_header, run.energy
        m = {
            "peak_surface_temperature_C": run.summary["peak_surface_temperature_C"],
            "dtvT_order2_pp_um": {f"{t:g}": float(run.order2[int(np.argmin(abs(run.times - t)))])
                                  for t in (1, 2, 3, 4, 5, 6, run.times[-1])},
            "dtvT_mean_um_end": float(run.mean[-1]),
            "energy_J_end": {c: float(e[-1, h.index(c)]) for c in h[1:]},
            "wall_time_s": run.summary.get("wall_time_s"),
            "cpu_time_s": run.summary.get("cpu_time_s"),
        }
        if run.maps is not None:
            tm, radii, angles, T = run.map_at(a.map_time, "temp_outer_C")
            i = int(np.argmin(abs(radii - a.ring_radius)))
            m["outer_temperature_at_map_time"] = {
                "time_s": float(tm), "max_C": float(T.max()), "min_C": float(T.min()),
                f"ring_{radii[i]:g}mm_spread_C": float(T[i].max() - T[i].min())}
        merit[run.label] = m
    text = json.dumps(merit, indent=2)
    print(text)
    if a.json:
        with open(a.json, "w") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
