#!/usr/bin/python3
"""Writes dtv0-example.csv: a SYNTHETIC cold run-out in the dtv0.csv format of the measured-run
spec (brake-dyno-run/1), shaped like a dial-gauge measurement of a judder-prone disc.

DTV0 = inner + outer - mean is 2nd-order dominant (45 um amplitude at R_e = 95.7 mm, i.e.
90 um peak-to-peak, growing 10 % per 35 mm of radius), with a little 1st (4 um) and 3rd (3 um)
order; the mid-plane run-out (LRO, (inner - outer)/2) is 1st order, 25 um; each face reading has
gaussian noise (sigma 0.4 um). Three radii (the sensor radii 80, 95.7, 115 mm), every 5 deg.
The 90 um peak-to-peak is the size NOTES.md section 3 infers for the paper's Fig. 9 DTV0 (the
figure itself is not in the text): a calibrated guess, not a measured value.
Run: /usr/bin/python3 meshes/make_example_dtv0.py  (deterministic: fixed seed).
"""
import os

import numpy as np

rng = np.random.default_rng(20140615)
radii = [80.0, 95.7, 115.0]
angles = np.arange(0, 360, 5.0)
lines = [
    "# Example cold run-out (dtv0.csv of the measured-run format brake-dyno-run/1).",
    "# SYNTHETIC, not a measurement: written by meshes/make_example_dtv0.py (fixed seed).",
    "# DTV0: 2nd order 45 um amplitude at 95.7 mm (90 um peak-to-peak), 1st order 4 um, 3rd order",
    "# 3 um; mid-plane run-out 1st order 25 um; noise sigma 0.4 um per face reading.",
    "# angle_deg, radius_mm, inner_um, outer_um",
    "angle_deg,radius_mm,inner_um,outer_um",
]
d = np.pi / 180
for r in radii:
    s = 1.0 + 0.1 * (r - 95.7) / 35.0
    for a in angles:
        dtv = s * (45 * np.cos(2 * a * d - 40 * d) + 4 * np.cos(a * d - 30 * d)
                   + 3 * np.cos(3 * a * d - 200 * d))
        lro = 25 * np.cos(a * d - 110 * d)
        inner = 0.5 * dtv + lro + rng.normal(0, 0.4)
        outer = 0.5 * dtv - lro + rng.normal(0, 0.4)
        lines.append(f"{a:g},{r:g},{inner:.2f},{outer:.2f}")
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "dtv0-example.csv")
with open(out, "w") as f:
    f.write("\n".join(lines) + "\n")
