/**
 * @class   vtkKappaCVTOFFWriter
 * @brief   Writes the triangles of a vtkPolyData as an ASCII .off file (full precision).
 *
 * Polygons that are not triangles, strips, lines and vertices are an error: triangulate
 * first. The file is written to a temporary name and renamed, so a failed write never
 * leaves a half-written file behind.
 */
#ifndef vtkKappaCVTOFFWriter_h
#define vtkKappaCVTOFFWriter_h

#include "KappaCVTFiltersModule.h" // for export macro
#include "vtkWriter.h"

#include <string>

class vtkPolyData;

class KAPPACVTFILTERS_EXPORT vtkKappaCVTOFFWriter : public vtkWriter
{
public:
  static vtkKappaCVTOFFWriter* New();
  vtkTypeMacro(vtkKappaCVTOFFWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write. Default none.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

protected:
  vtkKappaCVTOFFWriter() = default;
  ~vtkKappaCVTOFFWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;

private:
  vtkKappaCVTOFFWriter(const vtkKappaCVTOFFWriter&) = delete;
  void operator=(const vtkKappaCVTOFFWriter&) = delete;
};

#endif
