// The header checks of header_checks.hpp.

#include "common/files.hpp"
#include "read/header_checks.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <vector>

#include "read/readers.hpp"

namespace posetween::scene {

using readers::fail;

std::string head_of(const std::string& path, std::size_t max) {
  std::ifstream in(files::path_of(path), std::ios::binary);
  std::string s(max, '\0');
  in.read(&s[0], std::streamsize(max));
  s.resize(std::size_t(in.gcount()));
  return s;
}

namespace {

/// One 'element' of a PLY header: its count and the fewest bytes one needs.
struct ply_element {
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t min_bytes = 0;
};

std::uint64_t ply_property_bytes(std::istringstream& words, bool ascii) {
  static const std::map<std::string, int> sizes{
      {"char", 1}, {"uchar", 1}, {"int8", 1}, {"uint8", 1}, {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2}, {"int", 4}, {"uint", 4}, {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  if (ascii) return 2;  // at least one digit and one separator per property
  std::string type;
  words >> type;
  if (type == "list") words >> type;  // the count's type: a list holds at least its count
  return sizes.count(type) ? std::uint64_t(sizes.at(type)) : 1;
}

std::vector<ply_element> ply_elements(const std::string& path, const std::string& header) {
  std::istringstream lines(header);
  std::string line, format;
  std::vector<ply_element> elements;
  while (std::getline(lines, line)) {
    std::istringstream w(line);
    std::string key;
    w >> key;
    if (key == "format") {
      w >> format;
    } else if (key == "element") {
      ply_element e;
      std::string count;
      w >> e.name >> count;
      const auto r = std::from_chars(count.data(), count.data() + count.size(), e.count);
      if (r.ec != std::errc()) fail(path, "bad PLY element count '" + count + "'");
      elements.push_back(e);
    } else if (key == "property" && !elements.empty()) {
      elements.back().min_bytes += ply_property_bytes(w, format == "ascii");
    }
  }
  return elements;
}

}  // namespace

declared_counts check_ply_header(const std::string& path, std::uint64_t size) {
  const std::string head = head_of(path, 1 << 16);
  const auto end = head.find("end_header");
  if (head.compare(0, 3, "ply") != 0 || end == std::string::npos)
    fail(path, "not a PLY file (no 'ply' magic or no 'end_header')");
  declared_counts d;
  std::uint64_t need = end;
  for (const auto& e : ply_elements(path, head.substr(0, end))) {
    if (e.count > (std::uint64_t(1) << 40) / std::max<std::uint64_t>(1, e.min_bytes))
      fail(path, "header declares " + std::to_string(e.count) + " " + e.name + " elements, an absurd count");
    need += e.count * e.min_bytes;
    if (e.name == "vertex") d.vertices = e.count;
    if (e.name == "face") d.faces = e.count;
  }
  if (need > size)
    fail(path, "truncated or corrupt: the header declares " + std::to_string(d.vertices.value_or(0)) +
                   " vertices and " + std::to_string(d.faces.value_or(0)) + " faces, which need at least " +
                   std::to_string(need) + " bytes, but the file has " + std::to_string(size));
  return d;
}

declared_counts check_off_header(const std::string& path, std::uint64_t size) {
  const std::string head = head_of(path, 1 << 12);
  std::istringstream in(head);
  std::string magic, token;
  // Comments may stand anywhere a line may, before the keyword too (CGAL
  // writes "# Output of a CGAL tool" first).
  while (in >> magic && magic[0] == '#') std::getline(in, token);
  if (magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0) fail(path, "not an OFF file (no 'OFF' magic)");
  if (magic.find('4') != std::string::npos || magic.find('n') != std::string::npos)
    fail(path, "'" + magic + "': OFF with four- or n-dimensional vertices is not supported (3D vertices only)");
  std::vector<std::uint64_t> counts;
  while (counts.size() < 3 && in >> token) {
    if (token[0] == '#') {
      std::getline(in, token);
      continue;
    }
    if (token == "BINARY") fail(path, "binary OFF is not supported; write ASCII OFF");
    std::uint64_t v = 0;
    const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
    if (r.ec != std::errc()) fail(path, "bad OFF header count '" + token + "'");
    counts.push_back(v);
  }
  if (counts.size() < 2) fail(path, "OFF header has no vertex and face counts");
  // ASCII: a vertex is at least "0 0 0\n", a face at least "3 0 1 2\n" is 8, "1 0\n" 4.
  if (counts[0] > (std::uint64_t(1) << 36) || counts[1] > (std::uint64_t(1) << 36) ||
      counts[0] * 6 + counts[1] * 4 > size)
    fail(path, "truncated or corrupt: the header declares " + std::to_string(counts[0]) + " vertices and " +
                   std::to_string(counts[1]) + " faces, more than the file's " + std::to_string(size) +
                   " bytes can hold");
  return {counts[0], counts[1]};
}

void check_stl(const std::string& path, std::uint64_t size) {
  const std::string head = head_of(path, 512);
  const bool ascii = head.compare(0, 5, "solid") == 0 && head.find("facet") != std::string::npos;
  if (ascii) return;
  if (size < 84) fail(path, "not an STL file (" + std::to_string(size) + " bytes, less than a binary STL header)");
  std::uint32_t n = 0;
  std::memcpy(&n, head.data() + 80, 4);  // little-endian on every platform we build for
  const std::uint64_t need = 84 + std::uint64_t(n) * 50;
  if (need != size)
    fail(path, "truncated or corrupt binary STL: the header declares " + std::to_string(n) +
                   " triangles (" + std::to_string(need) + " bytes), the file has " + std::to_string(size));
}

}  // namespace posetween::scene
