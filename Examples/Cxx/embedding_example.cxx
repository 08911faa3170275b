// Embedding KappaCVT in a VTK application: measure a coarse sphere against a fine one.
#include "vtkRemeshQuality.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <iostream>

int main()
{
  vtkNew<vtkSphereSource> coarse, fine;
  coarse->SetThetaResolution(20);
  coarse->SetPhiResolution(20);
  fine->SetThetaResolution(80);
  fine->SetPhiResolution(80);

  vtkNew<vtkRemeshQuality> quality;
  quality->SetInputConnection(coarse->GetOutputPort());
  quality->SetReferenceConnection(fine->GetOutputPort());
  quality->Update();

  vtkFieldData* fd = quality->GetOutput()->GetFieldData();
  for (const char* name : { "errors", "Homeomorphic", "H_mean", "H_max", "Q_ave", "theta_min" })
  {
    std::cout << name << " " << fd->GetArray(name)->GetTuple1(0) << "\n";
  }
  // A sphere against a sphere: the embedding works when the answer is right.
  return fd->GetArray("Homeomorphic")->GetTuple1(0) == 1.0 ? 0 : 1;
}
