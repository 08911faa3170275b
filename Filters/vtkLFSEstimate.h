/**
 * @class   vtkLFSEstimate
 * @brief   Local feature size of every point of a triangle surface, from the poles.
 *
 * The points (optionally densified) go into a 3D Delaunay triangulation; the poles of each
 * sample (its farthest Voronoi vertices on either side, Amenta-Bern) approximate the
 * medial axis, and the point array `LFS` is the distance to the nearest pole, clamped to
 * [MinLFSFactor * mean edge length, bounding-box diagonal]. On a thin plate of thickness t
 * both sheets get about t/2: this is the size field that tells where flat sheets pass
 * close to each other.
 *
 * The output is a shallow copy of the input with the point array `LFS` and field data
 * `LFSMin`, `LFSMedian`, `LFSMax`, `LFSPoles`, `LFSSeconds`. Non-triangle polygons are an
 * error (triangulate first).
 */
#ifndef vtkLFSEstimate_h
#define vtkLFSEstimate_h

#include "KappaCVTFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class KAPPACVTFILTERS_EXPORT vtkLFSEstimate : public vtkPolyDataAlgorithm
{
public:
  static vtkLFSEstimate* New();
  vtkTypeMacro(vtkLFSEstimate, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Add samples on triangles sampled coarser than their local feature size (longer than
  /// the estimate at each corner), then recompute the poles (DESIGN §3.8; it costs more
  /// where parts are thinner than their sampling). Default on.
  vtkSetMacro(AddSurfaceSamples, bool);
  vtkGetMacro(AddSurfaceSamples, bool);
  vtkBooleanMacro(AddSurfaceSamples, bool);
  ///@}

  ///@{
  /// Tetrahedra with a dihedral angle below this many degrees (or above 180 minus it) are
  /// slivers and give no pole. Default 0.01.
  vtkSetClampMacro(SliverAngle, double, 0.0, 44.9);
  vtkGetMacro(SliverAngle, double);
  ///@}

  ///@{
  /// Lower clamp of lfs, as a fraction of the mean edge length (lfs tends to 0 at sharp
  /// edges and 1/lfs^2 must stay finite). Default 0.1.
  vtkSetClampMacro(MinLFSFactor, double, 0.0, 100.0);
  vtkGetMacro(MinLFSFactor, double);
  ///@}

  ///@{
  /// Poles whose ball radius is below this factor times the mean edge length at the sample
  /// are dropped as noise (0 = off). Default 0.5.
  vtkSetClampMacro(NoiseFilterFactor, double, 0.0, 100.0);
  vtkGetMacro(NoiseFilterFactor, double);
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
  vtkLFSEstimate() = default;
  ~vtkLFSEstimate() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool AddSurfaceSamples = true;
  double SliverAngle = 0.01;
  double MinLFSFactor = 0.1;
  double NoiseFilterFactor = 0.5;
  bool WeldPoints = true;
  double WeldTolerance = 0.0;
  int NumberOfThreads = 0;

private:
  vtkLFSEstimate(const vtkLFSEstimate&) = delete;
  void operator=(const vtkLFSEstimate&) = delete;
};

#endif
