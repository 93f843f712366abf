#!/usr/bin/env python3
"""Mesh-convergence study of the default thermo-mechanical stop (docs/fe_thermal.md,
"Mesh convergence of the default").

For each mesh family (a set of `Mesh resolution` entries) and each refinement factor f the
script meshes the default disc (`brake-judder mesh`, the pipeline's calibrated DTV0 2:46:0),
runs the FE stage over the default constant-deceleration stop (`brake-judder thermal`, T-M
coupling, all other parameters at their defaults unless given) and collects from summary.json
and the tables: peak surface temperature, mean thickness change at R_e at the end, the
2nd-order DTV_T peak-to-peak at the end, the largest contact-pressure variation (1 - the minimum
pad contact fraction), the lowest temperature, dofs and times. With three or more levels it
computes the observed order p from the last three (representative size h = N_cells^(-1/3), or
1/n for the ladder of axial divisions per plate at a fixed lateral mesh) and the Richardson
estimate of the limit.

Usage:
  convergence_study.py --exe build/bin/brake-judder --work /tmp/conv --json out.json \
      --family graded --levels 1 1.5 2 3 [--thermal-set "Section/Entry=value" ...]
"""
import argparse
import json
import math
import os
import subprocess
import sys

FAMILIES = {
    # The old default: the paper's counts, one cell per plate, uniform.
    "paper": {},
    # The graded family: 2 cells per plate graded 3:1 towards the friction face, node circles
    # at the pad band's edges (66 / 120 mm), 4 + 4 radial divisions on the ring.
    "graded": {
        "Mesh resolution/Axial divisions per plate": "2",
        "Mesh resolution/Plate grading": "3",
        "Mesh resolution/Ring node radii": "66, 120",
        "Mesh resolution/Radial divisions ring inside R_e": "4",
        "Mesh resolution/Radial divisions ring outside R_e": "4",
    },
    # Candidates for the default: 3 cells per plate graded 4:1, or 2 graded 6:1.
    "graded3": {
        "Mesh resolution/Axial divisions per plate": "3",
        "Mesh resolution/Plate grading": "4",
        "Mesh resolution/Ring node radii": "66, 120",
        "Mesh resolution/Radial divisions ring inside R_e": "4",
        "Mesh resolution/Radial divisions ring outside R_e": "4",
    },
    "graded2g6": {
        "Mesh resolution/Axial divisions per plate": "2",
        "Mesh resolution/Plate grading": "6",
        "Mesh resolution/Ring node radii": "66, 120",
        "Mesh resolution/Radial divisions ring inside R_e": "4",
        "Mesh resolution/Radial divisions ring outside R_e": "4",
    },
    # Resolution spent radially: 8 + 8 ring divisions cut at the pad band's edges, one cell
    # per plate (the axial ladder moves peak T and DTV_T by < 0.5 %, the radial one by 2-3 %).
    "ring8": {
        "Mesh resolution/Axial divisions per plate": "1",
        "Mesh resolution/Plate grading": "1",
        "Mesh resolution/Ring node radii": "66, 120",
        "Mesh resolution/Radial divisions ring inside R_e": "8",
        "Mesh resolution/Radial divisions ring outside R_e": "8",
    },
}


def run(cmd, log):
    with open(log, "w") as f:
        r = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit(f"failed ({r.returncode}): {' '.join(cmd)} (see {log})")


def level(exe, work, family, entries, f, thermal_sets):
    tag = f"{family}_f{f:g}"
    mesh_dir = os.path.join(work, tag + "_mesh")
    out = os.path.join(work, tag)
    cmd = [exe, "mesh", "--output", mesh_dir,
           "--set", "Face run-out/DTV harmonics=2:46:0",
           "--set", f"Mesh resolution/Refinement factor={f:g}"]
    for k, v in entries.items():
        cmd += ["--set", f"{k}={v}"]
    summary = os.path.join(out, "summary.json")
    reuse = os.path.isfile(summary)  # a level already computed in this work folder
    if not reuse:
        run(cmd, os.path.join(work, tag + "_mesh.log"))
    cmd = [exe, "thermal", "--quiet", "--mesh", os.path.join(mesh_dir, "disc.msh"),
           "--output", out, "--set", "Output/ParaView interval=0",
           "--set", "Checkpoint/Interval=0"]
    for s in thermal_sets:
        cmd += ["--set", s]
    if not reuse:
        run(cmd, os.path.join(work, tag + "_thermal.log"))
    with open(summary) as fh:
        s = json.load(fh)
    return {
        "family": family, "refinement": f, "cells": s["n_cells"],
        "thermal_dofs": s["n_thermal_dofs"], "mechanical_dofs": s["n_mechanical_dofs"],
        "peak_T_C": s["peak_surface_temperature_C"],
        "mean_thickness_change_um": s["final_mean_thickness_change_um"],
        "dtv2_pp_um": s["final_dtv_T_second_order_peak_to_peak_um"],
        "pressure_variation": 1.0 - s.get("min_pad_contact_fraction", 1.0),
        "min_T_C": s["min_temperature"]["value_C"],
        "wall_s": s["wall_time_s"], "cpu_s": s["cpu_time_s"], "phases_s": s["time_per_phase_s"],
    }


def richardson(rows, key):
    """Observed order and limit from the last three levels (h = N_cells^(-1/3))."""
    if len(rows) < 3:
        return None
    (h1, f1), (h2, f2), (h3, f3) = [(r.get("h", r["cells"] ** (-1 / 3)), r[key])
                                    for r in rows[-3:]]
    d12, d23 = f1 - f2, f2 - f3
    if d12 == 0 or d23 == 0 or d12 * d23 < 0:
        return {"order": None, "limit": None, "note": "not monotone"}
    # Solve (f1 - f2) / (f2 - f3) = (h1^p - h2^p) / (h2^p - h3^p) for p by bisection.
    g = lambda p: (h1 ** p - h2 ** p) / (h2 ** p - h3 ** p) - d12 / d23
    lo, hi = 0.05, 8.0
    if g(lo) * g(hi) > 0:
        return {"order": None, "limit": None, "note": "order outside [0.05, 8]"}
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if g(lo) * g(mid) <= 0:
            hi = mid
        else:
            lo = mid
    p = 0.5 * (lo + hi)
    c = d23 / (h2 ** p - h3 ** p)
    limit = f3 - c * h3 ** p
    return {"order": p, "limit": limit,
            "error_of_each_level_percent": [100 * (r[key] - limit) / limit for r in rows]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--json", required=True)
    ap.add_argument("--family", default="graded", choices=sorted(FAMILIES))
    ap.add_argument("--levels", type=float, nargs="+", default=[1, 1.5, 2, 3])
    ap.add_argument("--thermal-set", action="append", default=[])
    ap.add_argument("--axial-plate-divisions", type=int, nargs="+", default=None,
                    help="instead of refinement factors: a ladder of axial divisions per plate "
                    "(refinement factor 1, every other entry of the family kept)")
    ap.add_argument("--ladder", default=None,
                    help="comma-separated Mesh resolution entries set to each of --ladder-values "
                    "(refinement factor 1): a ladder in one direction, h = 1 / value")
    ap.add_argument("--ladder-values", type=int, nargs="+", default=None)
    ap.add_argument("--ladder-base", default=None,
                    help="comma-separated integer per --ladder entry: the entry is set to "
                    "base x value (default 1 each)")
    a = ap.parse_args()
    if a.ladder:
        names = [n.strip() for n in a.ladder.split(",")]
        a.axial_plate_divisions = None
    else:
        names = ["Mesh resolution/Axial divisions per plate"]
        a.ladder_values = a.axial_plate_divisions
    if a.ladder_values:
        os.makedirs(a.work, exist_ok=True)
        rows = []
        short = "_".join(n.split("/")[-1].split()[0].lower() for n in names[:1])
        for n in a.ladder_values:
            entries = dict(FAMILIES[a.family])
            base = [int(b) for b in a.ladder_base.split(",")] if a.ladder_base else [1] * len(names)
            for name, b in zip(names, base):
                entries[name] = str(b * n)
            r = level(a.exe, a.work, f"{a.family}_{short}{n}", entries, 1.0, a.thermal_set)
            r["ladder_value"] = n
            r["h"] = 1.0 / n  # one direction refined, the others fixed
            rows.append(r)
            print(json.dumps(r), flush=True)
        result = {"family": a.family, "ladder": names,
                  "mesh_entries": FAMILIES[a.family], "thermal_sets": a.thermal_set,
                  "levels": rows,
                  "richardson": {k: richardson(rows, k) for k in
                                 ["peak_T_C", "mean_thickness_change_um", "dtv2_pp_um",
                                  "pressure_variation"]}}
        with open(a.json + ".tmp", "w") as fh:
            json.dump(result, fh, indent=1)
        os.replace(a.json + ".tmp", a.json)
        print(json.dumps(result["richardson"], indent=1))
        return
    os.makedirs(a.work, exist_ok=True)
    rows = []
    for f in a.levels:
        rows.append(level(a.exe, a.work, a.family, FAMILIES[a.family], f, a.thermal_set))
        print(json.dumps(rows[-1]), flush=True)
    result = {"family": a.family, "mesh_entries": FAMILIES[a.family],
              "thermal_sets": a.thermal_set, "levels": rows,
              "richardson": {k: richardson(rows, k) for k in
                             ["peak_T_C", "mean_thickness_change_um", "dtv2_pp_um",
                              "pressure_variation"]}}
    tmp = a.json + ".tmp"
    with open(tmp, "w") as fh:
        json.dump(result, fh, indent=1)
    os.replace(tmp, a.json)
    print(json.dumps(result["richardson"], indent=1))


if __name__ == "__main__":
    main()
