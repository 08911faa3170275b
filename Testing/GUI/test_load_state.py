"""pvpython: the comparison state of Examples/pvpython loads back as a user loads it.

    pvpython test_load_state.py PLUGIN GENERATED.pvsm MESH COMMITTED.pvsm

1. GENERATED.pvsm (make_state.py on MESH): three render views in one layout, each showing
   one KappaCVT Remesh with its own method, coloured by NonManifold; updated, every
   remesh has about N vertices; the kappa-CVT one is homeomorphic to MESH and has no
   non-manifold face; the uniform one's NonManifold array agrees with its errors count.
2. COMMITTED.pvsm (made for the shared Toy Elk) with its data file replaced by MESH, as
   "Load State Data File Options > Choose File Names" does: three views again, and the
   reader reads MESH.
"""
import sys
import xml.etree.ElementTree as ET

from paraview import servermanager, simple

plugin, generated, mesh, committed = sys.argv[1:5]
simple.LoadPlugin(plugin, remote=False, ns=None)
METHODS = {"KappaCVT", "Uniform CVT", "LFS CVT"}
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def remeshes_by_view():
    """{view: [remesh proxies shown in it]} for the render views of the session."""
    views = [v for v in simple.GetViews() if v.GetXMLName() == "RenderView"]
    shown = {}
    for view in views:
        shown[view] = [r.Input for r in view.Representations
                       if r.Visibility and getattr(r, "Input", None) is not None
                       and r.Input.GetXMLName() == "KappaCVTRemesher"]
    return shown


def check_views(tag):
    shown = remeshes_by_view()
    check(len(shown) == 3, f"{tag}: three render views ({len(shown)})")
    layouts = simple.GetLayouts()
    check(len(layouts) == 1 and len(simple.GetViewsInLayout(list(layouts.values())[0])) == 3,
          f"{tag}: one layout holding the three views")
    methods = [r[0].GetProperty("Method").GetData() for r in shown.values() if len(r) == 1]
    check(sorted(methods) == sorted(METHODS), f"{tag}: one method per view ({methods})")
    return shown


# 1. The generated state, rendered.
simple.LoadState(generated)
shown = check_views("generated")
for view, remeshes in shown.items():
    if len(remeshes) != 1:
        continue
    remesh = remeshes[0]
    display = simple.GetDisplayProperties(remesh, view)
    method = remesh.GetProperty("Method").GetData()
    check(display.ColorArrayName[1] == "NonManifold", f"{method}: coloured by NonManifold")
    remesh.UpdatePipeline()  # (rendering would need an X display: pvpython here has none)
    data = servermanager.Fetch(remesh)
    fd = data.GetFieldData()
    n = remesh.NumberOfSamples
    check(abs(data.GetNumberOfPoints() - n) <= 0.2 * n, f"{method}: about {n} vertices ({data.GetNumberOfPoints()})")
    flagged = data.GetCellData().GetArray("NonManifold")
    count = sum(flagged.GetValue(i) != 0 for i in range(flagged.GetNumberOfTuples()))
    check(count == fd.GetArray("errors").GetValue(0), f"{method}: NonManifold faces = errors ({count})")
    if method == "KappaCVT":
        check(fd.GetArray("Homeomorphic").GetValue(0) == 1 and count == 0, "KappaCVT: homeomorphic, no error")

# 2. The committed state, with another data file.
reader_id = None
for collection in ET.parse(committed).getroot().iter("ProxyCollection"):
    if collection.get("name") == "sources":
        for item in collection.iter("Item"):
            if item.get("name") == "Mesh":
                reader_id = item.get("id")
check(reader_id is not None, "committed state: a reader named Mesh")
simple.ResetSession()
simple.LoadPlugin(plugin, remote=False, ns=None)
simple.LoadState(committed, filenames=[{"name": "Mesh", "id": reader_id, "FileName": mesh}])
check_views("committed")
reader = simple.FindSource("Mesh")
check(reader is not None and reader.FileName == mesh, f"committed state reads {mesh} ({reader and reader.FileName})")
reader.UpdatePipeline()
check(reader.GetDataInformation().GetNumberOfPoints() > 0, "the replaced data file was read")
print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
