/**
 * @class   vtkOFFWriter
 * @brief   Writes the triangles of a vtkPolyData as an ASCII .off file (full precision).
 *
 * Polygons that are not triangles, strips, lines and vertices are an error: triangulate
 * first. The file is written to a temporary name and renamed, so a failed write never
 * leaves a half-written file behind.
 */
#ifndef vtkOFFWriter_h
#define vtkOFFWriter_h

#include "KappaCVTFiltersModule.h" // for export macro
#include "vtkWriter.h"

#include <string>

class vtkPolyData;

class KAPPACVTFILTERS_EXPORT vtkOFFWriter : public vtkWriter
{
public:
  static vtkOFFWriter* New();
  vtkTypeMacro(vtkOFFWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to write. Default none.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

protected:
  vtkOFFWriter() = default;
  ~vtkOFFWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  std::string FileName;

private:
  vtkOFFWriter(const vtkOFFWriter&) = delete;
  void operator=(const vtkOFFWriter&) = delete;
};

#endif
