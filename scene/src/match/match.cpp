#include "match/match.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

#include <posetween/fit.hpp>

#include "match/nearest.hpp"

namespace posetween::scene {
namespace {

/// The first face where two meshes differ (in size or vertices).
std::size_t first_different_face(const mesh& a, const mesh& b) {
  std::size_t f = 0, k = 0;
  for (; f < std::min(a.face_sizes.size(), b.face_sizes.size()); ++f) {
    if (a.face_sizes[f] != b.face_sizes[f] ||
        !std::equal(a.face_indices.begin() + long(k), a.face_indices.begin() + long(k + a.face_sizes[f]),
                    b.face_indices.begin() + long(k)))
      break;
    k += a.face_sizes[f];
  }
  return f;
}

bool unique_names(const std::vector<part>& parts) {
  std::set<std::string> seen;
  for (const auto& p : parts)
    if (!seen.insert(p.name).second) return false;
  return true;
}

std::string list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < 8; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > 8) out += " and " + std::to_string(names.size() - 8) + " more";
  return out;
}

std::vector<std::size_t> by_name(const scene_parts& a, const scene_parts& b) {
  if (!unique_names(a.parts) || !unique_names(b.parts))
    throw io_error((unique_names(a.parts) ? b.path : a.path) +
                   ": its part names are not unique, so parts cannot be matched by name (--match-parts order or nearest)");
  std::map<std::string, std::size_t> index;
  for (std::size_t q = 0; q < b.parts.size(); ++q) index[b.parts[q].name] = q;
  std::vector<std::size_t> pairs;
  std::vector<std::string> missing, extra;
  for (const auto& p : a.parts) {
    const auto it = index.find(p.name);
    if (it == index.end()) missing.push_back(p.name);
    else pairs.push_back(it->second);
  }
  std::set<std::string> names;
  for (const auto& p : a.parts) names.insert(p.name);
  for (const auto& q : b.parts)
    if (!names.count(q.name)) extra.push_back(q.name);
  if (!missing.empty() || !extra.empty())
    throw io_error(b.path + ": its parts do not match " + a.path + "'s by name" +
                   (missing.empty() ? "" : "; missing here: " + list(missing)) +
                   (extra.empty() ? "" : "; not in " + a.path + ": " + list(extra)));
  return pairs;
}

std::vector<std::size_t> by_order(const scene_parts& a, const scene_parts& b) {
  if (a.parts.size() != b.parts.size())
    throw io_error(b.path + ": has " + std::to_string(b.parts.size()) + " parts, " + a.path + " has " +
                   std::to_string(a.parts.size()));
  std::vector<std::size_t> pairs(a.parts.size());
  for (std::size_t p = 0; p < pairs.size(); ++p) pairs[p] = p;
  return pairs;
}

}  // namespace

std::vector<std::uint32_t> local_faces(const mesh& m, const std::vector<std::size_t>& offsets, const part& p) {
  std::map<std::uint32_t, std::uint32_t> local;
  for (std::size_t i = 0; i < p.vertices.size(); ++i) local[p.vertices[i]] = std::uint32_t(i);
  std::vector<std::uint32_t> out;
  for (const std::uint32_t f : p.faces) {
    out.push_back(m.face_sizes[f]);
    for (std::size_t k = offsets[f]; k < offsets[f + 1]; ++k) {
      const auto it = local.find(m.face_indices[k]);
      out.push_back(it == local.end() ? std::numeric_limits<std::uint32_t>::max() : it->second);
    }
  }
  return out;
}

matched_pose match_start(const scene_data& /*start*/, const std::string& start_path) {
  return {start_path, {}, {}};  // the plan uses START's own vertices (no copy of a large mesh)
}

matched_pose match_by_index(const scene_data& start, const std::string& start_path, scene_data&& pose,
                            const std::string& pose_path) {
  const mesh& a = start.geometry;
  mesh& b = pose.geometry;
  if (a.positions.size() != b.positions.size())
    throw io_error(pose_path + ": has " + std::to_string(b.positions.size()) + " vertices, " + start_path +
                   " has " + std::to_string(a.positions.size()) + ": the poses must be the same mesh");
  if (a.face_sizes != b.face_sizes || a.face_indices != b.face_indices)
    throw io_error(pose_path + ": its faces differ from " + start_path + "'s (" +
                   std::to_string(b.face_sizes.size()) + " vs " + std::to_string(a.face_sizes.size()) +
                   " faces, first difference at face " + std::to_string(first_different_face(a, b)) +
                   "): the poses must be the same mesh");
  return {pose_path, std::move(b.positions), std::move(b.normals)};
}

std::vector<std::size_t> pair_parts(const scene_parts& start, const scene_parts& pose, part_matching how,
                                    double tolerance, std::string& used) {
  if (how == part_matching::automatic) {
    bool names = unique_names(start.parts) && unique_names(pose.parts) && start.parts.size() == pose.parts.size();
    if (names) {
      std::set<std::string> a, b;
      for (const auto& p : start.parts) a.insert(p.name);
      for (const auto& p : pose.parts) b.insert(p.name);
      names = a == b;
    }
    how = names ? part_matching::name : part_matching::order;
    used = names ? "name" : "order";
  }
  if (how == part_matching::name) return by_name(start, pose);
  if (how == part_matching::order) return by_order(start, pose);
  return pair_nearest(start, pose, tolerance);
}

matched_pose match_parts(const scene_parts& start, const scene_parts& pose, const std::vector<std::size_t>& pairs) {
  const mesh& a = start.geometry.geometry;
  const mesh& b = pose.geometry.geometry;
  const auto oa = face_offsets(a), ob = face_offsets(b);
  matched_pose out{pose.path, std::vector<vec3d>(a.positions.size()), {}};
  const bool normals = !b.normals.empty() && !a.normals.empty();
  if (normals) out.normals.resize(a.positions.size());
  for (std::size_t p = 0; p < start.parts.size(); ++p) {
    const part& pa = start.parts[p];
    const part& pb = pose.parts[pairs[p]];
    if (pa.vertices.size() != pb.vertices.size())
      throw io_error(pose.path + ": part '" + pb.name + "' has " + std::to_string(pb.vertices.size()) + " vertices, '" +
                     pa.name + "' of " + start.path + " has " + std::to_string(pa.vertices.size()) +
                     ": matched parts must be the same mesh");
    if (local_faces(a, oa, pa) != local_faces(b, ob, pb))
      throw io_error(pose.path + ": the faces of part '" + pb.name + "' differ from those of '" + pa.name + "' of " +
                     start.path + ": matched parts must be the same mesh");
    for (std::size_t i = 0; i < pa.vertices.size(); ++i) {
      out.positions[pa.vertices[i]] = b.positions[pb.vertices[i]];
      if (normals) out.normals[pa.vertices[i]] = b.normals[pb.vertices[i]];
    }
  }
  return out;
}

}  // namespace posetween::scene
