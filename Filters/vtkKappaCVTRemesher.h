/**
 * @class   vtkKappaCVTRemesher
 * @brief   The whole κCVT pipeline in one filter: a remesh into NumberOfSamples vertices that
 *          stays homeomorphic to the input where flat sheets pass close to each other.
 *
 * The filter converts its input, merging its coincident points (WeldPoints), and calls
 * Core's kcvt::remesh() (kcvt/remesh.h), which
 * holds the pipeline and its defaults: Method KappaCVT (the default) computes lfs,
 * curvature and the segmentation (what vtkLFSEstimate, vtkJetFittingCurvature and
 * vtkCurvatureDominantSegmentation do), remeshes each segment by restricted CVT with
 * ρ = √κ measured on the whole surface (vtkRestrictedCVT, per segment), stitches the pieces
 * (vtkSegmentStitcher) and fits the result to the input; vtkRemeshQuality then measures it.
 * The baselines of the paper's Table 1 are there too: UniformCVT (ρ = 1) and LFSCVT
 * (ρ = 1/lfs²), one restricted CVT of the whole surface with no segmentation.
 *
 * The output carries the cell arrays `SegmentId`, `StitchFace` (κCVT), `Quality`,
 * `MinAngle` and `NonManifold`, and field data with the metrics of vtkRemeshQuality against
 * the input (when ComputeQuality is on), the stage filters' own field data, and the wall
 * time of each stage: `LFSSeconds`, `CurvatureSeconds`, `SegmentationSeconds`,
 * `CVTSeconds`, `StitchSeconds`, `FitSeconds`, `QualitySeconds`, `PipelineSeconds` (the
 * names are in kcvt/names.h), `WeldedPoints` and `WeldDroppedFaces`; with
 * TransferAttributes, the input's own point and cell arrays too. Progress runs across the stages
 * with the stage's name as progress text; aborting stops the running stage.
 *
 * Distributed (pvbatch or pvserver with several MPI ranks, or any Controller with more
 * than one process): the input, on one rank or partitioned across ranks, is gathered on
 * rank 0 (partitions are welded at their shared points), which computes lfs, curvature and
 * the segmentation; the segmented surface is broadcast, each rank remeshes its share of
 * the segments (dealt by seed count), the pieces are gathered on rank 0, which stitches
 * and measures. The result, on rank 0 (the other ranks output nothing), is identical to
 * the serial one. The baselines (one piece) run on rank 0 alone.
 */
#ifndef vtkKappaCVTRemesher_h
#define vtkKappaCVTRemesher_h

#include "KappaCVTFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <chrono>     // for the start time of Measure
#include <functional> // for RunRemeshPhase

namespace kcvt
{
struct RemeshParams;
struct RemeshResult;
struct TriangleMesh;
}

class vtkMultiProcessController;

class KAPPACVTFILTERS_EXPORT vtkKappaCVTRemesher : public vtkPolyDataAlgorithm
{
public:
  static vtkKappaCVTRemesher* New();
  vtkTypeMacro(vtkKappaCVTRemesher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    KappaCVT = 0,   ///< segmentation + per-segment CVT with ρ = √κ + stitching
    UniformCVT = 1, ///< one CVT with ρ = 1
    LFSCVT = 2      ///< one CVT with ρ = 1/lfs²
  };

  ///@{
  /// The method. Default KappaCVT.
  vtkSetClampMacro(Method, int, KappaCVT, LFSCVT);
  vtkGetMacro(Method, int);
  void SetMethodToKappaCVT() { this->SetMethod(KappaCVT); }
  void SetMethodToUniformCVT() { this->SetMethod(UniformCVT); }
  void SetMethodToLFSCVT() { this->SetMethod(LFSCVT); }
  ///@}

  ///@{
  /// Number of seeds, i.e. output vertices (stitching may split a few). Default 2000.
  vtkSetMacro(NumberOfSamples, int);
  vtkGetMacro(NumberOfSamples, int);
  ///@}

  ///@{
  /// CVT schedule (see vtkRestrictedCVT). Defaults 5 and 30.
  vtkSetClampMacro(LloydIterations, int, 0, 10000);
  vtkGetMacro(LloydIterations, int);
  vtkSetClampMacro(LBFGSIterations, int, 0, 10000);
  vtkGetMacro(LBFGSIterations, int);
  ///@}

  ///@{
  /// Project the output vertices onto the input surface. Default on.
  vtkSetMacro(ProjectToSurface, bool);
  vtkGetMacro(ProjectToSurface, bool);
  vtkBooleanMacro(ProjectToSurface, bool);
  ///@}

  ///@{
  /// Keep the input's border loops: the seeds of the cells along a border loop lie on it,
  /// spaced by a 1D CVT of the density along it, so the output's border vertices are on
  /// the input's border and its border edges follow it; a hole smaller than the spacing
  /// keeps its loop (kcvt::RemeshParams::preserve_boundary, DESIGN §22). PaperMode turns it
  /// off. Default on.
  vtkSetMacro(PreserveBoundary, bool);
  vtkGetMacro(PreserveBoundary, bool);
  vtkBooleanMacro(PreserveBoundary, bool);
  ///@}

  ///@{
  /// Keep the input's sharp creases (kappa-CVT with the dual assembly): edges whose faces'
  /// normals differ by more than this angle (degrees) and their corners get output vertices
  /// on them and output edges along them (kcvt::RemeshParams::feature_angle_deg, DESIGN
  /// §23); corners closer than half a spacing and creases closer than 0.3 of one keep one,
  /// creases shorter than two spacings are not kept. 0 turns it off; PaperMode turns it off.
  /// Default 40. Out of [0, 180]: an error.
  vtkSetMacro(FeatureAngle, double);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// Creases to keep besides the detected ones (optional input port 1): the line cells of a
  /// vtkPolyData whose points are vertices of the input, such as ParaView's Feature Edges
  /// of it (kcvt::RemeshParams::feature_polylines, DESIGN §23.7). A point farther than
  /// 1e-6 of the diagonal from every vertex is an error.
  void SetFeaturesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetFeaturesData(vtkDataObject* lines) { this->SetInputData(1, lines); }
  ///@}

  ///@{
  /// Finally fit the result to the input: vertices offset along their normals so that the
  /// triangles straddle the surface (vtkRestrictedCVT::FitToSurface for the baselines,
  /// vtkSegmentStitcher::FitToSurface after the stitching for κCVT). Default on.
  vtkSetMacro(FitToSurface, bool);
  vtkGetMacro(FitToSurface, bool);
  vtkBooleanMacro(FitToSurface, bool);
  ///@}

  ///@{
  /// Insert seeds where a restricted Voronoi cell is not a disk and re-optimise (Yan et al.
  /// 2009), in every piece of a KappaCVT remesh (the baselines are never repaired: Table 1
  /// counts their errors). The result may have a few more vertices than NumberOfSamples.
  /// Measured on the Table 1 meshes it fixes little (see Benchmarks/table1), so it is off by
  /// default and the output has exactly NumberOfSamples vertices before stitching. Default
  /// off.
  vtkSetMacro(RepairTopology, bool);
  vtkGetMacro(RepairTopology, bool);
  vtkBooleanMacro(RepairTopology, bool);
  ///@}

  ///@{
  /// κCVT: how the remeshed segments become one surface. 0 (Dual, the default): the dual of
  /// the segment-restricted Voronoi partition, refined by inserting seeds until the
  /// partition has the closed-ball property, which makes the result homeomorphic to the
  /// input (field data DualCertified 1; DESIGN §20). 1 (Stitch): the paper's, each
  /// segment's restricted Delaunay triangulation stitched to its neighbours (PaperMode
  /// uses it).
  vtkSetClampMacro(PieceAssembly, int, 0, 1);
  vtkGetMacro(PieceAssembly, int);
  ///@}

  ///@{
  /// κCVT: make each segment's remesh keep the segment's topology: with PieceAssembly Dual,
  /// the closed-ball refinement (off: the N seeds as they are, exactly the paper's count);
  /// with Stitch, before stitching: refine
  /// around short boundary loops and retry pinched segments with more seeds
  /// (vtkRestrictedCVT::RefineShortLoops and TopologyRetries 5). The result then has more
  /// vertices than NumberOfSamples where the segments need them. Off = the paper's fixed
  /// seed count. Default on.
  vtkSetMacro(EnforcePieceTopology, bool);
  vtkGetMacro(EnforcePieceTopology, bool);
  vtkBooleanMacro(EnforcePieceTopology, bool);
  ///@}

  ///@{
  /// Densify triangles coarser than their lfs before computing it
  /// (vtkLFSEstimate::AddSurfaceSamples). A coarse input, refined first, is densified
  /// whatever this says. Default off (DESIGN §19).
  vtkSetMacro(AddSurfaceSamples, bool);
  vtkGetMacro(AddSurfaceSamples, bool);
  vtkBooleanMacro(AddSurfaceSamples, bool);
  ///@}

  ///@{
  /// Repair the input first with CGAL Polygon Mesh Processing (kcvt::repair_mesh: degenerate
  /// faces removed, non-manifold edges and vertices cut apart, coincident borders stitched,
  /// components oriented; the counts go to field data, Repair...). The result is then
  /// measured against the repaired input. Off: a non-manifold input is an error that gives
  /// its counts. Default off.
  vtkSetMacro(RepairInput, bool);
  vtkGetMacro(RepairInput, bool);
  vtkBooleanMacro(RepairInput, bool);
  ///@}

  ///@{
  /// κCVT segmentation: α and the radius cap (see vtkCurvatureDominantSegmentation).
  /// Defaults 1.1 and on.
  vtkSetClampMacro(RadiusFactor, double, 0.01, 100.0);
  vtkGetMacro(RadiusFactor, double);
  vtkSetMacro(CapRadius, bool);
  vtkGetMacro(CapRadius, bool);
  vtkBooleanMacro(CapRadius, bool);
  ///@}

  ///@{
  /// κCVT segmentation: sources at SourceSpacing times r_A (0 = every face is a source, as
  /// in the paper; see vtkCurvatureDominantSegmentation). Default 0.125; PaperMode sets 0.
  vtkSetClampMacro(SourceSpacing, double, 0.0, 1.0);
  vtkGetMacro(SourceSpacing, double);
  ///@}

  ///@{
  /// κCVT: seeds per segment ∝ ∫ρ (0, the paper) or ∫√ρ (1). Default 0.
  vtkSetClampMacro(SeedAllocation, int, 0, 1);
  vtkGetMacro(SeedAllocation, int);
  ///@}

  ///@{
  /// κCVT: relaxation sweeps over the stitches (0 = the paper's stitches). Default 3.
  vtkSetClampMacro(StitchRelaxIterations, int, 0, 1000);
  vtkGetMacro(StitchRelaxIterations, int);
  ///@}

  ///@{
  /// Reproduce the paper as published (kcvt::set_paper_mode): a fixed seed count (no
  /// piece-topology steps, no repair), sweep merging, no radius cap, no sub-cell segment
  /// absorption, greedy zipping, no stitch relaxation, flips or collapses and no surface
  /// fit. When on, it overrides EnforcePieceTopology, RepairTopology, CapRadius,
  /// SourceSpacing, StitchRelaxIterations and FitToSurface. Default off.
  vtkSetMacro(PaperMode, bool);
  vtkGetMacro(PaperMode, bool);
  vtkBooleanMacro(PaperMode, bool);
  ///@}

  ///@{
  /// Measure the result against the input (vtkRemeshQuality). Default on.
  vtkSetMacro(ComputeQuality, bool);
  vtkGetMacro(ComputeQuality, bool);
  vtkBooleanMacro(ComputeQuality, bool);
  ///@}

  ///@{
  /// Seed of the initial sampling. Default 1.
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /**
   * Merge the input's coincident points before remeshing (DESIGN §18): an STL soup or an
   * OBJ split along its texture seams is one surface again. WeldTolerance is relative to the
   * bounding-box diagonal; 0 merges equal coordinates only. Field data WeldedPoints and
   * WeldDroppedFaces say what was merged. Default on, 0.
   */
  vtkSetMacro(WeldPoints, bool);
  vtkGetMacro(WeldPoints, bool);
  vtkBooleanMacro(WeldPoints, bool);
  vtkSetClampMacro(WeldTolerance, double, 0.0, 1.0);
  vtkGetMacro(WeldTolerance, double);
  ///@}

  ///@{
  /**
   * Carry the input's point and cell arrays over to the remesh (DESIGN §18): float and
   * double point arrays are interpolated at each output point's closest input point,
   * other point arrays take the nearest input point's value, cell arrays the value of the
   * input triangle closest to the output triangle's centroid. Names are kept; KappaCVT's
   * own arrays (LFS, SegmentId, ...) are not carried over. Default on.
   */
  vtkSetMacro(TransferAttributes, bool);
  vtkGetMacro(TransferAttributes, bool);
  vtkBooleanMacro(TransferAttributes, bool);
  ///@}

  ///@{
  /// Threads (0 = all cores). The output does not depend on it. Default 0.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// The processes the pieces are distributed over. Default: the global controller (the
  /// MPI ranks under pvbatch or pvserver; nothing or one process in a serial program).
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkKappaCVTRemesher();
  ~vtkKappaCVTRemesher() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  /// The Core parameters of the properties.
  kcvt::RemeshParams MakeParams() const;
  /// kcvt::remesh() on one process. Returns 1 (done), 0 (failed, reported) or -1 (aborted).
  int Remesh(const kcvt::TriangleMesh& mesh,
    const kcvt::RemeshParams& params,
    double share,
    kcvt::RemeshResult& result);
  /// The phases of kcvt::remesh() with the CVT spread over the Controller's processes.
  int RemeshDistributed(kcvt::TriangleMesh& mesh,
    const kcvt::RemeshParams& params,
    double share,
    kcvt::RemeshResult& result);
  /// Runs a Core phase: exceptions become a vtkErrorMacro (0), an abort -1.
  int RunRemeshPhase(const std::function<void()>& phase);
  /// vtkRemeshQuality of the result against the input, into the output. \p weld: weld
  /// coincident points as WeldPoints says (off against a repaired reference, whose
  /// duplicated points are the repair).
  int Measure(vtkPolyData* remeshed,
    vtkPolyData* source,
    double begin,
    std::chrono::steady_clock::time_point start,
    vtkPolyData* output,
    bool weld = true);

  vtkMultiProcessController* Controller = nullptr;

  int Method = KappaCVT;
  int NumberOfSamples = 2000;
  int LloydIterations = 5;
  int LBFGSIterations = 30;
  bool ProjectToSurface = true;
  bool PreserveBoundary = true;
  double FeatureAngle = 40;
  bool FitToSurface = true;
  bool RepairTopology = false;
  bool EnforcePieceTopology = true;
  int PieceAssembly = 0;
  bool AddSurfaceSamples = false;
  bool RepairInput = false;
  double RadiusFactor = 1.1;
  bool CapRadius = true;
  double SourceSpacing = 0.125;
  int SeedAllocation = 0;
  int StitchRelaxIterations = 3;
  bool PaperMode = false;
  bool ComputeQuality = true;
  int RandomSeed = 1;
  bool WeldPoints = true;
  double WeldTolerance = 0.0;
  bool TransferAttributes = true;
  int NumberOfThreads = 0;

private:
  vtkKappaCVTRemesher(const vtkKappaCVTRemesher&) = delete;
  void operator=(const vtkKappaCVTRemesher&) = delete;
};

#endif
