// Top-down picture of a generated map (OpenCV stays in this file).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "wdt/core/error.hpp"
#include "wdt/mapgen/map_writer.hpp"

namespace wdt {
namespace {

constexpr int kPxPerM = 40;
constexpr int kMargin = 40;   // px around the building
constexpr int kTitle = 34;    // px band for the title
constexpr int kLegend = 52;   // px band for the legend: materials, then start / targets

cv::Scalar colour(Material m) {  // BGR
  switch (m) {
    case Material::kConcrete: return {110, 110, 110};
    case Material::kBrick: return {50, 70, 170};
    case Material::kPlasterboard: return {150, 175, 190};
    case Material::kWood: return {60, 115, 160};
    case Material::kGlass: return {235, 190, 60};
    case Material::kCeilingBoard: return {230, 230, 230};
    case Material::kMetal: return {90, 60, 40};
    case Material::kDrywallPartition: return {150, 175, 190};
    case Material::kSingleGlazing:
      return {235, 190, 60};
    case Material::kDoubleGlazing:
      return {200, 140, 40};
    case Material::kWoodDoor:
      return {20, 50, 120};
    case Material::kWoodShell: return {60, 115, 160};
  }
  return {0, 0, 0};
}

}  // namespace

std::vector<std::uint8_t> map_to_png(const GeneratedMap& map) { return map_to_png(map, {}); }

std::vector<std::uint8_t> map_to_png(const GeneratedMap& map,
                                     const std::vector<TargetCategory>& categories) {
  auto disc = [&](std::size_t i) -> cv::Scalar {  // BGR
    const TargetCategory c = i < categories.size() ? categories[i] : TargetCategory::kCandidate;
    switch (c) {
      case TargetCategory::kLos: return {60, 160, 40};
      case TargetCategory::kNlos1: return {0, 140, 230};
      case TargetCategory::kNlos2: return {40, 40, 200};
      case TargetCategory::kCandidate: break;
    }
    return {150, 60, 20};
  };
  const int w_px = map.width * kPxPerM / 1000 + 2 * kMargin;
  const int h_px = map.depth * kPxPerM / 1000 + 2 * kMargin;
  cv::Mat img(kTitle + h_px + kLegend, w_px, CV_8UC3, cv::Scalar(250, 250, 250));
  // World mm -> pixel (north up).
  auto px = [&](int x_mm, int y_mm) {
    return cv::Point(kMargin + static_cast<int>(std::lround(x_mm * kPxPerM / 1000.0)),
                     kTitle + h_px - kMargin - static_cast<int>(std::lround(y_mm * kPxPerM / 1000.0)));
  };
  // At least 2 px wide, so a 10 mm pane or a 40 mm leaf stays visible.
  auto fill = [&](int x0, int y0, int x1, int y1, const cv::Scalar& c) {
    cv::Rect r(px(x0, y1), px(x1, y0));
    if (r.width < 2) {
      r.x -= (2 - r.width) / 2;
      r.width = 2;
    }
    if (r.height < 2) {
      r.y -= (2 - r.height) / 2;
      r.height = 2;
    }
    cv::rectangle(img, r, c, cv::FILLED);
  };
  for (const MapRect& b : map.footprint) fill(b.x0, b.y0, b.x1, b.y1, {215, 232, 240});
  for (const MapRoom& r : map.rooms)
    if (r.circulation) fill(r.rect.x0, r.rect.y0, r.rect.x1, r.rect.y1, {200, 222, 232});
  // 1 m grid, faint.
  for (int x = 0; x <= map.width; x += 1000) cv::line(img, px(x, 0), px(x, map.depth), {225, 225, 225}, 1);
  for (int y = 0; y <= map.depth; y += 1000) cv::line(img, px(0, y), px(map.width, y), {225, 225, 225}, 1);
  // Walls, then window glass over them, then furniture. Lintels are skipped so doors show as gaps.
  for (const MapBox& b : map.boxes)
    if (b.kind == BoxKind::kWall) fill(b.lo[0], b.lo[1], b.hi[0], b.hi[1], colour(b.material));
  for (const MapBox& b : map.boxes)
    if (b.kind == BoxKind::kWindowGlass) fill(b.lo[0], b.lo[1], b.hi[0], b.hi[1], colour(b.material));
  // Door leaves, open at 90 degrees, with the quarter circle they swing through.
  for (const MapDoor& d : map.doors) {
    if (d.leaf < 0) continue;
    const MapBox& b = map.boxes[static_cast<std::size_t>(d.leaf)];
    fill(b.lo[0], b.lo[1], b.hi[0], b.hi[1], colour(b.material));
    const int along = d.along_x ? 0 : 1, across = 1 - along;
    const int centre = d.along_x ? d.x : d.y, wall = d.along_x ? d.y : d.x;
    const bool before = b.hi[along] <= centre;   // the leaf stands beside the opening's low jamb
    const bool inside_hi = b.lo[across] > wall;  // the room lies on the +normal side
    const int hinge_u = before ? b.hi[along] : b.lo[along];
    const int hinge_v = inside_hi ? b.lo[across] : b.hi[across];
    std::vector<cv::Point> arc;
    for (int deg = 0; deg <= 90; deg += 5) {
      const double t = deg * kPi / 180.0;
      const double u = hinge_u + (before ? 1 : -1) * d.width * std::sin(t);
      const double v = hinge_v + (inside_hi ? 1 : -1) * d.width * std::cos(t);
      const int x = static_cast<int>(std::lround(along == 0 ? u : v));
      const int y = static_cast<int>(std::lround(along == 0 ? v : u));
      arc.push_back(px(x, y));
    }
    cv::polylines(img, arc, false, colour(b.material), 1, cv::LINE_AA);
  }
  for (const MapBox& b : map.boxes) {
    if (b.kind != BoxKind::kFurniture) continue;
    fill(b.lo[0], b.lo[1], b.hi[0], b.hi[1], colour(b.material));
    cv::rectangle(img, cv::Rect(px(b.lo[0], b.hi[1]), px(b.hi[0], b.lo[1])), {30, 30, 30}, 1);
  }
  // Start: a red arrow along the heading.
  const int sx = static_cast<int>(std::lround(map.start.x * 1000)), sy = static_cast<int>(std::lround(map.start.y * 1000));
  const int ex = sx + static_cast<int>(std::lround(900 * std::cos(map.start.phi)));
  const int ey = sy + static_cast<int>(std::lround(900 * std::sin(map.start.phi)));
  cv::circle(img, px(sx, sy), 6, {30, 30, 220}, cv::FILLED, cv::LINE_AA);
  cv::arrowedLine(img, px(sx, sy), px(ex, ey), {30, 30, 220}, 3, cv::LINE_AA, 0, 0.4);
  // Candidate targets: numbered discs.
  for (std::size_t i = 0; i < map.targets.size(); ++i) {
    const cv::Point c = px(static_cast<int>(std::lround(map.targets[i].x() * 1000)),
                           static_cast<int>(std::lround(map.targets[i].y() * 1000)));
    cv::circle(img, c, 11, disc(i), cv::FILLED, cv::LINE_AA);
    const std::string label = std::to_string(i + 1);
    int base = 0;
    const cv::Size ts = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &base);
    cv::putText(img, label, c + cv::Point(-ts.width / 2, ts.height / 2), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                {255, 255, 255}, 1, cv::LINE_AA);
  }
  char title[200];
  std::snprintf(title, sizeof title, "%s  %s  %s  seed %llu  %.1f x %.1f m", map.name.c_str(),
                map.split.empty() ? "custom" : map.split.c_str(), std::string(topology_name(map.topology)).c_str(),
                static_cast<unsigned long long>(map.seed), map.width / 1000.0, map.depth / 1000.0);
  cv::putText(img, title, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {20, 20, 20}, 1, cv::LINE_AA);
  // Legend: the materials the map uses (the ceiling is not drawn), then the start and targets.
  int lx = 10;
  int ly = kTitle + h_px + 6;
  for (Material m : materials_used(map)) {
    if (m == Material::kCeilingBoard) continue;
    cv::rectangle(img, cv::Rect(lx, ly, 14, 14), colour(m), cv::FILLED);
    const std::string name(material_name(m));
    cv::putText(img, name, {lx + 18, ly + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.42, {20, 20, 20}, 1, cv::LINE_AA);
    lx += 26 + 8 * static_cast<int>(name.size());
  }
  lx = 0;
  ly += 22;
  if (categories.empty()) {
    cv::putText(img, "arrow: start   discs: candidate targets   arcs: door swings   grid: 1 m",
                {lx + 10, ly + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.42, {20, 20, 20}, 1, cv::LINE_AA);
  } else {
    cv::putText(img, "arrow: start   targets:", {lx + 10, ly + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.42,
                {20, 20, 20}, 1, cv::LINE_AA);
    lx += 190;
    const std::pair<TargetCategory, const char*> cats[] = {
        {TargetCategory::kLos, "LOS"}, {TargetCategory::kNlos1, "1-NLOS"}, {TargetCategory::kNlos2, "2+-NLOS"}};
    for (const auto& [c, name] : cats) {
      auto col = [&] {
        switch (c) {
          case TargetCategory::kLos: return cv::Scalar(60, 160, 40);
          case TargetCategory::kNlos1: return cv::Scalar(0, 140, 230);
          default: return cv::Scalar(40, 40, 200);
        }
      }();
      cv::circle(img, {lx + 7, ly + 7}, 7, col, cv::FILLED, cv::LINE_AA);
      cv::putText(img, name, {lx + 18, ly + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.42, {20, 20, 20}, 1, cv::LINE_AA);
      lx += 30 + 8 * static_cast<int>(std::string(name).size());
    }
  }
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", img, png, {cv::IMWRITE_PNG_COMPRESSION, 9}))
    throw Error("map " + map.name + ": PNG encoding failed");
  return png;
}

}  // namespace wdt
