// Shared pieces of the kcvt command: errors, argument helpers, I/O, reports.
#ifndef kcvt_cli_h
#define kcvt_cli_h

#include "vtkSmartPointer.h"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

class vtkPolyData;
class vtkFieldData;

namespace kcvtcli
{
/// A user-facing error: printed as one line "kcvt: error: <what>", exit status 1.
struct CliError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Wrong command line: printed with a hint to --help, exit status 2.
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Extensions kcvt reads and writes.
extern const char* const kReadExtensions;
extern const char* const kWriteExtensions;

/// Lowercase extension with the dot (".vtp"), or "" when none.
std::string Extension(const std::string& path);

/**
 * Reads a surface. Polygons are triangulated and lines/vertices dropped, each with a
 * warning on stderr. Throws CliError naming the file for a missing or unreadable file, an
 * unknown extension, no triangles or NaN/Inf coordinates.
 */
vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path);

/// Writes by extension (.vtp in binary inline mode: appended data cannot be read back on
/// Debian 12). Writes to a temporary file and renames it; throws CliError on failure.
void WriteSurface(vtkPolyData* surface, const std::string& path);

/// Routes VTK's error and warning text to kcvt's one-line messages.
void InstallOutputWindow();
/// The last VTK error text since the previous call (then cleared).
std::string TakeVTKError();

/// Field-data scalars in insertion order.
std::vector<std::pair<std::string, double>> FieldValues(vtkFieldData* fd);
/// Prints "name  value" rows, names padded to one column.
void PrintTable(const std::vector<std::pair<std::string, double>>& rows);
/// Prints one JSON object {"name": value, ...}.
void PrintJson(const std::vector<std::pair<std::string, double>>& rows);

/// Subcommands: each returns the exit status.
int RunEval(const std::vector<std::string>& args);
int RunConvert(const std::vector<std::string>& args);
}

#endif
