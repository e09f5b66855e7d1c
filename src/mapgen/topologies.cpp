// The seven building layouts, each a guillotine tiling of its footprint (integer mm).
#include <algorithm>
#include <cassert>

#include "mapgen/layout.hpp"

namespace wdt::detail {

int pick(Rng& rng, int lo, int hi, int step) {
  const int a = (lo + step - 1) / step;
  const int b = hi / step;
  if (b <= a) return a * step;
  return (a + static_cast<int>(rng.below(static_cast<std::uint64_t>(b - a + 1)))) * step;
}

bool chance(Rng& rng, double p) { return rng.uniform() < p; }

std::vector<int> split_span(Rng& rng, int a, int b, int min_w, int max_w) {
  const int len = b - a;
  constexpr int kUnit = 100;
  if (len < 2 * min_w) return {a, b};
  const int n_min = std::max(1, (len + max_w - 1) / max_w);
  const int n_max = std::max(n_min, len / min_w);
  const int n = n_min + static_cast<int>(rng.below(static_cast<std::uint64_t>(n_max - n_min + 1)));
  // Start every piece at the smallest width that fits, then hand out the rest in 100 mm units to
  // random pieces that can still grow: widths vary, their sum is exact.
  const int base = std::min(min_w, len / n) / kUnit * kUnit;
  std::vector<int> w(static_cast<std::size_t>(n), base);
  int rest = (len - base * n) / kUnit;
  const int cap = std::max(max_w, base);
  while (rest > 0) {
    std::size_t i = static_cast<std::size_t>(rng.below(static_cast<std::uint64_t>(n)));
    for (int k = 0; k < n && w[i] + kUnit > cap; ++k) i = (i + 1) % w.size();
    w[i] += kUnit;
    --rest;
  }
  std::vector<int> cuts{a};
  for (int wi : w) cuts.push_back(cuts.back() + wi);
  cuts.back() = b;  // absorbs a remainder below 100 mm
  return cuts;
}

namespace {

RoomUse office_use(Rng& rng, int w, int d) {
  const int area_m2 = static_cast<int>(static_cast<long long>(w) * d / 1'000'000);
  if (area_m2 < 8) return chance(rng, 0.5) ? RoomUse::kStorage : RoomUse::kBath;
  if (area_m2 >= 22 && chance(rng, 0.45)) return RoomUse::kMeeting;
  if (chance(rng, 0.08)) return RoomUse::kKitchen;
  if (chance(rng, 0.08)) return RoomUse::kStorage;
  return RoomUse::kOffice;
}

void add_room(Layout& l, Rng& rng, const MapRect& r) {
  Space s;
  s.r = r;
  s.use = office_use(rng, r.width(), r.height());
  s.glass_front = s.use == RoomUse::kMeeting && chance(rng, 0.5);
  l.spaces.push_back(s);
}

void add_circ(Layout& l, const MapRect& r, RoomUse use) {
  Space s;
  s.r = r;
  s.use = use;
  s.circulation = true;
  l.spaces.push_back(s);
}

/// One row of rooms along an axis: the rect is cut across `along_x`.
void fill_row(Layout& l, Rng& rng, const MapRect& r, bool along_x, int min_w, int max_w) {
  if (along_x) {
    const auto cuts = split_span(rng, r.x0, r.x1, min_w, max_w);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) add_room(l, rng, {cuts[i], r.y0, cuts[i + 1], r.y1});
  } else {
    const auto cuts = split_span(rng, r.y0, r.y1, min_w, max_w);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) add_room(l, rng, {r.x0, cuts[i], r.x1, cuts[i + 1]});
  }
}

}  // namespace

void fill_block(Layout& l, Rng& rng, const MapRect& r, Side access, int min_w, int max_w) {
  const bool along_x = access == Side::kSouth || access == Side::kNorth;
  const int depth = along_x ? r.height() : r.width();
  if (depth <= 7500) {
    fill_row(l, rng, r, along_x, min_w, max_w);
    return;
  }
  const int front = pick(rng, 4000, std::min(6000, depth - 3000));
  MapRect f = r, b = r;
  switch (access) {
    case Side::kSouth: f.y1 = r.y0 + front; b.y0 = f.y1; break;
    case Side::kNorth: f.y0 = r.y1 - front; b.y1 = f.y0; break;
    case Side::kWest: f.x1 = r.x0 + front; b.x0 = f.x1; break;
    case Side::kEast: f.x0 = r.x1 - front; b.x1 = f.x0; break;
  }
  fill_row(l, rng, f, along_x, min_w, max_w);
  fill_row(l, rng, b, along_x, min_w + 1000, max_w + 2500);  // back rooms: fewer, larger
}

void fill_bsp(Layout& l, Rng& rng, const MapRect& r) {
  constexpr int kMinSide = 2400;
  const int w = r.width(), h = r.height();
  const long long area = static_cast<long long>(w) * h;
  const bool must = std::max(w, h) > 6500 || area > 36'000'000LL;
  const bool may = std::max(w, h) >= 2 * kMinSide && area > 12'000'000LL;
  if (!(must || (may && chance(rng, 0.35))) || std::max(w, h) < 2 * kMinSide) {
    Space s;
    s.r = r;
    const long long m2 = area / 1'000'000;
    if (m2 < 8) s.use = RoomUse::kBath;
    else if (m2 < 13) s.use = chance(rng, 0.6) ? RoomUse::kBedroom : RoomUse::kStorage;
    else if (m2 < 22) s.use = chance(rng, 0.6) ? RoomUse::kBedroom : RoomUse::kKitchen;
    else s.use = chance(rng, 0.5) ? RoomUse::kLiving : RoomUse::kKitchen;
    l.spaces.push_back(s);
    return;
  }
  const bool cut_x = w >= h;  // cut across the longer side
  const int len = cut_x ? w : h;
  const int lo = std::max(kMinSide, len * 3 / 10), hi = std::min(len - kMinSide, len * 7 / 10);
  const int at = (cut_x ? r.x0 : r.y0) + pick(rng, lo, hi);
  MapRect a = r, b = r;
  if (cut_x) { a.x1 = at; b.x0 = at; } else { a.y1 = at; b.y0 = at; }
  fill_bsp(l, rng, a);
  fill_bsp(l, rng, b);
}

Layout layout_corridor(Rng& rng) {
  Layout l;
  const int W = pick(rng, 20000, 26000), H = pick(rng, 18000, 22000);
  const int cw = pick(rng, 1800, 2400);
  const int yc = pick(rng, H / 2 - 2500, H / 2 + 1000);
  l.blocks.push_back({0, 0, W, H});
  int xs = 0;
  if (chance(rng, 0.6)) {
    // A lobby hall at the west end, as tall as the building or with rooms above and below.
    const int lw = pick(rng, 5000, 7000);
    xs = lw;
    if (H <= 19000) {
      add_circ(l, {0, 0, lw, H}, RoomUse::kHall);
    } else {
      const int y0 = pick(rng, 4000, yc - 1000), y1 = pick(rng, yc + cw + 1000, H - 4000);
      add_circ(l, {0, y0, lw, y1}, RoomUse::kHall);
      fill_row(l, rng, {0, 0, lw, y0}, true, 2500, 4000);
      fill_row(l, rng, {0, y1, lw, H}, true, 2500, 4000);
    }
  }
  add_circ(l, {xs, yc, W, yc + cw}, RoomUse::kCorridor);
  fill_block(l, rng, {xs, 0, W, yc}, Side::kNorth, 3000, 6000);
  fill_block(l, rng, {xs, yc + cw, W, H}, Side::kSouth, 3000, 6000);
  l.p_extra_door = 0.2;
  return l;
}

Layout layout_offices(Rng& rng) {
  Layout l;
  const int W = pick(rng, 20000, 26000);
  const int cw = pick(rng, 1800, 2200);
  const int d1 = pick(rng, 4000, 5500), d3 = pick(rng, 4000, 5500), dm = pick(rng, 6500, 9000);
  const int H = d1 + cw + dm + cw + d3;  // 18.1 .. 24.4 m
  l.blocks.push_back({0, 0, W, H});
  const int c1 = d1, c2 = d1 + cw + dm;
  add_circ(l, {0, c1, W, c1 + cw}, RoomUse::kCorridor);
  add_circ(l, {0, c2, W, c2 + cw}, RoomUse::kCorridor);
  fill_row(l, rng, {0, 0, W, d1}, true, 3000, 5500);
  fill_row(l, rng, {0, c2 + cw, W, H}, true, 3000, 5500);
  // Cross corridors through the middle band split it into blocks of back-to-back offices.
  const int n_cross = chance(rng, 0.5) ? 1 : 2;
  std::vector<int> xs{0};
  const int cwx = pick(rng, 1600, 2200);
  for (int k = 1; k <= n_cross; ++k) {
    const int centre = W * k / (n_cross + 1);
    xs.push_back(pick(rng, centre - 1500, centre + 1500 - cwx));
  }
  const int m0 = c1 + cw, m1 = c2;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    const int bx0 = k == 0 ? 0 : xs[k] + cwx;
    const int bx1 = k + 1 < xs.size() ? xs[k + 1] : W;
    if (k > 0) add_circ(l, {xs[k], m0, xs[k] + cwx, m1}, RoomUse::kCorridor);
    if (dm >= 7000) {
      const int mid = pick(rng, m0 + 3000, m1 - 3000);
      fill_row(l, rng, {bx0, m0, bx1, mid}, true, 3000, 5000);
      fill_row(l, rng, {bx0, mid, bx1, m1}, true, 3000, 5000);
    } else {
      fill_row(l, rng, {bx0, m0, bx1, m1}, true, 3500, 6000);
    }
  }
  l.p_extra_door = 0.12;
  return l;
}

Layout layout_open_plan(Rng& rng) {
  Layout l;
  const int W = pick(rng, 20000, 26000), H = pick(rng, 18000, 24000);
  l.blocks.push_back({0, 0, W, H});
  const int ds = pick(rng, 4000, 5500);
  fill_row(l, rng, {0, H - ds, W, H}, true, 3000, 6000);
  int we = W;
  if (chance(rng, 0.5)) {
    const int de = pick(rng, 4000, 5000);
    we = W - de;
    fill_row(l, rng, {we, 0, W, H - ds}, false, 3000, 6000);
  }
  const MapRect open{0, 0, we, H - ds};
  if (chance(rng, 0.6)) {
    // A closed core (stairs, shafts, WC) inside the open area; the area around it is four open
    // pieces joined without walls.
    const int cwid = pick(rng, 3000, 4500), chei = pick(rng, 3000, 5000);
    const int cx0 = pick(rng, open.width() / 2 - 3000, open.width() / 2 + 3000 - cwid);
    const int cy0 = pick(rng, open.height() / 2 - 2500, open.height() / 2 + 2500 - chei);
    const MapRect core{cx0, cy0, cx0 + cwid, cy0 + chei};
    add_circ(l, {0, 0, we, core.y0}, RoomUse::kOpenOffice);
    add_circ(l, {0, core.y1, we, open.y1}, RoomUse::kOpenOffice);
    add_circ(l, {0, core.y0, core.x0, core.y1}, RoomUse::kOpenOffice);
    add_circ(l, {core.x1, core.y0, we, core.y1}, RoomUse::kOpenOffice);
    Space s;
    s.r = core;
    s.use = RoomUse::kStorage;
    s.core = true;
    l.spaces.push_back(s);
  } else {
    add_circ(l, open, RoomUse::kOpenOffice);
  }
  l.partitions_wanted = 4 + static_cast<int>(rng.below(4));
  l.desk_clusters_wanted = 6 + static_cast<int>(rng.below(6));
  l.p_extra_door = 0.1;
  l.p_window = 0.8;
  return l;
}

Layout layout_hall(Rng& rng) {
  Layout l;
  const int W = pick(rng, 20000, 26000), H = pick(rng, 20000, 26000);
  l.blocks.push_back({0, 0, W, H});
  const int cw = pick(rng, 1800, 2400);
  const int hw = pick(rng, 7500, 10000), hh = pick(rng, 7500, 10000);
  const int hx0 = pick(rng, (W - hw) / 2 - 1500, (W - hw) / 2 + 1500), hx1 = hx0 + hw;
  const int hy0 = pick(rng, (H - hh) / 2 - 1500, (H - hh) / 2 + 1500), hy1 = hy0 + hh;
  add_circ(l, {hx0, hy0, hx1, hy1}, RoomUse::kHall);
  // Four wings: a corridor from each side of the hall to the facade.
  const int cyw = pick(rng, hy0 + 500, hy1 - cw - 500), cye = pick(rng, hy0 + 500, hy1 - cw - 500);
  const int cxs = pick(rng, hx0 + 2500, hx1 - cw - 2500), cxn = pick(rng, hx0 + 2500, hx1 - cw - 2500);
  add_circ(l, {0, cyw, hx0, cyw + cw}, RoomUse::kCorridor);
  add_circ(l, {hx1, cye, W, cye + cw}, RoomUse::kCorridor);
  add_circ(l, {cxs, 0, cxs + cw, hy0}, RoomUse::kCorridor);
  add_circ(l, {cxn, hy1, cxn + cw, H}, RoomUse::kCorridor);
  fill_block(l, rng, {0, 0, hx0, cyw}, Side::kNorth, 3000, 5000);
  fill_block(l, rng, {0, cyw + cw, hx0, H}, Side::kSouth, 3000, 5000);
  fill_block(l, rng, {hx1, 0, W, cye}, Side::kNorth, 3000, 5000);
  fill_block(l, rng, {hx1, cye + cw, W, H}, Side::kSouth, 3000, 5000);
  fill_block(l, rng, {hx0, 0, cxs, hy0}, Side::kEast, 3000, 5000);
  fill_block(l, rng, {cxs + cw, 0, hx1, hy0}, Side::kWest, 3000, 5000);
  fill_block(l, rng, {hx0, hy1, cxn, H}, Side::kEast, 3000, 5000);
  fill_block(l, rng, {cxn + cw, hy1, hx1, H}, Side::kWest, 3000, 5000);
  l.p_extra_door = 0.15;
  return l;
}

Layout layout_l_shape(Rng& rng) {
  Layout l;
  const int W = pick(rng, 22000, 26000), H = pick(rng, 22000, 26000);
  const int wy = pick(rng, 9000, 12000), wx = pick(rng, 9000, 12000);
  const int cw = pick(rng, 1600, 2200);
  const int yc = pick(rng, 4000, wy - cw - 3500);
  const int xc = pick(rng, 4000, wx - cw - 3500);
  const int hwid = pick(rng, 4000, 6000);
  l.blocks.push_back({0, 0, W, wy});
  l.blocks.push_back({0, wy, wx, H});
  add_circ(l, {0, yc, W, yc + cw}, RoomUse::kCorridor);
  add_circ(l, {xc, yc + cw, xc + cw, H}, RoomUse::kCorridor);
  add_circ(l, {xc + cw, yc + cw, xc + cw + hwid, wy}, RoomUse::kHall);
  fill_block(l, rng, {0, 0, W, yc}, Side::kNorth, 3000, 5500);
  fill_block(l, rng, {0, yc + cw, xc, H}, Side::kEast, 3000, 5500);
  fill_row(l, rng, {xc + cw, wy, wx, H}, false, 3000, 5500);
  fill_row(l, rng, {xc + cw + hwid, yc + cw, W, wy}, true, 3000, 5500);
  l.p_extra_door = 0.2;
  return l;
}

Layout layout_u_shape(Rng& rng) {
  Layout l;
  const int W = pick(rng, 23000, 26000), H = pick(rng, 20000, 26000);
  const int wb = pick(rng, 8000, 11000);
  const int wmax = (W - 6000) / 2;
  const int wl = pick(rng, 7000, std::min(9500, wmax)), wr = pick(rng, 7000, std::min(9500, wmax));
  const int cw = pick(rng, 1800, 2200);
  l.blocks.push_back({0, 0, W, wb});
  l.blocks.push_back({0, wb, wl, H});
  l.blocks.push_back({W - wr, wb, W, H});
  add_circ(l, {wl - cw, wb - cw, W - wr + cw, wb}, RoomUse::kCorridor);
  add_circ(l, {wl - cw, wb, wl, H}, RoomUse::kCorridor);
  add_circ(l, {W - wr, wb, W - wr + cw, H}, RoomUse::kCorridor);
  fill_block(l, rng, {0, 0, W, wb - cw}, Side::kNorth, 3000, 5500);
  fill_row(l, rng, {0, wb - cw, wl - cw, H}, false, 3000, 5500);
  fill_row(l, rng, {W - wr + cw, wb - cw, W, H}, false, 3000, 5500);
  l.glazed_circulation = true;
  l.p_extra_door = 0.2;
  return l;
}

Layout layout_apartment(Rng& rng) {
  Layout l;
  // Each block off the hallway is one dwelling: walls between dwellings and to the hallway are
  // masonry party walls, walls inside a dwelling are stud partitions.
  int units = 0;
  auto dwelling = [&](const MapRect& r) {
    const std::size_t first = l.spaces.size();
    fill_bsp(l, rng, r);
    for (std::size_t i = first; i < l.spaces.size(); ++i) l.spaces[i].unit = units;
    ++units;
  };
  const int W = pick(rng, 18000, 24000), H = pick(rng, 18000, 24000);
  int hm = H;
  if (chance(rng, 0.7)) {
    const int nw = pick(rng, 4000, 7000), nh = pick(rng, 4000, 7000);
    hm = H - nh;
    l.blocks.push_back({0, 0, W, hm});
    l.blocks.push_back({0, hm, W - nw, H});
    dwelling({0, hm, W - nw, H});
  } else {
    l.blocks.push_back({0, 0, W, H});
  }
  const int hw = pick(rng, 1400, 1800);
  const int yh = pick(rng, hm * 35 / 100, hm / 2);
  const int xa = pick(rng, 3500, 5000), xb = W - pick(rng, 3500, 5000);
  const int xv = pick(rng, xa + 2500, xb - hw - 2500);
  add_circ(l, {xa, yh, xb, yh + hw}, RoomUse::kCorridor);
  add_circ(l, {xv, yh + hw, xv + hw, hm}, RoomUse::kCorridor);
  dwelling({0, 0, xa, hm});
  dwelling({xb, 0, W, hm});
  dwelling({xa, 0, xb, yh});
  dwelling({xa, yh + hw, xv, hm});
  dwelling({xv + hw, yh + hw, xb, hm});
  l.p_extra_door = 0.35;
  l.p_window = 0.75;
  return l;
}

}  // namespace wdt::detail
