#include "wdt/sim/episode_image.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"

namespace wdt {

namespace {
cv::Scalar rgb(std::uint8_t r, std::uint8_t g, std::uint8_t b) { return cv::Scalar(r, g, b); }
}  // namespace

std::vector<std::uint8_t> render_episode_image(const FloorGrid& grid, const WirelessField* field,
                                               const Pose2& start, const Vec2& target,
                                               const std::vector<TrajectoryLayer>& layers,
                                               const EpisodeImageOptions& options, int* width,
                                               int* height) {
  const GridSpec& gs = grid.spec();
  const int s = std::max(1, options.pixels_per_cell);
  // Layers without a label (e.g. further pieces of one path) get no legend line.
  const auto labelled = std::count_if(layers.begin(), layers.end(), [](const TrajectoryLayer& l) { return !l.label.empty(); });
  const int legend_h = options.legend ? 16 * static_cast<int>(labelled + 1) + 4 : 0;
  const int w = gs.width * s, h = gs.height * s + legend_h;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));  // channels R, G, B
  // Cells; row 0 of the image is the top (largest y): north up.
  for (int iy = 0; iy < gs.height; ++iy) {
    for (int ix = 0; ix < gs.width; ++ix) {
      const GridIndex g{ix, iy};
      cv::Scalar c;
      switch (grid.cells()(g)) {
        case CellState::kOutside: c = rgb(40, 40, 40); break;
        case CellState::kObstacle: c = rgb(110, 110, 110); break;
        case CellState::kFree: {
          c = rgb(250, 250, 250);
          if (field != nullptr && field->spec() == gs && field->has(g)) {
            const Channel& ch = field->at(g);
            if (ch.outage) c = rgb(215, 215, 225);
            else if (ch.link_state == LinkState::kLos) c = rgb(205, 240, 205);
            else if (ch.link_state == LinkState::kNlos1) c = rgb(250, 240, 195);
            else c = rgb(250, 210, 205);
          }
          break;
        }
      }
      const int py = (gs.height - 1 - iy) * s;
      cv::rectangle(img, cv::Rect(ix * s, py, s, s), c, cv::FILLED);
    }
  }
  auto px = [&](double x, double y) {
    return cv::Point2d((x - gs.origin.x()) / gs.cell * s, (gs.height - (y - gs.origin.y()) / gs.cell) * s);
  };
  const int shift = 4;  // sub-pixel drawing
  auto fx = [&](cv::Point2d p) { return cv::Point(static_cast<int>(std::lround(p.x * 16)), static_cast<int>(std::lround(p.y * 16))); };
  for (const TrajectoryLayer& layer : layers) {
    const cv::Scalar c = rgb(layer.colour[0], layer.colour[1], layer.colour[2]);
    for (std::size_t i = 1; i < layer.poses.size(); ++i) {
      if (layer.dashed && (i % 2) == 0) continue;
      cv::line(img, fx(px(layer.poses[i - 1].x, layer.poses[i - 1].y)),
               fx(px(layer.poses[i].x, layer.poses[i].y)), c, std::max(1, s / 4), cv::LINE_AA, shift);
    }
    if (!layer.poses.empty()) {
      const Pose2& e = layer.poses.back();
      cv::circle(img, fx(px(e.x, e.y)), std::max(2, s / 3) * 16, c, cv::FILLED, cv::LINE_AA, shift);
    }
  }
  // Start: blue disc with a heading tick; target: magenta disc with the 0.5 m success ring.
  const cv::Point2d ps = px(start.x, start.y);
  cv::circle(img, fx(ps), std::max(3, s / 2) * 16, rgb(30, 60, 220), cv::FILLED, cv::LINE_AA, shift);
  cv::line(img, fx(ps), fx(ps + cv::Point2d(std::cos(start.phi), -std::sin(start.phi)) * (1.5 * s)),
           rgb(30, 60, 220), std::max(1, s / 4), cv::LINE_AA, shift);
  const cv::Point2d pt = px(target.x(), target.y());
  cv::circle(img, fx(pt), std::max(3, s / 2) * 16, rgb(230, 0, 230), cv::FILLED, cv::LINE_AA, shift);
  cv::circle(img, fx(pt), static_cast<int>(0.5 / gs.cell * s * 16), rgb(230, 0, 230), 1, cv::LINE_AA, shift);
  if (options.legend) {
    int y = gs.height * s + 14;
    cv::putText(img, "start (blue), target (magenta)", cv::Point(4, y), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                rgb(0, 0, 0), 1, cv::LINE_AA);
    for (const TrajectoryLayer& layer : layers) {
      if (layer.label.empty()) continue;
      y += 16;
      const cv::Scalar c = rgb(layer.colour[0], layer.colour[1], layer.colour[2]);
      cv::line(img, cv::Point(4, y - 4), cv::Point(24, y - 4), c, 2);
      cv::putText(img, layer.label, cv::Point(30, y), cv::FONT_HERSHEY_SIMPLEX, 0.4, rgb(0, 0, 0), 1, cv::LINE_AA);
    }
  }
  *width = w;
  *height = h;
  return std::vector<std::uint8_t>(img.data, img.data + img.total() * 3);
}

void write_episode_image(const std::filesystem::path& file, const FloorGrid& grid,
                         const WirelessField* field, const Pose2& start, const Vec2& target,
                         const std::vector<TrajectoryLayer>& layers,
                         const EpisodeImageOptions& options) {
  int w = 0, h = 0;
  std::vector<std::uint8_t> bytes = render_episode_image(grid, field, start, target, layers, options, &w, &h);
  cv::Mat rgb_img(h, w, CV_8UC3, bytes.data());
  cv::Mat bgr;
  cv::cvtColor(rgb_img, bgr, cv::COLOR_RGB2BGR);
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", bgr, png)) throw Error(file.string(), "", "PNG encoding failed");
  write_file_atomic(file, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace wdt
