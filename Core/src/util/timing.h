#ifndef KCVT_SRC_UTIL_TIMING_H
#define KCVT_SRC_UTIL_TIMING_H
// Wall-clock timing of stages (private to Core's .cpp files).

#include <chrono>

namespace kcvt
{
namespace detail
{

using Clock = std::chrono::steady_clock;

//! Seconds elapsed since \p t0.
inline double seconds_since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

} // namespace detail
} // namespace kcvt

#endif
