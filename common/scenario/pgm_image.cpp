#include "common/scenario/pgm_image.hpp"

#include <fmt/format.h>

#include <cctype>

#include "common/core/error.hpp"

namespace tcf {
namespace {

/// A cursor over the file's bytes that reads the header's whitespace-separated numbers.
class PgmCursor {
 public:
  explicit PgmCursor(const std::string& bytes) : bytes_(bytes) {}

  /// Skips whitespace and '#' comments (to the end of the line).
  void skip_space() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else {
        return;
      }
    }
  }

  /// A decimal number in [lo, hi]; `what` names it in the message.
  long long number(const char* what, long long lo, long long hi) {
    skip_space();
    const std::size_t start = pos_;
    long long value = 0;
    while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
      value = value * 10 + (bytes_[pos_] - '0');
      if (value > hi) throw InputError(fmt::format("{} above {}", what, hi));
      ++pos_;
    }
    if (pos_ == start) {
      if (pos_ >= bytes_.size()) throw InputError(fmt::format("{}: file ends before it", what));
      const auto byte = static_cast<unsigned char>(bytes_[pos_]);
      throw InputError(std::isprint(byte)
                           ? fmt::format("{}: expected a number, got '{}'", what, bytes_[pos_])
                           : fmt::format("{}: expected a number, got byte 0x{:02x}", what, byte));
    }
    if (value < lo) throw InputError(fmt::format("{} {} below {}", what, value, lo));
    return value;
  }

  std::size_t pos() const { return pos_; }
  void advance(std::size_t count) { pos_ += count; }
  std::size_t remaining() const { return bytes_.size() - pos_; }

 private:
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

void read_binary(const std::string& bytes, PgmCursor& cursor, GreyImage& image) {
  // Exactly one whitespace byte ends the header; the raster follows.
  if (cursor.remaining() == 0 || !std::isspace(static_cast<unsigned char>(bytes[cursor.pos()]))) {
    throw InputError("PGM header: expected one whitespace byte after maxval");
  }
  cursor.advance(1);
  const std::size_t bytes_per_pixel = image.max_value < 256 ? 1 : 2;
  const std::size_t expected = image.pixels.size() * bytes_per_pixel;
  if (cursor.remaining() < expected) {
    throw InputError(fmt::format("truncated pixel data (expected {} bytes, got {})", expected,
                                 cursor.remaining()));
  }
  const auto* raster = reinterpret_cast<const unsigned char*>(bytes.data() + cursor.pos());
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const std::uint16_t value =
        bytes_per_pixel == 1 ? raster[i]
                             : static_cast<std::uint16_t>(raster[2 * i] << 8 | raster[2 * i + 1]);
    if (value > image.max_value) {
      throw InputError(fmt::format("pixel {} is {}, above maxval {}", i, value, image.max_value));
    }
    image.pixels[i] = value;
  }
}

void read_ascii(PgmCursor& cursor, GreyImage& image) {
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] =
        static_cast<std::uint16_t>(cursor.number(i == 0 ? "pixel 0" : "pixel", 0, image.max_value));
  }
}

}  // namespace

GreyImage parse_pgm(const std::string& bytes) {
  if (bytes.rfind("\x89PNG", 0) == 0) {
    throw InputError("a PNG image: only PGM (P5, P2) is read, convert it to PGM");
  }
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    throw InputError(
        "not a PGM image (expected magic 'P5' or 'P2'; PNG and other formats are "
        "not supported, convert it to PGM)");
  }
  const bool binary = bytes[1] == '5';
  PgmCursor cursor(bytes);
  cursor.advance(2);
  GreyImage image;
  image.width = static_cast<int>(cursor.number("PGM header: width", 1, kMaxImagePixels));
  image.height = static_cast<int>(cursor.number("PGM header: height", 1, kMaxImagePixels));
  if (static_cast<long long>(image.width) * image.height > kMaxImagePixels) {
    throw InputError(fmt::format("{} x {} pixels, more than the {} an image may have", image.width,
                                 image.height, kMaxImagePixels));
  }
  image.max_value = static_cast<int>(cursor.number("PGM header: maxval", 1, 65535));
  const auto count = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  // An ASCII raster needs at least 2 bytes a pixel: refuse before allocating for a lie.
  if (!binary && cursor.remaining() < 2 * count - 1) {
    throw InputError(fmt::format("truncated pixel data ({} pixels need at least {} bytes, got {})",
                                 count, 2 * count - 1, cursor.remaining()));
  }
  // A binary one needs the byte ending the header plus a byte or two a pixel.
  if (binary && cursor.remaining() < count + 1) {
    throw InputError(fmt::format("truncated pixel data (expected {} bytes, got {})",
                                 count * (image.max_value < 256 ? 1 : 2),
                                 cursor.remaining() == 0 ? 0 : cursor.remaining() - 1));
  }
  image.pixels.assign(count, 0);
  if (binary) {
    read_binary(bytes, cursor, image);
  } else {
    read_ascii(cursor, image);
  }
  return image;
}

}  // namespace tcf
