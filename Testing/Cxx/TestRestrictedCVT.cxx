// vtkRestrictedCVT: a closed sphere with exactly N vertices, determinism, per-segment
// remeshing, a density array steering the seeds, PreserveBoundary on an open square, and the
// error cases.
#include "kcvtTestUtilities.h"
#include "vtkRemeshQuality.h"
#include "vtkRestrictedCVT.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFeatureEdges.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>

namespace
{
vtkSmartPointer<vtkPolyData> Remesh(vtkPolyData* in,
  int n,
  int threads,
  int mode = vtkRestrictedCVT::Uniform)
{
  vtkNew<vtkRestrictedCVT> cvt;
  cvt->SetInputData(in);
  cvt->SetNumberOfSamples(n);
  cvt->SetNumberOfThreads(threads);
  cvt->SetDensityMode(mode);
  cvt->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(cvt->GetOutput());
  return out;
}

// The largest distance of a border vertex of \p m from the border of the unit square
// [-0.5, 0.5]^2 (at z = 0).
double BorderOffset(vtkPolyData* m)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(m);
  edges->BoundaryEdgesOn();
  edges->FeatureEdgesOff();
  edges->NonManifoldEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  double worst = 0;
  for (vtkIdType i = 0; i < edges->GetOutput()->GetNumberOfPoints(); ++i)
  {
    double p[3];
    edges->GetOutput()->GetPoint(i, p);
    worst = std::max(worst, std::min(0.5 - std::fabs(p[0]), 0.5 - std::fabs(p[1])));
  }
  return edges->GetOutput()->GetNumberOfPoints() > 0 ? worst : 1.0;
}

bool SamePoints(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfPolys() != b->GetNumberOfPolys())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
    {
      return false;
    }
  }
  return true;
}
}

int main(int, char*[])
{
  using kcvttest::Value;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(65); // an equator ring: two equal hemispheres
  sphere->Update();
  vtkPolyData* input = sphere->GetOutput();
  const vtkIdType inputPoints = input->GetNumberOfPoints();

  // 500 seeds on a sphere: a closed genus-0 manifold with exactly 500 vertices.
  auto out = Remesh(input, 500, 2);
  KCVT_CHECK(out->GetNumberOfPoints() == 500);
  KCVT_CHECK(Value(out->GetFieldData(), "NumberOfSeeds") == 500);
  KCVT_CHECK(Value(out->GetFieldData(), "TBPViolations") == 0);
  vtkDataArray* energy = out->GetFieldData()->GetArray("CVTEnergy");
  KCVT_CHECK(energy && energy->GetNumberOfTuples() > 5);
  KCVT_CHECK(energy && energy->GetTuple1(energy->GetNumberOfTuples() - 1) < energy->GetTuple1(0));
  vtkNew<vtkRemeshQuality> q;
  q->SetInputData(0, out);
  q->SetInputData(1, input);
  q->Update();
  vtkFieldData* qfd = q->GetOutput()->GetFieldData();
  KCVT_CHECK(Value(qfd, "errors") == 0);
  KCVT_CHECK(Value(qfd, "Homeomorphic") == 1);
  KCVT_CHECK(Value(qfd, "EulerCharacteristic") == 2);
  KCVT_CHECK(Value(qfd, "Q_ave") > 0.85);
  KCVT_CHECK(input->GetNumberOfPoints() == inputPoints);
  KCVT_CHECK(out->GetFieldData()->GetArray("FitSeconds") != nullptr);

  // FitToSurface off: the vertices are the projected seeds, all triangles chords under the
  // sphere; on (the default), the triangles straddle it and the distance drops.
  vtkNew<vtkRestrictedCVT> unfitted;
  unfitted->SetInputData(input);
  unfitted->SetNumberOfSamples(500);
  unfitted->FitToSurfaceOff();
  unfitted->Update();
  KCVT_CHECK(unfitted->GetOutput()->GetFieldData()->GetArray("FitSeconds") == nullptr);
  vtkNew<vtkRemeshQuality> uq;
  uq->SetInputConnection(0, unfitted->GetOutputPort());
  uq->SetInputData(1, input);
  uq->Update();
  const double hFit = Value(qfd, "H_mean"), hRaw = Value(uq->GetOutput()->GetFieldData(), "H_mean");
  KCVT_CHECK(hFit < 0.7 * hRaw);
  KCVT_CHECK(Value(uq->GetOutput()->GetFieldData(), "Homeomorphic") == 1);

  // The same output for 1 and 2 threads.
  KCVT_CHECK(SamePoints(Remesh(input, 300, 1), Remesh(input, 300, 2)));

  // A density 9x larger on the upper half draws most seeds there.
  vtkNew<vtkDoubleArray> rho;
  rho->SetName("MyDensity");
  rho->SetNumberOfTuples(input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    rho->SetValue(i, p[2] > 0 ? 9.0 : 1.0);
  }
  vtkNew<vtkPolyData> weighted;
  weighted->ShallowCopy(input);
  weighted->GetPointData()->AddArray(rho);
  vtkNew<vtkRestrictedCVT> dens;
  dens->SetInputData(weighted);
  dens->SetNumberOfSamples(400);
  dens->SetDensityModeToPointArray();
  dens->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MyDensity");
  dens->Update();
  int upper = 0;
  for (vtkIdType i = 0; i < dens->GetOutput()->GetNumberOfPoints(); ++i)
  {
    double p[3];
    dens->GetOutput()->GetPoint(i, p);
    upper += p[2] > 0 ? 1 : 0;
  }
  // Seed density follows rho^(1/2) in 2D: 3x more per area above, i.e. 75% of the seeds.
  KCVT_CHECK(upper > 0.68 * 400 && upper < 0.82 * 400);

  // Per segment: the two hemispheres are remeshed apart, seeds by area, SegmentId kept.
  vtkNew<vtkIntArray> seg;
  seg->SetName("SegmentId");
  seg->SetNumberOfTuples(input->GetNumberOfCells());
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    double b[6];
    input->GetCellBounds(c, b);
    seg->SetValue(c, b[4] + b[5] > 0 ? 1 : 0);
  }
  vtkNew<vtkPolyData> segmented;
  segmented->ShallowCopy(input);
  segmented->GetCellData()->AddArray(seg);
  auto pieces = Remesh(segmented, 400, 2);
  KCVT_CHECK(pieces->GetNumberOfPoints() == 400);
  vtkDataArray* outSeg = pieces->GetCellData()->GetArray("SegmentId");
  vtkDataArray* perSeg = pieces->GetFieldData()->GetArray("SegmentSeeds");
  KCVT_CHECK(outSeg && outSeg->GetNumberOfTuples() == pieces->GetNumberOfPolys());
  KCVT_CHECK(perSeg && perSeg->GetNumberOfTuples() == 2 &&
    perSeg->GetTuple1(0) + perSeg->GetTuple1(1) == 400);
  KCVT_CHECK(perSeg && perSeg->GetTuple1(0) == 200);
  vtkNew<vtkRemeshQuality> pq;
  pq->SetInputData(0, pieces);
  pq->SetInputData(1, input);
  pq->Update();
  // Two open pieces (hemispheres, not stitched): two components, two boundary loops.
  KCVT_CHECK(Value(pq->GetOutput()->GetFieldData(), "Components") == 2);
  KCVT_CHECK(Value(pq->GetOutput()->GetFieldData(), "BoundaryLoops") == 2);

  // PreserveBoundary (default on): the border vertices of an open square lie on its border;
  // off (the paper's CVT), they sit inside.
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(30, 30);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  vtkNew<vtkRestrictedCVT> kept;
  kept->SetInputData(triangles->GetOutput());
  kept->SetNumberOfSamples(300);
  KCVT_CHECK(kept->GetPreserveBoundary());
  kept->Update();
  KCVT_CHECK(kept->GetOutput()->GetNumberOfPoints() == 300);
  KCVT_CHECK(BorderOffset(kept->GetOutput()) < 1e-9);
  kept->PreserveBoundaryOff();
  kept->Update();
  KCVT_CHECK(BorderOffset(kept->GetOutput()) > 0.01);

  // Errors: too few samples, a missing density array, quads.
  auto expectError = [](vtkRestrictedCVT* f, const char* text)
  {
    vtkNew<kcvttest::ErrorObserver> obs;
    obs->Observe(f);
    obs->Observe(f->GetExecutive());
    f->Update();
    KCVT_CHECK(obs->Errors.find(text) != std::string::npos);
    KCVT_CHECK(f->GetOutput()->GetNumberOfPoints() == 0);
    if (obs->Errors.find(text) == std::string::npos)
    {
      std::cerr << "expected '" << text << "' in: " << obs->Errors << "\n";
    }
  };
  vtkNew<vtkRestrictedCVT> few;
  few->SetInputData(input);
  few->SetNumberOfSamples(3);
  expectError(few, "at least 4");
  vtkNew<vtkRestrictedCVT> noLFS;
  noLFS->SetInputData(input);
  noLFS->SetDensityModeToInverseLFSSquared();
  expectError(noLFS, "run vtkLFSEstimate first");
  vtkNew<vtkRestrictedCVT> tooMany;
  tooMany->SetInputData(input);
  tooMany->SetNumberOfSamples(100000000);
  expectError(tooMany, "at most");
  vtkSmartPointer<vtkPolyData> quad = kcvttest::MakeQuad();
  vtkNew<vtkRestrictedCVT> quads;
  quads->SetInputData(quad);
  expectError(quads, "not triangles");
  return kcvttest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
