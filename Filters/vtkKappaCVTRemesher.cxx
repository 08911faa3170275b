#include "vtkKappaCVTRemesher.h"

#include "vtkKappaCVTArrayNames.h"
#include "vtkKappaCVTAttributeTransfer.h"
#include "vtkKappaCVTFilterHelpers.h"
#include "vtkRemeshQuality.h"

#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCommunicator.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include "kcvt/names.h"
#include "kcvt/remesh.h"

#include <cctype>
#include <chrono>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkKappaCVTRemesher);
vtkCxxSetObjectMacro(vtkKappaCVTRemesher, Controller, vtkMultiProcessController);

namespace
{
namespace names = kcvt::names;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Forwards the quality filter's progress into [Begin, 1] of the remesher's, and the
/// remesher's abort request into it; keeps its first error message.
struct ProgressRelay
{
  vtkKappaCVTRemesher* Owner;
  double Begin;
  std::string Error;
};

void OnStageEvent(vtkObject* caller, unsigned long event, void* clientData, void* callData)
{
  auto* relay = static_cast<ProgressRelay*>(clientData);
  auto* stage = static_cast<vtkAlgorithm*>(caller);
  if (event == vtkCommand::ErrorEvent)
  {
    if (relay->Error.empty() && callData)
    {
      // "ERROR: In file, line N\nclass (0x...): message": keep the message.
      std::string text = static_cast<const char*>(callData);
      const auto colon = text.find("): ");
      relay->Error = colon == std::string::npos ? text : text.substr(colon + 3);
      while (!relay->Error.empty() && std::isspace(static_cast<unsigned char>(relay->Error.back())))
      {
        relay->Error.pop_back();
      }
    }
    return;
  }
  const double p = callData ? *static_cast<double*>(callData) : 0.0;
  relay->Owner->SetProgressText("quality");
  relay->Owner->UpdateProgress(relay->Begin + (1.0 - relay->Begin) * p);
  if (relay->Owner->CheckAbort())
  {
    stage->SetAbortExecute(1);
  }
}

/// The line cells of \p lines (port 1) as point lists.
std::vector<std::vector<kcvt::Vec3>> FeaturePolylines(vtkPolyData* lines)
{
  std::vector<std::vector<kcvt::Vec3>> out;
  vtkCellArray* cells = lines ? lines->GetLines() : nullptr;
  if (!cells || !lines->GetPoints())
  {
    return out;
  }
  vtkNew<vtkIdList> ids;
  for (cells->InitTraversal(); cells->GetNextCell(ids);)
  {
    std::vector<kcvt::Vec3> line;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double x[3];
      lines->GetPoint(ids->GetId(k), x);
      line.push_back({ x[0], x[1], x[2] });
    }
    out.push_back(std::move(line));
  }
  return out;
}

/// Every rank's surface on rank 0: one non-empty part is taken as is; several parts (a
/// partitioned surface) are appended and welded at their coincident points. Other ranks
/// get an empty surface.
vtkSmartPointer<vtkPolyData> GatherSurface(vtkMultiProcessController* c, vtkPolyData* local)
{
  std::vector<vtkSmartPointer<vtkDataObject>> parts;
  vtkNew<vtkPolyData> mine;
  mine->ShallowCopy(local);
  c->Gather(mine, parts, 0);
  auto whole = vtkSmartPointer<vtkPolyData>::New();
  if (c->GetLocalProcessId() != 0)
  {
    return whole;
  }
  vtkNew<vtkAppendPolyData> append;
  int nonEmpty = 0;
  for (auto& p : parts)
  {
    auto* pd = vtkPolyData::SafeDownCast(p);
    if (pd && pd->GetNumberOfCells() > 0)
    {
      append->AddInputData(pd);
      ++nonEmpty;
      whole->ShallowCopy(pd);
    }
  }
  if (nonEmpty > 1)
  {
    vtkNew<vtkStaticCleanPolyData> weld;
    weld->SetInputConnection(append->GetOutputPort());
    weld->SetTolerance(0.0);
    weld->ToleranceIsAbsoluteOn();
    weld->Update();
    whole->ShallowCopy(weld->GetOutput());
  }
  return whole;
}

std::vector<int> ReadLabels(vtkDataArray* a)
{
  std::vector<int> v(a ? static_cast<std::size_t>(a->GetNumberOfTuples()) : 0);
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    v[i] = static_cast<int>(a->GetComponent(static_cast<vtkIdType>(i), 0));
  }
  return v;
}

/// The report as field data (with StitchMessages after a stitch).
void AddReport(vtkFieldData* fd, const kcvt::Report& report)
{
  kappacvt::AddReport(
    fd, report, report.has(names::StitchSeconds) ? names::StitchMessages : nullptr);
}

/// The inverse of AddReport for numeric arrays (one tuple: a value; more: an array).
kcvt::Report ReadReport(vtkFieldData* fd)
{
  kcvt::Report report;
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = fd->GetArray(i);
    if (!a || !a->GetName())
    {
      continue;
    }
    if (a->GetNumberOfTuples() == 1 && std::string(a->GetName()) != names::SegmentSeeds)
    {
      report.set(a->GetName(), a->GetTuple1(0));
    }
    else
    {
      report.set_array(a->GetName(), kappacvt::ToVector(a));
    }
  }
  return report;
}

/// A mesh with its per-face labels and its report, to travel between ranks.
vtkSmartPointer<vtkPolyData> PiecesToPolyData(const kcvt::RemeshedPieces& pieces)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkKappaCVTMeshAdapter::ToPolyData(pieces.mesh, pd);
  pd->GetCellData()->AddArray(kappacvt::MakeIntArray(names::SegmentId, pieces.face_label));
  pd->GetPointData()->AddArray(kappacvt::MakeIntArray(names::SegmentId, pieces.vertex_label));
  AddReport(pd->GetFieldData(), pieces.report);
  return pd;
}

kcvt::RemeshedPieces PiecesFromPolyData(vtkPolyData* pd)
{
  kcvt::RemeshedPieces pieces;
  vtkKappaCVTMeshAdapter::ToTriangleMesh(pd, pieces.mesh);
  pieces.face_label = ReadLabels(pd->GetCellData()->GetArray(names::SegmentId));
  pieces.vertex_label = ReadLabels(pd->GetPointData()->GetArray(names::SegmentId));
  pieces.report = ReadReport(pd->GetFieldData());
  return pieces;
}

/// The point array of the density while it travels between ranks.
constexpr const char* kDensity = "Density";

/// Rank 0's segmented surface and its density, to every rank.
void BroadcastPrepared(vtkMultiProcessController* ctrl,
  kcvt::TriangleMesh& mesh,
  kcvt::PreparedSurface& prepared)
{
  vtkNew<vtkPolyData> segmented;
  if (ctrl->GetLocalProcessId() == 0)
  {
    // The surface the phases work on: the input, or its repair / refinement (DESIGN §19).
    vtkKappaCVTMeshAdapter::ToPolyData(kcvt::working_surface(mesh, prepared), segmented);
    segmented->GetCellData()->AddArray(kappacvt::MakeIntArray(names::SegmentId, prepared.segment));
    segmented->GetPointData()->AddArray(kappacvt::MakeDoubleArray(kDensity, prepared.density));
  }
  ctrl->Broadcast(segmented, 0);
  if (ctrl->GetLocalProcessId() != 0)
  {
    vtkKappaCVTMeshAdapter::ToTriangleMesh(segmented, mesh);
    prepared.segment = ReadLabels(segmented->GetCellData()->GetArray(names::SegmentId));
    prepared.density = kappacvt::ToVector(segmented->GetPointData()->GetArray(kDensity));
  }
}
}

//------------------------------------------------------------------------------
vtkKappaCVTRemesher::vtkKappaCVTRemesher()
{
  this->SetNumberOfInputPorts(2);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
int vtkKappaCVTRemesher::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
vtkKappaCVTRemesher::~vtkKappaCVTRemesher()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
kcvt::RemeshParams vtkKappaCVTRemesher::MakeParams() const
{
  kcvt::RemeshParams p;
  p.method = static_cast<kcvt::RemeshMethod>(this->Method);
  p.n_samples = static_cast<std::size_t>(std::max(0, this->NumberOfSamples));
  p.threads = this->NumberOfThreads;
  p.lfs.add_surface_samples = this->AddSurfaceSamples;
  p.repair_input = this->RepairInput;
  p.segmentation.compatibility.radius_factor = this->RadiusFactor;
  p.segmentation.compatibility.cap_radius = this->CapRadius;
  p.segmentation.compatibility.source_spacing = this->SourceSpacing;
  kcvt::CVTParams& cvt = p.cvt.cvt;
  cvt.lloyd_iterations = this->LloydIterations;
  cvt.lbfgs_iterations = this->LBFGSIterations;
  cvt.project_to_surface = this->ProjectToSurface;
  p.preserve_boundary = this->PreserveBoundary;
  p.feature_angle_deg = this->FeatureAngle;
  cvt.repair_topology = this->RepairTopology;
  cvt.random_seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->RandomSeed));
  p.assembly = this->PieceAssembly == 1 ? kcvt::PieceAssembly::Stitch : kcvt::PieceAssembly::Dual;
  if (!this->EnforcePieceTopology)
  {
    p.cvt.refine_short_loops = false;
    p.cvt.topology_retries = 0;
    p.dual.max_rounds = 0;
  }
  p.cvt.allocation =
    this->SeedAllocation == 1 ? kcvt::SeedAllocation::SqrtDensity : kcvt::SeedAllocation::Density;
  p.stitch.relax_iterations = this->StitchRelaxIterations;
  p.stitch.flip_edges = this->StitchRelaxIterations > 0; // 0 = the paper's stitches, untouched
  p.fit_to_surface = this->FitToSurface;
  if (this->PaperMode)
  {
    kcvt::set_paper_mode(p);
  }
  return p;
}

//------------------------------------------------------------------------------
int vtkKappaCVTRemesher::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkMultiProcessController* ctrl = this->Controller;
  const int nRanks = ctrl ? ctrl->GetNumberOfProcesses() : 1;
  const int rank = ctrl ? ctrl->GetLocalProcessId() : 0;
  vtkNew<vtkPolyData> source;
  source->ShallowCopy(nRanks > 1 ? GatherSurface(ctrl, input).GetPointer() : input);
  const bool distributed = nRanks > 1 && this->Method == KappaCVT;
  if (nRanks > 1 && !distributed && rank != 0)
  {
    return 1; // the baselines are one piece: rank 0 does it all
  }

  // Port 1, the creases given (every rank needs them: they decide which piece holds what);
  // before anything can fail on rank 0 alone.
  std::vector<std::vector<kcvt::Vec3>> featureLines;
  vtkPolyData* lines = vtkPolyData::GetData(inputVector[1], 0);
  if (distributed)
  { // collective on every rank: gathered on rank 0, then sent to all
    vtkNew<vtkPolyData> none;
    vtkNew<vtkPolyData> all;
    all->ShallowCopy(GatherSurface(ctrl, lines ? lines : none.GetPointer()));
    ctrl->Broadcast(all, 0);
    featureLines = FeaturePolylines(all);
  }
  else
  {
    featureLines = FeaturePolylines(lines);
  }

  const auto start = Clock::now();
  vtkKappaCVTInputMesh in; // welded (DESIGN §18); other ranks get the mesh from rank 0
  kcvt::TriangleMesh& mesh = in.Mesh();
  if (rank == 0 && !kappacvt::ConvertInput(this, source, in, this->WeldPoints, this->WeldTolerance))
  {
    if (distributed)
    {
      int ok = 0;
      ctrl->Broadcast(&ok, 1, 0); // release the other ranks
    }
    return 0;
  }
  if (this->NumberOfSamples < 0)
  {
    vtkErrorMacro("NumberOfSamples is " << this->NumberOfSamples << "; it must be at least 4");
    return 0;
  }
  kcvt::RemeshParams params = this->MakeParams();
  params.feature_polylines = std::move(featureLines);
  const double remeshShare = this->ComputeQuality ? 0.9 : 1.0;
  kcvt::RemeshResult result;
  const int status = distributed ? this->RemeshDistributed(mesh, params, remeshShare, result)
                                 : this->Remesh(mesh, params, remeshShare, result);
  if (status != 1 || (distributed && rank != 0))
  {
    output->Initialize();
    return status == 0 ? 0 : 1; // an abort (-1) is not an error
  }

  vtkNew<vtkPolyData> remeshed;
  vtkKappaCVTMeshAdapter::ToPolyData(result.mesh, remeshed);
  remeshed->GetCellData()->AddArray(kappacvt::MakeIntArray(names::SegmentId, result.segment));
  if (!result.face_kind.empty())
  {
    vtkNew<vtkUnsignedCharArray> kind;
    kind->SetName(names::StitchFace);
    kind->SetNumberOfTuples(static_cast<vtkIdType>(result.face_kind.size()));
    for (std::size_t f = 0; f < result.face_kind.size(); ++f)
    {
      kind->SetValue(static_cast<vtkIdType>(f), static_cast<unsigned char>(result.face_kind[f]));
    }
    remeshed->GetCellData()->AddArray(kind);
  }
  if (this->TransferAttributes &&
    this->RunRemeshPhase([&]
      { vtkKappaCVTAttributeTransfer::Apply(source, in, remeshed, this->NumberOfThreads); }) != 1)
  {
    output->Initialize();
    return 0;
  }
  AddReport(remeshed->GetFieldData(), result.report);
  vtkNew<vtkStringArray> defects;
  defects->SetName(names::TopologyDefects);
  for (const std::string& d : result.topology_defects)
  {
    defects->InsertNextValue(d);
  }
  remeshed->GetFieldData()->AddArray(defects);
  in.AddReport(remeshed->GetFieldData());
  if (!this->ComputeQuality)
  {
    output->ShallowCopy(remeshed);
    kappacvt::SetFieldValue(output->GetFieldData(), names::PipelineSeconds, SecondsSince(start));
    return 1;
  }
  if (!result.reference.triangles.empty())
  {
    // RepairInput: the result is homeomorphic to the repaired surface, not to the input.
    vtkNew<vtkPolyData> repaired;
    vtkKappaCVTMeshAdapter::ToPolyData(result.reference, repaired);
    return this->Measure(remeshed, repaired, remeshShare, start, output, false);
  }
  return this->Measure(remeshed, source, remeshShare, start, output);
}

//------------------------------------------------------------------------------
int vtkKappaCVTRemesher::Remesh(const kcvt::TriangleMesh& mesh,
  const kcvt::RemeshParams& params,
  double share,
  kcvt::RemeshResult& result)
{
  return this->RunRemeshPhase(
    [&] { result = kcvt::remesh(mesh, params, kappacvt::ForwardProgress(this, 0.0, share)); });
}

//------------------------------------------------------------------------------
int vtkKappaCVTRemesher::RemeshDistributed(kcvt::TriangleMesh& mesh,
  const kcvt::RemeshParams& params,
  double share,
  kcvt::RemeshResult& result)
{
  // Rank 0 computes the fields and the segmentation; every rank remeshes its share of
  // the pieces; rank 0 stitches. Every rank takes part in every collective call, whatever
  // its status.
  vtkMultiProcessController* ctrl = this->Controller;
  const int nRanks = ctrl->GetNumberOfProcesses();
  const int rank = ctrl->GetLocalProcessId();
  const auto start = Clock::now();
  kcvt::PreparedSurface prepared;
  int ok = 1;
  if (rank == 0)
  {
    ok = this->RunRemeshPhase(
      [&] {
        prepared = kcvt::prepare_remesh(mesh, params, kappacvt::ForwardProgress(this, 0.0, 0.45));
      });
  }
  ctrl->Broadcast(&ok, 1, 0);
  if (ok != 1)
  {
    return rank == 0 ? ok : 1;
  }
  BroadcastPrepared(ctrl, mesh, prepared);

  kcvt::RemeshedPieces mine;
  const int status = this->RunRemeshPhase(
    [&]
    {
      mine = kcvt::remesh_pieces(
        mesh, prepared, params, kappacvt::ForwardProgress(this, 0.45, 0.85 * share), rank, nRanks);
    });
  int failed = status == 1 ? 0 : 1, anyFailed = 0;
  ctrl->AllReduce(&failed, &anyFailed, 1, vtkCommunicator::MAX_OP);
  std::vector<vtkSmartPointer<vtkDataObject>> parts;
  ctrl->Gather(PiecesToPolyData(mine), parts, 0);
  if (anyFailed)
  {
    return status == 1 ? 1 : status;
  }
  if (rank != 0)
  {
    return 1;
  }
  std::vector<kcvt::RemeshedPieces> pieces;
  for (auto& p : parts)
  {
    if (auto* pd = vtkPolyData::SafeDownCast(p))
    {
      pieces.push_back(PiecesFromPolyData(pd));
    }
  }
  kcvt::RemeshedPieces merged = kcvt::merge_remeshed_pieces(pieces);
  merged.report.set(names::Ranks, nRanks);
  return this->RunRemeshPhase(
    [&]
    {
      result = kcvt::finish_remesh(
        mesh, prepared, merged, params, kappacvt::ForwardProgress(this, 0.85 * share, share));
      result.report.set(names::PipelineSeconds, SecondsSince(start));
      result.report.set(names::Method, this->Method);
      result.report.set(names::PaperMode, params.paper_mode ? 1 : 0);
    });
}

//------------------------------------------------------------------------------
int vtkKappaCVTRemesher::RunRemeshPhase(const std::function<void()>& phase)
{
  try
  {
    phase();
    return 1;
  }
  catch (const kcvt::Aborted&)
  {
    return -1; // not an error (VTK's convention): an empty output
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
}

//------------------------------------------------------------------------------
int vtkKappaCVTRemesher::Measure(vtkPolyData* remeshed,
  vtkPolyData* source,
  double begin,
  std::chrono::steady_clock::time_point start,
  vtkPolyData* output,
  bool weld)
{
  vtkNew<vtkRemeshQuality> quality;
  quality->SetNumberOfThreads(this->NumberOfThreads);
  quality->SetWeldPoints(this->WeldPoints && weld);
  quality->SetWeldTolerance(this->WeldTolerance);
  quality->SetInputData(0, remeshed);
  quality->SetInputData(1, source);
  ProgressRelay relay{ this, begin, {} };
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(OnStageEvent);
  cb->SetClientData(&relay);
  quality->AddObserver(vtkCommand::ProgressEvent, cb);
  quality->AddObserver(vtkCommand::ErrorEvent, cb);
  const auto t0 = Clock::now();
  quality->Update();
  const double seconds = SecondsSince(t0);
  if (this->CheckAbort())
  {
    output->Initialize();
    return 1;
  }
  if (!relay.Error.empty())
  {
    vtkErrorMacro("The quality stage failed: " << relay.Error);
    output->Initialize();
    return 0;
  }
  output->ShallowCopy(quality->GetOutput());
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(quality->GetOutput()->GetFieldData());
  // The quality filter reports the weld of the remesh (port 0); the remesher's is its input's.
  for (const char* name : { names::WeldedPoints, names::WeldDroppedFaces })
  {
    if (vtkDataArray* a = remeshed->GetFieldData()->GetArray(name))
    {
      kappacvt::SetFieldValue(fd, name, a->GetTuple1(0));
    }
  }
  kappacvt::SetFieldValue(fd, names::QualitySeconds, seconds);
  kappacvt::SetFieldValue(fd, names::PipelineSeconds, SecondsSince(start));
  output->SetFieldData(fd);
  return 1;
}

//------------------------------------------------------------------------------
void vtkKappaCVTRemesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  os << indent << "LloydIterations: " << this->LloydIterations << "\n";
  os << indent << "LBFGSIterations: " << this->LBFGSIterations << "\n";
  os << indent << "ProjectToSurface: " << this->ProjectToSurface << "\n";
  os << indent << "PreserveBoundary: " << this->PreserveBoundary << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "EnforcePieceTopology: " << this->EnforcePieceTopology << "\n";
  os << indent << "FitToSurface: " << this->FitToSurface << "\n";
  os << indent << "RepairTopology: " << this->RepairTopology << "\n";
  os << indent << "AddSurfaceSamples: " << this->AddSurfaceSamples << "\n";
  os << indent << "RepairInput: " << this->RepairInput << "\n";
  os << indent << "RadiusFactor: " << this->RadiusFactor << "\n";
  os << indent << "CapRadius: " << this->CapRadius << "\n";
  os << indent << "SourceSpacing: " << this->SourceSpacing << "\n";
  os << indent << "SeedAllocation: " << this->SeedAllocation << "\n";
  os << indent << "StitchRelaxIterations: " << this->StitchRelaxIterations << "\n";
  os << indent << "PieceAssembly: " << this->PieceAssembly << "\n";
  os << indent << "PaperMode: " << this->PaperMode << "\n";
  os << indent << "ComputeQuality: " << this->ComputeQuality << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "WeldPoints: " << this->WeldPoints << "\n";
  os << indent << "WeldTolerance: " << this->WeldTolerance << "\n";
  os << indent << "TransferAttributes: " << this->TransferAttributes << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
