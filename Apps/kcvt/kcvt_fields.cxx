// kcvt lfs / curvature / segment IN -o OUT.vtp: per-point and per-cell fields, for viewing
// in ParaView.
#include "kcvt_cli.h"

#include "kcvt/names.h"
#include "vtkCurvatureDominantSegmentation.h"
#include "vtkJetFittingCurvature.h"
#include "vtkLFSEstimate.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <iostream>

namespace kcvtcli
{
int RunFieldCommand(const std::vector<std::string>& args, const std::string& which)
{
  std::vector<std::string> files;
  std::string output, png;
  int threads = 0, samples = 2000;
  double weldTolerance = 0, sourceSpacing = 0.125;
  bool addSamples = true, paper = false, json = false;
  Options o(args, which);
  while (o.Next())
  {
    if (o.Is("-h", "--help"))
    {
      if (which == "lfs")
      {
        std::cout << "usage: kcvt lfs IN -o OUT.vtp [--no-add-samples] [--threads T] "
                     "[--weld-tolerance T]\n\n"
                     "Writes IN with the point array LFS, the local feature size from the poles\n"
                     "of its Voronoi diagram. Triangles sampled coarser than their lfs get extra\n"
                     "samples first; --no-add-samples uses the vertices alone.\n";
      }
      else if (which == "curvature")
      {
        std::cout << "usage: kcvt curvature IN -o OUT.vtp [--threads T] [--weld-tolerance T]\n\n"
                     "Writes IN with the point arrays Kappa1, Kappa2, KappaMax,\n"
                     "PrincipalDirection1 and PrincipalDirection2 from jet fitting.\n";
      }
      else
      {
        std::cout << "usage: kcvt segment IN -o OUT.vtp [-n N] [--paper] [--source-spacing S] "
                     "[--png FILE] [--json] "
                     "[--threads T] [--weld-tolerance T]\n\n"
                     "Writes IN with the cell array SegmentId (curvature-dominant segments) and\n"
                     "the point array JunctionValence. -n N is the number of seeds the remesh\n"
                     "will use (default 2000): it caps the ball radius and sets the smallest\n"
                     "segment; --paper turns the cap off (slow on large flat parts) and\n"
                     "tests every face. --source-spacing S tests one face per cluster of faces\n"
                     "within S times the ball radius (default 0.125; 0 = every face).\n"
                     "--png FILE renders the segments, one colour each (needs an X display,\n"
                     "e.g. xvfb-run). --json prints the counts and timings as one JSON object.\n";
      }
      return 0;
    }
    else if (o.Is("-o", "--output"))
    {
      output = o.Value();
    }
    else if (o.Is("--threads"))
    {
      threads = o.Integer(0, 1024);
    }
    else if (o.Is("--weld-tolerance"))
    {
      weldTolerance = o.Number(0, 1);
    }
    else if (which == "lfs" && o.Is("--add-samples"))
    {
      addSamples = true; // the default; kept for older scripts
    }
    else if (which == "lfs" && o.Is("--no-add-samples"))
    {
      addSamples = false;
    }
    else if (which == "segment" && o.Is("-n", "--samples"))
    {
      samples = o.Integer(4, 100000000);
    }
    else if (which == "segment" && o.Is("--paper"))
    {
      paper = true;
    }
    else if (which == "segment" && o.Is("--source-spacing"))
    {
      sourceSpacing = o.Number(0, 1);
    }
    else if (o.Is("--json"))
    {
      json = true;
    }
    else if (which == "segment" && o.Is("--png"))
    {
      png = o.Value();
    }
    else if (o.IsPositional())
    {
      files.push_back(o.Arg());
    }
    else
    {
      o.Unknown();
    }
  }
  if (files.size() != 1 || output.empty())
  {
    throw UsageError(which + " takes one input file and -o OUT.vtp");
  }
  if (Extension(output) != ".vtp")
  {
    throw UsageError(
      which + " writes .vtp (the format that keeps point arrays), not '" + output + "'");
  }
  if (!png.empty())
  {
    CheckCanRender(png);
  }
  vtkSmartPointer<vtkPolyData> input = ReadSurface(files[0]);
  vtkSmartPointer<vtkPolyDataAlgorithm> filter;
  if (which == "lfs")
  {
    auto lfs = vtkSmartPointer<vtkLFSEstimate>::New();
    lfs->SetAddSurfaceSamples(addSamples);
    lfs->SetNumberOfThreads(threads);
    lfs->SetWeldTolerance(weldTolerance);
    filter = lfs;
  }
  else if (which == "curvature")
  {
    auto c = vtkSmartPointer<vtkJetFittingCurvature>::New();
    c->SetNumberOfThreads(threads);
    c->SetWeldTolerance(weldTolerance);
    filter = c;
  }
  else
  {
    auto s = vtkSmartPointer<vtkCurvatureDominantSegmentation>::New();
    s->SetNumberOfThreads(threads);
    s->SetWeldTolerance(weldTolerance);
    s->SetNumberOfSamples(samples);
    s->SetCapRadius(!paper);
    s->SetSourceSpacing(paper ? 0.0 : sourceSpacing);
    filter = s;
  }
  filter->SetInputData(input);
  ShowProgress(filter, which);
  filter->Update();
  const std::string err = TakeVTKError();
  if (!err.empty())
  {
    throw CliError(files[0] + ": " + err);
  }
  PrintWeldInfo(filter->GetOutput()->GetFieldData(), files[0]);
  WriteSurface(filter->GetOutput(), output);
  if (which == "segment")
  {
    vtkFieldData* fd = filter->GetOutput()->GetFieldData();
    if (!png.empty())
    {
      RenderToPNG(filter->GetOutput(),
        png,
        std::to_string(
          static_cast<int>(fd->GetArray(kcvt::names::NumberOfSegments)->GetTuple1(0))) +
          " segments");
    }
    if (json)
    {
      PrintJson(FieldValues(fd));
      return 0;
    }
    std::cout << "wrote " << output << " with "
              << fd->GetArray(kcvt::names::NumberOfSegments)->GetTuple1(0)
              << " segments (SegmentId), "
              << fd->GetArray(kcvt::names::NumberOfJunctions)->GetTuple1(0) << " junction points, "
              << fd->GetArray(kcvt::names::IncompatiblePairs)->GetTuple1(0)
              << " incompatible face pairs, in "
              << fd->GetArray(kcvt::names::SegmentationSeconds)->GetTuple1(0) << " s\n";
    return 0;
  }
  const char* array = which == "lfs" ? "LFS" : "KappaMax";
  double range[2];
  filter->GetOutput()->GetPointData()->GetArray(array)->GetRange(range);
  std::cout << "wrote " << output << " with " << array << " in [" << range[0] << ", " << range[1]
            << "]\n";
  return 0;
}
}
