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
class vtkAlgorithm;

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

/// Walks a subcommand's arguments: options with values, flags, positional files.
class Options
{
public:
  Options(std::vector<std::string> args, std::string command)
    : Args(std::move(args))
    , Command(std::move(command))
  {
  }
  /// Advances to the next argument; false at the end.
  bool Next() { return ++this->Index < this->Args.size(); }
  const std::string& Arg() const { return this->Args[this->Index]; }
  bool Is(const char* name, const char* alias = nullptr) const
  {
    return this->Arg() == name || (alias && this->Arg() == alias);
  }
  bool IsPositional() const { return this->Arg().empty() || this->Arg()[0] != '-'; }
  /// The value after the current option (consumed).
  const std::string& Value();
  /// The value as a number in [lo, hi]; UsageError otherwise.
  double Number(double lo, double hi);
  int Integer(int lo, int hi);
  [[noreturn]] void Unknown() const;

private:
  std::vector<std::string> Args;
  std::string Command;
  std::size_t Index = static_cast<std::size_t>(-1);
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

/// Reads feature lines: the line cells of a .vtp or .vtk polydata. Throws CliError for
/// another extension, a missing or unreadable file, or no line cell.
vtkSmartPointer<vtkPolyData> ReadLines(const std::string& path);

/// Writes by extension (.vtp in binary inline mode: appended data cannot be read back on
/// Debian 12). Writes to a temporary file and renames it; throws CliError on failure.
void WriteSurface(vtkPolyData* surface, const std::string& path);

/// Routes VTK's error and warning text to kcvt's one-line messages.
void InstallOutputWindow();
/// \p text with control characters (a file's bytes quoted in a message) shown as '?', so
/// that an error stays one line.
std::string Printable(std::string text);
/// The first VTK error since the previous call, as one sentence (then cleared).
std::string TakeVTKError();
/// From now on VTK's warnings are kept, not printed ...
void CaptureVTKWarnings();
/// ... until this call returns them (first sentences, each once) and printing resumes.
std::vector<std::string> TakeVTKWarnings();

/// Throws CliError when a PLY or legacy VTK header declares more elements than the file
/// can hold, or (PLY) a list or line that VTK's reader would read past (DESIGN §17).
void CheckDeclaredSizes(const std::string& path, const std::string& ext);

/// Field-data scalars in insertion order.
std::vector<std::pair<std::string, double>> FieldValues(vtkFieldData* fd);
/// Prints "name  value" rows, names padded to one column.
void PrintTable(const std::vector<std::pair<std::string, double>>& rows);
/// Prints one JSON object {"name": value, ...}.
void PrintJson(const std::vector<std::pair<std::string, double>>& rows);

/// Prints "kcvt: info: PATH: welded N coincident points" on stderr (with the triangles the
/// weld dropped, if any) when the field data of a KappaCVT filter says it welded points
/// of PATH's surface: WeldedPoints, or with \p prefix ("Reference") its reference's; and
/// "kcvt: info: PATH: reversed N faces to orient the surface consistently" when the remesh
/// oriented an inconsistently oriented input (ReorientedFaces).
void PrintWeldInfo(vtkFieldData* fd, const std::string& path, const std::string& prefix = "");

/// Runs vtkRemeshQuality of \p result against \p reference and prints every metric, after
/// the rows of \p prefix (the repair's counts, when the reference was repaired);
/// \p featureAngle and \p weldTolerance are its FeatureAngle and WeldTolerance, and the
/// files' names (when given) head the weld's info lines.
void PrintMetrics(vtkPolyData* reference,
  vtkPolyData* result,
  bool json,
  double samplesPerFace,
  double featureAngle,
  int threads,
  double weldTolerance,
  const std::string& referencePath,
  const std::string& resultPath,
  const std::vector<std::pair<std::string, double>>& prefix);

/// Shows a progress bar on stderr (only when stderr is a terminal) for an algorithm's
/// ProgressEvent, with its progress text as the stage name.
void ShowProgress(vtkAlgorithm* algorithm, const std::string& label);

/// Throws CliError when a picture cannot be rendered here (no X display: VTK would abort).
void CheckCanRender(const std::string& png);
/// Renders the surface offscreen to a PNG: faces with NonManifold = 1 in red, others by
/// SegmentId (pastel colours) or grey, edges drawn; \p title in a corner.
void RenderToPNG(vtkPolyData* surface, const std::string& png, const std::string& title);

/// The whole command line (arguments after the program name): the exit status, with one
/// line on stderr for an error (kcvt_main.cxx).
int RunCommandLine(std::vector<std::string> args);

/// Subcommands: each returns the exit status.
int RunEval(const std::vector<std::string>& args);
int RunConvert(const std::vector<std::string>& args);
int RunRemesh(const std::vector<std::string>& args);
int RunFieldCommand(const std::vector<std::string>& args, const std::string& which);
}

#endif
