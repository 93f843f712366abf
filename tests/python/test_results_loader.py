"""scripts/brake_judder_results.py reads a `brake-judder run` folder, one stage's folder and
files of the older layout ('#' comments above the header, bare-number angle columns), with the
sidecar metadata attached.

usage: test_results_loader.py RUN_FOLDER SCRATCH_FOLDER   (PYTHONPATH holds scripts/)
Exit status 0 if every check passes, 1 if not, 77 if pandas is missing (CTest: skipped).
"""

import json
import os
import shutil
import sys
import unittest

try:
    import pandas  # noqa: F401
except ImportError:
    print("pandas is not installed (Debian: python3-pandas): skipped")
    sys.exit(77)

import numpy as np

import brake_judder_results as bjr

RUN = None
SCRATCH = None


class RunFolder(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.results = bjr.load(RUN)

    def test_every_stage_table_and_the_summary_are_there(self):
        for key in ("mesh/face_runout", "judder/without_tm/timeseries",
                    "judder/with_tm/timeseries", "thermal/dtvT", "thermal/sensors",
                    "thermal/energy", "compare/contribution_pressure"):
            self.assertIn(key, self.results.tables, key)
        self.assertIn("figures", self.results.summary)
        self.assertNotIn("thermal/dtvT.meta", self.results.json)  # sidecars are attrs, not files

    def test_timeseries_carries_the_applied_pressure_of_its_stage(self):
        ts = self.results["judder/with_tm/timeseries"]
        stage = self.results.json["judder/with_tm/summary"]
        self.assertEqual(ts.attrs["properties"]["line_pressure_bar"],
                         stage["inputs"]["line_pressure_bar"])
        self.assertEqual(ts.attrs["table_format"], "brake-judder-timeseries/1")
        # bpv_bar = pressure_bar - P0 in every row
        p0 = ts.attrs["properties"]["line_pressure_bar"]
        self.assertLess(np.max(np.abs(ts["pressure_bar"] - p0 - ts["bpv_bar"])), 1e-6)
        self.assertEqual(len(ts), ts.attrs["meta"]["n_rows"])

    def test_dtv_table_becomes_time_by_angle_with_the_exact_angles(self):
        df = self.results["thermal/dtvT"]
        t = bjr.angle_table(df)
        self.assertEqual(t.index.name, "time_s")
        self.assertEqual(t.columns.name, "phi_deg")
        angles = t.columns.to_numpy()
        self.assertEqual(angles[0], 0.0)
        self.assertEqual(angles[-1], 360.0)
        self.assertTrue(np.all(np.diff(angles) > 0))
        self.assertEqual(list(angles), df.attrs["properties"]["angles_deg"])
        self.assertEqual(t.shape, (len(df), len(df.columns) - 1))
        # the closing column repeats the first
        self.assertTrue(np.allclose(t.iloc[:, 0], t.iloc[:, -1]))
        self.assertGreater(df.attrs["properties"]["radius_mm"], 0)
        self.assertTrue(t.index.is_monotonic_increasing)

    def test_face_displacement_table_is_indexed_by_time_radius_and_side(self):
        t = bjr.angle_table(self.results["thermal/face_displacement"], ["time_s", "radius_mm", "side"])
        self.assertEqual(t.columns[-1], 360.0)
        self.assertEqual(sorted(set(t.index.get_level_values("side"))), [-1.0, 1.0])

    def test_a_stage_folder_loads_on_its_own_to_the_same_tables(self):
        stage = bjr.load(os.path.join(RUN, "thermal"))
        self.assertIn("dtvT", stage.tables)
        self.assertTrue(stage["dtvT"].equals(self.results["thermal/dtvT"]))
        self.assertIn("summary", stage.json)
        with self.assertRaises(KeyError) as e:
            stage["no_such_table"]
        self.assertIn("dtvT", str(e.exception))  # names what there is


OLD_DTVT = """# format = brake-judder-dtvT/1
# radius_mm = 95.7
# values: thermal change of disc thickness [um]; rows: time [s]; columns: disc-frame angle [deg]
time_s,0,45,90,135,180,225,270,315,360
0,0,0,0,0,0,0,0,0,0
1,1,2,3,4,5,6,7,8,1
"""


class OlderLayout(unittest.TestCase):
    def setUp(self):
        shutil.rmtree(SCRATCH, ignore_errors=True)
        os.makedirs(SCRATCH)

    def test_comment_lines_and_bare_angle_columns_are_read(self):
        path = os.path.join(SCRATCH, "dtvT.csv")
        with open(path, "w") as f:
            f.write(OLD_DTVT)
        df = bjr.read_table(path)
        self.assertEqual(len(df), 2)
        self.assertEqual(df.attrs["comments"][0], "format = brake-judder-dtvT/1")
        self.assertEqual(df.attrs["meta"], {})
        t = bjr.angle_table(df)
        self.assertEqual(list(t.columns), [0, 45, 90, 135, 180, 225, 270, 315, 360])
        self.assertEqual(t.loc[1.0, 90.0], 3.0)

    def test_a_sidecar_of_another_format_is_an_error_naming_it(self):
        path = os.path.join(SCRATCH, "x.csv")
        with open(path, "w") as f:
            f.write("time_s,a\n0,1\n")
        with open(os.path.join(SCRATCH, "x.meta.json"), "w") as f:
            json.dump({"format": "something-else/1"}, f)
        with self.assertRaises(ValueError) as e:
            bjr.read_table(path)
        self.assertIn("x.meta.json", str(e.exception))

    def test_angle_column_names_round_trip(self):
        self.assertEqual(bjr.angle_of_column("phi_006p500deg"), 6.5)
        self.assertEqual(bjr.angle_of_column("phi_360p000deg"), 360.0)
        self.assertEqual(bjr.angle_of_column("6.5"), 6.5)
        self.assertIsNone(bjr.angle_of_column("time_s"))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.stderr.write(__doc__)
        sys.exit(2)
    RUN, SCRATCH = sys.argv[1], sys.argv[2]
    if not os.path.isfile(os.path.join(RUN, "summary.json")):
        sys.stderr.write("%s: no summary.json: run the smoke test first (CTest fixture "
                         "pipeline_smoke_run)\n" % RUN)
        sys.exit(1)
    result = unittest.main(argv=[sys.argv[0], "-v"], exit=False).result
    sys.exit(0 if result.wasSuccessful() else 1)
