#include "plan/schedule_check.hpp"

#include <algorithm>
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
  if (!moves || u1 <= u0) return 0;
  const auto lo = std::size_t(std::floor(std::max(0.0, u0) * double(chords)));
  const auto hi = std::min(chords, std::size_t(std::ceil(std::min(1.0, u1) * double(chords))));
  return (reach[hi] - reach[lo]) * spare;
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
  for (std::size_t b = 0; b < plan.bodies().size(); ++b) tracks_.push_back(make_track(plan, b, s, shapes.radius(b)));
  find_key_contacts(false);
  find_key_contacts(true);
}

box segment_planner::still_box(std::size_t b, bool next) const {
  box x;
  x.add(tracks_[b].at(next ? 1 : 0).apply(plan_.bodies()[b].pivot), shapes_.radius(b));
  return x;
}

box segment_planner::sweep(const mover& m) const {
  const std::size_t b = m.tr->b;
  if (!m.t.freed || !m.tr->moves) return still_box(b, false);
  const vec3d pivot = plan_.bodies()[b].pivot;
  box x;
  const int steps = 64;
  for (int i = 0; i < steps; ++i) {
    const double f0 = m.t.start + m.t.length * i / steps, f1 = m.t.start + m.t.length * (i + 1) / steps;
    const double reach = shapes_.radius(b) + m.travel(f0, f1);
    x.add(m.pose(f0).apply(pivot), reach);
    x.add(m.pose(f1).apply(pivot), reach);
  }
  return x;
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
    const rigidd xa = tracks_[a].at(next ? 1 : 0), xb = tracks_[b].at(next ? 1 : 0);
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
    if (!(hi > lo)) continue;
    if (skipped(a, ma, b, mb, mid)) continue;
    const verdict v = halve(a, ma, b, mb, lo, hi);
    if (v.contact) return v;
  }
  return {};
}

/// Halving: an interval is free where the bodies at its middle are farther
/// apart than both bodies' travel from there plus half the clearance (so
/// that they stay more than half the clearance apart all through it, and a
/// grazing pair needs no endless halving); closer than the clearance at
/// the middle is contact; otherwise its halves are checked.
verdict segment_planner::halve(std::size_t a, const mover& ma, std::size_t b, const mover& mb, double f0, double f1) {
  std::vector<std::pair<double, double>> stack{{f0, f1}};
  while (!stack.empty()) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    const double mid = (lo + hi) / 2;
    const double reach =
        std::max(ma.travel(lo, mid), ma.travel(mid, hi)) + std::max(mb.travel(lo, mid), mb.travel(mid, hi));
    const rigidd xa = ma.pose(mid), xb = mb.pose(mid);
    if (shapes_.apart(a, xa, b, xb, reach + clearance_ / 2)) {
      intervals += record ? 1 : 0;
      continue;
    }
    if (!shapes_.apart(a, xa, b, xb, clearance_) || hi - lo < 1e-9) return {true, mid};
    if (cancelled_ && cancelled_()) throw interrupted_error("interrupted");
    stack.emplace_back(mid, hi);
    stack.emplace_back(lo, mid);
  }
  return {};
}

}  // namespace posetween::scene
