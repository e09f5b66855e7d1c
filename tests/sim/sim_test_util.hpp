#pragma once
// Small fixtures shared by the sim tests and the sim micro-benchmark: open floors, the scene
// test room, and hand-made wireless fields (no tracer needed).
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include "wdt/rf/field.hpp"
#include "wdt/scene/map_file.hpp"
#include "wdt/sim/config.hpp"
#include "wdt/sim/task.hpp"

namespace wdt::test {

/// An all-free floor of w x h cells of 0.25 m from the origin, no mesh (no depth or camera).
inline std::shared_ptr<FloorPlan> open_plan(int w, int h, Pose2 start, Vec2 target) {
  auto plan = std::make_shared<FloorPlan>();
  plan->spec.name = "open";
  plan->spec.start = start;
  plan->spec.targets.push_back(Target{1, target, TargetCategory::kLos});
  GridSpec gs;
  gs.cell = 0.25;
  gs.width = w;
  gs.height = h;
  plan->grid = FloorGrid(Grid2D<CellState>(gs, CellState::kFree), FloorGridOptions{});
  plan->reachable = Grid2D<std::uint8_t>(gs, 1);
  return plan;
}

/// The scene tests' room (tests/data/scene/room.yaml: 4 x 3 m, pillar [1.75,2.25] x [1.25,1.75]).
inline std::shared_ptr<FloorPlan> room_plan() {
  return std::make_shared<FloorPlan>(
      load_floor_plan(std::string(WDT_SOURCE_DIR) + "/tests/data/scene/room.yaml"));
}

/// A 4 x 3 m room like the scene tests' one, built with add_box, whose inner faces lie 0.07 m
/// inside floor-grid cells (x = 0.07, 4.07; y = 0.07, 3.07; pillar [1.82, 2.32] x [1.32, 1.82]),
/// so no surface sits on a cell or voxel boundary. Start (0.6, 0.6) facing north; target 1 at
/// (2.6, 0.4).
inline std::shared_ptr<FloorPlan> box_room_plan() {
  TriangleMesh mesh;
  mesh.add_box(Vec3(-0.2, -0.2, -0.1), Vec3(4.3, 3.3, 0.0), Material::kConcrete);
  mesh.add_box(Vec3(-0.2, -0.2, 2.5), Vec3(4.3, 3.3, 2.6), Material::kCeilingBoard);
  mesh.add_box(Vec3(-0.2, -0.2, 0.0), Vec3(0.07, 3.3, 2.5), Material::kPlasterboard);
  mesh.add_box(Vec3(4.07, -0.2, 0.0), Vec3(4.3, 3.3, 2.5), Material::kPlasterboard);
  mesh.add_box(Vec3(0.07, -0.2, 0.0), Vec3(4.07, 0.07, 2.5), Material::kBrick);
  mesh.add_box(Vec3(0.07, 3.07, 0.0), Vec3(4.07, 3.3, 2.5), Material::kGlass);
  mesh.add_box(Vec3(1.82, 1.32, 0.0), Vec3(2.32, 1.82, 2.5), Material::kWood);
  auto plan = std::make_shared<FloorPlan>();
  plan->spec.name = "box_room";
  plan->spec.start = Pose2{0.6, 0.6, kPi / 2};
  plan->spec.targets.push_back(Target{1, Vec2(2.6, 0.4), TargetCategory::kLos});
  plan->scene = Scene(std::move(mesh));
  plan->grid = FloorGrid::build(plan->scene, plan->spec.grid);
  plan->reachable = plan->grid.reachable_from(plan->grid.spec().cell_of(plan->spec.start.position()));
  return plan;
}

/// A field over the plan's free cells whose channel is fn(cell centre); ascent NaN everywhere.
inline std::shared_ptr<WirelessField> make_field(const FloorPlan& plan,
                                                 const std::function<Channel(const Vec2&)>& fn) {
  auto f = std::make_shared<WirelessField>();
  const GridSpec& gs = plan.grid.spec();
  f->set_spec(gs);
  f->channels().assign(gs.size(), Channel{});
  f->traced().assign(gs.size(), 0);
  f->ascent().assign(gs.size(), std::numeric_limits<float>::quiet_NaN());
  for (std::size_t i = 0; i < gs.size(); ++i) {
    const GridIndex g = gs.unlinear(i);
    if (!plan.grid.free(g)) continue;
    f->traced()[i] = 1;
    f->channels()[i] = fn(gs.center(g));
  }
  return f;
}

/// One-path LOS channel toward tx: AoA points at tx, SNR 40 dB - 20 log10(distance).
inline Channel los_channel(const Vec2& p, const Vec2& tx) {
  Channel c;
  const Vec2 d = tx - p;
  c.n_paths = 1;
  c.outage = false;
  c.link_state = LinkState::kLos;
  c.paths[0].aoa = static_cast<float>(azimuth(d));
  c.paths[0].aod = static_cast<float>(azimuth(Vec2(-d)));
  c.paths[0].snr_db = static_cast<float>(40.0 - 20.0 * std::log10(std::max(0.1, d.norm())));
  c.paths[0].interactions = 0;
  c.total_snr_db = c.paths[0].snr_db;
  return c;
}

inline Task make_task(std::shared_ptr<const FloorPlan> plan, std::shared_ptr<const WirelessField> field,
                      int target = 0, std::uint64_t seed = 1) {
  Task t;
  t.plan = std::move(plan);
  t.field = std::move(field);
  t.target_index = target;
  t.seed = seed;
  return t;
}

inline SimConfig noiseless() {
  SimConfig c;
  c.actuation = MotionNoise{0, 0, 0};
  c.odometry = MotionNoise{0, 0, 0};
  c.wireless = WirelessNoise{0, 0, 0};
  return c;
}

}  // namespace wdt::test
