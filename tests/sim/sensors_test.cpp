// Sensors in the scene tests' room: depth fan in closed form, camera detection / occlusion, the
// robot's 2-channel map against the floor grid, and the episode image.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sim/sim_test_util.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/sim/episode_image.hpp"
#include "wdt/sim/world.hpp"

namespace wdt {
namespace {

TEST(DepthScanTest, FacingTheWestWallGivesOneOverCosine) {
  auto plan = test::room_plan();
  DepthConfig cfg;
  DepthScan scan;
  cast_depth_scan(plan->scene, Pose2{1.0, 1.5, kPi}, 0.0, cfg, scan);
  ASSERT_EQ(scan.size(), 64u);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double a = -0.25 * kPi + 0.5 * kPi * static_cast<double>(i) / 63.0;
    EXPECT_NEAR(scan.angles[i], a, 1e-12);
    ASSERT_EQ(scan.hit[i], 1) << i;
    // Wall face at x = 0, every beam within +-45 deg meets it inside y in [0.5, 2.5].
    EXPECT_NEAR(scan.ranges[i], 1.0 / std::cos(a), 1e-4) << i;
  }
  // Facing east from (3.9, 1.5) at range 0.1 m: hits; a 0.05 m range sees nothing.
  cfg.beams = 1;
  cfg.max_range = 0.05;
  cast_depth_scan(plan->scene, Pose2{3.9, 1.5, 0.0}, 0.0, cfg, scan);
  EXPECT_EQ(scan.hit[0], 0);
  EXPECT_EQ(scan.ranges[0], 0.05);
}

TEST(DepthScanTest, DefaultFanSeesTheLowestFurniture) {
  // The map generator's lowest furniture (benches, beds, coffee tables) is 0.5 m high, and the robot
  // (0.05-1.2 m) collides with it. The default fan must lie below its top: a fan at 0.5 m only
  // grazes the top face, and such a box never entered the map.
  TriangleMesh mesh;
  mesh.add_box(Vec3(-1, -1, -0.1), Vec3(5, 5, 0.0), Material::kConcrete);
  mesh.add_box(Vec3(2.0, 0.5, 0.0), Vec3(2.6, 3.5, 0.5), Material::kWoodShell);  // a 0.5 m bench
  const Scene scene(std::move(mesh));
  DepthConfig cfg;
  ASSERT_LT(cfg.height, 0.5);
  DepthScan scan;
  cast_depth_scan(scene, Pose2{1.0, 2.0, 0.0}, 0.0, cfg, scan);
  ASSERT_EQ(scan.size(), static_cast<std::size_t>(cfg.beams));
  for (std::size_t i = 0; i < scan.size(); ++i) {
    // Beams within +-45 deg of east meet the bench's west face x = 2 inside y in [1, 3].
    ASSERT_EQ(scan.hit[i], 1) << i;
    EXPECT_NEAR(scan.ranges[i], 1.0 / std::cos(scan.angles[i]), 1e-4) << i;
  }
}

class RoomCamera : public ::testing::Test {
 protected:
  void SetUp() override {
    plan = test::room_plan();
    field = test::make_field(*plan, [](const Vec2& p) { return test::los_channel(p, Vec2(3.4, 2.4)); });
  }
  std::optional<TargetDetection> detect_from(const Pose2& pose, const Vec2& target) {
    plan->spec.targets[0].position = target;
    plan->spec.start = pose;
    World w(test::noiseless());
    w.reset(test::make_task(plan, field));
    return w.detect(image);
  }
  std::shared_ptr<FloorPlan> plan;
  std::shared_ptr<WirelessField> field;
  CameraImage image;
};

TEST_F(RoomCamera, DetectsTheTargetAtItsBearingAndRange) {
  const auto d = detect_from(Pose2{0.6, 1.5, 0.0}, Vec2(3.4, 2.4));
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(image.width, 96);
  EXPECT_EQ(image.height, 72);
  // One pixel is 79/96 = 0.82 deg; the blob centroid is well within one pixel.
  EXPECT_NEAR(d->bearing, std::atan2(0.9, 2.8), deg2rad(1.0));
  EXPECT_NEAR(d->range, std::hypot(0.9, 2.8), 0.1);
  EXPECT_GT(d->pixels, 20);
  // Turned 20 deg left, the target moves 20 deg to the right in the image.
  const auto e = detect_from(Pose2{0.6, 1.5, deg2rad(20.0)}, Vec2(3.4, 2.4));
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->bearing, std::atan2(0.9, 2.8) - deg2rad(20.0), deg2rad(1.0));
}

TEST_F(RoomCamera, DetectionRenderFindsWhatTheFullRenderFinds) {
  // The navigators' look draws only the marker's columns and the middle row: over poses all over
  // the room (target in view, at the image's edge, behind the pillar, behind the robot, very
  // near), its detection equals the full image's bit for bit, and so does the middle row.
  int seen = 0, compared = 0;
  CameraImage fast;
  for (const Vec2& target : {Vec2(3.4, 2.4), Vec2(3.4, 1.5), Vec2(0.6, 2.4)}) {
    plan->spec.targets[0].position = target;
    for (double x = 0.45; x < 4.0; x += 0.35) {
      for (double y = 0.45; y < 2.6; y += 0.35) {
        for (int k = 0; k < 24; ++k) {
          plan->spec.start = Pose2{x, y, wrap_angle(k * deg2rad(15.0) + 0.01)};
          World w(test::noiseless());
          w.reset(test::make_task(plan, field));
          const auto full = w.detect(image);
          const auto quick = w.detect_fast(fast);
          ++compared;
          ASSERT_EQ(full.has_value(), quick.has_value()) << x << " " << y << " " << k;
          if (full) {
            ++seen;
            EXPECT_EQ(full->bearing, quick->bearing);
            EXPECT_EQ(full->range, quick->range);
            EXPECT_EQ(full->pixels, quick->pixels);
          }
          const int row = image.height / 2;
          for (int u = 0; u < image.width; ++u) {
            const auto i = static_cast<std::size_t>(row * image.width + u);
            ASSERT_EQ(image.range[i], fast.range[i]) << "column " << u;
          }
        }
      }
    }
  }
  EXPECT_GT(seen, compared / 8);  // the target was in view often enough to mean something
  EXPECT_LT(seen, compared);      // and out of view too
}

TEST_F(RoomCamera, NothingWhenOccludedOrOutOfView) {
  // Straight behind the pillar [1.75, 2.25] x [1.25, 1.75].
  EXPECT_FALSE(detect_from(Pose2{0.6, 1.5, 0.0}, Vec2(3.4, 1.5)).has_value());
  // Facing away.
  EXPECT_FALSE(detect_from(Pose2{0.6, 1.5, kPi}, Vec2(3.4, 2.4)).has_value());
  // The scene itself has no magenta: the rendered room without the marker in view is clean.
  int magenta = 0;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3)
    magenta += (image.rgb[i] > 100 && image.rgb[i + 1] < 60 && image.rgb[i + 2] > 100) ? 1 : 0;
  EXPECT_EQ(magenta, 0);
}

// The room's faces lie inside cells (box_room_plan), so the cell behind each hit surface is
// unambiguous. The map holds raw occupancy, the floor grid configuration space (inflated by the
// robot radius): with faces 0.07 m into a cell both mark exactly the cell containing the face.
TEST(RoomMapping, ScriptedWalkMapAgreesWithFloorGrid) {
  auto plan = test::box_room_plan();
  auto field = test::make_field(*plan, [](const Vec2& p) { return test::los_channel(p, Vec2(2.6, 0.4)); });
  SimConfig cfg = test::noiseless();
  cfg.mapping = true;
  cfg.horizon = 10000;
  World w(cfg);
  w.reset(test::make_task(plan, field));
  auto run = [&](Action a, int n) {
    for (int i = 0; i < n; ++i) {
      w.step(a);
      ASSERT_FALSE(w.collided());
    }
  };
  // Start (0.6, 0.6) facing north: spin, north to y 2.35, east to x 3.35, spin, south.
  run(Action::kLeft, 36);
  run(Action::kForward, 7);
  run(Action::kRight, 9);
  run(Action::kLeft, 36);
  run(Action::kForward, 11);
  run(Action::kLeft, 36);
  run(Action::kRight, 9);
  run(Action::kForward, 6);
  run(Action::kLeft, 36);
  ASSERT_FALSE(w.success());

  const OccupancyMap& map = *w.occupancy_map();
  const GridSpec& ms = map.spec();
  const int m = ms.width;
  const float* data = w.map_data();
  // The incremental projection kept by the world equals a full projection.
  std::vector<float> full(2 * static_cast<std::size_t>(m * m));
  map.project(full.data());
  for (std::size_t i = 0; i < full.size(); ++i) ASSERT_EQ(full[i], data[i]) << i;

  int explored = 0, agree = 0, explored_free_truth = 0;
  for (int iy = 0; iy < m; ++iy) {
    for (int ix = 0; ix < m; ++ix) {
      const std::size_t li = static_cast<std::size_t>(iy * m + ix);
      if (data[static_cast<std::size_t>(m * m) + li] < 0.5f) continue;
      ++explored;
      const Vec2 c = ms.center(GridIndex{ix, iy});
      const bool truth_obstacle = !plan->grid.free(c);
      const bool map_obstacle = data[li] > 0.5f;
      agree += truth_obstacle == map_obstacle ? 1 : 0;
      explored_free_truth += truth_obstacle ? 0 : 1;
    }
  }
  // The walk sees most of the room's free cells, and explored cells agree with the truth.
  EXPECT_GE(explored_free_truth, static_cast<int>(0.9 * static_cast<double>(plan->grid.free_count())));
  EXPECT_GE(agree, static_cast<int>(0.95 * explored)) << agree << " of " << explored;
}

TEST(EpisodeImage, DrawsStartTargetAndTrajectories) {
  auto plan = test::room_plan();
  auto field = test::make_field(*plan, [](const Vec2& p) { return test::los_channel(p, Vec2(3.4, 2.4)); });
  TrajectoryLayer a{{Pose2{0.6, 0.6, 0}, Pose2{0.6, 2.0, 0}, Pose2{3.0, 2.0, 0}}, {0, 160, 0}, "true", false};
  TrajectoryLayer b{{Pose2{0.6, 0.6, 0}, Pose2{0.7, 2.1, 0}}, {255, 128, 0}, "estimate", true};
  EpisodeImageOptions opt;
  int w = 0, h = 0;
  const auto img = render_episode_image(plan->grid, field.get(), plan->spec.start, Vec2(3.4, 2.4), {a, b}, opt, &w, &h);
  const GridSpec& gs = plan->grid.spec();
  EXPECT_EQ(w, gs.width * 8);
  EXPECT_GT(h, gs.height * 8);
  ASSERT_EQ(img.size(), static_cast<std::size_t>(w * h * 3));
  auto pix = [&](const Vec2& p) {
    const int x = static_cast<int>((p.x() - gs.origin.x()) / gs.cell * 8);
    const int y = static_cast<int>((gs.height - (p.y() - gs.origin.y()) / gs.cell) * 8);
    return &img[static_cast<std::size_t>((y * w + x) * 3)];
  };
  const std::uint8_t* t = pix(Vec2(3.4, 2.4));
  EXPECT_EQ(t[0], 230);
  EXPECT_EQ(t[1], 0);
  const std::uint8_t* mid = pix(Vec2(1.8, 2.0));  // on the true trajectory's second segment
  EXPECT_LT(mid[0], 60);
  EXPECT_GT(mid[1], 120);
  const std::uint8_t* los = pix(Vec2(3.0, 0.6));  // a free LOS cell, light green
  EXPECT_GT(los[1], los[0]);
  const auto file = std::filesystem::temp_directory_path() / "wdt_sim_episode_image_test.png";
  write_episode_image(file, plan->grid, field.get(), plan->spec.start, Vec2(3.4, 2.4), {a, b});
  const std::string png = read_file(file);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace wdt
