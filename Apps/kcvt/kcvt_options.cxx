// Argument walking shared by the kcvt subcommands.
#include "kcvt_cli.h"

#include <cmath>
#include <cstdlib>

namespace kcvtcli
{
const std::string& Options::Value()
{
  if (this->Index + 1 >= this->Args.size())
  {
    throw UsageError("option " + this->Arg() + " needs a value");
  }
  return this->Args[++this->Index];
}

double Options::Number(double lo, double hi)
{
  const std::string option = this->Arg();
  const std::string& v = this->Value();
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(x))
  {
    throw UsageError("option " + option + " needs a number, not '" + v + "'");
  }
  if (x < lo || x > hi)
  {
    throw UsageError(
      "option " + option + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return x;
}

int Options::Integer(int lo, int hi)
{
  const std::string option = this->Arg();
  const double x = this->Number(lo, hi);
  if (x != std::floor(x))
  {
    throw UsageError("option " + option + " needs a whole number");
  }
  return static_cast<int>(x);
}

void Options::Unknown() const
{
  throw UsageError("unknown option " + this->Arg() + " for " + this->Command);
}
}
