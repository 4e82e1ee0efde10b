#pragma once
// The text of every idl/*.idl file, embedded at build time (embed_idl.cmake), for the
// ros2idl schemas of the recorded DDS samples.
#include <string_view>
#include <utility>
#include <vector>

namespace tcf::dash {

/// (file name, text) of each IDL file, by file name.
const std::vector<std::pair<std::string_view, std::string_view>>& idl_texts();

}  // namespace tcf::dash
