"""Checks that real ParaView opens a case's outputs: the VTK series and the XDMF side-cars.

Two steps, two interpreters (ParaView's HDF5 is the MPI build, h5py the serial one, so the two
are kept out of one process):

  /usr/bin/python3 paraviewCheck.py expect CASE > expected.json
      reads every <time>/particles.h5 with h5py: point count, dataset names, value ranges.
  pvbatch paraviewCheck.py check CASE expected.json IMAGE.png
      opens with ParaView's readers
        VTK/<case>.pvd                 PVDReader
        <last time>/particles.xmf      XDMFReader (XDMF 2 reader) and Xdmf3ReaderS
        particles.xmf (temporal)       XDMFReader and Xdmf3ReaderT
      and compares, at every time each file holds: the time values, the number of points, the
      point-array names (exactly the HDF5 datasets bar position), the ranges of the scalar arrays
      and the bounds of the points; then renders the last time coloured by pressure into IMAGE.png
      and checks that the image is not blank. Prints "paraviewCheck: OK" on success, exits 1 on
      the first mismatch ("FAIL: ...").
"""
import json
import math
import os
import sys


def fail(msg):
    print("FAIL: " + msg, flush=True)
    sys.exit(1)


def timeFolders(case):
    out = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if os.path.isfile(os.path.join(case, name, "particles.h5")):
            out.append((t, name))
    return [name for t, name in sorted(out)]


def expect(case):
    import h5py
    import numpy as np
    times = []
    for name in timeFolders(case):
        with h5py.File(os.path.join(case, name, "particles.h5"), "r") as f:
            pos = np.asarray(f["position"])
            entry = {"name": name, "time": float(name), "n": int(pos.shape[0]),
                     "arrays": sorted(k for k in f.keys() if k != "position"),
                     "bounds": [[float(pos[:, c].min()), float(pos[:, c].max())] for c in range(3)],
                     "ranges": {}}
            for k in entry["arrays"]:
                d = np.asarray(f[k])
                if d.ndim == 1 and d.size:
                    entry["ranges"][k] = [float(d.min()), float(d.max())]
            times.append(entry)
    if not times:
        fail("no time folder with particles.h5 in " + case)
    json.dump({"case": os.path.basename(os.path.abspath(case)), "times": times}, sys.stdout, indent=1)


def close(a, b):
    return math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-9 * max(1.0, abs(a), abs(b)))


def check(case, expectedFile, png):
    from paraview import simple as pv
    exp = json.load(open(expectedFile))
    times = exp["times"]
    last = times[-1]
    case = os.path.abspath(case)  # Xdmf3 readers mis-resolve the .h5 of a bare relative file name

    def compare(label, reader, entries, timed=True):
        tv = list(reader.TimestepValues) if timed and reader.TimestepValues else []
        if timed:
            want = [e["time"] for e in entries]
            if len(tv) != len(want) or not all(close(a, b) for a, b in zip(tv, want)):
                fail("%s: time values %s, expected %s" % (label, tv, want))
        for e in entries:
            reader.UpdatePipeline(e["time"])
            info = reader.GetDataInformation()
            where = "%s at t = %s" % (label, e["name"])
            if info.GetNumberOfPoints() != e["n"]:
                fail("%s: %d points, expected %d" % (where, info.GetNumberOfPoints(), e["n"]))
            names = sorted(reader.PointData.keys())
            if names != e["arrays"]:
                fail("%s: point arrays %s, expected %s" % (where, names, e["arrays"]))
            for k, (lo, hi) in e["ranges"].items():
                r = reader.PointData[k].GetRange(0)
                if not (close(r[0], lo) and close(r[1], hi)):
                    fail("%s: range of %s is %s, expected %s" % (where, k, r, (lo, hi)))
            b = info.GetBounds()
            for c in range(3):
                if not (close(b[2 * c], e["bounds"][c][0]) and close(b[2 * c + 1], e["bounds"][c][1])):
                    fail("%s: bounds %s, expected %s" % (where, b, e["bounds"]))
        print("paraviewCheck: %-13s %-28s %d time(s), %d points at t = %s, arrays %s" % (
            reader.GetXMLName(), label, len(entries), entries[-1]["n"], entries[-1]["name"],
            ",".join(entries[-1]["arrays"])), flush=True)

    pvd = os.path.join(case, "VTK", exp["case"] + ".pvd")
    lastXmf = os.path.join(case, last["name"], "particles.xmf")
    temporal = os.path.join(case, "particles.xmf")
    for f in (pvd, lastXmf, temporal):
        if not os.path.isfile(f):
            fail("missing " + f)

    series = pv.PVDReader(FileName=pvd)
    compare("VTK/%s.pvd" % exp["case"], series, times)
    # A time folder's side-car: one grid with its time (Xdmf3ReaderS ignores time).
    compare(last["name"] + "/particles.xmf", pv.XDMFReader(FileNames=[lastXmf]), [last])
    compare(last["name"] + "/particles.xmf", pv.Xdmf3ReaderS(FileName=[lastXmf]), [last], timed=False)
    # The temporal collection.
    compare("particles.xmf", pv.XDMFReader(FileNames=[temporal]), times)
    compare("particles.xmf", pv.Xdmf3ReaderT(FileName=[temporal]), times)

    render(series, dict(last, label=exp["case"]), png)
    if not os.path.isfile(png) or os.path.getsize(png) < 2000:
        fail("no image written to " + png)
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    img = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3]
    background = (img == img[0]).all(axis=1)
    colours = len({tuple(p) for p in img[~background][::7]})
    if background.mean() > 0.995 or colours < 20:
        fail("%s looks blank: %.1f%% background, %d colours" % (png, 100 * background.mean(), colours))
    print("paraviewCheck: rendered %s (%.0f%% particles/labels, %d colours)" % (
        png, 100 * (1 - background.mean()), colours), flush=True)
    print("paraviewCheck: OK", flush=True)


def render(source, entry, png, size=(1200, 700), pressureRange=None):
    """Points coloured by pressure, seen along -y (2D cases lie in the x-z plane)."""
    from paraview import simple as pv
    view = pv.CreateView("RenderView")
    view.ViewSize = list(size)
    view.ViewTime = entry["time"]
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    d = pv.Show(source, view)
    d.SetRepresentationType("Points")
    d.PointSize = 3
    pv.ColorBy(d, ("POINTS", "pressure"))
    lut = pv.GetColorTransferFunction("pressure")
    lut.ApplyPreset("Jet", True)
    if pressureRange:
        lut.RescaleTransferFunction(*pressureRange)
        pv.GetOpacityTransferFunction("pressure").RescaleTransferFunction(*pressureRange)
        lut.AutomaticRescaleRangeMode = "Never"
    else:
        d.RescaleTransferFunctionToDataRange(False, True)
    d.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = "pressure [Pa]"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    text = pv.Text(Text="%s   t = %s s   %d particles" % (entry.get("label", ""), entry["name"], entry["n"]))
    t = pv.Show(text, view)
    t.Color = [0, 0, 0]
    t.FontSize = 14
    t.WindowLocation = "Upper Left Corner"
    b = source.GetDataInformation().GetBounds()
    cx, cy, cz = (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2
    view.CameraPosition = [cx, cy - 10 * max(b[1] - b[0], b[5] - b[4], 1e-3), cz]
    view.CameraFocalPoint = [cx, cy, cz]
    view.CameraViewUp = [0, 0, 1]
    view.CameraParallelProjection = 1
    pv.Render(view)  # the first render resets the camera: frame the particles after it
    view.ResetCamera(False)
    width, height = max(b[1] - b[0], 1e-3), max(b[5] - b[4], 1e-3)
    view.CameraParallelScale = 0.6 * max(height, width * size[1] / size[0])  # half the view's height
    pv.Render(view)
    pv.SaveScreenshot(png, view, ImageResolution=list(size), CompressionLevel="9")


def shot(case, timeName, png, pressureRange=None):
    """Renders one time of a case's VTK series (for the docs): shot CASE TIME IMAGE.png [PMIN PMAX]"""
    from paraview import simple as pv
    case = os.path.abspath(case)
    name = os.path.basename(case)
    series = pv.PVDReader(FileName=os.path.join(case, "VTK", name + ".pvd"))
    series.UpdatePipeline(float(timeName))
    n = series.GetDataInformation().GetNumberOfPoints()
    render(series, {"time": float(timeName), "name": timeName, "n": n, "label": name}, png,
           pressureRange=pressureRange)
    print("paraviewCheck: wrote " + png)


if __name__ == "__main__":
    a = sys.argv[1:]
    if len(a) == 2 and a[0] == "expect":
        expect(a[1])
    elif len(a) == 4 and a[0] == "check":
        check(a[1], a[2], a[3])
    elif len(a) in (4, 6) and a[0] == "shot":
        shot(a[1], a[2], a[3], [float(v) for v in a[4:6]] or None)
    else:
        fail("usage: paraviewCheck.py expect CASE | check CASE EXPECTED.json IMAGE.png"
             " | shot CASE TIME IMAGE.png [PMIN PMAX]")
