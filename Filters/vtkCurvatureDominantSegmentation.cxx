#include "vtkCurvatureDominantSegmentation.h"

#include "vtkKappaCVTArrayNames.h"
#include "vtkKappaCVTFilterHelpers.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "kcvt/errors.h"
#include "kcvt/lfs.h"
#include "kcvt/segmentation.h"

#include <algorithm>

vtkStandardNewMacro(vtkCurvatureDominantSegmentation);

namespace
{
vtkSmartPointer<vtkIntArray> IntArray(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}
}

//------------------------------------------------------------------------------
vtkCurvatureDominantSegmentation::vtkCurvatureDominantSegmentation()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, kappacvt::arrays::LFS);
}

//------------------------------------------------------------------------------
int vtkCurvatureDominantSegmentation::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* arcsOut = vtkPolyData::GetData(outputVector, 1);
  vtkKappaCVTInputMesh in;
  if (!kappacvt::ConvertInput(this, input, in, this->WeldPoints, this->WeldTolerance))
  {
    return 0;
  }
  if (input->GetNumberOfVerts() + input->GetNumberOfLines() > 0)
  {
    vtkErrorMacro("The input has vertex or line cells; SegmentId is a per-triangle array, so "
                  "remove them first (e.g. with Extract Surface and Triangulate)");
    return 0;
  }

  return kappacvt::RunCore(this,
    { output, arcsOut },
    "Cannot segment",
    [&]
    {
      // Computed on the welded surface; the outputs are per input point and cell.
      const kcvt::TriangleMesh& mesh = in.Mesh();
      // lfs from the input array when there is one, else computed here.
      std::vector<double> lfs;
      vtkDataArray* lfsArray = this->GetInputArrayToProcess(0, input);
      double lfsSeconds = 0;
      if (lfsArray && lfsArray->GetNumberOfTuples() == input->GetNumberOfPoints())
      {
        lfs = in.GatherPoints(lfsArray);
      }
      else
      {
        kcvt::LFSParams lp;
        lp.threads = this->NumberOfThreads;
        lp.progress = kappacvt::ForwardProgress(this, 0.0, 0.3);
        kcvt::LFSResult l = kcvt::estimate_lfs(mesh, lp);
        lfs = std::move(l.lfs);
        lfsSeconds = l.seconds;
      }

      kcvt::SegmentationParams params;
      params.compatibility.radius_factor = this->RadiusFactor;
      params.compatibility.cap_radius = this->CapRadius;
      params.compatibility.cap_factor = this->CapFactor;
      params.compatibility.source_spacing = this->SourceSpacing;
      params.compatibility.n_samples = static_cast<std::size_t>(this->NumberOfSamples);
      params.compatibility.compat_mode = this->CompatibilityMode == Flags
        ? kcvt::CompatibilityMode::Flags
        : kcvt::CompatibilityMode::PerSample;
      params.merging.order =
        this->MergeOrder == Sweep ? kcvt::MergeOrder::Sweep : kcvt::MergeOrder::BoundaryLength;
      params.merging.min_region_area = this->MinimumRegionArea;
      params.merging.n_samples = static_cast<std::size_t>(this->NumberOfSamples);
      params.merging.min_region_seeds = this->MinimumRegionSeeds;
      params.merging.smooth_passes = this->SmoothingPasses;
      params.threads = this->NumberOfThreads;
      params.progress = kappacvt::ForwardProgress(this, lfsSeconds > 0 ? 0.3 : 0.0, 1.0);
      const kcvt::SegmentationResult s = kcvt::segment_curvature_dominant(mesh, lfs, params);

      output->ShallowCopy(input);
      auto segment =
        IntArray(kappacvt::arrays::SegmentId, static_cast<vtkIdType>(s.segment.size()));
      for (std::size_t f = 0; f < s.segment.size(); ++f)
      {
        segment->SetValue(static_cast<vtkIdType>(f), static_cast<int>(s.segment[f]));
      }
      // A triangle the weld dropped (two corners merged) belongs to no segment: -1.
      output->GetCellData()->AddArray(in.ScatterCells(segment, -1));

      // Distinct segments around each point.
      std::vector<std::vector<int>> around(mesh.n_vertices());
      for (std::size_t f = 0; f < mesh.n_faces(); ++f)
      {
        for (std::uint32_t v : mesh.triangles[f])
        {
          around[v].push_back(static_cast<int>(s.segment[f]));
        }
      }
      auto valence =
        IntArray(kappacvt::arrays::JunctionValence, static_cast<vtkIdType>(mesh.n_vertices()));
      for (std::size_t v = 0; v < around.size(); ++v)
      {
        auto& l = around[v];
        std::sort(l.begin(), l.end());
        valence->SetValue(
          static_cast<vtkIdType>(v), static_cast<int>(std::unique(l.begin(), l.end()) - l.begin()));
      }
      output->GetPointData()->AddArray(in.ScatterPoints(valence));

      vtkNew<vtkFieldData> fd;
      fd->ShallowCopy(input->GetFieldData());
      kcvt::Report report;
      kcvt::add_to_report(report, s);
      // The segmentation's time includes the lfs it computed when the input had none.
      report.set(kappacvt::arrays::LFSSeconds, lfsSeconds);
      report.set(kappacvt::arrays::SegmentationSeconds, s.timings.total + lfsSeconds);
      kappacvt::AddReport(fd, report);
      in.AddReport(fd);
      output->SetFieldData(fd);

      // The arcs, as polylines over the input's points (a welded point's representative).
      const auto& arcs = s.boundaries.arcs;
      vtkNew<vtkCellArray> lines;
      auto regionA = IntArray(kappacvt::arrays::RegionA, static_cast<vtkIdType>(arcs.size()));
      auto regionB = IntArray(kappacvt::arrays::RegionB, static_cast<vtkIdType>(arcs.size()));
      auto closed = IntArray(kappacvt::arrays::Closed, static_cast<vtkIdType>(arcs.size()));
      for (std::size_t a = 0; a < arcs.size(); ++a)
      {
        std::vector<vtkIdType> ids;
        for (std::uint32_t v : arcs[a].polyline)
        {
          ids.push_back(static_cast<vtkIdType>(in.Maps().representative[v]));
        }
        if (arcs[a].closed && !ids.empty())
        {
          ids.push_back(ids.front());
        }
        lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
        regionA->SetValue(static_cast<vtkIdType>(a), arcs[a].region_a);
        regionB->SetValue(static_cast<vtkIdType>(a), arcs[a].region_b);
        closed->SetValue(static_cast<vtkIdType>(a), arcs[a].closed ? 1 : 0);
      }
      arcsOut->SetPoints(input->GetPoints());
      arcsOut->SetLines(lines);
      arcsOut->GetCellData()->AddArray(regionA);
      arcsOut->GetCellData()->AddArray(regionB);
      arcsOut->GetCellData()->AddArray(closed);
    });
}

//------------------------------------------------------------------------------
void vtkCurvatureDominantSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RadiusFactor: " << this->RadiusFactor << "\n";
  os << indent << "CapRadius: " << this->CapRadius << "\n";
  os << indent << "SourceSpacing: " << this->SourceSpacing << "\n";
  os << indent << "CapFactor: " << this->CapFactor << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  os << indent << "MergeOrder: " << this->MergeOrder << "\n";
  os << indent << "CompatibilityMode: " << this->CompatibilityMode << "\n";
  os << indent << "MinimumRegionArea: " << this->MinimumRegionArea << "\n";
  os << indent << "MinimumRegionSeeds: " << this->MinimumRegionSeeds << "\n";
  os << indent << "SmoothingPasses: " << this->SmoothingPasses << "\n";
  os << indent << "WeldPoints: " << this->WeldPoints << "\n";
  os << indent << "WeldTolerance: " << this->WeldTolerance << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
