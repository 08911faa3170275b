// A one-line progress bar on stderr, driven by VTK's ProgressEvent.
#include "kcvt_cli.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"

#include <cstdio>
#include <string>
#include <unistd.h>

namespace kcvtcli
{
namespace
{
struct BarState
{
  std::string Label;
  int LastPercent = -1;
};

void OnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* state = static_cast<BarState*>(clientData);
  auto* algorithm = static_cast<vtkAlgorithm*>(caller);
  const double fraction = *static_cast<double*>(callData);
  const int percent = static_cast<int>(fraction * 100.0 + 0.5);
  if (percent == state->LastPercent && percent != 100)
  {
    return;
  }
  state->LastPercent = percent;
  const int width = 30, filled = percent * width / 100;
  const char* stage = algorithm->GetProgressText() ? algorithm->GetProgressText() : "";
  std::fprintf(stderr,
    "\r%-10s [%.*s%*s] %3d%% %-28.28s",
    state->Label.c_str(),
    filled,
    "##############################",
    width - filled,
    "",
    percent,
    stage);
  if (percent >= 100)
  {
    std::fputc('\n', stderr);
  }
  std::fflush(stderr);
}
}

void ShowProgress(vtkAlgorithm* algorithm, const std::string& label)
{
  if (!::isatty(STDERR_FILENO))
  {
    return;
  }
  // One state per observed algorithm, alive for the process (a handful at most).
  auto* state = new BarState{ label, -1 };
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(OnProgress);
  cb->SetClientData(state);
  algorithm->AddObserver(vtkCommand::ProgressEvent, cb);
}
}
