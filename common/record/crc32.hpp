#pragma once
// CRC-32 as MCAP uses it (the zlib / ISO-HDLC one: reflected polynomial 0xEDB88320,
// initial value and final xor 0xFFFFFFFF), computed incrementally over byte ranges.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace tcf::record {

class Crc32 {
 public:
  void update(const void* data, std::size_t size);
  void update(std::string_view bytes) { update(bytes.data(), bytes.size()); }
  /// CRC of every byte given so far (the running state is kept: update may continue).
  std::uint32_t value() const { return state_ ^ 0xFFFFFFFFu; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

/// CRC-32 of one buffer.
std::uint32_t crc32(std::string_view bytes);

}  // namespace tcf::record
