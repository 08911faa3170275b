// Welding the input (DESIGN §18): a torus given as a triangle soup (every triangle its own
// three points, as STL has it) goes through every filter as the torus itself: the exact
// count of welded points, arrays per input point and cell, the remesh homeomorphic with
// N vertices, a dropped triangle, the tolerance, and WeldPoints off.
#include "kcvtTestUtilities.h"
#include "vtkCurvatureDominantSegmentation.h"
#include "vtkJetFittingCurvature.h"
#include "vtkKappaCVTRemesher.h"
#include "vtkLFSEstimate.h"
#include "vtkRemeshQuality.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "kcvt/primitives.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace
{
using kcvttest::Value;

/// Every triangle of \p pd with its own three points; origin[i] = the point of \p pd that
/// soup point i copies. Point data is copied along; \p jitter moves every copy but the
/// k-th copy of a point by k times that much in x.
vtkSmartPointer<vtkPolyData> Soup(vtkPolyData* pd,
  std::vector<vtkIdType>& origin,
  double jitter = 0)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble(); // the jitter is below float precision
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> ids;
  origin.clear();
  std::vector<int> seen(static_cast<std::size_t>(pd->GetNumberOfPoints()), 0);
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    pd->GetCellPoints(c, ids);
    vtkIdType tri[3];
    for (int k = 0; k < 3; ++k)
    {
      double p[3];
      pd->GetPoint(ids->GetId(k), p);
      p[0] += jitter * seen[ids->GetId(k)]++;
      tri[k] = points->InsertNextPoint(p);
      origin.push_back(ids->GetId(k));
    }
    polys->InsertNextCell(3, tri);
  }
  auto soup = vtkSmartPointer<vtkPolyData>::New();
  soup->SetPoints(points);
  soup->SetPolys(polys);
  soup->GetPointData()->CopyAllocate(pd->GetPointData(), static_cast<vtkIdType>(origin.size()));
  for (std::size_t i = 0; i < origin.size(); ++i)
  {
    soup->GetPointData()->CopyData(pd->GetPointData(), origin[i], static_cast<vtkIdType>(i));
  }
  return soup;
}

/// Max |a[i] - b[origin[i]]| over the soup points (first components).
double MaxDifference(vtkDataArray* a, vtkDataArray* b, const std::vector<vtkIdType>& origin)
{
  if (!a || !b || a->GetNumberOfTuples() != static_cast<vtkIdType>(origin.size()))
  {
    return 1e9;
  }
  double worst = 0;
  for (std::size_t i = 0; i < origin.size(); ++i)
  {
    worst = std::max(worst,
      std::fabs(a->GetComponent(static_cast<vtkIdType>(i), 0) - b->GetComponent(origin[i], 0)));
  }
  return worst;
}

vtkSmartPointer<vtkPolyData> Run(vtkPolyDataAlgorithm* f, vtkPolyData* in)
{
  f->SetInputData(in);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(f->GetOutput());
  return out;
}
}

int main(int, char*[])
{
  vtkSmartPointer<vtkPolyData> torus =
    kcvttest::ToPolyData(kcvt::make_torus(1.0, 0.35, 48, 20)); // 960 points, 1920 triangles
  vtkNew<vtkDoubleArray> elevation;
  elevation->SetName("Elevation");
  for (vtkIdType i = 0; i < torus->GetNumberOfPoints(); ++i)
  {
    elevation->InsertNextValue(torus->GetPoint(i)[2]);
  }
  torus->GetPointData()->AddArray(elevation);
  std::vector<vtkIdType> origin;
  vtkSmartPointer<vtkPolyData> soup = Soup(torus, origin);
  const double expected =
    static_cast<double>(soup->GetNumberOfPoints() - torus->GetNumberOfPoints());
  KCVT_CHECK(soup->GetNumberOfPoints() == 3 * 1920);
  std::cout << "soup: " << soup->GetNumberOfPoints() << " points, " << expected << " to weld\n";

  // LFS and curvature: per soup point, the values of the torus at that point.
  vtkNew<vtkLFSEstimate> lfs;
  vtkSmartPointer<vtkPolyData> soupLFS = Run(lfs, soup);
  KCVT_CHECK(Value(soupLFS->GetFieldData(), "WeldedPoints") == expected);
  KCVT_CHECK(Value(soupLFS->GetFieldData(), "WeldDroppedFaces") == 0);
  KCVT_CHECK(soupLFS->GetNumberOfPoints() == soup->GetNumberOfPoints());
  vtkSmartPointer<vtkPolyData> torusLFS = Run(lfs, torus);
  KCVT_CHECK(Value(torusLFS->GetFieldData(), "WeldedPoints") == 0);
  const double lfsDiff = MaxDifference(
    soupLFS->GetPointData()->GetArray("LFS"), torusLFS->GetPointData()->GetArray("LFS"), origin);
  std::cout << "LFS soup vs torus: max difference " << lfsDiff << "\n";
  // Not bit-identical: the welded points are in soup order, and the Delaunay triangulation
  // of the poles (§3.2) inserts them in that order. LFS is about 0.35 here.
  KCVT_CHECK(lfsDiff < 1e-5);
  vtkNew<vtkJetFittingCurvature> curvature;
  const double kDiff = MaxDifference(Run(curvature, soup)->GetPointData()->GetArray("KappaMax"),
    Run(curvature, torus)->GetPointData()->GetArray("KappaMax"),
    origin);
  std::cout << "KappaMax soup vs torus: max difference " << kDiff << "\n";
  KCVT_CHECK(kDiff < 1e-6);

  // The segmentation: SegmentId per soup triangle, the torus's segments.
  vtkNew<vtkCurvatureDominantSegmentation> seg;
  seg->SetNumberOfSamples(500);
  vtkSmartPointer<vtkPolyData> soupSeg = Run(seg, soup);
  vtkDataArray* ids = soupSeg->GetCellData()->GetArray("SegmentId");
  KCVT_CHECK(
    ids && ids->GetNumberOfTuples() == soup->GetNumberOfCells() && ids->GetRange()[0] >= 0);
  KCVT_CHECK(soupSeg->GetPointData()->GetArray("JunctionValence")->GetNumberOfTuples() ==
    soup->GetNumberOfPoints());
  const double soupSegments = Value(soupSeg->GetFieldData(), "NumberOfSegments");
  KCVT_CHECK(soupSegments == Value(Run(seg, torus)->GetFieldData(), "NumberOfSegments"));

  // The remesh of the soup: homeomorphic to the torus, with 500 vertices within 2%.
  vtkNew<vtkKappaCVTRemesher> remesher;
  remesher->SetNumberOfSamples(500);
  remesher->SetNumberOfThreads(2);
  vtkSmartPointer<vtkPolyData> remeshed = Run(remesher, soup);
  vtkFieldData* fd = remeshed->GetFieldData();
  std::cout << "remesh of the soup: " << remeshed->GetNumberOfPoints() << " vertices, Homeomorphic "
            << Value(fd, "Homeomorphic") << "\n";
  KCVT_CHECK(Value(fd, "Homeomorphic") == 1);
  KCVT_CHECK(Value(fd, "ReferenceEulerCharacteristic") == 0);
  KCVT_CHECK(std::abs(remeshed->GetNumberOfPoints() - 500) <= 10);
  KCVT_CHECK(Value(fd, "WeldedPoints") == expected);
  KCVT_CHECK(Value(fd, "ReferenceWeldedPoints") == expected);
  vtkDataArray* e = remeshed->GetPointData()->GetArray("Elevation");
  double worst = e ? 0 : 1e9;
  for (vtkIdType i = 0; e && i < remeshed->GetNumberOfPoints(); ++i)
  {
    worst = std::max(worst, std::fabs(e->GetTuple1(i) - remeshed->GetPoint(i)[2]));
  }
  KCVT_CHECK(worst < 0.02 * 0.7); // 2% of the range of z

  // Quality of the soup against itself; without the weld its topology is 1920 pieces.
  vtkNew<vtkRemeshQuality> quality;
  quality->SetInputData(0, soup);
  quality->SetInputData(1, soup);
  quality->Update();
  fd = quality->GetOutput()->GetFieldData();
  KCVT_CHECK(Value(fd, "Homeomorphic") == 1 && Value(fd, "Components") == 1);
  KCVT_CHECK(
    Value(fd, "WeldedPoints") == expected && Value(fd, "ReferenceWeldedPoints") == expected);
  KCVT_CHECK(quality->GetOutput()->GetCellData()->GetArray("Quality")->GetNumberOfTuples() ==
    soup->GetNumberOfCells());
  quality->WeldPointsOff();
  quality->Update();
  KCVT_CHECK(Value(quality->GetOutput()->GetFieldData(), "Components") == 1920);
  KCVT_CHECK(quality->GetOutput()->GetFieldData()->GetArray("WeldedPoints") == nullptr);

  // A triangle across two copies of one point loses a corner: dropped, and reported.
  vtkNew<vtkPolyData> extra;
  extra->DeepCopy(soup);
  vtkIdType copy = 1;
  while (origin[copy] != origin[0])
  {
    ++copy;
  }
  const vtkIdType bad[3] = { 0, copy, 1 };
  extra->GetPolys()->InsertNextCell(3, bad);
  vtkSmartPointer<vtkPolyData> extraSeg = Run(seg, extra);
  KCVT_CHECK(Value(extraSeg->GetFieldData(), "WeldDroppedFaces") == 1);
  vtkDataArray* extraIds = extraSeg->GetCellData()->GetArray("SegmentId");
  KCVT_CHECK(extraIds && extraIds->GetTuple1(extra->GetNumberOfCells() - 1) == -1);
  KCVT_CHECK(extraIds && extraIds->GetTuple1(0) >= 0);

  // The tolerance: copies moved by up to 6e-9 do not weld exactly, and weld at 1e-6.
  vtkSmartPointer<vtkPolyData> jittered = Soup(torus, origin, 1e-9);
  quality->WeldPointsOn();
  quality->SetInputData(0, jittered);
  quality->SetInputData(1, jittered);
  quality->Update();
  KCVT_CHECK(Value(quality->GetOutput()->GetFieldData(), "WeldedPoints") == 0);
  quality->SetWeldTolerance(1e-6);
  quality->Update();
  KCVT_CHECK(Value(quality->GetOutput()->GetFieldData(), "WeldedPoints") == expected);
  KCVT_CHECK(Value(quality->GetOutput()->GetFieldData(), "Homeomorphic") == 1);

  // The input is never modified.
  KCVT_CHECK(
    soup->GetNumberOfPoints() == 3 * 1920 && soup->GetPointData()->GetNumberOfArrays() == 1);
  return kcvttest::Failures() == 0 ? 0 : 1;
}
