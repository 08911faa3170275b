/**
 * @class   vtkKappaCVTInputMesh
 * @brief   Private: a filter's input as Core's mesh, welded, with the maps back to it.
 *
 * Every KappaCVT filter converts its input through this class: the mesh Core works on has
 * the input's coincident points merged (kcvt::weld_points, DESIGN §18) unless the filter's
 * WeldPoints is off. The maps take per-point and per-cell arrays from the input to the
 * welded mesh (a welded point reads its representative, the lowest input index of its
 * cluster; a welded face its polygon) and results back to every input point and polygon,
 * so a filter that passes its input through keeps its arrays per input point. The input
 * is never modified.
 */
#ifndef vtkKappaCVTInputMesh_h
#define vtkKappaCVTInputMesh_h

#include "kcvt/mesh.h"
#include "kcvt/weld.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkAbstractArray;
class vtkDataArray;
class vtkFieldData;
class vtkPolyData;

class vtkKappaCVTInputMesh
{
public:
  /**
   * Converts \p input (vtkKappaCVTMeshAdapter::ToTriangleMesh) and, when \p weld, welds it
   * with \p tolerance (relative to the bounding-box diagonal). Returns the conversion's
   * error message, empty on success.
   */
  std::string Convert(vtkPolyData* input, bool weld, double tolerance);

  /// The mesh Core works on.
  const kcvt::TriangleMesh& Mesh() const { return this->Weld.mesh; }
  kcvt::TriangleMesh& Mesh() { return this->Weld.mesh; }
  /// The weld's maps (identity maps when the input was not welded).
  const kcvt::WeldResult& Maps() const { return this->Weld; }
  bool WasWelded() const { return this->WeldAsked; }

  /// Cell id in the input of the polygon that mesh face \p f comes from.
  vtkIdType InputCell(std::size_t f) const
  {
    return this->PolyOffset + static_cast<vtkIdType>(this->Weld.face_origin[f]);
  }

  /// The first component of a per-input-point array, per mesh vertex.
  std::vector<double> GatherPoints(vtkDataArray* a) const;
  /// The first component of a per-input-cell array, per mesh face.
  std::vector<double> GatherCells(vtkDataArray* a) const;
  /// A per-input-point copy of an array with one tuple per mesh vertex (the array itself
  /// when nothing was welded).
  vtkSmartPointer<vtkAbstractArray> ScatterPoints(vtkAbstractArray* perVertex) const;
  /**
   * An array with one tuple per input cell from one with a tuple per mesh face: cells
   * that are not mesh faces (verts, lines, the dropped triangles) get \p fill in every
   * component (the array itself when it already has one tuple per input cell).
   */
  vtkSmartPointer<vtkDataArray> ScatterCells(vtkDataArray* perFace, double fill) const;

  /// WeldedPoints and WeldDroppedFaces (with \p prefix) in \p fd, when the input was welded.
  void AddReport(vtkFieldData* fd, const std::string& prefix = "") const;

private:
  kcvt::WeldResult Weld;
  bool WeldAsked = false;
  vtkIdType PolyOffset = 0;
  vtkIdType InputPoints = 0;
  vtkIdType InputCells = 0;
};

#endif
