/**
 * @class   vtkRemeshQuality
 * @brief   Measures a remeshed surface against its reference, as the paper's Table 1 does.
 *
 * Input port 0 is the remeshed surface W, input port 1 the reference surface S (both
 * triangle vtkPolyData). The output is a shallow copy of W with cell arrays `Quality`
 * (Q = 6/sqrt(3) * inradius / longest edge), `MinAngle` (degrees) and `NonManifold`
 * (1 where the face touches a non-manifold edge or vertex), and field data with one
 * single-value array per metric:
 *
 * - `errors` (faces touching a non-manifold edge or vertex), `NonManifoldEdges`,
 *   `NonManifoldVertices`;
 * - topology of W and of S (`Reference` prefix): `Vertices`, `Faces`, `Components`,
 *   `BoundaryEdges`, `BoundaryLoops`, `EulerCharacteristic`, `Orientable`;
 *   `Homeomorphic` (W manifold and orientable, same components, boundary loops and Euler
 *   characteristic as S);
 * - `H_mean`, `H_RMS`, `H_max`: distance S -> W over S's bounding-box diagonal, from a
 *   deterministic Metro-style sampling; `H_mean_WS`, `H_RMS_WS`, `H_max_WS` for W -> S;
 * - `FeatureEdges` (sharp edges of S: dihedral angle deviation above FeatureAngle),
 *   `FeatureDistance_mean` (length-weighted) and `FeatureDistance_max`: distance from
 *   evenly spaced samples along those edges to W, over S's bounding-box diagonal (0 when
 *   S has none);
 * - `BorderDistance_max`: the largest distance from a border vertex of W to S's border,
 *   over the same diagonal, and `BorderVerticesOff`, how many are farther than 1e-6 of it
 *   (every border vertex of W when S is closed);
 * - `Q_min`, `Q_ave`, `theta_min`, `theta_min_ave` (degrees); `Seconds`.
 *
 * Neither input is modified. Non-triangle polygons are an error (triangulate first).
 */
#ifndef vtkRemeshQuality_h
#define vtkRemeshQuality_h

#include "KappaCVTFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class KAPPACVTFILTERS_EXPORT vtkRemeshQuality : public vtkPolyDataAlgorithm
{
public:
  static vtkRemeshQuality* New();
  vtkTypeMacro(vtkRemeshQuality, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Connects the reference surface S (input port 1).
  void SetReferenceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetReferenceData(vtkDataObject* data) { this->SetInputData(1, data); }

  ///@{
  /// Samples per face of the larger mesh for the distances (Metro's default). Default 10.
  vtkSetClampMacro(SamplesPerFace, double, 1.0, 1000.0);
  vtkGetMacro(SamplesPerFace, double);
  ///@}

  ///@{
  /**
   * The sharp edges of the reference whose distance to the remesh is measured
   * (FeatureDistance_*): edges whose two face normals are more than this apart, in
   * degrees (kcvt/features.h); 0 measures none. Default 40.
   */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// Also compute the distance W -> S (H_*_WS). Default on.
  vtkSetMacro(ComputeReverseDistance, bool);
  vtkGetMacro(ComputeReverseDistance, bool);
  vtkBooleanMacro(ComputeReverseDistance, bool);
  ///@}

  ///@{
  /**
   * Merge the coincident points of both inputs before measuring (DESIGN §18): a soup is
   * measured as the surface it describes. WeldTolerance is relative to each input's
   * bounding-box diagonal; 0 merges equal coordinates only. Field data WeldedPoints
   * (port 0) and ReferenceWeldedPoints (port 1). The cell arrays stay per input cell.
   * Default on, 0.
   */
  vtkSetMacro(WeldPoints, bool);
  vtkGetMacro(WeldPoints, bool);
  vtkBooleanMacro(WeldPoints, bool);
  vtkSetClampMacro(WeldTolerance, double, 0.0, 1.0);
  vtkGetMacro(WeldTolerance, double);
  ///@}

  ///@{
  /// Threads for the distance queries; 0 uses all cores. Results do not depend on it.
  /// Default 0.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkRemeshQuality();
  ~vtkRemeshQuality() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SamplesPerFace = 10.0;
  double FeatureAngle = 40.0;
  bool ComputeReverseDistance = true;
  bool WeldPoints = true;
  double WeldTolerance = 0.0;
  int NumberOfThreads = 0;

private:
  vtkRemeshQuality(const vtkRemeshQuality&) = delete;
  void operator=(const vtkRemeshQuality&) = delete;
};

#endif
