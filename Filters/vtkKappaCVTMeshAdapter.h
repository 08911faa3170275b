/**
 * @class   vtkKappaCVTMeshAdapter
 * @brief   Private: converts between vtkPolyData and kcvt::TriangleMesh.
 *
 * The only place where the Filters module touches Core's mesh type. Conversion never
 * modifies the vtkPolyData it reads.
 */
#ifndef vtkKappaCVTMeshAdapter_h
#define vtkKappaCVTMeshAdapter_h

#include "kcvt/mesh.h"
#include "vtkType.h"

#include <string>

class vtkPolyData;

class vtkKappaCVTMeshAdapter
{
public:
  /// Outcome of ToTriangleMesh(); Error is empty on success.
  struct Conversion
  {
    std::string Error;
    vtkIdType IgnoredVerts = 0; ///< vertex cells, ignored
    vtkIdType IgnoredLines = 0; ///< line cells, ignored
  };

  /**
   * Copies points and triangles. Polygons with more than three corners and triangle strips
   * are rejected (run vtkTriangleFilter first): Error says so. Vertex and line cells are
   * counted and ignored. Face i of the mesh is polygon i of the input's Polys.
   */
  static Conversion ToTriangleMesh(vtkPolyData* input, kcvt::TriangleMesh& mesh);

  /// Replaces the points and polys of \p output by the mesh (no other arrays).
  static void ToPolyData(const kcvt::TriangleMesh& mesh, vtkPolyData* output);
};

#endif
