#pragma once
// The web page's files (dashboard/web/assets/), compiled into the dashboard at build time.
#include <cstddef>
#include <string>
#include <vector>

namespace tcf::dash {

struct WebAsset {
  const char* name;           ///< file name, e.g. "index.html"
  const unsigned char* data;  ///< its bytes
  std::size_t size;           ///< number of bytes
};

/// Every asset, in the order the build listed them.
const std::vector<WebAsset>& web_assets();

/// The asset with this file name, or nullptr.
const WebAsset* find_asset(const std::string& name);

/// `page` with its `placeholder` (an HTML comment) replaced by a JSON script element with
/// this id holding `json_text`, safe to embed in HTML; `page` unchanged without one.
std::string inline_json(const std::string& page, const std::string& placeholder,
                        const std::string& id, const std::string& json_text);

/// `page` with its "<!--TCF_SNAPSHOT-->" placeholder replaced by a JSON script element
/// (id "initial-snapshot") holding `snapshot_json`, safe to embed in HTML.
std::string inline_snapshot(const std::string& page, const std::string& snapshot_json);

/// MIME type from the file extension (html, js, css, svg; else octet-stream).
const char* mime_type(const std::string& name);

}  // namespace tcf::dash
