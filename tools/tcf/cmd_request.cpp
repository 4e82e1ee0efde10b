// tcf request add|cancel: asks a running coordinator to add a task or cancel one
// (mission/task_request) and waits for its answer (mission/task_request_reply).
// Exit 0 when accepted (the reply on stdout), 2 when rejected (the reason on stderr),
// 1 when no coordinator answered in time.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common/core/error.hpp"
#include "common/dds/client_config.hpp"
#include "common/dds/error.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/request_client.hpp"
#include "common/dds/sample_check.hpp"
#include "common/dds/sequence.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/topic_names.hpp"
#include "common/dds/waitset.hpp"
#include "tools/tcf/command.hpp"

namespace tcf::cli::cmd_request {
namespace {

struct RequestOptions {
  tcf::dds::DdsOptions dds;
  std::string task;        // add: YAML flow map; cancel: the task id
  std::string request_id;  // empty: a fresh one (make_request_id)
  double timeout_s = 10.0;
  bool json = false;
};

// A request id no other client picks: host, pid, and the time in nanoseconds.
std::string make_request_id() {
  char host[64] = {};
  gethostname(host, sizeof host - 1);
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return fmt::format("{}-{}-{}", host, getpid(),
                     std::chrono::duration_cast<std::chrono::nanoseconds>(now).count());
}

/// `answer_s`: seconds from the request's write to its reply's arrival; `discovery_s`: from
/// the client's start (its participant) to the write (the coordinator found).
struct Timing {
  double answer_s = 0.0;
  double discovery_s = 0.0;
};

void print_reply(const tcf_msg_TaskRequestReply& reply, bool as_json, const Timing& timing) {
  const std::string reason = tcf::dds::text(reply.reason);
  if (!reply.accepted) {
    std::cerr << "tcf request: rejected: " << reason << "\n";
    if (!as_json) return;
  }
  if (as_json) {
    nlohmann::json out = {{"request_id", tcf::dds::text(reply.request_id)},
                          {"accepted", static_cast<bool>(reply.accepted)},
                          {"task_id", reply.task_id},
                          {"plan_id", reply.plan_id},
                          {"robot", reply.robot_id},
                          {"step", reply.step},
                          {"reason", reason},
                          {"answer_s", timing.answer_s},
                          {"discovery_s", timing.discovery_s}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << "accepted: task " << reply.task_id << " in plan " << reply.plan_id
            << (reply.robot_id >= 0 ? fmt::format(" on robot {}", reply.robot_id) : "")
            << " from step " << reply.step << (reason.empty() ? "" : "; " + reason) << "\n";
}

// Sends one request and waits for its reply; sets the exit code.
void send(const RequestOptions& options, bool cancel) {
  tcf_msg_TaskRequest request{};
  if (options.request_id.size() > 200) {
    throw tcf::InputError("--request-id: more than 200 characters");
  }
  const std::string id = options.request_id.empty() ? make_request_id() : options.request_id;
  request.request_id = tcf::dds::borrow(id);
  request.kind = cancel ? tcf_msg_REQUEST_CANCEL : tcf_msg_REQUEST_ADD;
  std::string yaml;
  if (cancel) {
    std::size_t used = 0;
    int task_id = -1;
    try {
      task_id = std::stoi(options.task, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != options.task.size() || task_id < 0) {
      throw tcf::InputError("--task: '" + options.task + "' is not a task id (whole number >= 0)");
    }
    request.task_id = task_id;
  } else {
    yaml = options.task;
    request.task_id = -1;
  }
  request.task_yaml = tcf::dds::borrow(yaml);

  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const auto deadline = started + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(options.timeout_s));
  tcf::dds::RequestClient client(options.dds, "tcf-request");
  auto& writer = client.writer;
  auto& reader = client.reader;
  auto& waitset = client.waitset;
  // Written once the coordinator is matched both ways, the request and its reply travel as
  // live data (request_client.hpp); it is still latched for a coordinator that restarts.
  if (!client.wait_for_coordinator<Clock>(deadline)) {
    std::cerr << "tcf request: no coordinator answered within " << options.timeout_s
              << " s (no coordinator found in DDS domain " << options.dds.domain_id
              << "; is a mission running there?)\n";
    tcf::cli::set_exit_code(1);
    return;
  }
  const auto written = Clock::now();
  writer.write(request);
  const double discovery_s = std::chrono::duration<double>(written - started).count();
  for (;;) {
    bool answered = false;
    reader.take_each([&](const tcf_msg_TaskRequestReply& reply) {
      if (answered || tcf::dds::text(reply.request_id) != id) return;
      if (auto reason = tcf::dds::check_sample(reply)) {
        std::cerr << "tcf request: rejected mission/task_request_reply: " << *reason << "\n";
        return;
      }
      answered = true;
      print_reply(reply, options.json,
                  {std::chrono::duration<double>(Clock::now() - written).count(), discovery_s});
      tcf::cli::set_exit_code(reply.accepted ? 0 : tcf::kExitBadInput);
    });
    if (answered) return;
    if (Clock::now() >= deadline) {
      std::cerr << "tcf request: no coordinator answered within " << options.timeout_s
                << " s (is a mission running in DDS domain " << options.dds.domain_id << "?)\n";
      tcf::cli::set_exit_code(1);
      return;
    }
    waitset.wait(deadline - Clock::now());
  }
}

// DDS failures (no domain, bad configuration) are exit 1 with the message; bad input
// (InputError) goes to main and exit 2.
void send_or_fail(const RequestOptions& options, bool cancel) {
  try {
    send(options, cancel);
  } catch (const tcf::dds::DdsError& e) {
    std::cerr << "tcf request: " << e.what() << "\n";
    tcf::cli::set_exit_code(1);
  }
}

void add_common(CLI::App* sub, RequestOptions& options, const char* task_help) {
  sub->add_option("--task", options.task, task_help)->required();
  sub->add_option("--timeout-s", options.timeout_s, "Wait this long for the coordinator's answer")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  sub->add_option("--request-id", options.request_id,
                  "The request's id (1 to 200 characters; default: host-pid-nanoseconds). Sending "
                  "an id again gets the first answer again, so a client may retry safely");
  sub->add_flag("--json", options.json,
                "Print the reply as JSON (answer_s: write to reply, s; discovery_s: start to "
                "write, the coordinator found)");
  tcf::dds::add_dds_options(*sub, options.dds);
}

void setup(CLI::App& app) {
  auto* request = app.add_subcommand(
      "request",
      "Ask the running mission's coordinator to add or cancel a task (exit 0 accepted, 2 "
      "rejected, 1 no answer)");
  request->require_subcommand(1);
  static RequestOptions add_options, cancel_options;
  auto* add = request->add_subcommand("add", "Add one task, given as a YAML flow map");
  add_common(add, add_options,
             "The task, as in a scenario's tasks: list, e.g. "
             "'{id: 100, type: B, location: [3, 4], height_m: 2}'");
  add->callback([] { send_or_fail(add_options, false); });
  auto* cancel = request->add_subcommand("cancel", "Cancel a task (and its dependants)");
  add_common(cancel, cancel_options, "Id of the task to cancel");
  cancel->callback([] { send_or_fail(cancel_options, true); });
}

const bool registered = tcf::cli::register_command(setup);

}  // namespace
}  // namespace tcf::cli::cmd_request
