// Bindings of the simulator (wdt/sim): floor plans, wireless fields, tasks and the vector
// environment. Thin: arrays are numpy views over the environment's own buffers (no copies), the
// GIL is released while C++ steps, wdt::Error surfaces as wdt.WdtError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <optional>

#include "python/registry.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/rf/field_builder.hpp"
#include "wdt/eval/runner.hpp"
#include "wdt/sim/episode_image.hpp"
#include "wdt/sim/local_map.hpp"
#include "wdt/sim/observation.hpp"
#include "wdt/sim/sensors.hpp"
#include "wdt/sim/task.hpp"
#include "wdt/sim/vec_env.hpp"

namespace py = pybind11;

namespace {

/// A float/int view over env-owned memory; `owner` keeps the environment alive.
template <typename T>
py::array view(T* data, std::vector<py::ssize_t> shape, py::handle owner) {
  std::vector<py::ssize_t> strides(shape.size());
  py::ssize_t s = sizeof(T);
  for (std::size_t i = shape.size(); i-- > 0;) {
    strides[i] = s;
    s *= shape[i];
  }
  return py::array_t<T>(shape, strides, data, owner);
}

/// The view of observation group `name` of a VecEnv: [N, size], or [N] for a one-feature group
/// (`final`: the rows as the last finished episodes left them).
py::array obs_view(py::object self, const std::string& name, bool final = false) {
  auto& e = self.cast<wdt::VecEnv&>();
  for (std::size_t g = 0; g < wdt::kObsGroups.size(); ++g) {
    const wdt::ObsGroupSpec& spec = wdt::kObsGroups[g];
    if (spec.name != name) continue;
    const auto group = static_cast<wdt::ObsGroup>(g);
    float* data = final ? e.final_observation(group) : e.observation(group);
    if (spec.size == 1) return view(data, {e.num_envs()}, self);
    if (spec.channels > 0) return view(data, {e.num_envs(), spec.channels, spec.cells, spec.cells}, self);
    return view(data, {e.num_envs(), spec.size}, self);
  }
  throw wdt::Error("", "observation", "no group '" + name + "'");
}

}  // namespace

WDT_PY_PART(sim) {
  using wdt::Action; using wdt::CameraImage; using wdt::Error; using wdt::FloorPlan; using wdt::GridIndex;
  using wdt::GridSpec; using wdt::MotionNoise; using wdt::Pose2; using wdt::SimConfig; using wdt::Target;
  using wdt::TargetDetection; using wdt::Task; using wdt::ThreadPool; using wdt::TracerConfig;
  using wdt::TrajectoryLayer; using wdt::VecEnv; using wdt::WirelessField; using wdt::WirelessNoise;
  using wdt::kMaxPaths; using wdt::kRewardColumns; using wdt::kWirelessFeatures;

  py::class_<FloorPlan, std::shared_ptr<FloorPlan>>(m, "FloorPlan", "A loaded floor plan (mesh, scene, floor grid); immutable.")
      .def_property_readonly("name", [](const FloorPlan& p) { return p.spec.name; })
      .def_property_readonly("file", [](const FloorPlan& p) { return p.spec.file; })
      .def_property_readonly("start", [](const FloorPlan& p) {
        return py::make_tuple(p.spec.start.x, p.spec.start.y, p.spec.start.phi);
      }, "start pose (x m, y m, phi rad), world frame")
      .def_property_readonly("targets", [](const FloorPlan& p) {
        py::list out;
        for (const Target& t : p.spec.targets)
          out.append(py::make_tuple(t.id, t.position.x(), t.position.y(), std::string(wdt::category_name(t.category))));
        return out;
      }, "list of (id, x m, y m, category)")
      .def_property_readonly("grid_shape", [](const FloorPlan& p) {
        return py::make_tuple(p.grid.spec().height, p.grid.spec().width);
      })
      .def("free_grid", [](const FloorPlan& p) {
        const GridSpec& gs = p.grid.spec();
        py::array_t<std::uint8_t> a({gs.height, gs.width});
        auto r = a.mutable_unchecked<2>();
        for (int iy = 0; iy < gs.height; ++iy)
          for (int ix = 0; ix < gs.width; ++ix) r(iy, ix) = p.grid.free(GridIndex{ix, iy}) ? 1 : 0;
        return a;
      }, "uint8 [H, W] copy: 1 where the floor grid is free (row iy, column ix)")
      .def("geodesic", [](const FloorPlan& p, int target_index) {
        if (target_index < 0 || static_cast<std::size_t>(target_index) >= p.spec.targets.size())
          throw Error(p.spec.file.string(), "target_index", "out of range");
        const auto geo = wdt::make_task_geometry(p, target_index);
        const GridSpec& gs = p.grid.spec();
        py::array_t<float> a({gs.height, gs.width});
        auto r = a.mutable_unchecked<2>();
        for (int iy = 0; iy < gs.height; ++iy)
          for (int ix = 0; ix < gs.width; ++ix) r(iy, ix) = geo->geodesic.at(ix, iy);
        return a;
      }, py::arg("target_index"),
         "float32 [H, W]: the reward's geodesic distance (m) from each cell centre to the target's (0-based "
         "index) cell over free cells, 8-connected (wdt/sim/task.hpp); inf where unreachable or not free");

  m.def("load_map_spec", [](const std::filesystem::path& file) {
    const wdt::MapSpec spec = wdt::load_map_spec(file);
    py::list targets;
    for (const Target& t : spec.targets)
      targets.append(py::make_tuple(t.id, t.position.x(), t.position.y(), std::string(wdt::category_name(t.category))));
    py::dict d;
    d["name"] = spec.name;
    d["file"] = spec.file;
    d["split"] = spec.split;
    d["start"] = py::make_tuple(spec.start.x, spec.start.y, spec.start.phi);
    d["targets"] = targets;
    return d;
  }, py::arg("file"), "Parses and checks a map YAML without its mesh: dict name, file, split, start (x, y, phi), "
                      "targets = [(id, x m, y m, category)] in file order.");

  m.def("load_floor_plan", [](const std::filesystem::path& file) {
    return std::make_shared<FloorPlan>(wdt::load_floor_plan(file));
  }, py::arg("file"), py::call_guard<py::gil_scoped_release>(), "Loads a map YAML (mesh, scene, floor grid).");

  py::class_<WirelessField, std::shared_ptr<WirelessField>>(m, "WirelessField", "Traced channels per free cell for one Tx; immutable.")
      .def_property_readonly("tx", [](const WirelessField& f) { return py::make_tuple(f.tx().x(), f.tx().y(), f.tx().z()); })
      .def("link_state", [](const WirelessField& f) {
        const GridSpec& gs = f.spec();
        py::array_t<std::int8_t> a({gs.height, gs.width});
        auto r = a.mutable_unchecked<2>();
        for (int iy = 0; iy < gs.height; ++iy)
          for (int ix = 0; ix < gs.width; ++ix) {
            const GridIndex g{ix, iy};
            r(iy, ix) = !f.has(g) ? std::int8_t{-1}
                                  : (f.at(g).outage ? std::int8_t{3} : static_cast<std::int8_t>(f.at(g).link_state));
          }
        return a;
      }, "int8 [H, W] copy: 0 LOS, 1 1-NLOS, 2 2+-NLOS, 3 outage, -1 not traced")
      .def_property_readonly("grid", [](const WirelessField& f) {
        const GridSpec& gs = f.spec();
        return py::make_tuple(gs.origin.x(), gs.origin.y(), gs.cell, gs.width, gs.height);
      }, "(origin x m, origin y m, cell m, width, height): cell (ix, iy) is centred at origin + (i + 0.5) cell")
      .def("snr_ascent", [](const WirelessField& f) {
        const GridSpec& gs = f.spec();
        py::array_t<float> a({gs.height, gs.width});
        auto r = a.mutable_unchecked<2>();
        for (int iy = 0; iy < gs.height; ++iy)
          for (int ix = 0; ix < gs.width; ++ix) {
            const GridIndex g{ix, iy};
            r(iy, ix) = f.has(g) ? f.snr_ascent(g) : std::numeric_limits<float>::quiet_NaN();
          }
        return a;
      }, "float32 [H, W] copy: the SNR steepest-ascent direction nu_t (world azimuth, rad); NaN where none or not traced")
      .def("with_blurred_ascent", [](const WirelessField& f, double sigma_m) {
        auto copy = std::make_shared<WirelessField>(f);
        wdt::compute_blurred_snr_ascent(*copy, sigma_m);
        return copy;
      }, py::arg("sigma_m"),
         "A copy whose SNR ascent nu_t (snr_ascent, and so the reward's ascent_error) is the gradient of the "
         "total SNR blurred at sigma_m m (wdt/rf/field_builder.hpp compute_blurred_snr_ascent)")
      .def("channel", [](const WirelessField& f, int ix, int iy) {
        const GridIndex g{ix, iy};
        if (!f.has(g)) throw Error("", "cell", "(" + std::to_string(ix) + ", " + std::to_string(iy) + ") is not traced");
        const wdt::Channel& ch = f.at(g);
        py::list paths;
        for (int i = 0; i < std::min<int>(ch.n_paths, kMaxPaths); ++i) {
          const wdt::Path& q = ch.paths[static_cast<std::size_t>(i)];
          py::dict pd;
          pd["snr_db"] = q.snr_db;
          pd["aoa"] = q.aoa;
          pd["aod"] = q.aod;
          pd["delay_s"] = q.delay_s;
          pd["length_m"] = q.length_m;
          pd["interactions"] = static_cast<int>(q.interactions);
          pd["reflections"] = static_cast<int>(q.reflections);
          pd["transmissions"] = static_cast<int>(q.transmissions);
          pd["diffractions"] = static_cast<int>(q.diffractions);
          py::list seq;
          static constexpr const char* kNames[] = {"reflection", "diffraction", "transmission"};
          for (int k = 0; k < q.interactions && k < 8; ++k) seq.append(kNames[static_cast<int>(q.kind(k))]);
          pd["sequence"] = seq;
          paths.append(pd);
        }
        py::dict d;
        d["paths"] = paths;
        d["link_state"] = static_cast<int>(ch.link_state);
        d["outage"] = ch.outage;
        d["total_snr_db"] = ch.total_snr_db;
        d["n_detected"] = static_cast<int>(ch.n_detected);
        return d;
      }, py::arg("ix"), py::arg("iy"),
         "Channel of a traced cell: dict paths = [dict(snr_db, aoa, aod (world rad), delay_s, length_m, "
         "interactions, reflections, transmissions, diffractions, sequence=[kind from the Tx ...])] strongest "
         "first, link_state, outage, total_snr_db, n_detected (all detected paths)");

  // The cache folder is optional (None: no cache). A default of path() would reach Python as
  // PosixPath('.') and come back as ".", caching into the working directory.
  m.def("load_or_trace_field", [](const FloorPlan& plan, int target_index,
                                  const std::optional<std::filesystem::path>& cache_dir, int rays, int max_depth, bool diffraction, std::size_t threads) {
    if (target_index < 0 || static_cast<std::size_t>(target_index) >= plan.spec.targets.size())
      throw Error(plan.spec.file.string(), "target_index", "out of range");
    TracerConfig cfg;
    cfg.rays = rays;
    cfg.max_depth = max_depth;
    cfg.diffraction = diffraction;
    cfg.validate();
    ThreadPool pool(threads);
    return std::make_shared<WirelessField>(wdt::load_or_trace_field(
        plan, plan.spec.targets[static_cast<std::size_t>(target_index)].position, cfg,
        cache_dir.value_or(std::filesystem::path()), pool));
  }, py::arg("plan"), py::arg("target_index"), py::arg("cache_dir") = py::none(),
     py::arg("rays") = TracerConfig{}.rays, py::arg("max_depth") = TracerConfig{}.max_depth,
     py::arg("diffraction") = TracerConfig{}.diffraction, py::arg("threads") = 0,
     py::call_guard<py::gil_scoped_release>(),
     "The field of a plan's target (0-based index): from the cache folder when valid, else traced "
     "(cache_dir None: traced, nothing written).");

  py::class_<MotionNoise>(m, "MotionNoise", "Gaussian sigmas of one action: forward m, lateral m, heading rad.")
      .def(py::init<>())
      .def(py::init([](double f, double l, double h) { return MotionNoise{f, l, h}; }), py::arg("forward"), py::arg("lateral"), py::arg("heading"))
      .def_readwrite("forward", &MotionNoise::forward)
      .def_readwrite("lateral", &MotionNoise::lateral)
      .def_readwrite("heading", &MotionNoise::heading);
  py::class_<WirelessNoise>(m, "WirelessNoise", "Sigmas of the wireless measurement: snr_db dB, angle_los / angle_nlos rad.")
      .def(py::init<>())
      .def_readwrite("snr_db", &WirelessNoise::snr_db)
      .def_readwrite("angle_los", &WirelessNoise::angle_los)
      .def_readwrite("angle_nlos", &WirelessNoise::angle_nlos);
  m.def("observe_wireless", [](const WirelessField& field, double x, double y, double phi, const WirelessNoise& noise,
                               std::uint64_t seed, int count) {
    if (count < 1) throw Error("", "count", "must be >= 1");
    py::array_t<float> feat({count, kWirelessFeatures});
    py::array_t<float> mask({count, kMaxPaths});
    py::array_t<float> total(std::vector<py::ssize_t>{count});
    float* fp = feat.mutable_data();
    float* mp = mask.mutable_data();
    float* tp = total.mutable_data();
    {
      py::gil_scoped_release release;
      wdt::Rng rng(seed);
      const Pose2 pose{x, y, phi};
      for (int i = 0; i < count; ++i) {
        const wdt::WirelessObservation o = wdt::observe_wireless(field, pose, noise, rng);
        const auto k = static_cast<std::size_t>(i);
        std::copy(o.features.begin(), o.features.end(), fp + k * kWirelessFeatures);
        std::copy(o.mask.begin(), o.mask.end(), mp + k * kMaxPaths);
        tp[k] = o.total_snr_db;
      }
    }
    return py::make_tuple(feat, mask, total);
  }, py::arg("field"), py::arg("x"), py::arg("y"), py::arg("phi"), py::arg("noise") = WirelessNoise{},
     py::arg("seed") = 0, py::arg("count") = 1,
     "count draws of the simulator's wireless measurement (wdt/sim/sensors.hpp) at the true pose (x m, y m, phi "
     "rad, world), one Rng(seed) in sequence: (features float32 [count, 15], mask [count, 5], total_snr [count]).");

  py::class_<SimConfig>(m, "SimConfig", "Simulator settings (wdt/sim/config.hpp); defaults in docs/simulator.md.")
      .def(py::init<>())
      .def_readwrite("actuation", &SimConfig::actuation)
      .def_readwrite("odometry", &SimConfig::odometry)
      .def_readwrite("wireless", &SimConfig::wireless)
      .def_property("forward_step", [](const SimConfig& c) { return c.steps.forward; }, [](SimConfig& c, double v) { c.steps.forward = v; },
                    "m per forward action (the fewest-actions count uses the same)")
      .def_property("turn_step", [](const SimConfig& c) { return c.steps.turn; }, [](SimConfig& c, double v) { c.steps.turn = v; },
                    "rad per turn; must divide 360 deg into whole headings")
      .def_readwrite("mapping", &SimConfig::mapping)
      .def_readwrite("localize", &SimConfig::localize,
                     "pose estimate by scan matching each depth fan (mapping on); False: dead reckoning")
      .def_property("map_size", [](const SimConfig& c) { return c.map.map_size; }, [](SimConfig& c, int v) { c.map.map_size = v; })
      .def_readwrite("success_radius", &SimConfig::success_radius)
      .def_readwrite("horizon", &SimConfig::horizon)
      .def_readwrite("subgoal_distance", &SimConfig::subgoal_distance)
      .def_readwrite("decision_max_primitives", &SimConfig::decision_max_primitives)
      .def_readwrite("subgoal_detour_ratio", &SimConfig::subgoal_detour_ratio)
      .def_readwrite("subgoal_lax_retry", &SimConfig::subgoal_lax_retry,
                     "decision step: a heading the inflation blocks is chosen and walked again without it")
      .def("validate", &SimConfig::validate);

  py::class_<Task>(m, "Task", "A (plan, field, target index) episode definition.")
      .def(py::init([](std::shared_ptr<FloorPlan> plan, std::shared_ptr<WirelessField> field, int target_index, std::uint64_t seed) {
        Task t{std::move(plan), std::move(field), target_index, seed};
        t.validate();
        return t;
      }), py::arg("plan"), py::arg("field"), py::arg("target_index"), py::arg("seed") = 0)
      .def_readonly("target_index", &Task::target_index);

  // The observation / reward contract of wdt/sim/observation.hpp: Python builds every index from
  // these (no literal offsets on the Python side).
  py::list cols;
  py::dict ing;
  for (int c = 0; c < kRewardColumns; ++c) {
    const std::string name(wdt::kRewardColumnNames[static_cast<std::size_t>(c)]);
    cols.append(name);
    ing[py::str(name)] = c;
  }
  m.attr("REWARD_COLUMNS") = cols;
  m.attr("ING") = ing;
  py::dict groups;
  for (const wdt::ObsGroupSpec& g : wdt::kObsGroups) groups[py::str(std::string(g.name))] = g.size;
  m.attr("OBS_GROUPS") = groups;
  py::dict shapes;
  for (const wdt::ObsGroupSpec& g : wdt::kObsGroups)
    shapes[py::str(std::string(g.name))] =
        g.channels > 0 ? py::make_tuple(g.channels, g.cells, g.cells) : py::make_tuple(g.size);
  m.attr("OBS_SHAPES") = shapes;
  m.attr("REQUIRED_OBS_GROUPS") = wdt::kRequiredObsGroups;
  m.attr("LOCAL_MAP_CELLS") = wdt::kLocalMapCells;
  m.attr("LOCAL_MAP_CELL") = wdt::kLocalMapCell;
  m.def("local_map", [](const py::array_t<float, py::array::c_style | py::array::forcecast>& map, double origin_x,
                        double origin_y, double cell, double x, double y, double phi) {
    if (map.ndim() != 3 || map.shape(0) != 2) throw Error("", "map", "expected float32 [2, H, W]");
    if (!(cell > 0)) throw Error("", "cell", "must be > 0");
    GridSpec spec;
    spec.origin = wdt::Vec2(origin_x, origin_y);
    spec.cell = cell;
    spec.height = static_cast<int>(map.shape(1));
    spec.width = static_cast<int>(map.shape(2));
    const wdt::MapView mv = wdt::MapView::from_buffer(spec, map.data());
    py::array_t<float> out({wdt::kLocalMapChannels, wdt::kLocalMapCells, wdt::kLocalMapCells});
    wdt::write_local_map(&mv, Pose2{x, y, phi}, out.mutable_data());
    return out;
  }, py::arg("map"), py::arg("origin_x"), py::arg("origin_y"), py::arg("cell"), py::arg("x"), py::arg("y"),
     py::arg("phi"),
     "The policy's local_map crop (wdt/sim/local_map.hpp) of a projected map float32 [2, H, W] (channel 0 "
     "obstacle probability, 1 explored; cell (ix, iy) at origin + cell * (ix, iy)) at the pose (x, y, phi) "
     "of that map's frame: float32 [2, 32, 32], occupied / known free.");
  m.def("world_seed", &wdt::world_seed, py::arg("map"), py::arg("target_id"), py::arg("seed"),
        "The benchmark's world seed of (map name, target id, seed) (wdt/eval/runner.hpp): the Task seed wdt_bench "
        "gives that episode; VecEnv.reset_env takes it.");
  py::dict layout;
  for (const wdt::ObsField& f : wdt::kObsFields)
    layout[py::str(std::string(f.name))] = py::make_tuple(std::string(wdt::obs_group(f.group).name),
                                                         py::slice(f.offset, f.offset + f.size, 1));
  m.attr("OBS_LAYOUT") = layout;
  py::dict units;
  for (const wdt::ObsField& f : wdt::kObsFields) units[py::str(std::string(f.name))] = std::string(f.unit);
  m.attr("OBS_UNITS") = units;
  m.attr("NO_ACTION") = wdt::obs::kNoAction;
  m.attr("WIRELESS_FEATURES") = kWirelessFeatures;
  m.attr("FORWARD_STEP") = wdt::ActionSteps{}.forward;
  m.attr("TURN_STEP") = wdt::ActionSteps{}.turn;
  m.def("heading_of_bin", [](const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& k, int bins) {
    py::array_t<float> out(std::vector<py::ssize_t>(k.shape(), k.shape() + k.ndim()));
    const std::int64_t* kp = k.data();
    float* op = out.mutable_data();
    for (py::ssize_t i = 0; i < k.size(); ++i) {
      if (kp[i] < 0 || kp[i] >= bins) throw Error("", "heading bin", std::to_string(kp[i]) + " is outside 0.." + std::to_string(bins - 1));
      op[i] = wdt::heading_of_bin(static_cast<int>(kp[i]), bins);
    }
    return out;
  }, py::arg("k"), py::arg("bins"),
     "float32 heading (rad, relative to the estimated heading, in (-pi, pi]) of decision bins k of `bins` "
     "(wdt/sim/observation.hpp heading_of_bin: the learned navigator's mapping); same shape as k.");

  py::class_<VecEnv>(m, "VecEnv",
                     "N worlds stepped together (wdt/sim/vec_env.hpp). Array properties are views over the "
                     "environment's buffers: they change in place on reset/step (copy to keep).")
      .def(py::init([](std::vector<Task> tasks, int num_envs, const SimConfig& config, std::uint64_t seed, std::size_t threads) {
        return std::make_unique<VecEnv>(std::move(tasks), num_envs, config, seed, threads);
      }), py::arg("tasks"), py::arg("num_envs"), py::arg("config") = SimConfig{}, py::arg("seed") = 0, py::arg("threads") = 1)
      .def("reset", py::overload_cast<>(&VecEnv::reset), py::call_guard<py::gil_scoped_release>(),
           "Restarts every env at episode counter 0 (same seed: same episodes).")
      .def("reset", py::overload_cast<std::uint64_t>(&VecEnv::reset), py::arg("seed"), py::call_guard<py::gil_scoped_release>(),
           "Restarts every env at episode counter 0 with another seed.")
      .def("reset_env", &VecEnv::reset_env, py::arg("env"), py::arg("task_index"), py::arg("episode_seed"),
           py::call_guard<py::gil_scoped_release>(),
           "Restarts env i alone on tasks[task_index] with this episode seed (e.g. wdt.world_seed(...), the "
           "benchmark's episode); the others keep running.")
      .def("set_random_starts", &VecEnv::set_random_starts, py::arg("min_geodesic_m"),
           "0 (default): episodes start at the plan's start. > 0: each episode started from now on starts at a "
           "free cell drawn uniformly among those at least this geodesic distance (m) from the target, facing a "
           "turn-step heading drawn uniformly (wdt/sim/vec_env.hpp). Applies from the next episode start.")
      .def_property_readonly("random_starts", &VecEnv::random_starts)
      .def("step", [](VecEnv& e, const py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>& a) {
        if (a.size() != e.num_envs()) throw Error("", "actions", "expected " + std::to_string(e.num_envs()) + " actions, got " + std::to_string(a.size()));
        const std::int32_t* p = a.data();
        py::gil_scoped_release release;
        e.step(p);
      }, py::arg("actions"), "One primitive per env: int32 [N] of 0 F, 1 L, 2 R.")
      .def("step_heading", [](VecEnv& e, const py::array_t<float, py::array::c_style | py::array::forcecast>& h) {
        if (h.size() != e.num_envs()) throw Error("", "headings", "expected " + std::to_string(e.num_envs()) + " headings, got " + std::to_string(h.size()));
        const float* p = h.data();
        py::gil_scoped_release release;
        e.step_heading(p);
      }, py::arg("headings"), "One decision step per env: float32 [N] headings (rad) relative to the estimated heading.")
      .def_property_readonly("num_envs", &VecEnv::num_envs)
      .def_property_readonly("map_size", &VecEnv::map_size)
      .def("observation", [](py::object self, const std::string& name) { return obs_view(self, name); }, py::arg("group"),
           "View of an observation group (wdt.OBS_GROUPS): float32 [N, size] ([N] for a one-feature group).")
      .def("final_observation", [](py::object self, const std::string& name) { return obs_view(self, name, true); },
           py::arg("group"),
           "View of an observation group as the episodes that ended in the last step left it (rows where done).")
      .def_property_readonly("wireless", [](py::object self) { return obs_view(self, "wireless"); })
      .def_property_readonly("mask", [](py::object self) { return obs_view(self, "mask"); })
      .def_property_readonly("total_snr", [](py::object self) { return obs_view(self, "total_snr"); })
      .def_property_readonly("pose", [](py::object self) { return obs_view(self, "pose"); })
      .def_property_readonly("prev", [](py::object self) { return obs_view(self, "prev"); })
      .def_property_readonly("local_map", [](py::object self) { return obs_view(self, "local_map"); })
      .def_property_readonly("bearings", [](py::object self) { return obs_view(self, "bearings"); })
      .def_property_readonly("map", [](py::object self) { auto& e = self.cast<VecEnv&>(); return view(e.map(), {e.num_envs(), 2, e.map_size(), e.map_size()}, self); })
      .def_property_readonly("reward", [](py::object self) { auto& e = self.cast<VecEnv&>(); return view(e.reward(), {e.num_envs(), static_cast<py::ssize_t>(kRewardColumns)}, self); })
      .def_property_readonly("done", [](py::object self) { auto& e = self.cast<VecEnv&>(); return view(e.done(), {e.num_envs()}, self); })
      .def_property_readonly("truncated", [](py::object self) { auto& e = self.cast<VecEnv&>(); return view(e.truncated(), {e.num_envs()}, self); })
      .def_property_readonly("episode_steps", [](py::object self) { auto& e = self.cast<VecEnv&>(); return view(e.episode_steps(), {e.num_envs()}, self); })
      .def_property_readonly("episode_success", [](py::object self) { auto& e = self.cast<VecEnv&>(); return view(e.episode_success(), {e.num_envs()}, self); })
      .def_property_readonly("task_index", [](py::object self) { auto& e = self.cast<VecEnv&>(); return view(e.task_index(), {e.num_envs()}, self); })
      .def_property_readonly("episode_index", [](py::object self) { auto& e = self.cast<VecEnv&>(); return view(e.episode_index(), {e.num_envs()}, self); })
      .def("true_pose", [](const VecEnv& e, int i) {
        if (i < 0 || i >= e.num_envs()) throw Error("", "env", "index out of range");
        const Pose2& p = e.world(i).true_pose();
        return py::make_tuple(p.x, p.y, p.phi);
      }, py::arg("env"), "True pose (x, y, phi) of env i, world frame (privileged; for evaluation).")
      .def("map_origin", [](const VecEnv& e, int i) {
        if (i < 0 || i >= e.num_envs()) throw Error("", "env", "index out of range");
        const wdt::OccupancyMap* om = e.world(i).occupancy_map();
        if (om == nullptr) throw Error("", "map_origin", "mapping is off");
        return py::make_tuple(om->spec().origin.x(), om->spec().origin.y(), om->spec().cell);
      }, py::arg("env"), "(origin x m, origin y m, cell m) of env i's projected map, odometry frame (mapping on).")
      .def("estimated_pose", [](const VecEnv& e, int i) {
        if (i < 0 || i >= e.num_envs()) throw Error("", "env", "index out of range");
        const Pose2& p = e.world(i).estimated_pose();
        return py::make_tuple(p.x, p.y, p.phi);
      }, py::arg("env"), "Odometry pose (x, y, phi) of env i.")
      .def("camera", [](const VecEnv& e, int i) {
        if (i < 0 || i >= e.num_envs()) throw Error("", "env", "index out of range");
        CameraImage img;
        std::optional<TargetDetection> d;
        {
          py::gil_scoped_release release;
          d = e.world(i).detect(img);
        }
        py::array_t<std::uint8_t> rgb({img.height, img.width, 3});
        std::copy(img.rgb.begin(), img.rgb.end(), rgb.mutable_data());
        py::object det = py::none();
        if (d) det = py::make_tuple(d->bearing, d->range, d->pixels);
        return py::make_tuple(rgb, det);
      }, py::arg("env"), "Renders env i's camera: (uint8 [H, W, 3] RGB copy, (bearing rad, range m, pixels) or None).");

  m.def("write_episode_image", [](const std::filesystem::path& file, const FloorPlan& plan, const WirelessField* field,
                                  int target_index, const std::vector<std::tuple<py::array_t<double>, std::tuple<int, int, int>, std::string>>& layers) {
    if (target_index < 0 || static_cast<std::size_t>(target_index) >= plan.spec.targets.size())
      throw Error(plan.spec.file.string(), "target_index", "out of range");
    std::vector<TrajectoryLayer> ls;
    for (const auto& [poses, colour, label] : layers) {
      if (poses.ndim() != 2 || poses.shape(1) < 2) throw Error(file.string(), "layers", "poses must be [T, 2 or 3]");
      TrajectoryLayer l;
      auto r = poses.unchecked<2>();
      for (py::ssize_t i = 0; i < poses.shape(0); ++i) l.poses.push_back(Pose2{r(i, 0), r(i, 1), poses.shape(1) > 2 ? r(i, 2) : 0.0});
      l.colour = {static_cast<std::uint8_t>(std::get<0>(colour)), static_cast<std::uint8_t>(std::get<1>(colour)),
                  static_cast<std::uint8_t>(std::get<2>(colour))};
      l.label = label;
      ls.push_back(std::move(l));
    }
    wdt::write_episode_image(file, plan.grid, field, plan.spec.start,
                        plan.spec.targets[static_cast<std::size_t>(target_index)].position, ls);
  }, py::arg("file"), py::arg("plan"), py::arg("field"), py::arg("target_index"), py::arg("layers"),
     "Writes the top-down PNG: floor grid, link states, layers = [(poses [T,3] world m/rad, (r,g,b), label)].");
}
