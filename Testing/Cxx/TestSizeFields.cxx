// vtkLFSEstimate and vtkJetFittingCurvature on a sphere: analytic values, arrays, errors.
#include "kcvtTestUtilities.h"
#include "vtkJetFittingCurvature.h"
#include "vtkLFSEstimate.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

int main(int, char*[])
{
  using kcvttest::Value;
  const double R = 2.0;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(R);
  sphere->SetThetaResolution(80);
  sphere->SetPhiResolution(60);
  sphere->Update();
  vtkPolyData* input = sphere->GetOutput();
  const int inputArrays = input->GetPointData()->GetNumberOfArrays();

  // LFS of a sphere is its radius (the poles are at the centre).
  vtkNew<vtkLFSEstimate> lfs;
  lfs->SetInputData(input);
  lfs->SetNumberOfThreads(2);
  lfs->Update();
  vtkDataArray* l = lfs->GetOutput()->GetPointData()->GetArray("LFS");
  KCVT_CHECK(l != nullptr && l->GetNumberOfTuples() == input->GetNumberOfPoints());
  double worst = 0;
  for (vtkIdType i = 0; l && i < l->GetNumberOfTuples(); ++i)
  {
    worst = std::max(worst, std::fabs(l->GetTuple1(i) - R) / R);
  }
  KCVT_CHECK(worst < 0.05);
  KCVT_CHECK_NEAR(Value(lfs->GetOutput()->GetFieldData(), "LFSMedian"), R, 0.05 * R);
  KCVT_CHECK(Value(lfs->GetOutput()->GetFieldData(), "LFSPoles") >= 1);

  // Curvatures 1/R away from the poles of the UV sphere (its fans there are degenerate).
  vtkNew<vtkJetFittingCurvature> curv;
  curv->SetInputConnection(lfs->GetOutputPort());
  curv->Update();
  vtkPolyData* out = curv->GetOutput();
  vtkDataArray* k1 = out->GetPointData()->GetArray("Kappa1");
  vtkDataArray* k2 = out->GetPointData()->GetArray("Kappa2");
  vtkDataArray* km = out->GetPointData()->GetArray("KappaMax");
  vtkDataArray* d1 = out->GetPointData()->GetArray("PrincipalDirection1");
  KCVT_CHECK(k1 && k2 && km && d1 && d1->GetNumberOfComponents() == 3);
  KCVT_CHECK(out->GetPointData()->GetArray("LFS") != nullptr); // upstream arrays pass through
  double worstK = 0;
  for (vtkIdType i = 0; k1 && i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    if (std::fabs(p[2]) > 0.8 * R)
    {
      continue;
    }
    worstK = std::max(worstK, std::fabs(k1->GetTuple1(i) * R - 1));
    worstK = std::max(worstK, std::fabs(k2->GetTuple1(i) * R - 1));
    KCVT_CHECK(k1->GetTuple1(i) >= k2->GetTuple1(i));
    KCVT_CHECK(
      km->GetTuple1(i) == std::max(std::fabs(k1->GetTuple1(i)), std::fabs(k2->GetTuple1(i))));
  }
  KCVT_CHECK(worstK < 0.03);
  KCVT_CHECK(Value(out->GetFieldData(), "CurvatureFailedFits") == 0);
  // The input is never modified.
  KCVT_CHECK(input->GetPointData()->GetNumberOfArrays() == inputArrays);

  // Non-triangle input is a clear error with an empty output.
  vtkSmartPointer<vtkPolyData> quad = kcvttest::MakeQuad();
  for (vtkPolyDataAlgorithm* f : { static_cast<vtkPolyDataAlgorithm*>(vtkLFSEstimate::New()),
         static_cast<vtkPolyDataAlgorithm*>(vtkJetFittingCurvature::New()) })
  {
    vtkNew<kcvttest::ErrorObserver> obs;
    obs->Observe(f);
    obs->Observe(f->GetExecutive());
    f->SetInputData(quad);
    f->Update();
    KCVT_CHECK(obs->Errors.find("not triangles") != std::string::npos);
    KCVT_CHECK(f->GetOutput()->GetNumberOfPoints() == 0);
    f->Delete();
  }
  return kcvttest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
