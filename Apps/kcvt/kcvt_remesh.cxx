// kcvt remesh IN -n N -o OUT: restricted-CVT remeshing, then the Table 1 metrics.
#include "kcvt_cli.h"

#include "vtkLFSEstimate.h"
#include "vtkRestrictedCVT.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <iostream>

namespace kcvtcli
{
namespace
{
const char* const kRemeshHelp = R"(usage: kcvt remesh IN -n N -o OUT [options]

Remeshes the surface IN into about N vertices by a centroidal Voronoi tessellation
restricted to it, writes OUT and prints the Table 1 metrics of OUT against IN.

  -n, --samples N     number of seeds = output vertices (required, >= 4)
  -o, --output OUT    output file, format by extension (.vtp .ply .obj .off .stl)
  --method M          uniform (density 1, the default) or lfs (density 1/lfs^2 from the
                      poles of IN)
  --lloyd K           Lloyd iterations (default 5)
  --lbfgs K           L-BFGS iterations (default 30)
  --no-project        keep the seeds as vertices instead of projecting them onto IN
  --repair            add seeds where a restricted Voronoi cell is not a disk
  --seed S            random seed of the initial sampling (default 1)
  --threads T         threads (default 0 = all cores); the result does not depend on it
  --json              print the metrics as one JSON object
  --quiet             no progress bar and no metrics
  -h, --help          this help

The result is the raw restricted Delaunay triangulation: where the seeds are too sparse
for the surface's thin parts it has non-manifold faces (the metric `errors`).
)";
}

int RunRemesh(const std::vector<std::string>& args)
{
  std::vector<std::string> files;
  std::string output, method = "uniform";
  int samples = 0, lloyd = 5, lbfgs = 30, seed = 1, threads = 0;
  bool project = true, repair = false, json = false, quiet = false;
  Options o(args, "remesh");
  while (o.Next())
  {
    if (o.Is("-h", "--help"))
    {
      std::cout << kRemeshHelp;
      return 0;
    }
    else if (o.Is("-n", "--samples"))
    {
      samples = o.Integer(4, 100000000);
    }
    else if (o.Is("-o", "--output"))
    {
      output = o.Value();
    }
    else if (o.Is("--method"))
    {
      method = o.Value();
      if (method != "uniform" && method != "lfs")
      {
        throw UsageError("--method must be uniform or lfs, not '" + method + "'");
      }
    }
    else if (o.Is("--lloyd"))
    {
      lloyd = o.Integer(0, 10000);
    }
    else if (o.Is("--lbfgs"))
    {
      lbfgs = o.Integer(0, 10000);
    }
    else if (o.Is("--seed"))
    {
      seed = o.Integer(0, 2147483647);
    }
    else if (o.Is("--threads"))
    {
      threads = o.Integer(0, 1024);
    }
    else if (o.Is("--no-project"))
    {
      project = false;
    }
    else if (o.Is("--repair"))
    {
      repair = true;
    }
    else if (o.Is("--json"))
    {
      json = true;
    }
    else if (o.Is("--quiet"))
    {
      quiet = true;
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
  if (files.size() != 1)
  {
    throw UsageError("remesh takes one input file");
  }
  if (samples == 0)
  {
    throw UsageError("remesh needs -n N, the number of output vertices");
  }
  if (output.empty())
  {
    throw UsageError("remesh needs -o OUT, the output file");
  }
  vtkSmartPointer<vtkPolyData> input = ReadSurface(files[0]);

  vtkNew<vtkLFSEstimate> lfs;
  vtkNew<vtkRestrictedCVT> cvt;
  if (method == "lfs")
  {
    lfs->SetInputData(input);
    lfs->SetNumberOfThreads(threads);
    cvt->SetInputConnection(lfs->GetOutputPort());
    cvt->SetDensityModeToInverseLFSSquared();
    if (!quiet)
    {
      ShowProgress(lfs, "lfs");
    }
  }
  else
  {
    cvt->SetInputData(input);
    cvt->SetDensityModeToUniform();
  }
  cvt->SetNumberOfSamples(samples);
  cvt->SetLloydIterations(lloyd);
  cvt->SetLBFGSIterations(lbfgs);
  cvt->SetProjectToSurface(project);
  cvt->SetRepairTopology(repair);
  cvt->SetRandomSeed(seed);
  cvt->SetNumberOfThreads(threads);
  cvt->SetPerSegment(false);
  if (!quiet)
  {
    ShowProgress(cvt, "cvt");
  }
  cvt->Update();
  const std::string err = TakeVTKError();
  if (!err.empty())
  {
    throw CliError(files[0] + ": " + err);
  }
  vtkPolyData* result = cvt->GetOutput();
  WriteSurface(result, output);
  if (!quiet)
  {
    vtkFieldData* fd = result->GetFieldData();
    std::cerr << "wrote " << output << ": " << result->GetNumberOfPoints() << " vertices, "
              << result->GetNumberOfPolys() << " triangles in "
              << fd->GetArray("TotalSeconds")->GetTuple1(0) << " s ("
              << fd->GetArray("TBPViolations")->GetTuple1(0)
              << " restricted cells are not disks)\n";
    PrintMetrics(input, result, json, 10, threads);
  }
  return 0;
}
}
