"""Writes a ParaView state (.pvsm) with the comparison view of compare_methods.py: three
render views side by side, one per method (KappaCVT, Uniform CVT, LFS CVT), cameras
linked, each remesh coloured by NonManifold (red: faces touching a non-manifold edge or
vertex) or by SegmentId, with its errors and Homeomorphic written in the view.

    pvpython Examples/pvpython/make_state.py OUT.pvsm [--mesh MESH] [--plugin KappaCVT.so]
        [-n N] [--colour NonManifold|SegmentId]

A state file names its data file by absolute path; MESH (default: the Toy Elk
../shared/data/meshes/toy_elk_vmas.off next to the repository) must exist, since the view
is set up on the data. Examples/pvpython/compare_methods.pvsm was made with the defaults.
To open a state with another mesh: File > Load State..., then "Load State Data File
Options" = "Choose File Names" (or "Search files under specified directory"); in pvpython
LoadState(path, filenames=[{"name": "Mesh", "id": ..., "FileName": other}]). The plugin
must be loaded first (Tools > Manage Plugins, or PV_PLUGIN_PATH): the state does not load
it.
"""
import argparse
import math
import os
import sys

from paraview import simple

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SHARED_ELK = os.path.join(os.path.dirname(REPO), "shared", "data", "meshes", "toy_elk_vmas.off")
BUILD_PLUGIN = os.path.join(REPO, "build", "lib", "paraview-5.11", "plugins", "KappaCVT", "KappaCVT.so")
METHODS = ("KappaCVT", "Uniform CVT", "LFS CVT")


def place_camera(view, bounds, direction=(0.35, 0.25, 1.0)):
    """What ResetCamera does, from the data bounds: ResetCamera itself would render, and
    rendering needs an X display, which pvpython on a server has not."""
    center = [(bounds[2 * i] + bounds[2 * i + 1]) / 2 for i in range(3)]
    radius = math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3))) / 2
    length = math.sqrt(sum(d * d for d in direction))
    distance = radius / math.sin(math.radians(view.CameraViewAngle / 2))
    view.CameraFocalPoint = center
    view.CameraPosition = [c + distance * d / length for c, d in zip(center, direction)]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelScale = radius
    view.CenterOfRotation = center


def make_state(out, mesh, plugin=None, samples=2000, colour="NonManifold"):
    """Builds the comparison pipeline and views in the current session and saves `out`."""
    if plugin is not None or not hasattr(simple, "KappaCVTRemesh"):
        plugin = plugin or BUILD_PLUGIN
        if not os.path.isfile(plugin):
            raise FileNotFoundError(f"{plugin}: no such plugin; pass --plugin path/to/KappaCVT.so")
        simple.LoadPlugin(plugin, remote=False, ns=None)
    mesh = os.path.abspath(mesh)
    if not os.path.isfile(mesh):
        raise FileNotFoundError(f"{mesh}: no such file")

    reader = simple.OFFReader(registrationName="Mesh", FileName=mesh)
    layout = simple.CreateLayout("KappaCVT comparison")
    layout.SplitHorizontal(0, 1.0 / 3.0)  # cells 1 | 2
    layout.SplitHorizontal(2, 0.5)  # cell 2 -> 5 | 6
    views = []
    for cell, method in zip((1, 5, 6), METHODS):
        remesh = simple.KappaCVTRemesh(registrationName=method, Input=reader, Method=method,
                                       NumberOfSamples=samples)
        view = simple.CreateView("RenderView")
        view.OrientationAxesVisibility = 0
        layout.AssignView(cell, view)
        display = simple.Show(remesh, view)
        display.SetRepresentationType("Surface With Edges")
        display.EdgeColor = [0.2, 0.2, 0.2]
        simple.ColorBy(display, ("CELLS", colour))
        lut = simple.GetColorTransferFunction(colour)
        if colour == "NonManifold":
            lut.RGBPoints = [0.0, 0.85, 0.85, 0.85, 1.0, 0.9, 0.1, 0.1]
            lut.AutomaticRescaleRangeMode = "Never"
        else:
            lut.ApplyPreset("Rainbow Uniform", True)
            display.RescaleTransferFunctionToDataRange(True, False)
        display.SetScalarBarVisibility(view, False)
        label = simple.PythonAnnotation(registrationName=f"{method} label", Input=remesh)
        label.ArrayAssociation = "Field Data"
        label.Expression = (f"'{method}\\nerrors %d, H_mean %.2e\\n%s' % (errors[0], H_mean[0], "
                            "'homeomorphic' if Homeomorphic[0] == 1 else 'NOT homeomorphic')")
        label_display = simple.Show(label, view)
        label_display.WindowLocation = "Upper Center"
        label_display.FontSize = 12
        place_camera(view, reader.GetDataInformation().GetBounds())
        views.append(view)
    for i, other in enumerate(views[1:], 1):
        simple.AddCameraLink(views[0], other, f"CameraLink{i}")
    simple.SetActiveView(views[0])
    simple.SaveState(out)
    return views


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out", help="the .pvsm to write")
    parser.add_argument("--mesh", default=SHARED_ELK, help="the data file (default: the Toy Elk)")
    parser.add_argument("--plugin", help="path to KappaCVT.so")
    parser.add_argument("-n", "--samples", type=int, default=2000, help="N (default 2000)")
    parser.add_argument("--colour", choices=("NonManifold", "SegmentId"), default="NonManifold")
    args = parser.parse_args()
    try:
        make_state(args.out, args.mesh, args.plugin, args.samples, args.colour)
    except FileNotFoundError as error:
        sys.exit(str(error))
    print(f"wrote {args.out} (data file {os.path.abspath(args.mesh)})")


if __name__ == "__main__":
    main()
