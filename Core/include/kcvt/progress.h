#ifndef KCVT_PROGRESS_H
#define KCVT_PROGRESS_H
//! \file progress.h
//! \brief The progress/abort callback that travels in every stage's Params.

#include "kcvt/errors.h"

#include <functional>
#include <string>

namespace kcvt
{

//! Called with a fraction in [0,1] of the current stage and a short stage name.
//! Return false to ask the algorithm to stop: it then throws kcvt::Aborted.
using ProgressCallback = std::function<bool(double fraction, const std::string& stage)>;

//! Calls \p cb if set and throws Aborted when it returns false.
inline void report_progress(const ProgressCallback& cb, double fraction, const std::string& stage)
{
  if (cb && !cb(fraction, stage))
  {
    throw Aborted();
  }
}

//! A callback for one step of a longer run: the step's fraction f in [0,1] is reported as
//! begin + (end - begin) * f of \p progress (empty when \p progress is).
inline ProgressCallback sub_progress(const ProgressCallback& progress, double begin, double end)
{
  if (!progress)
  {
    return {};
  }
  return [progress, begin, end](double fraction, const std::string& stage)
  { return progress(begin + (end - begin) * fraction, stage); };
}

} // namespace kcvt

#endif
