// kcvt convert IN OUT: read any supported surface, triangulate, write by extension.
#include "kcvt_cli.h"

#include "vtkPolyData.h"

#include <iostream>

namespace kcvtcli
{
int RunConvert(const std::vector<std::string>& args)
{
  std::vector<std::string> files;
  for (const std::string& a : args)
  {
    if (a == "-h" || a == "--help")
    {
      std::cout << "usage: kcvt convert IN OUT\n\n"
                   "Reads IN, triangulates its polygons, drops lines and vertices (with a\n"
                   "warning) and writes OUT, the format chosen by its extension.\n"
                   "Reads: "
                << kReadExtensions << "\nWrites: " << kWriteExtensions
                << " (.vtp in binary inline mode)\n";
      return 0;
    }
    if (!a.empty() && a[0] == '-')
    {
      throw UsageError("unknown option " + a + " for convert");
    }
    files.push_back(a);
  }
  if (files.size() != 2)
  {
    throw UsageError("convert takes two files: IN OUT");
  }
  vtkSmartPointer<vtkPolyData> surface = ReadSurface(files[0]);
  WriteSurface(surface, files[1]);
  std::cout << "wrote " << files[1] << " (" << surface->GetNumberOfPoints() << " points, "
            << surface->GetNumberOfPolys() << " triangles)\n";
  return 0;
}
}
