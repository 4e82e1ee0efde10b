#include "common/dds/topic_names.hpp"

#include <fmt/format.h>

namespace tcf::topics {

std::string robot_namespace(int robot_id) { return fmt::format("r{}", robot_id); }
std::string task_sequence(int robot_id) { return fmt::format("r{}/task_sequence", robot_id); }
std::string cmd_vel(int robot_id) { return fmt::format("r{}/cmd_vel", robot_id); }
std::string truth(int robot_id) { return fmt::format("r{}/truth", robot_id); }
std::string host_truth(int host_id) { return fmt::format("h{}/truth", host_id); }
std::string camera_image(int robot_id) { return fmt::format("r{}/camera/image", robot_id); }
std::string camera_preview(int robot_id) { return fmt::format("r{}/camera/preview", robot_id); }

}  // namespace tcf::topics
