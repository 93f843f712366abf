#!/usr/bin/python3
"""Standard views of the thermal stage's ParaView series, rendered offscreen to PNG with VTK's
own python (Debian's python3-vtk9, which libvtk9-dev depends on: no ParaView needed).

  /usr/bin/python3 pipeline/scripts/render_views.py RUN_DIR [TIME_S] [--size WxH] [--output DIR]

RUN_DIR is a `brake-judder run` results folder (its thermal/ subfolder is used) or a
`brake-judder thermal` output folder. Reads thermal_faces.pvd (the boundary faces with
boundary_id, temperature_C, thickness_change_um) at the output time nearest TIME_S (default 4 s,
the paper's Figs. 7a and 8a) and writes into DIR (default RUN_DIR/report, or the thermal folder
itself):
  paraview_temperature_<T>s.png  temperature [C] on the disc surface, seen from the inboard
                                 (piston) side
  paraview_thickness_<T>s.png    thickness change [um] (inner + outer face displacement away
                                 from the mid-plane, cold run-out excluded: dtvT.csv's quantity)
                                 on the inboard friction face, the rest of the disc grey
each with the time as a label and a colour bar over the range of what is shown.

Use /usr/bin/python3: a python of its own (pyenv, conda, /usr/local) does not see Debian's
vtkmodules. Debian's VTK 9.1 renders through X only (no EGL/OSMesa build): without a DISPLAY
the script restarts itself under xvfb-run (package xvfb, installed by scripts/install-deps.sh).
"""
import argparse
import os
import shutil
import sys
import xml.etree.ElementTree as ET

FRICTION_FACE_INBOARD = 10  # common/mesh_ids.h
FRICTION_FACE_OUTBOARD = 11
UNDER_XVFB = "BRAKE_RENDER_VIEWS_UNDER_XVFB"


def fail(message, status=2):
    sys.stderr.write("render_views.py: %s\n" % message)
    sys.exit(status)


def parse_arguments():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("run_dir", help="results folder of `brake-judder run` or `thermal`")
    p.add_argument("time_s", nargs="?", type=float, default=4.0,
                   help="simulated time of the view [s] (nearest output; default 4)")
    p.add_argument("--size", default="1200x1000", help="image size WxH in pixels")
    p.add_argument("--output", help="folder of the PNGs (default RUN_DIR/report)")
    a = p.parse_args()
    try:
        w, h = (int(v) for v in a.size.lower().split("x"))
        if not (16 <= w <= 8000 and 16 <= h <= 8000):
            raise ValueError
    except ValueError:
        fail("--size '%s': expected WxH with 16 <= W, H <= 8000 (e.g. 1200x1000)" % a.size)
    a.width, a.height = w, h
    return a


def restart_under_xvfb_if_headless(args):
    """VTK's X render window needs an X server: start a virtual one when there is none."""
    if os.environ.get("DISPLAY") or os.environ.get(UNDER_XVFB):
        return
    xvfb_run = shutil.which("xvfb-run")
    if not xvfb_run:
        fail("no DISPLAY and no xvfb-run: Debian's VTK renders through X; install the package "
             "xvfb (scripts/install-deps.sh does) or run inside an X session")
    env = dict(os.environ, **{UNDER_XVFB: "1"})
    # -noreset: each view opens and closes its own X connection, and by default Xvfb resets
    # when its last client leaves; a view connecting during that reset was refused ("bad X
    # server connection", seen once on a loaded machine after the first PNG had been written).
    server = "-noreset -screen 0 %dx%dx24" % (max(args.width, 640), max(args.height, 480))
    os.execve(xvfb_run, [xvfb_run, "-a", "-s", server, sys.executable] + sys.argv, env)


def series(pvd):
    """(time, file) of every dataset of a .pvd record, by time."""
    try:
        root = ET.parse(pvd).getroot()
    except (OSError, ET.ParseError) as e:
        fail("cannot read %s: %s" % (pvd, e))
    steps = [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]
    if not steps:
        fail("%s lists no dataset" % pvd)
    return sorted(steps)


def main():
    args = parse_arguments()
    restart_under_xvfb_if_headless(args)
    try:
        from vtkmodules.vtkCommonCore import vtkLookupTable
        from vtkmodules.vtkCommonDataModel import vtkDataObject
        from vtkmodules.vtkFiltersCore import vtkThreshold
        from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
        from vtkmodules.vtkIOImage import vtkPNGWriter
        from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader
        from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
        from vtkmodules.vtkRenderingCore import (vtkActor, vtkDataSetMapper, vtkRenderer,
                                                 vtkRenderWindow, vtkTextActor,
                                                 vtkWindowToImageFilter)
        import vtkmodules.vtkRenderingFreeType  # noqa: F401 (text and colour-bar labels)
        import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the render window's backend)
    except ImportError as e:
        fail("VTK's python modules are missing (%s): install python3-vtk9 "
             "(scripts/install-deps.sh) and run with /usr/bin/python3 (now %s)"
             % (e, sys.executable))

    thermal = args.run_dir
    if os.path.isdir(os.path.join(thermal, "thermal")):
        thermal = os.path.join(thermal, "thermal")
        out = args.output or os.path.join(args.run_dir, "report")
    else:
        out = args.output or thermal
    pvd = os.path.join(thermal, "thermal_faces.pvd")
    if not os.path.isfile(pvd):
        fail("missing %s (the thermal stage writes it with Output/ParaView fields "
             "containing boundary_faces)" % pvd)
    steps = series(pvd)
    t, record = min(steps, key=lambda s: abs(s[0] - args.time_s))
    reader = vtkXMLPUnstructuredGridReader()
    reader.SetFileName(os.path.join(thermal, record))
    reader.Update()
    faces = reader.GetOutput()
    if faces is None or faces.GetNumberOfCells() == 0:
        fail("%s has no faces" % os.path.join(thermal, record))
    if faces.GetCellData().GetArray("boundary_id") is None:
        fail("%s has no cell field boundary_id" % record)
    if faces.GetPointData().GetArray("temperature_C") is None:
        fail("%s has no field temperature_C" % record)
    os.makedirs(out, exist_ok=True)

    def threshold(lo, hi, keep_inside=True):
        f = vtkThreshold()
        f.SetInputData(faces)
        f.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "boundary_id")
        f.SetLowerThreshold(lo)
        f.SetUpperThreshold(hi)
        f.SetThresholdFunction(vtkThreshold.THRESHOLD_BETWEEN)
        f.SetInvert(not keep_inside)
        s = vtkDataSetSurfaceFilter()
        s.SetInputConnection(f.GetOutputPort())
        s.Update()
        return s.GetOutput()

    def colour_bar(title, lut):
        bar = vtkScalarBarActor()
        bar.SetLookupTable(lut)
        bar.SetTitle(title)
        bar.SetNumberOfLabels(5)
        bar.SetLabelFormat("%.4g")
        bar.SetOrientationToHorizontal()  # below the disc: the title is never cut off
        bar.SetPosition(0.1, 0.02)
        bar.SetWidth(0.8)
        bar.SetHeight(0.13)
        for p in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
            p.SetColor(0, 0, 0)
            p.ItalicOff()
            p.ShadowOff()
        bar.UnconstrainedFontSizeOn()
        bar.GetTitleTextProperty().SetFontSize(max(10, args.height // 40))
        bar.GetLabelTextProperty().SetFontSize(max(9, args.height // 50))
        return bar

    def coloured(data, field, title, hue):
        values = data.GetPointData().GetArray(field)
        lo, hi = values.GetRange()
        if hi - lo < 1e-9 * max(1.0, abs(hi)):  # a constant field: a visible, honest range
            lo, hi = lo - 0.5, hi + 0.5
        lut = vtkLookupTable()
        lut.SetHueRange(*hue)
        lut.SetTableRange(lo, hi)
        lut.SetNumberOfTableValues(256)
        lut.Build()
        mapper = vtkDataSetMapper()
        mapper.SetInputData(data)
        mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectColorArray(field)
        mapper.SetLookupTable(lut)
        mapper.SetScalarRange(lo, hi)
        mapper.ScalarVisibilityOn()
        actor = vtkActor()
        actor.SetMapper(mapper)
        return actor, colour_bar(title, lut), (lo, hi)

    def grey(data):
        mapper = vtkDataSetMapper()
        mapper.SetInputData(data)
        mapper.ScalarVisibilityOff()
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(0.75, 0.75, 0.75)
        return actor

    def render(actors, bar, caption, file):
        ren = vtkRenderer()
        ren.SetBackground(1, 1, 1)
        for a in actors:
            ren.AddActor(a)
        ren.AddActor2D(bar)
        label = vtkTextActor()
        label.SetInput(caption)
        label.GetTextProperty().SetColor(0, 0, 0)
        label.GetTextProperty().SetFontSize(max(12, args.height // 30))
        label.SetPosition(10, args.height - 10 - 1.3 * max(12, args.height // 30))
        ren.AddActor2D(label)
        cam = ren.GetActiveCamera()
        cam.SetFocalPoint(0, 0, 0)
        cam.SetPosition(0, 0, -1)  # from the inboard side (z < 0), axis of rotation = z
        cam.SetViewUp(0, 1, 0)
        ren.ResetCamera()
        cam.Zoom(1.1)
        ren.SetViewport(0, 0, 1, 1)
        win = vtkRenderWindow()
        win.SetOffScreenRendering(1)
        win.SetSize(args.width, args.height)
        win.AddRenderer(ren)
        win.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(win)
        grab.ReadFrontBufferOff()
        grab.Update()
        png = vtkPNGWriter()
        png.SetFileName(file)
        png.SetInputConnection(grab.GetOutputPort())
        png.Write()
        win.Finalize()

    tag = "%gs" % args.time_s
    blue_to_red = (0.667, 0.0)
    surface = threshold(0, 1e9)
    temp, bar, trange = coloured(surface, "temperature_C", "temperature [°C]", blue_to_red)
    f1 = os.path.join(out, "paraview_temperature_%s.png" % tag)
    render([temp], bar, "t = %.2f s   temperature, inboard side" % t, f1)
    print("[render_views] t = %g s: temperature %.4g .. %.4g C -> %s" % (t, trange[0],
                                                                          trange[1], f1))

    friction = threshold(FRICTION_FACE_INBOARD, FRICTION_FACE_INBOARD)
    if friction.GetPointData().GetArray("thickness_change_um") is None:
        fail("%s has no field thickness_change_um" % record)
    rest = threshold(FRICTION_FACE_INBOARD, FRICTION_FACE_INBOARD, keep_inside=False)
    thick, bar, hrange = coloured(friction, "thickness_change_um", "thickness change [µm]",
                                  blue_to_red)
    f2 = os.path.join(out, "paraview_thickness_%s.png" % tag)
    render([thick, grey(rest)], bar, "t = %.2f s   thickness change, inboard friction face" % t,
           f2)
    print("[render_views] t = %g s: thickness change %.4g .. %.4g um -> %s" % (t, hrange[0],
                                                                               hrange[1], f2))


if __name__ == "__main__":
    main()
