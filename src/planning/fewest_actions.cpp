#include "wdt/planning/fewest_actions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <numbers>
#include <queue>
#include <sstream>
#include <string>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/core/log.hpp"

namespace wdt {

namespace {

struct Node {
  double x, y;
  std::int32_t parent;
  std::int32_t g;
  std::uint8_t h;       // heading index
  Action action;        // action that led here
  bool closed;
};

// Open-addressing map from packed state key to node index.
class StateMap {
 public:
  StateMap() { resize(1u << 16); }
  // The node index stored for key; inserts `value` if absent.
  std::uint32_t find_or_insert(std::uint64_t key, std::uint32_t value, bool& inserted) {
    if ((count_ + 1) * 2 > keys_.size()) resize(keys_.size() * 2);
    std::size_t i = slot(key);
    while (vals_[i] != kEmpty) {
      if (keys_[i] == key) {
        inserted = false;
        return vals_[i];
      }
      i = (i + 1) & (keys_.size() - 1);
    }
    keys_[i] = key;
    vals_[i] = value;
    ++count_;
    inserted = true;
    return value;
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  std::size_t slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & (keys_.size() - 1);
  }
  void resize(std::size_t cap) {
    std::vector<std::uint64_t> old_k = std::move(keys_);
    std::vector<std::uint32_t> old_v = std::move(vals_);
    keys_.assign(cap, 0);
    vals_.assign(cap, kEmpty);
    count_ = 0;
    for (std::size_t j = 0; j < old_v.size(); ++j) {
      if (old_v[j] == kEmpty) continue;
      std::size_t i = slot(old_k[j]);
      while (vals_[i] != kEmpty) i = (i + 1) & (cap - 1);
      keys_[i] = old_k[j];
      vals_[i] = old_v[j];
      ++count_;
    }
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> vals_;
  std::size_t count_ = 0;
};

// Superset reachability on cells: 8-connected through free cells, corners may be cut (the
// 0.05 m sampling of segment_free can slip past a corner), so a target no cell of which is
// reachable here is unreachable for the exact search too. Lets unreachable targets return fast.
bool cells_may_reach(const FloorGrid& grid, const Vec2& start, const Vec2& target, double radius) {
  const GridSpec& s = grid.spec();
  const GridIndex g0 = s.cell_of(start);
  if (!grid.free(g0)) return false;
  std::vector<std::uint8_t> seen(s.size(), 0);
  std::deque<GridIndex> q{g0};
  seen[s.linear(g0)] = 1;
  const double reach = radius + s.cell * std::sqrt(0.5);  // a cell's centre to its farthest point
  while (!q.empty()) {
    const GridIndex g = q.front();
    q.pop_front();
    if ((s.center(g) - target).norm() <= reach) return true;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const GridIndex n{g.ix + dx, g.iy + dy};
        if (!grid.free(n) || seen[s.linear(n)]) continue;
        seen[s.linear(n)] = 1;
        q.push_back(n);
      }
    }
  }
  return false;
}

}  // namespace

std::optional<FewestActionsResult> fewest_actions(const FloorGrid& grid, const Pose2& start,
                                                  const Vec2& target, const ActionSteps& steps,
                                                  const FewestActionsOptions& options) {
  steps.validate("fewest_actions");
  require(options.goal_radius >= 0.0, "", "fewest_actions.goal_radius", "must be >= 0");
  require(options.position_quantum > 0.0, "", "fewest_actions.position_quantum", "must be > 0");
  require(options.heuristic_weight >= 1.0, "", "fewest_actions.heuristic_weight", "must be >= 1");
  const double r = options.goal_radius;
  const Vec2 p0 = start.position();
  if ((p0 - target).norm() <= r) return FewestActionsResult{0, {}, 1};
  if (!cells_may_reach(grid, p0, target, r)) return std::nullopt;

  // Headings: start.phi + k * turn, exact; unit vectors precomputed.
  const int headings = steps.heading_count();
  std::vector<Vec2> dir(static_cast<std::size_t>(headings));
  for (int k = 0; k < headings; ++k) {
    const double phi = start.phi + k * steps.turn;
    dir[static_cast<std::size_t>(k)] = Vec2(std::cos(phi), std::sin(phi));
  }
  const double q = options.position_quantum;
  const Vec2 org = grid.spec().origin;
  auto key_of = [&](double x, double y, int h) {
    const auto qx = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor((x - org.x()) / q)) + (1 << 20));
    const auto qy = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor((y - org.y()) / q)) + (1 << 20));
    return (qx << 32) | (qy << 8) | static_cast<std::uint64_t>(h);
  };
  // Lower bound on remaining actions: forwards needed to close the distance (consistent: one
  // action changes it by at most 1).
  const Grid2D<float>* hint = options.distance_hint;
  const double weight = options.heuristic_weight;
  const double hint_slack = hint != nullptr ? hint->spec().cell * std::sqrt(2.0) + r : 0.0;
  auto heuristic = [&](double x, double y) {
    double d = std::hypot(x - target.x(), y - target.y()) - r;
    if (hint != nullptr) {
      const GridIndex g = hint->spec().cell_of(Vec2(x, y));
      if (hint->contains(g)) {
        const double h = static_cast<double>((*hint)(g));
        if (std::isfinite(h)) d = std::max(d, h / 1.0824 - hint_slack);
      }
    }
    return d <= 0.0 ? 0 : static_cast<int>(std::ceil(weight * d / steps.forward - 1e-9));
  };

  std::vector<Node> nodes;
  nodes.reserve(1u << 16);
  StateMap index;
  // Bucket queue on f = g + h; entries are node indices, stale ones skipped when popped.
  std::vector<std::vector<std::uint32_t>> buckets(64);
  std::size_t f = 0;  // the bucket being expanded
  auto push = [&](std::uint32_t n, int fn) {
    const auto fi = static_cast<std::size_t>(fn);
    if (fi >= buckets.size()) buckets.resize(fi * 2 + 1);
    buckets[fi].push_back(n);
    if (fi < f) f = fi;  // cannot happen with this consistent heuristic; kept for safety
  };
  bool ins = false;
  nodes.push_back({p0.x(), p0.y(), -1, 0, 0, Action::kForward, false});
  index.find_or_insert(key_of(p0.x(), p0.y(), 0), 0, ins);
  push(0, heuristic(p0.x(), p0.y()));

  auto finish = [&](std::int32_t last) {
    FewestActionsResult res;
    for (std::int32_t n = last; nodes[static_cast<std::size_t>(n)].parent >= 0;
         n = nodes[static_cast<std::size_t>(n)].parent)
      res.actions.push_back(nodes[static_cast<std::size_t>(n)].action);
    std::reverse(res.actions.begin(), res.actions.end());
    res.count = static_cast<int>(res.actions.size());
    res.states = nodes.size();
    return res;
  };

  for (; f < buckets.size(); ++f) {
    while (!buckets[f].empty()) {
      const std::uint32_t cur = buckets[f].back();  // LIFO: deeper states first among equal f
      buckets[f].pop_back();
      Node nd = nodes[cur];
      if (nd.closed || nd.g + heuristic(nd.x, nd.y) != static_cast<int>(f)) continue;  // stale
      // Goal test on expansion, as A* requires for optimality.
      if (std::hypot(nd.x - target.x(), nd.y - target.y()) <= r) return finish(static_cast<std::int32_t>(cur));
      nodes[cur].closed = true;
      for (Action a : {Action::kForward, Action::kLeft, Action::kRight}) {
        double x = nd.x, y = nd.y;
        int h = nd.h;
        if (a == Action::kForward) {
          x += steps.forward * dir[static_cast<std::size_t>(nd.h)].x();
          y += steps.forward * dir[static_cast<std::size_t>(nd.h)].y();
          if (!grid.segment_free(Vec2(nd.x, nd.y), Vec2(x, y))) continue;
        } else {
          h = (h + (a == Action::kLeft ? 1 : headings - 1)) % headings;
        }
        const int g = nd.g + 1;
        const auto candidate = static_cast<std::uint32_t>(nodes.size());
        const Node fresh{x, y, static_cast<std::int32_t>(cur), g, static_cast<std::uint8_t>(h), a, false};
        const std::uint32_t n = index.find_or_insert(key_of(x, y, h), candidate, ins);
        if (ins) {
          if (nodes.size() >= options.max_states)
            throw Error("", "fewest_actions", "search exceeded max_states = " + std::to_string(options.max_states));
          nodes.push_back(fresh);
        } else {
          // Expanded buckets stay closed: their representative is final (docs: merging). An open
          // bucket has no children yet, so a cheaper way in simply replaces its representative.
          Node& old = nodes[n];
          if (old.closed || old.g <= g) continue;
          old = fresh;
        }
        push(n, g + heuristic(x, y));
      }
    }
  }
  return std::nullopt;
}

bool replay_reaches(const FloorGrid& grid, const Pose2& start, const Vec2& target,
                    const std::vector<Action>& actions, const ActionSteps& steps, double goal_radius) {
  // The search's own arithmetic (heading index k, direction cos / sin of start.phi + k * turn,
  // positions summed step by step): the replay of a search result is then bit-identical to the
  // states it expanded. Accumulating wrapped angles instead (apply_action) differs in the last
  // bits, and a segment_free sample that lands exactly on a cell edge can then flip, so a valid
  // cached record would fail the check and be recomputed on every run.
  const int headings = steps.heading_count();
  int h = 0;
  double x = start.x, y = start.y;
  for (Action a : actions) {
    if (a == Action::kForward) {
      const double phi = start.phi + h * steps.turn;
      const double nx = x + steps.forward * std::cos(phi), ny = y + steps.forward * std::sin(phi);
      if (!grid.segment_free(Vec2(x, y), Vec2(nx, ny))) return false;
      x = nx;
      y = ny;
    } else {
      h = (h + (a == Action::kLeft ? 1 : headings - 1)) % headings;
    }
  }
  return std::hypot(x - target.x(), y - target.y()) <= goal_radius + 1e-9;
}

std::uint64_t fewest_actions_key(const FloorGrid& grid, const Pose2& start, const Vec2& target,
                                 const ActionSteps& steps, const FewestActionsOptions& options) {
  const GridSpec& s = grid.spec();
  const FloorGridOptions& go = grid.options();
  const double nums[] = {s.origin.x(), s.origin.y(), s.cell, static_cast<double>(s.width),
                         static_cast<double>(s.height), go.cell, go.robot_radius, go.robot_height,
                         go.floor_clearance, go.floor_z, start.x, start.y, start.phi, target.x(),
                         target.y(), options.goal_radius, options.position_quantum,
                         steps.forward, steps.turn, 1.0 /* format version */};
  std::uint64_t h = hash64(nums, sizeof(nums), 0x77647466u);
  return hash64(grid.cells().data().data(), grid.cells().data().size() * sizeof(CellState), h);
}

FewestActionsCache::FewestActionsCache(std::filesystem::path dir) : dir_(std::move(dir)) {}

namespace {

// Version 2 added the checksum line; version-1 records are recomputed (with a warning).
constexpr const char* kMagic = "wdt-fewest-actions 2";

// The checksum covers every line above it, so an edited count or plan is detected even when the
// edited plan still replays (a longer plan would replay and silently inflate the NPL denominator).
std::string checksum_line(std::string_view body) {
  return "checksum " + hex64(hash64(body, 0x66657773u)) + "\n";
}

std::string encode(std::uint64_t key, const std::optional<FewestActionsResult>& r) {
  std::string s = std::string(kMagic) + "\nkey " + hex64(key) + "\n";
  if (!r) {
    s += "unreachable\n";
  } else {
    s += "count " + std::to_string(r->count) + "\nactions ";
    for (Action a : r->actions) s += action_char(a);
    s += "\n";
  }
  return s + checksum_line(s);
}

// A decoded record, or why the file is not a valid record for this key.
struct Decoded {
  std::optional<FewestActionsResult> result;  ///< nullopt: the record says unreachable
  std::string error;                          ///< non-empty: not a valid record
  bool old_format = false;                    ///< written before checksums: recomputed quietly
};

Decoded decode(const std::string& text, std::uint64_t key) {
  const auto bad = [](std::string why) { return Decoded{std::nullopt, std::move(why)}; };
  if (text.rfind("wdt-fewest-actions 1\n", 0) == 0) return Decoded{std::nullopt, "", true};
  const std::size_t sum_at = text.rfind("checksum ");
  if (sum_at == std::string::npos) return bad("no checksum (an older or foreign file)");
  if (text.substr(sum_at) != checksum_line(std::string_view(text).substr(0, sum_at)))
    return bad("checksum mismatch (the record was edited or damaged)");
  std::istringstream in(text.substr(0, sum_at));
  std::string line;
  if (!std::getline(in, line) || line != kMagic) return bad("not a fewest-actions record of this version");
  if (!std::getline(in, line) || line != "key " + hex64(key)) return bad("record of another key");
  if (!std::getline(in, line)) return bad("truncated");
  if (line == "unreachable") return Decoded{};
  FewestActionsResult r;
  if (line.rfind("count ", 0) != 0) return bad("no count");
  try {
    r.count = std::stoi(line.substr(6));
  } catch (...) {
    return bad("bad count");
  }
  if (!std::getline(in, line) || line.rfind("actions ", 0) != 0) return bad("no actions");
  for (char c : line.substr(8)) {
    if (c == 'F') r.actions.push_back(Action::kForward);
    else if (c == 'L') r.actions.push_back(Action::kLeft);
    else if (c == 'R') r.actions.push_back(Action::kRight);
    else
      return bad("bad action '" + std::string(1, c) + "'");
  }
  if (static_cast<int>(r.actions.size()) != r.count) return bad("count does not match the actions");
  return Decoded{r, ""};
}

}  // namespace

std::optional<FewestActionsResult> FewestActionsCache::get(const FloorGrid& grid, const Pose2& start,
                                                           const Vec2& target, const ActionSteps& steps,
                                                           const FewestActionsOptions& options) {
  const std::uint64_t key = fewest_actions_key(grid, start, target, steps, options);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = memory_.find(key);
    if (it != memory_.end()) {
      ++hits_;
      return it->second;
    }
  }
  const std::filesystem::path file = dir_.empty() ? dir_ : dir_ / (hex64(key) + ".fewest");
  std::error_code ec;
  if (!dir_.empty() && std::filesystem::exists(file, ec)) {
    Decoded rec;
    try {
      rec = decode(read_file(file), key);
    } catch (const Error& e) {
      rec.error = e.what();
    }
    // A reachable record must also replay on the true grid and end within goal_radius.
    if (rec.error.empty() && rec.result &&
        !replay_reaches(grid, start, target, rec.result->actions, steps, options.goal_radius))
      rec.error = "its actions do not reach the target on this grid";
    if (rec.error.empty() && !rec.old_format) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++hits_;
      memory_[key] = rec.result;
      return rec.result;
    }
    if (!rec.old_format) log_warn(file.string() + ": bad fewest-actions record, recomputing: " + rec.error);
  }
  std::optional<FewestActionsResult> r = fewest_actions(grid, start, target, steps, options);
  if (!dir_.empty()) {
    try {
      write_file_atomic(file, encode(key, r));
    } catch (const Error& e) {
      // The answer is computed: an unwritable cache costs a recomputation next time, not this run.
      if (!write_warned_.exchange(true))
        log_warn(std::string("fewest-actions cache not written (warned once): ") + e.what());
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ++computed_;
  memory_[key] = r;
  return r;
}

std::size_t FewestActionsCache::hits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}
std::size_t FewestActionsCache::computed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return computed_;
}

}  // namespace wdt
