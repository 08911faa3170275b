"""KappaCVT Remesh distributed over MPI ranks gives the serial result.

    mpirun -np 2 pvbatch test_mpi_remesh.py PLUGIN DATA_DIR OUT_DIR run      (writes OUT_DIR/mpi.json)
    pvpython test_mpi_remesh.py PLUGIN DATA_DIR OUT_DIR compare              (serial, compares)

`run` remeshes a generated thin slab read on rank 0 (OFF Reader gives the surface to piece
0 only); `compare` remeshes serially and checks that every point and triangle is the same,
bit for bit. (Input partitioned across ranks is not tested yet: see the README.)
"""
import json
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin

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


reader = OFFReader(FileName=path)  # noqa: F821
if mode == "run":
    one = remesh(reader)
    with open(os.path.join(out_dir, "mpi.json"), "w") as f:
        json.dump({"one_rank_input": one}, f)
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    assert one["Ranks"] == ranks and ranks >= 2, (one["Ranks"], ranks)
    assert one["Homeomorphic"] == 1 and one["errors"] == 0, (one["Homeomorphic"], one["errors"])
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
    print("1 passed, 0 failed")
