"""Runs inside the ParaView GUI (not pvpython): what a user does by hand.

    xvfb-run -a paraview --dr --script=gui_remesh.py --test-script=exit.xml --exit

(ParaView 5.11 runs a `--script` at start-up and does not exit after it; an empty
QtTesting `--test-script` with `--exit` closes the application once the script is done.)

Environment:
  KCVT_PLUGIN       the plugin .so (Tools > Manage Plugins > Load New... does the same)
  KCVT_MESH         the .off surface to open (File > Open: the plugin's reader factory)
  KCVT_OUTPUT       folder for screenshot.png and result.json
  KCVT_SAMPLES      NumberOfSamples of KappaCVT Remesh (default 1000)
  KCVT_RESOLUTION   screenshot size "W H" (default "800 600")

The script never raises: a failure is recorded in result.json ("status": "error" and the
traceback), which the checker (check_gui_result.py) reports. The GUI's exit status says
nothing about the script.
"""
import os

from gui_result import recorded  # this folder is on PYTHONPATH (RunGUITest.cmake)



def field_data(dataset):
    """Every one-value numeric field-data array, by name."""
    values = {}
    fd = dataset.GetFieldData()
    for i in range(fd.GetNumberOfArrays()):
        array = fd.GetAbstractArray(i)
        if array is None or array.GetNumberOfTuples() != 1 or array.GetNumberOfComponents() != 1:
            continue
        if hasattr(array, "GetValue") and not array.IsA("vtkStringArray"):
            values[array.GetName()] = float(array.GetValue(0))
    return values


with recorded() as (result, out_dir):
    from paraview import simple, servermanager

    simple.LoadPlugin(os.environ["KCVT_PLUGIN"], remote=False, ns=globals())
    samples = int(os.environ.get("KCVT_SAMPLES", "1000"))
    width, height = (int(v) for v in os.environ.get("KCVT_RESOLUTION", "800 600").split())

    # File > Open: the reader is chosen by extension, as in the GUI's file dialog.
    reader = simple.OpenDataFile(os.environ["KCVT_MESH"])
    result["reader"] = reader.GetXMLName() if reader is not None else None

    remesh = KappaCVTRemesh(Input=reader, NumberOfSamples=samples)  # noqa: F821 (LoadPlugin)
    result["method"] = remesh.GetProperty("Method").GetData()

    view = simple.GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    display = simple.Show(remesh, view)
    display.SetRepresentationType("Surface With Edges")
    display.EdgeColor = [0.15, 0.15, 0.15]
    simple.ColorBy(display, ("CELLS", "SegmentId"))
    display.RescaleTransferFunctionToDataRange(True, False)
    lut = simple.GetColorTransferFunction("SegmentId")
    lut.ApplyPreset("Rainbow Uniform", True)
    display.SetScalarBarVisibility(view, False)
    title = simple.Text(Text=f"KappaCVT Remesh, {samples} samples, coloured by SegmentId")
    title_display = simple.Show(title, view)
    title_display.WindowLocation = "Upper Center"
    title_display.FontSize = 12

    simple.Render(view)  # the first Render() resets the camera: set it afterwards
    # The elk's side view, a little from above (any mesh gets a sensible view too).
    view.CameraPosition = [0.35, 0.25, 1]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
    view.ResetCamera(False)
    view.GetActiveCamera().Dolly(1.4)
    simple.Render(view)
    shot = os.path.join(out_dir, "screenshot.png")
    simple.SaveScreenshot(shot, view, ImageResolution=[width, height], TransparentBackground=0)
    result["screenshot"] = shot
    result["resolution"] = [width, height]

    data = servermanager.Fetch(remesh)
    result["points"] = data.GetNumberOfPoints()
    result["cells"] = data.GetNumberOfCells()
    cd = data.GetCellData()
    result["cell_arrays"] = [cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays())]
    result["field_data"] = field_data(data)
