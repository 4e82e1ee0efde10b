#pragma once
// Netpbm greymap reader (PGM: P5 binary, P2 ASCII), the image format of ROS map_server maps.
#include <cstdint>
#include <string>
#include <vector>

namespace tcf {

/// A grey image as stored: row 0 is the TOP row.
struct GreyImage {
  int width = 0;
  int height = 0;
  int max_value = 255;                ///< maxval of the header, in [1, 65535]
  std::vector<std::uint16_t> pixels;  ///< row-major, width * height values in [0, max_value]
};

/// Images with more pixels are refused (a 64 MB file of 8-bit pixels holds about this many).
inline constexpr long long kMaxImagePixels = 1LL << 26;

/// Parses a whole PGM file's bytes; throws InputError with the reason alone (e.g. "PGM
/// header: expected the width, got 'x'"), which the caller prefixes with file and key.
GreyImage parse_pgm(const std::string& bytes);

}  // namespace tcf
