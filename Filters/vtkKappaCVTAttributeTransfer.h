/**
 * @class   vtkKappaCVTAttributeTransfer
 * @brief   Private: carries the point and cell arrays of a filter's input onto its remesh.
 *
 * DESIGN §18. Core (kcvt::transfer_attributes) finds, for each output point, the closest
 * input triangle and the barycentric coordinates of the closest point on it, and for each
 * output triangle the input triangle closest to its centroid. This class applies that to
 * every array of the input, whatever its type and number of components: float and double
 * point arrays are interpolated (vtkAbstractArray::InterpolateTuple on the triangle's
 * three input points), every other point array (integers, colours, strings) takes the value
 * of the nearest of those three points, and cell arrays the value of the closest triangle.
 *
 * Names and attribute roles (active scalars, normals, texture coordinates) are kept;
 * interpolated normals are not renormalised. Not transferred: unnamed arrays, arrays whose tuple
 * count does not match the input, arrays of a name the output already has, and the stages' own
 * arrays (kcvt::names::is_stage_array: LFS, SegmentId, ...), which describe the input, not the
 * remesh.
 */
#ifndef vtkKappaCVTAttributeTransfer_h
#define vtkKappaCVTAttributeTransfer_h

class vtkKappaCVTInputMesh;
class vtkPolyData;

class vtkKappaCVTAttributeTransfer
{
public:
  /**
   * Adds \p input's arrays to \p output's point and cell data. \p mesh is the input as the
   * filter converted it (welded or not); \p output holds triangles only. Throws what
   * kcvt::transfer_attributes throws.
   */
  static void Apply(vtkPolyData* input,
    const vtkKappaCVTInputMesh& mesh,
    vtkPolyData* output,
    int threads);
};

#endif
