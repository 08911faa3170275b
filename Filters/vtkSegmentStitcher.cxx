#include "vtkSegmentStitcher.h"

#include "vtkKappaCVTArrayNames.h"
#include "vtkKappaCVTAttributeTransfer.h"
#include "vtkKappaCVTFilterHelpers.h"

#include "vtkCellData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include "kcvt/report.h"
#include "kcvt/stitching.h"
#include "kcvt/submesh.h"

#include <algorithm>

vtkStandardNewMacro(vtkSegmentStitcher);

namespace
{
/// The SegmentId of every triangle (the input has triangles only), or an error message.
std::string ReadLabels(vtkPolyData* pd, std::vector<int>& labels, const char* port)
{
  vtkDataArray* ids = pd->GetCellData()->GetArray(kappacvt::arrays::SegmentId);
  if (!ids || ids->GetNumberOfTuples() != pd->GetNumberOfCells())
  {
    return std::string(port) + " has no SegmentId cell array";
  }
  if (pd->GetNumberOfVerts() + pd->GetNumberOfLines() > 0)
  {
    return std::string(port) + " has vertex or line cells; remove them first";
  }
  labels.resize(static_cast<std::size_t>(pd->GetNumberOfCells()));
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    labels[static_cast<std::size_t>(c)] = static_cast<int>(ids->GetComponent(c, 0));
  }
  return {};
}
}

//------------------------------------------------------------------------------
vtkSegmentStitcher::vtkSegmentStitcher()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
int vtkSegmentStitcher::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkSegmentStitcher::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* pieces = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!pieces || !surface)
  {
    vtkErrorMacro(
      "Both inputs are required: port 0 the remeshed pieces, port 1 the segmented surface.");
    return 0;
  }
  // The pieces are not welded: two pieces' borders may touch, and each piece keeps its own
  // vertices. The surface is, as the stages before did (DESIGN §18).
  vtkKappaCVTInputMesh piecesIn, surfaceIn;
  if (!kappacvt::ConvertInput(this, pieces, piecesIn, false, 0.0) ||
    !kappacvt::ConvertInput(this, surface, surfaceIn, this->WeldPoints, this->WeldTolerance))
  {
    return 0;
  }
  const kcvt::TriangleMesh& piecesMesh = piecesIn.Mesh();
  const kcvt::TriangleMesh& surfaceMesh = surfaceIn.Mesh();
  std::vector<int> pieceLabels, surfaceCellLabels;
  for (const std::string& err : { ReadLabels(pieces, pieceLabels, "The remeshed pieces (port 0)"),
         ReadLabels(surface, surfaceCellLabels, "The segmented surface (port 1)") })
  {
    if (!err.empty())
    {
      vtkErrorMacro(<< err);
      return 0;
    }
  }
  std::vector<int> surfaceLabels; // per welded face
  for (std::uint32_t cell : surfaceIn.Maps().face_origin)
  {
    surfaceLabels.push_back(surfaceCellLabels[cell]);
  }

  kcvt::StitchParams params;
  params.gamma = this->Gamma;
  params.n_alpha = this->CandidatesPerPiece;
  params.n_beta = this->LookAhead;
  params.zip = this->ZipMethod == Greedy ? kcvt::ZipMethod::Greedy : kcvt::ZipMethod::Optimal;
  params.split_bowties = this->SplitBowties;
  params.fill_remaining_holes = this->FillRemainingHoles;
  params.relax_iterations = this->RelaxIterations;
  params.flip_edges = this->RelaxIterations > 0; // 0 = the paper's stitches, untouched
  params.fit_to_surface = this->FitToSurface;
  params.threads = this->NumberOfThreads;
  params.progress = kappacvt::ForwardProgress(this);

  return kappacvt::RunCore(this,
    { output },
    "Cannot stitch",
    [&]
    {
      // One piece per label of port 0, with its own compact vertices.
      const int nLabels =
        pieceLabels.empty() ? 0 : *std::max_element(pieceLabels.begin(), pieceLabels.end()) + 1;
      std::vector<kcvt::SubMesh> split = kcvt::split_by_label(piecesMesh, pieceLabels, nLabels);
      std::vector<kcvt::PieceInput> inputs;
      for (int label = 0; label < nLabels; ++label)
      {
        if (!split[label].mesh.triangles.empty())
        {
          inputs.push_back({ label, std::move(split[label].mesh) });
        }
      }
      const kcvt::StitchResult r = kcvt::stitch_pieces(surfaceMesh, surfaceLabels, inputs, params);

      vtkKappaCVTMeshAdapter::ToPolyData(r.mesh, output);
      vtkNew<vtkIntArray> seg;
      seg->SetName(kappacvt::arrays::SegmentId);
      seg->SetNumberOfTuples(static_cast<vtkIdType>(r.face_label.size()));
      vtkNew<vtkUnsignedCharArray> kind;
      kind->SetName(kappacvt::arrays::StitchFace);
      kind->SetNumberOfTuples(static_cast<vtkIdType>(r.face_kind.size()));
      for (std::size_t f = 0; f < r.face_label.size(); ++f)
      {
        seg->SetValue(static_cast<vtkIdType>(f), r.face_label[f]);
        kind->SetValue(static_cast<vtkIdType>(f), static_cast<unsigned char>(r.face_kind[f]));
      }
      output->GetCellData()->AddArray(seg);
      output->GetCellData()->AddArray(kind);
      if (this->TransferAttributes)
      {
        vtkKappaCVTAttributeTransfer::Apply(surface, surfaceIn, output, this->NumberOfThreads);
      }

      vtkNew<vtkFieldData> fd;
      fd->ShallowCopy(pieces->GetFieldData());
      kcvt::Report report;
      kcvt::add_to_report(report, r);
      kappacvt::AddReport(fd, report, kappacvt::arrays::StitchMessages);
      surfaceIn.AddReport(fd);
      output->SetFieldData(fd);
    });
}

//------------------------------------------------------------------------------
void vtkSegmentStitcher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Gamma: " << this->Gamma << "\n";
  os << indent << "CandidatesPerPiece: " << this->CandidatesPerPiece << "\n";
  os << indent << "LookAhead: " << this->LookAhead << "\n";
  os << indent << "ZipMethod: " << this->ZipMethod << "\n";
  os << indent << "SplitBowties: " << this->SplitBowties << "\n";
  os << indent << "FillRemainingHoles: " << this->FillRemainingHoles << "\n";
  os << indent << "RelaxIterations: " << this->RelaxIterations << "\n";
  os << indent << "FitToSurface: " << this->FitToSurface << "\n";
  os << indent << "WeldPoints: " << this->WeldPoints << "\n";
  os << indent << "WeldTolerance: " << this->WeldTolerance << "\n";
  os << indent << "TransferAttributes: " << this->TransferAttributes << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
