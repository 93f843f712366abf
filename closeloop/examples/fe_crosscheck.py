#!/usr/bin/env python3
"""Cross-check of the close-loop's effect (a) against the FE's DTV_T that is in the example's data.

usage: fe_crosscheck.py RUN_DIR FE_DTVT_CSV CLOSE_LOOP_SUMMARY_JSON OUT_PREFIX [COMMIT]

Writes OUT_PREFIX.json, OUT_PREFIX.md and (with matplotlib) OUT_PREFIX.png. Nothing is fitted here; all numbers come from the three
inputs:

- the FE's DTV_T(t, phi) table (format brake-judder-dtvT/1, the table the chain's with-T-M judder
  stage read and the synth was given): its 2nd-order Fourier coefficient c2(t) at every table
  time (the table is periodic-linear in phi, resampled at 0.01 deg; the trapezoidal sum is then
  exact to < 1e-6 of c2); the component in phase with DTV0's 2nd order, g(t) = |c2| cos(arg c2 -
  psi2), and in quadrature, q(t);
- the run: DTV0's 2nd-order phase psi2 from dtv0.csv (thickness = inner + outer at the radius
  nearest R_e = 95.7 mm) and the dissipated-energy fraction f(t) = 1 - (n(t)/n0)^2 from the
  measured speed (a 51-sample running median removes the speed noise and dropouts);
- the close-loop's summary.json: the fitted amplitude A of thermo_mechanical_dtv and its sigma.

Effect (a) is DTV_T = A f(t) cos(2 phi - psi2); A is the 2nd-order amplitude at the end of the
stop (peak-to-peak 2A). What the FE implies for A:
- A_end = g(t_stop): the definition of A applied to the FE's table;
- A_ls = sum f g / sum f^2 over the table's times: the least-squares projection of the FE's
  in-phase history on the effect's shape (what a fit in the thickness domain would give);
- the band [min g/f, max g/f] over the instants with f >= 0.25: if the judder's response to a
  DTV is linear and quasi-static (40 Hz is far below the pad modes), a least-squares fit of
  A f(t) to the response of g(t) is a weighted mean of g/f and lies in this band.
"""
import json
import sys

import numpy as np


def read_table(path):
    """Times [s], angles [deg] and values [um] of a brake-judder-dtvT/1 table.

    Present layout (docs/formats.md): the header is the first line, the angle columns are named
    phi_<deg>deg and the exact angles are in the sidecar <stem>.meta.json
    (properties.angles_deg). Older layout: '#' comment lines, then a header whose angle columns
    are the bare angles in degrees."""
    lines = [l for l in open(path) if not l.startswith("#") and l.strip()]
    header = lines[0].strip().split(",")
    data = np.array([[float(x) for x in l.strip().split(",")] for l in lines[1:]])
    sidecar = path[:-4] + ".meta.json" if path.endswith(".csv") else path + ".meta.json"
    try:
        meta = json.load(open(sidecar))
        angles = np.array(meta["properties"]["angles_deg"], dtype=float)
    except FileNotFoundError:
        angles = np.array([float(x) for x in header[1:]])
    if len(angles) != data.shape[1] - 1:
        sys.exit(f"fe_crosscheck.py: {path}: {data.shape[1] - 1} angle columns but "
                 f"{len(angles)} angles (header or {sidecar}); expected the same number")
    return data[:, 0], angles, data[:, 1:]


def fitted_parameter(parameters, name):
    """The entry `name` of an added effect's parameters: `name` itself or, as the close-loop
    names a per-run parameter, `name[<run>]` (the first such entry)."""
    if name in parameters:
        return parameters[name]
    for key, value in parameters.items():
        if key.startswith(name + "["):
            return value
    raise KeyError(f"close-loop summary: added effect has no parameter '{name}' "
                   f"(nor '{name}[<run>]'); it has {sorted(parameters)}")


def second_order(angles_deg, values):
    """c2 = (1/pi) int_0^2pi v(phi) e^{-2 i phi} dphi of the periodic-linear interpolant."""
    fine = np.arange(0.0, 360.0, 0.01)
    phi = np.deg2rad(fine)
    base = angles_deg[0]
    v = np.interp((fine - base) % 360.0 + base, angles_deg, values)
    return np.sum(v * np.exp(-2j * phi)) * np.deg2rad(0.01) / np.pi


def read_run(run_dir):
    cols = None
    rows = []
    for l in open(f"{run_dir}/channels.csv"):
        if l.startswith("#") or not l.strip():
            continue
        if cols is None:
            cols = l.strip().split(",")
            continue
        rows.append([float(x) if x.strip() not in ("", "nan", "NaN", "NAN") else np.nan
                     for x in l.strip().split(",")])
    data = np.array(rows)
    t = data[:, cols.index("time_s")]
    n = data[:, cols.index("speed_rpm")]
    ok = np.isfinite(n)
    t, n = t[ok], n[ok]
    half = 25
    n_smooth = np.array([np.median(n[max(0, k - half):k + half + 1]) for k in range(len(n))])
    dcols, drows = None, []
    for l in open(f"{run_dir}/dtv0.csv"):
        if l.startswith("#") or not l.strip():
            continue
        if dcols is None:
            dcols = l.strip().split(",")
            continue
        drows.append([float(x) for x in l.strip().split(",")])
    d = np.array(drows)
    r = d[:, dcols.index("radius_mm")]
    rr = r[np.argmin(abs(r - 95.7))]
    sel = r == rr
    ang = d[sel, dcols.index("angle_deg")]
    thick = d[sel, dcols.index("inner_um")] + d[sel, dcols.index("outer_um")]
    order = np.argsort(ang)
    ang, thick = ang[order], thick[order]
    ang_closed = np.append(ang, ang[0] + 360.0)
    thick_closed = np.append(thick, thick[0])
    c2_dtv0 = second_order(ang_closed, thick_closed)
    run = json.load(open(f"{run_dir}/run.json"))
    return t, n_smooth, run["initial_speed_rpm"], c2_dtv0, rr


def main():
    if len(sys.argv) not in (5, 6):
        sys.exit(__doc__)
    run_dir, table, summary_path, prefix = sys.argv[1:5]
    commit = sys.argv[5] if len(sys.argv) == 6 else "unknown"
    times, angles, values = read_table(table)
    c2 = np.array([second_order(angles, row) for row in values])
    t_run, n_run, n0, c2_dtv0, r_dtv0 = read_run(run_dir)
    psi2 = np.angle(c2_dtv0)
    g = np.abs(c2) * np.cos(np.angle(c2) - psi2)
    q = np.abs(c2) * np.sin(np.angle(c2) - psi2)
    f = np.clip(1.0 - (np.interp(times, t_run, n_run) / n0) ** 2, 0.0, 1.0)
    a_end = float(g[-1])
    a_ls = float(np.sum(f * g) / np.sum(f * f))
    band = f >= 0.25
    ratio = g[band] / f[band]
    summary = json.load(open(summary_path))
    fit = None
    for e in summary.get("added", []):
        if e["effect"] == "thermo_mechanical_dtv":
            p = fitted_parameter(e["parameters"], "dtvT_2nd_order_amplitude")
            # The BIC gain is in the ranking of the step that added the effect.
            dbic = e.get("delta_bic")
            for step in summary.get("steps", []):
                for r in step.get("ranking", []):
                    if r.get("effect") == e["effect"] and r.get("outcome") == "added":
                        dbic = r.get("delta_bic", dbic)
            fit = {"value_um": p["value"], "sigma_um": p["sigma"], "delta_bic": dbic}
    rank1 = summary["steps"][0]["ranking"][0]["effect"] if summary.get("steps") else None
    out = {
        "format": "brake-judder-example-crosscheck/1",
        "commit": commit,
        "fe_table": table,
        "fe_table_times_s": [float(times[0]), float(times[-1])],
        "dtv0_second_order_amplitude_um": float(abs(c2_dtv0)),
        "dtv0_second_order_phase_deg": float(np.degrees(psi2)),
        "dtv0_radius_mm": float(r_dtv0),
        "fe_second_order_amplitude_end_um": float(abs(c2[-1])),
        "fe_second_order_peak_to_peak_end_um": float(2 * abs(c2[-1])),
        "fe_phase_to_dtv0_end_deg": float(np.degrees(np.angle(c2[-1]) - psi2)),
        "fe_quadrature_end_um": float(q[-1]),
        "A_end_um": a_end,
        "A_least_squares_um": a_ls,
        "ratio_band_um": [float(ratio.min()), float(ratio.max())],
        "ratio_band_f_min": 0.25,
        "history": [{"time_s": float(times[i]), "f": float(f[i]), "g_um": float(g[i]),
                     "q_um": float(q[i])} for i in range(0, len(times), max(1, len(times) // 13))],
        "close_loop_rank_1": rank1,
        "close_loop_fit": fit,
        "close_loop_fast": summary.get("fast"),
        "excess_before": summary.get("excess_before"),
        "excess_after": summary.get("excess_after"),
    }
    if fit:
        out["fit_over_A_end"] = fit["value_um"] / a_end
        out["fit_minus_A_end_in_sigma"] = ((fit["value_um"] - a_end) / fit["sigma_um"]
                                           if fit["sigma_um"] else None)
        out["fit_inside_ratio_band"] = bool(ratio.min() - 3 * (fit["sigma_um"] or 0)
                                            <= fit["value_um"]
                                            <= ratio.max() + 3 * (fit["sigma_um"] or 0))
    with open(prefix + ".json", "w") as o:
        json.dump(out, o, indent=2)
    md = [
        "# Cross-check: effect (a) fitted by the close-loop vs the FE's DTV_T in the data",
        "",
        f"Code: {commit}. Written by closeloop/examples/fe_crosscheck.py (see its docstring for "
        "the definitions).",
        "",
        "| quantity | value |",
        "|---|---|",
        f"| DTV0 2nd order at {r_dtv0:g} mm (amplitude, phase) | {abs(c2_dtv0):.3f} um, "
        f"{np.degrees(psi2):.2f} deg |",
        f"| FE DTV_T 2nd order at the end of the table (t = {times[-1]:.3f} s): amplitude "
        f"(peak-to-peak) | {abs(c2[-1]):.4f} um ({2 * abs(c2[-1]):.4f} um) |",
        f"| its phase relative to DTV0's 2nd order | {np.degrees(np.angle(c2[-1]) - psi2):.3f} deg |",
        f"| A_end (in-phase amplitude at the end: what the FE says A is) | {a_end:.4f} um |",
        f"| A_ls (least-squares projection on A f(t)) | {a_ls:.4f} um |",
        f"| band of g/f over f >= 0.25 | {ratio.min():.4f} ... {ratio.max():.4f} um |",
    ]
    if fit:
        md += [
            f"| close-loop: ranked first | {rank1} |",
            f"| close-loop fit A +- 1 sigma ({'fast' if summary.get('fast') else 'default'} "
            f"resolution) | {fit['value_um']:.4f} +- {fit['sigma_um']:.4f} um |",
            f"| fit / A_end | {out['fit_over_A_end']:.4f} |",
            f"| (fit - A_end) / sigma | {out['fit_minus_A_end_in_sigma']:.2f} |",
            f"| fit inside the g/f band +- 3 sigma | {out['fit_inside_ratio_band']} |",
        ]
    else:
        md += [f"| close-loop | thermo_mechanical_dtv NOT added (ranked first: {rank1}) |"]
    md += ["", "FE in-phase (g) and quadrature (q) 2nd-order DTV_T against the energy fraction f:",
           "", "| t [s] | f | g [um] | q [um] | g/f [um] |", "|---|---|---|---|---|"]
    for h in out["history"]:
        gf = h["g_um"] / h["f"] if h["f"] > 0.05 else float("nan")
        md.append(f"| {h['time_s']:.2f} | {h['f']:.3f} | {h['g_um']:.4f} | {h['q_um']:.4f} | "
                  f"{gf:.4f} |")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4), dpi=100)
        ax.plot(times, g, "k-", lw=1.5, label="FE: 2nd-order DTV_T in phase with DTV0, g(t)")
        ax.plot(times, q, "k:", lw=1, label="FE: quadrature, q(t)")
        if fit:
            a = fit["value_um"]
            ax.plot(times, a * f, "r--", lw=1.5,
                    label=f"effect (a) fitted by the close-loop: A f(t), A = {a:.3f} um")
        ax.axhline(a_end, color="0.6", lw=0.8, ls="-.", label=f"A_end = {a_end:.3f} um")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("2nd-order amplitude [um]")
        ax.set_title("T-M in the data (FE) vs the close-loop's effect (a)", fontsize=10)
        ax.legend(fontsize=8, loc="lower right")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(prefix + ".png")
        md_fig = [f"", f"![FE vs effect (a)]({prefix.split('/')[-1]}.png)"]
    except ImportError:
        md_fig = ["", "(figure not drawn: matplotlib missing)"]
    with open(prefix + ".md", "w") as o:
        o.write("\n".join(md + md_fig) + "\n")
    print("\n".join(md[4:]), file=sys.stderr)


if __name__ == "__main__":
    main()
