#include "common/dds/qos.hpp"

#include <cmath>

#include "common/dds/error.hpp"

namespace tcf::dds {

Qos::Qos() : qos_(dds_create_qos()) {
  if (!qos_) throw DdsError("dds_create_qos: out of memory");
}

Qos::Qos(const Qos& other) : qos_(dds_create_qos()) {
  if (!qos_) throw DdsError("dds_create_qos: out of memory");
  dds_copy_qos(qos_.get(), other.get());
}

Qos reader_qos(const Qos& qos) {
  Qos copy(qos);
  dds_history_kind_t kind = DDS_HISTORY_KEEP_LAST;
  int32_t depth = 1;
  if (dds_qget_history(copy.get(), &kind, &depth) && kind == DDS_HISTORY_KEEP_LAST &&
      depth < kReaderDepth) {
    dds_qset_history(copy.get(), DDS_HISTORY_KEEP_LAST, kReaderDepth);
  }
  return copy;
}

namespace qos {
namespace {
Qos reliable_keep_last(int depth, dds_durability_kind_t durability) {
  Qos qos;
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, depth);
  dds_qset_durability(qos.get(), durability);
  return qos;
}
}  // namespace

Qos latched() { return reliable_keep_last(1, DDS_DURABILITY_TRANSIENT_LOCAL); }

Qos latched_keep_all() {
  // Keep-last with a depth no mission reaches rather than keep-all: a reliable keep-all
  // writer blocks while a matched reader does not acknowledge, and a reader whose process
  // was killed keeps acknowledging nothing until its participant's lease ends. An agent
  // must not stall the lockstep because a coordinator died.
  return reliable_keep_last(kLatchedHistoryDepth, DDS_DURABILITY_TRANSIENT_LOCAL);
}

Qos latched_history() {
  Qos qos = latched_keep_all();
  dds_qset_durability_service(qos.get(), 0, DDS_HISTORY_KEEP_LAST, kLatchedHistoryDepth,
                              DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  return qos;
}

Qos task_status() {
  return reliable_keep_last(kTaskStatusHistoryDepth, DDS_DURABILITY_TRANSIENT_LOCAL);
}

Qos state(double lease_s) {
  Qos qos = reliable_keep_last(1, DDS_DURABILITY_VOLATILE);
  dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC,
                      static_cast<dds_duration_t>(std::llround(lease_s * 1e9)));
  return qos;
}

Qos lockstep() { return reliable_keep_last(1, DDS_DURABILITY_TRANSIENT_LOCAL); }

}  // namespace qos
}  // namespace tcf::dds
