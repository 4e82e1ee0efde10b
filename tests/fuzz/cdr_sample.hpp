#pragma once
// A DDS sample built from fuzz bytes the way a reader gets one: the bytes are a CDR
// payload, checked by Cyclone's normalizer (dds_stream_normalize_data: lengths within the
// payload, strings terminated, booleans 0/1, enums in range) and read into the generated C
// struct by dds_stream_read, as Cyclone does for every received sample. What passes is
// what a foreign writer can make a process's validator see.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace tcf::fuzz {

template <class T>
class CdrSample {
 public:
  explicit CdrSample(const dds_topic_descriptor_t& desc) : desc_(desc) {
    std::memset(&value_, 0, sizeof(value_));
  }
  ~CdrSample() { dds_stream_free_sample(&value_, desc_.m_ops); }
  CdrSample(const CdrSample&) = delete;
  CdrSample& operator=(const CdrSample&) = delete;

  /// Reads `size` bytes of CDR (swapped when `bswap`); false when Cyclone rejects them.
  bool decode(const std::uint8_t* data, std::size_t size, bool bswap) {
    if (size > UINT32_MAX) return false;
    // The normalizer swaps in place and the reader needs aligned input: copy.
    std::vector<std::uint64_t> buffer((size + 7) / 8 + 1);
    std::memcpy(buffer.data(), data, size);
    const auto n = static_cast<std::uint32_t>(size);
    const uint32_t xcdr = dds_stream_minimum_xcdr_version(desc_.m_ops);
    std::uint32_t offset = 0;
    if (dds_stream_normalize_data(reinterpret_cast<char*>(buffer.data()), &offset, n, bswap, xcdr,
                                  desc_.m_ops) == nullptr) {
      return false;
    }
    dds_istream_t is;
    dds_istream_init(&is, n, buffer.data(), xcdr);
    dds_stream_read(&is, reinterpret_cast<char*>(&value_), desc_.m_ops);
    dds_istream_fini(&is);
    return true;
  }

  const T& value() const { return value_; }

 private:
  const dds_topic_descriptor_t& desc_;
  T value_;
};

/// `sample` serialized as a reader receives it (native byte order), for seed corpora.
template <class T>
std::string encode(const T& sample, const dds_topic_descriptor_t& desc) {
  dds_ostream_t os;
  dds_ostream_init(&os, 0, dds_stream_minimum_xcdr_version(desc.m_ops));
  dds_stream_write(&os, reinterpret_cast<const char*>(&sample), desc.m_ops);
  std::string out(reinterpret_cast<const char*>(os.m_buffer), os.m_index);
  dds_ostream_fini(&os);
  return out;
}

}  // namespace tcf::fuzz
