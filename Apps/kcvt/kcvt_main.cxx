// kcvt: the KappaCVT command line: help, dispatch and exit statuses (main() is in kcvt.cxx,
// so that the fuzz test runs the same code in-process).
#include "kcvt_cli.h"

#include <iostream>
#include <stdexcept>

namespace
{
const char* const kHelp = R"(usage: kcvt COMMAND [ARGS] [options]

KappaCVT: isotropic remeshing by restricted CVT on curvature-dominant segments.

commands:
  eval REFERENCE RESULT   the paper's Table 1 metrics of RESULT against REFERENCE
  remesh IN -n N -o OUT   restricted-CVT remesh into N vertices (--method uniform|lfs)
  lfs IN -o OUT.vtp       local feature size per point (point array LFS)
  curvature IN -o OUT.vtp principal curvatures per point (Kappa1, Kappa2, KappaMax, ...)
  segment IN -o OUT.vtp   curvature-dominant segments (cell array SegmentId)
  convert IN OUT          read, triangulate and write a surface (format by extension)

Run `kcvt COMMAND --help` for the options of a command.

Coincident points of an input (an STL file, an OBJ split along its texture seams) are
merged before any stage, with one info line on stderr; --weld-tolerance T merges points
closer than T times the bounding-box diagonal.

  -h, --help      this help
  --version       the version

Exit status: 0 on success, 1 when an input or output file is unusable (the message
names the file and the problem), 2 for a wrong command line.
)";
}

int kcvtcli::RunCommandLine(std::vector<std::string> args)
{
  if (args.empty() || args[0] == "-h" || args[0] == "--help")
  {
    std::cout << kHelp;
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version")
  {
    std::cout << "kcvt " KAPPACVT_VERSION "\n";
    return 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try
  {
    if (command == "eval")
    {
      return kcvtcli::RunEval(args);
    }
    if (command == "remesh")
    {
      return kcvtcli::RunRemesh(args);
    }
    if (command == "lfs" || command == "curvature" || command == "segment")
    {
      return kcvtcli::RunFieldCommand(args, command);
    }
    if (command == "convert")
    {
      return kcvtcli::RunConvert(args);
    }
    throw kcvtcli::UsageError("unknown command '" + command + "'");
  }
  catch (const kcvtcli::UsageError& e)
  {
    std::cerr << "kcvt: " << kcvtcli::Printable(e.what()) << " (see kcvt --help)\n";
    return 2;
  }
  catch (const kcvtcli::CliError& e)
  {
    std::cerr << "kcvt: error: " << kcvtcli::Printable(e.what()) << "\n";
    return 1;
  }
  catch (const std::invalid_argument&)
  {
    std::cerr << "kcvt: a numeric option has a value that is not a number (see kcvt --help)\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "kcvt: error: " << kcvtcli::Printable(e.what()) << "\n";
    return 1;
  }
}
