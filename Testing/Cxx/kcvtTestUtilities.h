// Small helpers for the VTK C++ tests: checks that report and count, an error observer.
#ifndef kcvtTestUtilities_h
#define kcvtTestUtilities_h

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkObject.h"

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

/// The single value of a field-data array (NaN when absent).
inline double Value(vtkFieldData* fd, const char* name)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  return a && a->GetNumberOfTuples() == 1 ? a->GetTuple1(0) : std::nan("");
}
}

#define KCVT_CHECK(cond) kcvttest::Check((cond), #cond, __LINE__)
#define KCVT_CHECK_NEAR(a, b, tol)                                                              \
  kcvttest::Check(std::fabs((a) - (b)) <= (tol),                                                \
    std::string(#a " = ") + std::to_string(a) + " vs " #b " = " + std::to_string(b), __LINE__)

#endif
