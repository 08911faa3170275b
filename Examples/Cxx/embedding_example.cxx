// Embedding KappaCVT in a VTK application: remesh a sphere by kappa-CVT into 300 vertices
// and read the Table 1 metrics the remesher attaches to its output.
#include "vtkKappaCVTRemesher.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <iostream>

int main()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(80);
  sphere->SetPhiResolution(60);

  vtkNew<vtkKappaCVTRemesher> remesher;
  remesher->SetInputConnection(sphere->GetOutputPort());
  remesher->SetNumberOfSamples(300);
  remesher->Update();

  vtkPolyData* mesh = remesher->GetOutput();
  vtkFieldData* fd = mesh->GetFieldData();
  std::cout << "vertices " << mesh->GetNumberOfPoints() << ", triangles "
            << mesh->GetNumberOfPolys() << "\n";
  for (const char* name : { "errors",
         "Homeomorphic",
         "H_mean",
         "Q_min",
         "Q_ave",
         "theta_min",
         "NumberOfSegments",
         "PipelineSeconds" })
  {
    std::cout << name << " " << fd->GetArray(name)->GetTuple1(0) << "\n";
  }
  // A sphere stays a sphere: the embedding works when the answer is right.
  return fd->GetArray("Homeomorphic")->GetTuple1(0) == 1.0 ? 0 : 1;
}
