#pragma once
// A received sample serialised again as the CDR a DDS writer sends (XCDR1, little endian,
// with the 4-byte encapsulation header CDR_LE), with Cyclone's own stream writer and the
// type's generated serialisation ops: what a `cdr` MCAP channel carries.
#include <dds/dds.h>

#include <string>
#include <string_view>

#include "common/dds/messages.hpp"

namespace tcf::dash {

std::string serialise_cdr(const void* sample, const dds_topic_descriptor_t* descriptor);

template <class T>
std::string to_cdr(const T& sample) {
  return serialise_cdr(&sample, dds::MessageTraits<T>::descriptor());
}

/// Decodes `cdr` (XCDR1 or XCDR2, either endianness, with its encapsulation header) into
/// `sample`, a zero-initialised instance of the descriptor's type; Cyclone validates every
/// length and enum first (the bytes are not trusted). False when malformed: `sample` is then
/// untouched. A decoded sample owns heap memory: free it with dds_stream_free_sample.
bool deserialise_cdr(std::string_view cdr, const dds_topic_descriptor_t* descriptor, void* sample);

/// The IDL type name of T: "tcf::msg::RobotState".
template <class T>
const char* type_name() {
  return dds::MessageTraits<T>::descriptor()->m_typename;
}

}  // namespace tcf::dash
