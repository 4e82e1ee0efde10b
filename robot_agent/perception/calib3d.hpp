#pragma once
// The two functions of OpenCV's calib3d the perception code calls (tag pose, undistortion).
// Where libopencv-calib3d-dev is installed (scripts/setup.sh) this is OpenCV's header, and
// the static_asserts below check the signatures and the flag value given here against it.
// `scripts/setup.sh --main` installs only calib3d's run-time library (libopencv-calib3d406):
// its -dev package pulls features2d-dev -> highgui-dev (Qt, GTK, VTK, ffmpeg): 404 instead
// of 170 packages for the main job (cmake/TcfOpenCV.cmake, docs/benchmarks/build.md). There
// is no calib3d header then, and the two functions are declared here with the same
// signatures, so the same symbols of the same library are called.
#include <opencv2/core.hpp>
#include <type_traits>

namespace tcf::perception::calib3d {

/// cv::solvePnP.
using SolvePnp = bool(cv::InputArray object_points, cv::InputArray image_points,
                      cv::InputArray camera_matrix, cv::InputArray dist_coeffs,
                      cv::OutputArray rvec, cv::OutputArray tvec, bool use_extrinsic_guess,
                      int flags);
/// The cv::undistortPoints overload with a termination criterion.
using UndistortPoints = void(cv::InputArray src, cv::OutputArray dst, cv::InputArray camera_matrix,
                             cv::InputArray dist_coeffs, cv::InputArray r, cv::InputArray p,
                             cv::TermCriteria criteria);
/// cv::SOLVEPNP_IPPE_SQUARE: a square tag's four corners, in the order of localization.cpp.
inline constexpr int kSolvePnpIppeSquare = 7;

}  // namespace tcf::perception::calib3d

#ifdef TCF_OPENCV_CALIB3D_DECLARATIONS
namespace cv {
tcf::perception::calib3d::SolvePnp solvePnP;
tcf::perception::calib3d::UndistortPoints undistortPoints;
}  // namespace cv
#else
#include <opencv2/calib3d.hpp>
// Compiles only if OpenCV declares exactly these overloads.
static_assert(
    std::is_same_v<decltype(static_cast<tcf::perception::calib3d::SolvePnp*>(&cv::solvePnP)),
                   tcf::perception::calib3d::SolvePnp*>);
static_assert(std::is_same_v<decltype(static_cast<tcf::perception::calib3d::UndistortPoints*>(
                                 &cv::undistortPoints)),
                             tcf::perception::calib3d::UndistortPoints*>);
static_assert(tcf::perception::calib3d::kSolvePnpIppeSquare == cv::SOLVEPNP_IPPE_SQUARE);
#endif
