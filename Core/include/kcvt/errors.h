#ifndef KCVT_ERRORS_H
#define KCVT_ERRORS_H
//! \file errors.h
//! \brief The exceptions Core throws when a precondition (\pre) does not hold.
//!
//! Every stage reports bad input by throwing one of these; the VTK filters turn them
//! into vtkErrorMacro messages and the CLI into one line on stderr and a non-zero exit.

#include <stdexcept>
#include <string>

namespace kcvt
{

//! Base class of every error Core reports.
class Error : public std::runtime_error
{
public:
  explicit Error(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

//! The input mesh or a parameter violates a documented precondition.
class InvalidInput : public Error
{
public:
  explicit InvalidInput(const std::string& what)
    : Error(what)
  {
  }
};

//! Reading or writing a file failed.
class IOError : public Error
{
public:
  explicit IOError(const std::string& what)
    : Error(what)
  {
  }
};

//! The user's progress callback asked to stop.
class Aborted : public Error
{
public:
  Aborted()
    : Error("aborted by the caller")
  {
  }
};

} // namespace kcvt

#endif
