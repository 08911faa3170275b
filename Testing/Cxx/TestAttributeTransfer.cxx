// Attribute transfer (DESIGN §18): an Elevation field on a sphere carried onto the remesh
// of vtkKappaCVTRemesher, vtkRestrictedCVT and vtkSegmentStitcher within 2% of the
// analytic field; integer point arrays take a corner's value, cell arrays the closest
// triangle's; the stages' own array names are not carried over; TransferAttributes off.
#include "kcvtTestUtilities.h"
#include "vtkCurvatureDominantSegmentation.h"
#include "vtkKappaCVTRemesher.h"
#include "vtkRestrictedCVT.h"
#include "vtkSegmentStitcher.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkElevationFilter.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cmath>

namespace
{
/// The unit sphere with Elevation (float, (z + 1) / 2 from vtkElevationFilter), Band (int,
/// floor(4 (z + 1))), a fake Kappa1 point array, and the cell arrays CellZ (the centroid's z)
/// and SegmentId (a fake one, all 7).
vtkSmartPointer<vtkPolyData> MakeInput()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(80);
  sphere->SetPhiResolution(60);
  vtkNew<vtkElevationFilter> elevation;
  elevation->SetInputConnection(sphere->GetOutputPort());
  elevation->SetLowPoint(0, 0, -1);
  elevation->SetHighPoint(0, 0, 1);
  elevation->SetScalarRange(0, 1);
  elevation->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(elevation->GetOutput());
  // Elevation = (z + 1) / 2, clamped to [0, 1] by vtkElevationFilter (for the output
  // points the surface fit moved slightly outside the sphere).
  vtkNew<vtkIntArray> band;
  band->SetName("Band");
  vtkNew<vtkDoubleArray> kappa;
  kappa->SetName("Kappa1");
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    band->InsertNextValue(static_cast<int>(std::floor(4 * (p[2] + 1))));
    kappa->InsertNextValue(-1.0);
  }
  pd->GetPointData()->AddArray(band);
  pd->GetPointData()->AddArray(kappa);
  vtkNew<vtkDoubleArray> cellZ;
  cellZ->SetName("CellZ");
  vtkNew<vtkIntArray> segment;
  segment->SetName("SegmentId");
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    pd->GetCellPoints(c, ids);
    double z = 0;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      pd->GetPoint(ids->GetId(k), p);
      z += p[2] / static_cast<double>(ids->GetNumberOfIds());
    }
    cellZ->InsertNextValue(z);
    segment->InsertNextValue(7);
  }
  pd->GetCellData()->AddArray(cellZ);
  pd->GetCellData()->AddArray(segment);
  return pd;
}

double AnalyticElevation(double z)
{
  return std::min(std::max((z + 1) / 2, 0.0), 1.0);
}

/// Max |Elevation - analytic| over the output points, relative to the field's range (1).
double ElevationError(vtkPolyData* out)
{
  vtkDataArray* e = out->GetPointData()->GetArray("Elevation");
  if (!e || e->GetNumberOfTuples() != out->GetNumberOfPoints())
  {
    return 1e9;
  }
  double worst = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    worst = std::max(worst, std::fabs(e->GetTuple1(i) - AnalyticElevation(p[2])));
  }
  return worst;
}

/// Every output point away from a band's edge has the band of its z; every output
/// triangle's CellZ is within one input triangle of its centroid's z.
void CheckBandAndCells(vtkPolyData* out)
{
  vtkDataArray* band = out->GetPointData()->GetArray("Band");
  KCVT_CHECK(band && band->GetDataType() == VTK_INT);
  int wrong = 0;
  for (vtkIdType i = 0; band && i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    const double b = 4 * (p[2] + 1);
    if (std::fabs(b - std::round(b)) > 0.25)
    {
      wrong += static_cast<int>(band->GetTuple1(i)) == static_cast<int>(std::floor(b)) ? 0 : 1;
    }
  }
  KCVT_CHECK(wrong == 0);
  vtkDataArray* cellZ = out->GetCellData()->GetArray("CellZ");
  KCVT_CHECK(cellZ && cellZ->GetNumberOfTuples() == out->GetNumberOfCells());
  vtkNew<vtkIdList> ids;
  double worst = 0;
  for (vtkIdType c = 0; cellZ && c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, ids);
    double z = 0;
    for (vtkIdType k = 0; k < 3; ++k)
    {
      double p[3];
      out->GetPoint(ids->GetId(k), p);
      z += p[2] / 3;
    }
    worst = std::max(worst, std::fabs(cellZ->GetTuple1(c) - z));
  }
  KCVT_CHECK(worst < 0.06); // an input triangle is about 0.05 high
  // The stages' own names: the remesh's SegmentId is its own, the fake Kappa1 stays behind.
  KCVT_CHECK(out->GetPointData()->GetArray("Kappa1") == nullptr);
  vtkDataArray* seg = out->GetCellData()->GetArray("SegmentId");
  KCVT_CHECK(!seg || seg->GetRange()[1] != 7 || seg->GetRange()[0] != 7);
}
}

int main(int, char*[])
{
  vtkSmartPointer<vtkPolyData> input = MakeInput();
  const vtkIdType inputArrays = input->GetPointData()->GetNumberOfArrays();

  // The whole pipeline.
  vtkNew<vtkKappaCVTRemesher> remesher;
  remesher->SetInputData(input);
  remesher->SetNumberOfSamples(800);
  remesher->SetNumberOfThreads(2);
  remesher->Update();
  vtkPolyData* remeshed = remesher->GetOutput();
  KCVT_CHECK(remeshed->GetNumberOfPoints() > 700);
  const double remesherError = ElevationError(remeshed);
  std::cout << "remesher: Elevation max error " << remesherError << " of its range\n";
  KCVT_CHECK(remesherError < 0.02);  // the target
  KCVT_CHECK(remesherError < 0.005); // the nearest corner's value gives 1.6%
  KCVT_CHECK(remeshed->GetPointData()->GetArray("Elevation")->GetDataType() == VTK_FLOAT);
  CheckBandAndCells(remeshed);
  KCVT_CHECK(remeshed->GetCellData()->GetArray("Quality") != nullptr);
  KCVT_CHECK(input->GetPointData()->GetNumberOfArrays() == inputArrays); // input untouched

  remesher->TransferAttributesOff();
  remesher->ComputeQualityOff();
  remesher->Update();
  KCVT_CHECK(remesher->GetOutput()->GetPointData()->GetArray("Elevation") == nullptr);
  KCVT_CHECK(remesher->GetOutput()->GetCellData()->GetArray("CellZ") == nullptr);

  // One restricted CVT of the whole sphere.
  vtkNew<vtkRestrictedCVT> cvt;
  cvt->SetInputData(input);
  cvt->SetNumberOfSamples(600);
  cvt->PerSegmentOff(); // the input's (fake) SegmentId is not a segmentation to follow
  cvt->Update();
  const double cvtError = ElevationError(cvt->GetOutput());
  std::cout << "restricted CVT: Elevation max error " << cvtError << "\n";
  KCVT_CHECK(cvt->GetOutput()->GetNumberOfPoints() == 600);
  KCVT_CHECK(cvtError < 0.02);  // the target
  KCVT_CHECK(cvtError < 0.005); // the nearest corner's value gives 1.6%
  CheckBandAndCells(cvt->GetOutput());
  KCVT_CHECK(cvt->GetOutput()->GetCellData()->GetArray("SegmentId") == nullptr);

  // Stage by stage: the stitcher carries the segmented surface's arrays (the segmentation
  // passed the input's through).
  vtkNew<vtkCurvatureDominantSegmentation> seg;
  seg->SetInputData(input);
  seg->SetNumberOfSamples(600);
  vtkNew<vtkRestrictedCVT> pieces;
  pieces->SetInputConnection(seg->GetOutputPort());
  pieces->SetNumberOfSamples(600);
  pieces->PerSegmentOn();
  pieces->TransferAttributesOff();
  vtkNew<vtkSegmentStitcher> stitcher;
  stitcher->SetInputConnection(0, pieces->GetOutputPort());
  stitcher->SetInputConnection(1, seg->GetOutputPort());
  stitcher->Update();
  KCVT_CHECK(pieces->GetOutput()->GetPointData()->GetArray("Elevation") == nullptr);
  const double stitchError = ElevationError(stitcher->GetOutput());
  std::cout << "stitcher: Elevation max error " << stitchError << "\n";
  KCVT_CHECK(stitchError < 0.02);  // the target
  KCVT_CHECK(stitchError < 0.005); // the nearest corner's value gives 1.6%
  CheckBandAndCells(stitcher->GetOutput());

  return kcvttest::Failures() == 0 ? 0 : 1;
}
