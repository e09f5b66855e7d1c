#include "wdt/eval/report.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"

namespace wdt {
namespace {

std::string f2(double v) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

const MethodMetrics* find(const std::vector<MethodMetrics>& m, const std::string& name) {
  for (const auto& x : m)
    if (x.method == name) return &x;
  return nullptr;
}

std::string header_row(const ReportInput& in, const std::string& first, int extra_cols = 0) {
  std::ostringstream o;
  o << "| " << first;
  for (int i = 0; i < extra_cols; ++i) o << " |";
  for (const auto& m : in.methods) o << " | " << m;
  o << " |\n|---";
  for (int i = 0; i < extra_cols; ++i) o << "|---";
  for (std::size_t i = 0; i < in.methods.size(); ++i) o << "|---:";
  o << "|\n";
  return o.str();
}

std::string preamble(const ReportInput& in, const std::string& title) {
  std::ostringstream o;
  o << "# " << title << "\n\n";
  if (!in.command.empty()) o << "Command: `" << in.command << "`\n\n";
  o << "Maps: ";
  for (std::size_t i = 0; i < in.maps.size(); ++i) o << (i ? ", " : "") << in.maps[i];
  o << "; seeds: " << in.seeds << ".";
  if (in.interrupted) o << " **Interrupted: the tables hold the episodes that finished.**";
  o << "\n\n";
  for (const auto& [m, why] : in.missing) o << "- `" << m << "` missing: " << why << "\n";
  if (!in.missing.empty()) o << "\n";
  return o.str();
}

}  // namespace

std::string table1_markdown(const ReportInput& in, const std::vector<MethodMetrics>& m) {
  std::ostringstream o;
  o << preamble(in, "Table I: success rates");
  o << "A method with several models (training seeds) shows the pooled rate +- the std across its models.\n\n";
  o << header_row(in, "Map", 1);
  auto row = [&](const std::string& map_label, const std::string& cat_label, auto get) {
    o << "| " << map_label << " | " << cat_label;
    for (const auto& name : in.methods) {
      const MethodMetrics* mm = find(m, name);
      if (!mm) {
        o << " | missing";
        continue;
      }
      const GroupMetrics* g = get(*mm);
      o << " | " << (g && g->episodes > 0 ? f2(g->success_rate) : "-");
      if (g && g->episodes > 0 && g->models > 1) o << " +- " << f2(g->success_std_models);
    }
    o << " |\n";
  };
  for (const auto& map : in.maps)
    for (int c = 0; c < kCategoryCount; ++c)
      row(map, category_label(c), [&](const MethodMetrics& mm) -> const GroupMetrics* {
        auto it = mm.by_map_category.find(map);
        return it == mm.by_map_category.end() ? nullptr : &it->second[static_cast<std::size_t>(c)];
      });
  for (int c = 0; c < kCategoryCount; ++c)
    row("all", category_label(c), [&](const MethodMetrics& mm) { return &mm.by_category[static_cast<std::size_t>(c)]; });
  row("all", "all", [&](const MethodMetrics& mm) { return &mm.overall; });
  return o.str();
}

std::string table2_markdown(const ReportInput& in, const std::vector<MethodMetrics>& m) {
  std::ostringstream o;
  o << preamble(in, "Table II: NPL (mean +- std over seeds) per category, all maps");
  o << "NPL = primitive actions taken / fewest primitive actions possible (docs/metrics.md); a failed\n"
       "episode counts the actions it took until the horizon. NPL(succ.) averages successful episodes only.\n"
       "A method with several models (training seeds): mean +- std over evaluation seeds / std over training seeds.\n\n";
  o << "| Method | LOS | 1-NLOS | 2+-NLOS | NPL(succ.) LOS | NPL(succ.) 1-NLOS | NPL(succ.) 2+-NLOS |\n";
  o << "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& name : in.methods) {
    const MethodMetrics* mm = find(m, name);
    o << "| " << name;
    if (!mm) {
      o << " | missing | missing | missing | | | |\n";
      continue;
    }
    for (const auto& g : mm->by_category)
      o << " | "
        << (g.episodes ? f2(g.npl_mean) + " +- " + f2(g.npl_std) + (g.models > 1 ? " / " + f2(g.npl_std_models) : "")
                       : "-");
    for (const auto& g : mm->by_category) o << " | " << (g.episodes ? f2(g.npl_success) : "-");
    o << " |\n";
  }
  return o.str();
}

std::string table4_markdown(const ReportInput& in, const std::vector<MethodMetrics>& m) {
  std::ostringstream o;
  o << preamble(in, "Table IV: NPL (mean +- std over seeds) / SPL per map and category");
  o << header_row(in, "Map", 1);
  for (const auto& map : in.maps)
    for (int c = 0; c < kCategoryCount; ++c) {
      o << "| " << map << " | " << category_label(c);
      for (const auto& name : in.methods) {
        const MethodMetrics* mm = find(m, name);
        if (!mm) {
          o << " | missing";
          continue;
        }
        auto it = mm->by_map_category.find(map);
        if (it == mm->by_map_category.end() || it->second[static_cast<std::size_t>(c)].episodes == 0) {
          o << " | -";
          continue;
        }
        const GroupMetrics& g = it->second[static_cast<std::size_t>(c)];
        o << " | " << f2(g.npl_mean) << " +- " << f2(g.npl_std) << " / " << f2(g.spl);
      }
      o << " |\n";
    }
  return o.str();
}

std::string table5_markdown(const ReportInput& in, const std::vector<PairedDifference>& d) {
  std::ostringstream o;
  o << preamble(in, "Table V: paired differences (method - reference), mean [95 % interval]");
  o << "Every method meets the same noise on one (map, target, seed), so episodes pair up; the interval\n"
       "is the Student t-interval of the mean difference over the pairs (docs/metrics.md). Success and SPL:\n"
       "positive is better for the method; NPL (all episodes, a failure counts its actions): negative is better.\n\n";
  if (d.empty()) {
    o << "No pair of methods to compare (needs pirl and wan, or the oracle and another method).\n";
    return o.str();
  }
  o << "| Method | Reference | Category | Pairs | Success | NPL | SPL |\n|---|---|---|---:|---:|---:|---:|\n";
  for (const PairedDifference& p : d) {
    o << "| " << p.method << " | " << p.reference << " | " << (p.category < 0 ? "all" : category_label(p.category))
      << " | " << p.pairs;
    for (int k = 0; k < kPairedMetricCount; ++k) {
      const auto ks = static_cast<std::size_t>(k);
      o << " | " << f2(p.mean[ks]);
      if (std::isfinite(p.lo[ks])) o << " [" << f2(p.lo[ks]) << ", " << f2(p.hi[ks]) << "]";
    }
    o << " |\n";
  }
  return o.str();
}

std::vector<std::string> anatomy_columns() {
  std::vector<std::string> c = {"forwards", "turns", "blocked_forwards", "decisions", "commands", "replans",
                                "mode_switches"};
  for (const char* m : kNavModeNames) c.push_back(std::string("actions_") + m);
  for (const char* l : {"share_los", "share_nlos1", "share_nlos2"}) c.emplace_back(l);
  return c;
}

std::vector<double> anatomy_values(const EpisodeRecord& r) {
  const EpisodeAnatomy& a = r.anatomy;
  std::vector<double> v = {double(a.forwards), double(a.turns),    double(a.blocked_forwards), double(a.decisions),
                           double(a.commands), double(a.replans), double(a.mode_switches)};
  for (int n : a.mode_actions) v.push_back(n);
  for (int n : a.link_actions) v.push_back(r.actions > 0 ? static_cast<double>(n) / r.actions : 0.0);
  return v;
}

std::string episodes_csv(const std::vector<EpisodeRecord>& records) {
  std::ostringstream o;
  o << "method,map,target,seed,category,success,actions,fewest_actions,npl,spl,collisions,final_distance_m";
  for (const std::string& c : anatomy_columns()) o << "," << c;
  o << ",model\n";  // last, so readers of the earlier columns are unaffected
  const std::size_t counts = anatomy_columns().size() - 3;  // the three shares come last
  for (const auto& r : records) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s,%s,%d,%d,%d,%d,%d,%d,%.6f,%.6f,%d,%.4f", r.key.method.c_str(),
                  r.key.map.c_str(), r.key.target_id, r.key.seed, r.category, r.success ? 1 : 0, r.actions,
                  r.fewest_actions, episode_npl(r), episode_spl(r), r.collisions, r.final_distance);
    o << buf;
    const std::vector<double> v = anatomy_values(r);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i < counts) std::snprintf(buf, sizeof buf, ",%d", static_cast<int>(v[i]));
      else std::snprintf(buf, sizeof buf, ",%.4f", v[i]);
      o << buf;
    }
    o << "," << r.key.model << "\n";
  }
  return o.str();
}

namespace {
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json group_json(const GroupMetrics& g) {
  return {{"episodes", g.episodes}, {"successes", g.successes}, {"success_rate", num(g.success_rate)},
          {"npl_mean", num(g.npl_mean)}, {"npl_std", num(g.npl_std)}, {"npl_success", num(g.npl_success)},
          {"spl", num(g.spl)}, {"models", g.models}, {"success_std_models", num(g.success_std_models)},
          {"npl_std_models", num(g.npl_std_models)}};
}

// Mean of every anatomy column over a method's episodes (per category and over all).
nlohmann::json anatomy_means(const std::vector<EpisodeRecord>& records, const std::string& method, int category) {
  const std::vector<std::string> cols = anatomy_columns();
  std::vector<double> sum(cols.size(), 0.0);
  int n = 0;
  for (const EpisodeRecord& r : records) {
    if (r.key.method != method || (category >= 0 && r.category != category)) continue;
    const std::vector<double> v = anatomy_values(r);
    for (std::size_t i = 0; i < v.size(); ++i) sum[i] += v[i];
    ++n;
  }
  nlohmann::json j = {{"episodes", n}};
  for (std::size_t i = 0; i < cols.size(); ++i) j[cols[i]] = n > 0 ? num(sum[i] / n) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json paired_json(const std::vector<PairedDifference>& d) {
  nlohmann::json out = nlohmann::json::array();
  for (const PairedDifference& p : d) {
    nlohmann::json j = {{"method", p.method}, {"reference", p.reference},
                        {"category", p.category < 0 ? "all" : category_label(p.category)}, {"pairs", p.pairs}};
    for (int k = 0; k < kPairedMetricCount; ++k) {
      const auto ks = static_cast<std::size_t>(k);
      j[kPairedMetricNames[ks]] = {{"mean", num(p.mean[ks])}, {"lo95", num(p.lo[ks])}, {"hi95", num(p.hi[ks])}};
    }
    out.push_back(std::move(j));
  }
  return out;
}

// {"columns": [...], "rows": [[...], ...]}, one compact row per line (indenting every value of
// thousands of rows would make the file several times larger).
std::string episodes_json(const std::vector<EpisodeRecord>& records) {
  nlohmann::json cols = {"method", "map", "target", "seed", "category", "success", "actions", "fewest_actions",
                         "npl", "spl", "collisions", "final_distance_m"};
  for (const std::string& c : anatomy_columns()) cols.push_back(c);
  std::string out = "{\"columns\": " + cols.dump() + ", \"rows\": [";
  for (std::size_t e = 0; e < records.size(); ++e) {
    const EpisodeRecord& r = records[e];
    nlohmann::json row = {r.key.method, r.key.map, r.key.target_id, r.key.seed, r.category, r.success ? 1 : 0,
                          r.actions, r.fewest_actions, num(episode_npl(r)), num(episode_spl(r)), r.collisions,
                          r.final_distance};
    const std::vector<double> v = anatomy_values(r);
    const std::size_t counts = v.size() - 3;
    for (std::size_t i = 0; i < v.size(); ++i) row.push_back(i < counts ? nlohmann::json(static_cast<int>(v[i])) : num(v[i]));
    out += (e ? ",\n    " : "\n    ") + row.dump();
  }
  return out + "]}";
}
}  // namespace

std::string results_json(const ReportInput& in, const std::vector<MethodMetrics>& m) {
  nlohmann::json j;
  j["command"] = in.command;
  j["maps"] = in.maps;
  j["seeds"] = in.seeds;
  j["interrupted"] = in.interrupted;
  j["missing"] = in.missing;
  j["methods"] = nlohmann::json::object();
  for (const auto& mm : m) {
    nlohmann::json jm;
    jm["overall"] = group_json(mm.overall);
    for (int c = 0; c < kCategoryCount; ++c) jm["by_category"][category_label(c)] = group_json(mm.by_category[static_cast<std::size_t>(c)]);
    for (const auto& [map, arr] : mm.by_map_category)
      for (int c = 0; c < kCategoryCount; ++c) jm["by_map"][map][category_label(c)] = group_json(arr[static_cast<std::size_t>(c)]);
    jm["anatomy"]["all"] = anatomy_means(in.records, mm.method, -1);
    for (int c = 0; c < kCategoryCount; ++c) jm["anatomy"][category_label(c)] = anatomy_means(in.records, mm.method, c);
    j["methods"][mm.method] = jm;
  }
  j["paired_differences"] = paired_json(paired_differences(in.records, default_pairs(in.methods)));
  std::string text = j.dump(2);  // ends with "\n}": continue the object
  text.resize(text.size() - 2);
  return text + ",\n  \"episodes\": " + episodes_json(in.records) + "\n}\n";
}

void write_fig5_png(const std::filesystem::path& file, const ReportInput& in, const std::vector<MethodMetrics>& m) {
  const int panel_w = 560, h = 380, left = 60, top = 40, bottom = 70;
  cv::Mat img(h, 2 * panel_w, CV_8UC3, cv::Scalar(255, 255, 255));
  static const cv::Scalar kColours[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214},
                                        {189, 103, 148}, {75, 86, 140}, {194, 119, 227}, {127, 127, 127}};
  std::vector<const MethodMetrics*> present;
  for (const auto& name : in.methods)
    if (const MethodMetrics* mm = find(m, name)) present.push_back(mm);
  for (int panel = 0; panel < 2; ++panel) {
    const int x0 = panel * panel_w;
    double vmax = panel == 0 ? 1.0 : 1.0;
    for (const auto* mm : present)
      for (const auto& g : mm->by_category)
        if (panel == 0 && g.episodes && std::isfinite(g.npl_mean)) vmax = std::max(vmax, g.npl_mean + g.npl_std);
    vmax *= 1.1;
    const int plot_h = h - top - bottom, plot_w = panel_w - left - 20;
    cv::line(img, {x0 + left, top}, {x0 + left, top + plot_h}, cv::Scalar(0, 0, 0), 1);
    cv::line(img, {x0 + left, top + plot_h}, {x0 + left + plot_w, top + plot_h}, cv::Scalar(0, 0, 0), 1);
    cv::putText(img, panel == 0 ? "NPL (lower is better)" : "SPL (higher is better)", {x0 + left, 25},
                cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    for (int t = 0; t <= 4; ++t) {
      const double v = vmax * t / 4.0;
      const int y = top + plot_h - static_cast<int>(plot_h * t / 4.0);
      cv::line(img, {x0 + left - 4, y}, {x0 + left, y}, cv::Scalar(0, 0, 0), 1);
      cv::putText(img, f2(v), {x0 + 8, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
    const int group_w = plot_w / kCategoryCount;
    const int n = std::max<int>(1, static_cast<int>(present.size()));
    const int bar_w = std::max(4, (group_w - 20) / n);
    for (int c = 0; c < kCategoryCount; ++c) {
      const int gx = x0 + left + c * group_w + 10;
      cv::putText(img, category_label(c), {gx + group_w / 2 - 30, top + plot_h + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
      for (int i = 0; i < static_cast<int>(present.size()); ++i) {
        const GroupMetrics& g = present[static_cast<std::size_t>(i)]->by_category[static_cast<std::size_t>(c)];
        if (g.episodes == 0) continue;
        const double v = panel == 0 ? g.npl_mean : g.spl;
        if (!std::isfinite(v)) continue;
        const int bh = static_cast<int>(plot_h * std::min(1.0, v / vmax));
        const int bx = gx + i * bar_w;
        cv::rectangle(img, {bx, top + plot_h - bh}, {bx + bar_w - 2, top + plot_h}, kColours[i % 8], cv::FILLED);
        if (panel == 0 && g.npl_std > 0) {
          const int cx = bx + bar_w / 2;
          const int y1 = top + plot_h - static_cast<int>(plot_h * std::min(1.0, (v + g.npl_std) / vmax));
          const int y2 = top + plot_h - static_cast<int>(plot_h * std::max(0.0, (v - g.npl_std) / vmax));
          cv::line(img, {cx, y1}, {cx, y2}, cv::Scalar(0, 0, 0), 1);
        }
      }
    }
    // Legend.
    for (int i = 0; i < static_cast<int>(present.size()); ++i) {
      const int lx = x0 + left + (i % 4) * 120, ly = h - 30 + (i / 4) * 16;
      cv::rectangle(img, {lx, ly - 9}, {lx + 12, ly + 1}, kColours[i % 8], cv::FILLED);
      cv::putText(img, present[static_cast<std::size_t>(i)]->method, {lx + 16, ly}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
  }
  std::vector<uchar> png;
  if (!cv::imencode(".png", img, png)) throw Error(file.string(), "", "cannot encode PNG");
  write_file_atomic(file, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

std::vector<MethodMetrics> write_reports(const std::filesystem::path& dir, const ReportInput& in) {
  const auto m = compute_metrics(in.records);
  write_file_atomic(dir / "table1.md", table1_markdown(in, m));
  write_file_atomic(dir / "table2.md", table2_markdown(in, m));
  write_file_atomic(dir / "table4.md", table4_markdown(in, m));
  write_file_atomic(dir / "table5.md", table5_markdown(in, paired_differences(in.records, default_pairs(in.methods))));
  write_file_atomic(dir / "episodes.csv", episodes_csv(in.records));
  write_file_atomic(dir / "results.json", results_json(in, m));
  write_fig5_png(dir / "fig5.png", in, m);
  return m;
}

}  // namespace wdt
