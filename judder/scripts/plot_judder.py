#!/usr/bin/env python3
"""Figures of the judder analysis, drawn from the CSVs the C++ code writes (no numbers computed
here beyond reshaping for the plots).

  plot_judder.py run DIR       DIR from analyse_run(): signals.csv, revolutions.csv,
                               order_map_*.csv, waterfall_*.csv  ->  fig12_time.png,
                               fig13_waterfall.png, order_map.png
  plot_judder.py compare DIR   DIR from `brake-judder compare`: with/, without/,
                               envelopes_*.csv, contribution_*.csv  ->  compare_time.png,
                               envelopes.png, fig14_contribution.png

Exit status: 0 ok, 2 usage or missing file, 3 matplotlib/numpy not installed.
"""
import json
import os
import signal
import sys
import warnings

try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:  # the CSVs are the results; the caller turns this into a warning
    sys.stderr.write("plot_judder.py: %s (install python3-matplotlib)\n" % e)
    sys.exit(3)


class Table:
    """A CSV of the project: '#' comments, one header line, numbers ('nan' = missing)."""

    def __init__(self, names, values):
        self.dtype = type("dtype", (), {"names": tuple(names)})
        self._col = {n: values[:, k] for k, n in enumerate(names)}
        self.size = values.shape[0]

    def __getitem__(self, name):
        return self._col[name]


def read(path):
    if not os.path.isfile(path):
        sys.stderr.write("plot_judder.py: missing %s\n" % path)
        sys.exit(2)
    with open(path) as f:
        header = f.readline()
        while header and (not header.strip() or header.lstrip().startswith("#")):
            header = f.readline()
        names = [n.strip() for n in header.split(",")]
        try:  # numpy's C reader: ~10 times faster than the loop below on a 13 000-row table
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # "input contained no data" for an empty table
                values = np.loadtxt(f, delimiter=",", comments="#", ndmin=2)
            return Table(names, values.reshape(-1, len(names)))
        except ValueError:  # empty fields (missing values): the general reader below
            pass
    with open(path) as f:
        lines = [l for l in f if l.strip() and not l.lstrip().startswith("#")]
    rows = [[float(x) if x.strip() else np.nan for x in l.split(",")] for l in lines[1:]]
    values = np.array(rows, dtype=float).reshape(len(rows), len(names))
    return Table(names, values)


def grid(path, x_name):
    """Long-format map (time_s, speed_rpm, <x>, amplitude_*) -> x, time, speed, A[frame, x]."""
    d = read(path)
    amp_name = [n for n in d.dtype.names if n.startswith("amplitude")][0]
    if d.size == 0:
        return None
    t = d["time_s"]
    starts = np.flatnonzero(np.r_[True, np.diff(t) != 0])
    n_x = starts[1] - starts[0] if len(starts) > 1 else len(t)
    n_f = len(t) // n_x
    x = d[x_name][:n_x]
    a = d[amp_name][: n_f * n_x].reshape(n_f, n_x)
    unit = {"ms2": "m/s²", "Nm": "N·m"}.get(amp_name.replace("amplitude_", ""),
                                          amp_name.replace("amplitude_", ""))
    return x, t[starts][:n_f], d["speed_rpm"][starts][:n_f], a, unit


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


def save(fig, path):
    fig.tight_layout()
    savefig_atomically(fig, path, dpi=110)
    plt.close(fig)
    print("[plot] wrote %s" % path)


def time_panels(axes, s, label, style):
    a = axes.ravel()
    a[0].plot(s["time_s"], s["speed_rpm"], style, label=label)
    a[0].set_ylabel("speed [rpm]")
    a[1].plot(s["time_s"], s["caliper_accel_ms2"], style, lw=0.5, label=label)
    a[1].set_ylabel("caliper acceleration [m/s²]")
    a[2].plot(s["time_s"], s["pressure_bar"], style, lw=0.6, label=label)
    a[2].set_ylabel("brake pressure P_b [bar]")
    a[3].plot(s["time_s"], s["bpv_bar"], style, lw=0.6, label=label)
    a[3].set_ylabel("BPV = P_b − P0 [bar]")
    a[4].plot(s["time_s"], s["torque_Nm"], style, lw=0.6, label=label)
    a[4].set_ylabel("brake torque M_b [N·m]")
    a[5].plot(s["time_s"], s["btv_Nm"], style, lw=0.6, label=label)
    a[5].set_ylabel("BTV [N·m]")
    for ax in a:
        ax.set_xlabel("time [s]")
        ax.grid(alpha=0.3)


def plot_run(d):
    s = read(os.path.join(d, "signals.csv"))
    r = read(os.path.join(d, "revolutions.csv"))
    fig, axes = plt.subplots(3, 2, figsize=(12, 9), sharex=True)
    time_panels(axes, s, "sampled signal", "-")
    ok = r["complete"] > 0.5
    ax = axes.ravel()
    ax[3].plot(r["t_mid_s"][ok], r["bpv_p2p_bar"][ok], "o-", ms=3, color="C3",
               label="peak-to-peak per revolution")
    ax[5].plot(r["t_mid_s"][ok], r["btv_p2p_Nm"][ok], "o-", ms=3, color="C3",
               label="peak-to-peak per revolution")
    ax[3].legend(fontsize=8)
    ax[5].legend(fontsize=8)
    fig.suptitle("Judder run in the time domain (cf. paper Fig. 12)")
    save(fig, os.path.join(d, "fig12_time.png"))

    names = [("btv", "BTV"), ("bpv", "BPV"), ("caliper_accel", "caliper acceleration")]
    names = [(n, l) for n, l in names if os.path.isfile(os.path.join(d, "waterfall_%s.csv" % n))]
    fig, axes = plt.subplots(1, len(names), figsize=(5 * len(names), 5), squeeze=False)
    for ax, (n, label) in zip(axes[0], names):
        g = grid(os.path.join(d, "waterfall_%s.csv" % n), "frequency_Hz")
        if g is None:
            continue
        f, t, v, a, unit = g
        m = ax.pcolormesh(f, v, a, shading="nearest", cmap="viridis")
        fig.colorbar(m, ax=ax, label="amplitude [%s]" % unit)
        vv = np.linspace(0, max(v.max(), 1), 50)
        for order in (1, 2, 4):
            ax.plot(order * vv / 60, vv, "w--", lw=0.8)
            ax.text(order * vv[-1] / 60, vv[-1], " %d." % order, color="w", fontsize=8,
                    va="top")
        ax.set_xlim(f[0], f[-1])
        ax.set_ylim(v.min(), v.max())
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel("speed [rpm]")
        ax.set_title("STFT waterfall: %s" % label)
    fig.suptitle("Frequency vs speed (cf. paper Fig. 13); dashed: 1st, 2nd, 4th order")
    save(fig, os.path.join(d, "fig13_waterfall.png"))

    names = [(n, l) for n, l in [("btv", "BTV"), ("bpv", "BPV"),
                                 ("caliper_accel", "caliper acceleration")]
             if os.path.isfile(os.path.join(d, "order_map_%s.csv" % n))]
    fig, axes = plt.subplots(1, len(names), figsize=(5 * len(names), 4.5), squeeze=False)
    for ax, (n, label) in zip(axes[0], names):
        g = grid(os.path.join(d, "order_map_%s.csv" % n), "order")
        if g is None:
            continue
        o, t, v, a, unit = g
        m = ax.pcolormesh(o, t, a, shading="nearest", cmap="magma")
        fig.colorbar(m, ax=ax, label="amplitude [%s]" % unit)
        ax.set_xlabel("order [cycles/rev]")
        ax.set_ylabel("time [s]")
        ax.set_title("order map: %s" % label)
    save(fig, os.path.join(d, "order_map.png"))


RUNS = [("without", "without T-M (DTV0)", "C0"), ("with", "with T-M (DTV0 + DTV_T)", "C3")]


def zoom_window(d, revs):
    """Three revolutions of the with-T-M run centred on its largest BPV (figures.json, from the
    C++ analysis), else on its last complete revolution."""
    t_at = np.nan
    path = os.path.join(d, "with", "figures.json")
    if os.path.isfile(path):
        with open(path) as f:
            t_at = json.load(f).get("max_bpv_time_s", np.nan)
    ok = revs["complete"] > 0.5
    if not ok.any():
        return None
    t_mid = revs["t_mid_s"][ok]
    k = int(np.argmin(abs(t_mid - t_at))) if np.isfinite(t_at) else len(t_mid) - 1
    k = min(max(k, 1), len(t_mid) - 2)
    return revs["t_begin_s"][ok][k - 1], revs["t_end_s"][ok][k + 1]


def plot_compare_time(d):
    """Fig. 12 without and with T-M in a form where the two can be told apart: per revolution
    the range (min-max band, from revolutions.csv) and the peak-to-peak BPV/BTV instead of two
    overlaid 40 Hz signals, and a zoomed window of the raw signals around the largest BPV."""
    sig = {k: read(os.path.join(d, k, "signals.csv")) for k, _, _ in RUNS}
    rev = {k: read(os.path.join(d, k, "revolutions.csv")) for k, _, _ in RUNS}
    fig, axes = plt.subplots(4, 2, figsize=(12, 12))
    (a_speed, a_acc), (a_p, a_m), (a_bpv, a_btv), (z_p, z_m) = axes
    window = zoom_window(d, rev["with"])
    for key, label, c in RUNS:
        s, r = sig[key], rev[key]
        ok = r["complete"] > 0.5
        t = r["t_mid_s"][ok]
        a_speed.plot(s["time_s"], s["speed_rpm"], color=c, lw=1.0,
                     ls="-" if key == "without" else "--", label=label)
        for ax, lo, hi, mean in [
                (a_p, "pressure_min_bar", "pressure_max_bar", "pressure_mean_bar"),
                (a_m, "torque_min_Nm", "torque_max_Nm", "torque_mean_Nm"),
                (a_acc, "caliper_accel_min_ms2", "caliper_accel_max_ms2", None)]:
            if lo not in r.dtype.names:
                continue
            ax.fill_between(t, r[lo][ok], r[hi][ok], color=c, alpha=0.3, lw=0,
                            label="%s: min-max per revolution" % label)
            ax.plot(t, r[lo][ok], color=c, lw=0.8)
            ax.plot(t, r[hi][ok], color=c, lw=0.8)
            if mean:
                ax.plot(t, r[mean][ok], color=c, lw=0.8, ls=":",
                        label="%s: mean per revolution" % label)
        a_bpv.plot(t, r["bpv_p2p_bar"][ok], "o-", ms=2.5, lw=1, color=c, label=label)
        a_btv.plot(t, r["btv_p2p_Nm"][ok], "o-", ms=2.5, lw=1, color=c, label=label)
        if window:
            w = (s["time_s"] >= window[0]) & (s["time_s"] <= window[1])
            z_p.plot(s["time_s"][w], s["pressure_bar"][w], color=c, lw=1, label=label)
            z_m.plot(s["time_s"][w], s["torque_Nm"][w], color=c, lw=1, label=label)
    a_speed.set_ylabel("disc speed [rpm]")
    a_acc.set_ylabel("caliper acceleration [m/s²]")
    a_p.set_ylabel("brake pressure P_b [bar]")
    a_m.set_ylabel("brake torque M_b [N·m]")
    a_bpv.set_ylabel("BPV peak-to-peak per revolution [bar]")
    a_btv.set_ylabel("BTV peak-to-peak per revolution [N·m]")
    z_p.set_ylabel("brake pressure P_b [bar]")
    z_m.set_ylabel("brake torque M_b [N·m]")
    if window:
        for ax in (a_p, a_m, a_bpv, a_btv):
            ax.axvspan(window[0], window[1], color="0.85", zorder=0)
        z_p.set_title("zoom: 3 revolutions around the largest BPV with T-M (grey band above)",
                      fontsize=9)
        z_m.set_title("zoom: the same window", fontsize=9)
    for ax in axes.ravel():
        ax.set_xlabel("time [s]")
        ax.grid(alpha=0.3)
    for ax in (a_speed, a_bpv, z_p):
        ax.legend(fontsize=8)
    a_p.legend(fontsize=7, loc="lower left")
    fig.suptitle("Without and with T-M coupling (cf. paper Fig. 12): per-revolution ranges, "
                 "peak-to-peak variations and a zoomed window")
    save(fig, os.path.join(d, "compare_time.png"))


def plot_compare(d):
    wo = read(os.path.join(d, "without", "signals.csv"))
    w = read(os.path.join(d, "with", "signals.csv"))
    plot_compare_time(d)

    fig, axes = plt.subplots(2, 1, figsize=(11, 8), sharex=True)
    for ax, (name, col, unit) in zip(axes, [("pressure", "pressure_bar", "bar"),
                                            ("torque", "torque_Nm", "Nm")]):
        e = read(os.path.join(d, "envelopes_%s.csv" % name))
        for flag, s, label, c in [(0, wo, "without T-M", "C0"), (1, w, "with T-M", "C1")]:
            k = e["with_tm"] == flag
            ax.plot(s["time_s"], s[col], color=c, lw=0.3, alpha=0.5)
            ax.plot(e["upper_time_s"][k], e["upper_" + unit][k], color=c, lw=1.2,
                    label="%s: E_u, E_l" % label)
            ax.plot(e["lower_time_s"][k], e["lower_" + unit][k], color=c, lw=1.2)
            ax.plot(e["trend_time_s"][k], e["trend_" + unit][k], color=c, lw=0.8, ls="--")
        ax.set_ylabel("%s [%s]" % (name, unit.replace("Nm", "N·m")))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("Envelopes: one max and one min per judder cycle (dashed: cycle mean)")
    save(fig, os.path.join(d, "envelopes.png"))

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
    for ax, name in zip(axes, ["pressure", "torque"]):
        c = read(os.path.join(d, "contribution_%s.csv" % name))
        ax.plot(c["time_s"], c["c_upper_pct"], lw=0.6, alpha=0.7, label="C_u")
        ax.plot(c["time_s"], c["c_lower_pct"], lw=0.6, alpha=0.7, label="C_l")
        ax.plot(c["time_s"], c["c_average_pct"], lw=0.8, label="C_a")
        ax.plot(c["time_s"], c["c_average_smoothed_pct"], "k", lw=2, label="C_a smoothed")
        ax.set_title("T-M contribution on brake %s" % name)
        ax.set_xlabel("time [s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("contribution [%]")
    # The definition in the sidecar contribution_pressure.meta.json (docs/formats.md).
    definition = ""
    side = os.path.join(d, "contribution_pressure.meta.json")
    if os.path.isfile(side):
        with open(side) as f:
            definition = json.load(f).get("properties", {}).get("definition", "")
    fig.suptitle("Contribution of T-M coupling (cf. paper Fig. 14)" +
                 (" — definition '%s'" % definition if definition else ""))
    save(fig, os.path.join(d, "fig14_contribution.png"))


def main(argv):
    if len(argv) != 3 or argv[1] not in ("run", "compare"):
        sys.stderr.write(__doc__)
        return 2
    if argv[1] == "run":
        plot_run(argv[2])
    else:
        plot_compare(argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
