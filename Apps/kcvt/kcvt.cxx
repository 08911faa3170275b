// kcvt: the KappaCVT command line (kcvt_main.cxx).
#include "kcvt_cli.h"

int main(int argc, char* argv[])
{
  kcvtcli::InstallOutputWindow();
  return kcvtcli::RunCommandLine(std::vector<std::string>(argv + 1, argv + argc));
}
