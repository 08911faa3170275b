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
int vtkLFSEstimate::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  kcvt::TriangleMesh mesh;
  const auto conversion = vtkKappaCVTMeshAdapter::ToTriangleMesh(input, mesh);
  if (!conversion.Error.empty())
  {
    vtkErrorMacro(<< conversion.Error);
    return 0;
  }
  kcvt::LFSParams params;
  params.add_surface_samples = this->AddSurfaceSamples;
  params.sliver_angle_deg = this->SliverAngle;
  params.min_lfs_factor = this->MinLFSFactor;
  params.noise_filter_factor = this->NoiseFilterFactor;
  params.threads = this->NumberOfThreads;
  params.progress = kappacvt::ForwardProgress(this);
  kcvt::LFSResult lfs;
  try
  {
    lfs = kcvt::estimate_lfs(mesh, params);
  }
  catch (const kcvt::Aborted&)
  {
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot estimate the local feature size: " << e.what());
    return 0;
  }

  output->ShallowCopy(input);
  vtkNew<vtkDoubleArray> array;
  array->SetName(kappacvt::arrays::LFS);
  array->SetNumberOfTuples(input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    array->SetValue(i, lfs.lfs[static_cast<std::size_t>(i)]);
  }
  output->GetPointData()->AddArray(array);
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(input->GetFieldData());
  kappacvt::SetFieldValue(fd, "LFSMin", lfs.min);
  kappacvt::SetFieldValue(fd, "LFSMedian", lfs.median);
  kappacvt::SetFieldValue(fd, "LFSMax", lfs.max);
  kappacvt::SetFieldValue(fd, "LFSPoles", static_cast<double>(lfs.poles.size()));
  kappacvt::SetFieldValue(fd, "LFSSurfaceSamples", static_cast<double>(lfs.n_surface_samples));
  kappacvt::SetFieldValue(fd, "LFSSeconds", lfs.seconds);
  output->SetFieldData(fd);
  return 1;
}

//------------------------------------------------------------------------------
void vtkLFSEstimate::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AddSurfaceSamples: " << this->AddSurfaceSamples << "\n";
  os << indent << "SliverAngle: " << this->SliverAngle << "\n";
  os << indent << "MinLFSFactor: " << this->MinLFSFactor << "\n";
  os << indent << "NoiseFilterFactor: " << this->NoiseFilterFactor << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
