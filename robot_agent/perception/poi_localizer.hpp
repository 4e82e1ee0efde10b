#pragma once
// PoiLocalizer: the perception facade a UAV agent uses. Feed it camera frames with the
// camera pose they were taken from; it detects tags, turns each detection into a raw
// estimate (thesis Fig. 4.8) and filters them into POI estimates on request.
#include <Eigen/Geometry>
#include <map>
#include <opencv2/core.hpp>
#include <vector>

#include "common/core/rng.hpp"
#include "common/perception/poi_estimate.hpp"
#include "common/perception/pose6.hpp"
#include "common/scenario/scenario.hpp"
#include "robot_agent/perception/kmeans.hpp"
#include "robot_agent/perception/localization.hpp"
#include "robot_agent/perception/tag_detector.hpp"

namespace tcf::perception {

struct PoiLocalizerParams {
  TagDetectorParams detector;         ///< apriltag settings
  LocalizationParams localization;    ///< range method and its constants
  GroupingParams grouping;            ///< robust grouping by tag id
  double min_decision_margin = 15.0;  ///< drop weaker decodes (likely false), >= 0
  /// Undistort the detected corners with the camera's calibration (camera.distortion) before
  /// localising; false localises the distorted pixels as if the lens were a pinhole.
  bool undistort = true;
  /// Side length (m) per tag id for the size-based range; ids not listed use
  /// localization.tag_size_m.
  std::map<int, double> tag_sizes_m;
};

class PoiLocalizer {
 public:
  /// Throws InputError if the camera is invalid.
  explicit PoiLocalizer(const CameraConfig& camera, const PoiLocalizerParams& params = {});

  /// Detects (on the distorted frame), undistorts and localises the tags in one 8-bit gray frame
  /// taken from `world_from_camera`
  /// (^G H_CI, eq. 4.38). Returns this frame's raw estimates and keeps them.
  std::vector<RawObservation> process(const cv::Mat& gray,
                                      const Eigen::Isometry3d& world_from_camera, long step = 0,
                                      int robot_id = -1);
  /// Same, with the camera pose derived from the body pose and the extrinsics (eq. 4.37).
  std::vector<RawObservation> process(const cv::Mat& gray, const BodyPose& body, long step = 0,
                                      int robot_id = -1);

  /// Keeps the raw estimates of one frame that process() returned before, as if that frame
  /// came again (an agent resumed from its journal, which keeps them and not the pixels).
  void add_frame(const std::vector<RawObservation>& frame);

  /// Filtered estimates, one per tag id seen often enough (group_by_tag_id).
  std::vector<PoiEstimate> estimates() const;
  /// The same for the given tag ids only (those seen often enough), at the cost of their own
  /// observations: the fleet's agent asks after each frame for the tags in that frame.
  std::vector<PoiEstimate> estimates(const std::vector<int>& tag_ids) const;
  /// The thesis's filter: k-means over the raw xy estimates with n POIs (eq. 4.46). The
  /// estimate's z is the mean z of its cluster, tag_id -1.
  std::vector<PoiEstimate> estimates_kmeans(int n, Rng& rng, const KMeansParams& params = {}) const;

  const std::vector<RawObservation>& observations() const { return observations_; }
  const CameraConfig& camera() const { return camera_; }
  long frames() const { return frames_; }
  void clear();

 private:
  CameraConfig camera_;
  PoiLocalizerParams params_;
  TagDetector detector_;
  std::vector<RawObservation> observations_;
  std::map<int, std::vector<RawObservation>> by_tag_;  // observations_ again, by tag id
  long frames_ = 0;
};

}  // namespace tcf::perception
