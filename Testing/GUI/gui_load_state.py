"""Runs inside the ParaView GUI: File > Load State of Examples/pvpython/compare_methods.pvsm
with "Choose File Names" pointing its reader at another mesh, then a screenshot of the
three-view layout.

Environment: KCVT_PLUGIN, KCVT_STATE (the .pvsm), KCVT_MESH (the data file to use instead
of the state's), KCVT_SAMPLES (NumberOfSamples set on the three remeshes after loading),
KCVT_OUTPUT (folder for screenshot.png and result.json), KCVT_RESOLUTION.
As gui_remesh.py, the script never raises: check_gui_result.py reads result.json.
"""
import json
import os
import xml.etree.ElementTree as ET

from gui_result import recorded  # this folder is on PYTHONPATH (RunGUITest.cmake)

with recorded() as (result, out_dir):
    from paraview import servermanager, simple

    simple.LoadPlugin(os.environ["KCVT_PLUGIN"], remote=False, ns=None)
    state, mesh = os.environ["KCVT_STATE"], os.environ["KCVT_MESH"]
    width, height = (int(v) for v in os.environ.get("KCVT_RESOLUTION", "1200 400").split())
    reader_id = [item.get("id") for collection in ET.parse(state).getroot().iter("ProxyCollection")
                 if collection.get("name") == "sources"
                 for item in collection.iter("Item") if item.get("name") == "Mesh"][0]
    simple.LoadState(state, filenames=[{"name": "Mesh", "id": reader_id, "FileName": mesh}])
    result["reader_file"] = simple.FindSource("Mesh").FileName
    layouts = list(simple.GetLayouts().values())
    result["layouts"] = len(layouts)
    views = simple.GetViewsInLayout(layouts[0])
    result["views"] = []
    for view in views:
        shown = [r.Input for r in view.Representations
                 if r.Visibility and getattr(r, "Input", None) is not None
                 and r.Input.GetXMLName() == "KappaCVTRemesher"]
        entry = {"type": view.GetXMLName(), "remeshes": len(shown)}
        if len(shown) == 1:
            # As a user would after loading: N suited to the test mesh.
            shown[0].NumberOfSamples = int(os.environ.get("KCVT_SAMPLES", shown[0].NumberOfSamples))
            simple.Render(view)
            fd = servermanager.Fetch(shown[0]).GetFieldData()
            entry["method"] = shown[0].GetProperty("Method").GetData()
            entry["Homeomorphic"] = fd.GetArray("Homeomorphic").GetValue(0)
            entry["errors"] = fd.GetArray("errors").GetValue(0)
        result["views"].append(entry)
    shot = os.path.join(out_dir, "screenshot.png")
    simple.SaveScreenshot(shot, layouts[0], SaveAllViews=1, ImageResolution=[width, height])
    result["resolution"] = [width, height]
