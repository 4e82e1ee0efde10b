// Configuration resolution and the topic-name table.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/core/error.hpp"
#include "common/dds/client_config.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/topic_names.hpp"

namespace tcf::dds {
namespace {

// A profile next to configs/dds/loopback.xml.
std::string profile_path(const std::string& name) {
  return (std::filesystem::path(default_config_path()).parent_path() / name).string();
}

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

// A client announces itself to indices 0-4 only: 7400 + 250 x 147 + 10 + 2i = 44160 + 2i.
TEST(ClientConfig, LoopbackPeersBecomeTheFirstFiveDiscoveryPorts) {
  const std::string loopback = "file://" + default_config_path();
  const std::string xml = client_config(loopback, 147);
  ASSERT_NE(xml, loopback);
  EXPECT_EQ(xml.find("<Peer address=\"127.0.0.1\"/>"), std::string::npos);
  for (const int port : {44160, 44162, 44164, 44166, 44168}) {
    EXPECT_NE(xml.find(fmt::format("<Peer address=\"127.0.0.1:{}\"/>", port)), std::string::npos)
        << port;
  }
  EXPECT_EQ(xml.find("44170"), std::string::npos);
  EXPECT_NE(xml.find("<SPDPInterval>1s</SPDPInterval>"), std::string::npos);  // the rest kept
  DdsOptions options;
  options.domain_id = 147;
  options.config_text = xml;
  EXPECT_NO_THROW(Participant(options, "client-config-test"));  // Cyclone takes it
}

TEST(ClientConfig, OtherProfilesAreKept) {
  const std::string lan = "file://" + profile_path("lan.xml");
  EXPECT_EQ(client_config(lan, 3), lan);
  EXPECT_EQ(client_config("file:///nonexistent.xml", 3), "file:///nonexistent.xml");
  const std::string multicast =
      "<CycloneDDS><Domain><General><AllowMulticast>true"
      "</AllowMulticast></General></Domain></CycloneDDS>";
  EXPECT_EQ(client_config(multicast, 3), multicast);
}

TEST(TopicNames, Ros2StyleNamespaces) {
  EXPECT_EQ(topics::task_sequence(0), "r0/task_sequence");
  EXPECT_EQ(topics::cmd_vel(12), "r12/cmd_vel");
  EXPECT_EQ(topics::camera_image(3), "r3/camera/image");
  EXPECT_EQ(topics::camera_preview(3), "r3/camera/preview");
  EXPECT_STREQ(topics::kAnnounce, "fleet/announce");
  EXPECT_STREQ(topics::kTruth, "sim/truth");
}

}  // namespace
}  // namespace tcf::dds
