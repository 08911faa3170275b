/**
 * @class   vtkCurvatureDominantSegmentation
 * @brief   Cuts a triangle surface into curvature-dominant segments (the κCVT segmentation).
 *
 * Two triangles A, B are incompatible when some ball B(p, r_A), p in A, r_A = 2 ·
 * RadiusFactor · min lfs over A's corners, meets B in a part that no path inside the ball
 * joins to p: the two sheets of a thin plate are incompatible, a sheet and its rim are not.
 * Regions grow by merging neighbours while every pair inside a region stays compatible
 * (Algorithm 1 of the paper, with cannot-link sets), so each segment can later be sampled
 * by few seeds without topological errors. Exception: a segment smaller than 3 predicted
 * cells (of NumberOfSamples) is finally absorbed into the neighbour it shares the longest
 * border with, compatible or not (no remesh could hold it), so such a merged segment may
 * contain incompatible pairs (kcvt::MergeParams::min_segment_seeds).
 *
 * The local feature size comes from the point array selected with SetInputArrayToProcess(0)
 * (default `LFS`, from vtkLFSEstimate); without it, the filter computes it itself.
 *
 * Output port 0: a shallow copy of the input with the cell array `SegmentId` (0..n-1, by
 * smallest face index) and the point array `JunctionValence` (number of segments around the
 * point: 1 inside a segment, 2 on a boundary, 3 or more at a junction); field data
 * `NumberOfSegments`, `IncompatiblePairs`, `FlaggedSegments`, `NumberOfJunctions`,
 * `NumberOfArcs` and the seconds of each step.
 * Output port 1: the boundaries between segments as polylines, one cell per arc, with cell
 * arrays `RegionA`, `RegionB` (-1 for the border of the surface; RegionA lies on the left of
 * the polyline's direction seen from the normal side), `Closed` (1 for a loop with no
 * junction), and point ids of the input.
 */
#ifndef vtkCurvatureDominantSegmentation_h
#define vtkCurvatureDominantSegmentation_h

#include "KappaCVTFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class KAPPACVTFILTERS_EXPORT vtkCurvatureDominantSegmentation : public vtkPolyDataAlgorithm
{
public:
  static vtkCurvatureDominantSegmentation* New();
  vtkTypeMacro(vtkCurvatureDominantSegmentation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MergeOrders
  {
    BoundaryLength = 0, ///< merge the pair with the longest shared border first
    Sweep = 1           ///< the paper's sweeps until nothing merges
  };
  enum CompatibilityModes
  {
    PerSample = 0, ///< exact at the raster samples (breadth-first search per sample)
    Flags = 1      ///< the paper's conservative flag propagation
  };

  ///@{
  /// α of the paper: r_v = 2 α lfs(v). Default 1.1.
  vtkSetClampMacro(RadiusFactor, double, 0.01, 100.0);
  vtkGetMacro(RadiusFactor, double);
  ///@}

  ///@{
  /// Cap r_A at CapFactor times the seed spacing predicted for NumberOfSamples seeds: the
  /// cost stays near linear on large flat or convex parts. Off is the paper's mode.
  /// Default on.
  vtkSetMacro(CapRadius, bool);
  vtkGetMacro(CapRadius, bool);
  vtkBooleanMacro(CapRadius, bool);
  vtkSetClampMacro(CapFactor, double, 0.1, 100.0);
  vtkGetMacro(CapFactor, double);
  ///@}

  ///@{
  /// Sources at SourceSpacing times r_A (kcvt::CompatibilityParams::source_spacing, DESIGN
  /// §4.2.1): faces are grouped into clusters of that radius and only one face per cluster
  /// gets a lattice and a search; the merge starts from the clusters. 0 = every face is a
  /// source (the paper). Default 0.125, as in the remesher.
  vtkSetClampMacro(SourceSpacing, double, 0.0, 1.0);
  vtkGetMacro(SourceSpacing, double);
  ///@}

  ///@{
  /// The number of seeds the remesh will use: it sets the radius cap and the smallest
  /// segment worth keeping (MinimumRegionSeeds). Default 2000.
  vtkSetClampMacro(NumberOfSamples, int, 4, 100000000);
  vtkGetMacro(NumberOfSamples, int);
  ///@}

  ///@{
  /// Merge order. Default BoundaryLength.
  vtkSetClampMacro(MergeOrder, int, BoundaryLength, Sweep);
  vtkGetMacro(MergeOrder, int);
  ///@}

  ///@{
  /// How incompatibility is decided. Default PerSample.
  vtkSetClampMacro(CompatibilityMode, int, PerSample, Flags);
  vtkGetMacro(CompatibilityMode, int);
  ///@}

  ///@{
  /// Regions smaller than this area are dissolved face by face into compatible neighbours;
  /// what cannot move stays and is counted in FlaggedSegments (0 = off). Default 0.
  vtkSetClampMacro(MinimumRegionArea, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumRegionArea, double);
  ///@}

  ///@{
  /// Regions that would get fewer seeds than this (by area, of NumberOfSamples) are small
  /// too (see MinimumRegionArea). Default 8.
  vtkSetClampMacro(MinimumRegionSeeds, double, 0.0, 1e9);
  vtkGetMacro(MinimumRegionSeeds, double);
  ///@}

  ///@{
  /// Boundary smoothing passes after merging (0 = the paper). Default 4.
  vtkSetClampMacro(SmoothingPasses, int, 0, 100);
  vtkGetMacro(SmoothingPasses, int);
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
  /// Threads (0 = all cores). The output does not depend on it. Default 0.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkCurvatureDominantSegmentation();
  ~vtkCurvatureDominantSegmentation() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double RadiusFactor = 1.1;
  bool CapRadius = true;
  double CapFactor = 2.0;
  double SourceSpacing = 0.125;
  int NumberOfSamples = 2000;
  int MergeOrder = BoundaryLength;
  int CompatibilityMode = PerSample;
  double MinimumRegionArea = 0.0;
  double MinimumRegionSeeds = 8.0;
  int SmoothingPasses = 4;
  bool WeldPoints = true;
  double WeldTolerance = 0.0;
  int NumberOfThreads = 0;

private:
  vtkCurvatureDominantSegmentation(const vtkCurvatureDominantSegmentation&) = delete;
  void operator=(const vtkCurvatureDominantSegmentation&) = delete;
};

#endif
