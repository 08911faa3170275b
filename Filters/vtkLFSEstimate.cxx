#include "vtkLFSEstimate.h"

#include "vtkKappaCVTArrayNames.h"
#include "vtkKappaCVTFilterHelpers.h"

#include "vtkDoubleArray.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "kcvt/errors.h"
#include "kcvt/lfs.h"

vtkStandardNewMacro(vtkLFSEstimate);

//------------------------------------------------------------------------------
int vtkLFSEstimate::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkKappaCVTInputMesh mesh;
  if (!kappacvt::ConvertInput(this, input, mesh, this->WeldPoints, this->WeldTolerance))
  {
    return 0;
  }
  kcvt::LFSParams params;
  params.add_surface_samples = this->AddSurfaceSamples;
  params.sliver_angle_deg = this->SliverAngle;
  params.min_lfs_factor = this->MinLFSFactor;
  params.noise_filter_factor = this->NoiseFilterFactor;
  params.threads = this->NumberOfThreads;
  params.progress = kappacvt::ForwardProgress(this);
  return kappacvt::RunCore(this,
    { output },
    "Cannot estimate the local feature size",
    [&]
    {
      // Computed on the welded surface, given back to every input point.
      const kcvt::LFSResult lfs = kcvt::estimate_lfs(mesh.Mesh(), params);
      output->ShallowCopy(input);
      output->GetPointData()->AddArray(
        mesh.ScatterPoints(kappacvt::MakeDoubleArray(kappacvt::arrays::LFS, lfs.lfs)));
      vtkNew<vtkFieldData> fd;
      fd->ShallowCopy(input->GetFieldData());
      kcvt::Report report;
      kcvt::add_to_report(report, lfs);
      kappacvt::AddReport(fd, report);
      mesh.AddReport(fd);
      output->SetFieldData(fd);
    });
}

//------------------------------------------------------------------------------
void vtkLFSEstimate::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AddSurfaceSamples: " << this->AddSurfaceSamples << "\n";
  os << indent << "SliverAngle: " << this->SliverAngle << "\n";
  os << indent << "MinLFSFactor: " << this->MinLFSFactor << "\n";
  os << indent << "NoiseFilterFactor: " << this->NoiseFilterFactor << "\n";
  os << indent << "WeldPoints: " << this->WeldPoints << "\n";
  os << indent << "WeldTolerance: " << this->WeldTolerance << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
