#include "vtkJetFittingCurvature.h"

#include "vtkKappaCVTArrayNames.h"
#include "vtkKappaCVTFilterHelpers.h"

#include "vtkDoubleArray.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "kcvt/curvature.h"
#include "kcvt/errors.h"

#include <algorithm>

vtkStandardNewMacro(vtkJetFittingCurvature);

namespace
{
vtkSmartPointer<vtkDoubleArray> VectorArray(const char* name, const std::vector<kcvt::Vec3>& v)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    const double t[3] = { v[i].x, v[i].y, v[i].z };
    a->SetTypedTuple(static_cast<vtkIdType>(i), t);
  }
  return a;
}
}

//------------------------------------------------------------------------------
int vtkJetFittingCurvature::RequestData(vtkInformation*,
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
  kcvt::CurvatureParams params;
  params.fitting_degree = this->FittingDegree;
  params.monge_degree = std::min(this->MongeDegree, this->FittingDegree);
  params.min_points = this->MinimumNeighbors;
  params.max_rings = this->MaximumRings;
  params.max_rings_fallback = std::max(params.max_rings_fallback, this->MaximumRings);
  params.threads = this->NumberOfThreads;
  params.progress = kappacvt::ForwardProgress(this);
  return kappacvt::RunCore(this,
    { output },
    "Cannot estimate curvatures",
    [&]
    {
      // Computed on the welded surface, given back to every input point.
      const kcvt::CurvatureResult c = kcvt::estimate_curvature(mesh.Mesh(), params);
      output->ShallowCopy(input);
      vtkPointData* pd = output->GetPointData();
      pd->AddArray(
        mesh.ScatterPoints(kappacvt::MakeDoubleArray(kappacvt::arrays::Kappa1, c.kappa1)));
      pd->AddArray(
        mesh.ScatterPoints(kappacvt::MakeDoubleArray(kappacvt::arrays::Kappa2, c.kappa2)));
      pd->AddArray(
        mesh.ScatterPoints(kappacvt::MakeDoubleArray(kappacvt::arrays::KappaMax, c.kappa_max)));
      pd->AddArray(mesh.ScatterPoints(VectorArray(kappacvt::arrays::PrincipalDirection1, c.d1)));
      pd->AddArray(mesh.ScatterPoints(VectorArray(kappacvt::arrays::PrincipalDirection2, c.d2)));
      vtkNew<vtkFieldData> fd;
      fd->ShallowCopy(input->GetFieldData());
      kcvt::Report report;
      kcvt::add_to_report(report, c);
      kappacvt::AddReport(fd, report);
      mesh.AddReport(fd);
      output->SetFieldData(fd);
    });
}

//------------------------------------------------------------------------------
void vtkJetFittingCurvature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FittingDegree: " << this->FittingDegree << "\n";
  os << indent << "MongeDegree: " << this->MongeDegree << "\n";
  os << indent << "MinimumNeighbors: " << this->MinimumNeighbors << "\n";
  os << indent << "MaximumRings: " << this->MaximumRings << "\n";
  os << indent << "WeldPoints: " << this->WeldPoints << "\n";
  os << indent << "WeldTolerance: " << this->WeldTolerance << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
