#include "plan/schedule_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include <posetween/scene/errors.hpp>

#include "plan/motion_plan.hpp"

namespace posetween::scene {
namespace {

constexpr std::size_t chords = 256;  // per segment, for the arc-length bound
constexpr double spare = 1.01;       // on the chords' sum

bool same_pose(const rigidd& a, const rigidd& b) {
  return a.rotation.x == b.rotation.x && a.rotation.y == b.rotation.y && a.rotation.z == b.rotation.z &&
         a.rotation.w == b.rotation.w && a.translation == b.translation;
}

}  // namespace

rigidd track::at(double u) const { return plan->pose(b, moves ? f0 + u * df : f0); }

double track::arc(double u0, double u1) const {
  u0 = std::max(0.0, u0), u1 = std::min(1.0, u1);
  if (!moves || u1 <= u0) return 0;
  const auto lo = std::size_t(std::floor(u0 * double(chords)));
  const auto hi = std::max(lo + 1, std::min(chords, std::size_t(std::ceil(u1 * double(chords)))));
  double whole = reach[hi] - reach[lo];
  if (hi - lo <= 2) {
    // Within a chord or two: its length at the pace of the fastest of
    // those chords and their neighbours (the motion is smooth at this scale),
    // else an interval much shorter than a chord would be bounded by the
    // whole chord's travel.
    double pace = 0;
    for (std::size_t i = lo > 0 ? lo - 1 : 0; i <= std::min(hi, chords - 1); ++i)
      pace = std::max(pace, reach[i + 1] - reach[i]);
    whole = std::min(whole, (u1 - u0) * double(chords) * pace);
  }
  return whole * spare;
}

track make_track(const motion_plan& plan, std::size_t b, std::size_t s, double radius) {
  const body& bd = plan.bodies()[b];
  track t;
  t.plan = &plan;
  t.b = b;
  t.f0 = double(plan.keys()[s].frame);
  t.df = double(plan.keys()[s + 1].frame) - t.f0;
  t.moves = !bd.still && !same_pose(bd.keys[s].fit.transform, bd.keys[s + 1].fit.transform);
  if (!t.moves) return t;
  t.reach.assign(chords + 1, 0.0);
  rigidd prev = t.at(0);
  for (std::size_t i = 1; i <= chords; ++i) {
    const rigidd x = t.at(double(i) / double(chords));
    const double turn = (x.rotation * prev.rotation.conjugate()).angle();
    t.reach[i] = t.reach[i - 1] + glm::length(x.apply(bd.pivot) - prev.apply(bd.pivot)) + radius * turn;
    prev = x;
  }
  return t;
}

rigidd mover::pose(double f) const {
  const body_timing::place p = t.at(f);
  rigidd x = tr->at(p.u);
  x.translation += p.offset;
  return x;
}

double mover::travel(double f0, double f1) const {
  if (!t.freed || !tr->moves) return 0;
  const double s = t.start, l = t.length;
  const double marks[] = {s, s + t.out_share * l, s + (1 - t.in_share) * l, s + l};
  double slide = 0;
  vec3d last = t.at(f0).offset;
  for (const double m : marks)  // the offset is linear between these
    if (m > f0 && m < f1) {
      const vec3d o = t.at(m).offset;
      slide += glm::length(o - last);
      last = o;
    }
  slide += glm::length(t.at(f1).offset - last);
  return slide + tr->arc(t.at(f0).u, t.at(f1).u);
}

std::vector<std::pair<std::size_t, std::size_t>> overlapping(const std::vector<box>& boxes) {
  std::vector<std::size_t> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return boxes[a].lo.x < boxes[b].lo.x; });
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && boxes[order[j]].lo.x <= boxes[order[i]].hi.x; ++j)
      if (boxes[order[i]].meets(boxes[order[j]]))
        out.emplace_back(std::min(order[i], order[j]), std::max(order[i], order[j]));
  return out;
}

segment_planner::segment_planner(const motion_plan& plan, const body_shapes& shapes, std::size_t s, double clearance,
                                 const std::function<bool()>& cancelled)
    : plan_(plan), shapes_(shapes), clearance_(clearance), cancelled_(cancelled) {
  for (std::size_t b = 0; b < plan.bodies().size(); ++b) {
    tracks_.push_back(make_track(plan, b, s, shapes.radius(b)));
    first_poses_.push_back(tracks_[b].at(0));
    next_poses_.push_back(tracks_[b].at(1));
  }
  find_key_contacts(false);
  find_key_contacts(true);
}

box segment_planner::still_box(std::size_t b, bool next) const {
  box x;
  x.add(key_pose(b, next).apply(plan_.bodies()[b].pivot), shapes_.radius(b));
  return x;
}

namespace {

/// The least distance between segments [p0, p1] and [q0, q1] (Ericson,
/// Real-Time Collision Detection, 5.1.9).
double segment_distance(const vec3d& p0, const vec3d& p1, const vec3d& q0, const vec3d& q1) {
  const vec3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  if (a <= 1e-300 && e <= 1e-300) return glm::length(r);
  double s = 0, t = 0;
  if (a <= 1e-300) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = glm::dot(d1, r);
    if (e <= 1e-300) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = glm::dot(d1, d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) t = 0, s = std::clamp(-c / a, 0.0, 1.0);
      else if (t > 1) t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
    }
  }
  return glm::length((p0 + d1 * s) - (q0 + d2 * t));
}

bool boxes_meet(const vec3d& lo1, const vec3d& hi1, const vec3d& lo2, const vec3d& hi2, double gap) {
  for (int k = 0; k < 3; ++k)
    if (lo1[k] > hi2[k] + gap || lo2[k] > hi1[k] + gap) return false;
  return true;
}

/// Capsule k of a chain (a sphere when the chain has one sample).
void capsule(const sweep_chain& c, std::size_t k, vec3d& p, vec3d& q, vec3d& lo, vec3d& hi) {
  p = c.at[k];
  q = c.at.size() > 1 ? c.at[k + 1] : p;
  lo = glm::min(p, q) - vec3d(c.radius[k]);
  hi = glm::max(p, q) + vec3d(c.radius[k]);
}

/// Whether the capsules around [p, q] (radius rp) and [r, s] (radius rr)
/// come within `gap`, less a margin far above the distance's rounding (a
/// pair left out here is never checked).
bool capsules_meet(const vec3d& p, const vec3d& q, double rp, const vec3d& r, const vec3d& s, double rr, double gap) {
  const double reach = rp + rr + gap;
  const double margin = 1e-12 * (glm::length(p) + glm::length(q) + glm::length(r) + glm::length(s) + reach);
  return segment_distance(p, q, r, s) < reach + margin;
}

}  // namespace

sweep_chain point_chain(const vec3d& centre, double radius) {
  sweep_chain c;
  c.at = {centre};
  c.radius = {radius};
  c.lo = centre - vec3d(radius);
  c.hi = centre + vec3d(radius);
  return c;
}

bool chains_meet(const sweep_chain& a, const sweep_chain& b, double gap) {
  if (!boxes_meet(a.lo, a.hi, b.lo, b.hi, gap)) return false;
  vec3d p, q, lo, hi, r, s, lo2, hi2;
  for (std::size_t i = 0; i < a.radius.size(); ++i) {
    capsule(a, i, p, q, lo, hi);
    if (!boxes_meet(lo, hi, b.lo, b.hi, gap)) continue;
    for (std::size_t j = 0; j < b.radius.size(); ++j) {
      capsule(b, j, r, s, lo2, hi2);
      if (!boxes_meet(lo, hi, lo2, hi2, gap)) continue;
      if (capsules_meet(p, q, a.radius[i], r, s, b.radius[j], gap)) return true;
    }
  }
  return false;
}

bool chains_meet_in_time(const sweep_chain& a, double sa, double la, const sweep_chain& b, double sb, double lb,
                         double gap) {
  if (!boxes_meet(a.lo, a.hi, b.lo, b.hi, gap)) return false;
  constexpr double inf = std::numeric_limits<double>::infinity();
  const auto when = [&](const sweep_chain& c, double s, double l, std::size_t k) {
    const std::size_t n = c.radius.size();
    return std::pair<double, double>{k == 0 ? -inf : s + l * double(k) / double(n),
                                     k + 1 == n ? inf : s + l * double(k + 1) / double(n)};
  };
  vec3d p, q, lo, hi, r, t, lo2, hi2;
  for (std::size_t i = 0; i < a.radius.size(); ++i) {
    capsule(a, i, p, q, lo, hi);
    if (!boxes_meet(lo, hi, b.lo, b.hi, gap)) continue;
    const auto [a0, a1] = when(a, sa, la, i);
    for (std::size_t j = 0; j < b.radius.size(); ++j) {
      const auto [b0, b1] = when(b, sb, lb, j);
      if (b1 < a0 || a1 < b0) continue;  // not at the same time
      capsule(b, j, r, t, lo2, hi2);
      if (!boxes_meet(lo, hi, lo2, hi2, gap)) continue;
      if (capsules_meet(p, q, a.radius[i], r, t, b.radius[j], gap)) return true;
    }
  }
  return false;
}

chain_grid::chain_grid(const box& world, double cell, std::size_t count)
    : origin_(world.lo), filed_(count), seen_(count, 0) {
  const vec3d size = glm::max(world.hi - world.lo, vec3d(0));
  cell_ = std::max({cell, size.x / 64, size.y / 64, size.z / 64, 1e-300});
  for (int k = 0; k < 3; ++k) side_[k] = std::max(1, std::min(64, int(std::ceil(size[k] / cell_))));
  cells_.resize(std::size_t(side_[0]) * std::size_t(side_[1]) * std::size_t(side_[2]));
}

/// Calls f with each cell that a capsule of c, widened by gap, covers
/// (a cell more than once where capsules share it).
template <class F>
void chain_grid::cells(const sweep_chain& c, double gap, const F& f) const {
  vec3d p, q, lo, hi;
  const auto index = [&](double x, int k) {
    const double i = std::floor((x - origin_[k]) / cell_);
    return i < 0 ? 0 : i >= side_[k] - 1 ? side_[k] - 1 : int(i);  // NaN to the last cell
  };
  for (std::size_t i = 0; i < c.radius.size(); ++i) {
    capsule(c, i, p, q, lo, hi);
    int a[3], b[3];
    for (int k = 0; k < 3; ++k) a[k] = index(lo[k] - gap, k), b[k] = index(hi[k] + gap, k);
    for (int x = a[0]; x <= b[0]; ++x)
      for (int y = a[1]; y <= b[1]; ++y)
        for (int z = a[2]; z <= b[2]; ++z) f((std::size_t(x) * side_[1] + std::size_t(y)) * side_[2] + std::size_t(z));
  }
}

void chain_grid::file(std::size_t id, const sweep_chain& c) {
  for (const std::size_t k : filed_[id]) {
    auto& ids = cells_[k];
    ids.erase(std::find(ids.begin(), ids.end(), id));
  }
  filed_[id].clear();
  cells(c, 0, [&](std::size_t k) {
    if (!cells_[k].empty() && cells_[k].back() == id) return;  // filed here by an earlier capsule
    cells_[k].push_back(id);
    filed_[id].push_back(k);
  });
}

const std::vector<std::size_t>& chain_grid::near(const sweep_chain& c, double gap) {
  ++query_;
  out_.clear();
  cells(c, gap, [&](std::size_t k) {
    for (const std::size_t id : cells_[k])
      if (seen_[id] != query_) seen_[id] = query_, out_.push_back(id);
  });
  std::sort(out_.begin(), out_.end());
  return out_;
}

sweep_chain segment_planner::chain(const mover& m) const {
  const std::size_t b = m.tr->b;
  if (!m.t.freed || !m.tr->moves) return still_chain(b, false);
  const vec3d pivot = plan_.bodies()[b].pivot;
  constexpr int chords = 16;
  sweep_chain c;
  const auto f = [&](int k) { return m.t.start + m.t.length * k / chords; };
  for (int k = 0; k <= chords; ++k) c.at.push_back(m.pose(f(k)).apply(pivot));
  for (int k = 0; k < chords; ++k) c.radius.push_back(shapes_.radius(b) + m.travel(f(k), f(k + 1)) / 2);
  c.lo = c.hi = c.at[0];
  for (int k = 0; k < chords; ++k)
    for (const vec3d& p : {c.at[k], c.at[k + 1]}) {
      c.lo = glm::min(c.lo, p - vec3d(c.radius[k]));
      c.hi = glm::max(c.hi, p + vec3d(c.radius[k]));
    }
  return c;
}

sweep_chain segment_planner::still_chain(std::size_t b, bool next) const {
  return point_chain(key_pose(b, next).apply(plan_.bodies()[b].pivot), shapes_.radius(b));
}

void segment_planner::find_key_contacts(bool next) {
  std::vector<box> boxes;
  for (std::size_t b = 0; b < size(); ++b) {
    box x = still_box(b, next);
    x.add(x.lo, clearance_);
    x.add(x.hi, clearance_);
    boxes.push_back(x);
  }
  for (const auto& [a, b] : overlapping(boxes)) {
    if (!moves(a) && !moves(b)) continue;  // two bodies at rest never need checking
    const rigidd& xa = key_pose(a, next);
    const rigidd& xb = key_pose(b, next);
    if (!shapes_.apart(a, xa, b, xb, clearance_)) {
      (next ? next_ : first_).insert(key_of(a, b));
      (next ? next_list_ : first_list_).emplace_back(a, b);
    }
  }
}

verdict segment_planner::certify(std::size_t a, const mover& ma, std::size_t b, const mover& mb, double f0,
                                 double f1) {
  std::vector<double> cuts = {f0, f1};
  for (const mover* m : {&ma, &mb})
    for (const double c : {m->t.start, m->end()})
      if (c > f0 && c < f1) cuts.push_back(c);
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double lo = cuts[i], hi = cuts[i + 1], mid = (lo + hi) / 2;
    if (!(hi > lo) || resting(ma, mb, mid)) continue;
    const verdict v = halve(a, ma, b, mb, lo, hi, exemptions(a, ma, b, mb, mid));
    if (v.contact) return v;
  }
  return {};
}

namespace {

/// The 26 directions to a cube's faces, edges and corners (unit).
const std::array<vec3d, 26>& slide_directions() {
  static const std::array<vec3d, 26> dirs = [] {
    std::array<vec3d, 26> out;
    std::size_t n = 0;
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z)
          if (x || y || z) out[n++] = glm::normalize(vec3d(x, y, z));
    return out;
  }();
  return dirs;
}

}  // namespace

segment_planner::escape& segment_planner::escape_of(std::size_t a, std::size_t b, bool next) {
  escape& e = escapes_[next ? 1 : 0][key_of(a, b)];
  if (e.slide >= 0) return e;
  const std::size_t lo = std::min(a, b), hi = std::max(a, b);
  const rigidd &xl = key_pose(lo, next), &xh = key_pose(hi, next);
  const auto clears = [&](const vec3d& u, double s) {
    rigidd x = xl;
    x.translation += u * s;
    return shapes_.apart(lo, x, hi, xh, clearance_);
  };
  // Past this, the bounding spheres are the clearance apart.
  const vec3d pl = xl.apply(plan_.bodies()[lo].pivot), ph = xh.apply(plan_.bodies()[hi].pivot);
  const double far = glm::length(pl - ph) + shapes_.radius(lo) + shapes_.radius(hi) + 2 * clearance_;
  double best = far;
  for (std::size_t k = 0; k < slide_directions().size(); ++k) {
    const vec3d& u = slide_directions()[k];
    double failed = 0, s = clearance_;
    while (s < best && !clears(u, s)) failed = s, s *= 2;
    if (s >= best) continue;  // not shorter than one found
    while (s - failed > clearance_ / 2) {
      const double m = (failed + s) / 2;
      (clears(u, m) ? s : failed) = m;
    }
    best = s;
    e.last = k;
  }
  e.slide = best + clearance_;
  return e;
}

int segment_planner::deeper(std::size_t a, const rigidd& xa, std::size_t b, const rigidd& xb, int exemptions,
                            double loose) {
  int out = 2;
  for (const bool next : {false, true}) {
    if (!(exemptions & (next ? 2 : 1))) continue;
    escape& e = escape_of(a, b, next);
    const auto& dirs = slide_directions();
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      const std::size_t k = (e.last + i) % dirs.size();  // the last that served, first
      rigidd x = a < b ? xa : xb;
      x.translation += dirs[k] * e.slide;
      const int close = a < b ? shapes_.closeness(a, x, b, xb, loose, clearance_ / 2)
                              : shapes_.closeness(b, x, a, xa, loose, clearance_ / 2);
      if (close == 0) {
        e.last = k;
        return 0;
      }
      if (close == 1) {  // unclear: halve, with this direction first again
        e.last = k;
        out = 1;
        break;
      }
    }
    if (out == 1) break;
  }
  return out;
}

/// Halving: an interval is free where the bodies at its middle are farther
/// apart than both bodies' travel from there plus half the clearance (so
/// that they stay more than half the clearance apart all through it, and a
/// grazing pair needs no endless halving); closer than the clearance at
/// the middle is contact; otherwise its halves are checked. A pair exempt
/// over the interval (`exempt`, exemptions()) may be closer, but then it
/// must be no deeper (deeper()) than in the key pose that exempts it, by the
/// same bound: deeper at the middle is contact.
verdict segment_planner::halve(std::size_t a, const mover& ma, std::size_t b, const mover& mb, double f0, double f1,
                               int exempt) {
  std::vector<std::pair<double, double>> stack{{f0, f1}};
  while (!stack.empty()) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    const double mid = (lo + hi) / 2;
    const double reach =
        std::max(ma.travel(lo, mid), ma.travel(mid, hi)) + std::max(mb.travel(lo, mid), mb.travel(mid, hi));
    const rigidd xa = ma.pose(mid), xb = mb.pose(mid);
    const double loose = reach + clearance_ / 2;
    int close = exempt ? deeper(a, xa, b, xb, exempt, loose) : shapes_.closeness(a, xa, b, xb, loose, clearance_);
    // Deeper, but contact only where it also touches (else clear, or for the
    // halves to decide).
    if (close == 2 && exempt) close = shapes_.closeness(a, xa, b, xb, loose, clearance_);
    if (close == 0) {
      intervals += record ? 1 : 0;
      continue;
    }
    if (close == 2 || hi - lo < 1e-9) return {true, mid};
    if (cancelled_ && cancelled_()) throw interrupted_error("interrupted");
    stack.emplace_back(mid, hi);
    stack.emplace_back(lo, mid);
  }
  return {};
}

}  // namespace posetween::scene
