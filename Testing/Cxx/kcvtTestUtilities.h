// Small helpers for the VTK C++ tests: checks that report and count, an error observer.
#ifndef kcvtTestUtilities_h
#define kcvtTestUtilities_h

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "kcvt/mesh.h"

#include <cmath>
#include <iostream>
#include <string>

namespace kcvttest
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline void Check(bool ok, const std::string& what, int line)
{
  if (!ok)
  {
    std::cerr << "FAILED (line " << line << "): " << what << "\n";
    ++Failures();
  }
}

/// Collects the error and warning events of the objects it observes.
class ErrorObserver : public vtkCommand
{
public:
  static ErrorObserver* New() { return new ErrorObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings) +=
      std::string(static_cast<const char*>(data)) + "\n";
  }
  void Observe(vtkObject* o)
  {
    o->AddObserver(vtkCommand::ErrorEvent, this);
    o->AddObserver(vtkCommand::WarningEvent, this);
  }
  std::string Errors, Warnings;
};

/// A Core mesh (e.g. a generated shape) as vtkPolyData.
inline vtkSmartPointer<vtkPolyData> ToPolyData(const kcvt::TriangleMesh& m)
{
  vtkNew<vtkPoints> points;
  for (const kcvt::Vec3& p : m.points)
  {
    points->InsertNextPoint(p.x, p.y, p.z);
  }
  vtkNew<vtkCellArray> polys;
  for (const kcvt::Triangle& t : m.triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

/// One unit square as a single quad cell: the non-triangle input every filter must reject.
inline vtkSmartPointer<vtkPolyData> MakeQuad()
{
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 4; ++i)
  {
    points->InsertNextPoint(i % 2, i / 2, 0);
  }
  vtkNew<vtkCellArray> cells;
  const vtkIdType ids[4] = { 0, 1, 3, 2 };
  cells->InsertNextCell(4, ids);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(cells);
  return pd;
}

/// The single value of a field-data array (NaN when absent).
inline double Value(vtkFieldData* fd, const char* name)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  return a && a->GetNumberOfTuples() == 1 ? a->GetTuple1(0) : std::nan("");
}
}

#define KCVT_CHECK(cond) kcvttest::Check((cond), #cond, __LINE__)
#define KCVT_CHECK_NEAR(a, b, tol)                                                                 \
  kcvttest::Check(std::fabs((a) - (b)) <= (tol),                                                   \
    std::string(#a " = ") + std::to_string(a) + " vs " #b " = " + std::to_string(b),               \
    __LINE__)

#endif
