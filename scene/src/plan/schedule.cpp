#include "plan/schedule.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <unordered_map>

#include <posetween/scene/errors.hpp>

#include "common/console.hpp"
#include "common/files.hpp"
#include "plan/motion_plan.hpp"
#include "plan/schedule_check.hpp"

namespace posetween::scene {
namespace {

using clock = std::chrono::steady_clock;

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

/// --order FILE: each body's rank is its first part's line.
std::vector<double> ranks_from_file(const motion_plan& plan, const std::string& path) {
  std::ifstream in(files::path_of(path));
  if (!in) throw io_error("--order " + path + ": cannot read it: " + files::last_reason());
  std::map<std::string, std::size_t> line_of;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    const std::string name = trimmed(line);
    if (name.empty() || name[0] == '#') continue;
    if (!line_of.emplace(name, line_of.size()).second)
      throw usage_error("--order " + path + ": line " + std::to_string(n) + ": '" + name + "' is listed twice");
  }
  std::set<std::string> known;
  for (const part& p : plan.parts()) known.insert(p.name);
  for (const auto& [name, rank] : line_of)
    if (!known.count(name)) throw usage_error("--order " + path + ": no part is named '" + name + "'");
  std::vector<double> ranks(plan.bodies().size(), std::numeric_limits<double>::infinity());
  for (std::size_t p = 0; p < plan.parts().size(); ++p) {
    const auto it = line_of.find(plan.parts()[p].name);
    if (it == line_of.end())
      throw usage_error("--order " + path + ": part '" + plan.parts()[p].name + "' is not listed (list every part)");
    double& r = ranks[plan.body_of(p)];
    r = std::min(r, double(it->second));
  }
  return ranks;
}

/// The centre of the box around every body's bounding sphere at START.
vec3d scene_centre(const motion_plan& plan, const body_shapes& shapes) {
  box all;
  for (std::size_t b = 0; b < plan.bodies().size(); ++b) all.add(plan.bodies()[b].pivot, shapes.radius(b));
  return (all.lo + all.hi) * 0.5;
}

/// Each body's rank under --order (lower goes first).
std::vector<double> order_ranks(const motion_plan& plan, const body_shapes& shapes, const std::string& order,
                                const vec3d& centre) {
  const auto& bodies = plan.bodies();
  std::vector<double> ranks(bodies.size(), 0);
  if (order == "distance" || order == "size") {
    for (std::size_t b = 0; b < bodies.size(); ++b)
      ranks[b] = order == "size" ? shapes.radius(b) : -glm::length(bodies[b].pivot - centre);
    return ranks;
  }
  if (order == "name") {
    std::vector<std::size_t> by(bodies.size());
    std::iota(by.begin(), by.end(), 0);
    std::stable_sort(by.begin(), by.end(), [&](std::size_t a, std::size_t b) { return bodies[a].name < bodies[b].name; });
    for (std::size_t i = 0; i < by.size(); ++i) ranks[by[i]] = double(i);
    return ranks;
  }
  return ranks_from_file(plan, order);
}

/// The bodies in rank order (ties by index).
std::vector<std::size_t> ranked(const std::vector<std::size_t>& bodies, const std::vector<double>& ranks) {
  std::vector<std::size_t> out = bodies;
  std::stable_sort(out.begin(), out.end(), [&](std::size_t a, std::size_t b) { return ranks[a] < ranks[b]; });
  return out;
}

/// A body kept in its next key pose over [0, 1] (for the blocking graph).
mover at_next_pose(const segment_planner& sp, std::size_t b) { return mover{&sp.track_of(b), body_timing{-2, 1}}; }

/// The box around every body's bounding sphere in both key poses.
box world(const segment_planner& sp) {
  box all;
  for (std::size_t b = 0; b < sp.size(); ++b)
    for (const bool next : {false, true}) all.add(sp.still_box(b, next));
  return all;
}

/// Cells four mean radii wide.
double cell_size(const segment_planner& sp) {
  double sum = 0;
  for (std::size_t b = 0; b < sp.size(); ++b) sum += sp.radius(b);
  return sp.size() ? 4 * sum / double(sp.size()) : 1;
}

/// The plan of one segment's collision-free schedule.
class free_planner {
 public:
  free_planner(segment_planner& sp, const std::vector<double>& ranks, const vec3d& centre)
      : sp_(sp), ranks_(ranks), centre_(centre), grid_(world(sp), cell_size(sp), sp.size()) {
    for (std::size_t b = 0; b < sp.size(); ++b) movers_.push_back(sp.at_rest(b));
    state_.assign(sp.size(), waiting);
    variants_.resize(sp.size());
    stopped_by_.resize(sp.size());
    meeting_.resize(sp.size());
    variant_.assign(sp.size(), 0);
    for (std::size_t b = 0; b < sp.size(); ++b) {
      variant_of(b, sp.at_rest(b).t);
      for (const bool next : {false, true}) {
        still_[next].push_back(sp.still_box(b, next));
        scene_[next].add(still_[next].back());
      }
      grid_.file(b, chain(b));
    }
  }
  /// Plans every moving body; the movers in units of one window.
  void run();
  const std::vector<mover>& movers() const { return movers_; }
  double makespan() const { return makespan_; }
  const std::vector<std::vector<std::size_t>>& blockers() const { return blockers_; }

 private:
  enum status { waiting, planned, not_freed };
  std::vector<std::size_t> blocking_order();
  bool fits(std::size_t a, const body_timing& t, std::vector<std::size_t>* blockers);
  std::optional<double> earliest(std::size_t a, body_timing t,
                                 double before = std::numeric_limits<double>::infinity());
  bool place(std::size_t a, body_timing t);
  bool place_led(std::size_t a);
  std::optional<body_timing> led(std::size_t a, double before);
  void retime(std::size_t a, const body_timing& t);
  bool clear_at(std::size_t a, const vec3d& slide, bool next) const;
  double exit_slide(std::size_t a, const vec3d& u, bool next) const;
  void accept(std::size_t a, const body_timing& t);
  void unplan(const std::vector<char>& out, std::deque<std::size_t>& queue);
  void compact();
  std::size_t variant_of(std::size_t a, const body_timing& t);
  bool meets(std::size_t a, std::size_t va, const body_timing& t, std::size_t b);
  const std::vector<std::size_t>& chains_meeting(std::size_t a, std::size_t va);
  void set_rest(std::size_t b);
  /// The body's chain as it is now (planned: its sweep; else its first key pose).
  const sweep_chain& chain(std::size_t b) const { return variants_[b][variant_[b]].chain; }

  /// A body's timing without its start (what its motion is), and the
  /// chain around it.
  struct variant {
    std::array<double, 10> key;
    sweep_chain chain;
  };
  /// A certified check's question: a (variant va) against b (variant vb),
  /// over which interval (kind: both windows; a's window; a's window and
  /// one more), and when: b's start less a's where both move (the check
  /// depends on that alone), else 0: against a body at rest, a's motion
  /// meets the same pose at every start (a start only moves where the
  /// halving is cut, not what it certifies), so a start's scan asks once.
  struct question {
    std::size_t a, va, b, vb;
    int kind;
    double d;
    bool operator==(const question& o) const {
      return a == o.a && va == o.va && b == o.b && vb == o.vb && kind == o.kind && d == o.d;
    }
  };
  struct question_hash {
    std::size_t operator()(const question& q) const {
      std::uint64_t h = q.a * 0x9e3779b97f4a7c15ull ^ (q.b + 0x632be59bd9b4e019ull) * 0xbf58476d1ce4e5b9ull;
      h ^= (q.va * 31 + q.vb * 131 + std::uint64_t(q.kind)) * 0x94d049bb133111ebull;
      h ^= std::hash<double>()(q.d) + 0x9e3779b9 + (h << 6) + (h >> 2);
      return std::size_t(h);
    }
  };

  segment_planner& sp_;
  const std::vector<double>& ranks_;
  vec3d centre_;
  std::vector<mover> movers_;
  std::vector<box> still_[2];  // each body's bounding sphere's box in the first and in the next key pose
  box scene_[2];               // around all of them
  chain_grid grid_;          // every body's chain as it is now
  std::vector<std::size_t> changed_;  // the bodies whose chains changed, in turn
  /// chains_meeting(a, va) as it was once the first `changes` of changed_ were made.
  struct meeting {
    std::size_t changes;
    std::vector<std::size_t> bodies;
  };
  std::vector<std::unordered_map<std::size_t, meeting>> meeting_;  // per body, per variant
  std::vector<std::vector<variant>> variants_;
  std::vector<std::size_t> variant_;  // each body's, as it is now
  // Every certified check made: planning again after an unplanning asks
  // the same questions, and the answers do not change (see question).
  std::unordered_map<question, bool, question_hash> verdicts_;
  std::vector<status> state_;
  std::vector<std::vector<std::size_t>> blockers_;
  std::vector<std::size_t> sequence_;  // the planned bodies, in the order planned
  double makespan_ = 0;
  bool conservative_ = true;  // fits() keeps clear of the bodies not yet planned, in their first key poses
  std::vector<std::vector<std::size_t>> stopped_by_;  // per body, the last (up to 8) that stopped a fits() of it
};

/// The blocking graph's topological order: a's own motion meeting b in its
/// first key pose puts b first; meeting b in its next key pose puts a
/// first. Ties and cycles go by rank.
std::vector<std::size_t> free_planner::blocking_order() {
  const std::size_t n = sp_.size();
  std::vector<std::vector<std::size_t>> after(n);
  std::vector<std::size_t> before(n, 0), moving;
  for (std::size_t a = 0; a < n; ++a) {
    if (!sp_.moves(a)) continue;
    moving.push_back(a);
    const mover ma{&sp_.track_of(a), body_timing{}};
    const sweep_chain sa = sp_.chain(ma);
    for (std::size_t b = 0; b < n; ++b) {
      if (b == a || !sp_.moves(b)) continue;
      if (chains_meet(sa, sp_.still_chain(b, false), sp_.clearance()) &&
          sp_.certify(a, ma, b, sp_.at_rest(b), 0, 1).contact) {
        after[b].push_back(a);
        ++before[a];
      }
      if (chains_meet(sa, sp_.still_chain(b, true), sp_.clearance()) &&
          sp_.certify(a, ma, b, at_next_pose(sp_, b), 0, 1).contact) {
        after[a].push_back(b);
        ++before[b];
      }
    }
  }
  std::vector<std::size_t> out;
  std::set<std::pair<double, std::size_t>> ready;
  std::vector<char> done(n, 0);
  for (const std::size_t a : moving)
    if (before[a] == 0) ready.emplace(ranks_[a], a);
  while (out.size() < moving.size()) {
    if (ready.empty()) {  // a cycle: the body with the fewest waits left (then by rank) goes
      std::size_t pick = n;
      for (const std::size_t a : moving)
        if (!done[a] && (pick == n || before[a] < before[pick] || (before[a] == before[pick] && ranks_[a] < ranks_[pick])))
          pick = a;
      before[pick] = 0;
      ready.emplace(ranks_[pick], pick);
    }
    const std::size_t a = ready.begin()->second;
    ready.erase(ready.begin());
    if (done[a]) continue;
    done[a] = 1;
    out.push_back(a);
    for (const std::size_t b : after[a])
      if (!done[b] && before[b] > 0 && --before[b] == 0) ready.emplace(ranks_[b], b);
  }
  return out;
}

/// The variant of body a with timing t (its start aside), registered on
/// first sight with its chain.
std::size_t free_planner::variant_of(std::size_t a, const body_timing& t) {
  const std::array<double, 10> key{t.length,      t.out_share,   t.in_share,    t.lead_out.x, t.lead_out.y,
                                   t.lead_out.z,  t.lead_in.x,   t.lead_in.y,   t.lead_in.z,
                                   double(t.freed) + 2 * double(t.still)};
  auto& list = variants_[a];
  for (std::size_t v = 0; v < list.size(); ++v)
    if (list[v].key == key) return v;
  body_timing at0 = t;
  at0.start = 0;
  list.push_back({key, sp_.chain(mover{&sp_.track_of(a), at0})});
  return list.size() - 1;
}

/// Whether body a (variant va, timing t) meets body b as b is now, over
/// the time that matters (certified; answers kept); their chains meet.
bool free_planner::meets(std::size_t a, std::size_t va, const body_timing& t, std::size_t b) {
  const bool later = state_[b] == waiting && sp_.moves(b);
  if (b == a || (later && !conservative_)) return false;
  const bool moving = state_[b] == planned;
  const mover ma{&sp_.track_of(a), t};
  const mover& mb = movers_[b];
  const question q{a, va, b, variant_[b], moving ? 0 : later ? 1 : 2, moving ? mb.t.start - t.start : 0};
  const auto it = verdicts_.find(q);
  if (it != verdicts_.end()) return it->second;
  const double f0 = moving ? std::min(t.start, mb.t.start) : t.start;
  const double f1 = moving ? std::max(ma.end(), mb.end()) : later ? ma.end() : ma.end() + 1;
  // Both moving, their chains meet, but maybe never at the same time.
  const bool contact = (!moving || chains_meet_in_time(variants_[a][va].chain, t.start, t.length, chain(b),
                                                       mb.t.start, mb.t.length, sp_.clearance())) &&
                       sp_.certify(a, ma, b, mb, f0, f1).contact;
  // At most about 200 MB of answers (1,000 boxes keep 1.2 million): past
  // that the answers start again (only speed is lost).
  if (verdicts_.size() >= (std::size_t(1) << 21)) verdicts_.clear();
  verdicts_.emplace(q, contact);
  return contact;
}

/// The bodies (ascending) whose chains as they are now meet variant va of
/// body a's. Kept per variant: asked again, only the bodies changed since
/// are looked at again (a start's scan asks it each time, and planning a
/// body again asks for the same variants).
const std::vector<std::size_t>& free_planner::chains_meeting(std::size_t a, std::size_t va) {
  const sweep_chain& mine = variants_[a][va].chain;
  const auto found = meeting_[a].find(va);
  if (found == meeting_[a].end() || changed_.size() - found->second.changes > sp_.size() / 4) {
    meeting& m = meeting_[a][va];
    m = {changed_.size(), {}};
    for (const std::size_t b : grid_.near(mine, sp_.clearance()))
      if (b != a && chains_meet(mine, chain(b), sp_.clearance())) m.bodies.push_back(b);
    return m.bodies;
  }
  meeting& m = found->second;
  if (m.changes == changed_.size()) return m.bodies;
  std::vector<std::size_t> again(changed_.begin() + std::ptrdiff_t(m.changes), changed_.end());
  std::sort(again.begin(), again.end());
  again.erase(std::unique(again.begin(), again.end()), again.end());
  std::vector<std::size_t> kept;
  std::set_difference(m.bodies.begin(), m.bodies.end(), again.begin(), again.end(), std::back_inserter(kept));
  for (const std::size_t b : again)
    if (b != a && chains_meet(mine, chain(b), sp_.clearance())) kept.insert(std::lower_bound(kept.begin(), kept.end(), b), b);
  m = {changed_.size(), std::move(kept)};
  return m.bodies;
}

/// Whether body a with timing t keeps clear of the bodies planned so far
/// (as planned), of those not freed (in their first key poses) and, while
/// conservative_, of those not planned yet (in their first key poses, over
/// its window); otherwise those are planned later, against it. With
/// `blockers`, every body it meets is listed (else the first stops the
/// check).
bool free_planner::fits(std::size_t a, const body_timing& t, std::vector<std::size_t>* blockers) {
  const std::size_t va = variant_of(a, t);
  // The bodies that stopped the last checks of a, first (the latest
  // first): a start that fails mostly fails on a body that stopped one
  // before it, and proving the others clear first is most of the work.
  std::vector<std::size_t>& recent = stopped_by_[a];
  const auto stopped = [&](std::size_t i) {
    std::rotate(recent.begin(), recent.begin() + std::ptrdiff_t(i), recent.begin() + std::ptrdiff_t(i) + 1);
    return false;
  };
  for (std::size_t i = 0; !blockers && i < recent.size(); ++i)
    if (chains_meet(variants_[a][va].chain, chain(recent[i]), sp_.clearance()) && meets(a, va, t, recent[i]))
      return stopped(i);
  bool ok = true;
  for (const std::size_t b : chains_meeting(a, va)) {
    if ((!blockers && std::find(recent.begin(), recent.end(), b) != recent.end()) || !meets(a, va, t, b))
      continue;
    ok = false;
    if (!blockers) {
      if (recent.size() < 8) recent.push_back(b);
      else recent.back() = b;
      return stopped(recent.size() - 1);
    }
    blockers->push_back(b);
  }
  return ok;
}

/// Body b back at rest in its first key pose.
void free_planner::set_rest(std::size_t b) {
  movers_[b] = sp_.at_rest(b);
  variant_[b] = variant_of(b, movers_[b].t);
  grid_.file(b, chain(b));
  changed_.push_back(b);
}

/// Body a's timing (and so its chain) is now t.
void free_planner::retime(std::size_t a, const body_timing& t) {
  movers_[a] = mover{&sp_.track_of(a), t};
  variant_[a] = variant_of(a, t);
  grid_.file(a, chain(a));
  changed_.push_back(a);
}

void free_planner::accept(std::size_t a, const body_timing& t) {
  retime(a, t);
  state_[a] = planned;
  sequence_.push_back(a);
  makespan_ = std::max(makespan_, movers_[a].end());
}

/// The earliest start at which t fits: on a grid of 1/8 window up to the
/// moment every planned body is done (later, nothing changes), then
/// refined by halving between the last start that failed and the first
/// that fits, to 1/128 window. Nothing if it fits neither at once nor once
/// every planned body is done; infinity if it fits there but not before
/// `before` (the scan stops as soon as it cannot).
std::optional<double> free_planner::earliest(std::size_t a, body_timing t, double before) {
  // First the two ends: when a body is in the way for good, both fail (and
  // so, nearly always, does every start between): this saves the scan.
  t.start = 0;
  if (fits(a, t, nullptr)) return 0.0;
  t.start = makespan_;
  if (!fits(a, t, nullptr)) return std::nullopt;
  double failed = 0;
  for (double s = 0.125;; s += 0.125) {
    t.start = std::min(s, makespan_);
    if (fits(a, t, nullptr)) break;
    failed = t.start;
    if (t.start >= makespan_) return std::nullopt;
    if (failed >= before) return std::numeric_limits<double>::infinity();  // the refined start is above failed
  }
  for (int i = 0; i < 4 && failed >= 0; ++i) {
    body_timing u = t;
    u.start = (failed + t.start) / 2;
    if (fits(a, u, nullptr)) t = u;
    else failed = u.start;
  }
  return t.start;
}

bool free_planner::place(std::size_t a, body_timing t) {
  const std::optional<double> s = earliest(a, t);
  if (!s) return false;
  t.start = *s;
  accept(a, t);
  return true;
}

/// Whether body a slid by `slide` from its first (or next) key pose is
/// clear of every other body there.
bool free_planner::clear_at(std::size_t a, const vec3d& slide, bool next) const {
  const track& ta = sp_.track_of(a);
  rigidd x = sp_.key_pose(a, next);
  box here;
  here.add(x.apply(ta.plan->bodies()[a].pivot) + slide, sp_.radius(a) + sp_.clearance());
  x.translation += slide;
  for (std::size_t b = 0; b < sp_.size(); ++b) {
    if (b == a || !here.meets(still_[next][b])) continue;
    if (!sp_.apart(a, x, b, sp_.key_pose(b, next), sp_.clearance())) return false;
  }
  return true;
}

/// How far body a must slide along the unit direction u from its first
/// (or next) key pose for its bounding sphere to leave the box around every
/// body's there, by the clearance (how a part is drawn out of an assembly
/// before it flies).
double free_planner::exit_slide(std::size_t a, const vec3d& u, bool next) const {
  const vec3d c = sp_.key_pose(a, next).apply(sp_.track_of(a).plan->bodies()[a].pivot);
  const box& all = scene_[next ? 1 : 0];
  const double r = sp_.radius(a) + sp_.clearance();
  double slide = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (u[i] > 1e-9) slide = std::min(slide, (all.hi[i] + r - c[i]) / u[i]);
    if (u[i] < -1e-9) slide = std::min(slide, (all.lo[i] - r - c[i]) / u[i]);
  }
  return slide;
}

/// Body a with a straight lead-out, a lead-in, or both (the lead-in is the
/// lead-out turned by the body's own rotation: it leaves and arrives the
/// same way), each over a quarter of its window: of the directions away
/// from the scene's centre, along its travel or against it and along the
/// axes, each with its shortest slide that fits (1, 2 or 4 times the
/// body's radius), the one that lets it start first; failing all of those,
/// the first that fits of the same directions with the slide that takes it
/// out of the box around every body (a box at the bottom of a deep well).
/// Only one that starts before `before`.
std::optional<body_timing> free_planner::led(std::size_t a, double before) {
  const track& ta = sp_.track_of(a);
  const vec3d pivot = ta.plan->bodies()[a].pivot;
  const rigidd x0 = ta.at(0), x1 = ta.at(1);
  const vec3d c0 = x0.apply(pivot), c1 = x1.apply(pivot);
  std::vector<vec3d> dirs;
  for (const vec3d& d : {c0 - centre_, c1 - c0, c0 - c1, vec3d(1, 0, 0), vec3d(-1, 0, 0), vec3d(0, 1, 0),
                         vec3d(0, -1, 0), vec3d(0, 0, 1), vec3d(0, 0, -1)}) {
    const double l = glm::length(d);
    if (!(l > 0)) continue;
    const vec3d u = d / l;
    if (std::none_of(dirs.begin(), dirs.end(), [&](const vec3d& e) { return glm::dot(e, u) > 0.999; })) dirs.push_back(u);
  }
  const posetween::quatd turn = x1.rotation * x0.rotation.conjugate();
  std::optional<body_timing> best;
  // Whether the lead of `kind` (0 out, 1 in, 2 both) sliding by `slide`
  // along d fits at some start (and then it is kept if it starts first).
  const auto lead = [&](int kind, const vec3d& d, double slide) {
    const vec3d out = d * slide, in = turn.rotate(out);
    if ((kind != 1 && !clear_at(a, out, false)) || (kind != 0 && !clear_at(a, in, true))) return false;
    body_timing t;
    if (kind != 1) t.lead_out = out, t.out_share = 0.25;
    if (kind != 0) t.lead_in = in, t.in_share = 0.25;
    const std::optional<double> s = earliest(a, t, best ? best->start : before);
    if (!s) return false;
    t.start = *s;
    if (t.start < (best ? best->start : before)) best = t;
    return true;
  };
  for (const int kind : {0, 1, 2})  // each direction's shortest slide that fits
    for (const vec3d& d : dirs)
      for (const double k : {1.0, 2.0, 4.0})
        if ((best && best->start == 0) || lead(kind, d, k * sp_.radius(a))) break;  // nothing starts earlier
  // Failing those, out of the box around every body (the lead-out's from
  // the first key poses', the lead-in's from the next ones'): how a part
  // is drawn out of an assembly before it flies.
  for (const int kind : {0, 1, 2})
    for (const vec3d& d : dirs) {
      if (best) break;
      const double slide = exit_slide(a, kind == 1 ? turn.rotate(d) : d, kind == 1);
      if (slide > 4 * sp_.radius(a) && std::isfinite(slide)) lead(kind, d, slide);
    }
  return best;
}

/// Body a planned with its best lead (led()).
bool free_planner::place_led(std::size_t a) {
  const std::optional<body_timing> best = led(a, std::numeric_limits<double>::infinity());
  if (best) accept(a, *best);
  return bool(best);
}

/// Returns the planned bodies listed in `out` to the queue's front (in the
/// order they were planned); the others keep their plans.
void free_planner::unplan(const std::vector<char>& out, std::deque<std::size_t>& queue) {
  std::vector<std::size_t> kept;
  for (std::size_t j = sequence_.size(); j-- > 0;) {
    const std::size_t b = sequence_[j];
    if (!out[b]) continue;
    state_[b] = waiting;
    set_rest(b);
    queue.push_front(b);
  }
  for (const std::size_t b : sequence_)
    if (!out[b]) kept.push_back(b);
  sequence_ = kept;
  makespan_ = 0;
  for (const std::size_t b : sequence_) makespan_ = std::max(makespan_, movers_[b].end());
}

/// Every planned body, the last to end first, moved to its earliest start
/// among all the others as planned (a body planned early was planned
/// before those that now wait for it, and a body planned late may find
/// room earlier once they are all known), while that shortens the shot;
/// those that end in the shot's last quarter window with a lead-out also
/// with none or another (the lead a body took when it was planned may not
/// be the one that starts first once every body is known).
void free_planner::compact() {
  conservative_ = false;  // every body is planned or stays
  for (int round = 0; round < 4; ++round) {
    std::vector<std::size_t> by_end = sequence_;
    std::sort(by_end.begin(), by_end.end(), [&](std::size_t x, std::size_t y) {
      return movers_[x].end() != movers_[y].end() ? movers_[x].end() > movers_[y].end() : x < y;
    });
    bool moved = false;
    const double tail = makespan_ - 0.25;
    for (const std::size_t a : by_end) {
      const body_timing t = movers_[a].t;
      if (t.start <= 0) continue;
      body_timing u = t;
      if (const std::optional<double> s = earliest(a, t, t.start); s && *s < t.start) u.start = *s;
      // A body that ends the shot with a lead (it took one because it could
      // not move on its own path): also with none, or another. A body that
      // can move on its own path waits rather than leave it.
      if (t.leads() && movers_[a].end() > tail && u.start > 0) {
        body_timing plain;
        if (const std::optional<double> s = earliest(a, plain, u.start); s && *s <= u.start) plain.start = *s, u = plain;
        if (u.start > 0)
          if (const std::optional<body_timing> l = led(a, u.start)) u = *l;
      }
      if (!(u.start < t.start)) continue;
      retime(a, u);
      moved = true;
    }
    makespan_ = 0;
    for (const std::size_t b : sequence_) makespan_ = std::max(makespan_, movers_[b].end());
    if (!moved) break;
  }
  conservative_ = true;
}

/// Prioritised planning in the blocking graph's order. A body that cannot
/// move around those planned before it is tried once more before the first
/// of them in its way; failing that, it stays in its first key pose, and
/// the planned bodies that now meet it are planned again. Until 4
/// placements per body have been made in all, planning again takes every
/// body planned after the first one concerned (each body is planned only
/// against those before it: the better schedule); after that, only the
/// bodies concerned, so that a
/// scene that keeps asking for it (1,000 boxes flying through each other's
/// places) still ends.
void free_planner::run() {
  std::deque<std::size_t> queue;
  for (const std::size_t a : blocking_order()) queue.push_back(a);
  blockers_.assign(sp_.size(), {});
  std::vector<char> promoted(sp_.size(), 0);
  const std::size_t budget = 4 * sp_.size();
  std::size_t placements = 0;
  // Plans again the planned bodies for which `concerned` holds: from the
  // first of them on, or (past the budget) only those.
  const auto replan = [&](const auto& concerned) {
    std::vector<char> out(sp_.size(), 0);
    bool any = false;
    for (const std::size_t b : sequence_) {
      out[b] = any && placements <= budget ? 1 : concerned(b);
      any = any || out[b];
    }
    unplan(out, queue);
    return any;
  };
  while (!queue.empty()) {
    const std::size_t a = queue.front();
    queue.pop_front();
    ++placements;
    conservative_ = true;
    if (place(a, body_timing{}) || place_led(a)) continue;
    conservative_ = false;  // then around the planned bodies only: the rest will keep clear of it
    const bool placed = place(a, body_timing{}) || place_led(a);
    conservative_ = true;
    if (placed) continue;
    if (!promoted[a]) {  // once: plan it before the planned bodies in its way
      promoted[a] = 1;
      body_timing t;
      t.start = makespan_;
      std::vector<std::size_t> in_way;
      fits(a, t, &in_way);
      if (replan([&](std::size_t b) { return std::find(in_way.begin(), in_way.end(), b) != in_way.end(); })) {
        queue.push_front(a);
        continue;
      }
    }
    state_[a] = not_freed;
    set_rest(a);
    replan([&](std::size_t b) {
      const mover& mb = movers_[b];
      return chains_meet(chain(b), chain(a), sp_.clearance()) &&
             sp_.certify(b, mb, a, movers_[a], mb.t.start, mb.end() + 1).contact;
    });
  }
  // Those not freed, once more each (around every body as planned, which
  // stays as it is): the plans made after a body stayed may leave it room.
  conservative_ = false;
  for (bool again = true; again;) {
    again = false;
    for (std::size_t a = 0; a < sp_.size(); ++a) {
      if (state_[a] != not_freed) continue;
      state_[a] = waiting;
      if (place(a, body_timing{}) || place_led(a)) again = true;
      else state_[a] = not_freed;
    }
  }
  conservative_ = true;
  compact();
  for (std::size_t a = 0; a < sp_.size(); ++a) {
    if (state_[a] != not_freed) continue;
    body_timing t;
    t.start = makespan_;
    state_[a] = waiting;
    fits(a, t, &blockers_[a]);
    state_[a] = not_freed;
  }
}

/// stagger:D: the moving bodies in rank order, each D frames after the one
/// before, over windows of the same length; in units of that window.
std::vector<mover> staggered(const segment_planner& sp, const std::vector<double>& ranks, const schedule_spec& spec,
                             double& makespan) {
  std::vector<std::size_t> moving;
  for (std::size_t b = 0; b < sp.size(); ++b)
    if (sp.moves(b)) moving.push_back(b);
  std::vector<mover> out;
  for (std::size_t b = 0; b < sp.size(); ++b) out.push_back(sp.at_rest(b));
  makespan = 1;
  if (moving.empty()) return out;
  const track& any = sp.track_of(moving.front());
  const double delay = spec.in_seconds ? spec.stagger * spec.fps : spec.stagger;
  const double window = any.df - double(moving.size() - 1) * delay;
  if (!(window > 0))
    throw usage_error("--schedule " + name_of(spec) + ": " + std::to_string(moving.size()) + " moving parts, each " +
                      fmt(delay) + " frames after the one before, need more than " +
                      fmt(double(moving.size() - 1) * delay) + " frames, and frames " + fmt(any.f0) + " to " +
                      fmt(any.f0 + any.df) + " are " + fmt(any.df) + " (raise -n or lower the delay)");
  const std::vector<std::size_t> order = ranked(moving, ranks);
  for (std::size_t i = 0; i < order.size(); ++i) out[order[i]] = mover{&sp.track_of(order[i]), body_timing{double(i) * delay / window, 1}};
  makespan = any.df / window;
  return out;
}

/// The smallest distance met at the frames, and where.
struct least_distance {
  double d = std::numeric_limits<double>::infinity();
  double f = 0;
  std::size_t a = 0, b = 0;
};

/// Frames of the segment (its last only for the last segment) at which a
/// pair outside its exemptions is closer than the clearance, or an exempt
/// pair is deeper than in its key pose; with `least`, the smallest distance
/// of the pairs outside their exemptions at those frames.
std::size_t contact_frames(segment_planner& sp, const std::vector<mover>& m, double makespan,
                           const std::vector<std::pair<std::size_t, std::size_t>>& pairs, bool last,
                           least_distance* least) {
  const track& any = sp.track_of(0);
  std::size_t count = 0;
  const long frames = long(any.df) + (last ? 1 : 0);
  for (long k = 0; k < frames; ++k) {
    const double f = double(k) / any.df * makespan;
    bool contact = false;
    for (const auto& [a, b] : pairs) {
      if (sp.resting(m[a], m[b], f)) continue;
      const rigidd xa = m[a].pose(f), xb = m[b].pose(f);
      if (const int exempt = sp.exemptions(a, m[a], b, m[b], f)) {  // contact if deeper than in its key pose
        if (!contact && !sp.apart(a, xa, b, xb, sp.clearance()) &&
            sp.deeper(a, xa, b, xb, exempt, sp.clearance() / 2) != 0) {
          contact = true;
          if (!least) break;
        }
        continue;
      }
      if (least && !sp.apart(a, xa, b, xb, least->d)) {
        const double d = sp.distance(a, xa, b, xb);
        if (d < least->d) *least = {d, f, a, b};
      }
      if (!contact && !sp.apart(a, xa, b, xb, sp.clearance())) {
        contact = true;
        if (!least) break;
      }
    }
    count += contact ? 1 : 0;
  }
  return count;
}

/// The pairs whose sweeps (chains of capsules) come within the clearance.
std::vector<std::pair<std::size_t, std::size_t>> near_pairs(const segment_planner& sp, const std::vector<mover>& m) {
  std::vector<sweep_chain> chains;
  std::vector<box> boxes;
  for (const mover& x : m) {
    chains.push_back(sp.chain(x));
    box b;
    b.add(chains.back().lo, sp.clearance());
    b.add(chains.back().hi, sp.clearance());
    boxes.push_back(b);
  }
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const auto& p : overlapping(boxes))
    if ((sp.moves(p.first) || sp.moves(p.second)) && chains_meet(chains[p.first], chains[p.second], sp.clearance()))
      out.push_back(p);
  return out;
}

/// Every moving body over the whole segment: the timing without a schedule.
std::vector<mover> together(const segment_planner& sp) {
  std::vector<mover> out;
  for (std::size_t b = 0; b < sp.size(); ++b) out.push_back(mover{&sp.track_of(b), body_timing{}});
  return out;
}

struct segment_result {
  std::vector<mover> movers;
  double makespan = 1;
  std::vector<std::vector<std::size_t>> blockers;
};

/// The final certified check of a segment's schedule, into the record.
void check_segment(segment_planner& sp, const segment_result& r, bool last, const motion_plan& plan,
                   schedule_record& rec) {
  const std::vector<mover> all = together(sp);
  const auto near_all = near_pairs(sp, all);
  for (const auto& [a, b] : near_all)
    if (sp.certify(a, all[a], b, all[b], 0, 1).contact) ++rec.contact_pairs_together;
  rec.contact_frames_together += contact_frames(sp, all, 1, near_all, last, nullptr);
  const auto near = near_pairs(sp, r.movers);
  const track& any = sp.track_of(0);
  const auto frame_of = [&](double f) { return any.f0 + f / r.makespan * any.df; };
  sp.record = true;
  for (const auto& [a, b] : near) {
    const verdict v = sp.certify(a, r.movers[a], b, r.movers[b], 0, r.makespan);
    if (v.contact) rec.contacts.push_back({plan.bodies()[a].name, plan.bodies()[b].name, frame_of(v.at), 0});
  }
  sp.record = false;
  least_distance least;
  rec.contact_frames += contact_frames(sp, r.movers, r.makespan, near, last, &least);
  rec.frames_checked += std::size_t(any.df) + (last ? 1 : 0);
  rec.intervals_checked += sp.intervals;
  sp.intervals = 0;
  if (least.d < rec.least_clearance) {
    rec.least_clearance = least.d;
    rec.least = {plan.bodies()[least.a].name, plan.bodies()[least.b].name, frame_of(least.f), least.d};
  }
  for (const bool next : {false, true})
    for (const auto& [a, b] : sp.contacts(next))
      (next ? rec.exempt_end : rec.exempt_start)
          .push_back({plan.bodies()[a].name, plan.bodies()[b].name, next ? any.f0 + any.df : any.f0, 0});
  rec.shot_ratios.push_back(r.makespan);
}

/// The record's parts (every part of a body shares its timing).
void record_parts(const motion_plan& plan, const std::vector<std::vector<body_timing>>& timings,
                  const std::vector<std::vector<std::vector<std::size_t>>>& blockers, schedule_record& rec) {
  for (std::size_t p = 0; p < plan.parts().size(); ++p) {
    schedule_part sp;
    sp.name = plan.parts()[p].name;
    sp.body = plan.body_of(p);
    for (std::size_t s = 0; s < timings.size(); ++s) {
      const double f0 = double(plan.keys()[s].frame), df = double(plan.keys()[s + 1].frame) - f0;
      const body_timing& t = timings[s][sp.body];
      const bool moves = t.freed && !t.still;  // else it stays in the segment's first key pose
      sp.start.push_back(moves ? f0 + t.start * df : f0);
      sp.end.push_back(moves ? f0 + (t.start + t.length) * df : f0);
      sp.lead_out = sp.lead_out || t.leads();
      sp.freed = sp.freed && t.freed;
      for (const std::size_t b : blockers[s][sp.body])
        for (const std::size_t q : plan.bodies()[b].parts) sp.blockers.push_back(plan.parts()[q].name);
    }
    std::sort(sp.blockers.begin(), sp.blockers.end());
    sp.blockers.erase(std::unique(sp.blockers.begin(), sp.blockers.end()), sp.blockers.end());
    rec.parts.push_back(std::move(sp));
  }
}

/// Timings in segment fractions from movers in units of one window.
std::vector<body_timing> in_fractions(const segment_result& r, const segment_planner& sp) {
  std::vector<body_timing> out;
  for (std::size_t b = 0; b < r.movers.size(); ++b) {
    body_timing t = r.movers[b].t;
    if (!sp.moves(b)) {
      t = body_timing{};
      t.still = true;
    }
    t.start /= r.makespan;
    t.length /= r.makespan;
    out.push_back(t);
  }
  return out;
}

/// The warning (or, with :strict, the error) for the bodies not freed.
void report_not_freed(const motion_plan& plan, const schedule_spec& spec, schedule_outcome& out) {
  for (const schedule_part& p : out.record.parts) {
    if (p.freed) continue;
    out.record.not_freed.push_back(p.name);
    std::string who;
    for (std::size_t i = 0; i < p.blockers.size(); ++i)
      who += (i ? i + 1 == p.blockers.size() ? " and " : ", " : "") + ("'" + p.blockers[i] + "'");
    const std::string m = "--schedule " + name_of(spec) + ": part '" + p.name + "' cannot move from " +
                          plan.keys().front().path + "'s pose without touching " + (who.empty() ? "its neighbours" : who) +
                          ", even with a lead-out or after every other part";
    if (spec.strict) throw run_error(m + " (collision-free:strict)");
    const std::string w = m + "; it stays in its start pose (--schedule collision-free:strict makes this an error)";
    if (std::find(out.warnings.begin(), out.warnings.end(), w) == out.warnings.end()) out.warnings.push_back(w);
  }
}

}  // namespace

schedule_outcome make_schedule(const motion_plan& plan, const schedule_spec& spec,
                               const std::function<bool()>& cancelled) {
  const auto t0 = clock::now();
  if (plan.parts().size() < 2)
    throw usage_error("--schedule " + name_of(spec) + ": " + plan.keys().front().path +
                      " is one part, so there is nothing to schedule (give a scene of parts: glTF nodes, OBJ objects " +
                      "or groups, or --parts components)");
  const body_shapes shapes(plan.start(), plan.parts(), plan.bodies(), spec.clearance * plan.diagonal() / 4);
  const vec3d centre = scene_centre(plan, shapes);
  const std::vector<double> ranks = order_ranks(plan, shapes, spec.order, centre);
  schedule_outcome out;
  schedule_record& rec = out.record;
  rec.mode = name_of(spec);
  rec.order = spec.order;
  rec.clearance = spec.clearance * plan.diagonal();
  rec.least_clearance = std::numeric_limits<double>::infinity();
  std::vector<std::vector<std::vector<std::size_t>>> blockers;
  for (std::size_t s = 0; s + 1 < plan.keys().size(); ++s) {
    segment_planner sp(plan, shapes, s, rec.clearance, cancelled);
    segment_result r;
    if (spec.mode == schedule_mode::stagger) {
      r.movers = staggered(sp, ranks, spec, r.makespan);
      r.blockers.assign(sp.size(), {});
    } else {
      free_planner fp(sp, ranks, centre);
      fp.run();
      r.movers = fp.movers();
      r.makespan = std::max(1.0, fp.makespan());
      r.blockers = fp.blockers();
    }
    check_segment(sp, r, s + 2 == plan.keys().size(), plan, rec);
    out.timings.push_back(in_fractions(r, sp));
    blockers.push_back(std::move(r.blockers));
  }
  rec.least_bound = rec.contacts.empty() ? rec.clearance / 2 : 0;
  if (spec.mode == schedule_mode::collision_free && !rec.contacts.empty()) {  // the final check disagrees with the plan
    const schedule_pair& c = rec.contacts.front();
    const std::string m = "--schedule " + name_of(spec) + ": the certified check of the schedule finds " +
                          std::to_string(rec.contacts.size()) + " pairs in contact ('" + c.a + "' and '" + c.b +
                          "' at frame " + fmt(c.frame) + "); this is a planner bug, please report it";
    if (spec.strict) throw run_error(m);
    out.warnings.push_back(m);
  }
  record_parts(plan, out.timings, blockers, rec);
  report_not_freed(plan, spec, out);
  rec.distance_queries = shapes.queries();
  rec.seconds = std::chrono::duration<double>(clock::now() - t0).count();
  return out;
}

}  // namespace posetween::scene
