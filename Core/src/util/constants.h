#ifndef KCVT_SRC_UTIL_CONSTANTS_H
#define KCVT_SRC_UTIL_CONSTANTS_H
// Mathematical constants (private to Core's .cpp files).

namespace kcvt
{
namespace detail
{

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegreesPerRadian = 180.0 / kPi;

} // namespace detail
} // namespace kcvt

#endif
