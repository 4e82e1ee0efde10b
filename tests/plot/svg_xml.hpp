#pragma once
// Test helper: parses an SVG document with tinyxml2 and finds elements by class.
#include <tinyxml2.h>

#include <algorithm>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace tcf::plot::test {

struct ParsedSvg {
  std::unique_ptr<tinyxml2::XMLDocument> doc = std::make_unique<tinyxml2::XMLDocument>();
  tinyxml2::XMLError error = tinyxml2::XML_SUCCESS;
  std::string error_text;
  const tinyxml2::XMLElement* root() const { return doc->RootElement(); }
};

inline ParsedSvg parse_svg(const std::string& text) {
  ParsedSvg parsed;
  parsed.error = parsed.doc->Parse(text.c_str(), text.size());
  if (parsed.error != tinyxml2::XML_SUCCESS) parsed.error_text = parsed.doc->ErrorStr();
  return parsed;
}

/// True if the space-separated class attribute of `e` contains `name`.
inline bool has_class(const tinyxml2::XMLElement* e, const std::string& name) {
  const char* cls = e->Attribute("class");
  if (cls == nullptr) return false;
  const std::string_view all(cls);
  std::size_t begin = 0;
  while (begin <= all.size()) {
    const std::size_t end = std::min(all.find(' ', begin), all.size());
    if (all.substr(begin, end - begin) == name) return true;
    begin = end + 1;
  }
  return false;
}

inline void collect(const tinyxml2::XMLElement* e, const std::string& tag, const std::string& cls,
                    std::vector<const tinyxml2::XMLElement*>& out) {
  for (; e != nullptr; e = e->NextSiblingElement()) {
    if ((tag.empty() || tag == e->Name()) && (cls.empty() || has_class(e, cls))) out.push_back(e);
    collect(e->FirstChildElement(), tag, cls, out);
  }
}

/// Every element with this tag (empty: any) and class (empty: any), in document order.
inline std::vector<const tinyxml2::XMLElement*> find_all(const ParsedSvg& svg,
                                                         const std::string& tag,
                                                         const std::string& cls) {
  std::vector<const tinyxml2::XMLElement*> out;
  collect(svg.root(), tag, cls, out);
  return out;
}

}  // namespace tcf::plot::test
