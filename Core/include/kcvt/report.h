#ifndef KCVT_REPORT_H
#define KCVT_REPORT_H
//! \file report.h
//! \brief What a stage or the whole remesh reports: named values (field data in VTK, one
//! line each in the CLI), named arrays and messages. The names are those of names.h.

#include <string>
#include <utility>
#include <vector>

namespace kcvt
{

struct LFSResult;
struct CurvatureResult;
struct SegmentationResult;
struct PiecewiseCVTResult;
struct CVTResult;
struct StitchResult;
struct DualAssemblyResult;
struct SurfaceFitReport;

//! Named values in the order they were first set.
struct Report
{
  std::vector<std::pair<std::string, double>> values;
  std::vector<std::pair<std::string, std::vector<double>>> arrays;
  std::vector<std::string> messages;

  //! Sets \p name to \p value (replacing an earlier value of that name, in its place).
  void set(const std::string& name, double value);
  //! Sets the array \p name (replacing an earlier one of that name).
  void set_array(const std::string& name, std::vector<double> value);
  //! The value of \p name, or \p fallback when it was never set.
  double value(const std::string& name, double fallback = 0.0) const;
  bool has(const std::string& name) const;
  //! Appends every value, array and message of \p other (values of the same name replaced).
  void merge(const Report& other);
};

//! What each stage puts in a report (the same fields its VTK filter writes as field data).
void add_to_report(Report& report, const LFSResult& lfs);
void add_to_report(Report& report, const CurvatureResult& curvature);
void add_to_report(Report& report, const SegmentationResult& segmentation);
void add_to_report(Report& report, const PiecewiseCVTResult& cvt);
void add_to_report(Report& report, const CVTResult& cvt);
void add_to_report(Report& report, const StitchResult& stitch);
void add_to_report(Report& report, const DualAssemblyResult& dual);
//! FitSeconds (\p seconds), FitMaxDisplacement, FitRevertedVertices.
void add_to_report(Report& report, const SurfaceFitReport& fit, double seconds);

//! The names of the per-piece counters of add_to_report(PiecewiseCVTResult): when the pieces
//! are remeshed by several workers, these add up over the workers.
const std::vector<std::string>& summed_piece_counters();

} // namespace kcvt

#endif
