#include "dashboard/dds/cdr.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsrt/endian.h>

#include <cstdint>

namespace tcf::dash {

std::string serialise_cdr(const void* sample, const dds_topic_descriptor_t* descriptor) {
  constexpr std::uint32_t kXcdr1 = 1;  // CDR_ENC_VERSION_1 (dds/ddsi/q_protocol.h)
  dds_ostream_t os;
  dds_ostream_init(&os, 0, kXcdr1);
  dds_stream_write(&os, static_cast<const char*>(sample), descriptor->m_ops);
  // Encapsulation kind CDR_LE (0x0001, big-endian on the wire), options 0.
  std::string out("\x00\x01\x00\x00", 4);
  out.append(reinterpret_cast<const char*>(os.m_buffer), os.m_index);
  dds_ostream_fini(&os);
  return out;
}

bool deserialise_cdr(std::string_view cdr, const dds_topic_descriptor_t* descriptor, void* sample) {
  if (cdr.size() < 4 || cdr.size() > UINT32_MAX || cdr[0] != 0) return false;
  // Encapsulation kind (big-endian): CDR_BE 0, CDR_LE 1, then XCDR2's PLAIN_CDR2 6/7,
  // D_CDR2 8/9, PL_CDR2 10/11; the low bit says little endian.
  const auto kind = static_cast<unsigned char>(cdr[1]);
  if (kind > 11 || (kind > 1 && kind < 6)) return false;
  const std::uint32_t xcdr = kind >= 6 ? 2 : 1;
  constexpr bool kHostLittle = DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN;
  const bool bswap = ((kind & 1) != 0) != kHostLittle;
  // A private copy: normalisation swaps bytes in place, and malloc's alignment keeps the
  // reads aligned as the payload's offsets assume.
  std::string payload(cdr.substr(4));
  const auto size = static_cast<std::uint32_t>(payload.size());
  std::uint32_t offset = 0;
  if (dds_stream_normalize_data(payload.data(), &offset, size, bswap, xcdr, descriptor->m_ops) ==
      nullptr) {
    return false;
  }
  dds_istream_t is;
  dds_istream_init(&is, size, payload.data(), xcdr);
  dds_stream_read(&is, static_cast<char*>(sample), descriptor->m_ops);
  dds_istream_fini(&is);
  return true;
}

}  // namespace tcf::dash
