// robot_agent --ids: lists and ranges of robot ids, and the errors that name the flag.
#include <gtest/gtest.h>

#include "common/core/error.hpp"
#include "robot_agent/agent/agent_host.hpp"

namespace tcf::agent {
namespace {

TEST(RobotIds, ListsAndRanges) {
  EXPECT_EQ(parse_robot_ids("7", "--ids"), std::vector<int>({7}));
  EXPECT_EQ(parse_robot_ids("0-3", "--ids"), std::vector<int>({0, 1, 2, 3}));
  EXPECT_EQ(parse_robot_ids("0-2,5,9-10", "--ids"), std::vector<int>({0, 1, 2, 5, 9, 10}));
  EXPECT_EQ(parse_robot_ids("0-99", "--ids").size(), 100u);
}

TEST(RobotIds, BadListsNameTheFlagAndTheReason) {
  const std::vector<std::pair<std::string, std::string>> cases = {{"", "empty"},
                                                                  {"3-1", "is empty"},
                                                                  {"1,1", "ascend"},
                                                                  {"5,2", "ascend"},
                                                                  {"a", "not a robot id"},
                                                                  {"-1", "not a robot id"},
                                                                  {"1,,2", "not a robot id"},
                                                                  {"0-200000", "more than"},
                                                                  {"2x", "not a robot id"}};
  for (const auto& [text, reason] : cases) {
    try {
      parse_robot_ids(text, "--ids");
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("--ids"), std::string::npos) << message;
      EXPECT_NE(message.find(reason), std::string::npos) << text << ": " << message;
    }
  }
}

}  // namespace
}  // namespace tcf::agent
