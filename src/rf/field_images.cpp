#include "wdt/rf/field_images.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"

namespace wdt {
namespace {

const cv::Scalar kObstacle(60, 60, 60);
const cv::Scalar kOutside(255, 255, 255);
const cv::Scalar kTxColour(255, 0, 255);

cv::Vec3b colour_of(double snr, const FieldImageOptions& o) {
  const double t = std::clamp((snr - o.snr_min_db) / (o.snr_max_db - o.snr_min_db), 0.0, 1.0);
  cv::Mat1b v(1, 1, static_cast<unsigned char>(std::lround(255.0 * t)));
  cv::Mat3b c;
  cv::applyColorMap(v, c, cv::COLORMAP_JET);
  return c(0, 0);
}

/// Image row of grid row iy (north up).
int row_of(const GridSpec& s, int iy, int ppc) { return (s.height - 1 - iy) * ppc; }

cv::Mat3b base_image(const WirelessField& field, const FloorGrid& grid, int ppc) {
  const GridSpec& s = field.spec();
  cv::Mat3b img(s.height * ppc, s.width * ppc, cv::Vec3b(255, 255, 255));
  for (int iy = 0; iy < s.height; ++iy)
    for (int ix = 0; ix < s.width; ++ix) {
      const GridIndex g{ix, iy};
      const bool obstacle = grid.spec() == s && grid.cells()(g) == CellState::kObstacle;
      if (!obstacle) continue;
      cv::rectangle(img, cv::Rect(ix * ppc, row_of(s, iy, ppc), ppc, ppc), kObstacle, cv::FILLED);
    }
  return img;
}

cv::Point pixel_of(const GridSpec& s, const Vec2& p, int ppc) {
  const double fx = (p.x() - s.origin.x()) / s.cell;
  const double fy = (p.y() - s.origin.y()) / s.cell;
  return {static_cast<int>(std::lround(fx * ppc)), static_cast<int>(std::lround((s.height - fy) * ppc))};
}

void mark_tx(cv::Mat3b& img, const WirelessField& f, int ppc) {
  const cv::Point c = pixel_of(f.spec(), Vec2(f.tx().x(), f.tx().y()), ppc);
  const int r = std::max(4, ppc);
  cv::line(img, c - cv::Point(r, r), c + cv::Point(r, r), kTxColour, 2, cv::LINE_AA);
  cv::line(img, c - cv::Point(r, -r), c + cv::Point(r, -r), kTxColour, 2, cv::LINE_AA);
}

void write_png(const std::filesystem::path& file, const cv::Mat& img) {
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", img, buf)) throw Error(file.string(), "", "cannot encode PNG");
  write_file_atomic(file, std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
}

std::filesystem::path with_suffix(const std::filesystem::path& prefix, const char* suffix) {
  std::filesystem::path p = prefix;
  p += suffix;
  return p;
}

}  // namespace

void write_field_images(const WirelessField& field, const FloorGrid& grid,
                        const std::filesystem::path& prefix, const FieldImageOptions& o) {
  if (o.pixels_per_cell < 1 || !(o.snr_max_db > o.snr_min_db) || o.arrow_every < 1)
    throw Error(prefix.string(), "images", "bad image options");
  const GridSpec& s = field.spec();
  const int ppc = o.pixels_per_cell;

  // 1. SNR heat map with a colour bar on the right.
  cv::Mat3b snr = base_image(field, grid, ppc);
  for (int iy = 0; iy < s.height; ++iy)
    for (int ix = 0; ix < s.width; ++ix) {
      const GridIndex g{ix, iy};
      if (!field.has(g)) continue;
      const Channel& c = field.at(g);
      const cv::Vec3b col = c.outage ? cv::Vec3b(0, 0, 0) : colour_of(c.total_snr_db, o);
      cv::rectangle(snr, cv::Rect(ix * ppc, row_of(s, iy, ppc), ppc, ppc), cv::Scalar(col[0], col[1], col[2]), cv::FILLED);
    }
  mark_tx(snr, field, ppc);
  const int bar_w = 70;
  cv::Mat3b with_bar(snr.rows, snr.cols + bar_w, cv::Vec3b(255, 255, 255));
  snr.copyTo(with_bar(cv::Rect(0, 0, snr.cols, snr.rows)));
  const int top = 10, bottom = snr.rows - 10;
  for (int y = top; y <= bottom; ++y) {
    const double v = o.snr_max_db - (o.snr_max_db - o.snr_min_db) * (y - top) / std::max(1, bottom - top);
    const cv::Vec3b col = colour_of(v, o);
    cv::line(with_bar, cv::Point(snr.cols + 8, y), cv::Point(snr.cols + 24, y), cv::Scalar(col[0], col[1], col[2]));
  }
  for (int k = 0; k <= 4; ++k) {
    const double v = o.snr_max_db - (o.snr_max_db - o.snr_min_db) * k / 4.0;
    const int y = top + (bottom - top) * k / 4;
    char label[32];
    std::snprintf(label, sizeof label, "%.0f dB", v);
    cv::putText(with_bar, label, cv::Point(snr.cols + 27, y + 4), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  write_png(with_suffix(prefix, "_snr.png"), with_bar);

  // 2. Link state: LOS green, 1-NLOS yellow, 2+-NLOS orange, outage dark red.
  cv::Mat3b link = base_image(field, grid, ppc);
  const cv::Scalar kLink[4] = {cv::Scalar(80, 200, 80), cv::Scalar(60, 220, 240), cv::Scalar(40, 120, 240),
                               cv::Scalar(40, 40, 140)};
  for (int iy = 0; iy < s.height; ++iy)
    for (int ix = 0; ix < s.width; ++ix) {
      const GridIndex g{ix, iy};
      if (!field.has(g)) continue;
      const Channel& c = field.at(g);
      const int k = c.outage ? 3 : static_cast<int>(c.link_state);
      cv::rectangle(link, cv::Rect(ix * ppc, row_of(s, iy, ppc), ppc, ppc), kLink[k], cv::FILLED);
    }
  mark_tx(link, field, ppc);
  const char* names[4] = {"LOS", "1-NLOS", "2+-NLOS", "outage"};
  for (int k = 0; k < 4; ++k) {
    cv::rectangle(link, cv::Rect(6, 6 + 16 * k, 12, 12), kLink[k], cv::FILLED);
    cv::rectangle(link, cv::Rect(6, 6 + 16 * k, 12, 12), cv::Scalar(0, 0, 0), 1);
    cv::putText(link, names[k], cv::Point(22, 16 + 16 * k), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  write_png(with_suffix(prefix, "_link.png"), link);

  // 3. AoA arrows of the strongest path over the SNR map, faded.
  cv::Mat3b aoa;
  cv::addWeighted(snr, 0.35, cv::Mat3b(snr.size(), cv::Vec3b(255, 255, 255)), 0.65, 0.0, aoa);
  const int every = o.arrow_every;
  for (int iy = every / 2; iy < s.height; iy += every)
    for (int ix = every / 2; ix < s.width; ix += every) {
      const GridIndex g{ix, iy};
      if (!field.has(g) || field.at(g).n_paths == 0) continue;
      const double a = field.at(g).paths[0].aoa;
      const cv::Point c(ix * ppc + ppc / 2, row_of(s, iy, ppc) + ppc / 2);
      const double len = 0.8 * every * ppc;
      const cv::Point tip(c.x + static_cast<int>(std::lround(len * std::cos(a))),
                          c.y - static_cast<int>(std::lround(len * std::sin(a))));
      const int ls = static_cast<int>(field.at(g).link_state);
      cv::arrowedLine(aoa, c, tip, ls == 0 ? cv::Scalar(0, 120, 0) : ls == 1 ? cv::Scalar(0, 140, 200) : cv::Scalar(0, 0, 200),
                      1, cv::LINE_AA, 0, 0.3);
    }
  mark_tx(aoa, field, ppc);
  write_png(with_suffix(prefix, "_aoa.png"), aoa);
}

}  // namespace wdt
