#include "coordinator/mission/request_check.hpp"

#include <cstring>

#include "common/dds/sequence.hpp"

namespace tcf::mission {

bool has_usable_request_id(const tcf_msg_TaskRequest& msg) {
  const std::size_t n = msg.request_id == nullptr ? 0 : std::strlen(msg.request_id);
  return n >= 1 && n <= 200;
}

Checked<TaskRequestIn> check_request(const tcf_msg_TaskRequest& msg) {
  if (!has_usable_request_id(msg)) {
    return std::string("request_id must have 1 to 200 characters");
  }
  if (msg.kind != tcf_msg_REQUEST_ADD && msg.kind != tcf_msg_REQUEST_CANCEL) {
    return std::string("kind: unknown request kind");
  }
  TaskRequestIn in;
  in.request_id = dds::text(msg.request_id);
  in.cancel = msg.kind == tcf_msg_REQUEST_CANCEL;
  in.task_yaml = dds::text(msg.task_yaml);
  in.task_id = msg.task_id;
  return in;
}

}  // namespace tcf::mission
