// ros2idl schemas from IDL text: declarations split per module, the asked type first.
#include "common/record/ros2idl.hpp"

#include <gtest/gtest.h>

namespace tcf::record {
namespace {

constexpr std::string_view kGeometry = R"(// header comment
#ifndef G
#define G
module tcf {
module msg {
// Pose
@final struct Pose {
  double x;  // m
  double y;
};
};  // module msg
};  // module tcf
#endif
)";

constexpr std::string_view kFleet = R"(#include "geometry.idl"
module tcf { module msg {
enum Phase { IDLE, BUSY };
@topic @final struct State { @key long id; Pose pose; Phase phase; sequence<long> done; };
}; };
)";

TEST(Ros2idl, SplitsDeclarationsWithTheirModules) {
  const auto decls = idl_declarations({kGeometry, kFleet});
  ASSERT_EQ(decls.size(), 3u);
  EXPECT_EQ(decls[0].name, "Pose");
  EXPECT_EQ(decls[1].name, "Phase");
  EXPECT_EQ(decls[2].name, "State");
  EXPECT_EQ(decls[2].modules, (std::vector<std::string>{"tcf", "msg"}));
  EXPECT_EQ(decls[0].text, "@final struct Pose {\n  double x;  \n  double y;\n};");
  EXPECT_EQ(decls[2].text.rfind("@topic @final struct State {", 0), 0u);
}

TEST(Ros2idl, AskedTypeComesFirstThenTheRest) {
  const auto decls = idl_declarations({kGeometry, kFleet});
  const std::string schema = ros2idl_schema("tcf::msg::State", decls);
  EXPECT_EQ(schema.rfind("module tcf {\nmodule msg {\n@topic @final struct State {", 0), 0u);
  const auto pose = schema.find("struct Pose");
  const auto phase = schema.find("enum Phase");
  EXPECT_NE(pose, std::string::npos);
  EXPECT_NE(phase, std::string::npos);
  EXPECT_GT(phase, schema.find("struct State"));
  EXPECT_EQ(schema.find('#'), std::string::npos);
  EXPECT_EQ(schema.find("//"), std::string::npos);
  EXPECT_EQ(ros2idl_schema("tcf/msg/State", decls), schema);
  EXPECT_THROW(ros2idl_schema("tcf/msg/Missing", decls), std::invalid_argument);
}

TEST(Ros2idl, RejectsUnbalancedText) {
  EXPECT_THROW(idl_declarations({"module a { struct X { long y; };"}), std::invalid_argument);
  EXPECT_THROW(idl_declarations({"module a { struct X { long y; };};};"}), std::invalid_argument);
}

}  // namespace
}  // namespace tcf::record
