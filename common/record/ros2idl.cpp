#include "common/record/ros2idl.hpp"

#include <cctype>
#include <stdexcept>

namespace tcf::record {
namespace {

/// Drops lines starting with '#' and // comments (IDL block comments are not used here).
std::string strip(std::string_view text) {
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(at, end - at);
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] != '#') {
      const std::size_t comment = line.find("//");
      out.append(line.substr(0, comment));
      out.push_back('\n');
    }
    at = end + 1;
  }
  return out;
}

std::string trim(std::string_view s) {
  const std::size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string_view::npos) return "";
  const std::size_t b = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(a, b - a + 1));
}

/// The identifier after `keyword` in `decl`, or "".
std::string name_after(const std::string& decl, const std::string& keyword) {
  std::size_t at = 0;
  while ((at = decl.find(keyword, at)) != std::string::npos) {
    const bool starts = at == 0 || !std::isalnum(static_cast<unsigned char>(decl[at - 1]));
    const std::size_t after = at + keyword.size();
    if (starts && after < decl.size() && std::isspace(static_cast<unsigned char>(decl[after]))) {
      std::size_t b = decl.find_first_not_of(" \t\r\n", after);
      std::size_t e = b;
      while (e < decl.size() &&
             (std::isalnum(static_cast<unsigned char>(decl[e])) || decl[e] == '_'))
        ++e;
      return decl.substr(b, e - b);
    }
    at = after;
  }
  return "";
}

void parse(const std::string& text, std::vector<std::string>& modules,
           std::vector<IdlDeclaration>& out) {
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t next = text.find_first_not_of(" \t\r\n;", at);
    if (next == std::string::npos) return;
    if (text[next] == '}') {  // end of a module
      if (modules.empty()) throw std::invalid_argument("idl: unbalanced '}'");
      modules.pop_back();
      at = next + 1;
      continue;
    }
    const std::size_t brace = text.find('{', next);
    if (brace == std::string::npos) throw std::invalid_argument("idl: declaration without '{'");
    const std::string head = text.substr(next, brace - next);
    const std::string module = name_after(head + " ", "module");
    if (!module.empty() && head.find("struct") == std::string::npos &&
        head.find("enum") == std::string::npos) {
      modules.push_back(module);
      at = brace + 1;
      continue;
    }
    int depth = 0;
    std::size_t end = brace;
    for (; end < text.size(); ++end) {
      if (text[end] == '{') ++depth;
      if (text[end] == '}' && --depth == 0) break;
    }
    if (depth != 0) throw std::invalid_argument("idl: unbalanced '{'");
    const std::size_t semi = text.find(';', end);
    if (semi == std::string::npos) throw std::invalid_argument("idl: declaration without ';'");
    IdlDeclaration d;
    d.modules = modules;
    d.text = trim(std::string_view(text).substr(next, semi + 1 - next));
    d.name = name_after(head + " ", "struct");
    if (d.name.empty()) d.name = name_after(head + " ", "enum");
    out.push_back(std::move(d));
    at = semi + 1;
  }
}

std::string qualified(const IdlDeclaration& d) {
  std::string q;
  for (const std::string& m : d.modules) q += m + "/";
  return q + d.name;
}

std::string in_modules(const IdlDeclaration& d) {
  std::string open, close;
  for (const std::string& m : d.modules) {
    open += "module " + m + " {\n";
    close += "};\n";
  }
  return open + d.text + "\n" + close;
}

}  // namespace

std::vector<IdlDeclaration> idl_declarations(const std::vector<std::string_view>& idl_texts) {
  std::vector<IdlDeclaration> out;
  for (const std::string_view text : idl_texts) {
    std::vector<std::string> modules;
    parse(strip(text), modules, out);
    if (!modules.empty()) throw std::invalid_argument("idl: unclosed module");
  }
  return out;
}

std::string ros2idl_schema(std::string_view type_name, const std::vector<IdlDeclaration>& all) {
  std::string wanted(type_name);
  for (std::size_t p; (p = wanted.find("::")) != std::string::npos;) wanted.replace(p, 2, "/");
  std::string root, rest;
  for (const IdlDeclaration& d : all) {
    (qualified(d) == wanted && root.empty() ? root : rest) += in_modules(d);
  }
  if (root.empty()) throw std::invalid_argument("idl: no declaration of " + wanted);
  return root + rest;
}

}  // namespace tcf::record
