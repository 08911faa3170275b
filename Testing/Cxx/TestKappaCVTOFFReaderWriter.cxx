// vtkKappaCVTOFFReader / vtkKappaCVTOFFWriter: exact round trip, triangulation warning, errors.
#include "kcvtTestUtilities.h"
#include "vtkKappaCVTOFFReader.h"
#include "vtkKappaCVTOFFWriter.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <cstdio>
#include <fstream>

int main(int argc, char* argv[])
{
  const std::string dir = argc > 1 ? argv[1] : ".";
  const std::string path = dir + "/TestOFF.off";
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(12);
  sphere->SetPhiResolution(9);
  sphere->Update();
  vtkPolyData* in = sphere->GetOutput();

  vtkNew<vtkKappaCVTOFFWriter> writer;
  writer->SetInputData(in);
  writer->SetFileName(path.c_str());
  KCVT_CHECK(writer->Write() == 1);

  vtkNew<vtkKappaCVTOFFReader> reader;
  KCVT_CHECK(reader->CanReadFile(path.c_str()) == 1);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  KCVT_CHECK(out->GetNumberOfPoints() == in->GetNumberOfPoints());
  KCVT_CHECK(out->GetNumberOfPolys() == in->GetNumberOfPolys());
  double maxDiff = 0;
  for (vtkIdType i = 0; i < in->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    in->GetPoint(i, a);
    out->GetPoint(i, b);
    for (int k = 0; k < 3; ++k)
    {
      maxDiff = std::max(maxDiff, std::fabs(a[k] - b[k]));
    }
  }
  // Sphere source points are float: written with 17 digits they come back exactly.
  KCVT_CHECK(maxDiff == 0);

  // A quad is triangulated with a warning.
  const std::string quadPath = dir + "/TestOFFQuad.off";
  {
    std::ofstream f(quadPath);
    f << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  }
  vtkNew<vtkKappaCVTOFFReader> quad;
  vtkNew<kcvttest::ErrorObserver> qobs;
  qobs->Observe(quad);
  quad->SetFileName(quadPath.c_str());
  quad->Update();
  KCVT_CHECK(quad->GetOutput()->GetNumberOfPolys() == 2);
  KCVT_CHECK(qobs->Warnings.find("triangulated") != std::string::npos);

  // A missing file is an error naming the file.
  vtkNew<vtkKappaCVTOFFReader> missing;
  vtkNew<kcvttest::ErrorObserver> obs;
  obs->Observe(missing);
  obs->Observe(missing->GetExecutive());
  missing->SetFileName((dir + "/does-not-exist.off").c_str());
  missing->Update();
  KCVT_CHECK(obs->Errors.find("does-not-exist.off") != std::string::npos);
  KCVT_CHECK(missing->GetOutput()->GetNumberOfPoints() == 0);

  std::remove(path.c_str());
  std::remove(quadPath.c_str());
  return kcvttest::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
