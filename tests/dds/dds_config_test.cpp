// Configuration resolution and the topic-name table.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "common/core/error.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::dds {
namespace {

TEST(DdsConfig, ExplicitFileWinsOverEnvironment) {
  DdsOptions options;
  options.config_path = default_config_path();
  EXPECT_EQ(resolve_config(options), "file://" + default_config_path());
}

TEST(DdsConfig, DefaultIsRepositoryLoopbackWhenEnvironmentUnset) {
  const char* saved = std::getenv("CYCLONEDDS_URI");
  const std::string keep = saved ? saved : "";
  unsetenv("CYCLONEDDS_URI");
  EXPECT_EQ(resolve_config(DdsOptions{}), "file://" + default_config_path());
  if (!keep.empty()) setenv("CYCLONEDDS_URI", keep.c_str(), 1);
  // The default file really is the loopback-only configuration.
  std::ifstream in(default_config_path());
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(xml.find("<NetworkInterface name=\"lo\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
}

TEST(DdsConfig, MissingFileIsInputErrorNamingIt) {
  DdsOptions options;
  options.config_path = "/nonexistent/dds.xml";
  try {
    resolve_config(options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dds.xml"), std::string::npos);
  }
}

TEST(DdsConfig, EnvironmentFileUriMustExist) {
  const char* saved = std::getenv("CYCLONEDDS_URI");
  const std::string keep = saved ? saved : "";
  setenv("CYCLONEDDS_URI", "file:///nonexistent/cyclone.xml", 1);
  std::string message;
  try {
    resolve_config(DdsOptions{});
  } catch (const InputError& e) {
    message = e.what();
  }
  setenv("CYCLONEDDS_URI", ("file://" + default_config_path()).c_str(), 1);
  EXPECT_EQ(resolve_config(DdsOptions{}), "file://" + default_config_path());
  if (keep.empty()) {
    unsetenv("CYCLONEDDS_URI");
  } else {
    setenv("CYCLONEDDS_URI", keep.c_str(), 1);
  }
  EXPECT_EQ(message,
            "/nonexistent/cyclone.xml: CYCLONEDDS_URI: cannot open DDS configuration file");
}

TEST(TopicNames, Ros2StyleNamespaces) {
  EXPECT_EQ(topics::task_sequence(0), "r0/task_sequence");
  EXPECT_EQ(topics::cmd_vel(12), "r12/cmd_vel");
  EXPECT_EQ(topics::camera_image(3), "r3/camera/image");
  EXPECT_STREQ(topics::kAnnounce, "fleet/announce");
  EXPECT_STREQ(topics::kTruth, "sim/truth");
}

}  // namespace
}  // namespace tcf::dds
