#include "vtkKappaCVTOFFWriter.h"

#include "vtkKappaCVTMeshAdapter.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "kcvt/errors.h"
#include "kcvt/mesh_io.h"

#include <cstdio>

vtkStandardNewMacro(vtkKappaCVTOFFWriter);

//------------------------------------------------------------------------------
int vtkKappaCVTOFFWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
void vtkKappaCVTOFFWriter::WriteData()
{
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInput());
  if (this->FileName.empty())
  {
    vtkErrorMacro("No FileName set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  kcvt::TriangleMesh mesh;
  const auto conversion = vtkKappaCVTMeshAdapter::ToTriangleMesh(input, mesh);
  if (!conversion.Error.empty() || conversion.IgnoredLines > 0 || conversion.IgnoredVerts > 0)
  {
    vtkErrorMacro(<< this->FileName << ": OFF holds triangles only; "
                  << (conversion.Error.empty() ? "the input has line or vertex cells"
                                               : conversion.Error));
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  const std::string tmp = this->FileName + ".part";
  try
  {
    kcvt::write_off(mesh, tmp);
  }
  catch (const kcvt::Error& e)
  {
    std::remove(tmp.c_str());
    vtkErrorMacro(<< e.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  if (std::rename(tmp.c_str(), this->FileName.c_str()) != 0)
  {
    std::remove(tmp.c_str());
    vtkErrorMacro(<< this->FileName << ": cannot rename the written file into place");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

//------------------------------------------------------------------------------
void vtkKappaCVTOFFWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
