#pragma once
// Little binary codec for checkpoints of a process's own state (no DDS, no JSON): values are
// appended as their bytes, so a double comes back bit for bit (a resumed run must continue
// exactly). Not a file format for others: a checkpoint is read back by the same executable.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace tcf {

class ByteWriter {
 public:
  template <typename T>
  requires std::is_trivially_copyable_v<T>
  void put(const T& value) {
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes_.append(p, sizeof(T));
  }
  template <typename T>
  void put_vector(const std::vector<T>& values) {
    put<std::uint64_t>(values.size());
    for (const T& v : values) put(v);
  }
  void put_string(std::string_view text) {
    put<std::uint64_t>(text.size());
    bytes_.append(text);
  }
  /// `value` in LEB128: 7 bits a byte, low first (one byte below 128, at most ten).
  void put_varint(std::uint64_t value) {
    char bytes[10];
    std::size_t n = 0;
    while (value >= 0x80) {
      bytes[n++] = static_cast<char>((value & 0x7f) | 0x80);
      value >>= 7;
    }
    bytes[n++] = static_cast<char>(value);
    bytes_.append(bytes, n);
  }
  /// Raw bytes, no length (the reader must know where they end).
  void append(std::string_view bytes) { bytes_.append(bytes); }
  /// Forgets what was written, keeping the buffer (no allocation per checkpoint).
  void clear() { bytes_.clear(); }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

/// Reads what a ByteWriter wrote; throws std::runtime_error("truncated") past the end.
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}

  template <typename T>
  requires std::is_trivially_copyable_v<T> T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <typename T>
  std::vector<T> get_vector() {
    const auto n = get<std::uint64_t>();
    need(n * sizeof(T));  // bounds a corrupt length before allocating
    std::vector<T> values(n);
    for (T& v : values) v = get<T>();
    return values;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string text(bytes_.substr(at_, n));
    at_ += n;
    return text;
  }
  /// What ByteWriter::put_varint wrote; throws std::runtime_error when it is cut short or
  /// longer than 64 bits.
  std::uint64_t get_varint() {
    std::uint64_t value = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      need(1);
      const auto byte = static_cast<unsigned char>(bytes_[at_++]);
      if (shift == 63 && byte > 1) break;
      value |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
      if ((byte & 0x80) == 0) return value;
    }
    throw std::runtime_error("varint longer than 64 bits");
  }
  bool at_end() const { return at_ == bytes_.size(); }
  /// Bytes not read yet.
  std::size_t remaining() const { return bytes_.size() - at_; }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) throw std::runtime_error("truncated");
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
};

/// FNV-1a over 64-bit words (then the tail bytes): tells a complete checkpoint from one a
/// kill cut short, at about 1 ns per 8 bytes (a byte at a time would cost a 12 kB
/// checkpoint of 100 robots 12 us a step).
inline std::uint64_t fnv1a64(std::string_view bytes) {
  constexpr std::uint64_t kPrime = 1099511628211ULL;
  std::uint64_t h = 1469598103934665603ULL;
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t word;
    std::memcpy(&word, bytes.data() + i, 8);
    h = (h ^ word) * kPrime;
  }
  for (; i < bytes.size(); ++i) h = (h ^ static_cast<unsigned char>(bytes[i])) * kPrime;
  return h;
}

}  // namespace tcf
