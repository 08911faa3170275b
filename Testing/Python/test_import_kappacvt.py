"""`import kappacvt` in pvpython gives the VTK classes; run vtkRemeshQuality directly."""
import kappacvt
from vtkmodules.vtkFiltersSources import vtkSphereSource

a = vtkSphereSource()
a.SetThetaResolution(12)
a.SetPhiResolution(12)
q = kappacvt.vtkRemeshQuality()
q.SetInputConnection(0, a.GetOutputPort())
q.SetInputConnection(1, a.GetOutputPort())
q.SetNumberOfThreads(2)
q.Update()
fd = q.GetOutput().GetFieldData()
assert fd.GetArray("H_max").GetValue(0) < 1e-12
assert fd.GetArray("Homeomorphic").GetValue(0) == 1.0
assert q.GetNumberOfThreads() == 2
assert hasattr(kappacvt, "vtkKappaCVTOFFReader") and hasattr(kappacvt, "vtkKappaCVTOFFWriter")
print("1 passed, 0 failed")
