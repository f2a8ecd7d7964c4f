#include <posetween/scene/options.hpp>

#include <cmath>
#include <sstream>

#include <posetween/scene/errors.hpp>
#include <posetween/scene/motion.hpp>

namespace posetween::scene {
namespace {

/// The value of `names` that `text` is, by index; throws usage_error.
template <class E, std::size_t N>
E one_of(const std::string& text, const char* option, const char* const (&names)[N], const E (&values)[N]) {
  std::string list;
  for (std::size_t i = 0; i < N; ++i) {
    if (text == names[i]) return values[i];
    list += std::string(i == 0 ? "" : i + 1 == N ? " or " : ", ") + names[i];
  }
  throw usage_error(std::string(option) + ": '" + text + "' is not " + list);
}

template <class E, std::size_t N> const char* name_in(E value, const char* const (&names)[N], const E (&values)[N]) {
  for (std::size_t i = 0; i < N; ++i)
    if (values[i] == value) return names[i];
  return "?";
}

using posetween::end_condition;
using posetween::motion;
using posetween::path_kind;
const char* const motion_names[] = {"decoupled", "screw"};
const motion motions[] = {motion::decoupled, motion::screw};
const char* const interp_names[] = {"linear", "smooth"};
const path_kind interps[] = {path_kind::linear, path_kind::smooth};
const char* const end_names[] = {"chord", "natural"};
const end_condition ends[] = {end_condition::chord, end_condition::natural};
const char* const parts_names[] = {"auto", "whole", "components"};
const parts_mode partss[] = {parts_mode::automatic, parts_mode::whole, parts_mode::components};
const char* const match_parts_names[] = {"auto", "name", "order", "nearest"};
const part_matching match_partss[] = {part_matching::automatic, part_matching::name, part_matching::order,
                                      part_matching::nearest};
const char* const match_names[] = {"auto", "index", "geometry"};
const vertex_matching matches[] = {vertex_matching::automatic, vertex_matching::index, vertex_matching::geometry};
const char* const symmetry_names[] = {"error", "smallest"};
const symmetry_rule symmetries[] = {symmetry_rule::error, symmetry_rule::smallest};

/// The comma-separated numbers of `text`, each read whole by `read` (as
/// std::stod, std::stol); nothing if any item is not a number.
template <class F> auto parse_list(const std::string& text, F&& read) -> std::optional<std::vector<decltype(read(text))>> {
  std::vector<decltype(read(text))> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(read(item, &used));
      if (used != item.size()) return std::nullopt;
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  if (v.empty() || text.back() == ',') return std::nullopt;
  return v;
}
const auto read_double = [](const std::string& s, std::size_t* used = nullptr) { return std::stod(s, used); };
const auto read_long = [](const std::string& s, std::size_t* used = nullptr) { return std::stol(s, used); };

}  // namespace

motion parse_motion(const std::string& t) { return one_of(t, "--motion", motion_names, motions); }
path_kind parse_interp(const std::string& t) { return one_of(t, "--interp", interp_names, interps); }
end_condition parse_end_condition(const std::string& t) { return one_of(t, "--end-condition", end_names, ends); }
parts_mode parse_parts(const std::string& t) { return one_of(t, "--parts", parts_names, partss); }
part_matching parse_match_parts(const std::string& t) { return one_of(t, "--match-parts", match_parts_names, match_partss); }
vertex_matching parse_match(const std::string& t) { return one_of(t, "--match", match_names, matches); }
symmetry_rule parse_symmetry(const std::string& t) { return one_of(t, "--symmetry", symmetry_names, symmetries); }

const char* name_of(motion m) { return name_in(m, motion_names, motions); }
const char* name_of(path_kind k) { return name_in(k, interp_names, interps); }
const char* name_of(end_condition e) { return name_in(e, end_names, ends); }
const char* name_of(parts_mode m) { return name_in(m, parts_names, partss); }
const char* name_of(part_matching m) { return name_in(m, match_parts_names, match_partss); }
const char* name_of(vertex_matching m) { return name_in(m, match_names, matches); }
const char* name_of(symmetry_rule r) { return name_in(r, symmetry_names, symmetries); }

ease_spec parse_ease(const std::string& e) {
  using posetween::easingd;
  ease_spec out;
  out.name = e;
  if (e == "linear") out.curve = easingd::linear();
  else if (e == "ease") out.curve = easingd::ease();
  else if (e == "in" || e == "ease-in") out.curve = easingd::ease_in();
  else if (e == "out" || e == "ease-out") out.curve = easingd::ease_out();
  else if (e == "in-out" || e == "ease-in-out") out.curve = easingd::ease_in_out();
  else {
    const std::string prefix = "cubic-bezier:";
    const std::string bad = "--ease: '" + e + "' is not linear, ease, in, out, in-out or cubic-bezier:X1,Y1,X2,Y2";
    const auto list = e.compare(0, prefix.size(), prefix) == 0 ? parse_list(e.substr(prefix.size()), read_double)
                                                               : std::nullopt;
    if (!list) throw usage_error(bad);
    const std::vector<double>& v = *list;
    for (const double x : v)
      if (!std::isfinite(x)) throw usage_error(bad);
    if (v.size() != 4) throw usage_error(bad);
    if (!(v[0] >= 0 && v[0] <= 1 && v[2] >= 0 && v[2] <= 1))
      throw usage_error("--ease: " + e + ": X1 and X2 must lie in [0, 1] (as in CSS), or time would run backwards");
    out.curve = easingd::cubic_bezier(v[0], v[1], v[2], v[3]);
  }
  return out;
}

std::optional<vec3d> parse_pivot(const std::string& s) {
  if (s == "centroid") return std::nullopt;
  if (s == "origin") return vec3d(0);
  const auto v = parse_list(s, read_double);
  if (!v || v->size() != 3 || !std::isfinite((*v)[0]) || !std::isfinite((*v)[1]) || !std::isfinite((*v)[2]))
    throw usage_error("--pivot: '" + s + "' is not centroid, origin or X,Y,Z");
  return vec3d((*v)[0], (*v)[1], (*v)[2]);
}

std::vector<long> parse_integers(const std::string& text, const std::string& option) {
  if (text.empty()) return {};
  const auto v = parse_list(text, read_long);
  if (!v) throw usage_error(option + ": '" + text + "' is not a comma-separated list of integers");
  return *v;
}

std::optional<std::pair<long, long>> parse_frame_range(const std::string& s) {
  if (s.empty()) return std::nullopt;
  const auto colon = s.find(':');
  const auto a = colon == std::string::npos ? std::nullopt : parse_list(s.substr(0, colon), read_long);
  const auto b = colon == std::string::npos ? std::nullopt : parse_list(s.substr(colon + 1), read_long);
  if (!a || !b || a->size() != 1 || b->size() != 1)
    throw usage_error("--frame-range: '" + s + "' is not A:B (frame indices, both included)");
  return std::make_pair(a->front(), b->front());
}

}  // namespace posetween::scene

namespace posetween::scene {

schedule_spec parse_schedule(const std::string& text) {
  schedule_spec s;
  const std::string bad = "--schedule: '" + text + "' is not together, stagger:D (D frames, or Ds seconds), " +
                          "collision-free or collision-free:strict";
  if (text == "together") return s;
  if (text == "collision-free" || text == "collision-free:strict") {
    s.mode = schedule_mode::collision_free;
    s.strict = text != "collision-free";
    return s;
  }
  const std::string prefix = "stagger:";
  if (text.compare(0, prefix.size(), prefix) != 0) throw usage_error(bad);
  std::string d = text.substr(prefix.size());
  if (!d.empty() && d.back() == 's') {
    s.in_seconds = true;
    d.pop_back();
  }
  const auto v = parse_list(d, read_double);
  if (!v || v->size() != 1) throw usage_error(bad);
  if (!(v->front() >= 0) || !std::isfinite(v->front()))
    throw usage_error("--schedule: " + text + ": the delay must be a finite number >= 0");
  s.mode = schedule_mode::stagger;
  s.stagger = v->front();
  return s;
}

std::string name_of(const schedule_spec& s) {
  switch (s.mode) {
    case schedule_mode::together: return "together";
    case schedule_mode::collision_free: return s.strict ? "collision-free:strict" : "collision-free";
    case schedule_mode::stagger: break;
  }
  std::ostringstream o;
  o.precision(17);
  o << "stagger:" << s.stagger << (s.in_seconds ? "s" : "");
  return o.str();
}

}  // namespace posetween::scene
