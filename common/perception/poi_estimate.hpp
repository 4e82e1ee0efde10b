#pragma once
// Raw and filtered POI estimates (thesis 4.3.2, 4.3.3) and the two filters that make the
// filtered ones: grouping the raw estimates by decoded tag id with a robust (Huber) average
// (the agent), and merging the estimates of several robots into one map (the coordinator).
#include <Eigen/Core>
#include <vector>

namespace tcf::perception {

/// One raw estimate (x_t, y_t[, z_t]) from one detection.
struct RawObservation {
  int tag_id = -1;                                       ///< decoded id of the detection
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< estimated POI position (world)
  Eigen::Vector3d camera_m = Eigen::Vector3d::Zero();    ///< camera position ^G P_CI
  double range_m = 0.0;                                  ///< k: camera-to-target distance
  long step = 0;                                         ///< sim step of the frame
  int robot_id = -1;                                     ///< observing robot (-1 if unknown)
};

/// One filtered estimate (x_m, y_m, z_m) of a POI.
struct PoiEstimate {
  int id = -1;      ///< estimate id: the tag id when grouped by id, else the cluster index
  int tag_id = -1;  ///< decoded tag36h11 id; -1 when unknown (k-means clusters)
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  /// Covariance of the estimated position (m^2): the spread of the inlier observations
  /// (within 3 robust standard deviations) over their count, plus floor_m^2 on the diagonal.
  Eigen::Matrix3d covariance_m2 = Eigen::Matrix3d::Zero();
  int observations = 0;        ///< raw estimates that went into it
  double inlier_weight = 0.0;  ///< sum of the robust weights (effective observation count)
};

struct GroupingParams {
  int min_observations = 2;    ///< drop tag ids seen fewer times (spurious decodes), >= 1
  double huber_k = 1.5;        ///< Huber threshold in robust standard deviations, > 0
  double min_scale_m = 0.002;  ///< floor of the robust scale, so tight groups stay stable, > 0
  double floor_m = 0.001;      ///< standard deviation added to every covariance axis, >= 0
  int iterations = 20;         ///< reweighting iterations, >= 1
};

/// Robust mean of points: starts at the coordinate-wise median and reweights with Huber
/// weights on the distance, scale = 1.4826 * median distance (MAD).
PoiEstimate robust_average(const std::vector<Eigen::Vector3d>& points,
                           const GroupingParams& params);

/// Groups raw estimates by tag id (the thesis's k-means can mix neighbouring tags, Table 6.4
/// Tag 1); one estimate per id seen at least min_observations times, sorted by tag id.
std::vector<PoiEstimate> group_by_tag_id(const std::vector<RawObservation>& observations,
                                         const GroupingParams& params = {});

/// Merges estimates of several robots that share a tag id: observation-weighted mean,
/// covariance of the weighted mean (pooled). Estimates with tag_id < 0 are kept apart.
std::vector<PoiEstimate> fuse_estimates(const std::vector<PoiEstimate>& estimates);

}  // namespace tcf::perception
