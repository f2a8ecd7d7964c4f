// The viewer's page (posetween/scene/viewer.hpp): viewer/src/page.html with
// the title, the job's facts, the GLB's base64 and viewer/dist/viewer.min.js
// put in its four places. Both files are compiled in (cmake/embed_text.cmake).

#include <posetween/scene/viewer.hpp>

#include <cstdint>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <posetween/version.hpp>

#include "write/gltf_file.hpp"

namespace posetween::scene {
namespace embedded {
std::string_view viewer_page_html();
std::string_view viewer_script();
std::string_view viewer_draco();
}  // namespace embedded

namespace {

/// Text for HTML's character data and attribute values.
std::string html_escaped(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

/// The facts as JSON that may stand inside a <script> element: '<' (only
/// ever inside a JSON string) written as \u003c, so that no name closes it.
std::string meta_json(const page_facts& f) {
  nlohmann::json j = {{"title", f.title}};
  if (f.frames > 0) {
    j["frames"] = f.frames;
    j["first"] = f.first;
    j["last"] = f.last;
    j["fps"] = f.fps;
    j["keys"] = f.keys;
  }
  const std::string text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  for (const char c : text) out += c == '<' ? std::string("\\u003c") : std::string(1, c);
  return out;
}

/// `page` with the first `{{key}}` replaced by `value`.
void put_in(std::string& page, std::string_view key, std::string_view value) {
  const std::string mark = "{{" + std::string(key) + "}}";
  const auto at = page.find(mark);
  if (at == std::string::npos) throw std::logic_error("viewer page: no " + mark);
  page.replace(at, mark.size(), value);
}

/// three.js's Draco decoder as two script elements (viewer/build.sh: its
/// wrapper and its WebAssembly, base64, one a line).
std::string draco_scripts() {
  const std::string_view b64 = embedded::viewer_draco();
  const auto line = b64.find('\n');
  if (line == std::string_view::npos) throw std::logic_error("viewer page: the Draco decoder is not two lines");
  const std::string_view js = b64.substr(0, line), wasm = b64.substr(line + 1, b64.find('\n', line + 1) - line - 1);
  return "<script type=\"application/octet-stream\" id=\"posetween-draco-js\">" + std::string(js) +
         "</script>\n<script type=\"application/octet-stream\" id=\"posetween-draco-wasm\">" + std::string(wasm) +
         "</script>\n";
}

}  // namespace

bool glb_uses_draco(std::string_view glb) {
  if (glb.size() < 20 || glb.substr(0, 4) != "glTF" || glb.substr(16, 4) != "JSON") return false;
  std::uint32_t length = 0;
  for (int i = 0; i < 4; ++i) length |= std::uint32_t(static_cast<unsigned char>(glb[12 + std::size_t(i)])) << (8 * i);
  if (glb.size() - 20 < length) return false;
  const auto doc = nlohmann::json::parse(glb.substr(20, length), nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || !doc.contains("extensionsUsed") || !doc["extensionsUsed"].is_array())
    return false;
  for (const auto& e : doc["extensionsUsed"])
    if (e == "KHR_draco_mesh_compression") return true;
  return false;
}

page_around viewer_page_around(const page_facts& facts, bool draco) {
  // Each mark is filled in from the page's end backwards, so that a value
  // (a title that reads "{{META}}") is never taken for a mark.
  const std::string page(embedded::viewer_page_html());
  const std::string glb = "{{GLB}}";
  const auto at = page.find(glb);
  if (at == std::string::npos) throw std::logic_error("viewer page: no " + glb);
  page_around a{page.substr(0, at), page.substr(at + glb.size())};
  put_in(a.after, "SCRIPT", embedded::viewer_script());
  put_in(a.after, "DRACO", draco ? draco_scripts() : std::string());
  put_in(a.before, "META", meta_json(facts));
  put_in(a.before, "TITLE", html_escaped(facts.title.empty() ? "posetween" : facts.title));
  put_in(a.before, "VERSION", posetween::version_string());
  return a;
}

std::string viewer_page(std::string_view glb, const page_facts& facts) {
  const page_around a = viewer_page_around(facts, glb_uses_draco(glb));
  return a.before + base64(glb) + a.after;
}

}  // namespace posetween::scene
