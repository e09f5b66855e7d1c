// Cost of a navigator per episode on real maps, one thread: success and NPL of successes per
// category, camera frames (RobotView::look calls) and CPU seconds per episode. V-SLAM's camera is
// most of the benchmark's time, so frames per episode is the number to watch.
// Usage: wdt_vslam_cost MAPS SEEDS METHOD[,METHOD...] [CACHE_DIR]   (e.g. P..U 3 vslam,oracle)
#include <array>
#include <atomic>
#include <cstdio>
#include <ctime>
#include <map>
#include <mutex>
#include <string>

#include "wdt/eval/map_list.hpp"
#include "wdt/eval/runner.hpp"

namespace {

// Forwards to the real navigator and, when the episode ends (destruction), files its frames
// under its episode seed (unique per episode).
class FrameCounter final : public wdt::Navigator {
 public:
  FrameCounter(std::unique_ptr<wdt::Navigator> inner, std::atomic<long>* frames)
      : inner_(std::move(inner)), frames_(frames) {}
  ~FrameCounter() override { *frames_ += last_; }
  const std::string& name() const override { return inner_->name(); }
  void reset(const wdt::TaskContext& c, wdt::RobotView& v) override {
    inner_->reset(c, v);
    last_ = v.camera_frames();
  }
  wdt::NavCommand act(wdt::RobotView& v) override {
    const wdt::NavCommand c = inner_->act(v);
    last_ = v.camera_frames();
    return c;
  }

 private:
  std::unique_ptr<wdt::Navigator> inner_;
  std::atomic<long>* frames_;
  int last_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: wdt_vslam_cost MAPS SEEDS METHODS [CACHE_DIR]\n");
    return 2;
  }
  try {
    {
      const std::string method = argv[3];
      std::size_t start = 0;
      while (start <= method.size()) {
        const std::size_t comma = std::min(method.find(',', start), method.size());
        const std::string name = method.substr(start, comma - start);
        start = comma + 1;
        wdt::BenchConfig cfg;
        cfg.maps = wdt::parse_map_list(argv[1]);
        cfg.seeds = std::stoi(argv[2]);
        if (argc > 4) cfg.cache_dir = argv[4];
        cfg.threads = 1;
        cfg.record_paths = false;
        cfg.progress = false;
        std::atomic<long> frames{0};
        wdt::MethodSpec spec = wdt::resolve_method(name, cfg.models_dir, wdt::MethodRequest::kNamed);
        const wdt::NavigatorFactory inner = spec.factory;
        spec.factory = [inner, &frames](const wdt::GroundTruth& t) {
          return std::make_unique<FrameCounter>(inner(t), &frames);
        };
        cfg.methods = {spec};
        const std::clock_t c0 = std::clock();
        const wdt::BenchResult r = wdt::run_benchmark(cfg);
        const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
        std::array<int, 3> n{}, ok{};
        std::array<double, 3> npl{}, actions{}, wall{};
        for (const wdt::EpisodeRecord& e : r.records) {
          const auto k = static_cast<std::size_t>(e.category);
          ++n[k];
          actions[k] += e.actions;
          wall[k] += e.wall_seconds;
          if (e.success) {
            ++ok[k];
            npl[k] += static_cast<double>(e.actions) / std::max(1, e.fewest_actions);
          }
        }
        std::printf("%s: %zu episodes, %.2f camera frames per episode, %.3f s per episode (one thread; run %.1f s CPU)\n",
                    name.c_str(), r.records.size(), static_cast<double>(frames) / static_cast<double>(std::max<std::size_t>(1, r.records.size())),
                    r.run_seconds / static_cast<double>(std::max<std::size_t>(1, r.records.size())), cpu);
        const char* cat[3] = {"LOS", "1-NLOS", "2+-NLOS"};
        for (std::size_t k = 0; k < 3; ++k)
          std::printf("  %-8s n %4d success %.3f NPL(successes, actions/fewest) %.3f actions/ep %.1f wall s/ep %.4f\n",
                      cat[k], n[k], n[k] ? static_cast<double>(ok[k]) / n[k] : 0.0, ok[k] ? npl[k] / ok[k] : 0.0,
                      n[k] ? actions[k] / n[k] : 0.0, n[k] ? wall[k] / n[k] : 0.0);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wdt_vslam_cost: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
