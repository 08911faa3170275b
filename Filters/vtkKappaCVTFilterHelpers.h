/**
 * @file   vtkKappaCVTFilterHelpers.h
 * @brief  Private: what every KappaCVT filter does the same way around a Core call.
 *
 * Progress and abort forwarding, single-value field-data arrays, and converting the
 * input with a uniform error message.
 */
#ifndef vtkKappaCVTFilterHelpers_h
#define vtkKappaCVTFilterHelpers_h

#include "vtkKappaCVTMeshAdapter.h"

#include "vtkAlgorithm.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"

#include "kcvt/progress.h"

#include <string>

namespace kappacvt
{
/// A Core progress callback that forwards to UpdateProgress (with the stage name as the
/// progress text) and asks Core to stop when the user aborts. The fraction is mapped to
/// [begin, end] of the filter's own progress.
inline kcvt::ProgressCallback ForwardProgress(vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0)
{
  return [algorithm, begin, end](double fraction, const std::string& stage) {
    algorithm->SetProgressText(stage.c_str());
    algorithm->UpdateProgress(begin + (end - begin) * fraction);
    return !algorithm->CheckAbort();
  };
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
}

#endif
