#include "sim/camera/camera_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "common/perception/camera_model.hpp"
#include "sim/camera/tag_bitmap.hpp"

namespace tcf::sim {
namespace {

using perception::project_to_pixel;

// Rays closer to the horizon than this (-dz / |d|) are drawn as sky (haze): the ground
// there is more than ~50 heights away and would only alias.
constexpr double kMinRayDown = 0.02;

cv::Matx33d translation(double dx, double dy) { return {1, 0, dx, 0, 1, dy, 0, 0, 1}; }
cv::Matx33d scaling(double s) { return {s, 0, 0, 0, s, 0, 0, 0, 1}; }

// Our pixel coordinates put pixel (i, j)'s centre at (i + 0.5, j + 0.5); OpenCV's warps put
// it at (i, j). This shifts ours to OpenCV's.
const cv::Matx33d kToOpenCv = translation(-0.5, -0.5);

}  // namespace

CameraRenderer::CameraRenderer(const CameraConfig& camera, std::vector<Poi> pois,
                               const RenderParams& params)
    : camera_((perception::validate_camera(camera, "CameraRenderer camera"), camera)),
      lens_(camera),
      pois_(std::move(pois)),
      params_(params) {
  if (params.supersample < 1 || params.supersample > 8 || params.blur_sigma_px < 0.0 ||
      params.noise_sigma_gray < 0.0 || params.exposure_s < 0.0 ||
      params.exposure_gain_sigma < 0.0) {
    throw std::invalid_argument("RenderParams out of range");
  }
  Rng texture_rng(params.texture_seed);
  ground_ = make_ground_texture(params.ground, texture_rng);
  cv::repeat(ground_.tile, 2, 2, tiled_texture_);
  for (const Poi& poi : pois_) {
    if (!(poi.size_m > 0.0)) throw std::invalid_argument("POI size_m must be > 0");
    cv::Mat bits = tag36h11_bitmap(poi.tag_id), levels;
    const double span = params.tag_white_gray - params.tag_black_gray;
    bits.convertTo(levels, CV_32F, span / 255.0, params.tag_black_gray);
    cv::Mat channels[2] = {levels, cv::Mat::ones(levels.size(), CV_32F)}, pair;
    cv::merge(channels, 2, pair);  // (gray level, coverage)
    bitmaps_.push_back(pair);
  }
}

std::array<Eigen::Vector3d, 4> CameraRenderer::bitmap_corners(std::size_t i,
                                                              double extent_cells) const {
  const Poi& poi = pois_[i];
  const double cell_m = poi.size_m / tag36h11_layout().width_at_border;
  // Bitmap columns run along the tag's x axis (yaw), bitmap rows downwards = along -y_tag:
  // seen from above, the marker appears as its bitmap, unmirrored.
  const Eigen::Vector3d ex(std::cos(poi.yaw_rad), std::sin(poi.yaw_rad), 0.0);
  const Eigen::Vector3d ey_down(std::sin(poi.yaw_rad), -std::cos(poi.yaw_rad), 0.0);
  const double h = 0.5 * extent_cells * cell_m;
  return {poi.position - h * ex - h * ey_down, poi.position + h * ex - h * ey_down,
          poi.position + h * ex + h * ey_down, poi.position - h * ex + h * ey_down};
}

cv::Mat CameraRenderer::render(const Eigen::Isometry3d& world_from_camera, Rng* noise_rng,
                               const ExposurePoses* exposure) const {
  const CameraConfig& canvas_camera = lens_.canvas();
  cv::Mat canvas(canvas_camera.height_px, canvas_camera.width_px, CV_8UC1);
  draw_ground(canvas, world_from_camera);
  for (std::size_t i = 0; i < pois_.size(); ++i) draw_tag(canvas, world_from_camera, i);
  if (!roofs_.empty()) {
    draw_roofs(canvas, canvas_camera, world_from_camera, roofs_, params_.roof_gray,
               params_.wall_gray);
  }
  if (exposure != nullptr) blur_motion(canvas, world_from_camera, *exposure);
  cv::Mat image = lens_.apply(canvas);
  if (params_.blur_sigma_px > 0.0) {
    cv::GaussianBlur(image, image, cv::Size(0, 0), params_.blur_sigma_px);
  }
  const bool gain = params_.exposure_gain_sigma > 0.0, noise = params_.noise_sigma_gray > 0.0;
  if ((gain || noise) && noise_rng == nullptr) {
    throw std::invalid_argument("render: gain and noise need an Rng");
  }
  if (gain) {
    const double g = std::exp(params_.exposure_gain_sigma * standard_normal(*noise_rng));
    image.convertTo(image, CV_8U, g);  // saturating, as an over-exposed sensor
  }
  if (noise) {
    cv::RNG cv_rng((*noise_rng)());
    cv::Mat noise(image.size(), CV_32F);
    cv_rng.fill(noise, cv::RNG::NORMAL, 0.0, params_.noise_sigma_gray);
    cv::Mat sum;
    image.convertTo(sum, CV_32F);
    sum += noise;
    sum.convertTo(image, CV_8U);  // saturating
  }
  return image;
}

ExposurePoses CameraRenderer::exposure_poses(const perception::BodyPose& body,
                                             const BodyMotion& motion) const {
  const double half = 0.5 * params_.exposure_s;
  perception::BodyPose start = body, end = body;
  start.position_m -= half * motion.velocity_mps;
  end.position_m += half * motion.velocity_mps;
  start.yaw_rad -= half * motion.yaw_rate_radps;
  end.yaw_rad += half * motion.yaw_rate_radps;
  return {perception::camera_pose_in_world(start, camera_),
          perception::camera_pose_in_world(end, camera_)};
}

cv::Mat CameraRenderer::render(const perception::BodyPose& body, Rng* noise_rng,
                               const BodyMotion& motion) const {
  const Eigen::Isometry3d pose = perception::camera_pose_in_world(body, camera_);
  if (params_.exposure_s <= 0.0) return render(pose, noise_rng);
  const ExposurePoses exposure = exposure_poses(body, motion);
  return render(pose, noise_rng, &exposure);
}

void CameraRenderer::blur_motion(cv::Mat& canvas, const Eigen::Isometry3d& world_from_camera,
                                 const ExposurePoses& exposure) const {
  const CameraConfig& cam = lens_.canvas();
  const cv::Mat sharp = canvas.clone();
  const Eigen::Vector3d origin = world_from_camera.translation();
  const Eigen::Vector3d axis = world_from_camera.linear().col(2);
  if (axis.z() < -kMinRayDown && origin.z() > 0.0) {
    blur_along(canvas,
               blur_displacement_px(cam, exposure, origin + (-origin.z() / axis.z()) * axis));
  }
  const cv::Rect whole(0, 0, canvas.cols, canvas.rows);
  for (std::size_t i = 0; i < pois_.size(); ++i) {
    const Eigen::Vector2d d = blur_displacement_px(cam, exposure, pois_[i].position);
    if (d.norm() < kMinBlurPx) continue;
    double min_x = 1e18, min_y = 1e18, max_x = -1e18, max_y = -1e18;
    bool seen = true;
    for (const auto& corner : bitmap_corners(i, tag36h11_layout().total_width)) {
      const auto px = project_to_pixel(cam, world_from_camera, corner, 0.05);
      if (!px) seen = false;
      if (!px) break;
      min_x = std::min(min_x, px->x());
      max_x = std::max(max_x, px->x());
      min_y = std::min(min_y, px->y());
      max_y = std::max(max_y, px->y());
    }
    if (!seen || max_x < 0 || max_y < 0 || min_x > canvas.cols || min_y > canvas.rows) continue;
    // The tag and the band its edges sweep; the kernel reads half its size beyond that.
    const int pad = static_cast<int>(std::ceil(0.5 * d.norm())) + 2;
    const cv::Rect target =
        cv::Rect(cv::Point(int(std::floor(min_x)) - pad, int(std::floor(min_y)) - pad),
                 cv::Point(int(std::ceil(max_x)) + pad, int(std::ceil(max_y)) + pad)) &
        whole;
    const cv::Rect source =
        cv::Rect(target.tl() - cv::Point(pad, pad), target.br() + cv::Point(pad, pad)) & whole;
    if (target.area() == 0) continue;
    cv::Mat local = sharp(source).clone();
    blur_along(local, d);
    local(target - source.tl()).copyTo(canvas(target));
  }
}

void CameraRenderer::draw_ground(cv::Mat& image, const Eigen::Isometry3d& world_from_camera) const {
  const Eigen::Isometry3d camera_from_world = world_from_camera.inverse();
  const Eigen::Matrix3d& r = camera_from_world.linear();
  const Eigen::Vector3d& t = camera_from_world.translation();
  const double f = lens_.canvas().focal_px, cx = lens_.canvas().cx_px, cy = lens_.canvas().cy_px;
  const cv::Matx33d k(f, 0, cx, 0, f, cy, 0, 0, 1);
  // Plane z = 0 to image: K [r1 r2 t]; texel (a, b) of the 2 x 2 tiled texture sits at
  // world origin_m + (a, b) * metres_per_px. The origin is a whole number of tiles (the
  // texture is periodic) chosen so the centre of view lands in the middle tile: then the
  // warp rarely leaves the texture (OpenCV's wrap-around path is several times slower).
  const double tile_m = ground_.metres_per_px * ground_.tile.cols;
  Eigen::Vector3d centre = world_from_camera.translation();
  const Eigen::Vector3d axis = world_from_camera.linear().col(2);
  if (axis.z() < -kMinRayDown && centre.z() > 0.0) centre += (-centre.z() / axis.z()) * axis;
  const double ox = (std::floor(centre.x() / tile_m) - 0.5) * tile_m;
  const double oy = (std::floor(centre.y() / tile_m) - 0.5) * tile_m;
  const double res = ground_.metres_per_px;
  const cv::Matx33d texel_to_world(res, 0, ox, 0, res, oy, 0, 0, 1);
  const cv::Matx33d plane(r(0, 0), r(0, 1), t.x(), r(1, 0), r(1, 1), t.y(), r(2, 0), r(2, 1),
                          t.z());
  const cv::Matx33d h = kToOpenCv * k * plane * texel_to_world;
  cv::warpPerspective(tiled_texture_, image, h, image.size(), cv::INTER_LINEAR, cv::BORDER_WRAP);

  // Sky: pixels whose ray does not come down steeply enough. The ray's world dz is linear
  // in (u, v): dz = a (u - cx) + b (v - cy) + c f, with (a b c) the last row of ^G R_CI.
  const Eigen::Matrix3d& rw = world_from_camera.linear();
  const double a = rw(2, 0), b = rw(2, 1), c = rw(2, 2);
  const bool above_ground = world_from_camera.translation().z() > 0.0;
  const auto sky = static_cast<std::uint8_t>(std::clamp(params_.sky_gray, 0.0, 255.0));
  auto is_sky = [&](double u, double v) {
    const double dz = a * u + b * v + c * f;
    return !above_ground || -dz < kMinRayDown * std::sqrt(u * u + v * v + f * f);
  };
  // -dz - k |d| is concave in (u, v): if it passes at the four corners it passes inside.
  const double u0 = -cx, v0 = -cy, u1 = image.cols - cx, v1 = image.rows - cy;
  if (!is_sky(u0, v0) && !is_sky(u1, v0) && !is_sky(u0, v1) && !is_sky(u1, v1)) return;
  for (int j = 0; j < image.rows; ++j) {
    const double v = j + 0.5 - cy;
    auto* row = image.ptr<std::uint8_t>(j);
    for (int i = 0; i < image.cols; ++i) {
      if (is_sky(i + 0.5 - cx, v)) row[i] = sky;
    }
  }
}

void CameraRenderer::draw_tag(cv::Mat& image, const Eigen::Isometry3d& world_from_camera,
                              std::size_t i) const {
  const double extent = tag36h11_layout().total_width;
  const auto corners = bitmap_corners(i, extent);
  cv::Point2f dst[4];
  double min_x = 1e18, min_y = 1e18, max_x = -1e18, max_y = -1e18;
  for (int c = 0; c < 4; ++c) {
    const auto px = project_to_pixel(lens_.canvas(), world_from_camera, corners[c], 0.05);
    if (!px) return;  // part of the marker is behind the camera
    dst[c] = cv::Point2f(float(px->x()), float(px->y()));
    min_x = std::min(min_x, px->x());
    max_x = std::max(max_x, px->x());
    min_y = std::min(min_y, px->y());
    max_y = std::max(max_y, px->y());
  }
  const int x0 = std::max(0, int(std::floor(min_x))), y0 = std::max(0, int(std::floor(min_y)));
  const int x1 = std::min(image.cols, int(std::ceil(max_x)));
  const int y1 = std::min(image.rows, int(std::ceil(max_y)));
  if (x1 <= x0 || y1 <= y0) return;
  const int w = x1 - x0, hgt = y1 - y0;
  int s = params_.supersample;
  while (s > 1 && double(w) * hgt * s * s > 4e6) --s;  // very close tags: coarser edges
  // Bitmap cells (cell k covers [k, k+1)) to our pixel coordinates, then to the
  // supersampled ROI's OpenCV pixel indices.
  const cv::Point2f src[4] = {
      {0.f, 0.f}, {float(extent), 0.f}, {float(extent), float(extent)}, {0.f, float(extent)}};
  const cv::Matx33d grid_to_image = cv::getPerspectiveTransform(src, dst);
  const cv::Matx33d h =
      kToOpenCv * scaling(s) * translation(-x0, -y0) * grid_to_image * translation(0.5, 0.5);
  // One warp of the 2-channel (gray level, coverage) bitmap at s x s samples per pixel,
  // then box-averaging: channel 0 is the premultiplied level, channel 1 the alpha.
  cv::Mat hi, lo;
  cv::warpPerspective(bitmaps_[i], hi, h, cv::Size(w * s, hgt * s), cv::INTER_NEAREST,
                      cv::BORDER_CONSTANT, cv::Scalar(0, 0));
  cv::resize(hi, lo, cv::Size(w, hgt), 0, 0, cv::INTER_AREA);
  cv::Mat roi = image(cv::Rect(x0, y0, w, hgt));
  for (int y = 0; y < hgt; ++y) {
    auto* px = roi.ptr<std::uint8_t>(y);
    const auto* src = lo.ptr<cv::Vec2f>(y);
    for (int x = 0; x < w; ++x) {
      const float v = px[x] * (1.0f - src[x][1]) + src[x][0];
      px[x] = cv::saturate_cast<std::uint8_t>(v);
    }
  }
}

bool CameraRenderer::any_poi_in_view(const Eigen::Isometry3d& world_from_camera) const {
  // Called for every camera every period: no allocation.
  const auto in_image = [&](const Eigen::Vector3d& p) {
    const auto px = project_to_pixel(lens_.canvas(), world_from_camera, p, 0.05);
    return px && px->x() >= 0 && px->y() >= 0 && px->x() <= lens_.canvas().width_px &&
           px->y() <= lens_.canvas().height_px;
  };
  for (std::size_t i = 0; i < pois_.size(); ++i) {
    for (const auto& corner : bitmap_corners(i, tag36h11_layout().total_width)) {
      if (in_image(corner)) return true;
    }
    if (in_image(pois_[i].position)) return true;
  }
  return false;
}

std::vector<int> CameraRenderer::visible_pois(const Eigen::Isometry3d& world_from_camera) const {
  std::vector<int> ids;
  for (std::size_t i = 0; i < pois_.size(); ++i) {
    const auto corners = bitmap_corners(i, tag36h11_layout().total_width);
    bool inside = true;
    for (const auto& c : corners) {
      auto px = project_to_pixel(camera_, world_from_camera, c, 0.05);
      if (px) px = perception::distort_pixel(camera_, *px);  // where the lens puts it
      if (!px || px->x() < 0 || px->y() < 0 || px->x() > camera_.width_px ||
          px->y() > camera_.height_px) {
        inside = false;
        break;
      }
    }
    if (inside) ids.push_back(pois_[i].id);
  }
  return ids;
}

}  // namespace tcf::sim
