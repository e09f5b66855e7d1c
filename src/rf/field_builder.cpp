#include "wdt/rf/field_builder.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>
#include <type_traits>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/core/log.hpp"
#include "wdt/core/progress.hpp"
#include "wdt/core/thread_pool.hpp"

namespace wdt {

Vec3 tx_position(const FloorPlan& plan, const Vec2& xy) {
  return {xy.x(), xy.y(), plan.grid.options().floor_z + plan.spec.tx_height};
}

double rx_height_z(const FloorPlan& plan) {
  return plan.grid.options().floor_z + plan.spec.rx_height;
}

namespace {
std::vector<std::uint8_t> free_mask(const FloorGrid& grid) {
  std::vector<std::uint8_t> mask(grid.spec().size(), 0);
  for (std::size_t i = 0; i < mask.size(); ++i)
    mask[i] = grid.cells().data()[i] == CellState::kFree ? 1 : 0;
  return mask;
}
}  // namespace

WirelessField trace_field(const Tracer& tracer, const FloorGrid& grid, const Vec3& tx, double rx_z,
                          ThreadPool& pool, Progress* progress, TraceCounters* counters) {
  const std::vector<std::uint8_t> mask = free_mask(grid);
  const GridSpec& spec = grid.spec();
  WirelessField field;
  field.set_spec(spec);
  field.set_tx(tx);
  field.traced() = mask;
  field.channels().assign(spec.size(), Channel{});
  std::vector<Channel>& ch = field.channels();
  // Each cell's channel straight from its detected paths (all a channel uses): the paths
  // themselves are not kept.
  tracer.trace_grid_visit(tx, spec, rx_z, mask, pool,
                          [&](std::size_t cell, std::span<TracedPath> paths) {
                            ch[cell] = make_channel_in_place(paths, tracer.config().radio);
                          },
                          progress, counters, true);
  compute_snr_ascent(field);
  return field;
}

WirelessField trace_field(const Scene& scene, const FloorGrid& grid, const Vec3& tx, double rx_z,
                          const TracerConfig& config, ThreadPool& pool, Progress* progress,
                          TraceCounters* counters) {
  const Tracer tracer(scene, config);
  return trace_field(tracer, grid, tx, rx_z, pool, progress, counters);
}

void compute_snr_ascent(WirelessField& field) {
  const GridSpec& spec = field.spec();
  static constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
  static constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  field.ascent().assign(spec.size(), std::numeric_limits<float>::quiet_NaN());
  for (int iy = 0; iy < spec.height; ++iy) {
    for (int ix = 0; ix < spec.width; ++ix) {
      const GridIndex g{ix, iy};
      if (!field.has(g)) continue;
      const float here = field.at(g).total_snr_db;
      float best = 0.0f;
      int best_k = -1;
      for (int k = 0; k < 8; ++k) {
        const GridIndex n{ix + kDx[k], iy + kDy[k]};
        if (!field.has(n)) continue;
        const float inc = field.at(n).total_snr_db - here;
        if (inc > best) {
          best = inc;
          best_k = k;
        }
      }
      if (best_k >= 0)
        field.ascent()[spec.linear(g)] = static_cast<float>(std::atan2(kDy[best_k], kDx[best_k]));
    }
  }
}

void compute_blurred_snr_ascent(WirelessField& field, double sigma_m) {
  const GridSpec& spec = field.spec();
  require(std::isfinite(sigma_m) && sigma_m > 0, "", "snr_ascent_blur_m",
          "must be > 0 and finite, got " + std::to_string(sigma_m));
  const double sigma = sigma_m / spec.cell;  // in cells
  const int r = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<double> kernel(static_cast<std::size_t>(2 * r + 1));
  for (int k = -r; k <= r; ++k) kernel[static_cast<std::size_t>(k + r)] = std::exp(-0.5 * (k / sigma) * (k / sigma));
  const int w = spec.width, h = spec.height;
  const auto at = [&spec](int ix, int iy) { return spec.linear(GridIndex{ix, iy}); };
  std::vector<double> snr(spec.size(), 0.0), mask(spec.size(), 0.0);
  for (int iy = 0; iy < h; ++iy)
    for (int ix = 0; ix < w; ++ix) {
      const GridIndex g{ix, iy};
      if (field.has(g) && !field.at(g).outage) {
        snr[at(ix, iy)] = field.at(g).total_snr_db;
        mask[at(ix, iy)] = 1.0;
      }
    }
  // Separable: along each column (iy) first, then along each row (ix).
  const auto blur = [&](const std::vector<double>& in) {
    std::vector<double> tmp(in.size(), 0.0), out(in.size(), 0.0);
    for (int iy = 0; iy < h; ++iy)
      for (int ix = 0; ix < w; ++ix) {
        double s = 0.0;
        for (int k = -r; k <= r; ++k)
          if (iy + k >= 0 && iy + k < h) s += kernel[static_cast<std::size_t>(k + r)] * in[at(ix, iy + k)];
        tmp[at(ix, iy)] = s;
      }
    for (int iy = 0; iy < h; ++iy)
      for (int ix = 0; ix < w; ++ix) {
        double s = 0.0;
        for (int k = -r; k <= r; ++k)
          if (ix + k >= 0 && ix + k < w) s += kernel[static_cast<std::size_t>(k + r)] * tmp[at(ix + k, iy)];
        out[at(ix, iy)] = s;
      }
    return out;
  };
  const std::vector<double> num = blur(snr), den = blur(mask);
  const auto valid = [&](int ix, int iy) { return ix >= 0 && ix < w && iy >= 0 && iy < h && mask[at(ix, iy)] > 0; };
  const auto smooth = [&](int ix, int iy) { return num[at(ix, iy)] / den[at(ix, iy)]; };
  field.ascent().assign(spec.size(), std::numeric_limits<float>::quiet_NaN());
  for (int iy = 0; iy < h; ++iy)
    for (int ix = 0; ix < w; ++ix) {
      if (!valid(ix, iy) || !valid(ix - 1, iy) || !valid(ix + 1, iy) || !valid(ix, iy - 1) || !valid(ix, iy + 1))
        continue;
      const double gx = smooth(ix + 1, iy) - smooth(ix - 1, iy);
      const double gy = smooth(ix, iy + 1) - smooth(ix, iy - 1);
      if (gx != 0.0 || gy != 0.0) field.ascent()[at(ix, iy)] = static_cast<float>(std::atan2(gy, gx));
    }
}

FieldStats field_stats(const WirelessField& field) {
  const GridSpec& spec = field.spec();
  FieldStats st;
  std::vector<GridIndex> n1, n2;
  double sum = 0.0;
  st.max_total_snr_db = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < spec.size(); ++i) {
    const GridIndex g = spec.unlinear(i);
    if (!field.has(g)) continue;
    ++st.cells;
    const Channel& c = field.at(g);
    st.detected_paths += c.n_detected;
    if (c.outage) {
      ++st.outage;
      continue;
    }
    sum += c.total_snr_db;
    st.max_total_snr_db = std::max(st.max_total_snr_db, static_cast<double>(c.total_snr_db));
    switch (c.link_state) {
      case LinkState::kLos: ++st.los; break;
      case LinkState::kNlos1: ++st.nlos1; n1.push_back(g); break;
      case LinkState::kNlos2: ++st.nlos2; n2.push_back(g); break;
    }
  }
  const std::size_t detected = st.cells - st.outage;
  st.snr_sum_db = sum;
  st.mean_total_snr_db = detected > 0 ? sum / static_cast<double>(detected) : std::nan("");
  st.mean_detected_paths =
      st.cells > 0 ? static_cast<double>(st.detected_paths) / static_cast<double>(st.cells) : std::nan("");
  if (detected == 0) st.max_total_snr_db = std::nan("");
  if (n1.empty() || n2.empty()) {
    st.mean_drop_nlos1_to_nlos2_db = std::nan("");
  } else {
    double drop = 0.0;
    for (const GridIndex& a : n1) {
      long best = std::numeric_limits<long>::max();
      const GridIndex* nearest = nullptr;
      for (const GridIndex& b : n2) {  // n2 is in linear order: ties keep the lowest index
        const long dx = a.ix - b.ix, dy = a.iy - b.iy;
        const long d2 = dx * dx + dy * dy;
        if (d2 < best) {
          best = d2;
          nearest = &b;
        }
      }
      drop += field.at(a).total_snr_db - field.at(*nearest).total_snr_db;
    }
    st.drop_cells = n1.size();
    st.drop_sum_db = drop;
    st.mean_drop_nlos1_to_nlos2_db = drop / static_cast<double>(n1.size());
  }
  std::size_t within = 0;
  auto good = [&](GridIndex g) {
    return field.has(g) && !field.at(g).outage && field.at(g).link_state != LinkState::kNlos2;
  };
  for (int iy = 0; iy < spec.height; ++iy) {
    for (int ix = 0; ix < spec.width; ++ix) {
      const GridIndex g{ix, iy};
      if (!good(g)) continue;
      for (const GridIndex n : {GridIndex{ix + 1, iy}, GridIndex{ix, iy + 1}}) {
        if (!good(n)) continue;
        ++st.adjacent_pairs;
        if (std::abs(field.at(g).total_snr_db - field.at(n).total_snr_db) <= 3.0f) ++within;
      }
    }
  }
  st.adjacent_within = within;
  st.adjacent_within_3db = st.adjacent_pairs > 0
                               ? static_cast<double>(within) / static_cast<double>(st.adjacent_pairs)
                               : std::nan("");
  return st;
}

FieldStats pool_field_stats(const std::vector<FieldStats>& parts) {
  FieldStats st;
  st.max_total_snr_db = -std::numeric_limits<double>::infinity();
  for (const FieldStats& p : parts) {
    st.cells += p.cells;
    st.los += p.los;
    st.nlos1 += p.nlos1;
    st.nlos2 += p.nlos2;
    st.outage += p.outage;
    st.adjacent_pairs += p.adjacent_pairs;
    st.adjacent_within += p.adjacent_within;
    st.drop_cells += p.drop_cells;
    st.drop_sum_db += p.drop_sum_db;
    st.detected_paths += p.detected_paths;
    st.snr_sum_db += p.snr_sum_db;
    if (p.cells > p.outage) st.max_total_snr_db = std::max(st.max_total_snr_db, p.max_total_snr_db);
  }
  auto ratio = [](double a, std::size_t b) { return b > 0 ? a / static_cast<double>(b) : std::nan(""); };
  st.mean_drop_nlos1_to_nlos2_db = ratio(st.drop_sum_db, st.drop_cells);
  st.adjacent_within_3db = ratio(static_cast<double>(st.adjacent_within), st.adjacent_pairs);
  st.mean_detected_paths = ratio(static_cast<double>(st.detected_paths), st.cells);
  st.mean_total_snr_db = ratio(st.snr_sum_db, st.cells - st.outage);
  if (st.cells == st.outage) st.max_total_snr_db = std::nan("");
  return st;
}

// ---- cache -----------------------------------------------------------------------------------

namespace {
constexpr char kMagic[8] = {'W', 'D', 'T', 'F', 'I', 'E', 'L', 'D'};
constexpr std::uint32_t kEndianMark = 0x01020304u;

class Writer {
 public:
  template <typename T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    buf_.append(b, sizeof(T));
  }
  void raw(const void* p, std::size_t n) { buf_.append(static_cast<const char*>(p), n); }
  std::string& str() { return buf_; }

 private:
  std::string buf_;
};

class Reader {
 public:
  explicit Reader(std::string_view s) : s_(s) {}
  template <typename T>
  bool get(T& v) {
    if (pos_ + sizeof(T) > s_.size()) return false;
    std::memcpy(&v, s_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  bool raw(void* p, std::size_t n) {
    if (pos_ + n > s_.size()) return false;
    std::memcpy(p, s_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  std::size_t pos() const { return pos_; }

 private:
  std::string_view s_;
  std::size_t pos_ = 0;
};

std::uint64_t hash_double(std::uint64_t h, double v) {
  if (v == 0.0) v = 0.0;  // -0 and +0 key the same
  return hash64(&v, sizeof v, h);
}
}  // namespace

std::uint64_t hash_assemblies(const std::vector<Assembly>& table, std::uint64_t seed) {
  std::uint64_t h = hash64(std::string_view("assemblies"), seed);
  for (const Assembly& a : table) {
    const std::int64_t head[2] = {static_cast<std::int64_t>(a.kind),
                                  static_cast<std::int64_t>(a.layers.size())};
    h = hash64(head, sizeof head, h);
    for (const Layer& l : a.layers)
      for (const double v : {l.eta.real(), l.eta.imag(), l.thickness_m}) h = hash_double(h, v);
  }
  return h;
}

std::uint64_t field_cache_key(const Scene& scene, const FloorGrid& grid, const Vec3& tx,
                              double rx_z, const TracerConfig& c) {
  // string_view: a bare literal would pick hash64(const void*, size) and hash 2 bytes of it.
  std::uint64_t h = hash64(std::string_view("wdt-field"), kFieldCacheVersion);
  h = hash64(&kFieldCacheVersion, sizeof kFieldCacheVersion, h);
  const std::uint64_t sh = scene.content_hash();
  h = hash64(&sh, sizeof sh, h);
  for (const double v : {tx.x(), tx.y(), tx.z(), rx_z}) h = hash_double(h, v);
  const RadioConfig& r = c.radio;
  for (const double v : {r.frequency_hz, r.bandwidth_hz, r.noise_figure_db, r.tx_power_dbm,
                         r.array_gain_db, r.detection_snr_db, c.reception_factor})
    h = hash_double(h, v);
  for (const std::int64_t v : {std::int64_t{r.max_paths}, std::int64_t{c.max_depth},
                               std::int64_t{c.diffraction ? 1 : 0}, std::int64_t{c.rays},
                               std::int64_t{c.transmission ? 1 : 0},
                               std::int64_t{c.transmission ? c.max_transmissions : 0},
                               std::int64_t{c.diffraction ? static_cast<int>(c.diffraction_model) : 0},
                               std::int64_t{c.diffraction && c.reflection_diffraction ? 1 : 0}})
    h = hash64(&v, sizeof v, h);
  // Only when on, so that the exact mode's keys (every cached field so far) stay valid.
  if (c.tabulated_coefficients) h = hash64(std::string_view("tabulated-coefficients"), h);
  // The electromagnetic build of every material at this frequency: editing the P.2040 table or an
  // assembly retires the cached fields without a version bump.
  h = hash_assemblies(assembly_table(r.frequency_hz), h);
  const GridSpec& g = grid.spec();
  for (const double v : {g.origin.x(), g.origin.y(), g.cell}) h = hash_double(h, v);
  for (const std::int64_t v : {std::int64_t{g.width}, std::int64_t{g.height}}) h = hash64(&v, sizeof v, h);
  const auto& cells = grid.cells().data();
  return hash64(cells.data(), cells.size() * sizeof(CellState), h);
}

void save_field(const std::filesystem::path& file, const WirelessField& field, std::uint64_t key) {
  const GridSpec& g = field.spec();
  const std::size_t n = g.size();
  if (field.channels().size() != n || field.traced().size() != n || field.ascent().size() != n)
    throw Error(file.string(), "", "save_field: field storage does not match its grid");
  Writer w;
  w.raw(kMagic, sizeof kMagic);
  w.put(kFieldCacheVersion);
  w.put(kEndianMark);
  w.put(key);
  w.put(g.origin.x());
  w.put(g.origin.y());
  w.put(g.cell);
  w.put(std::int32_t{g.width});
  w.put(std::int32_t{g.height});
  w.put(field.tx().x());
  w.put(field.tx().y());
  w.put(field.tx().z());
  w.put(static_cast<std::uint64_t>(n));
  w.raw(field.traced().data(), n);
  for (const Channel& c : field.channels()) {
    w.put(c.n_paths);
    w.put(static_cast<std::uint8_t>(c.link_state));
    w.put(static_cast<std::uint8_t>(c.outage ? 1 : 0));
    w.put(c.total_snr_db);
    w.put(c.n_detected);
    for (int i = 0; i < c.n_paths; ++i) {
      const Path& p = c.paths[static_cast<std::size_t>(i)];
      w.put(p.snr_db);
      w.put(p.aoa);
      w.put(p.aod);
      w.put(p.delay_s);
      w.put(p.length_m);
      w.put(p.interactions);
      w.put(p.reflections);
      w.put(p.transmissions);
      w.put(p.diffractions);
      w.put(p.kinds);
    }
  }
  w.raw(field.ascent().data(), n * sizeof(float));
  const std::uint64_t sum = hash64(w.str());
  w.put(sum);
  write_file_atomic(file, w.str());
}

std::optional<WirelessField> load_field(const std::filesystem::path& file, std::uint64_t key,
                                        std::string* why) {
  auto fail = [&](const std::string& reason) -> std::optional<WirelessField> {
    if (why != nullptr) *why = file.string() + ": " + reason;
    return std::nullopt;
  };
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return fail("no cache file");
  std::string data;
  try {
    data = read_file(file);
  } catch (const Error& e) {
    return fail(e.what());
  }
  if (data.size() < sizeof kMagic + 8 + 8) return fail("truncated");
  std::uint64_t stored = 0;
  std::memcpy(&stored, data.data() + data.size() - 8, 8);
  if (hash64(data.data(), data.size() - 8) != stored) return fail("checksum mismatch (corrupt)");
  Reader r(std::string_view(data).substr(0, data.size() - 8));
  char magic[8];
  std::uint32_t version = 0, endian = 0;
  std::uint64_t file_key = 0;
  if (!r.raw(magic, 8) || std::memcmp(magic, kMagic, 8) != 0) return fail("not a field cache");
  if (!r.get(version) || version != kFieldCacheVersion) return fail("other cache version");
  if (!r.get(endian) || endian != kEndianMark) return fail("other byte order");
  if (!r.get(file_key) || file_key != key) return fail("stale (key mismatch)");
  GridSpec g;
  double ox = 0, oy = 0;
  std::int32_t w = 0, h = 0;
  Vec3 tx;
  std::uint64_t n = 0;
  if (!r.get(ox) || !r.get(oy) || !r.get(g.cell) || !r.get(w) || !r.get(h) || !r.get(tx.x()) ||
      !r.get(tx.y()) || !r.get(tx.z()) || !r.get(n))
    return fail("truncated header");
  g.origin = Vec2(ox, oy);
  g.width = w;
  g.height = h;
  if (w < 0 || h < 0 || n != g.size() || n > (std::uint64_t{1} << 32)) return fail("bad grid size");
  WirelessField f;
  f.set_spec(g);
  f.set_tx(tx);
  f.traced().resize(n);
  f.channels().resize(n);
  f.ascent().resize(n);
  if (!r.raw(f.traced().data(), n)) return fail("truncated");
  for (Channel& c : f.channels()) {
    std::uint8_t ls = 0, out = 0;
    if (!r.get(c.n_paths) || !r.get(ls) || !r.get(out) || !r.get(c.total_snr_db) ||
        !r.get(c.n_detected))
      return fail("truncated");
    if (c.n_paths > kMaxPaths || ls > 2 || out > 1 || c.n_detected < c.n_paths)
      return fail("bad channel record");
    c.link_state = static_cast<LinkState>(ls);
    c.outage = out != 0;
    for (int i = 0; i < c.n_paths; ++i) {
      Path& p = c.paths[static_cast<std::size_t>(i)];
      if (!r.get(p.snr_db) || !r.get(p.aoa) || !r.get(p.aod) || !r.get(p.delay_s) ||
          !r.get(p.length_m) || !r.get(p.interactions) || !r.get(p.reflections) ||
          !r.get(p.transmissions) || !r.get(p.diffractions) || !r.get(p.kinds))
        return fail("truncated");
      if (p.reflections + p.transmissions + p.diffractions != p.interactions)
        return fail("bad path record");
    }
  }
  if (!r.raw(f.ascent().data(), n * sizeof(float))) return fail("truncated");
  if (r.pos() != data.size() - 8) return fail("trailing bytes");
  return f;
}

std::filesystem::path field_cache_path(const std::filesystem::path& cache_dir, std::uint64_t key) {
  return cache_dir / ("field_" + hex64(key) + ".wdtf");
}

WirelessField load_or_trace_field(const FloorPlan& plan, const Vec2& tx_xy,
                                  const TracerConfig& config,
                                  const std::filesystem::path& cache_dir, ThreadPool& pool,
                                  Progress* progress, bool* from_cache) {
  const Vec3 tx = tx_position(plan, tx_xy);
  const double rx_z = rx_height_z(plan);
  const std::uint64_t key = field_cache_key(plan.scene, plan.grid, tx, rx_z, config);
  std::filesystem::path file;
  if (!cache_dir.empty()) {
    file = field_cache_path(cache_dir, key);
    std::string why;
    if (auto f = load_field(file, key, &why)) {
      if (from_cache != nullptr) *from_cache = true;
      return std::move(*f);
    }
    std::error_code ec;
    if (std::filesystem::exists(file, ec)) log_warn("field cache rejected, retracing: " + why);
  }
  WirelessField f = trace_field(plan.scene, plan.grid, tx, rx_z, config, pool, progress);
  if (!file.empty()) {
    try {
      save_field(file, f, key);
    } catch (const Error& e) {
      // The field is traced: an unwritable cache costs a retrace next time, not this run.
      static std::atomic<bool> warned{false};
      if (!warned.exchange(true)) log_warn(std::string("field cache not written (warned once): ") + e.what());
    }
  }
  if (from_cache != nullptr) *from_cache = false;
  return f;
}

}  // namespace wdt
