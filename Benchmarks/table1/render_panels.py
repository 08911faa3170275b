"""Renders several surfaces side by side into one PNG, faces touching a non-manifold edge or
vertex in red (the paper's Fig. 1), one label per panel.

    render_panels.py OUT.png WIDTHxHEIGHT AZIMUTH ELEVATION ZOOM FILE LABEL [FILE LABEL ...]

FILE is a .vtp (kcvt remesh output) or an .off file. All panels share one camera, fitted to
the first surface (turned by AZIMUTH and ELEVATION degrees, then zoomed by ZOOM), so that
the panels are comparable. The non-manifold faces are found here
(edge valence > 2, or more than one edge-connected fan of faces around a vertex: the
definition of Table 1's `errors`), so any mesh can be shown, not only kcvt's; the count is
printed, one line per panel, for run_table1.py to check against `kcvt eval`. With Pillow
available the picture is stored with a 64-colour palette (about 3x smaller).

Needs VTK's Python modules (/usr/bin/python3 on Debian with ParaView, or pvpython) and an X
display (run_table1.py starts it under xvfb-run when DISPLAY is not set).
"""
import sys

from vtkmodules.vtkCommonCore import vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkTextActor,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL back end)
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text)


def read_off(path):
    """Points and triangles of an OFF file (polygons fan-triangulated)."""
    with open(path) as f:
        words = f.read().split()
    if not words or not words[0].endswith("OFF"):
        raise ValueError(path + ": not an OFF file")
    nv, nf = int(words[1]), int(words[2])
    pos = 4
    pts = [tuple(float(w) for w in words[pos + 3 * i:pos + 3 * i + 3]) for i in range(nv)]
    pos += 3 * nv
    tris = []
    for _ in range(nf):
        k = int(words[pos])
        ids = [int(w) for w in words[pos + 1:pos + 1 + k]]
        pos += 1 + k
        for j in range(1, k - 1):
            tris.append((ids[0], ids[j], ids[j + 1]))
    return pts, tris


def read_vtp(path):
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
    return pts, tris


def nonmanifold_faces(tris):
    """Faces touching an edge with more than two faces, or a vertex whose faces form more
    than one fan (connected through the edges at that vertex)."""
    edge_faces = {}
    for f, t in enumerate(tris):
        for k in range(3):
            a, b = t[k], t[(k + 1) % 3]
            edge_faces.setdefault((min(a, b), max(a, b)), []).append(f)
    bad = [False] * len(tris)
    for fs in edge_faces.values():
        if len(fs) > 2:
            for f in fs:
                bad[f] = True
    vertex_faces = {}
    for f, t in enumerate(tris):
        for v in t:
            vertex_faces.setdefault(v, []).append(f)
    for v, fs in vertex_faces.items():
        # Union-find over the faces at v, joined across the edges (v, w).
        parent = {f: f for f in fs}

        def find(x):
            while parent[x] != x:
                parent[x] = parent[parent[x]]
                x = parent[x]
            return x

        for f in fs:
            for w in tris[f]:
                if w == v:
                    continue
                for g in edge_faces[(min(v, w), max(v, w))]:
                    if g in parent:
                        parent[find(g)] = find(f)
        if len({find(f) for f in fs}) > 1:
            for f in fs:
                bad[f] = True
    return bad


def make_polydata(pts, tris, bad):
    points = vtkPoints()
    for p in pts:
        points.InsertNextPoint(p)
    cells = vtkCellArray()
    colors = vtkUnsignedCharArray()
    colors.SetNumberOfComponents(3)
    colors.SetName("Colors")
    for t, b in zip(tris, bad):
        cells.InsertNextCell(3, t)
        colors.InsertNextTuple3(*((230, 25, 25) if b else (205, 205, 205)))
    pd = vtkPolyData()
    pd.SetPoints(points)
    pd.SetPolys(cells)
    pd.GetCellData().SetScalars(colors)
    return pd


def main(argv):
    if len(argv) < 8 or (len(argv) - 6) % 2:
        sys.exit(__doc__)
    out, size, azimuth, elevation = argv[1], argv[2], float(argv[3]), float(argv[4])
    zoom = float(argv[5])
    width, height = (int(s) for s in size.lower().split("x"))
    panels = list(zip(argv[6::2], argv[7::2]))
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.SetMultiSamples(4)
    camera = None
    for i, (path, label) in enumerate(panels):
        pts, tris = read_vtp(path) if path.endswith(".vtp") else read_off(path)
        bad = nonmanifold_faces(tris)
        print("%s %d" % (path, sum(bad)))
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(make_polydata(pts, tris, bad))
        mapper.SetScalarModeToUseCellData()
        mapper.SetColorModeToDirectScalars()
        actor = vtkActor()
        actor.SetMapper(mapper)
        prop = actor.GetProperty()
        prop.EdgeVisibilityOn()
        prop.SetEdgeColor(0.4, 0.4, 0.45)
        prop.SetLineWidth(0.5)
        ren = vtkRenderer()
        ren.SetViewport(i / len(panels), 0.0, (i + 1) / len(panels), 1.0)
        ren.SetBackground(1, 1, 1)
        ren.AddActor(actor)
        text = vtkTextActor()
        text.SetInput(label)
        tp = text.GetTextProperty()
        tp.SetFontSize(15)
        tp.SetColor(0.05, 0.05, 0.05)
        tp.SetJustificationToCentered()
        tp.SetVerticalJustificationToTop()
        text.SetPosition(width / len(panels) / 2, height - 8)
        ren.AddActor2D(text)
        if camera is None:
            ren.ResetCamera()
            camera = ren.GetActiveCamera()
            camera.Azimuth(azimuth)
            camera.Elevation(elevation)
            camera.OrthogonalizeViewUp()
            ren.ResetCamera()
            camera.Zoom(zoom)
        else:
            ren.SetActiveCamera(camera)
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
