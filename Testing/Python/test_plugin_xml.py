"""The plugin's ParaView XML as the GUI and pvpython use it, on a generated thin slab:

1. Restricted CVT's Density Array (Point Array mode) lists float/double point arrays only
   and defaults to LFS (not the segmentation's integer JunctionValence); without LFS it
   defaults to a floating-point array; the default really drives the filter.
2. Segment Stitcher's input domains, evaluated as ParaView's input dialog
   (pqChangeInputDialog) does: Surface accepts the segmentation's output 0 and neither its
   Boundaries (port 1) nor the remeshed pieces; Input needs a one-component cell array.
3. The visibility decorators: every KappaCVT Remesh property that matters for one Method
   only is hidden for the others, and Density Array shows only in Point Array mode.
4. README.md's pvpython table lists every enumeration of the plugin with its exact texts.

    pvpython test_plugin_xml.py PLUGIN TESTING_DATA_DIR README.md
"""
import os
import re
import sys
import tempfile

from paraview import servermanager
from paraview.simple import LoadPlugin, OutputPort

plugin, data_dir, readme = sys.argv[1:4]
LoadPlugin(plugin, ns=globals())
sys.path.insert(0, data_dir)
from make_slab import write_slab  # noqa: E402

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


path = os.path.join(tempfile.mkdtemp(), "slab.off")
write_slab(path, 0.05, 0.05)
slab = OFFReader(FileName=path)  # noqa: F821 (defined by LoadPlugin)
lfs = LFSEstimate(Input=slab)  # noqa: F821
curv = JetFittingCurvature(Input=lfs)  # noqa: F821
seg = CurvatureDominantSegmentation(Input=curv, NumberOfSamples=300)  # noqa: F821
seg.UpdatePipeline()


def array_list(proxy):
    domain = proxy.GetProperty("DensityArray").SMProperty.FindDomain("vtkSMArrayListDomain")
    return [domain.GetString(i) for i in range(domain.GetNumberOfStrings())]


# 1. Density Array.
cvt = RestrictedCVT(Input=seg, NumberOfSamples=100, PerSegment=0)  # noqa: F821
listed = array_list(cvt)
check(list(cvt.DensityArray) == ["POINTS", "LFS"], f"default Density Array is LFS ({list(cvt.DensityArray)})")
check("JunctionValence" not in listed and "LFS" in listed, f"float arrays listed, not JunctionValence ({listed})")
types = {seg.PointData[n].GetName(): seg.PointData[n].GetDataType() for n in seg.PointData.keys()}
check(all(types[n] in (10, 11) for n in listed), f"every listed array is float or double ({types})")
# Without LFS (segmentation straight after the curvature): a floating-point array.
seg_no_lfs = CurvatureDominantSegmentation(Input=JetFittingCurvature(Input=slab), NumberOfSamples=300)  # noqa: F821
seg_no_lfs.UpdatePipeline()
other = RestrictedCVT(Input=seg_no_lfs)  # noqa: F821
name = other.DensityArray[1]
check(name in array_list(other) and name != "JunctionValence" and name != "LFS",
      f"without LFS the default is a float array ({name} in {array_list(other)})")
# The default reaches the VTK filter: the same remesh as naming LFS explicitly.
cvt.DensityMode = "Point Array"
by_default = servermanager.Fetch(cvt)
explicit = RestrictedCVT(Input=seg, NumberOfSamples=100, PerSegment=0,  # noqa: F821
                         DensityMode="Point Array", DensityArray=["POINTS", "LFS"])
by_name = servermanager.Fetch(explicit)
same = by_default.GetNumberOfPoints() == by_name.GetNumberOfPoints() == 100 and all(
    by_default.GetPoint(i) == by_name.GetPoint(i) for i in range(by_name.GetNumberOfPoints()))
check(same, f"Point Array with the default = with LFS named ({by_default.GetNumberOfPoints()} points)")

# 2. Segment Stitcher's inputs, as the GUI's input dialog tests them.
pieces = RestrictedCVT(Input=seg, NumberOfSamples=300, DensityMode="Sqrt Curvature", PerSegment=1)  # noqa: F821
pieces.UpdatePipeline()
stitcher = SegmentStitcher(Input=pieces, Surface=seg)  # noqa: F821


def accepts(prop, source, port=0):
    ip = stitcher.GetProperty(prop).SMProperty
    ip.RemoveAllUncheckedProxies()
    ip.AddUncheckedInputConnection(source.SMProxy, port)
    ok = ip.IsInDomains() == 1
    ip.RemoveAllUncheckedProxies()
    return ok


candidates = {"mesh": (slab, 0), "LFS Estimate": (lfs, 0), "Segments": (seg, 0),
              "Boundaries": (seg, 1), "pieces": (pieces, 0)}
surface = {k: accepts("Surface", *v) for k, v in candidates.items()}
inputs = {k: accepts("Input", *v) for k, v in candidates.items()}
check(surface == {"mesh": False, "LFS Estimate": False, "Segments": True, "Boundaries": False, "pieces": False},
      f"Surface offers the Segments output only ({surface})")
check(inputs["pieces"] and not inputs["mesh"] and not inputs["LFS Estimate"],
      f"Input offers the pieces, not surfaces without cell arrays ({inputs})")
check(servermanager.Fetch(stitcher).GetNumberOfCells() > 0, "the stitcher runs on its valid inputs")
check(OutputPort(seg, 1).GetDataInformation().GetNumberOfCells() > 0, "the Boundaries port has arcs")


# 3. Visibility decorators (the GUI test plays them in paraview; here the XML itself).
def decorators(proxy, name):
    hints = proxy.GetProperty(name).SMProperty.GetHints()
    found = {}
    for i in range(hints.GetNumberOfNestedElements() if hints else 0):
        e = hints.GetNestedElement(i)
        if e.GetName() == "PropertyWidgetDecorator" and e.GetAttribute("mode") == "visibility":
            found[e.GetAttribute("property")] = e.GetAttribute("value") or e.GetAttribute("values")
    return found


remesh = KappaCVTRemesh(Input=slab)  # noqa: F821
kappa_only = ("StitchRelaxIterations", "RadiusFactor", "CapRadius", "SourceSpacing", "SeedAllocation",
              "RepairTopology",
              "EnforcePieceTopology", "PaperMode", "PieceAssembly")
for name in remesh.ListProperties():
    want = "0" if name in kappa_only else "0 2" if name == "AddSurfaceSamples" else None
    got = decorators(remesh, name).get("Method")
    check(got == want, f"KappaCVT Remesh {name}: visible for Method in {want} ({got})")
check(decorators(cvt, "DensityArray") == {"DensityMode": "3"}, "Density Array: only in Point Array mode")

# 4. README's table of enumeration texts, against every enumeration of the plugin.
documented = {}
for line in open(readme, encoding="utf-8"):
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    values = [(text, int(v)) for text, v in re.findall(r'`"([^"]+)"` \((\d+)\)', cells[-1])]
    if len(cells) == 3 and values:
        for proxy_name in re.findall(r"`(\w+)`", cells[0]):
            documented[(proxy_name, cells[1].strip("`"))] = values
enumerations = {}
for proxy_name, proxy in (("KappaCVTRemesh", remesh), ("RestrictedCVT", cvt), ("SegmentStitcher", stitcher),
                          ("CurvatureDominantSegmentation", seg), ("LFSEstimate", lfs),
                          ("JetFittingCurvature", curv), ("RemeshQuality", RemeshQuality(Input=slab, Reference=slab)),  # noqa: F821
                          ("OFFReader", slab)):
    for name in proxy.ListProperties():
        domain = proxy.GetProperty(name).SMProperty.FindDomain("vtkSMEnumerationDomain")
        if domain is not None and not domain.IsA("vtkSMBooleanDomain"):
            enumerations[(proxy_name, name)] = [(domain.GetEntryText(i), domain.GetEntryValue(i))
                                                for i in range(domain.GetNumberOfEntries())]
check(documented == enumerations, f"README lists every enumeration's texts ({sorted(enumerations)})")
for key, values in sorted(enumerations.items()):
    if documented.get(key) != values:
        print(f"      {key}: README {documented.get(key)}, XML {values}")

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
