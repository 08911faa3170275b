/**
 * @class   vtkKappaCVTOFFReader
 * @brief   Reads Object File Format (.off) surfaces, the format of the CGAL test meshes.
 *
 * VTK and ParaView 5.11 have no OFF reader. This one reads the whole OFF family through
 * kcvt::read_off_contents (DESIGN §17): `[ST][C][N][4][n]OFF` headers, ASCII or `OFF BINARY`,
 * `#` comments. Vertex colours (COFF) become the unsigned char RGB(A) point array `Colors`;
 * normals, texture coordinates and face colours are skipped; polygons with more than three
 * corners are fan-triangulated with a warning. A header whose counts the file cannot hold is
 * an error before anything is allocated.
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

  /// 1 when the first word after the comments names an OFF variant (ParaView's reader
  /// factory uses this).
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
