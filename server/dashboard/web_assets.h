#pragma once
// The dashboard's files (server/dashboard/web/), compiled into the server
// (embed_web_assets.cmake): its page, script and styles, and uPlot (web/vendor/uplot/).

#include <cstddef>
#include <string_view>
#include <vector>

namespace hotbed::server {

struct WebAsset {
  std::string_view path;  ///< "/index.html", "/vendor/uplot/uPlot.iife.min.js", …
  const unsigned char* data;
  std::size_t size;
};

/// Every asset, by path.
const std::vector<WebAsset>& web_assets();

/// The asset at `path`; nullptr when there is none.
const WebAsset* find_web_asset(std::string_view path);

/// The Content-Type for a path's extension (html, js, css, png, txt).
std::string_view content_type_of(std::string_view path);

}  // namespace hotbed::server
