#include "sim/camera/ground_texture.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace tcf::sim {

GroundTexture make_ground_texture(const GroundTextureParams& params, Rng& rng) {
  if (params.size_px < 16 || (params.size_px & (params.size_px - 1)) != 0 ||
      !(params.tile_m > 0.0) || params.octaves < 1 || params.contrast_gray < 0.0) {
    throw std::invalid_argument("GroundTextureParams out of range");
  }
  const int n = params.size_px;
  cv::Mat sum(n, n, CV_32F, cv::Scalar(0));
  double amplitude = 1.0, total = 0.0;
  int cells = 4;
  for (int o = 0; o < params.octaves && cells <= n; ++o, cells *= 2, amplitude *= 0.5) {
    // Random values on a cells x cells lattice, upsampled with wrap-around so the tile
    // repeats seamlessly: pad by one lattice cell on each side, resize, crop.
    cv::Mat lattice(cells, cells, CV_32F);
    for (int r = 0; r < cells; ++r) {
      for (int c = 0; c < cells; ++c) lattice.at<float>(r, c) = float(2.0 * uniform01(rng) - 1.0);
    }
    cv::Mat padded;
    cv::copyMakeBorder(lattice, padded, 2, 2, 2, 2, cv::BORDER_WRAP);
    const int cell_px = n / cells;
    cv::Mat big;
    cv::resize(padded, big, cv::Size((cells + 4) * cell_px, (cells + 4) * cell_px), 0, 0,
               cv::INTER_CUBIC);
    sum += amplitude * big(cv::Rect(2 * cell_px, 2 * cell_px, n, n));
    total += amplitude;
  }
  GroundTexture tex;
  sum.convertTo(tex.tile, CV_8U, params.contrast_gray / total, params.mean_gray);
  tex.metres_per_px = params.tile_m / n;
  return tex;
}

}  // namespace tcf::sim
