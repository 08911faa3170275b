#include "vtkRestrictedCVT.h"

#include "vtkKappaCVTArrayNames.h"
#include "vtkKappaCVTAttributeTransfer.h"
#include "vtkKappaCVTFilterHelpers.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "kcvt/cvt.h"
#include "kcvt/density.h"
#include "kcvt/errors.h"
#include "kcvt/piecewise_cvt.h"
#include "kcvt/report.h"
#include "kcvt/surface_fit.h"

#include <chrono>

#include <sstream>

vtkStandardNewMacro(vtkRestrictedCVT);

//------------------------------------------------------------------------------
vtkRestrictedCVT::vtkRestrictedCVT()
{
  // PointArray mode reads this array; the default names the lfs array.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, kappacvt::arrays::LFS);
}

//------------------------------------------------------------------------------
int vtkRestrictedCVT::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkKappaCVTInputMesh in;
  if (!kappacvt::ConvertInput(this, input, in, this->WeldPoints, this->WeldTolerance))
  {
    return 0;
  }
  const kcvt::TriangleMesh& mesh = in.Mesh(); // welded: arrays are read at representatives
  // Any count on any surface: the restricted Voronoi diagram clips each cell by its
  // neighbours, however many share a triangle (DESIGN §19).
  constexpr vtkIdType maxSamples = 10000000;
  if (this->NumberOfSamples < 4 || this->NumberOfSamples > maxSamples)
  {
    vtkErrorMacro("NumberOfSamples is " << this->NumberOfSamples
                                        << "; it must be at least 4 and at most " << maxSamples);
    return 0;
  }

  // The density, sampled on the whole surface.
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* source = nullptr;
  const char* expected = nullptr;
  switch (this->DensityMode)
  {
    case InverseLFSSquared:
      expected = kappacvt::arrays::LFS;
      source = pd->GetArray(expected);
      break;
    case SqrtCurvature:
      expected = kappacvt::arrays::KappaMax;
      source = pd->GetArray(expected);
      break;
    case PointArray:
      source = this->GetInputArrayToProcess(0, input);
      expected = "selected with SetInputArrayToProcess";
      break;
    default:
      break;
  }
  if (this->DensityMode != Uniform &&
    (!source || source->GetNumberOfTuples() != input->GetNumberOfPoints()))
  {
    vtkErrorMacro("DensityMode needs the point array "
      << expected << ", which the input does not have"
      << (this->DensityMode == InverseLFSSquared ? " (run vtkLFSEstimate first)" : "")
      << (this->DensityMode == SqrtCurvature ? " (run vtkJetFittingCurvature first)" : ""));
    return 0;
  }

  kcvt::PiecewiseCVTParams params;
  kcvt::CVTParams& cvt = params.cvt;
  cvt.n_samples = static_cast<std::size_t>(this->NumberOfSamples);
  cvt.lloyd_iterations = this->LloydIterations;
  cvt.lbfgs_iterations = this->LBFGSIterations;
  cvt.project_to_surface = this->ProjectToSurface;
  cvt.preserve_boundary = this->PreserveBoundary;
  cvt.repair_topology = this->RepairTopology;
  cvt.max_repair_rounds = this->MaximumRepairRounds;
  cvt.random_seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->RandomSeed));
  cvt.threads = this->NumberOfThreads;
  cvt.progress = kappacvt::ForwardProgress(this);
  params.partition_index = this->PartitionIndex;
  params.partition_count = this->PartitionCount;
  params.refine_short_loops = this->RefineShortLoops;
  params.topology_retries = this->TopologyRetries;
  params.allocation = this->SeedAllocation == AllocateBySqrtDensity
    ? kcvt::SeedAllocation::SqrtDensity
    : kcvt::SeedAllocation::Density;

  vtkDataArray* segments = input->GetCellData()->GetArray(kappacvt::arrays::SegmentId);
  const bool perSegment =
    this->PerSegment && segments && segments->GetNumberOfTuples() == input->GetNumberOfCells();
  return kappacvt::RunCore(this,
    { output },
    "Cannot remesh",
    [&]
    {
      std::vector<double> rho;
      if (this->DensityMode == InverseLFSSquared)
      {
        rho = kcvt::inverse_lfs_squared_density(mesh, in.GatherPoints(source));
      }
      else if (this->DensityMode == SqrtCurvature)
      {
        rho = kcvt::sqrt_curvature_density(mesh, in.GatherPoints(source));
      }
      else if (this->DensityMode == PointArray)
      {
        rho = in.GatherPoints(source);
        kcvt::require_valid_density(mesh, rho);
      }
      if (!rho.empty())
      {
        kcvt::apply_density_exponent(rho, this->DensityExponent);
      }

      vtkNew<vtkFieldData> fd;
      kcvt::TriangleMesh result;
      std::vector<int> labels;
      if (perSegment)
      {
        // The SegmentId of each welded face's polygon.
        for (double label : in.GatherCells(segments))
        {
          labels.push_back(static_cast<int>(label));
        }
        kcvt::PiecewiseCVTResult r = kcvt::run_piecewise_cvt(mesh, labels, rho, params);
        result = std::move(r.mesh);
        labels = std::move(r.face_label);
        kcvt::Report report;
        kcvt::add_to_report(report, r);
        kappacvt::AddReport(fd, report);
      }
      else
      {
        cvt.density = rho;
        kcvt::CVTResult r = kcvt::run_cvt(mesh, cvt);
        result = std::move(r.mesh);
        kcvt::Report report;
        kcvt::add_to_report(report, r);
        kappacvt::AddReport(fd, report);
      }
      if (this->FitToSurface)
      {
        const auto t0 = std::chrono::steady_clock::now();
        kcvt::SurfaceFitParams fit;
        fit.threads = this->NumberOfThreads;
        const kcvt::SurfaceFitReport report = kcvt::fit_to_surface(result, mesh, fit);
        kcvt::Report fitReport;
        kcvt::add_to_report(fitReport,
          report,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        kappacvt::AddReport(fd, fitReport);
      }
      vtkKappaCVTMeshAdapter::ToPolyData(result, output);
      if (perSegment)
      {
        vtkNew<vtkIntArray> ids;
        ids->SetName(kappacvt::arrays::SegmentId);
        ids->SetNumberOfTuples(static_cast<vtkIdType>(labels.size()));
        for (std::size_t f = 0; f < labels.size(); ++f)
        {
          ids->SetValue(static_cast<vtkIdType>(f), labels[f]);
        }
        output->GetCellData()->AddArray(ids);
      }
      if (this->TransferAttributes)
      {
        vtkKappaCVTAttributeTransfer::Apply(input, in, output, this->NumberOfThreads);
      }
      in.AddReport(fd);
      output->SetFieldData(fd);
    });
}

//------------------------------------------------------------------------------
void vtkRestrictedCVT::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  os << indent << "DensityMode: " << this->DensityMode << "\n";
  os << indent << "DensityExponent: " << this->DensityExponent << "\n";
  os << indent << "LloydIterations: " << this->LloydIterations << "\n";
  os << indent << "LBFGSIterations: " << this->LBFGSIterations << "\n";
  os << indent << "ProjectToSurface: " << this->ProjectToSurface << "\n";
  os << indent << "PreserveBoundary: " << this->PreserveBoundary << "\n";
  os << indent << "FitToSurface: " << this->FitToSurface << "\n";
  os << indent << "RepairTopology: " << this->RepairTopology << "\n";
  os << indent << "MaximumRepairRounds: " << this->MaximumRepairRounds << "\n";
  os << indent << "PerSegment: " << this->PerSegment << "\n";
  os << indent << "RefineShortLoops: " << this->RefineShortLoops << "\n";
  os << indent << "TopologyRetries: " << this->TopologyRetries << "\n";
  os << indent << "SeedAllocation: " << this->SeedAllocation << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "PartitionIndex: " << this->PartitionIndex << "\n";
  os << indent << "PartitionCount: " << this->PartitionCount << "\n";
  os << indent << "WeldPoints: " << this->WeldPoints << "\n";
  os << indent << "WeldTolerance: " << this->WeldTolerance << "\n";
  os << indent << "TransferAttributes: " << this->TransferAttributes << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
