// vtkRemeshQuality: field-data values on shapes with known answers, bad input.
#include "kcvtTestUtilities.h"
#include "vtkRemeshQuality.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include "kcvt/primitives.h"

#include <cmath>

namespace
{
vtkSmartPointer<vtkPolyData> Sphere(int resolution)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(1.0);
  s->SetThetaResolution(resolution);
  s->SetPhiResolution(resolution);
  s->Update();
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(s->GetOutput());
  return out;
}
}

/// max over triangles of 1 - sqrt(1 - R^2), R the circumradius (vertices on the unit sphere).
double InscribedDistanceBound(vtkPolyData* pd)
{
  double worst = 0;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    pd->GetCellPoints(c, n, ids);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      pd->GetPoint(ids[k], p[k]);
    }
    double e[3], cr[3], u[3], v[3];
    for (int k = 0; k < 3; ++k)
    {
      const double* a = p[k];
      const double* b = p[(k + 1) % 3];
      e[k] = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
        (a[2] - b[2]) * (a[2] - b[2]));
      u[k] = p[1][k] - p[0][k];
      v[k] = p[2][k] - p[0][k];
    }
    cr[0] = u[1] * v[2] - u[2] * v[1];
    cr[1] = u[2] * v[0] - u[0] * v[2];
    cr[2] = u[0] * v[1] - u[1] * v[0];
    const double area2 = std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
    const double R = e[0] * e[1] * e[2] / (2 * area2);
    worst = std::max(worst, 1 - std::sqrt(std::max(0.0, 1 - R * R)));
  }
  return worst;
}
int TestRemeshQuality(int, char*[]);
int TestRemeshQuality(int, char*[])
{
  using kcvttest::Value;
  // A coarse sphere against a fine one: same topology, small positive distance.
  auto coarse = Sphere(16);
  auto fine = Sphere(64);
  const int inputArrays = coarse->GetCellData()->GetNumberOfArrays();
  vtkNew<vtkRemeshQuality> q;
  q->SetInputData(0, coarse);
  q->SetReferenceData(fine);
  q->Update();
  vtkPolyData* out = q->GetOutput();
  vtkFieldData* fd = out->GetFieldData();
  KCVT_CHECK(Value(fd, "errors") == 0);
  KCVT_CHECK(Value(fd, "Homeomorphic") == 1);
  KCVT_CHECK(Value(fd, "EulerCharacteristic") == 2);
  KCVT_CHECK(Value(fd, "ReferenceEulerCharacteristic") == 2);
  KCVT_CHECK(Value(fd, "Faces") == coarse->GetNumberOfPolys());
  KCVT_CHECK(Value(fd, "ReferenceFaces") == fine->GetNumberOfPolys());
  // The coarse polyhedron is inscribed in the unit sphere and the fine one too: a point of
  // S is at most 1 - sqrt(1 - R^2) from W, R the largest circumradius of W's triangles.
  const double hmax = Value(fd, "H_max");
  const double bound = InscribedDistanceBound(coarse) / Value(fd, "ReferenceDiagonal");
  KCVT_CHECK(Value(fd, "H_mean") > 0);
  KCVT_CHECK(Value(fd, "H_mean") < Value(fd, "H_RMS") + 1e-15);
  KCVT_CHECK(Value(fd, "H_RMS") <= hmax);
  KCVT_CHECK(hmax <= bound);
  KCVT_CHECK(hmax > 0.25 * bound); // the largest faces do leave a gap of that order
  KCVT_CHECK(Value(fd, "Q_min") > 0 && Value(fd, "Q_min") <= Value(fd, "Q_ave"));
  KCVT_CHECK(Value(fd, "Q_ave") <= 1);
  KCVT_CHECK(Value(fd, "theta_min") <= Value(fd, "theta_min_ave"));
  KCVT_CHECK(out->GetCellData()->GetArray("Quality") != nullptr);
  KCVT_CHECK(out->GetCellData()->GetArray("MinAngle") != nullptr);
  KCVT_CHECK(out->GetCellData()->GetArray("NonManifold") != nullptr);
  KCVT_CHECK(out->GetNumberOfPolys() == coarse->GetNumberOfPolys());
  // The inputs are never modified.
  KCVT_CHECK(coarse->GetCellData()->GetNumberOfArrays() == inputArrays);
  KCVT_CHECK(coarse->GetFieldData()->GetNumberOfArrays() == 0);

  // A surface against itself: distance exactly 0.
  vtkNew<vtkRemeshQuality> same;
  same->SetInputData(0, coarse);
  same->SetInputData(1, coarse);
  same->Update();
  KCVT_CHECK(Value(same->GetOutput()->GetFieldData(), "H_max") < 1e-12);

  // Feature distance: the unit cube's 12 edges against the cube shrunk by 0.9 about its
  // centre. Along an edge the distance is 0.05 sqrt(2), at the corners 0.05 sqrt(3): over
  // the diagonal sqrt(3), the max is 0.05.
  auto cube = kcvttest::ToPolyData(kcvt::make_box(1, 1, 1, 0.5));
  kcvt::TriangleMesh small = kcvt::make_box(0.9, 0.9, 0.9, 0.45);
  for (kcvt::Vec3& x : small.points)
  {
    x += kcvt::Vec3{ 0.05, 0.05, 0.05 };
  }
  vtkNew<vtkRemeshQuality> feat;
  feat->SetInputData(0, kcvttest::ToPolyData(small));
  feat->SetReferenceData(cube);
  KCVT_CHECK(feat->GetFeatureAngle() == 40);
  feat->Update();
  vtkFieldData* ffd = feat->GetOutput()->GetFieldData();
  KCVT_CHECK(Value(ffd, "FeatureEdges") == 24);
  // (ToPolyData stores float points: 1e-7 relative.)
  KCVT_CHECK(std::fabs(Value(ffd, "FeatureDistance_max") - 0.05) < 1e-7);
  KCVT_CHECK(Value(ffd, "FeatureDistance_mean") > 0.05 * std::sqrt(2.0 / 3.0) - 1e-7);
  KCVT_CHECK(Value(ffd, "FeatureDistance_mean") < 0.05);
  // No sharp edge in the reference (a sphere), or the angle 0: both 0.
  KCVT_CHECK(Value(fd, "FeatureEdges") == 0 && Value(fd, "FeatureDistance_max") == 0);
  feat->SetFeatureAngle(0);
  feat->Update();
  KCVT_CHECK(Value(feat->GetOutput()->GetFieldData(), "FeatureEdges") == 0);
  KCVT_CHECK(Value(feat->GetOutput()->GetFieldData(), "FeatureDistance_mean") == 0);

  // A bow tie (two triangles sharing one vertex): both faces are errors.
  vtkNew<vtkPolyData> bowtie;
  vtkNew<vtkPoints> pts;
  const double p[5][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { -1, 0, 0 }, { -1, -1, 0 } };
  for (const auto& x : p)
  {
    pts->InsertNextPoint(x);
  }
  vtkNew<vtkCellArray> tris;
  const vtkIdType t0[3] = { 0, 1, 2 }, t1[3] = { 0, 3, 4 };
  tris->InsertNextCell(3, t0);
  tris->InsertNextCell(3, t1);
  bowtie->SetPoints(pts);
  bowtie->SetPolys(tris);
  vtkNew<vtkRemeshQuality> bt;
  bt->SetInputData(0, bowtie);
  bt->SetInputData(1, bowtie);
  bt->Update();
  vtkFieldData* bfd = bt->GetOutput()->GetFieldData();
  KCVT_CHECK(Value(bfd, "errors") == 2);
  KCVT_CHECK(Value(bfd, "NonManifoldVertices") == 1);
  KCVT_CHECK(Value(bfd, "Homeomorphic") == 0);
  vtkDataArray* flags = bt->GetOutput()->GetCellData()->GetArray("NonManifold");
  KCVT_CHECK(flags && flags->GetTuple1(0) == 1 && flags->GetTuple1(1) == 1);

  // A quad is not accepted: a clear error, empty output.
  vtkSmartPointer<vtkPolyData> quad = kcvttest::MakeQuad();
  vtkNew<vtkRemeshQuality> bad;
  vtkNew<kcvttest::ErrorObserver> obs;
  obs->Observe(bad);
  obs->Observe(bad->GetExecutive());
  bad->SetInputData(0, quad);
  bad->SetInputData(1, fine);
  bad->Update();
  KCVT_CHECK(obs->Errors.find("not triangles") != std::string::npos);
  KCVT_CHECK(bad->GetOutput()->GetNumberOfPoints() == 0);

  return kcvttest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

int main(int argc, char* argv[])
{
  return TestRemeshQuality(argc, argv);
}
