/**
 * @class   vtkKappaCVTOFFReader
 * @brief   Reads Object File Format (.off) surfaces, the format of the CGAL test meshes.
 *
 * VTK and ParaView 5.11 have no OFF reader. This one reads ASCII OFF (comments allowed);
 * polygons with more than three corners are fan-triangulated with a warning. COFF/NOFF and
 * binary OFF are reported as errors.
 *
 * In a parallel pipeline (pvbatch, pvserver with several ranks) the whole surface goes to
 * piece 0 and the other pieces are empty, so that the data is not duplicated on every rank.
 */
#ifndef vtkKappaCVTOFFReader_h
#define vtkKappaCVTOFFReader_h

#include "KappaCVTFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string>

class KAPPACVTFILTERS_EXPORT vtkKappaCVTOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkKappaCVTOFFReader* New();
  vtkTypeMacro(vtkKappaCVTOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default none.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// 1 when the file starts with an OFF header (ParaView's reader factory uses this).
  int CanReadFile(const char* filename);

protected:
  vtkKappaCVTOFFReader();
  ~vtkKappaCVTOFFReader() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkKappaCVTOFFReader(const vtkKappaCVTOFFReader&) = delete;
  void operator=(const vtkKappaCVTOFFReader&) = delete;
};

#endif
