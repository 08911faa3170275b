/**
 * @file   vtkKappaCVTArrayNames.h
 * @brief  Names of the arrays through which the KappaCVT stages talk (the pipeline contract).
 *
 * Each stage shallow-copies its input and adds arrays with these names; downstream stages
 * pick them with SetInputArrayToProcess, so any array can stand in for them.
 */
#ifndef vtkKappaCVTArrayNames_h
#define vtkKappaCVTArrayNames_h

namespace kappacvt
{
namespace arrays
{
// Point data
constexpr const char* LFS = "LFS";           ///< local feature size (vtkLFSEstimate)
constexpr const char* Kappa1 = "Kappa1";     ///< max signed principal curvature
constexpr const char* Kappa2 = "Kappa2";     ///< min signed principal curvature
constexpr const char* KappaMax = "KappaMax"; ///< max(|Kappa1|, |Kappa2|)
constexpr const char* PrincipalDirection1 = "PrincipalDirection1";
constexpr const char* PrincipalDirection2 = "PrincipalDirection2";
constexpr const char* JunctionValence = "JunctionValence"; ///< regions meeting at a vertex
// Cell data
constexpr const char* SegmentId = "SegmentId"; ///< curvature-dominant piece of a face
constexpr const char* Quality = "Quality";     ///< Q = 6/sqrt(3) r_in / h_max
constexpr const char* MinAngle = "MinAngle";   ///< smallest angle of the face, degrees
constexpr const char* NonManifold =
  "NonManifold"; ///< 1 if the face touches a non-manifold edge or vertex
}
}

#endif
