// The replay page: viewer/replay.html with the player's styles, script and the runs' data
// put in place of its three markers.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hribench/io/files.h"
#include "hribench/view/replay.h"
#include "viewer_assets.h"

namespace hribench::view {
namespace {

using nlohmann::json;

/// `page` with each marker replaced by its text. The markers are found in the template
/// alone, before anything is put in, so text that happens to hold a marker stays as it is.
std::string fill(std::string_view page,
                 std::vector<std::pair<std::string_view, std::string_view>> parts) {
  std::vector<std::pair<size_t, size_t>> at;  // marker position, part index
  for (size_t i = 0; i < parts.size(); ++i) {
    const size_t pos = page.find(parts[i].first);
    if (pos == std::string_view::npos) {
      throw std::logic_error("viewer/replay.html lacks the marker " + std::string(parts[i].first));
    }
    at.emplace_back(pos, i);
  }
  std::sort(at.begin(), at.end());
  std::string out;
  size_t from = 0;
  for (const auto& [pos, i] : at) {
    out.append(page.substr(from, pos - from));
    out.append(parts[i].second);
    from = pos + parts[i].first.size();
  }
  out.append(page.substr(from));
  return out;
}

/// JSON that is safe inside <script>: every '<' (only ever inside a JSON string) becomes
/// \u003c, so neither "</script>" nor "<!--" in a label can end or bend the element.
std::string script_safe_json(const json& value) {
  const std::string text = value.dump();
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

/// An embedded file as text.
std::string_view text_of(const unsigned char* bytes, size_t size) {
  return std::string_view(reinterpret_cast<const char*>(bytes), size);
}

}  // namespace

std::string replay_html(const std::vector<json>& runs) {
  const std::string data = script_safe_json(json{{"runs", runs}});
  return fill(text_of(assets::kPageHtml, assets::kPageHtmlSize),
              {{"/*hribench:style*/", text_of(assets::kPlayerCss, assets::kPlayerCssSize)},
               {"<!--hribench:data-->", data},
               {"/*hribench:script*/", text_of(assets::kPlayerJs, assets::kPlayerJsSize)}});
}

void write_replay(const std::filesystem::path& out, const std::vector<json>& runs) {
  io::write_file_atomic(out, replay_html(runs));
}

std::filesystem::path write_run_replay(const std::filesystem::path& dir,
                                       const core::Scenario& scenario) {
  const std::filesystem::path out = dir / "replay.html";
  write_replay(out, {load_replay_run(dir, &scenario)});
  return out;
}

void write_comparison_replay(const std::filesystem::path& out,
                             const std::vector<std::filesystem::path>& dirs,
                             const core::Scenario& scenario) {
  std::vector<json> runs;
  for (const std::filesystem::path& dir : dirs) runs.push_back(load_replay_run(dir, &scenario));
  write_replay(out, runs);
}

}  // namespace hribench::view
