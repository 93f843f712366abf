"""Every CSV under a results folder loads with pandas.read_csv(path) and
numpy.genfromtxt(path, delimiter=",", names=True), with no further arguments, to the same
columns and rows, and agrees with its sidecar (docs/formats.md).

usage: check_csv_loading.py FOLDER [--expect REL.csv ...]

Checks per table: the first line is the header (no '#' line anywhere: pandas would read it as a
data row); pandas' and numpy's column names are the header's, unchanged (numpy deletes
characters outside [A-Za-z0-9_]); every column is numeric for pandas (an 'object' column means
text where a number belongs); the same number of rows and the same values (nan where nan) from
both; the sidecar <stem>.meta.json exists, is of format brake-judder-csv-meta/1 and names this
table, its columns and its row count. Files of the measured-run format (channels.csv, dtv0.csv
beside a run.json) have no sidecar by that format's rules. Exit status 0 if all pass, 1 if not,
77 if pandas is not installed (CTest: skipped).
"""

import json
import os
import sys
import warnings

import numpy as np

try:
    import pandas as pd
except ImportError:
    print("pandas is not installed (Debian: python3-pandas): skipped")
    sys.exit(77)

SIDECAR_FORMAT = "brake-judder-csv-meta/1"


def check(path, problems):
    name = os.path.basename(path)
    with open(path) as f:
        lines = f.read().splitlines()
    header = lines[0].split(",") if lines else []
    if not lines or lines[0].lstrip().startswith("#"):
        problems.append("%s: the first line is not the header: %r" % (path, lines[:1]))
        return None
    hashes = [i + 1 for i, l in enumerate(lines) if l.lstrip().startswith("#")]
    if hashes:
        problems.append("%s: '#' lines at %s (pandas reads them as rows)" % (path, hashes[:5]))
    df = pd.read_csv(path)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # numpy warns (not fails) on an empty table
        arr = np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True))
    names_pd = list(df.columns)
    names_np = list(arr.dtype.names or [])
    if names_pd != header:
        problems.append("%s: pandas columns %s != header %s" % (path, names_pd[:6], header[:6]))
    if names_np != header:
        diff = [(a, b) for a, b in zip(header, names_np) if a != b]
        problems.append("%s: numpy renames columns: %s" % (path, diff[:6]))
    if len(df) != len(arr):
        problems.append("%s: pandas %d rows, numpy %d" % (path, len(df), len(arr)))
    # (an empty table, e.g. an order map of a stop too short for one window, has no dtype)
    text = [c for c in df.columns if len(df) and df[c].dtype.kind not in "fiu"]
    if text:
        problems.append("%s: non-numeric columns for pandas: %s" % (path, text[:6]))
    elif names_np == header and len(df) == len(arr):
        for c in header:
            a, b = df[c].to_numpy(dtype=float), arr[c].astype(float)
            if not np.array_equal(a, b, equal_nan=True):
                problems.append("%s: column %s differs between pandas and numpy" % (path, c))
    side = os.path.splitext(path)[0] + ".meta.json"
    external = name in ("channels.csv", "dtv0.csv") and os.path.isfile(
        os.path.join(os.path.dirname(path), "run.json"))
    if not os.path.isfile(side):
        if not external:
            problems.append("%s: no sidecar %s" % (path, os.path.basename(side)))
        return len(df), len(header), "(measured-run format: no sidecar)" if external else ""
    with open(side) as f:
        meta = json.load(f)
    if meta.get("format") != SIDECAR_FORMAT:
        problems.append("%s: format %r" % (side, meta.get("format")))
    if meta.get("table") != name:
        problems.append("%s: table %r, expected %r" % (side, meta.get("table"), name))
    if meta.get("columns") != header:
        problems.append("%s: columns %s != the table's %s"
                        % (side, (meta.get("columns") or [])[:6], header[:6]))
    if meta.get("n_rows") != len(df):
        problems.append("%s: n_rows %r, the table has %d" % (side, meta.get("n_rows"), len(df)))
    if not isinstance(meta.get("description"), list) or not isinstance(meta.get("properties"),
                                                                       dict):
        problems.append("%s: description (list) or properties (object) missing" % side)
    return len(df), len(header), meta.get("table_format", "")


def main(argv):
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    folder = argv[1]
    expect = argv[argv.index("--expect") + 1:] if "--expect" in argv else []
    problems = []
    found = []
    for root, dirs, files in os.walk(folder):
        dirs.sort()
        for f in sorted(files):
            if f.endswith(".csv") and ".tmp-" not in f:
                found.append(os.path.relpath(os.path.join(root, f), folder))
    for rel in expect:
        if rel not in found:
            problems.append("%s: expected table %s is missing" % (folder, rel))
    if not found:
        problems.append("%s: no CSV file at all" % folder)
    for rel in found:
        try:
            r = check(os.path.join(folder, rel), problems)
        except Exception as e:  # a loader that raises is a finding, named with the file
            problems.append("%s: %s: %s" % (rel, type(e).__name__, e))
            continue
        if r:
            print("%-50s %7d rows %4d columns  %s" % (rel, r[0], r[1], r[2]))
    for p in problems:
        print("PROBLEM: " + p)
    print("%d tables, %d problems" % (len(found), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
