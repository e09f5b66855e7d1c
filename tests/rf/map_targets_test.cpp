// Integration: the committed maps' target categories (wdt_targets) agree with the tracer. For
// every target of maps A..U: forward trace with the Tx at the target (tx_height) and the Rx at
// the start (rx_height); the link state must equal the category, and the start must not be in
// outage. A tracer change that silently moves categories fails here; rerun wdt_targets then.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "wdt/core/thread_pool.hpp"
#include "wdt/rf/field_builder.hpp"

namespace wdt {
namespace {

class MapTargets : public ::testing::TestWithParam<char> {};

TEST_P(MapTargets, CategoriesMatchTheTracer) {
  const std::string name(1, GetParam());
  const std::filesystem::path file = std::filesystem::path(WDT_SOURCE_DIR) / "maps" / (name + ".yaml");
  const FloorPlan plan = load_floor_plan(file);  // also checks targets free and reachable
  ASSERT_EQ(plan.spec.targets.size(), 10u);
  const Tracer tracer(plan.scene, TracerConfig{});
  const Vec2 s = plan.spec.start.position();
  const Vec3 rx(s.x(), s.y(), rx_height_z(plan));
  std::vector<Channel> ch(plan.spec.targets.size());
  ThreadPool pool(0);
  pool.parallel_for(ch.size(), [&](std::size_t i) {
    ch[i] = make_channel(tracer.trace(tx_position(plan, plan.spec.targets[i].position), rx), tracer.config().radio);
  }, 1);
  for (std::size_t i = 0; i < ch.size(); ++i) {
    const Target& t = plan.spec.targets[i];
    const TargetCategory want = i < 3 ? TargetCategory::kLos : i < 6 ? TargetCategory::kNlos1 : TargetCategory::kNlos2;
    EXPECT_EQ(t.category, want) << name << t.id << ": targets 1-3 LOS, 4-6 1-NLOS, 7-10 2+-NLOS";
    EXPECT_FALSE(ch[i].outage) << name << t.id << " is in outage at the start";
    EXPECT_EQ(static_cast<int>(ch[i].link_state), static_cast<int>(t.category))
        << name << t.id << " (" << t.position.x() << ", " << t.position.y() << "): tracer link state "
        << static_cast<int>(ch[i].link_state) << ", file says " << category_name(t.category);
  }
}

INSTANTIATE_TEST_SUITE_P(AllMaps, MapTargets, ::testing::Range('A', static_cast<char>('U' + 1)),
                         [](const ::testing::TestParamInfo<char>& i) { return std::string(1, i.param); });

}  // namespace
}  // namespace wdt
