"""Runs inside the ParaView GUI before the QtTesting script gui_properties.xml:

    xvfb-run -a paraview --dr --script=gui_properties.py --test-script=gui_properties.xml --exit

Loads the plugin, opens KCVT_MESH (File > Open), segments it (LFS Estimate, Jet Fitting
Curvature, Curvature Dominant Segmentation with KCVT_SAMPLES) and leaves the segmented
mesh active, so that gui_properties.xml can create Restricted CVT and KappaCVT Remesh from
the Filters menu and check their Properties panels. It also records, in
KCVT_OUTPUT/result.json, which outputs Segment Stitcher's Surface input accepts, tested
as the GUI's input dialog (pqChangeInputDialog) tests them. As gui_remesh.py, the script
never raises: check_gui_result.py (mode properties) reads result.json.
"""
import json
import os

from gui_result import recorded  # this folder is on PYTHONPATH (RunGUITest.cmake)

with recorded() as (result, out_dir):
    from paraview import simple

    simple.LoadPlugin(os.environ["KCVT_PLUGIN"], remote=False, ns=globals())
    reader = simple.OpenDataFile(os.environ["KCVT_MESH"])
    result["reader"] = reader.GetXMLName() if reader is not None else None
    lfs = LFSEstimate(Input=reader)  # noqa: F821 (defined by LoadPlugin)
    curv = JetFittingCurvature(Input=lfs)  # noqa: F821
    seg = CurvatureDominantSegmentation(Input=curv,  # noqa: F821
                                        NumberOfSamples=int(os.environ.get("KCVT_SAMPLES", "1000")))
    seg.UpdatePipeline()
    result["point_arrays"] = sorted(seg.PointData.keys())

    stitcher = SegmentStitcher(Input=seg, Surface=seg)  # noqa: F821
    surface = stitcher.GetProperty("Surface").SMProperty
    result["surface_accepts"] = {}
    for name, source, port in (("mesh", reader, 0), ("LFS Estimate", lfs, 0), ("Segments", seg, 0),
                               ("Boundaries", seg, 1)):
        surface.RemoveAllUncheckedProxies()
        surface.AddUncheckedInputConnection(source.SMProxy, port)
        result["surface_accepts"][name] = surface.IsInDomains() == 1
        surface.RemoveAllUncheckedProxies()
    simple.Delete(stitcher)

    simple.Show(seg)
    simple.Render()
    simple.SetActiveSource(seg)
