"""pvbatch script: one KappaCVT Remesh of MESH into N vertices on however many MPI ranks
pvbatch runs on; prints one JSON line with the stage times, the result's topology and the
rank count.   mpirun -np R pvbatch remesh_mpi.py PLUGIN MESH N THREADS"""
import json
import sys
import time

from paraview import servermanager
from paraview.simple import LoadPlugin

plugin, mesh, n, threads = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
LoadPlugin(plugin, ns=globals())
reader = OFFReader(FileName=mesh)  # noqa: F821
reader.UpdatePipeline()
remesh = KappaCVTRemesh(Input=reader, NumberOfSamples=n, NumberOfThreads=threads)  # noqa: F821
t0 = time.perf_counter()
remesh.UpdatePipeline()
wall = time.perf_counter() - t0
fd = servermanager.Fetch(remesh).GetFieldData()
row = {"wall": wall, "ranks": servermanager.ActiveConnection.GetNumberOfDataPartitions()}
for name in ("LFSSeconds", "CurvatureSeconds", "SegmentationSeconds", "CVTSeconds", "StitchSeconds",
             "QualitySeconds", "PipelineSeconds", "Homeomorphic", "errors", "Vertices", "NumberOfSegments"):
    a = fd.GetArray(name)
    row[name] = a.GetValue(0) if a else None
print("RESULT " + json.dumps(row))
