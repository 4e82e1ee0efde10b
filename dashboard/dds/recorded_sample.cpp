#include "dashboard/dds/recorded_sample.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>

#include <stdexcept>
#include <string>

#include "common/dds/sample_check.hpp"
#include "dashboard/dds/cdr.hpp"
#include "dashboard/dds/convert.hpp"
#include "dashboard/dds/online_samples.hpp"

namespace tcf::dash {
namespace {

/// "tcf::msg::RobotState" -> "tcf/msg/RobotState" (the schema names of the recording).
std::string schema_name(const char* idl_name) {
  std::string name = idl_name;
  for (std::size_t p; (p = name.find("::")) != std::string::npos;) name.replace(p, 2, "/");
  return name;
}

template <class T>
std::optional<Message> decode_as(std::string_view schema, std::string_view cdr) {
  static const std::string kName = schema_name(type_name<T>());
  if (schema != kName) return std::nullopt;
  const dds_topic_descriptor_t* descriptor = dds::MessageTraits<T>::descriptor();
  T sample{};
  if (!deserialise_cdr(cdr, descriptor, &sample)) {
    throw std::invalid_argument("not a valid " + kName +
                                " sample in CDR (or one of an older idl/*.idl)");
  }
  struct Free {
    T* s;
    const uint32_t* ops;
    ~Free() { dds_stream_free_sample(s, ops); }
  } free_sample{&sample, descriptor->m_ops};
  if (const auto reason = dds::check_sample(sample)) {
    throw std::invalid_argument(kName + " sample rejected: " + *reason);
  }
  return Message(from_dds(sample));
}

}  // namespace

std::optional<Message> decode_recorded(std::string_view schema, std::string_view cdr) {
  std::optional<Message> m;
  // One type matches at most; the others return nullopt at once (a name comparison).
  if (!m) m = decode_as<tcf_msg_RobotAnnounce>(schema, cdr);
  if (!m) m = decode_as<tcf_msg_RobotState>(schema, cdr);
  if (!m) m = decode_as<tcf_msg_RobotPath>(schema, cdr);
  if (!m) m = decode_as<tcf_msg_TaskSequence>(schema, cdr);
  if (!m) m = decode_as<tcf_msg_TaskStatus>(schema, cdr);
  if (!m) m = decode_as<tcf_msg_MissionStatus>(schema, cdr);
  if (!m) m = decode_as<tcf_msg_PoiEstimate>(schema, cdr);
  if (!m) m = decode_as<tcf_msg_TruthSnapshot>(schema, cdr);
  if (!m) m = decode_as<ReplanSample>(schema, cdr);
  if (!m) m = decode_as<RequestReplySample>(schema, cdr);
  return m;
}

}  // namespace tcf::dash
