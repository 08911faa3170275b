// vtkCurvatureDominantSegmentation: a thin slab splits its two sheets, a sphere stays one
// segment, the arcs output, lfs computed when absent, errors.
#include "kcvtTestUtilities.h"
#include "vtkCurvatureDominantSegmentation.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include "kcvt/primitives.h"

#include <set>

int main(int, char*[])
{
  using kcvttest::Value;
  // A 1 x 1 x 0.05 slab with its analytic lfs t/2 in the LFS array.
  const double t = 0.05;
  vtkSmartPointer<vtkPolyData> slab = kcvttest::ToPolyData(kcvt::make_box(1, 1, t, 0.04));
  vtkNew<vtkDoubleArray> lfs;
  lfs->SetName("LFS");
  lfs->SetNumberOfTuples(slab->GetNumberOfPoints());
  lfs->Fill(t / 2);
  slab->GetPointData()->AddArray(lfs);

  vtkNew<vtkCurvatureDominantSegmentation> seg;
  seg->SetInputData(slab);
  seg->SetNumberOfThreads(2);
  seg->Update();
  vtkPolyData* out = seg->GetOutput(0);
  vtkDataArray* id = out->GetCellData()->GetArray("SegmentId");
  KCVT_CHECK(id && id->GetNumberOfTuples() == slab->GetNumberOfPolys());
  const double n = Value(out->GetFieldData(), "NumberOfSegments");
  KCVT_CHECK(n >= 2);
  KCVT_CHECK(Value(out->GetFieldData(), "IncompatiblePairs") > 0);
  // Faces at the centres of the top and bottom sheets lie in different segments.
  int top = -1, bottom = -1;
  for (vtkIdType c = 0; id && c < slab->GetNumberOfCells(); ++c)
  {
    double b[6];
    slab->GetCellBounds(c, b);
    const bool central = b[0] > 0.4 && b[1] < 0.6 && b[2] > 0.4 && b[3] < 0.6;
    if (central && b[4] > t - 1e-9)
    {
      top = static_cast<int>(id->GetTuple1(c));
    }
    if (central && b[5] < 1e-9)
    {
      bottom = static_cast<int>(id->GetTuple1(c));
    }
  }
  KCVT_CHECK(top >= 0 && bottom >= 0 && top != bottom);
  vtkDataArray* valence = out->GetPointData()->GetArray("JunctionValence");
  KCVT_CHECK(valence != nullptr);
  double vr[2] = { 0, 0 };
  if (valence)
  {
    valence->GetRange(vr);
  }
  KCVT_CHECK(vr[0] == 1 && vr[1] >= 2);
  // The boundaries: polylines on the input points, one per arc.
  vtkPolyData* arcs = seg->GetOutput(1);
  KCVT_CHECK(arcs->GetNumberOfLines() == Value(out->GetFieldData(), "NumberOfArcs"));
  KCVT_CHECK(arcs->GetNumberOfLines() >= 1);
  KCVT_CHECK(arcs->GetCellData()->GetArray("RegionA") && arcs->GetCellData()->GetArray("Closed"));
  KCVT_CHECK(slab->GetCellData()->GetNumberOfArrays() == 0); // the input is untouched

  // A sphere without an LFS array: lfs is computed, and the sphere is one segment.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(40);
  sphere->SetPhiResolution(30);
  vtkNew<vtkCurvatureDominantSegmentation> one;
  one->SetInputConnection(sphere->GetOutputPort());
  one->Update();
  KCVT_CHECK(Value(one->GetOutput()->GetFieldData(), "NumberOfSegments") == 1);
  KCVT_CHECK(Value(one->GetOutput()->GetFieldData(), "LFSSeconds") > 0);
  KCVT_CHECK(one->GetOutput(1)->GetNumberOfLines() == 0);

  // A NaN lfs is a clear error.
  lfs->SetValue(5, std::nan(""));
  vtkNew<vtkCurvatureDominantSegmentation> bad;
  vtkNew<kcvttest::ErrorObserver> obs;
  obs->Observe(bad);
  obs->Observe(bad->GetExecutive());
  bad->SetInputData(slab);
  bad->Update();
  KCVT_CHECK(obs->Errors.find("Cannot segment") != std::string::npos);
  KCVT_CHECK(bad->GetOutput()->GetNumberOfCells() == 0);
  return kcvttest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
