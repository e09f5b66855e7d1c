#pragma once
// Shared scenarios of the rf tests and bench/micro/rf_bench.cpp: a floor of box rooms with door
// gaps, built with TriangleMesh::add_box (floor slab, ceiling, outer and inner walls, furniture).
#include <vector>

#include "wdt/scene/mesh.hpp"

namespace wdt::test {

struct RoomsSpec {
  int rooms_x = 2, rooms_y = 1;   ///< rooms along x and y
  double room = 4.0;              ///< room side, m
  double wall = 0.15;             ///< wall thickness, m
  double height = 3.0;            ///< ceiling height, m
  double door = 1.0;              ///< door gap width in every inner wall, m
  bool furniture = true;          ///< one 0.8 m high block per room
};

/// Rooms over [0, rooms_x * room] x [0, rooms_y * room], floor top at z = 0.
inline TriangleMesh make_rooms(const RoomsSpec& s) {
  TriangleMesh m;
  const double w = s.rooms_x * s.room, h = s.rooms_y * s.room, t = s.wall;
  m.add_box(Vec3(-t, -t, -0.2), Vec3(w + t, h + t, 0.0), Material::kConcrete);
  m.add_box(Vec3(-t, -t, s.height), Vec3(w + t, h + t, s.height + 0.2), Material::kCeilingBoard);
  m.add_box(Vec3(-t, -t, 0), Vec3(w + t, 0, s.height), Material::kConcrete);
  m.add_box(Vec3(-t, h, 0), Vec3(w + t, h + t, s.height), Material::kConcrete);
  m.add_box(Vec3(-t, 0, 0), Vec3(0, h, s.height), Material::kConcrete);
  m.add_box(Vec3(w, 0, 0), Vec3(w + t, h, s.height), Material::kConcrete);
  // Inner walls x = i * room, one door per room side, offset so doors do not line up.
  for (int i = 1; i < s.rooms_x; ++i) {
    const double x = i * s.room;
    for (int j = 0; j < s.rooms_y; ++j) {
      const double y0 = j * s.room, y1 = (j + 1) * s.room;
      const double d0 = y0 + 0.3 * s.room + 0.2 * ((i + j) % 2), d1 = d0 + s.door;
      m.add_box(Vec3(x - t / 2, y0, 0), Vec3(x + t / 2, d0, s.height), Material::kPlasterboard);
      m.add_box(Vec3(x - t / 2, d1, 0), Vec3(x + t / 2, y1, s.height), Material::kPlasterboard);
    }
  }
  for (int j = 1; j < s.rooms_y; ++j) {
    const double y = j * s.room;
    for (int i = 0; i < s.rooms_x; ++i) {
      const double x0 = i * s.room, x1 = (i + 1) * s.room;
      const double d0 = x0 + 0.55 * s.room - 0.2 * ((i + j) % 2), d1 = d0 + s.door;
      m.add_box(Vec3(x0, y - t / 2, 0), Vec3(d0, y + t / 2, s.height), Material::kPlasterboard);
      m.add_box(Vec3(d1, y - t / 2, 0), Vec3(x1, y + t / 2, s.height), Material::kPlasterboard);
    }
  }
  if (s.furniture) {
    for (int i = 0; i < s.rooms_x; ++i)
      for (int j = 0; j < s.rooms_y; ++j) {
        const double x = i * s.room + 0.65 * s.room, y = j * s.room + 0.7 * s.room;
        m.add_box(Vec3(x, y, 0), Vec3(x + 0.8, y + 0.5, 0.8), Material::kWood);
      }
  }
  return m;
}

}  // namespace wdt::test
