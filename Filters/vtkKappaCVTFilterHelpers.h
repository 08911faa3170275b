/**
 * @file   vtkKappaCVTFilterHelpers.h
 * @brief  Private: what every KappaCVT filter does the same way around a Core call.
 *
 * Progress and abort forwarding, single-value field-data arrays, and converting (and
 * welding) the input with a uniform error message.
 */
#ifndef vtkKappaCVTFilterHelpers_h
#define vtkKappaCVTFilterHelpers_h

#include "vtkKappaCVTInputMesh.h"
#include "vtkKappaCVTMeshAdapter.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include "kcvt/errors.h"
#include "kcvt/progress.h"
#include "kcvt/report.h"

#include <exception>
#include <string>
#include <vector>

namespace kappacvt
{
/// A Core progress callback that forwards to UpdateProgress (with the stage name as the
/// progress text) and asks Core to stop when the user aborts. The fraction is mapped to
/// [begin, end] of the filter's own progress.
inline kcvt::ProgressCallback ForwardProgress(vtkAlgorithm* algorithm,
  double begin = 0.0,
  double end = 1.0)
{
  return [algorithm, begin, end](double fraction, const std::string& stage)
  {
    algorithm->SetProgressText(stage.c_str());
    algorithm->UpdateProgress(begin + (end - begin) * fraction);
    return !algorithm->CheckAbort();
  };
}

/// Converts a filter's input into \p mesh, welding its coincident points when \p weld
/// (vtkKappaCVTInputMesh, DESIGN §18); on failure reports the reason with vtkErrorMacro
/// (on \p self, after \p prefix) and returns false.
inline bool ConvertInput(vtkAlgorithm* self,
  vtkPolyData* input,
  vtkKappaCVTInputMesh& mesh,
  bool weld,
  double tolerance,
  const char* prefix = "")
{
  const std::string error = mesh.Convert(input, weld, tolerance);
  if (!error.empty())
  {
    vtkErrorWithObjectMacro(self, << prefix << error);
    return false;
  }
  return true;
}

/**
 * Runs \p body (the Core call and the output assembly) the way every KappaCVT filter
 * does: a user abort (kcvt::Aborted) leaves an empty output and is not an error (VTK's
 * convention); any other exception empties the outputs and becomes one vtkErrorMacro
 * "<what>: <reason>". Returns RequestData's status.
 */
template <typename Body>
int RunCore(vtkAlgorithm* self, std::vector<vtkDataObject*> outputs, const char* what, Body&& body)
{
  try
  {
    body();
    return 1;
  }
  catch (const kcvt::Aborted&)
  {
    for (vtkDataObject* o : outputs)
    {
      o->Initialize();
    }
    return 1;
  }
  catch (const std::exception& e)
  {
    for (vtkDataObject* o : outputs)
    {
      o->Initialize();
    }
    vtkErrorWithObjectMacro(self, << what << ": " << e.what());
    return 0;
  }
}

/// A one-component double array with these values.
inline vtkSmartPointer<vtkDoubleArray> MakeDoubleArray(const char* name,
  const std::vector<double>& v)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    a->SetValue(static_cast<vtkIdType>(i), v[i]);
  }
  return a;
}

/// A one-component int array with these values.
inline vtkSmartPointer<vtkIntArray> MakeIntArray(const char* name, const std::vector<int>& v)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    a->SetValue(static_cast<vtkIdType>(i), v[i]);
  }
  return a;
}

/// The first component of every tuple.
inline std::vector<double> ToVector(vtkDataArray* a)
{
  std::vector<double> v(static_cast<std::size_t>(a->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    v[static_cast<std::size_t>(i)] = a->GetComponent(i, 0);
  }
  return v;
}

/// Adds (or replaces) a one-value double array named \p name.
inline void SetFieldValue(vtkFieldData* fd, const std::string& name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->SetNumberOfTuples(1);
  a->SetValue(0, value);
  fd->AddArray(a);
}

/// A Core report as field data: a one-value array per value, a double array per array, and
/// the messages as the string array \p messagesName when given.
inline void AddReport(vtkFieldData* fd,
  const kcvt::Report& report,
  const char* messagesName = nullptr)
{
  for (const auto& [name, value] : report.values)
  {
    SetFieldValue(fd, name, value);
  }
  for (const auto& [name, values] : report.arrays)
  {
    fd->AddArray(MakeDoubleArray(name.c_str(), values));
  }
  if (messagesName)
  {
    vtkNew<vtkStringArray> messages;
    messages->SetName(messagesName);
    for (const std::string& m : report.messages)
    {
      messages->InsertNextValue(m);
    }
    fd->AddArray(messages);
  }
}
}

#endif
