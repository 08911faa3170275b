#include "vtkKappaCVTRemesher.h"

#include "vtkCurvatureDominantSegmentation.h"
#include "vtkJetFittingCurvature.h"
#include "vtkKappaCVTArrayNames.h"
#include "vtkKappaCVTFilterHelpers.h"
#include "vtkLFSEstimate.h"
#include "vtkRemeshQuality.h"
#include "vtkRestrictedCVT.h"
#include "vtkSegmentStitcher.h"

#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCommunicator.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkStaticCleanPolyData.h"

#include <cctype>
#include <chrono>
#include <iterator>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkKappaCVTRemesher);
vtkCxxSetObjectMacro(vtkKappaCVTRemesher, Controller, vtkMultiProcessController);

namespace
{
/// One stage of the internal pipeline.
struct Stage
{
  vtkAlgorithm* Filter;
  const char* Name;    ///< progress text
  const char* Seconds; ///< field-data name of its wall time
  double Weight;       ///< share of the progress bar
};

/// Forwards a stage's progress into [Begin, End] of the remesher's, and the remesher's
/// abort request into the stage.
struct ProgressRelay
{
  vtkKappaCVTRemesher* Owner;
  double Begin, End;
  std::string Name;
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
  const std::string text =
    relay->Name + (stage->GetProgressText() ? std::string(": ") + stage->GetProgressText() : "");
  relay->Owner->SetProgressText(text.c_str());
  relay->Owner->UpdateProgress(relay->Begin + (relay->End - relay->Begin) * p);
  if (relay->Owner->CheckAbort())
  {
    stage->SetAbortExecute(1);
  }
}

/// Runs one stage with its progress mapped to [begin, end] of the owner's; records its wall
/// time. Returns 1 when done, 0 when it failed (the error is reported on the owner), -1
/// when the user aborted.
int RunStage(vtkKappaCVTRemesher* owner,
  const Stage& s,
  double begin,
  double end,
  std::vector<std::pair<const char*, double>>& seconds)
{
  ProgressRelay relay{ owner, begin, end, s.Name, {} };
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(OnStageEvent);
  cb->SetClientData(&relay);
  const unsigned long progressTag = s.Filter->AddObserver(vtkCommand::ProgressEvent, cb);
  const unsigned long errorTag = s.Filter->AddObserver(vtkCommand::ErrorEvent, cb);
  const auto t0 = std::chrono::steady_clock::now();
  s.Filter->Update();
  seconds.emplace_back(
    s.Seconds, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  s.Filter->RemoveObserver(progressTag);
  s.Filter->RemoveObserver(errorTag);
  if (owner->CheckAbort())
  {
    return -1;
  }
  if (!relay.Error.empty())
  {
    vtkErrorWithObjectMacro(owner, "The " << s.Name << " stage failed: " << relay.Error);
    return 0;
  }
  return 1;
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
}

//------------------------------------------------------------------------------
vtkKappaCVTRemesher::vtkKappaCVTRemesher()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkKappaCVTRemesher::~vtkKappaCVTRemesher()
{
  this->SetController(nullptr);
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
  if (nRanks > 1)
  {
    source->ShallowCopy(GatherSurface(ctrl, input));
  }
  else
  {
    source->ShallowCopy(input);
  }
  const bool distributed = nRanks > 1 && this->Method == KappaCVT;
  if (nRanks > 1 && !distributed && rank != 0)
  {
    return 1; // the baselines are one piece: rank 0 does it all
  }

  vtkNew<vtkLFSEstimate> lfs;
  vtkNew<vtkJetFittingCurvature> curvature;
  vtkNew<vtkCurvatureDominantSegmentation> segmentation;
  vtkNew<vtkRestrictedCVT> cvt;
  vtkNew<vtkSegmentStitcher> stitcher;
  vtkNew<vtkRemeshQuality> quality;

  lfs->SetAddSurfaceSamples(this->AddSurfaceSamples);
  curvature->SetNumberOfThreads(this->NumberOfThreads);
  lfs->SetNumberOfThreads(this->NumberOfThreads);
  segmentation->SetNumberOfThreads(this->NumberOfThreads);
  segmentation->SetNumberOfSamples(std::max(4, this->NumberOfSamples));
  segmentation->SetRadiusFactor(this->RadiusFactor);
  segmentation->SetCapRadius(this->CapRadius);
  cvt->SetNumberOfSamples(this->NumberOfSamples);
  cvt->SetLloydIterations(this->LloydIterations);
  cvt->SetLBFGSIterations(this->LBFGSIterations);
  cvt->SetProjectToSurface(this->ProjectToSurface);
  // κCVT fits once, after the stitching; the baselines fit their one piece.
  cvt->SetFitToSurface(this->FitToSurface && this->Method != KappaCVT);
  stitcher->SetFitToSurface(this->FitToSurface);
  stitcher->SetNumberOfThreads(this->NumberOfThreads);
  cvt->SetRandomSeed(this->RandomSeed);
  cvt->SetNumberOfThreads(this->NumberOfThreads);
  cvt->SetSeedAllocation(this->SeedAllocation);
  cvt->SetRepairTopology(this->RepairTopology && this->Method == KappaCVT);
  cvt->SetRefineShortLoops(this->EnforcePieceTopology);
  cvt->SetTopologyRetries(this->EnforcePieceTopology ? 5 : 0);
  stitcher->SetRelaxIterations(this->StitchRelaxIterations);
  quality->SetNumberOfThreads(this->NumberOfThreads);

  std::vector<Stage> stages;
  vtkAlgorithm* last = nullptr;
  if (this->Method == KappaCVT)
  {
    lfs->SetInputData(source);
    curvature->SetInputConnection(lfs->GetOutputPort());
    segmentation->SetInputConnection(curvature->GetOutputPort());
    cvt->SetInputConnection(segmentation->GetOutputPort(0));
    cvt->SetDensityModeToSqrtCurvature();
    cvt->SetPerSegment(true);
    stitcher->SetInputConnection(0, cvt->GetOutputPort());
    stitcher->SetInputConnection(1, segmentation->GetOutputPort(0));
    stages = { { lfs, "lfs", "LFSSeconds", 0.1 },
      { curvature, "curvature", "CurvatureSeconds", 0.1 },
      { segmentation, "segmentation", "SegmentationSeconds", 0.25 },
      { cvt, "cvt", "CVTSeconds", 0.4 },
      { stitcher, "stitching", "StitchSeconds", 0.1 } };
    last = stitcher;
  }
  else if (this->Method == LFSCVT)
  {
    lfs->SetInputData(source);
    cvt->SetInputConnection(lfs->GetOutputPort());
    cvt->SetDensityModeToInverseLFSSquared();
    cvt->SetPerSegment(false);
    stages = { { lfs, "lfs", "LFSSeconds", 0.2 }, { cvt, "cvt", "CVTSeconds", 0.7 } };
    last = cvt;
  }
  else
  {
    cvt->SetInputData(source);
    cvt->SetDensityModeToUniform();
    cvt->SetPerSegment(false);
    stages = { { cvt, "cvt", "CVTSeconds", 0.9 } };
    last = cvt;
  }
  if (this->ComputeQuality)
  {
    quality->SetInputConnection(0, last->GetOutputPort());
    quality->SetInputData(1, source);
    stages.push_back({ quality, "quality", "QualitySeconds", 0.1 });
    last = quality;
  }

  double total = 0;
  for (const Stage& s : stages)
  {
    total += s.Weight;
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::pair<const char*, double>> seconds;
  double begin = 0;
  // Distributed kappa-CVT: rank 0 runs lfs, curvature and segmentation (stages 0-2), every
  // rank its share of the CVT (stage 3), rank 0 the stitcher and the quality.
  for (std::size_t i = 0; i < stages.size(); ++i)
  {
    const Stage& s = stages[i];
    const double b0 = begin / total, b1 = (begin + s.Weight) / total;
    begin += s.Weight;
    if (distributed && i == 3)
    {
      // Broadcast the segmented surface (or the news that rank 0 failed).
      int ok = rank == 0 ? 1 : 0;
      ctrl->Broadcast(&ok, 1, 0);
      if (!ok)
      {
        output->Initialize();
        return rank == 0 ? 0 : 1;
      }
      vtkNew<vtkPolyData> segmented;
      if (rank == 0)
      {
        segmented->ShallowCopy(segmentation->GetOutput(0));
      }
      ctrl->Broadcast(segmented, 0);
      cvt->SetInputData(segmented);
      cvt->SetPartitionIndex(rank);
      cvt->SetPartitionCount(nRanks);
      const int status = RunStage(this, s, b0, b1, seconds);
      // Gather the pieces on rank 0 (every rank takes part, whatever its status).
      vtkNew<vtkPolyData> mine;
      if (status == 1)
      {
        mine->ShallowCopy(cvt->GetOutput());
      }
      int failed = status == 1 ? 0 : 1, anyFailed = 0;
      ctrl->AllReduce(&failed, &anyFailed, 1, vtkCommunicator::MAX_OP);
      std::vector<vtkSmartPointer<vtkDataObject>> parts;
      ctrl->Gather(mine, parts, 0);
      if (anyFailed)
      {
        output->Initialize();
        return status == 0 ? 0 : 1;
      }
      if (rank != 0)
      {
        output->Initialize();
        return 1;
      }
      vtkNew<vtkAppendPolyData> append;
      // The per-piece counters of vtkRestrictedCVT's field data add up over the ranks.
      const char* const summed[] = { "NumberOfSeeds",
        "TBPViolations",
        "DuplicateTriangles",
        "SeedsAdded",
        "ShortLoops",
        "NarrowBandPoints",
        "LoopSeeds",
        "RetriedPieces",
        "RetrySeeds",
        "PieceTopologyMismatches" };
      constexpr int nSummed = static_cast<int>(std::size(summed));
      double sums[nSummed] = {};
      for (auto& p : parts)
      {
        auto* pd = vtkPolyData::SafeDownCast(p);
        if (pd && pd->GetNumberOfCells() > 0)
        {
          append->AddInputData(pd);
          for (int k = 0; k < nSummed; ++k)
          {
            if (vtkDataArray* a = pd->GetFieldData()->GetArray(summed[k]))
            {
              sums[k] += a->GetTuple1(0);
            }
          }
        }
      }
      append->Update();
      vtkNew<vtkPolyData> pieces;
      pieces->ShallowCopy(append->GetOutput());
      vtkNew<vtkFieldData> pfd;
      for (int k = 0; k < nSummed; ++k)
      {
        kappacvt::SetFieldValue(pfd, summed[k], sums[k]);
      }
      kappacvt::SetFieldValue(pfd, "Ranks", nRanks);
      pieces->SetFieldData(pfd);
      stitcher->SetInputData(0, pieces);
      continue;
    }
    if (distributed && rank != 0)
    {
      continue; // only the CVT stage runs on every rank
    }
    const int status = RunStage(this, s, b0, b1, seconds);
    if (status != 1)
    {
      if (distributed && i < 3)
      {
        int ok = 0;
        ctrl->Broadcast(&ok, 1, 0); // release the other ranks
      }
      output->Initialize();
      return status == 0 ? 0 : 1;
    }
  }

  vtkPolyData* result = vtkPolyData::SafeDownCast(last->GetOutputDataObject(0));
  output->ShallowCopy(result);
  if (!output->GetCellData()->GetArray(kappacvt::arrays::SegmentId))
  {
    // One piece: every face belongs to segment 0.
    vtkNew<vtkIntArray> seg;
    seg->SetName(kappacvt::arrays::SegmentId);
    seg->SetNumberOfTuples(output->GetNumberOfCells());
    seg->Fill(0);
    output->GetCellData()->AddArray(seg);
  }
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(result->GetFieldData());
  if (this->Method == KappaCVT)
  {
    vtkFieldData* sfd = segmentation->GetOutput(0)->GetFieldData();
    for (const char* name : { "NumberOfSegments", "IncompatiblePairs", "FlaggedSegments" })
    {
      if (vtkDataArray* a = sfd->GetArray(name))
      {
        fd->AddArray(a);
      }
    }
  }
  for (const auto& [name, value] : seconds)
  {
    kappacvt::SetFieldValue(fd, name, value);
  }
  kappacvt::SetFieldValue(fd,
    "PipelineSeconds",
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  kappacvt::SetFieldValue(fd, "Method", this->Method);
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
  os << indent << "EnforcePieceTopology: " << this->EnforcePieceTopology << "\n";
  os << indent << "FitToSurface: " << this->FitToSurface << "\n";
  os << indent << "RepairTopology: " << this->RepairTopology << "\n";
  os << indent << "AddSurfaceSamples: " << this->AddSurfaceSamples << "\n";
  os << indent << "RadiusFactor: " << this->RadiusFactor << "\n";
  os << indent << "CapRadius: " << this->CapRadius << "\n";
  os << indent << "SeedAllocation: " << this->SeedAllocation << "\n";
  os << indent << "StitchRelaxIterations: " << this->StitchRelaxIterations << "\n";
  os << indent << "ComputeQuality: " << this->ComputeQuality << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
