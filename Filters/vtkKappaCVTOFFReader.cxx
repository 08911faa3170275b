#include "vtkKappaCVTOFFReader.h"

#include "vtkKappaCVTMeshAdapter.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include "kcvt/errors.h"
#include "kcvt/mesh_io.h"
#include "kcvt/names.h"

#include <cmath>
#include <fstream>

vtkStandardNewMacro(vtkKappaCVTOFFReader);

namespace
{
// The file's vertex colours as unsigned char RGB(A) (what ParaView maps directly).
void AddColors(const kcvt::OFFContents& contents, vtkPolyData* output)
{
  if (contents.colors.empty())
  {
    return;
  }
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName(kcvt::names::Colors);
  colors->SetNumberOfComponents(contents.color_components);
  colors->SetNumberOfTuples(static_cast<vtkIdType>(contents.colors.size()));
  for (std::size_t i = 0; i < contents.colors.size(); ++i)
  {
    for (int k = 0; k < contents.color_components; ++k)
    {
      colors->SetTypedComponent(static_cast<vtkIdType>(i),
        k,
        static_cast<unsigned char>(std::lround(255 * contents.colors[i][k])));
    }
  }
  output->GetPointData()->AddArray(colors);
}
}

//------------------------------------------------------------------------------
vtkKappaCVTOFFReader::vtkKappaCVTOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
int vtkKappaCVTOFFReader::CanReadFile(const char* filename)
{
  // The first word that is not a comment holds "OFF" ([ST][C][N][4][n]OFF).
  std::ifstream in(filename ? filename : "");
  std::string word;
  while (in >> word && word[0] == '#')
  {
    in.ignore(1 << 20, '\n');
  }
  return in && word.find("OFF") != std::string::npos ? 1 : 0;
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
    const kcvt::OFFContents contents = kcvt::read_off_contents(this->FileName);
    if (contents.polygons_split > 0)
    {
      vtkWarningMacro(<< this->FileName << ": " << contents.polygons_split
                      << " polygons with more than three corners were triangulated.");
    }
    vtkKappaCVTMeshAdapter::ToPolyData(contents.mesh, output);
    AddColors(contents, output);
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
