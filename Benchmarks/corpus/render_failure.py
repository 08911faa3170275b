"""Renders one remesh that is not homeomorphic to its input, for Benchmarks/corpus/.

    render_failure.py OUT.png WIDTHxHEIGHT RESULT.vtp LABEL

Faces touching a non-manifold edge or vertex are red, their edges drawn as thick red lines
(as in Benchmarks/table1/, whose render_panels.py finds them; the same definition as kcvt's
`errors`), boundary edges are drawn as thick blue lines (the defects that are not non-manifold: holes where the input has none,
or missing loops show up as absent blue), the rest grey with its edges. The camera looks at
the whole surface from azimuth 30 and elevation 20 degrees. Prints two lines for
run_corpus.py: `red N` (the non-manifold face count, to check against kcvt eval) and
`messages JSON` (the result's StitchMessages string array, [] when it has none).

Needs VTK's Python modules (/usr/bin/python3 on Debian with ParaView, or pvpython) and an X
display (run_corpus.py runs it under xvfb-run -a when DISPLAY is not set). With Pillow the
PNG is stored with a 64-colour palette.
"""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "table1"))
from render_panels import make_polydata, nonmanifold_faces  # noqa: E402

from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGWriter  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,  # noqa: E402
                                         vtkRenderWindow, vtkTextActor,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401,E402  (registers the OpenGL back end)
import vtkmodules.vtkRenderingFreeType  # noqa: F401,E402  (text)


def read(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    pts = [pd.GetPoint(i) for i in range(pd.GetNumberOfPoints())]
    tris = []
    for c in range(pd.GetNumberOfCells()):
        cell = pd.GetCell(c)
        ids = [cell.GetPointId(j) for j in range(cell.GetNumberOfPoints())]
        for j in range(1, len(ids) - 1):
            tris.append((ids[0], ids[j], ids[j + 1]))
    a = pd.GetFieldData().GetAbstractArray("StitchMessages")
    messages = [a.GetValue(i) for i in range(a.GetNumberOfValues())] if a else []
    return pts, tris, messages


def edges_of(tris):
    count = {}
    for t in tris:
        for k in range(3):
            e = (min(t[k], t[(k + 1) % 3]), max(t[k], t[(k + 1) % 3]))
            count[e] = count.get(e, 0) + 1
    return count


def lines_polydata(pts, edges):
    points = vtkPoints()
    for p in pts:
        points.InsertNextPoint(p)
    lines = vtkCellArray()
    for e in edges:
        lines.InsertNextCell(2, e)
    pd = vtkPolyData()
    pd.SetPoints(points)
    pd.SetLines(lines)
    return pd


def line_actor(pd, rgb, width):
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(pd)
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*rgb)
    actor.GetProperty().SetLineWidth(width)
    actor.GetProperty().LightingOff()
    return actor


def main(argv):
    if len(argv) != 5:
        sys.exit(__doc__)
    out, size, path, label = argv[1:5]
    width, height = (int(s) for s in size.lower().split("x"))
    pts, tris, messages = read(path)
    bad = nonmanifold_faces(tris)
    print("red %d" % sum(bad))
    print("messages " + json.dumps(messages))

    ren = vtkRenderer()
    ren.SetBackground(1, 1, 1)
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(make_polydata(pts, tris, bad))
    mapper.SetScalarModeToUseCellData()
    mapper.SetColorModeToDirectScalars()
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.EdgeVisibilityOn()
    prop.SetEdgeColor(0.45, 0.45, 0.5)
    prop.SetLineWidth(0.4)
    ren.AddActor(actor)
    # Boundary edges in blue; the edges of the non-manifold faces in red on top, so that a
    # few red faces still show at 400x300.
    count = edges_of(tris)
    ren.AddActor(line_actor(lines_polydata(pts, [e for e, c in count.items() if c == 1]),
                            (0.1, 0.25, 0.95), 2.5))
    ren.AddActor(line_actor(lines_polydata(pts, list(edges_of(
        [t for t, b in zip(tris, bad) if b]))), (0.9, 0.05, 0.05), 2.5))
    text = vtkTextActor()
    text.SetInput(label)
    tp = text.GetTextProperty()
    tp.SetFontSize(12)
    tp.SetColor(0.05, 0.05, 0.05)
    tp.SetVerticalJustificationToTop()
    text.SetPosition(6, height - 6)
    ren.AddActor2D(text)
    ren.ResetCamera()
    camera = ren.GetActiveCamera()
    camera.Azimuth(30)
    camera.Elevation(20)
    camera.OrthogonalizeViewUp()
    ren.ResetCamera()
    camera.Zoom(1.0)

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.SetMultiSamples(4)
    window.AddRenderer(ren)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(out)
    writer.Write()
    try:
        from PIL import Image
    except ImportError:
        return
    image = Image.open(out).convert("RGB")
    image.quantize(colors=64, method=Image.Quantize.MEDIANCUT,
                   dither=Image.Dither.NONE).save(out, optimize=True)


if __name__ == "__main__":
    main(sys.argv)
