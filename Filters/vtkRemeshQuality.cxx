#include "vtkRemeshQuality.h"

#include "vtkKappaCVTArrayNames.h"
#include "vtkKappaCVTFilterHelpers.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include "kcvt/errors.h"
#include "kcvt/metrics.h"

vtkStandardNewMacro(vtkRemeshQuality);

namespace
{
using kappacvt::SetFieldValue;

void AddTopology(vtkFieldData* fd, const kcvt::TopologyReport& t, const std::string& prefix)
{
  SetFieldValue(fd, prefix + kappacvt::arrays::Vertices, static_cast<double>(t.n_vertices));
  SetFieldValue(fd, prefix + kappacvt::arrays::Faces, static_cast<double>(t.n_faces));
  SetFieldValue(fd, prefix + kappacvt::arrays::Components, static_cast<double>(t.n_components));
  SetFieldValue(
    fd, prefix + kappacvt::arrays::BoundaryEdges, static_cast<double>(t.n_boundary_edges));
  SetFieldValue(
    fd, prefix + kappacvt::arrays::BoundaryLoops, static_cast<double>(t.n_boundary_loops));
  SetFieldValue(fd,
    prefix + kappacvt::arrays::EulerCharacteristic,
    static_cast<double>(t.euler_characteristic));
  SetFieldValue(fd, prefix + kappacvt::arrays::Orientable, t.orientable ? 1.0 : 0.0);
  SetFieldValue(
    fd, prefix + kappacvt::arrays::NonManifoldEdges, static_cast<double>(t.n_nonmanifold_edges));
  SetFieldValue(fd,
    prefix + kappacvt::arrays::NonManifoldVertices,
    static_cast<double>(t.n_nonmanifold_vertices));
}
}

//------------------------------------------------------------------------------
vtkRemeshQuality::vtkRemeshQuality()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
int vtkRemeshQuality::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  (void)port;
  return 1;
}

//------------------------------------------------------------------------------
int vtkRemeshQuality::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* result = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!result || !reference)
  {
    vtkErrorMacro("Both inputs are required: port 0 the remeshed surface, port 1 the reference.");
    return 0;
  }

  vtkKappaCVTInputMesh resultIn, referenceIn;
  if (!kappacvt::ConvertInput(this,
        result,
        resultIn,
        this->WeldPoints,
        this->WeldTolerance,
        "Remeshed surface (port 0): ") ||
    !kappacvt::ConvertInput(this,
      reference,
      referenceIn,
      this->WeldPoints,
      this->WeldTolerance,
      "Reference surface (port 1): "))
  {
    return 0;
  }
  const kcvt::TriangleMesh& w = resultIn.Mesh();
  const kcvt::TriangleMesh& s = referenceIn.Mesh();

  kcvt::MetricsParams params;
  params.samples_per_face = this->SamplesPerFace;
  params.feature_angle_deg = this->FeatureAngle;
  params.threads = this->NumberOfThreads;
  params.both_directions = this->ComputeReverseDistance;
  params.progress = kappacvt::ForwardProgress(this);

  return kappacvt::RunCore(this,
    { output },
    "Cannot measure the remesh",
    [&]
    {
      const kcvt::RemeshMetrics m = kcvt::evaluate_remesh(w, s, params);
      output->ShallowCopy(result);
      // Per (welded) face, then per input cell: verts, lines and the triangles the weld
      // dropped get 0.
      const auto nFaces = static_cast<vtkIdType>(w.n_faces());
      vtkNew<vtkDoubleArray> q, angle;
      vtkNew<vtkUnsignedCharArray> bad;
      q->SetName(kappacvt::arrays::Quality);
      angle->SetName(kappacvt::arrays::MinAngle);
      bad->SetName(kappacvt::arrays::NonManifold);
      q->SetNumberOfTuples(nFaces);
      angle->SetNumberOfTuples(nFaces);
      bad->SetNumberOfTuples(nFaces);
      for (vtkIdType i = 0; i < nFaces; ++i)
      {
        q->SetValue(i, m.face_quality[i]);
        angle->SetValue(i, m.face_min_angle_deg[i]);
        bad->SetValue(i, m.result_topology.error_face[i]);
      }
      output->GetCellData()->AddArray(resultIn.ScatterCells(q, 0));
      output->GetCellData()->AddArray(resultIn.ScatterCells(angle, 0));
      output->GetCellData()->AddArray(resultIn.ScatterCells(bad, 0));

      vtkNew<vtkFieldData> fd;
      fd->ShallowCopy(result->GetFieldData());
      SetFieldValue(
        fd, kappacvt::arrays::errors, static_cast<double>(m.result_topology.n_error_faces));
      AddTopology(fd, m.result_topology, "");
      AddTopology(fd, m.reference_topology, kappacvt::arrays::ReferencePrefix);
      SetFieldValue(fd, kappacvt::arrays::Homeomorphic, m.homeomorphic ? 1.0 : 0.0);
      SetFieldValue(fd, kappacvt::arrays::H_mean, m.reference_to_result.mean);
      SetFieldValue(fd, kappacvt::arrays::H_RMS, m.reference_to_result.rms);
      SetFieldValue(fd, kappacvt::arrays::H_max, m.reference_to_result.max);
      if (this->ComputeReverseDistance)
      {
        SetFieldValue(fd, kappacvt::arrays::H_mean_WS, m.result_to_reference.mean);
        SetFieldValue(fd, kappacvt::arrays::H_RMS_WS, m.result_to_reference.rms);
        SetFieldValue(fd, kappacvt::arrays::H_max_WS, m.result_to_reference.max);
      }
      SetFieldValue(fd, kappacvt::arrays::FeatureEdges, static_cast<double>(m.n_feature_edges));
      SetFieldValue(fd, kappacvt::arrays::FeatureDistance_mean, m.feature_distance.mean);
      SetFieldValue(fd, kappacvt::arrays::FeatureDistance_max, m.feature_distance.max);
      SetFieldValue(fd, kappacvt::arrays::BorderDistance_max, m.border_distance_max);
      SetFieldValue(
        fd, kappacvt::arrays::BorderVerticesOff, static_cast<double>(m.n_border_vertices_off));
      SetFieldValue(fd, kappacvt::arrays::Q_min, m.q_min);
      SetFieldValue(fd, kappacvt::arrays::Q_ave, m.q_ave);
      SetFieldValue(fd, kappacvt::arrays::theta_min, m.theta_min_deg);
      SetFieldValue(fd, kappacvt::arrays::theta_min_ave, m.theta_min_ave_deg);
      SetFieldValue(fd, kappacvt::arrays::ReferenceDiagonal, m.reference_diagonal);
      SetFieldValue(fd, kappacvt::arrays::QualitySeconds, m.seconds);
      resultIn.AddReport(fd);
      referenceIn.AddReport(fd, kappacvt::arrays::ReferencePrefix);
      output->SetFieldData(fd);
    });
}

//------------------------------------------------------------------------------
void vtkRemeshQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SamplesPerFace: " << this->SamplesPerFace << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "ComputeReverseDistance: " << this->ComputeReverseDistance << "\n";
  os << indent << "WeldPoints: " << this->WeldPoints << "\n";
  os << indent << "WeldTolerance: " << this->WeldTolerance << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
