#ifndef KCVT_NAMES_H
#define KCVT_NAMES_H
//! \file names.h
//! \brief Every array and field-data name of KappaCVT, in one place.
//!
//! The stages talk through named arrays (the pipeline contract: each VTK filter
//! shallow-copies its input and adds arrays with these names), and report what they did
//! in single-value field-data arrays. Core's remesh report (remesh.h) uses the same names,
//! so a report reads the same from C++, from VTK field data and from the CLI.
//!
//! Timing fields follow one pattern: `<Stage>Seconds`, the wall time of that stage
//! (`PipelineSeconds` for the whole remesh).

#include <initializer_list>
#include <string_view>

namespace kcvt
{
namespace names
{

// ---- Point arrays
inline constexpr const char* LFS = "LFS";           //!< local feature size (estimate_lfs)
inline constexpr const char* Kappa1 = "Kappa1";     //!< max signed principal curvature
inline constexpr const char* Kappa2 = "Kappa2";     //!< min signed principal curvature
inline constexpr const char* KappaMax = "KappaMax"; //!< max(|Kappa1|, |Kappa2|)
inline constexpr const char* PrincipalDirection1 = "PrincipalDirection1";
inline constexpr const char* PrincipalDirection2 = "PrincipalDirection2";
inline constexpr const char* JunctionValence = "JunctionValence"; //!< segments at a vertex
inline constexpr const char* Colors = "Colors"; //!< RGB(A) colours read from a file

// ---- Cell arrays
inline constexpr const char* SegmentId = "SegmentId";   //!< curvature-dominant piece of a face
inline constexpr const char* StitchFace = "StitchFace"; //!< kcvt::StitchFaceKind of a face
inline constexpr const char* Quality = "Quality";       //!< Q = 6/sqrt(3) r_in / h_max
inline constexpr const char* MinAngle = "MinAngle";     //!< smallest angle of the face, degrees
//! 1 if the face touches a non-manifold edge or vertex.
inline constexpr const char* NonManifold = "NonManifold";
// Cell arrays of the segmentation's arcs (its second output): the two segments an arc
// separates, and whether it is a closed loop.
inline constexpr const char* RegionA = "RegionA";
inline constexpr const char* RegionB = "RegionB";
inline constexpr const char* Closed = "Closed";

// ---- Field data: what the input conversion did (weld.h)
//! Input points merged into another one (the reference's: ReferenceWeldedPoints).
inline constexpr const char* WeldedPoints = "WeldedPoints";
//! Input triangles dropped because welding made two of their corners one point.
inline constexpr const char* WeldDroppedFaces = "WeldDroppedFaces";

// ---- Field data: what the remesh did
inline constexpr const char* Method = "Method";       //!< 0 kappa-CVT, 1 uniform CVT, 2 lfs CVT
inline constexpr const char* PaperMode = "PaperMode"; //!< 1 when the paper's settings ran
inline constexpr const char* Ranks = "Ranks";         //!< MPI processes of a distributed CVT
// coarse inputs (refine.h): 1 when the stages worked on a linear subdivision of the input,
// its vertex count and the split threshold
inline constexpr const char* RefinedInput = "RefinedInput";
inline constexpr const char* RefinedVertices = "RefinedVertices";
inline constexpr const char* RefineEdgeLength = "RefineEdgeLength";
// orientation (topology.h, orient_faces): input faces reversed so that every edge of two
// faces is traversed both ways (an orientable input assembled from parts oriented each its
// own way), and the patches that needed it
inline constexpr const char* ReorientedFaces = "ReorientedFaces";
inline constexpr const char* ReorientedPatches = "ReorientedPatches";
// repair (repair.h, RepairInput): what each step changed
inline constexpr const char* RepairDegenerateFaces = "RepairDegenerateFaces";
inline constexpr const char* RepairNonManifoldEdges = "RepairNonManifoldEdges";
inline constexpr const char* RepairNonManifoldVertices = "RepairNonManifoldVertices";
inline constexpr const char* RepairDuplicatedVertices = "RepairDuplicatedVertices";
inline constexpr const char* RepairStitchedEdges = "RepairStitchedEdges";
inline constexpr const char* RepairReversedFaces = "RepairReversedFaces";
inline constexpr const char* RepairReorientedComponents = "RepairReorientedComponents";
// lfs
inline constexpr const char* LFSMin = "LFSMin";
inline constexpr const char* LFSMedian = "LFSMedian";
inline constexpr const char* LFSMax = "LFSMax";
inline constexpr const char* LFSPoles = "LFSPoles";
inline constexpr const char* LFSSurfaceSamples = "LFSSurfaceSamples";
// curvature
inline constexpr const char* CurvatureFailedFits = "CurvatureFailedFits";
inline constexpr const char* CurvatureLowerDegreeFits = "CurvatureLowerDegreeFits";
// segmentation
inline constexpr const char* NumberOfSegments = "NumberOfSegments";
inline constexpr const char* IncompatiblePairs = "IncompatiblePairs";
inline constexpr const char* SegmentationSources =
  "SegmentationSources"; //!< faces tested as sources
inline constexpr const char* FlaggedSegments = "FlaggedSegments";
inline constexpr const char* NumberOfJunctions = "NumberOfJunctions";
inline constexpr const char* NumberOfArcs = "NumberOfArcs";
// CVT
inline constexpr const char* NumberOfSeeds = "NumberOfSeeds";
inline constexpr const char* SegmentSeeds = "SegmentSeeds";       //!< array: seeds per segment
inline constexpr const char* CVTEnergy = "CVTEnergy";             //!< array: energy per iteration
inline constexpr const char* CVTGradientNorm = "CVTGradientNorm"; //!< array: |gradient|
inline constexpr const char* TBPViolations = "TBPViolations";
inline constexpr const char* DuplicateTriangles = "DuplicateTriangles";
inline constexpr const char* SeedsAdded = "SeedsAdded";
inline constexpr const char* BorderSeeds = "BorderSeeds"; //!< seeds on the input's border
inline constexpr const char* ShortLoops = "ShortLoops";
inline constexpr const char* NarrowBandPoints = "NarrowBandPoints";
inline constexpr const char* LoopSeeds = "LoopSeeds";
inline constexpr const char* RetriedPieces = "RetriedPieces";
inline constexpr const char* RetrySeeds = "RetrySeeds";
inline constexpr const char* PieceTopologyMismatches = "PieceTopologyMismatches";
// stitching
inline constexpr const char* Connectors = "Connectors";
inline constexpr const char* Strips = "Strips";
inline constexpr const char* CyclicStrips = "CyclicStrips";
inline constexpr const char* FallbackHoles = "FallbackHoles";
inline constexpr const char* OpenHoles = "OpenHoles";
inline constexpr const char* BowtiesSplit = "BowtiesSplit";
inline constexpr const char* EmptyPieces = "EmptyPieces";
inline constexpr const char* StitchQ_min = "StitchQ_min";
inline constexpr const char* StitchTheta_min = "StitchTheta_min";
inline constexpr const char* StitchQ_minBeforeRelax = "StitchQ_minBeforeRelax";
inline constexpr const char* StitchTheta_minBeforeRelax = "StitchTheta_minBeforeRelax";
inline constexpr const char* StitchFlips = "StitchFlips";
inline constexpr const char* StitchCollapses = "StitchCollapses";
inline constexpr const char* StitchMessages = "StitchMessages"; //!< string array
// dual assembly (dual_assembly.h, DESIGN §20)
//! kappa-CVT: the vertex count the topology took when it is above N (1 + 2%) after the
//! seeds it needs were taken out of the rest (remesh.h); absent otherwise.
inline constexpr const char* MinimumSamples = "MinimumSamples";
//! kappa-CVT: the N the pieces were remeshed with to end near N (remesh.h).
inline constexpr const char* SeedBudget = "SeedBudget";
//! kappa-CVT: how many times the pieces were remeshed and assembled (1: once; more when the
//! budget loop or the crease fallback ran again, remesh.h). The per-attempt `<Stage>Seconds`
//! (CVT, dual or stitch, fit) add up over all of them.
inline constexpr const char* AimAttempts = "AimAttempts";
//! 1 when the dual assembly was not certified and the stitcher's result, homeomorphic, was
//! taken instead (remesh.h).
inline constexpr const char* AssemblyFallback = "AssemblyFallback";
inline constexpr const char* DualCertified = "DualCertified"; //!< the closed-ball property held
inline constexpr const char* DualRounds = "DualRounds";
inline constexpr const char* DualInsertedSeeds = "DualInsertedSeeds";
inline constexpr const char* DualSplitPieces = "DualSplitPieces";
inline constexpr const char* DualSplits = "DualSplits"; //!< edges split to reach N
//! edges of poor triangles split at the end of the clean-up (DESIGN §20.8.3)
inline constexpr const char* DualQualitySplits = "DualQualitySplits";
//! notches of the border filled: border vertices off S's border made inner (DESIGN §22.5)
inline constexpr const char* DualBorderNotches = "DualBorderNotches";
inline constexpr const char* DualNonDiskCells = "DualNonDiskCells";
inline constexpr const char* DualBorderArcs = "DualBorderArcs";
inline constexpr const char* DualNonManifoldEdges = "DualNonManifoldEdges";
inline constexpr const char* DualNonManifoldVertices = "DualNonManifoldVertices";
inline constexpr const char* DualOpenCells = "DualOpenCells";
inline constexpr const char* DualDegenerateJunctions = "DualDegenerateJunctions";
//! border vertices of the dual moved onto the input's border (preserve_boundary)
inline constexpr const char* DualBorderVerticesMoved = "DualBorderVerticesMoved";
//! vertices of the result on the input's feature lines and corners (feature_angle_deg)
inline constexpr const char* DualFeatureVertices = "DualFeatureVertices";
//! flips after the clean-up that put an edge along an input crease between two of its vertices
inline constexpr const char* DualLineEdgeFlips = "DualLineEdgeFlips";
//! 1 when the result with the creases kept was not homeomorphic and the one without was taken
inline constexpr const char* FeaturesDropped = "FeaturesDropped";
//! bends of the creases kept as fixed vertices (RemeshParams::feature_knots, DESIGN §23.10)
inline constexpr const char* FeatureKnots = "FeatureKnots";
//! 1 when the result with the knots was not homeomorphic and the one with the creases but
//! without the knots was taken
inline constexpr const char* KnotsDropped = "KnotsDropped";
inline constexpr const char* DualFlips = "DualFlips";
inline constexpr const char* DualCollapses = "DualCollapses";
//! String array: what differs between the result's topology and the input's (remesh.h).
inline constexpr const char* TopologyDefects = "TopologyDefects";
inline constexpr const char* ConsistentlyOriented = "ConsistentlyOriented";
// surface fit
inline constexpr const char* FitMaxDisplacement = "FitMaxDisplacement";
inline constexpr const char* FitRevertedVertices = "FitRevertedVertices";

// ---- Field data: metrics (metrics.h); the topology fields also come with the prefix
// "Reference" for the reference surface (ReferenceVertices, ...).
inline constexpr const char* errors = "errors";
inline constexpr const char* Vertices = "Vertices";
inline constexpr const char* Faces = "Faces";
inline constexpr const char* Components = "Components";
inline constexpr const char* BoundaryEdges = "BoundaryEdges";
inline constexpr const char* BoundaryLoops = "BoundaryLoops";
inline constexpr const char* EulerCharacteristic = "EulerCharacteristic";
inline constexpr const char* Orientable = "Orientable";
inline constexpr const char* NonManifoldEdges = "NonManifoldEdges";
inline constexpr const char* NonManifoldVertices = "NonManifoldVertices";
inline constexpr const char* ReferencePrefix = "Reference";
inline constexpr const char* ReferenceEulerCharacteristic = "ReferenceEulerCharacteristic";
inline constexpr const char* Homeomorphic = "Homeomorphic";
inline constexpr const char* H_mean = "H_mean";
inline constexpr const char* H_RMS = "H_RMS";
inline constexpr const char* H_max = "H_max";
inline constexpr const char* H_mean_WS = "H_mean_WS";
inline constexpr const char* H_RMS_WS = "H_RMS_WS";
inline constexpr const char* H_max_WS = "H_max_WS";
inline constexpr const char* Q_min = "Q_min";
inline constexpr const char* Q_ave = "Q_ave";
inline constexpr const char* theta_min = "theta_min";
inline constexpr const char* theta_min_ave = "theta_min_ave";
inline constexpr const char* ReferenceDiagonal = "ReferenceDiagonal";
// feature distance (metrics.h, DESIGN §21.2): the sharp edges of the reference and their
// distance to the result over ReferenceDiagonal
inline constexpr const char* FeatureEdges = "FeatureEdges";
inline constexpr const char* FeatureDistance_mean = "FeatureDistance_mean";
inline constexpr const char* FeatureDistance_max = "FeatureDistance_max";
// border distance (metrics.h, DESIGN §21.2): the result's border vertices against the
// reference's border
inline constexpr const char* BorderDistance_max = "BorderDistance_max";
inline constexpr const char* BorderVerticesOff = "BorderVerticesOff";

// ---- Field data: wall times, `<Stage>Seconds`
inline constexpr const char* RefineSeconds = "RefineSeconds";
inline constexpr const char* RepairSeconds = "RepairSeconds";
inline constexpr const char* LFSSeconds = "LFSSeconds";
inline constexpr const char* CurvatureSeconds = "CurvatureSeconds";
inline constexpr const char* SegmentationSeconds = "SegmentationSeconds";
inline constexpr const char* CandidatesSeconds = "CandidatesSeconds";
inline constexpr const char* IncompatibilitySeconds = "IncompatibilitySeconds";
inline constexpr const char* MergingSeconds = "MergingSeconds";
inline constexpr const char* JunctionsSeconds = "JunctionsSeconds";
inline constexpr const char* CVTSeconds = "CVTSeconds";
inline constexpr const char* SamplingSeconds = "SamplingSeconds";
inline constexpr const char* LloydSeconds = "LloydSeconds";
inline constexpr const char* LBFGSSeconds = "LBFGSSeconds";
inline constexpr const char* RDTSeconds = "RDTSeconds";
inline constexpr const char* StitchSeconds = "StitchSeconds";
inline constexpr const char* DualSeconds = "DualSeconds";
inline constexpr const char* DualRefinementSeconds = "DualRefinementSeconds";
inline constexpr const char* FitSeconds = "FitSeconds";
//! The wall time of the attempts after the first (AimAttempts): the budget loop and the
//! crease fallback.
inline constexpr const char* AimSeconds = "AimSeconds";
inline constexpr const char* QualitySeconds = "QualitySeconds";
inline constexpr const char* PipelineSeconds = "PipelineSeconds";

//! True for the point and cell arrays the stages produce (LFS ... JunctionValence,
//! SegmentId ... Closed; not Colors, which comes from a file): attribute transfer never
//! carries an input array of one of these names onto a remesh, whose own arrays they
//! would contradict (DESIGN §18).
inline bool is_stage_array(std::string_view name)
{
  for (const char* n : { LFS,
         Kappa1,
         Kappa2,
         KappaMax,
         PrincipalDirection1,
         PrincipalDirection2,
         JunctionValence,
         SegmentId,
         StitchFace,
         Quality,
         MinAngle,
         NonManifold,
         RegionA,
         RegionB,
         Closed })
  {
    if (name == n)
    {
      return true;
    }
  }
  return false;
}

} // namespace names
} // namespace kcvt

#endif
