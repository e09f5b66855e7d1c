// The mapping step's fast paths against their reference paths on the real test floors: the depth fan
// (Embree called directly) against Scene::intersect per beam (distances bit for bit), and the
// occupancy map's dense-handle insertion against plain OctoMap updates from the root (the same
// voxels, the same log-odds, the same projected map after every scan). Benchmark records depend on
// both being exact.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "wdt/core/rng.hpp"
#include "wdt/mapping/occupancy_map.hpp"
#include "wdt/scene/map_file.hpp"
#include "wdt/sim/sensors.hpp"

namespace wdt {
namespace {

std::shared_ptr<const FloorPlan> test_floor(const std::string& name) {
  return std::make_shared<const FloorPlan>(
      load_floor_plan(std::string(WDT_SOURCE_DIR) + "/maps/" + name + ".yaml"));
}

// A uniformly drawn pose on a free cell of the floor grid (position jittered inside the cell).
Pose2 random_free_pose(const FloorPlan& plan, Rng& rng) {
  const GridSpec& gs = plan.grid.spec();
  for (;;) {
    const GridIndex g{static_cast<int>(rng.below(static_cast<std::uint64_t>(gs.width))),
                      static_cast<int>(rng.below(static_cast<std::uint64_t>(gs.height)))};
    if (!plan.grid.free(g)) continue;
    const Vec2 c = gs.center(g) + gs.cell * Vec2(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
    return Pose2{c.x(), c.y(), rng.uniform(-kPi, kPi)};
  }
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

class FastPathsOnFloor : public ::testing::TestWithParam<std::string> {};

TEST_P(FastPathsOnFloor, DepthFanEqualsSceneQueries) {
  const auto plan = test_floor(GetParam());
  Rng rng(derive_seed({std::string_view("depth fan"), std::string_view(GetParam())}));
  // The simulator's fan, an odd one, one beam, a long range.
  std::vector<DepthConfig> configs(4);
  configs[1].beams = 37;
  configs[2].beams = 1;
  configs[3].max_range = 12.0;
  configs[3].fov = deg2rad(270.0);
  const double floor_z = plan->grid.options().floor_z;
  DepthScan scan;
  int hits = 0, misses = 0;
  for (int k = 0; k < 3000; ++k) {
    const Pose2 pose = random_free_pose(*plan, rng);
    for (const DepthConfig& cfg : configs) {
      cast_depth_scan(plan->scene, pose, floor_z, cfg, scan);
      ASSERT_EQ(scan.size(), static_cast<std::size_t>(cfg.beams));
      ASSERT_EQ(scan.max_range, cfg.max_range);
      for (int i = 0; i < cfg.beams; ++i) {
        const double rel = cfg.beams == 1 ? 0.0 : -0.5 * cfg.fov + cfg.fov * i / (cfg.beams - 1);
        const double a = pose.phi + rel;
        const RayHit h = plan->scene.intersect(Vec3(pose.x, pose.y, floor_z + cfg.height),
                                               Vec3(std::cos(a), std::sin(a), 0.0), 0.0, cfg.max_range);
        const bool hit = h.hit && h.t <= cfg.max_range;
        const auto b = static_cast<std::size_t>(i);
        ASSERT_TRUE(same_bits(scan.angles[b], rel)) << k << " beam " << i;
        ASSERT_EQ(scan.hit[b] != 0, hit) << k << " beam " << i;
        ASSERT_TRUE(same_bits(scan.ranges[b], hit ? h.t : cfg.max_range))
            << k << " beam " << i << ": " << scan.ranges[b] << " vs " << h.t;
        (hit ? hits : misses) += 1;
      }
    }
  }
  // Both outcomes occur often enough for the comparison to mean something.
  EXPECT_GT(hits, 10000);
  EXPECT_GT(misses, 10000);
}

// One random walk's scans (noisy estimated poses, as the simulator inserts them) into the fast and
// the reference map: the projected maps agree after every scan, the trees at the end.
void expect_same_maps(const FloorPlan& plan, OccupancyMapOptions options, std::uint64_t seed) {
  OccupancyMapOptions reference = options;
  reference.reference_path = true;
  OccupancyMap fast(options), slow(reference);
  const GridSpec& gs = plan.grid.spec();
  const Vec2 origin = gs.origin + gs.cell * Vec2(gs.width / 2, gs.height / 2) -
                      0.5 * options.map_size * options.map_cell * Vec2(1.0, 1.0);
  fast.reset_origin(origin);
  slow.reset_origin(origin);
  const auto mm = static_cast<std::size_t>(options.map_size) * static_cast<std::size_t>(options.map_size);
  std::vector<float> out_fast(2 * mm, 0.0f), out_slow(2 * mm, 0.0f), full(2 * mm);
  Rng rng(seed);
  DepthConfig depth;
  DepthScan scan;
  Pose2 pose = random_free_pose(plan, rng);
  std::size_t changed = 0, listed = 0;
  for (int step = 0; step < 1500; ++step) {
    // Mostly short moves and turns (a voxel is seen again and again, so many saturate), now and
    // then a jump to a new place.
    if (step % 250 == 249) {
      pose = random_free_pose(plan, rng);
    } else {
      const Vec2 to = pose.position() + 0.25 * Vec2(std::cos(pose.phi), std::sin(pose.phi));
      if (rng.uniform() < 0.6 && plan.grid.segment_free(pose.position(), to))
        pose = Pose2{to.x(), to.y(), pose.phi};
      else
        pose.phi = wrap_angle(pose.phi + (rng.uniform() < 0.5 ? 0.5 : -0.5));
    }
    cast_depth_scan(plan.scene, pose, plan.grid.options().floor_z, depth, scan);
    const Pose2 estimate{pose.x + 0.03 * rng.normal(), pose.y + 0.03 * rng.normal(),
                         pose.phi + 0.02 * rng.normal()};
    fast.insert_scan(estimate, scan, depth.height);
    slow.insert_scan(estimate, scan, depth.height);
    fast.project_incremental(out_fast.data());
    slow.project_incremental(out_slow.data());
    changed += fast.touched_cells().size();
    listed += slow.touched_cells().size();
    ASSERT_EQ(std::memcmp(out_fast.data(), out_slow.data(), out_fast.size() * sizeof(float)), 0)
        << "step " << step;
  }
  fast.project(full.data());
  EXPECT_EQ(std::memcmp(full.data(), out_fast.data(), full.size() * sizeof(float)), 0);
  // Skipping saturated voxels leaves fewer cells to re-project.
  EXPECT_LT(changed, listed);
  ASSERT_EQ(fast.leaf_count(), slow.leaf_count());
  // Every voxel of the sensor's layer over the floor and 4 m around it.
  const double res = options.resolution, z = depth.height;
  int known = 0;
  for (double y = gs.origin.y() - 4.0 + 0.5 * res; y < gs.origin.y() + gs.height * gs.cell + 4.0; y += res) {
    for (double x = gs.origin.x() - 4.0 + 0.5 * res; x < gs.origin.x() + gs.width * gs.cell + 4.0; x += res) {
      const double pf = fast.voxel_probability(Vec3(x, y, z)), ps = slow.voxel_probability(Vec3(x, y, z));
      ASSERT_TRUE(same_bits(pf, ps)) << x << ", " << y << ": " << pf << " vs " << ps;
      known += pf >= 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(known, 1000);
}

TEST_P(FastPathsOnFloor, DenseMapInsertionBuildsTheReferenceTree) {
  const auto plan = test_floor(GetParam());
  const std::uint64_t seed = derive_seed({std::string_view("map walk"), std::string_view(GetParam())});
  expect_same_maps(*plan, OccupancyMapOptions{}, seed);
  // A map much smaller than the floor: many beams leave the dense layer (the hash-set path).
  OccupancyMapOptions small;
  small.map_size = 40;
  expect_same_maps(*plan, small, seed + 1);
  // Coarser and finer voxels.
  OccupancyMapOptions coarse;
  coarse.resolution = 0.25;
  expect_same_maps(*plan, coarse, seed + 2);
  OccupancyMapOptions fine;
  fine.resolution = 0.0625;
  expect_same_maps(*plan, fine, seed + 3);
}

INSTANTIATE_TEST_SUITE_P(TestFloors, FastPathsOnFloor, ::testing::Values("P", "Q", "R", "S", "T", "U"));

}  // namespace
}  // namespace wdt
