"""The paper's Table 1 for one mesh: kappa-CVT against its two baselines, in pvpython.

    pvpython Examples/pvpython/compare_methods.py [MESH [N]] [--plugin KappaCVT.so]

MESH (.off, or anything ParaView reads) defaults to the Toy Elk
../shared/data/meshes/toy_elk_vmas.off next to the repository, else Debian's libcgal-demo
elk (extracted from /usr/share/doc/libcgal-dev/data.tar.gz into a temporary folder).
N, the number of samples (output vertices), defaults to 2000. The plugin is taken from
--plugin, else from the build folder build/lib/paraview-5.11/plugins/KappaCVT/ of the
repository, unless it is already loaded (PV_PLUGIN_PATH).

Each method is one KappaCVT Remesh filter (Method = "KappaCVT", "Uniform CVT",
"LFS CVT"); its field data hold the metrics of the result against MESH. Columns as in
Table 1: errors (faces touching a non-manifold edge or vertex), H_mean and H_RMS x 10^3
(distance MESH to result over MESH's bounding-box diagonal), Q_min, Q_ave (triangle
quality), theta_min, theta_min_ave (degrees) and whether the result is homeomorphic to
MESH.
"""
import argparse
import os
import sys
import tarfile
import tempfile

from paraview import simple, servermanager

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SHARED_ELK = os.path.join(os.path.dirname(REPO), "shared", "data", "meshes", "toy_elk_vmas.off")
CGAL_DATA = "/usr/share/doc/libcgal-dev/data.tar.gz"
BUILD_PLUGIN = os.path.join(REPO, "build", "lib", "paraview-5.11", "plugins", "KappaCVT", "KappaCVT.so")
METHODS = ("KappaCVT", "Uniform CVT", "LFS CVT")
# (header, field-data array, scale, format)
COLUMNS = (
    ("errors", "errors", 1, "{:.0f}"),
    ("H_mean x1e3", "H_mean", 1e3, "{:.3f}"),
    ("H_RMS x1e3", "H_RMS", 1e3, "{:.3f}"),
    ("Q_min", "Q_min", 1, "{:.3f}"),
    ("Q_ave", "Q_ave", 1, "{:.3f}"),
    ("theta_min", "theta_min", 1, "{:.2f}"),
    ("theta_min_ave", "theta_min_ave", 1, "{:.2f}"),
    ("Homeomorphic", "Homeomorphic", 1, None),
    ("Vertices", "Vertices", 1, "{:.0f}"),
    ("seconds", "PipelineSeconds", 1, "{:.2f}"),
)


def default_mesh():
    if os.path.isfile(SHARED_ELK):
        return SHARED_ELK
    if not os.path.isfile(CGAL_DATA):
        sys.exit(f"no mesh given, and neither {SHARED_ELK} nor {CGAL_DATA} (libcgal-demo) exists")
    folder = tempfile.mkdtemp(prefix="kcvt-elk-")
    with tarfile.open(CGAL_DATA) as archive:
        archive.extract("data/meshes/elk.off", folder)
    return os.path.join(folder, "data", "meshes", "elk.off")


def load_plugin(path):
    if hasattr(simple, "KappaCVTRemesh") and path is None:
        return  # auto-loaded from PV_PLUGIN_PATH
    path = path or BUILD_PLUGIN
    if not os.path.isfile(path):
        sys.exit(f"{path}: no such plugin; pass --plugin path/to/KappaCVT.so")
    simple.LoadPlugin(path, remote=False, ns=None)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("mesh", nargs="?", help="surface to remesh (default: the Toy Elk)")
    parser.add_argument("samples", nargs="?", type=int, default=2000, help="N (default 2000)")
    parser.add_argument("--plugin", help="path to KappaCVT.so")
    args = parser.parse_args()
    if args.samples < 4:
        parser.error("N must be at least 4")
    mesh = args.mesh or default_mesh()
    load_plugin(args.plugin)

    reader = simple.OpenDataFile(mesh)
    if reader is None:
        sys.exit(f"{mesh}: ParaView has no reader for this file")
    rows = []
    for method in METHODS:
        remesh = simple.KappaCVTRemesh(Input=reader, Method=method, NumberOfSamples=args.samples)
        fd = servermanager.Fetch(remesh).GetFieldData()
        row = [method]
        for _, name, scale, fmt in COLUMNS:
            array = fd.GetArray(name)
            if array is None:
                row.append("-")
            elif fmt is None:
                row.append("yes" if array.GetValue(0) == 1 else "no")
            else:
                row.append(fmt.format(scale * array.GetValue(0)))
        rows.append(row)
        simple.Delete(remesh)

    headers = ["method"] + [c[0] for c in COLUMNS]
    widths = [max(len(r[i]) for r in rows + [headers]) for i in range(len(headers))]

    def line(cells):
        return "  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(cells, widths)))

    print(f"{os.path.basename(mesh)}: N = {args.samples}")
    print(line(headers))
    print("  ".join("-" * w for w in widths))
    for row in rows:
        print(line(row))


if __name__ == "__main__":
    main()
