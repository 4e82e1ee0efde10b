// Request storm from one process: N requests written at one moment on mission/task_request
// (each with its own id, as N clients would), their replies awaited on
// mission/task_request_reply. Measures what the mission costs a request (the coordinator's
// check, the hold at the sim's next step, the re-plan, the reply) without N process
// start-ups and N DDS participants. Every fifth request cancels the add before it (accepted,
// or rejected when it overtakes that add). Prints JSON: answered, accepted, rejected, answer
// time p50 / p99 / max (from the start of a request's write to its reply's arrival, s) and
// the time the 100 writes took (write_loop_s).
//   bench_requests --domain D [--requests N] [--first-task-id ID] [--timeout-s S]
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "common/dds/client_config.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/request_client.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/topic_names.hpp"
#include "common/dds/waitset.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  tcf::dds::DdsOptions dds;
  int requests = 100;
  int first_task_id = 100000;
  double timeout_s = 60.0;
};

tcf_msg_TaskRequest request_of(int i, const Options& o, const std::string& id,
                               const std::string& yaml) {
  tcf_msg_TaskRequest r{};
  r.request_id = tcf::dds::borrow(id);
  r.task_yaml = tcf::dds::borrow(yaml);
  const bool cancel = i % 5 == 4;
  r.kind = cancel ? tcf_msg_REQUEST_CANCEL : tcf_msg_REQUEST_ADD;
  r.task_id = cancel ? o.first_task_id + i - 1 : -1;
  return r;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

int run(const Options& o) {
  tcf::dds::RequestClient client(o.dds, "bench-requests");
  auto& writer = client.writer;
  auto& reader = client.reader;
  auto& waitset = client.waitset;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(o.timeout_s));
  client.wait_for_coordinator<Clock>(deadline);
  std::map<std::string, Clock::time_point> written;  // request id -> when its write began
  std::vector<double> answer_s;
  int accepted = 0;
  const auto take_replies = [&] {
    reader.take_each([&](const tcf_msg_TaskRequestReply& reply) {
      const auto it = written.find(tcf::dds::text(reply.request_id));
      if (it == written.end()) return;
      answer_s.push_back(std::chrono::duration<double>(Clock::now() - it->second).count());
      accepted += reply.accepted ? 1 : 0;
      written.erase(it);  // a reply sent twice counts once
    });
  };
  const std::string prefix = fmt::format("bench-{}-", Clock::now().time_since_epoch().count());
  const auto loop_start = Clock::now();
  for (int i = 0; i < o.requests; ++i) {
    const std::string id = prefix + std::to_string(i);
    const std::string yaml = fmt::format("{{id: {}, type: B, location: [{}, {}]}}",
                                         o.first_task_id + i, i % 20 - 10, i / 20 - 2);
    written[id] = Clock::now();  // the answer's time includes the write itself
    writer.write(request_of(i, o, id, yaml));
    take_replies();  // replies to the first requests may come before the last is written
  }
  const double write_loop_s = std::chrono::duration<double>(Clock::now() - loop_start).count();
  while (!written.empty() && Clock::now() < deadline) {
    take_replies();
    waitset.wait(std::chrono::milliseconds(100));
  }
  const nlohmann::json out = {{"requests", o.requests},
                              {"answered", answer_s.size()},
                              {"accepted", accepted},
                              {"rejected", static_cast<int>(answer_s.size()) - accepted},
                              {"answer_p50_s", quantile(answer_s, 0.5)},
                              {"answer_p99_s", quantile(answer_s, 0.99)},
                              {"answer_max_s", quantile(answer_s, 1.0)},
                              {"write_loop_s", write_loop_s}};
  std::cout << out.dump() << "\n";
  return static_cast<int>(answer_s.size()) == o.requests ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app("Request storm from one process against a running mission (JSON on stdout)");
  tcf::dds::add_dds_options(app, o.dds);
  app.add_option("--requests", o.requests, "Requests written at once")
      ->check(CLI::Range(1, 100000));
  app.add_option("--first-task-id", o.first_task_id, "Task id of the first add")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--timeout-s", o.timeout_s, "Give up after this long")
      ->check(CLI::Range(0.1, 3600.0));
  CLI11_PARSE(app, argc, argv);
  return run(o);
}
