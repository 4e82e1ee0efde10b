#pragma once
// Evaluation of POI estimates against ground truth (thesis 6.1.2): an optimal one-to-one
// assignment minimising the summed error (the Hungarian algorithm, as SciPy's
// linear_sum_assignment the thesis used), then per-POI and mean error, missed and
// spurious POIs. A POI under a roof (inside the footprint of an obstacle standing
// above the ground) cannot be seen from above: it is not visible, neither found nor missed.
#include <Eigen/Core>
#include <vector>

#include "common/geometry/polygon.hpp"
#include "common/perception/poi_estimate.hpp"
#include "common/scenario/scenario.hpp"

namespace tcf::perception {

/// Minimum-cost assignment of a rows x cols cost matrix (finite entries). Returns, for
/// each row, its column or -1; min(rows, cols) rows are assigned. O(n^3).
std::vector<int> hungarian(const Eigen::MatrixXd& cost);

struct EvaluationParams {
  /// A matched pair farther apart than this (m) counts as one missed POI and one spurious
  /// estimate, not as a find. The thesis counted its 1.142 m Tag 1 as found. > 0.
  double gate_m = 2.0;
  bool planar = true;  ///< error is the 2D xy distance, as Table 6.4 (else 3D)
  /// Footprints hiding the POIs inside them from a camera above (roof_footprints).
  std::vector<geometry::Polygon> roofs;
};

/// The footprints of the environment's obstacles that stand above the ground
/// (stands_above_ground): what a downward camera cannot see under.
std::vector<geometry::Polygon> roof_footprints(const Environment& environment);

struct PoiMatch {
  int poi_id = -1;           ///< ground-truth POI id
  int poi_tag_id = -1;       ///< its tag id
  int estimate_index = -1;   ///< index into the estimates, -1 if missed
  int estimate_tag_id = -1;  ///< tag id of the matched estimate (-1: none or unknown)
  double error_m = 0.0;      ///< distance to the matched estimate (if any)
  bool found = false;        ///< matched within the gate
};

struct PoiEvaluation {
  int pois = 0;                      ///< ground-truth POIs
  int estimates = 0;                 ///< estimates given
  int found = 0;                     ///< POIs matched within the gate
  int not_visible = 0;               ///< POIs under a roof: not matched, not missed
  int missed = 0;                    ///< pois - not_visible - found
  int spurious = 0;                  ///< estimates - found
  int tag_id_mismatches = 0;         ///< found POIs whose estimate carries another known tag id
  double mean_error_m = 0.0;         ///< over found POIs (0 if none)
  double max_error_m = 0.0;          ///< over found POIs
  double median_error_m = 0.0;       ///< over found POIs
  std::vector<PoiMatch> matches;     ///< one per visible POI, sorted by decreasing error
  std::vector<int> not_visible_ids;  ///< ids of the POIs under a roof, in ground-truth order
};

PoiEvaluation evaluate(const std::vector<PoiEstimate>& estimates,
                       const std::vector<Poi>& ground_truth, const EvaluationParams& params = {});

}  // namespace tcf::perception
