#pragma once
// MCAP `ros2idl` schemas from OMG IDL files: Foxglove's ros2idl parser decodes a message
// with the first struct of the schema text, so a type's schema is its own declaration
// followed by every other declaration it may need, all in their modules. Preprocessor lines
// (#include guards) and // comments are dropped; annotations (@key, @final) stay.
#include <string>
#include <string_view>
#include <vector>

namespace tcf::record {

/// One top-level declaration (struct or enum) of an IDL module path.
struct IdlDeclaration {
  std::vector<std::string> modules;  ///< {"tcf", "msg"}
  std::string name;                  ///< "RobotState"
  std::string text;                  ///< "@topic @final struct RobotState { ... };"
};

/// The declarations of IDL texts, in order. Throws std::invalid_argument on unbalanced
/// braces.
std::vector<IdlDeclaration> idl_declarations(const std::vector<std::string_view>& idl_texts);

/// Schema text for the type "tcf/msg/RobotState" (or "tcf::msg::RobotState"): that
/// declaration first, then every other one. Throws std::invalid_argument if it is absent.
std::string ros2idl_schema(std::string_view type_name, const std::vector<IdlDeclaration>& all);

}  // namespace tcf::record
