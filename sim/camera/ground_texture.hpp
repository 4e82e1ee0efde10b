#pragma once
// A seeded, tileable ground texture: smooth value noise of a few octaves in mid-gray, so
// the ground has structure (like grass or concrete) without tag-like edges.
#include <opencv2/core.hpp>

#include "common/core/rng.hpp"

namespace tcf::sim {

struct GroundTextureParams {
  int size_px = 512;            ///< tile side in texels, a power of two >= 16
  double tile_m = 8.0;          ///< world side length of one tile (m), > 0; tiles repeat
  double mean_gray = 128.0;     ///< mean intensity, [0, 255]
  double contrast_gray = 30.0;  ///< peak deviation from the mean, >= 0
  int octaves = 6;              ///< noise octaves, coarsest 4 cells per tile, >= 1
};

struct GroundTexture {
  cv::Mat tile;                ///< CV_8UC1, size_px x size_px, wraps at its edges
  double metres_per_px = 0.0;  ///< tile_m / size_px
};

/// Generates a texture; the same Rng state gives the same texture.
GroundTexture make_ground_texture(const GroundTextureParams& params, Rng& rng);

}  // namespace tcf::sim
