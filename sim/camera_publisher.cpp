#include "sim/camera_publisher.hpp"

#include <sstream>

#include "common/core/rng.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic_names.hpp"
#include "common/perception/camera_model.hpp"
#include "sim/camera/preview_image.hpp"

namespace tcf::sim {
namespace {
/// The renderer's settings: the flags', with the scenario's sensing model (sensing.hpp) for the
/// exposure and, unless the flags set one, the sensor noise.
RenderParams with_sensing(RenderParams render, const SensingModel& sensing) {
  render.exposure_s = sensing.exposure_s;
  render.exposure_gain_sigma = sensing.exposure_gain_sigma;
  if (render.noise_sigma_gray <= 0.0) render.noise_sigma_gray = sensing.image_noise_gray;
  return render;
}
}  // namespace

struct CameraPublisher::Camera {
  Camera(const dds::Participant& participant, int robot_id, const CameraConfig& config,
         const std::vector<Poi>& pois, const RenderParams& render, std::uint64_t seed,
         const Environment& environment)
      : config(config),
        renderer(config, pois, render),
        noise(seed),
        topic(participant, topics::camera_image(robot_id)),
        writer(participant, topic, dds::qos::lockstep()),
        preview_topic(participant, topics::camera_preview(robot_id)),
        preview_writer(participant, preview_topic, dds::qos::lockstep()) {
    renderer.set_environment(environment);  // roofs hide the tags under them
  }

  CameraConfig config;
  CameraRenderer renderer;
  Rng noise;
  dds::Topic<tcf_msg_CameraFrame> topic;
  dds::Writer<tcf_msg_CameraFrame> writer;
  dds::Topic<tcf_msg_CameraFrame> preview_topic;
  dds::Writer<tcf_msg_CameraFrame> preview_writer;
};

CameraPublisher::CameraPublisher(const dds::Participant& participant, const Scenario& scenario,
                                 const std::vector<Poi>& pois, const RenderParams& render,
                                 std::uint64_t noise_seed) {
  for (const Robot& robot : scenario.robots) {
    const auto& camera = scenario.params(robot.type).camera;
    if (!camera) {
      cameras_.push_back(nullptr);
      continue;
    }
    cameras_.push_back(std::make_unique<Camera>(
        participant, robot.id, *camera, pois, with_sensing(render, scenario.sensing),
        noise_seed + static_cast<std::uint64_t>(robot.id), scenario.environment));
  }
}

CameraPublisher::~CameraPublisher() = default;

int CameraPublisher::cameras() const {
  int n = 0;
  for (const auto& c : cameras_) n += c != nullptr;
  return n;
}

std::vector<bool> CameraPublisher::publish_due(const World& world) {
  std::vector<bool> published(world.bodies().size(), false);
  for (std::size_t i = 0; i < world.bodies().size() && i < cameras_.size(); ++i) {
    Camera* camera = cameras_[i].get();
    const Body& body = world.bodies()[i];
    if (camera == nullptr || body.lost) continue;
    if (world.step() % std::max(1, camera->config.period_steps) != 0) continue;
    perception::BodyPose pose;
    pose.position_m = body.state.position_m;
    pose.yaw_rad = body.state.yaw_rad;
    const Eigen::Isometry3d world_from_camera =
        perception::camera_pose_in_world(pose, camera->config);
    if (!camera->renderer.any_poi_in_view(world_from_camera)) continue;  // bare ground only
    // Blurred by the body's own velocity and yaw rate over the exposure.
    const ExposurePoses exposure = camera->renderer.exposure_poses(
        pose, BodyMotion{body.state.velocity_mps, body.state.yaw_rate_radps});
    const bool blur = camera->renderer.params().exposure_s > 0.0;
    cv::Mat image =
        camera->renderer.render(world_from_camera, &camera->noise, blur ? &exposure : nullptr);
    if (!image.isContinuous()) image = image.clone();
    const std::string encoding = "mono8";
    tcf_msg_CameraFrame frame{};
    frame.robot_id = body.id;
    frame.step = world.step();
    frame.width = image.cols;
    frame.height = image.rows;
    frame.encoding = dds::borrow(encoding);
    frame.camera_pose.x = pose.position_m.x();
    frame.camera_pose.y = pose.position_m.y();
    frame.camera_pose.z = pose.position_m.z();
    frame.camera_pose.yaw = pose.yaw_rad;
    // The message borrows the image's buffer for the write: no copy of the frame.
    dds::borrow(frame.pixels, std::span<std::uint8_t>(image.data, image.total()));
    camera->writer.write(frame);
    // The half-size preview only for a view that reads it: without one it costs nothing.
    if (camera->preview_writer.matched_readers() > 0) {
      const cv::Mat preview = half_resolution(image);
      frame.width = preview.cols;
      frame.height = preview.rows;
      dds::borrow(frame.pixels, std::span<std::uint8_t>(preview.data, preview.total()));
      camera->preview_writer.write(frame);
      ++previews_;
    }
    published[i] = true;
    ++frames_;
  }
  return published;
}

void CameraPublisher::save(ByteWriter& out) {
  std::ostringstream text;
  for (const auto& camera : cameras_) {
    if (camera) text << camera->noise << '\n';
  }
  saved_frames_ = frames_;
  out.put(frames_);
  out.put_string(text.str());
}

void CameraPublisher::restore(ByteReader& in) {
  frames_ = in.get<long>();
  std::istringstream text(in.get_string());
  for (const auto& camera : cameras_) {
    if (camera && !(text >> camera->noise)) {
      throw std::runtime_error("camera noise states do not fit the scenario's cameras");
    }
  }
  saved_frames_ = -1;
}

}  // namespace tcf::sim
