// VTK's error and warning text turned into kcvt's one-line messages (DESIGN §17).
#include "kcvt_cli.h"

#include "vtkLogger.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"

#include <algorithm>
#include <cctype>
#include <iostream>

namespace kcvtcli
{
namespace
{
/// Keeps the first error and, while a reader runs, the warnings; prints other warnings as
/// "kcvt: warning: ...".
class CliOutputWindow : public vtkOutputWindow
{
public:
  static CliOutputWindow* New();
  vtkTypeMacro(CliOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override { std::cerr << text; }
  // The first error is the cause; the executive's "returned failure for request" only
  // echoes a failure that its algorithm has already explained (or not: then it is kept).
  void DisplayErrorText(const char* text) override
  {
    const std::string raw = text ? text : "";
    if (raw.find("returned failure for request") != std::string::npos)
    {
      if (this->EchoedFailure.empty())
      {
        this->EchoedFailure = EchoOf(raw);
      }
      return;
    }
    if (this->LastError.empty())
    {
      this->LastError = FirstSentence(raw);
    }
  }
  void DisplayWarningText(const char* text) override
  {
    const std::string message = FirstSentence(text ? text : "");
    if (this->Capturing)
    {
      if (this->Warnings.size() < 100 &&
        std::find(this->Warnings.begin(), this->Warnings.end(), message) == this->Warnings.end())
      {
        this->Warnings.push_back(message);
      }
      return;
    }
    std::cerr << "kcvt: warning: " << message << "\n";
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayDebugText(const char*) override {}

  std::string LastError, EchoedFailure;
  bool Capturing = false;
  std::vector<std::string> Warnings;

  /// VTK's messages are "ERROR: In file, line N\nclass (0x..): message\n\n" (or "Generic
  /// Warning: In file, line N\nmessage"): the message's first sentence, on one line, without
  /// the object's address.
  static std::string FirstSentence(std::string s)
  {
    if (s.find(": In ") != std::string::npos && s.find('\n') != std::string::npos &&
      s.find(": In ") < s.find('\n'))
    {
      s = s.substr(s.find('\n') + 1);
    }
    const auto address = s.find(" (0x");
    const auto colon = s.find("): ");
    if (address != std::string::npos && colon != std::string::npos && address < colon)
    {
      s = s.substr(colon + 3);
    }
    std::replace(s.begin(), s.end(), '\n', ' ');
    std::replace(s.begin(), s.end(), '\t', ' ');
    const auto stop = s.find(". ");
    if (stop != std::string::npos)
    {
      s = s.substr(0, stop);
    }
    while (!s.empty() && (std::isspace(static_cast<unsigned char>(s.back())) || s.back() == '.'))
    {
      s.pop_back();
    }
    s.erase(0, std::min(s.size(), s.find_first_not_of(' ')));
    return s.size() > 300 ? s.substr(0, 300) + "..." : s;
  }
  /// "Algorithm vtkPLYReader (0x..) returned failure for request: vtkInformation (0x..) ..."
  /// becomes "vtkPLYReader failed".
  static std::string EchoOf(const std::string& raw)
  {
    const auto at = raw.find("Algorithm ");
    if (at == std::string::npos)
    {
      return "the VTK pipeline failed";
    }
    const auto name = raw.substr(at + 10, raw.find_first_of(" (", at + 10) - at - 10);
    return name + " failed";
  }
};
vtkStandardNewMacro(CliOutputWindow);

CliOutputWindow* Window()
{
  static vtkSmartPointer<CliOutputWindow> window = vtkSmartPointer<CliOutputWindow>::New();
  return window;
}
}

std::string Printable(std::string text)
{
  for (char& c : text)
  {
    const auto u = static_cast<unsigned char>(c);
    c = u < 0x20 || u == 0x7f ? '?' : c;
  }
  return text;
}

void InstallOutputWindow()
{
  // VTK also logs every error to stderr through vtkLogger: kcvt prints its own one line.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkOutputWindow::SetInstance(Window());
}

std::string TakeVTKError()
{
  std::string e;
  std::swap(e, Window()->LastError);
  if (e.empty())
  {
    // A failure nobody explained: better the echo than nothing.
    std::swap(e, Window()->EchoedFailure);
  }
  Window()->EchoedFailure.clear();
  return e;
}

void CaptureVTKWarnings()
{
  Window()->Capturing = true;
  Window()->Warnings.clear();
}

std::vector<std::string> TakeVTKWarnings()
{
  Window()->Capturing = false;
  std::vector<std::string> w;
  std::swap(w, Window()->Warnings);
  return w;
}
}
