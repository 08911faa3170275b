/**
 * @class   vtkJetFittingCurvature
 * @brief   Principal curvatures and directions of a triangle surface by jet fitting.
 *
 * For every point, a polynomial height field (degree FittingDegree) is fitted by least
 * squares (CGAL's Monge_via_jet_fitting) to the point and its topological rings (never
 * Euclidean neighbours, which jump across thin sheets), rings being added until
 * MinimumNeighbors points are gathered or MaximumRings is reached. The output is a shallow
 * copy of the input with point arrays `Kappa1`, `Kappa2` (signed, Kappa1 >= Kappa2, positive
 * where the surface bends away from its normal: +1/R on a sphere with outward normals),
 * `KappaMax` = max(|Kappa1|, |Kappa2|), `PrincipalDirection1`, `PrincipalDirection2`, and
 * field data `CurvatureFailedFits`, `CurvatureSeconds`.
 *
 * Unlike vtkCurvatures (1-ring angle deficit, 0 where H^2 < K), this gives both signed
 * curvatures and directions with an O(h^2) error at degree 3.
 */
#ifndef vtkJetFittingCurvature_h
#define vtkJetFittingCurvature_h

#include "KappaCVTFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class KAPPACVTFILTERS_EXPORT vtkJetFittingCurvature : public vtkPolyDataAlgorithm
{
public:
  static vtkJetFittingCurvature* New();
  vtkTypeMacro(vtkJetFittingCurvature, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Degree of the fitted polynomial, 2..4 (1 makes the filter fail with an error). Default 3.
  vtkSetClampMacro(FittingDegree, int, 1, 4);
  vtkGetMacro(FittingDegree, int);
  ///@}

  ///@{
  /// Degree of the Monge form, 2..FittingDegree (2 is enough for curvatures; 1 fails:
  /// a Monge form of degree 1 has no curvature). Default 2.
  vtkSetClampMacro(MongeDegree, int, 1, 4);
  vtkGetMacro(MongeDegree, int);
  ///@}

  ///@{
  /// Rings are added until the neighbourhood has this many points. Default 20.
  vtkSetClampMacro(MinimumNeighbors, int, 1, 1000);
  vtkGetMacro(MinimumNeighbors, int);
  ///@}

  ///@{
  /// At most this many rings for MinimumNeighbors. Default 3.
  vtkSetClampMacro(MaximumRings, int, 1, 20);
  vtkGetMacro(MaximumRings, int);
  ///@}

  ///@{
  /**
   * Merge the input's coincident points before computing (DESIGN §18): an STL soup or an
   * OBJ split along its texture seams is one surface again. The output keeps the input's
   * points, with the arrays computed on the welded surface given to every input point.
   * WeldTolerance is relative to the bounding-box diagonal; 0 merges equal coordinates only.
   * Field data WeldedPoints and WeldDroppedFaces say what was merged. Default on, 0.
   */
  vtkSetMacro(WeldPoints, bool);
  vtkGetMacro(WeldPoints, bool);
  vtkBooleanMacro(WeldPoints, bool);
  vtkSetClampMacro(WeldTolerance, double, 0.0, 1.0);
  vtkGetMacro(WeldTolerance, double);
  ///@}

  ///@{
  /// Threads (0 = all cores). The result does not depend on it. Default 0.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkJetFittingCurvature() = default;
  ~vtkJetFittingCurvature() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int FittingDegree = 3;
  int MongeDegree = 2;
  int MinimumNeighbors = 20;
  int MaximumRings = 3;
  bool WeldPoints = true;
  double WeldTolerance = 0.0;
  int NumberOfThreads = 0;

private:
  vtkJetFittingCurvature(const vtkJetFittingCurvature&) = delete;
  void operator=(const vtkJetFittingCurvature&) = delete;
};

#endif
