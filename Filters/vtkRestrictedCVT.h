/**
 * @class   vtkRestrictedCVT
 * @brief   Remeshes a triangle surface by a centroidal Voronoi tessellation restricted to it.
 *
 * NumberOfSamples seeds are sampled on the surface (probability ∝ area · √ρ), optimised by
 * LloydIterations Lloyd steps then LBFGSIterations L-BFGS steps on the exact restricted
 * Voronoi diagram's CVT energy with density ρ, and the output is their restricted Delaunay
 * triangulation (one vertex per seed, one triangle per Voronoi vertex on the surface,
 * oriented like the input), with no repair: its non-manifold faces are the RDT's own.
 *
 * The density ρ (DensityMode, then raised to DensityExponent):
 * - Uniform: ρ = 1;
 * - InverseLFSSquared: ρ = 1 / LFS², from the point array `LFS` (vtkLFSEstimate);
 * - SqrtCurvature: ρ = √clamp(KappaMax, 2/diagonal, 2/mean edge), from the point array
 *   `KappaMax` (vtkJetFittingCurvature) — the κCVT density;
 * - PointArray: the point array selected with SetInputArrayToProcess(0, ...), values > 0.
 *
 * With PerSegment on and a cell array `SegmentId` present (vtkCurvatureDominantSegmentation),
 * each segment is remeshed on its own, with N_i seeds ∝ ∫_{M_i} ρ (or ∫ √ρ, SeedAllocation),
 * the density always taken from the whole surface. The pieces stay separate (for
 * vtkSegmentStitcher) and the output cells carry `SegmentId`.
 *
 * Field data: `CVTEnergy` and `CVTGradientNorm` (one value per iteration, whole-surface runs),
 * `NumberOfSeeds`, `TBPViolations` (restricted cells that are not disks), `DuplicateTriangles`,
 * `SeedsAdded` (RepairTopology), `SamplingSeconds`, `LloydSeconds`, `LBFGSSeconds`,
 * `RDTSeconds`, `TotalSeconds`; with PerSegment, `SegmentSeeds` (seeds per segment).
 */
#ifndef vtkRestrictedCVT_h
#define vtkRestrictedCVT_h

#include "KappaCVTFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class KAPPACVTFILTERS_EXPORT vtkRestrictedCVT : public vtkPolyDataAlgorithm
{
public:
  static vtkRestrictedCVT* New();
  vtkTypeMacro(vtkRestrictedCVT, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum DensityModes
  {
    Uniform = 0,
    InverseLFSSquared = 1,
    SqrtCurvature = 2,
    PointArray = 3
  };
  enum SeedAllocations
  {
    AllocateByDensity = 0,    ///< N_i ∝ ∫ρ (the paper)
    AllocateBySqrtDensity = 1 ///< N_i ∝ ∫√ρ (what an unsegmented CVT does)
  };

  ///@{
  /// Number of seeds, i.e. output vertices (before RepairTopology). From 4 to 10^7,
  /// whatever the number of input triangles; else an error. Default 2000.
  vtkSetMacro(NumberOfSamples, int);
  vtkGetMacro(NumberOfSamples, int);
  ///@}

  ///@{
  /// Where the density comes from (see the class description). Default Uniform.
  vtkSetClampMacro(DensityMode, int, Uniform, PointArray);
  vtkGetMacro(DensityMode, int);
  void SetDensityModeToUniform() { this->SetDensityMode(Uniform); }
  void SetDensityModeToInverseLFSSquared() { this->SetDensityMode(InverseLFSSquared); }
  void SetDensityModeToSqrtCurvature() { this->SetDensityMode(SqrtCurvature); }
  void SetDensityModeToPointArray() { this->SetDensityMode(PointArray); }
  ///@}

  ///@{
  /// ρ is raised to this power. Default 1.
  vtkSetClampMacro(DensityExponent, double, 0.0, 10.0);
  vtkGetMacro(DensityExponent, double);
  ///@}

  ///@{
  /// Lloyd iterations before L-BFGS. Default 5.
  vtkSetClampMacro(LloydIterations, int, 0, 10000);
  vtkGetMacro(LloydIterations, int);
  ///@}

  ///@{
  /// L-BFGS iterations. Default 30.
  vtkSetClampMacro(LBFGSIterations, int, 0, 10000);
  vtkGetMacro(LBFGSIterations, int);
  ///@}

  ///@{
  /// Move the output vertices to the closest point of the input surface (constrained CVT,
  /// eq. 5) instead of keeping the seeds. Default on.
  vtkSetMacro(ProjectToSurface, bool);
  vtkGetMacro(ProjectToSurface, bool);
  vtkBooleanMacro(ProjectToSurface, bool);
  ///@}

  ///@{
  /// Keep the input's border loops: the seeds of the cells that meet a border loop go onto
  /// it (as many as a 1D CVT of the density along the loop takes, at least three per loop)
  /// and slide along it only, so the output's border vertices lie on the input's border
  /// and its border edges are chords of it (kcvt::CVTParams::preserve_boundary, DESIGN
  /// §22). Per segment, only the input's own border counts, not the borders between
  /// segments. Off = the paper's CVT. Default on.
  vtkSetMacro(PreserveBoundary, bool);
  vtkGetMacro(PreserveBoundary, bool);
  vtkBooleanMacro(PreserveBoundary, bool);
  ///@}

  ///@{
  /// Then offset the output vertices along their normals so that the remesh fits the input
  /// in the least-squares sense: its triangles straddle the surface instead of cutting
  /// chords under it, which halves the distance to it on smooth parts (geogram's
  /// `remesh_smooth` does the same after its CVT). Border vertices, including those of
  /// each piece in PerSegment mode, stay; the connectivity never changes. Field data
  /// `FitSeconds`, `FitMaxDisplacement`, `FitRevertedVertices`. Default on.
  vtkSetMacro(FitToSurface, bool);
  vtkGetMacro(FitToSurface, bool);
  vtkBooleanMacro(FitToSurface, bool);
  ///@}

  ///@{
  /// Insert a seed in each extra component of a restricted cell and re-optimise (Yan et al.
  /// 2009), up to MaximumRepairRounds rounds. Default off.
  vtkSetMacro(RepairTopology, bool);
  vtkGetMacro(RepairTopology, bool);
  vtkBooleanMacro(RepairTopology, bool);
  vtkSetClampMacro(MaximumRepairRounds, int, 0, 100);
  vtkGetMacro(MaximumRepairRounds, int);
  ///@}

  ///@{
  /// Remesh each `SegmentId` segment on its own (ignored without that cell array). Default on.
  vtkSetMacro(PerSegment, bool);
  vtkGetMacro(PerSegment, bool);
  vtkBooleanMacro(PerSegment, bool);
  ///@}

  ///@{
  /// PerSegment: refine around the short boundary loops of each segment (the walls of small
  /// holes cut by the segmentation): where a loop is shorter than four seed spacings, the
  /// density is raised around it so that the cells do not swallow the hole, and the segment
  /// gets the extra seeds this takes, up to 1.5x its share (beyond that, the rest of the
  /// segment gets sparser). The same around the narrow spots where two boundary loops come
  /// closer than two spacings (a hole next to the segment's border). Field data
  /// `ShortLoops`, `NarrowBandPoints`, `LoopSeeds`. Default on.
  vtkSetMacro(RefineShortLoops, bool);
  vtkGetMacro(RefineShortLoops, bool);
  vtkBooleanMacro(RefineShortLoops, bool);
  ///@}

  ///@{
  /// PerSegment: a segment whose remesh is not homeomorphic to it (a band narrower than a
  /// cell pinched it) is remeshed again, up to this many times: with the spacing halved
  /// around the failed try's defects (non-manifold spots, cells that are not disks), or
  /// with 1.5x more seeds where it shows none; when no try matches, the first is kept.
  /// Field data `RetriedPieces`, `RetrySeeds`, `PieceTopologyMismatches` (segments still
  /// wrong). 0 = off (the paper). Default 5.
  vtkSetClampMacro(TopologyRetries, int, 0, 20);
  vtkGetMacro(TopologyRetries, int);
  ///@}

  ///@{
  /// How seeds are shared among segments. Default AllocateByDensity.
  vtkSetClampMacro(SeedAllocation, int, AllocateByDensity, AllocateBySqrtDensity);
  vtkGetMacro(SeedAllocation, int);
  ///@}

  ///@{
  /// Seed of the initial sampling: the same value gives the same output. Default 1.
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Distributed remeshing (PerSegment only): the segments are dealt to PartitionCount
  /// workers by seed count, largest first, and this filter remeshes only those of worker
  /// PartitionIndex; the seed allocation stays global, so the workers' outputs together
  /// are the serial output. vtkKappaCVTRemesher sets these on each MPI rank. Defaults 0, 1.
  vtkSetClampMacro(PartitionIndex, int, 0, 1000000);
  vtkGetMacro(PartitionIndex, int);
  vtkSetClampMacro(PartitionCount, int, 1, 1000000);
  vtkGetMacro(PartitionCount, int);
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

protected:
  vtkRestrictedCVT();
  ~vtkRestrictedCVT() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfSamples = 2000;
  int DensityMode = Uniform;
  double DensityExponent = 1.0;
  int LloydIterations = 5;
  int LBFGSIterations = 30;
  bool ProjectToSurface = true;
  bool PreserveBoundary = true;
  bool FitToSurface = true;
  bool RepairTopology = false;
  int MaximumRepairRounds = 3;
  bool PerSegment = true;
  bool RefineShortLoops = true;
  int TopologyRetries = 5;
  int SeedAllocation = AllocateByDensity;
  int RandomSeed = 1;
  int PartitionIndex = 0;
  int PartitionCount = 1;
  bool WeldPoints = true;
  double WeldTolerance = 0.0;
  bool TransferAttributes = true;
  int NumberOfThreads = 0;

private:
  vtkRestrictedCVT(const vtkRestrictedCVT&) = delete;
  void operator=(const vtkRestrictedCVT&) = delete;
};

#endif
