#!/usr/bin/env pvpython
"""Standard ParaView views of a `brake-judder run` results folder, rendered to PNG.

  pvpython pipeline/scripts/render_views.py RUN_DIR [TIME_S]

Opens RUN_DIR/thermal/thermal.pvd (physical time, fields temperature_C [C] and
displacement_m [m]) and writes into RUN_DIR/report/:
  paraview_temperature_4s.png   temperature on the disc surface at TIME_S (default 4 s), viewed
                                 on the inboard friction face (paper Fig. 7a)
  paraview_thickness_4s.png     axial displacement (the thickness change is inner + outer face
                                 displacement, paper Fig. 8a), same view, deformation x 200
Needs ParaView's pvpython (not a dependency of the build; the tests check the files with the
VTK library instead).
"""
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene,
                             GetColorTransferFunction, PVDReader, Render, SaveScreenshot, Show,
                             WarpByVector)

if len(sys.argv) < 2:
    sys.stderr.write(__doc__)
    sys.exit(2)
run = sys.argv[1]
t_view = float(sys.argv[2]) if len(sys.argv) > 2 else 4.0
pvd = os.path.join(run, "thermal", "thermal.pvd")
if not os.path.isfile(pvd):
    sys.stderr.write("render_views.py: missing %s\n" % pvd)
    sys.exit(2)
out = os.path.join(run, "report")
os.makedirs(out, exist_ok=True)

reader = PVDReader(FileName=pvd)
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
t = min(times, key=lambda x: abs(x - t_view))
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = t

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 1000]
view.OrientationAxesVisibility = 1

display = Show(reader, view)
ColorBy(display, ("POINTS", "temperature_C"))
lut = GetColorTransferFunction("temperature_C")
lut.ApplyPreset("Inferno (matplotlib)", True)
display.SetScalarBarVisibility(view, True)
display.RescaleTransferFunctionToDataRange(False, True)
view.CameraPosition = [0, 0, -0.6]  # looking at the inboard face (axis z)
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
view.ResetCamera()
Render(view)
SaveScreenshot(os.path.join(out, "paraview_temperature_%gs.png" % t_view), view)

display.Visibility = 0
warp = WarpByVector(Input=reader, Vectors=["POINTS", "displacement_m"], ScaleFactor=200.0)
wd = Show(warp, view)
ColorBy(wd, ("POINTS", "displacement_m", "Z"))
wd.SetScalarBarVisibility(view, True)
wd.RescaleTransferFunctionToDataRange(False, True)
Render(view)
SaveScreenshot(os.path.join(out, "paraview_thickness_%gs.png" % t_view), view)
print("[render_views] t = %g s: wrote %s" % (t, out))
