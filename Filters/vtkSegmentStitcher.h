/**
 * @class   vtkSegmentStitcher
 * @brief   Stitches separately remeshed segments back into one oriented manifold.
 *
 * Input port 0: the remeshed pieces, e.g. vtkRestrictedCVT's output with PerSegment on:
 * triangles with the cell array `SegmentId`, each piece with its own vertices. Input port 1:
 * the segmented original surface (vtkCurvatureDominantSegmentation's output, cell array
 * `SegmentId`), whose junctions and boundary arcs say which pieces meet where.
 *
 * At every junction a connector polygon joins one boundary vertex of each piece meeting
 * there, chosen by the paper's cost Σ area·Q^-γ over the connector and a few zip triangles;
 * between connectors, and around closed boundary loops, the gap between two pieces is
 * filled by the minimum-cost strip (dynamic programming; the paper's greedy walk as an
 * option). Gaps left over are filled by a min-cost polygon triangulation. Finally the
 * vertices of the stitch triangles are relaxed on the surface to raise their worst angles
 * (beyond the paper: its future work).
 *
 * The output is checked, not trusted: field data has `Homeomorphic`, `EulerCharacteristic`
 * and `ReferenceEulerCharacteristic`, `NonManifoldEdges`, `NonManifoldVertices`,
 * `BoundaryEdges`, `Orientable`, the counts `Connectors`, `Strips`, `CyclicStrips`,
 * `FallbackHoles`, `OpenHoles`, `BowtiesSplit`, `EmptyPieces`, the stitch quality
 * `StitchQ_min`, `StitchTheta_min` (and before relaxation), `StitchSeconds`, and a string
 * array `StitchMessages` naming every defect. Cell arrays: `SegmentId` and `StitchFace`
 * (0 piece, 1 strip, 2 connector, 3 fallback fill).
 */
#ifndef vtkSegmentStitcher_h
#define vtkSegmentStitcher_h

#include "KappaCVTFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class KAPPACVTFILTERS_EXPORT vtkSegmentStitcher : public vtkPolyDataAlgorithm
{
public:
  static vtkSegmentStitcher* New();
  vtkTypeMacro(vtkSegmentStitcher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ZipMethods
  {
    Optimal = 0, ///< minimum-cost strip by dynamic programming
    Greedy = 1   ///< the paper's walk
  };

  /// Connects the segmented original surface (input port 1).
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSurfaceData(vtkDataObject* data) { this->SetInputData(1, data); }

  ///@{
  /// γ of the cost area · Q^-γ (paper eq. 6). Default 0.5.
  vtkSetClampMacro(Gamma, double, 0.0, 10.0);
  vtkGetMacro(Gamma, double);
  ///@}

  ///@{
  /// Candidate vertices per further piece of a connector (n_α). Default 4.
  vtkSetClampMacro(CandidatesPerPiece, int, 1, 64);
  vtkGetMacro(CandidatesPerPiece, int);
  ///@}

  ///@{
  /// Zip triangles per arc looked ahead when scoring a connector (n_β). Default 5.
  vtkSetClampMacro(LookAhead, int, 0, 64);
  vtkGetMacro(LookAhead, int);
  ///@}

  ///@{
  /// How a strip is triangulated. Default Optimal.
  vtkSetClampMacro(ZipMethod, int, Optimal, Greedy);
  vtkGetMacro(ZipMethod, int);
  ///@}

  ///@{
  /// Duplicate piece vertices whose faces form several fans (bow ties). Default on.
  vtkSetMacro(SplitBowties, bool);
  vtkGetMacro(SplitBowties, bool);
  vtkBooleanMacro(SplitBowties, bool);
  ///@}

  ///@{
  /// Fill gaps the strips did not close with a min-cost polygon triangulation. Default on.
  vtkSetMacro(FillRemainingHoles, bool);
  vtkGetMacro(FillRemainingHoles, bool);
  vtkBooleanMacro(FillRemainingHoles, bool);
  ///@}

  ///@{
  /// Relaxation sweeps over the stitch vertices (0 = off). After them, needle triangles
  /// lose their shortest edge and the edges of triangles with Q < 0.7 are flipped where that
  /// raises the worse quality of the two triangles; both may change faces of the pieces next
  /// to the stitches too, not only stitch triangles (topology unchanged; field data
  /// `StitchCollapses`, `StitchFlips`), then the sweeps run again. 0 = the paper's stitches,
  /// untouched. Default 3.
  vtkSetClampMacro(RelaxIterations, int, 0, 1000);
  vtkGetMacro(RelaxIterations, int);
  ///@}

  ///@{
  /// Finally offset the vertices along their normals so that the result fits the surface
  /// in the least-squares sense (its triangles straddle it instead of cutting chords
  /// under it; about half the distance to the surface on smooth parts, see
  /// kcvt::fit_to_surface). Border vertices stay; the connectivity never changes. Field
  /// data: `FitSeconds`, `FitMaxDisplacement`, `FitRevertedVertices`. Default on.
  vtkSetMacro(FitToSurface, bool);
  vtkGetMacro(FitToSurface, bool);
  vtkBooleanMacro(FitToSurface, bool);
  ///@}

  ///@{
  /**
   * Merge the coincident points of the segmented surface (port 1) before stitching
   * (DESIGN §18), as the stages before it did. WeldTolerance is relative to its
   * bounding-box diagonal; 0 merges equal coordinates only. Default on, 0.
   */
  vtkSetMacro(WeldPoints, bool);
  vtkGetMacro(WeldPoints, bool);
  vtkBooleanMacro(WeldPoints, bool);
  vtkSetClampMacro(WeldTolerance, double, 0.0, 1.0);
  vtkGetMacro(WeldTolerance, double);
  ///@}

  ///@{
  /**
   * Carry the point and cell arrays of the segmented surface (port 1) over to the remesh (DESIGN
   * §18): float and double point arrays are interpolated at each output point's closest surface
   * point, other point arrays take the nearest surface point's value, cell arrays the value of the
   * surface triangle closest to the output triangle's centroid. Names are kept; KappaCVT's
   * own arrays (LFS, SegmentId, ...) are not carried over. Default on.
   */
  vtkSetMacro(TransferAttributes, bool);
  vtkGetMacro(TransferAttributes, bool);
  vtkBooleanMacro(TransferAttributes, bool);
  ///@}

  ///@{
  /// Threads of the surface fit (0 = all cores). The output does not depend on it.
  /// Default 0.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkSegmentStitcher();
  ~vtkSegmentStitcher() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Gamma = 0.5;
  int CandidatesPerPiece = 4;
  int LookAhead = 5;
  int ZipMethod = Optimal;
  bool SplitBowties = true;
  bool FillRemainingHoles = true;
  int RelaxIterations = 3;
  bool FitToSurface = true;
  bool WeldPoints = true;
  double WeldTolerance = 0.0;
  bool TransferAttributes = true;
  int NumberOfThreads = 0;

private:
  vtkSegmentStitcher(const vtkSegmentStitcher&) = delete;
  void operator=(const vtkSegmentStitcher&) = delete;
};

#endif
