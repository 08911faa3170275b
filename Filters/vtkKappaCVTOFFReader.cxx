#include "vtkKappaCVTOFFReader.h"

#include "vtkKappaCVTMeshAdapter.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "kcvt/errors.h"
#include "kcvt/mesh_io.h"

#include <fstream>

vtkStandardNewMacro(vtkKappaCVTOFFReader);

//------------------------------------------------------------------------------
vtkKappaCVTOFFReader::vtkKappaCVTOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
int vtkKappaCVTOFFReader::CanReadFile(const char* filename)
{
  std::ifstream in(filename ? filename : "");
  std::string header;
  return (in >> header) && header.compare(0, 3, "OFF") == 0 ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkKappaCVTOFFReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkKappaCVTOFFReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1; // the whole surface is piece 0
  }
  if (this->FileName.empty())
  {
    vtkErrorMacro("No FileName set.");
    return 0;
  }
  try
  {
    std::size_t split = 0;
    const kcvt::TriangleMesh mesh = kcvt::read_off(this->FileName, &split);
    if (split > 0)
    {
      vtkWarningMacro(<< this->FileName << ": " << split
                      << " polygons with more than three corners were triangulated.");
    }
    vtkKappaCVTMeshAdapter::ToPolyData(mesh, output);
  }
  catch (const kcvt::Error& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkKappaCVTOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
