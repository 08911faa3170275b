// Printing field-data metrics as a table or as JSON.
#include "kcvt_cli.h"

#include "kcvt/names.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"

#include <cmath>
#include <cstdio>
#include <iostream>

namespace kcvtcli
{
std::vector<std::pair<std::string, double>> FieldValues(vtkFieldData* fd)
{
  std::vector<std::pair<std::string, double>> rows;
  for (int i = 0; fd && i < fd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = fd->GetArray(i);
    if (a && a->GetName() && a->GetNumberOfTuples() == 1 && a->GetNumberOfComponents() == 1)
    {
      rows.emplace_back(a->GetName(), a->GetTuple1(0));
    }
  }
  return rows;
}

void PrintWeldInfo(vtkFieldData* fd, const std::string& path, const std::string& prefix)
{
  vtkDataArray* welded = fd->GetArray((prefix + kcvt::names::WeldedPoints).c_str());
  vtkDataArray* dropped = fd->GetArray((prefix + kcvt::names::WeldDroppedFaces).c_str());
  const auto n = static_cast<long long>(welded ? welded->GetTuple1(0) : 0);
  const auto m = static_cast<long long>(dropped ? dropped->GetTuple1(0) : 0);
  if (n > 0)
  {
    std::cerr << "kcvt: info: " << path << ": welded " << n << " coincident points";
    if (m > 0)
    {
      std::cerr << " (dropped " << m << " triangles that lost a corner)";
    }
    std::cerr << "\n";
  }
  vtkDataArray* reversed = fd->GetArray((prefix + kcvt::names::ReorientedFaces).c_str());
  const auto r = static_cast<long long>(reversed ? reversed->GetTuple1(0) : 0);
  if (r > 0)
  {
    std::cerr << "kcvt: info: " << path << ": reversed " << r
              << " faces to orient the surface consistently\n";
  }
}

namespace
{
std::string Format(double v)
{
  char buf[64];
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15)
  {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  }
  else
  {
    std::snprintf(buf, sizeof buf, "%.6g", v);
  }
  return buf;
}
}

void PrintTable(const std::vector<std::pair<std::string, double>>& rows)
{
  std::size_t width = 0;
  for (const auto& r : rows)
  {
    width = std::max(width, r.first.size());
  }
  for (const auto& r : rows)
  {
    std::cout << r.first << std::string(width + 2 - r.first.size(), ' ') << Format(r.second)
              << "\n";
  }
}

void PrintJson(const std::vector<std::pair<std::string, double>>& rows)
{
  std::cout << "{";
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    const double v = rows[i].second;
    std::cout << (i ? ", " : "") << "\"" << rows[i].first << "\": ";
    if (std::isfinite(v))
    {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      std::cout << buf;
    }
    else
    {
      std::cout << "null";
    }
  }
  std::cout << "}\n";
}
}
