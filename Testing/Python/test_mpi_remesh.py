"""KappaCVT Remesh distributed over MPI ranks gives the serial result.

    mpirun -np 2 pvbatch test_mpi_remesh.py PLUGIN DATA_DIR OUT_DIR run      (writes OUT_DIR/mpi.json)
    pvpython test_mpi_remesh.py PLUGIN DATA_DIR OUT_DIR compare              (serial, compares)

`run` remeshes a generated thin slab read on rank 0 (OFF Reader gives the surface to piece
0 only), and the same slab partitioned across the ranks (a programmable source gives each
rank the triangles of one x-band; Redistribute DataSet cannot be used here: it exchanges
appended-mode XML, which Debian 12's expat cannot read back). `compare` remeshes serially
and checks that every point and triangle of the single-rank-input result is the same, bit
for bit, and that the partitioned input gave the same topology and size.
"""
import json
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, ProgrammableSource

plugin, data_dir, out_dir, mode = sys.argv[1:5]
sys.path.insert(0, data_dir)
from make_slab import write_slab  # noqa: E402

LoadPlugin(plugin, ns=globals())
os.makedirs(out_dir, exist_ok=True)
path = os.path.join(out_dir, "slab.off")
if mode == "run":
    write_slab(path, 0.05, 0.025)


def remesh(source):
    k = KappaCVTRemesh(Input=source, NumberOfSamples=400)  # noqa: F821
    d = servermanager.Fetch(k)
    fd = d.GetFieldData()
    value = lambda n: fd.GetArray(n).GetValue(0) if fd.GetArray(n) else None  # noqa: E731
    cells = d.GetPolys()
    ids = [cells.GetData().GetValue(i) for i in range(cells.GetData().GetNumberOfValues())]
    return {
        "points": [list(d.GetPoint(i)) for i in range(d.GetNumberOfPoints())],
        "cells": ids,
        "offsets": [cells.GetOffsetsArray().GetValue(i) for i in range(cells.GetOffsetsArray().GetNumberOfValues())],
        "Homeomorphic": value("Homeomorphic"),
        "errors": value("errors"),
        "Ranks": value("Ranks"),
    }


# Each rank's part of the slab: the triangles whose centroid lies in its x-band. (No sum()
# or min() in there: the programmable filters' namespace has parallel versions of them,
# collective operations that would hang a single rank.)
PARTITION_SCRIPT = """
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray
info = self.GetOutputInformation(0)
piece = info.Get(self.GetExecutive().UPDATE_PIECE_NUMBER())
npieces = info.Get(self.GetExecutive().UPDATE_NUMBER_OF_PIECES())
lines = [l.split() for l in open(%r) if l.strip()]
nv, nf = int(lines[1][0]), int(lines[1][1])
xyz = [tuple(map(float, l)) for l in lines[2:2 + nv]]
local, points, cells = {}, vtkPoints(), vtkCellArray()
points.SetDataTypeToDouble()
for l in lines[2 + nv:2 + nv + nf]:
    t = [int(v) for v in l[1:4]]
    band = int((xyz[t[0]][0] + xyz[t[1]][0] + xyz[t[2]][0]) / 3 * npieces)
    if (band if band < npieces else npieces - 1) != piece:
        continue
    ids = []
    for v in t:
        if v not in local:
            local[v] = points.InsertNextPoint(xyz[v])
        ids.append(local[v])
    cells.InsertNextCell(3, ids)
out = self.GetPolyDataOutput()
out.SetPoints(points)
out.SetPolys(cells)
"""

reader = OFFReader(FileName=path)  # noqa: F821
if mode == "run":
    one = remesh(reader)
    parts = ProgrammableSource(OutputDataSetType="vtkPolyData")
    parts.Script = PARTITION_SCRIPT % path
    partitioned = remesh(parts)
    with open(os.path.join(out_dir, "mpi.json"), "w") as f:
        json.dump({"one_rank_input": one, "partitioned_input": partitioned}, f)
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    assert one["Ranks"] == ranks and ranks >= 2, (one["Ranks"], ranks)
    for name, r in (("one rank", one), ("partitioned", partitioned)):
        assert r["Homeomorphic"] == 1 and r["errors"] == 0, (name, r["Homeomorphic"], r["errors"])
    print("1 passed, 0 failed")
else:
    with open(os.path.join(out_dir, "mpi.json")) as f:
        mpi = json.load(f)
    serial = remesh(reader)
    assert serial["Ranks"] is None  # one process: no distribution
    one = mpi["one_rank_input"]
    assert len(one["points"]) == len(serial["points"]), (len(one["points"]), len(serial["points"]))
    assert one["points"] == serial["points"], "points differ"
    assert one["cells"] == serial["cells"] and one["offsets"] == serial["offsets"], "triangles differ"
    # A partitioned input is welded back into the same surface: same topology and size.
    part = mpi["partitioned_input"]
    assert part["Homeomorphic"] == 1 and abs(len(part["points"]) - len(serial["points"])) <= 0.02 * len(serial["points"])
    print("1 passed, 0 failed")
