#include "wdt/eval/shards.hpp"

#include <charconv>
#include <cstring>
#include <type_traits>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"

namespace wdt {

namespace {

constexpr char kMagic[8] = {'W', 'D', 'T', 'S', 'H', 'R', 'D', '\n'};
constexpr std::uint32_t kVersion = 2;  // 2: the key carries the model index

// Every field of EpisodeRecord is written below; a new field must be added there (and kVersion
// bumped), or merged reports would silently lose it. The size is that of x86-64 / libstdc++ (the
// key's two strings and three ints, the counts, two doubles, the anatomy, two paths, with their padding).
static_assert(sizeof(void*) != 8 || sizeof(EpisodeRecord) == 240,
              "EpisodeRecord changed: write the new field in shards.cpp and bump kVersion");
static_assert(sizeof(EpisodeAnatomy) == (7 + kNavModeCount + 3) * sizeof(int),
              "EpisodeAnatomy changed: write the new field in shards.cpp and bump kVersion");

class Writer {
 public:
  template <typename T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    out_.append(p, sizeof v);
  }
  void str(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    out_ += s;
  }
  void poses(const std::vector<Pose2>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    for (const Pose2& p : v) {
      pod(p.x);
      pod(p.y);
      pod(p.phi);
    }
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& data, std::size_t end, const std::filesystem::path& file)
      : data_(data), end_(end), file_(file) {}
  template <typename T>
  T pod() {
    T v{};
    need(sizeof v);
    std::memcpy(&v, data_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  std::uint64_t count(std::size_t item_bytes) {
    const auto n = pod<std::uint64_t>();
    if (item_bytes > 0 && n > (end_ - pos_) / item_bytes) fail("truncated");
    return n;
  }
  std::string str() {
    const std::uint64_t n = count(1);
    std::string s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::vector<Pose2> poses() {
    std::vector<Pose2> v(count(3 * sizeof(double)));
    for (Pose2& p : v) {
      p.x = pod<double>();
      p.y = pod<double>();
      p.phi = pod<double>();
    }
    return v;
  }
  bool at_end() const { return pos_ == end_; }
  [[noreturn]] void fail(const std::string& why) const {
    throw Error(file_.string(), "", why + " (not a complete wdt_bench --shard records file)");
  }
  void skip(std::size_t n) {
    need(n);
    pos_ += n;
  }

 private:
  void need(std::size_t n) const {
    if (end_ - pos_ < n) fail("truncated");
  }
  const std::string& data_;
  std::size_t end_;
  std::size_t pos_ = 0;
  const std::filesystem::path& file_;
};

}  // namespace

ShardSpec parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto bad = [&]() {
    return Error("", "--shard",
                 "bad shard '" + text + "': give K/N with 1 <= K <= N <= " + std::to_string(kMaxShards));
  };
  if (slash == std::string::npos) throw bad();
  ShardSpec s;
  const auto num = [&](std::string_view t, int& v) {
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || p != t.data() + t.size() || t.empty()) throw bad();
  };
  num(std::string_view(text).substr(0, slash), s.index);
  num(std::string_view(text).substr(slash + 1), s.count);
  if (s.count < 1 || s.count > kMaxShards || s.index < 1 || s.index > s.count) throw bad();
  return s;
}

void write_shard_records(const std::filesystem::path& file, const ShardRecords& shard) {
  Writer w;
  w.bytes().append(kMagic, sizeof kMagic);
  w.pod(kVersion);
  w.pod(static_cast<std::uint64_t>(shard.arguments.size()));
  for (const std::string& a : shard.arguments) w.str(a);
  w.pod(static_cast<std::int32_t>(shard.shard.index));
  w.pod(static_cast<std::int32_t>(shard.shard.count));
  w.pod(shard.planned);
  w.pod(static_cast<std::uint8_t>(shard.interrupted));
  if (shard.indices.size() != shard.records.size())
    throw Error(file.string(), "", "shard records and indices differ in number");
  w.pod(static_cast<std::uint64_t>(shard.records.size()));
  for (std::size_t i = 0; i < shard.records.size(); ++i) {
    const EpisodeRecord& r = shard.records[i];
    w.pod(shard.indices[i]);
    w.str(r.key.method);
    w.str(r.key.map);
    w.pod(r.key.target_id);
    w.pod(r.key.seed);
    w.pod(r.key.model);
    w.pod(r.category);
    w.pod(static_cast<std::uint8_t>(r.success));
    w.pod(r.actions);
    w.pod(r.fewest_actions);
    w.pod(r.collisions);
    w.pod(r.final_distance);
    w.pod(r.wall_seconds);
    w.pod(r.anatomy);  // plain ints (static_assert above)
    w.poses(r.true_path);
    w.poses(r.estimated_path);
  }
  w.pod(hash64(w.bytes()));
  write_file_atomic(file, w.bytes());
}

ShardRecords read_shard_records(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw Error(file.string(), "", "not found (a wdt_bench --shard K/N run writes it into its --out folder)");
  const std::string data = read_file(file);
  if (data.size() < sizeof kMagic + sizeof(std::uint64_t) ||
      std::memcmp(data.data(), kMagic, sizeof kMagic) != 0)
    throw Error(file.string(), "", "not a wdt_bench --shard records file");
  const std::size_t body = data.size() - sizeof(std::uint64_t);
  std::uint64_t sum = 0;
  std::memcpy(&sum, data.data() + body, sizeof sum);
  if (hash64(std::string_view(data.data(), body)) != sum)
    throw Error(file.string(), "", "checksum mismatch (the file is damaged)");
  Reader r(data, body, file);
  r.skip(sizeof kMagic);
  const auto version = r.pod<std::uint32_t>();
  if (version != kVersion)
    throw Error(file.string(), "",
                "records version " + std::to_string(version) + ", this wdt_bench reads " +
                    std::to_string(kVersion) + " (run the shard again)");
  ShardRecords s;
  s.arguments.resize(r.count(sizeof(std::uint64_t)));
  for (std::string& a : s.arguments) a = r.str();
  s.shard.index = r.pod<std::int32_t>();
  s.shard.count = r.pod<std::int32_t>();
  s.planned = r.pod<std::uint64_t>();
  s.interrupted = r.pod<std::uint8_t>() != 0;
  const std::uint64_t n = r.count(sizeof(std::uint64_t));
  s.records.resize(n);
  s.indices.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    EpisodeRecord& e = s.records[i];
    s.indices[i] = r.pod<std::uint64_t>();
    e.key.method = r.str();
    e.key.map = r.str();
    e.key.target_id = r.pod<int>();
    e.key.seed = r.pod<int>();
    e.key.model = r.pod<int>();
    e.category = r.pod<int>();
    e.success = r.pod<std::uint8_t>() != 0;
    e.actions = r.pod<int>();
    e.fewest_actions = r.pod<int>();
    e.collisions = r.pod<int>();
    e.final_distance = r.pod<double>();
    e.wall_seconds = r.pod<double>();
    e.anatomy = r.pod<EpisodeAnatomy>();
    e.true_path = r.poses();
    e.estimated_path = r.poses();
  }
  if (!r.at_end()) r.fail("trailing bytes");
  return s;
}

std::vector<EpisodeRecord> merge_shard_records(std::vector<ShardRecords> parts,
                                               const std::vector<std::filesystem::path>& files,
                                               bool* interrupted) {
  if (parts.empty()) throw Error("", "merge", "no shard folders given");
  const int n = parts[0].shard.count;
  std::vector<int> seen(static_cast<std::size_t>(n) + 1, -1);
  bool stopped = false;
  std::size_t total = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const ShardRecords& p = parts[i];
    const std::string name = files.at(i).string();
    if (p.shard.count != n)
      throw Error(name, "",
                  "is shard " + std::to_string(p.shard.index) + "/" + std::to_string(p.shard.count) + ", " +
                      files[0].string() + " is one of " + std::to_string(n));
    if (p.arguments != parts[0].arguments || p.planned != parts[0].planned)
      throw Error(name, "", "is a shard of another run than " + files[0].string() + " (the commands differ)");
    int& first = seen[static_cast<std::size_t>(p.shard.index)];
    if (first >= 0)
      throw Error(name, "",
                  "shard " + std::to_string(p.shard.index) + "/" + std::to_string(n) + " is also " +
                      files[static_cast<std::size_t>(first)].string());
    first = static_cast<int>(i);
    for (std::size_t k = 0; k < p.indices.size(); ++k)
      if (p.indices[k] >= p.planned || !p.shard.owns(p.indices[k]) ||
          (k > 0 && p.indices[k] <= p.indices[k - 1]))
        throw Error(name, "",
                    "episode index " + std::to_string(p.indices[k]) + " does not belong to shard " +
                        std::to_string(p.shard.index) + "/" + std::to_string(n));
    stopped = stopped || p.interrupted;
    total += p.records.size();
  }
  for (int k = 1; k <= n; ++k)
    if (seen[static_cast<std::size_t>(k)] < 0)
      throw Error("", "merge", "shard " + std::to_string(k) + "/" + std::to_string(n) + " is missing");
  // Interleave back: shard K holds the indices K-1, K-1+N, ...; a k-way merge by index.
  std::vector<std::size_t> next(parts.size(), 0);
  std::vector<EpisodeRecord> out;
  out.reserve(total);
  for (std::size_t done = 0; done < total; ++done) {
    std::size_t best = parts.size();
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (next[i] >= parts[i].indices.size()) continue;
      if (best == parts.size() || parts[i].indices[next[i]] < parts[best].indices[next[best]]) best = i;
    }
    out.push_back(std::move(parts[best].records[next[best]++]));
  }
  if (interrupted != nullptr) *interrupted = stopped;
  return out;
}

}  // namespace wdt
