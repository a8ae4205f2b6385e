#pragma once
// The page `tenon view` writes: three.js and viewer/viewer.js inlined in
// viewer/page.html around the scene's data (docs/cli.md).

#include <string>

namespace tenon::cli {

namespace assets {
std::string Three();   ///< three.min.js, or empty when the build had none
std::string Script();  ///< viewer/viewer.js
std::string Page();    ///< viewer/page.html
}  // namespace assets

/// Whether this build holds three.js.
inline bool HaveViewerAssets() { return !assets::Three().empty(); }

/// The page: `/*TENON_TITLE*/`, `/*TENON_THREE*/`, `/*TENON_DATA*/` and
/// `/*TENON_VIEWER*/` of the template replaced. `</` in the data is written
/// `<\/`, so that nothing in it ends its script element.
inline std::string ViewerPage(const std::string& title, const std::string& data_json) {
  std::string data;
  for (std::size_t i = 0; i < data_json.size(); ++i) {
    if (data_json[i] == '<' && i + 1 < data_json.size() && data_json[i + 1] == '/') data += "<\\";
    else data += data_json[i];
  }
  std::string safe_title;
  for (char c : title) {
    if (c == '<') safe_title += "&lt;";
    else if (c == '>') safe_title += "&gt;";
    else if (c == '&') safe_title += "&amp;";
    else safe_title += c;
  }
  std::string page = assets::Page();
  const auto put = [&](const std::string& key, const std::string& value) {
    const auto at = page.find(key);
    if (at != std::string::npos) page.replace(at, key.size(), value);
  };
  // The markers stand in this order in the page; replaced from the last,
  // each is found before any text put in, never inside it.
  put("/*TENON_VIEWER*/", assets::Script());
  put("/*TENON_DATA*/", data);
  put("/*TENON_THREE*/", assets::Three());
  put("/*TENON_TITLE*/", safe_title);
  return page;
}

}  // namespace tenon::cli
