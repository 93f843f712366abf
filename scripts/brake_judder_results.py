"""Load brake-judder results into pandas (docs/formats.md, "Reading the results in Python").

Every CSV the tool writes loads with plain ``pandas.read_csv(path)`` or
``numpy.genfromtxt(path, delimiter=",", names=True)``; what is not a column (the table's format,
its description, values such as the applied line pressure) is in the JSON sidecar beside it,
``timeseries.csv`` -> ``timeseries.meta.json``. This module reads both and attaches the sidecar to
the DataFrame, and reads a whole results folder at once:

    import sys; sys.path.insert(0, "/path/to/brake-judder/scripts")   # or share/brake-judder
    import brake_judder_results as bjr

    run = bjr.load("results/default")      # a `brake-judder run` folder, or one stage's folder
    run.keys()                             # ['compare/contribution_pressure', ..., 'thermal/dtvT']
    ts = run["judder/with_tm/timeseries"]  # pandas.DataFrame
    ts.attrs["properties"]["line_pressure_bar"]
    run.json["summary"]["figures"]["with_tm"]["max_bpv_bar"]
    dtv = bjr.angle_table(run["thermal/dtvT"])   # index time_s, columns the angle in deg (float)
    ring = dtv.iloc[:, :-1]                # without the closing 360 deg column
    ring.sub(ring.mean(axis=1), axis=0)    # DTV_T minus its circumferential mean

Only pandas and numpy are needed (Debian: python3-pandas, python3-numpy). For an xarray
DataArray of a wide table: ``xarray.DataArray(angle_table(df))`` (python3-xarray, not needed by
the project).

Files of the older layout ('#' comment lines above the header, bare-number angle columns) are
read too: their comments go to ``attrs["comments"]``.

pandas keeps ``DataFrame.attrs`` through most but not all operations: take what you need from it
right after loading.
"""

import json
import os
import re

import numpy as np
import pandas as pd

SIDECAR_FORMAT = "brake-judder-csv-meta/1"
_ANGLE_COLUMN = re.compile(r"^phi_([0-9]+)p([0-9]+)deg$")


def sidecar_path(csv_path):
    """'dir/timeseries.csv' -> 'dir/timeseries.meta.json'."""
    root, _ = os.path.splitext(csv_path)
    return root + ".meta.json"


def read_sidecar(csv_path):
    """The sidecar of a table as a dict, or None if there is none. ValueError if it is not one
    of ours."""
    path = sidecar_path(csv_path)
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        meta = json.load(f)
    if not isinstance(meta, dict) or meta.get("format") != SIDECAR_FORMAT:
        raise ValueError("%s: not a table sidecar (\"format\" must be \"%s\")"
                         % (path, SIDECAR_FORMAT))
    return meta


def read_table(path):
    """One CSV as a pandas.DataFrame; attrs: file, meta (the sidecar or {}), table_format,
    description, properties, and comments (the '#' lines of a file of the older layout)."""
    with open(path) as f:
        first = f.readline()
    comments = []
    if first.lstrip().startswith("#"):
        with open(path) as f:
            comments = [l.strip()[1:].strip() for l in f if l.lstrip().startswith("#")]
        df = pd.read_csv(path, comment="#", skip_blank_lines=True)
    else:
        df = pd.read_csv(path)
    meta = read_sidecar(path) or {}
    df.attrs["file"] = os.path.abspath(path)
    df.attrs["meta"] = meta
    df.attrs["table_format"] = meta.get("table_format", "")
    df.attrs["description"] = meta.get("description", [])
    df.attrs["properties"] = meta.get("properties", {})
    df.attrs["comments"] = comments
    return df


def angle_of_column(name):
    """The disc angle [deg] of a wide table's column: 'phi_006p500deg' -> 6.5 (and '6.5', the
    older layout, -> 6.5); None for any other column."""
    m = _ANGLE_COLUMN.match(name)
    if m:
        return float(m.group(1) + "." + m.group(2))
    try:
        return float(name)
    except ValueError:
        return None


def angle_table(df, index="time_s"):
    """A wide table (dtvT.csv; face_displacement.csv with index=["time_s", "radius_mm", "side"])
    as a DataFrame indexed by `index` whose columns are the angles in degrees (floats, exact
    from the sidecar's properties.angles_deg when it has them)."""
    index = [index] if isinstance(index, str) else list(index)
    angle_cols = [c for c in df.columns if c not in index and angle_of_column(c) is not None]
    angles = [angle_of_column(c) for c in angle_cols]
    exact = df.attrs.get("properties", {}).get("angles_deg")
    if exact is not None and len(exact) == len(angles):
        if max(abs(a - e) for a, e in zip(angles, exact)) > 5.001e-4:
            raise ValueError("%s: column names disagree with properties.angles_deg"
                             % df.attrs.get("file", "table"))
        angles = [float(e) for e in exact]
    out = df.set_index(index)[angle_cols]
    out.columns = pd.Index(angles, name="phi_deg")
    out.attrs = dict(df.attrs)
    return out


class Results:
    """The tables and JSON files of a results folder, by path relative to it without the
    extension ('thermal/dtvT', 'judder/with_tm/timeseries', 'summary')."""

    def __init__(self, folder):
        self.folder = os.path.abspath(folder)
        if not os.path.isdir(self.folder):
            raise FileNotFoundError("%s: no such results folder" % folder)
        self.tables = {}
        self.json = {}
        for root, dirs, files in os.walk(self.folder):
            dirs.sort()
            for name in sorted(files):
                path = os.path.join(root, name)
                key = os.path.relpath(path, self.folder)
                if ".tmp-" in name or name.endswith(".meta.json"):
                    continue
                if name.endswith(".csv"):
                    self.tables[key[:-len(".csv")]] = read_table(path)
                elif name.endswith(".json"):
                    with open(path) as f:
                        self.json[key[:-len(".json")]] = json.load(f)

    def __getitem__(self, key):
        if key in self.tables:
            return self.tables[key]
        if key in self.json:
            return self.json[key]
        raise KeyError("%s: no table or JSON file '%s' (have: %s)"
                       % (self.folder, key, ", ".join(self.keys())))

    def __contains__(self, key):
        return key in self.tables or key in self.json

    def keys(self):
        """The tables' keys, then the JSON files'."""
        return sorted(self.tables) + sorted(self.json)

    @property
    def summary(self):
        """summary.json of the folder (None if it has none)."""
        return self.json.get("summary")

    def __repr__(self):
        return "Results(%r: %d tables, %d JSON files)" % (self.folder, len(self.tables),
                                                          len(self.json))


def load(folder):
    """Every table and JSON file of a results folder (the output of `brake-judder run`, or of one
    stage: mesh, thermal, judder, compare, tei, synth, close-loop, sweep)."""
    return Results(folder)


if __name__ == "__main__":
    import sys
    if len(sys.argv) != 2:
        sys.stderr.write("usage: brake_judder_results.py RESULTS_FOLDER\n")
        sys.exit(2)
    r = load(sys.argv[1])
    print(r)
    for k in sorted(r.tables):
        t = r.tables[k]
        print("  %-45s %7d rows x %3d columns  %s" % (k + ".csv", len(t), len(t.columns),
                                                     t.attrs["table_format"]))
