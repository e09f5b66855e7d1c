#include "wdt/mapping/occupancy_map.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "wdt/core/error.hpp"

namespace wdt {

namespace {

constexpr unsigned kTreeDepth = 16;       // OctoMap's fixed depth
constexpr std::uint32_t kKeyCentre = 32768;  // key of the voxel just above coordinate 0
constexpr std::uint32_t kNoCell = 0xFFFFFFFFu;  // a dense voxel outside the map
constexpr double kDenseMargin = 2.0;          // m of dense voxels around the map area

std::uint64_t pack_key(const octomap::OcTreeKey& k) {
  return (static_cast<std::uint64_t>(k[0]) << 32) | (static_cast<std::uint64_t>(k[1]) << 16) |
         static_cast<std::uint64_t>(k[2]);
}

// Rays are horizontal, so each beam is traced in the sensor's voxel layer with a 2D DDA
// (Amanatides-Woo) in the tree frame: the voxels before the end voxel are free, a hit's end voxel is
// occupied (the voxels OctoMap's computeRayKeys would list, without its 3D overhead).
struct BeamDda {
  std::int64_t vx = 0, vy = 0;  // current voxel (starts at the sensor's)
  std::int64_t ex = 0, ey = 0;  // end voxel
  std::int64_t sx = 1, sy = 1;  // step directions
  std::int64_t budget = 0;      // steps at most (|ex - vx| + |ey - vy|)
  double tmx = 0, tmy = 0, tdx = 0, tdy = 0;
  bool hit = false;
};

// Beam i of the scan from tree-frame (ox, oy) at heading phi, voxels of size res.
BeamDda setup_beam(double ox, double oy, double phi, const DepthScan& scan, std::size_t i, double res) {
  const double inv = 1.0 / res;
  BeamDda b;
  const double a = phi + scan.angles[i];
  const double r = std::clamp(scan.hit[i] ? scan.ranges[i] : scan.max_range, 0.0, scan.max_range);
  const double dx = r * std::cos(a), dy = r * std::sin(a);
  b.vx = static_cast<std::int64_t>(std::floor(ox * inv));
  b.vy = static_cast<std::int64_t>(std::floor(oy * inv));
  b.ex = static_cast<std::int64_t>(std::floor((ox + dx) * inv));
  b.ey = static_cast<std::int64_t>(std::floor((oy + dy) * inv));
  b.sx = dx > 0 ? 1 : -1;
  b.sy = dy > 0 ? 1 : -1;
  constexpr double kBig = std::numeric_limits<double>::infinity();
  b.tmx = dx != 0.0 ? ((static_cast<double>(b.vx + (b.sx > 0 ? 1 : 0)) * res) - ox) / dx : kBig;
  b.tmy = dy != 0.0 ? ((static_cast<double>(b.vy + (b.sy > 0 ? 1 : 0)) * res) - oy) / dy : kBig;
  b.tdx = dx != 0.0 ? res / std::abs(dx) : kBig;
  b.tdy = dy != 0.0 ? res / std::abs(dy) : kBig;
  b.budget = std::abs(b.ex - b.vx) + std::abs(b.ey - b.vy);
  b.hit = scan.hit[i] != 0;
  return b;
}

// Walks one beam: visit(vx, vy, false) for each voxel before the end voxel, then visit(ex, ey, true)
// for a hit.
template <class Visit>
void trace_beam(BeamDda b, Visit&& visit) {
  while ((b.vx != b.ex || b.vy != b.ey) && b.budget-- > 0) {
    visit(b.vx, b.vy, false);
    if (b.tmx < b.tmy) {
      b.tmx += b.tdx;
      b.vx += b.sx;
    } else {
      b.tmy += b.tdy;
      b.vy += b.sy;
    }
  }
  if (b.hit) visit(b.ex, b.ey, true);
}

}  // namespace

struct OccupancyMap::Impl {
  explicit Impl(double res) : tree(res) {}

  octomap::OcTree tree;
  // The tree works in a "tree frame": odometry x, y minus the map origin, z minus the bottom of
  // the height band, so voxel boundaries line up with map cells and the band is key layers
  // [0, ratio). The offsets are latched per episode.
  Vec2 origin{0.0, 0.0};
  double z0 = std::numeric_limits<double>::quiet_NaN();
  double sensor_height = std::numeric_limits<double>::quiet_NaN();
  int ratio = 1;          // map cell / voxel
  int fast_depth = -1;    // octree depth whose nodes are exactly one map cell (ratio = 2^k)

  // Dense handles to the leaves of the sensor's voxel layer over the map area and a margin around
  // it (dw x dw voxels, voxel (vx, vy) of the tree frame at (vy + margin) dw + vx + margin): the
  // margin catches the beams of a robot near the map's edge on floors wider than the map.
  // Updates are lazy (OctoMap never prunes or frees a node then), so a leaf pointer stays valid
  // until the tree is cleared; updating through it skips the 16-level descent from the root.
  int vw = 0;      // voxels per side of the map area
  int margin = 0;  // voxels of margin on each side
  int dw = 0;      // vw + 2 margin
  int sensor_kz = -1;
  std::vector<octomap::OcTreeNode*> leaf;
  std::vector<std::uint32_t> vcell;  // map cell holding each dense voxel's centre, or kNoCell
  std::vector<std::uint32_t> vstamp;
  std::vector<std::uint8_t> vocc;
  std::vector<std::uint32_t> dense_entries;
  std::uint32_t vgen = 0;

  std::size_t dense_index(std::int64_t vx, std::int64_t vy) const {
    return static_cast<std::size_t>((vy + margin) * dw + vx + margin);
  }

  // Collects one voxel of a scan in the dense layer (or, outside it, in the hash set).
  void add_dense(std::int64_t vx, std::int64_t vy, bool occupied) {
    const auto ux = static_cast<std::uint64_t>(vx + margin), uy = static_cast<std::uint64_t>(vy + margin);
    if (ux < static_cast<std::uint64_t>(dw) && uy < static_cast<std::uint64_t>(dw)) {
      const auto i = static_cast<std::uint32_t>(uy * static_cast<std::uint64_t>(dw) + ux);
      if (vstamp[i] != vgen) {
        vstamp[i] = vgen;
        vocc[i] = occupied ? 1 : 0;
        dense_entries.push_back(i);
      } else if (occupied) {
        vocc[i] = 1;  // occupied wins within a scan
      }
      return;
    }
    add_key(vx, vy, occupied);
  }

  // The voxel's key in the sensor layer, into the hash set; nothing beyond the tree's extent.
  void add_key(std::int64_t vx, std::int64_t vy, bool occupied) {
    const std::int64_t kx = vx + kKeyCentre, ky = vy + kKeyCentre;
    if (kx < 0 || ky < 0 || kx > 65535 || ky > 65535) return;
    add(octomap::OcTreeKey(static_cast<octomap::key_type>(kx), static_cast<octomap::key_type>(ky),
                           static_cast<octomap::key_type>(sensor_kz)),
        occupied);
  }

  // One-scan de-duplication: open-addressing set of packed keys, cleared by a generation stamp.
  std::vector<std::uint64_t> slot_key;
  std::vector<std::uint32_t> slot_stamp;
  std::vector<std::uint32_t> slot_entry;
  std::uint32_t gen = 0;
  std::vector<octomap::OcTreeKey> entry_key;
  std::vector<std::uint8_t> entry_occ;

  void begin_scan(std::size_t expected) {
    std::size_t cap = slot_key.size();
    if (cap < 2 * expected || cap == 0) {
      cap = 1024;
      while (cap < 2 * expected) cap *= 2;
      slot_key.assign(cap, 0);
      slot_stamp.assign(cap, 0);
      slot_entry.assign(cap, 0);
      gen = 0;
    }
    if (++gen == 0) {  // stamp wrapped: clear for real
      std::fill(slot_stamp.begin(), slot_stamp.end(), 0u);
      gen = 1;
    }
    entry_key.clear();
    entry_occ.clear();
  }

  void add(const octomap::OcTreeKey& k, bool occupied) {
    const std::uint64_t packed = pack_key(k);
    const std::size_t mask = slot_key.size() - 1;
    std::size_t i = static_cast<std::size_t>((packed * 0x9E3779B97F4A7C15ull) >> 40) & mask;
    for (;;) {
      if (slot_stamp[i] != gen) {
        if (entry_key.size() * 2 >= slot_key.size()) {
          grow();
          add(k, occupied);
          return;
        }
        slot_stamp[i] = gen;
        slot_key[i] = packed;
        slot_entry[i] = static_cast<std::uint32_t>(entry_key.size());
        entry_key.push_back(k);
        entry_occ.push_back(occupied ? 1 : 0);
        return;
      }
      if (slot_key[i] == packed) {
        if (occupied) entry_occ[slot_entry[i]] = 1;  // occupied wins within a scan
        return;
      }
      i = (i + 1) & mask;
    }
  }

  void grow() {
    std::vector<octomap::OcTreeKey> keys = std::move(entry_key);
    std::vector<std::uint8_t> occ = std::move(entry_occ);
    slot_key.assign(slot_key.size() * 2, 0);
    slot_stamp.assign(slot_key.size(), 0);
    slot_entry.assign(slot_key.size(), 0);
    gen = 1;
    entry_key.clear();
    entry_occ.clear();
    for (std::size_t j = 0; j < keys.size(); ++j) add(keys[j], occ[j] != 0);
  }

  // Max log-odds over the known leaves below node; false if none.
  bool max_leaf(const octomap::OcTreeNode* node, float& best) const {
    if (!tree.nodeHasChildren(node)) {
      best = std::max(best, node->getLogOdds());
      return true;
    }
    bool any = false;
    for (unsigned c = 0; c < 8; ++c) {
      if (tree.nodeChildExists(node, c)) any |= max_leaf(tree.getNodeChild(node, c), best);
    }
    return any;
  }
};

OccupancyMap::OccupancyMap(const OccupancyMapOptions& options) : options_(options) {
  require(options.resolution > 0.0 && std::isfinite(options.resolution), "", "mapping.resolution",
          "must be > 0");
  require(options.map_size > 0, "", "mapping.map_size", "must be > 0");
  require(options.map_cell > 0.0, "", "mapping.map_cell", "must be > 0");
  const double ratio = options.map_cell / options.resolution;
  require(std::abs(ratio - std::round(ratio)) < 1e-6 && std::round(ratio) >= 1.0, "",
          "mapping.resolution", "map_cell / resolution must be a positive integer");
  impl_ = std::make_unique<Impl>(options.resolution);
  impl_->ratio = static_cast<int>(std::lround(ratio));
  for (int k = 0; k <= 4; ++k) {
    if (impl_->ratio == (1 << k)) impl_->fast_depth = static_cast<int>(kTreeDepth) - k;
  }
  auto& t = impl_->tree;
  t.setProbHit(options.prob_hit);
  t.setProbMiss(options.prob_miss);
  t.setClampingThresMin(options.clamp_min);
  t.setClampingThresMax(options.clamp_max);
  spec_.cell = options.map_cell;
  spec_.width = options.map_size;
  spec_.height = options.map_size;
  touched_stamp_.assign(spec_.size(), 0);
  Impl& m = *impl_;
  m.vw = options.map_size * m.ratio;
  m.margin = static_cast<int>(std::ceil(kDenseMargin / options.resolution));
  m.dw = m.vw + 2 * m.margin;
  const auto nv = static_cast<std::size_t>(m.dw) * static_cast<std::size_t>(m.dw);
  m.leaf.assign(nv, nullptr);
  m.vstamp.assign(nv, 0);
  m.vocc.assign(nv, 0);
  m.vcell.assign(nv, kNoCell);
  for (int vy = 0; vy < m.vw; ++vy) {
    for (int vx = 0; vx < m.vw; ++vx) {
      const int cell = (vy / m.ratio) * spec_.width + vx / m.ratio;
      m.vcell[m.dense_index(vx, vy)] = static_cast<std::uint32_t>(cell);
    }
  }
  reset(Pose2{});
}

OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;

void OccupancyMap::reset(const Pose2& start) {
  const double half = (spec_.width / 2 + 0.5) * spec_.cell;
  reset_origin(Vec2(start.x - half, start.y - half));
}

void OccupancyMap::reset_origin(const Vec2& origin) {
  impl_->tree.clear();
  std::fill(impl_->leaf.begin(), impl_->leaf.end(), nullptr);  // the nodes are gone
  impl_->sensor_kz = -1;
  impl_->origin = origin;
  impl_->z0 = std::numeric_limits<double>::quiet_NaN();
  impl_->sensor_height = std::numeric_limits<double>::quiet_NaN();
  spec_.origin = origin;
  touched_.clear();
}

void OccupancyMap::insert_scan(const Pose2& pose, const DepthScan& scan, double sensor_height) {
  // if/throw rather than require(): its std::string arguments would be built on every scan.
  if (scan.ranges.size() != scan.angles.size() || scan.hit.size() != scan.angles.size())
    throw Error("", "DepthScan", "angles, ranges and hit must have the same length");
  if (!(scan.max_range > 0.0)) throw Error("", "DepthScan.max_range", "must be > 0");
  Impl& m = *impl_;
  if (std::isnan(m.sensor_height)) {
    m.sensor_height = sensor_height;
    m.z0 = sensor_height - 0.5 * options_.map_cell;
    m.sensor_kz = static_cast<int>(m.tree.coordToKey(0.5 * options_.map_cell));
  } else if (!(std::abs(sensor_height - m.sensor_height) < 1e-3)) {
    throw Error("", "insert_scan.sensor_height",
                "changed within an episode (the projection band is latched by the first scan)");
  }
  touched_.clear();
  if (++stamp_ == 0) {
    std::fill(touched_stamp_.begin(), touched_stamp_.end(), 0u);
    stamp_ = 1;
  }
  if (options_.reference_path) {
    insert_scan_reference(pose, scan);
    return;
  }
  const double res = options_.resolution;
  // The hash set only sees the voxels beyond the dense margin (a robot near the edge of a floor
  // much wider than the map): a small expected count.
  m.begin_scan(scan.size() * 4);
  m.dense_entries.clear();
  if (++m.vgen == 0) {
    std::fill(m.vstamp.begin(), m.vstamp.end(), 0u);
    m.vgen = 1;
  }
  const double ox = pose.x - m.origin.x(), oy = pose.y - m.origin.y();
  const auto in_dense = [&m](std::int64_t v) { return v + m.margin >= 0 && v + m.margin < m.dw; };
  for (std::size_t i = 0; i < scan.size(); ++i) {
    BeamDda b = setup_beam(ox, oy, pose.phi, scan, i, res);
    // x moves monotonically from vx towards vx + sx budget (y likewise), so a beam whose box lies
    // in the dense layer is walked on dense indices without per-voxel bounds checks; the steps are
    // the same comparisons and sums as trace_beam's, without its hard-to-predict branch.
    if (!in_dense(b.vx) || !in_dense(b.vy) || !in_dense(b.vx + b.sx * b.budget) ||
        !in_dense(b.vy + b.sy * b.budget)) {
      trace_beam(b, [&m](std::int64_t vx, std::int64_t vy, bool occupied) { m.add_dense(vx, vy, occupied); });
      continue;
    }
    auto idx = static_cast<std::int64_t>(m.dense_index(b.vx, b.vy));
    const auto end = static_cast<std::int64_t>(m.dense_index(b.ex, b.ey));
    const std::int64_t step_x = b.sx, step_y = b.sy * m.dw;
    while (idx != end && b.budget-- > 0) {
      const auto u = static_cast<std::size_t>(idx);
      if (m.vstamp[u] != m.vgen) {
        m.vstamp[u] = m.vgen;
        m.vocc[u] = 0;
        m.dense_entries.push_back(static_cast<std::uint32_t>(u));
      }
      const bool along_x = b.tmx < b.tmy;
      b.tmx = along_x ? b.tmx + b.tdx : b.tmx;
      b.tmy = along_x ? b.tmy : b.tmy + b.tdy;
      idx += along_x ? step_x : step_y;
    }
    if (b.hit) {
      const auto u = static_cast<std::size_t>(end);
      if (m.vstamp[u] != m.vgen) {
        m.vstamp[u] = m.vgen;
        m.dense_entries.push_back(static_cast<std::uint32_t>(u));
      }
      m.vocc[u] = 1;  // occupied wins within a scan
    }
  }

  auto touch = [&](std::uint32_t lin) {
    if (touched_stamp_[lin] != stamp_) {
      touched_stamp_[lin] = stamp_;
      touched_.push_back(lin);
    }
  };
  // A leaf at the clamping bound that gets the update pushing it further keeps its value (OctoMap's
  // updateNode aborts early for it too): skip it, and its cell unless another voxel changes it.
  const float lo = m.tree.getClampingThresMinLog(), hi = m.tree.getClampingThresMaxLog();
  for (const std::uint32_t i : m.dense_entries) {
    const bool occ = m.vocc[i] != 0;
    octomap::OcTreeNode* node = m.leaf[i];
    if (node == nullptr) {
      const int vx = static_cast<int>(i % static_cast<std::uint32_t>(m.dw)) - m.margin;
      const int vy = static_cast<int>(i / static_cast<std::uint32_t>(m.dw)) - m.margin;
      const octomap::OcTreeKey k(static_cast<octomap::key_type>(static_cast<int>(kKeyCentre) + vx),
                                 static_cast<octomap::key_type>(static_cast<int>(kKeyCentre) + vy),
                                 static_cast<octomap::key_type>(m.sensor_kz));
      m.leaf[i] = m.tree.updateNode(k, occ, /*lazy_eval=*/true);
    } else if (occ) {
      if (node->getLogOdds() >= hi) continue;
      m.tree.integrateHit(node);
    } else {
      if (node->getLogOdds() <= lo) continue;
      m.tree.integrateMiss(node);
    }
    if (m.vcell[i] != kNoCell) touch(m.vcell[i]);
  }
  // Beyond the margin: outside the map, so no cell to touch.
  for (std::size_t j = 0; j < m.entry_key.size(); ++j)
    m.tree.updateNode(m.entry_key[j], m.entry_occ[j] != 0, /*lazy_eval=*/true);
}

void OccupancyMap::insert_scan_reference(const Pose2& pose, const DepthScan& scan) {
  Impl& m = *impl_;
  const double res = options_.resolution;
  const auto cells_per_beam = static_cast<std::size_t>(scan.max_range / res * 1.5) + 2;
  m.begin_scan(std::min<std::size_t>(scan.size() * cells_per_beam, 1u << 20));
  for (std::size_t i = 0; i < scan.size(); ++i) {
    trace_beam(setup_beam(pose.x - m.origin.x(), pose.y - m.origin.y(), pose.phi, scan, i, res),
               [&m](std::int64_t vx, std::int64_t vy, bool occupied) { m.add_key(vx, vy, occupied); });
  }
  const int n = m.ratio;
  for (std::size_t j = 0; j < m.entry_key.size(); ++j) {
    const octomap::OcTreeKey& k = m.entry_key[j];
    m.tree.updateNode(k, m.entry_occ[j] != 0, /*lazy_eval=*/true);
    const int vz = static_cast<int>(k[2]) - static_cast<int>(kKeyCentre);
    if (vz < 0 || vz >= n) continue;  // outside the height band
    const int vx = static_cast<int>(k[0]) - static_cast<int>(kKeyCentre);
    const int vy = static_cast<int>(k[1]) - static_cast<int>(kKeyCentre);
    // floor division: voxel v covers [v res, (v+1) res); its centre lies in cell floor(v / n).
    const int ix = vx >= 0 ? vx / n : -((-vx + n - 1) / n);
    const int iy = vy >= 0 ? vy / n : -((-vy + n - 1) / n);
    if (ix < 0 || iy < 0 || ix >= spec_.width || iy >= spec_.height) continue;
    const auto lin = static_cast<std::uint32_t>(iy * spec_.width + ix);
    if (touched_stamp_[lin] != stamp_) {
      touched_stamp_[lin] = stamp_;
      touched_.push_back(lin);
    }
  }
}

void OccupancyMap::project_cell(std::uint32_t linear, float* out) const {
  const Impl& m = *impl_;
  const std::size_t mm = spec_.size();
  const int ix = static_cast<int>(linear % static_cast<std::uint32_t>(spec_.width));
  const int iy = static_cast<int>(linear / static_cast<std::uint32_t>(spec_.width));
  const int n = m.ratio;
  float best = -std::numeric_limits<float>::infinity();
  bool known = false;
  if (!std::isnan(m.z0)) {
    const auto kx = static_cast<std::uint32_t>(static_cast<int>(kKeyCentre) + ix * n);
    const auto ky = static_cast<std::uint32_t>(static_cast<int>(kKeyCentre) + iy * n);
    if (m.fast_depth >= 0) {
      // One octree node covers exactly this cell's column inside the band.
      const octomap::OcTreeKey key(static_cast<octomap::key_type>(kx),
                                   static_cast<octomap::key_type>(ky),
                                   static_cast<octomap::key_type>(kKeyCentre));
      const octomap::OcTreeNode* node = m.tree.search(key, static_cast<unsigned>(m.fast_depth));
      if (node != nullptr) known = m.max_leaf(node, best);
    } else {
      for (int dz = 0; dz < n; ++dz) {
        for (int dy = 0; dy < n; ++dy) {
          for (int dx = 0; dx < n; ++dx) {
            const octomap::OcTreeKey key(static_cast<octomap::key_type>(kx + static_cast<std::uint32_t>(dx)),
                                         static_cast<octomap::key_type>(ky + static_cast<std::uint32_t>(dy)),
                                         static_cast<octomap::key_type>(kKeyCentre + static_cast<std::uint32_t>(dz)));
            const octomap::OcTreeNode* node = m.tree.search(key);
            if (node != nullptr) {
              known = true;
              best = std::max(best, node->getLogOdds());
            }
          }
        }
      }
    }
  }
  out[linear] = known ? static_cast<float>(octomap::probability(best)) : 0.0f;
  out[mm + linear] = known ? 1.0f : 0.0f;
}

void OccupancyMap::project(float* out) const {
  const auto mm = static_cast<std::uint32_t>(spec_.size());
  for (std::uint32_t i = 0; i < mm; ++i) project_cell(i, out);
}

void OccupancyMap::project(Grid2D<float>& obstacle, Grid2D<float>& explored) const {
  std::vector<float> buf(2 * spec_.size());
  project(buf.data());
  obstacle = Grid2D<float>(spec_);
  explored = Grid2D<float>(spec_);
  std::copy(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(spec_.size()),
            obstacle.data().begin());
  std::copy(buf.begin() + static_cast<std::ptrdiff_t>(spec_.size()), buf.end(),
            explored.data().begin());
}

void OccupancyMap::project_incremental(float* out) const {
  if (options_.reference_path) {
    for (const std::uint32_t lin : touched_) project_cell(lin, out);
    return;
  }
  const Impl& m = *impl_;
  const std::size_t mm = spec_.size();
  const int n = m.ratio;
  for (const std::uint32_t lin : touched_) {
    // Every voxel insert_scan writes inside the map lies in the sensor's layer, which the dense
    // handles cover, so the cell's known voxels are exactly its n x n handles.
    const int ix = static_cast<int>(lin % static_cast<std::uint32_t>(spec_.width));
    const int iy = static_cast<int>(lin / static_cast<std::uint32_t>(spec_.width));
    float best = -std::numeric_limits<float>::infinity();
    bool known = false;
    for (int dy = 0; dy < n; ++dy) {
      const octomap::OcTreeNode* const* row = &m.leaf[m.dense_index(ix * n, iy * n + dy)];
      for (int dx = 0; dx < n; ++dx) {
        if (row[dx] != nullptr) {
          known = true;
          best = std::max(best, row[dx]->getLogOdds());
        }
      }
    }
    out[lin] = known ? static_cast<float>(octomap::probability(best)) : 0.0f;
    out[mm + lin] = known ? 1.0f : 0.0f;
  }
}

double OccupancyMap::voxel_probability(const Vec3& p) const {
  const Impl& m = *impl_;
  if (std::isnan(m.z0)) return -1.0;
  octomap::OcTreeKey k;
  const octomap::point3d q(static_cast<float>(p.x() - m.origin.x()),
                           static_cast<float>(p.y() - m.origin.y()),
                           static_cast<float>(p.z() - m.z0));
  if (!m.tree.coordToKeyChecked(q, k)) return -1.0;
  const octomap::OcTreeNode* node = m.tree.search(k);
  return node != nullptr ? octomap::probability(node->getLogOdds()) : -1.0;
}

std::size_t OccupancyMap::leaf_count() const { return impl_->tree.getNumLeafNodes(); }

}  // namespace wdt
