#include "dashboard/dds/cdr.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>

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

}  // namespace tcf::dash
