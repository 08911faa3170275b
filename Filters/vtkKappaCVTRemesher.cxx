#include "vtkKappaCVTRemesher.h"

#include "vtkCurvatureDominantSegmentation.h"
#include "vtkJetFittingCurvature.h"
#include "vtkKappaCVTArrayNames.h"
#include "vtkKappaCVTFilterHelpers.h"
#include "vtkLFSEstimate.h"
#include "vtkRemeshQuality.h"
#include "vtkRestrictedCVT.h"
#include "vtkSegmentStitcher.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"

#include <chrono>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkKappaCVTRemesher);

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
      relay->Error = static_cast<const char*>(callData);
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
}

//------------------------------------------------------------------------------
int vtkKappaCVTRemesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkNew<vtkPolyData> source;
  source->ShallowCopy(input);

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
  cvt->SetRandomSeed(this->RandomSeed);
  cvt->SetNumberOfThreads(this->NumberOfThreads);
  cvt->SetSeedAllocation(this->SeedAllocation);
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
    stages = { { lfs, "lfs", "LFSSeconds", 0.1 }, { curvature, "curvature", "CurvatureSeconds", 0.1 },
      { segmentation, "segmentation", "SegmentationSeconds", 0.25 },
      { cvt, "cvt", "CVTSeconds", 0.4 }, { stitcher, "stitching", "StitchSeconds", 0.1 } };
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
  for (const Stage& s : stages)
  {
    ProgressRelay relay{ this, begin / total, (begin + s.Weight) / total, s.Name, {} };
    begin += s.Weight;
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback(OnStageEvent);
    cb->SetClientData(&relay);
    const unsigned long progressTag = s.Filter->AddObserver(vtkCommand::ProgressEvent, cb);
    const unsigned long errorTag = s.Filter->AddObserver(vtkCommand::ErrorEvent, cb);
    const auto t0 = std::chrono::steady_clock::now();
    s.Filter->Update();
    seconds.emplace_back(s.Seconds, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    s.Filter->RemoveObserver(progressTag);
    s.Filter->RemoveObserver(errorTag);
    if (this->CheckAbort())
    {
      output->Initialize();
      return 1;
    }
    if (!relay.Error.empty())
    {
      vtkErrorMacro("The " << s.Name << " stage failed: " << relay.Error);
      output->Initialize();
      return 0;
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
  kappacvt::SetFieldValue(fd, "PipelineSeconds",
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
  os << indent << "AddSurfaceSamples: " << this->AddSurfaceSamples << "\n";
  os << indent << "RadiusFactor: " << this->RadiusFactor << "\n";
  os << indent << "CapRadius: " << this->CapRadius << "\n";
  os << indent << "SeedAllocation: " << this->SeedAllocation << "\n";
  os << indent << "StitchRelaxIterations: " << this->StitchRelaxIterations << "\n";
  os << indent << "ComputeQuality: " << this->ComputeQuality << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
