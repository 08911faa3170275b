// kcvt remesh IN -n N -o OUT: restricted-CVT remeshing, then the Table 1 metrics.
#include "kcvt_cli.h"

#include "kcvt/names.h"
#include "vtkKappaCVTRemesher.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <iostream>

namespace kcvtcli
{
namespace
{
const char* const kRemeshHelp = R"(usage: kcvt remesh IN -n N -o OUT [options]

Remeshes the surface IN into about N vertices by a centroidal Voronoi tessellation
restricted to it, writes OUT and prints the Table 1 metrics of OUT against IN (unless
--no-eval).

The default method, kcvt, first cuts IN into curvature-dominant segments (where flat
sheets pass close to each other), remeshes each segment with its share of the seeds
(density sqrt(kappa) measured on the whole surface) and stitches them back into one
manifold: it stays homeomorphic to IN with far fewer samples than a plain CVT.

  -n, --samples N     number of seeds = output vertices (required, >= 4)
  -o, --output OUT    output file, format by extension (.vtp .vtk .ply .obj .off .stl)
  --method M          kcvt (the default), uniform (one CVT, density 1) or lfs (one CVT,
                      density 1/lfs^2 from the poles of IN): the paper's baselines
  --lloyd K           Lloyd iterations (default 5)
  --lbfgs K           L-BFGS iterations (default 30)
  --no-project        keep the seeds as vertices instead of projecting them onto IN
  --no-fit            keep the vertices where the CVT (and the stitcher) put them, instead
                      of offsetting them along their normals so that the triangles
                      straddle IN (about half the distance to IN on smooth parts)
  --no-preserve-boundary
                      let the seeds of the cells along IN's border loops sit inside (the
                      paper's CVT) instead of on the loops: OUT's border then stops short of
                      IN's
  --feature-angle A   kcvt: keep IN's sharp creases, the edges whose faces' normals differ
                      by more than A degrees (default 40): OUT has a vertex on every corner
                      and edges along the creases (corners and creases closer than half a
                      spacing keep one); 0 rounds them off as the paper does
  --no-features       the same as --feature-angle 0
  --features FILE     kcvt: keep these creases too: the line cells of a .vtp or .vtk file
                      whose points are vertices of IN (ParaView's Feature Edges of IN); with
                      --no-features only these
  --repair            repair IN first (CGAL: degenerate faces, non-manifold edges and
                      vertices cut apart, coincident borders stitched, components
                      oriented); the Repair... counts are printed and OUT is measured
                      against the repaired IN. Without it a non-manifold IN is refused
  --assembly A        kcvt: dual (the default: the dual of the segments' Voronoi
                      partition, seeds inserted until it has the closed-ball property,
                      which makes OUT homeomorphic to IN) or stitch (the paper's: each
                      segment's remesh stitched to its neighbours)
  --fixed-count       kcvt: keep exactly N seeds (the paper) instead of adding seeds where
                      the topology needs them
  --no-relax          kcvt: keep the paper's stitches (no relaxation of the stitch vertices)
  --strict            exit with status 3 when the result is not homeomorphic to IN (it is
                      still written; a warning names what differs either way)
  --source-spacing S  kcvt: the segmentation tests one face per cluster of faces within S
                      times the ball radius r_A (default 0.125; 0 tests every face, as the
                      paper: the same meaning, slower on fine inputs at small N)
  --paper             kcvt: the paper as published: fixed count, sweep merging, no radius
                      cap, every face tested, greedy zipping, no stitch clean-up, no fit and border seeds
                      free (overrides the options above)
  --png FILE          render the result to FILE (faces touching a non-manifold edge or
                      vertex in red, kcvt segments in colours); needs an X display (e.g.
                      run under xvfb-run)
  --weld-tolerance T  merge the points of IN closer than T times its bounding-box diagonal
                      (default 0: points with equal coordinates, as in an STL file or an
                      OBJ split along its texture seams); says how many on stderr
  --seed S            random seed of the initial sampling (default 1)
  --threads T         threads (default 0 = all cores); the result does not depend on it
  --no-eval           do not measure OUT against IN: no H_*, Q_*, theta_*, errors lines and
                      no Quality, MinAngle, NonManifold arrays (--png shows no face in red).
                      The stage timings and counters and the remesher's own topology check
                      (Homeomorphic, the warning, --strict) stay; OUT is the same
  --json              print the metrics as one JSON object
  --quiet             no progress bar and no metrics
  -h, --help          this help

uniform and lfs give the raw restricted Delaunay triangulation: where the seeds are too
sparse for the surface's thin parts it has non-manifold faces (the metric `errors`).
)";
}

int RunRemesh(const std::vector<std::string>& args)
{
  std::vector<std::string> files;
  std::string output, method = "kcvt", png, assembly = "dual", featuresFile;
  int samples = 0, lloyd = 5, lbfgs = 30, seed = 1, threads = 0;
  double weldTolerance = 0, featureAngle = 40, sourceSpacing = 0.125;
  bool project = true, fit = true, preserveBoundary = true, enforce = true, relax = true,
       paper = false, strict = false, json = false, repair = false, quiet = false, eval = true;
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
      samples = o.Integer(4, 10000000);
    }
    else if (o.Is("-o", "--output"))
    {
      output = o.Value();
    }
    else if (o.Is("--method"))
    {
      method = o.Value();
      if (method != "kcvt" && method != "uniform" && method != "lfs")
      {
        throw UsageError("--method must be kcvt, uniform or lfs, not '" + method + "'");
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
    else if (o.Is("--weld-tolerance"))
    {
      weldTolerance = o.Number(0, 1);
    }
    else if (o.Is("--source-spacing"))
    {
      sourceSpacing = o.Number(0, 1);
    }
    else if (o.Is("--no-project"))
    {
      project = false;
    }
    else if (o.Is("--no-fit"))
    {
      fit = false;
    }
    else if (o.Is("--no-preserve-boundary"))
    {
      preserveBoundary = false;
    }
    else if (o.Is("--feature-angle"))
    {
      featureAngle = o.Number(0, 180);
    }
    else if (o.Is("--no-features"))
    {
      featureAngle = 0;
    }
    else if (o.Is("--features"))
    {
      featuresFile = o.Value();
    }
    else if (o.Is("--repair"))
    {
      repair = true;
    }
    else if (o.Is("--assembly"))
    {
      assembly = o.Value();
      if (assembly != "dual" && assembly != "stitch")
      {
        throw UsageError("--assembly must be dual or stitch, not '" + assembly + "'");
      }
    }
    else if (o.Is("--fixed-count"))
    {
      enforce = false;
    }
    else if (o.Is("--strict"))
    {
      strict = true;
    }
    else if (o.Is("--paper"))
    {
      paper = true;
    }
    else if (o.Is("--no-relax"))
    {
      relax = false;
    }
    else if (o.Is("--png"))
    {
      png = o.Value();
    }
    else if (o.Is("--json"))
    {
      json = true;
    }
    else if (o.Is("--no-eval"))
    {
      eval = false;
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
  if (!png.empty())
  {
    CheckCanRender(png);
  }
  vtkSmartPointer<vtkPolyData> input = ReadSurface(files[0]);

  vtkNew<vtkKappaCVTRemesher> remesher;
  remesher->SetInputData(input);
  remesher->SetMethod(method == "kcvt" ? vtkKappaCVTRemesher::KappaCVT
      : method == "lfs"                ? vtkKappaCVTRemesher::LFSCVT
                                       : vtkKappaCVTRemesher::UniformCVT);
  remesher->SetNumberOfSamples(samples);
  remesher->SetLloydIterations(lloyd);
  remesher->SetLBFGSIterations(lbfgs);
  remesher->SetProjectToSurface(project);
  remesher->SetFitToSurface(fit);
  remesher->SetPreserveBoundary(preserveBoundary);
  remesher->SetFeatureAngle(featureAngle);
  if (!featuresFile.empty())
  {
    remesher->SetFeaturesData(ReadLines(featuresFile));
  }
  remesher->SetEnforcePieceTopology(enforce);
  remesher->SetPieceAssembly(assembly == "stitch" ? 1 : 0);
  remesher->SetStitchRelaxIterations(relax ? 3 : 0);
  remesher->SetSourceSpacing(sourceSpacing);
  remesher->SetPaperMode(paper);
  remesher->SetRepairInput(repair);
  remesher->SetRandomSeed(seed);
  remesher->SetNumberOfThreads(threads);
  remesher->SetWeldTolerance(weldTolerance);
  remesher->SetComputeQuality(eval && (!quiet || !png.empty()));
  if (!quiet)
  {
    ShowProgress(remesher, method);
  }
  remesher->Update();
  const std::string err = TakeVTKError();
  if (!err.empty())
  {
    throw CliError(files[0] + ": " + err);
  }
  vtkPolyData* result = remesher->GetOutput();
  PrintWeldInfo(result->GetFieldData(), files[0]);
  WriteSurface(result, output);
  if (!png.empty())
  {
    RenderToPNG(
      result, png, method + ", " + std::to_string(result->GetNumberOfPoints()) + " vertices");
  }
  if (!quiet)
  {
    vtkFieldData* fd = result->GetFieldData();
    std::cerr << "wrote " << output << ": " << result->GetNumberOfPoints() << " vertices, "
              << result->GetNumberOfPolys() << " triangles in "
              << fd->GetArray(kcvt::names::PipelineSeconds)->GetTuple1(0) << " s"
              << (png.empty() ? "" : ", picture " + png) << "\n";
    const auto rows = FieldValues(fd);
    if (json)
    {
      PrintJson(rows);
    }
    else
    {
      PrintTable(rows);
    }
  }
  // More vertices than asked is never silent either.
  if (vtkDataArray* minimum = result->GetFieldData()->GetArray(kcvt::names::MinimumSamples))
  {
    std::cerr << "warning: " << output << " needs " << static_cast<long long>(minimum->GetTuple1(0))
              << " vertices for its topology (" << samples << " asked)\n";
  }
  // A wrong result is never silent.
  auto* defects = vtkStringArray::SafeDownCast(
    result->GetFieldData()->GetAbstractArray(kcvt::names::TopologyDefects));
  if (defects && defects->GetNumberOfValues() > 0)
  {
    std::cerr << "warning: " << output << " is not homeomorphic to " << files[0] << ":";
    for (vtkIdType i = 0; i < defects->GetNumberOfValues(); ++i)
    {
      std::cerr << (i ? "; " : " ") << defects->GetValue(i);
    }
    std::cerr << "\n";
    return strict ? 3 : 0;
  }
  return 0;
}
}
