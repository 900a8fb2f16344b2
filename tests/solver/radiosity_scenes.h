// Small scenes for the radiosity tests and benchmark: a closed box seen from
// inside, an open corner (floor and two walls under a lamp), the corner
// furnished, a box above a floor, the Cornell box, rooms with doors; and a
// brute-force segment test against surfaces.
#pragma once

#include <algorithm>
#include <random>
#include <vector>

#include "core/colour.h"
#include "core/geometry.h"
#include "core/polygon.h"
#include "core/vecmath.h"
#include "solver/radiosity_elements.h"

namespace isolux::test {

// The quad o, o + u, o + u + v, o + v (front normal u x v).
inline std::vector<Vec3d> quad(const Vec3d& o, const Vec3d& u, const Vec3d& v) {
  return {o, o + u, o + u + v, o + v};
}

// A surface of reflectance 0.5 with optional holes (zones and shells tests).
inline RadiositySurface surface(std::vector<Vec3d> outer,
                                std::vector<std::vector<Vec3d>> holes = {}) {
  RadiositySurface s;
  s.outer = std::move(outer);
  s.holes = std::move(holes);
  s.reflectance = grey(0.5);
  return s;
}

// The six faces of [0, a] x [0, b] x [0, c], facing inwards: floor,
// ceiling, x = 0, x = a, y = 0, y = b. Each has reflectance `rho`; the
// ceiling emits `ceilingRadiance`.
inline std::vector<RadiositySurface> closedBox(double a, double b, double c, const Rgb& rho,
                                               const Rgb& ceilingRadiance) {
  const Vec3d x{a, 0, 0}, y{0, b, 0}, z{0, 0, c}, o{0, 0, 0};
  std::vector<RadiositySurface> box = {
      {quad(o, x, y), {}, rho, {}}, {quad(z, y, x), {}, rho, ceilingRadiance},
      {quad(o, y, z), {}, rho, {}}, {quad(x, z, y), {}, rho, {}},
      {quad(o, z, x), {}, rho, {}}, {quad(y, x, z), {}, rho, {}},
  };
  return box;
}

// The furnace: closedBox(a, b, c, rho) whose every face also emits
// `radiance` (grey): B = pi radiance / (1 - rho) everywhere.
inline std::vector<RadiositySurface> furnaceBox(double a, double b, double c, const Rgb& rho,
                                                double radiance) {
  std::vector<RadiositySurface> box = closedBox(a, b, c, rho, {});
  for (RadiositySurface& s : box)
    s.radiance = grey(radiance);
  return box;
}

// An open corner: a 2 x 2 m floor and two 2 x 1.5 m walls (x = 0 and
// y = 0), a 1 x 1 m lamp at 1.5 m facing down. Nothing blocks (a convex
// enclosure, though open: most light escapes).
inline std::vector<RadiositySurface> openCorner(const Rgb& floorRho, const Rgb& wallRho,
                                                double lampRadiance) {
  const Vec3d x{2, 0, 0}, y{0, 2, 0}, h{0, 0, 1.5}, o{0, 0, 0};
  return {
      {quad(o, x, y), {}, floorRho, {}},
      {quad(o, y, h), {}, wallRho, {}},
      {quad(o, h, x), {}, wallRho, {}},
      {quad({0.5, 0.5, 1.5}, {0, 1, 0}, {1, 0, 0}), {}, {}, grey(lampRadiance)},
  };
}

// The open corner with a two-sided table between the lamp and the floor,
// and a partition on the floor: shadows on the floor and the walls.
inline std::vector<RadiositySurface> furnishedCorner() {
  auto scene = openCorner(grey(0.5), grey(0.6), 3);
  scene.push_back({quad({0.7, 0.7, 0.6}, {0.6, 0, 0}, {0, 0.6, 0}), {}, grey(0.4), {}});
  scene.push_back({quad({0.7, 0.7, 0.6}, {0, 0.6, 0}, {0.6, 0, 0}), {}, grey(0.4), {}});
  scene.push_back({quad({1.6, 0.2, 0}, {0, 1.2, 0}, {0, 0, 0.8}), {}, grey(0.3), {}});
  return scene;
}

// A closed 0.6 m box (faces outwards, reflectance 0.5) whose bottom is
// 0.4 m above a 2 x 2 m floor (0.6), under a 0.8 x 0.8 m lamp at 1.6 m
// facing down (radiance 5): the box shadows the floor, and the floor lights
// the box's bottom by reflection only.
inline std::vector<RadiositySurface> boxAboveFloor() {
  const Vec3d o{0.7, 0.7, 0.4}, x{0.6, 0, 0}, y{0, 0.6, 0}, z{0, 0, 0.6};
  const Rgb box = grey(0.5);
  return {
      {quad({0, 0, 0}, {2, 0, 0}, {0, 2, 0}), {}, grey(0.6), {}},
      {quad({0.6, 0.6, 1.6}, {0, 0.8, 0}, {0.8, 0, 0}), {}, {}, grey(5)},
      {quad(o, y, x), {}, box, {}},      // bottom, facing down
      {quad(o + z, x, y), {}, box, {}},  // top
      {quad(o, x, z), {}, box, {}},      // y = 0.7, facing -y
      {quad(o + y, z, x), {}, box, {}},  // y = 1.3
      {quad(o, z, y), {}, box, {}},      // x = 0.7, facing -x
      {quad(o + x, y, z), {}, box, {}},  // x = 1.3
  };
}

// The Cornell box as published (http://www.graphics.cornell.edu/online/box/
// data.html, mm / 1000, y up, open towards z < 0), as in
// data/scenes/cornell/: the ceiling one surface with the light's opening,
// the left wall (3.2 mm off planar) as two triangles, the two blocks five
// faces each; the published RGB reflectances and light (17, 12, 4).
inline std::vector<RadiositySurface> cornellBox() {
  const Rgb white{0.725, 0.71, 0.68}, red{0.63, 0.065, 0.05}, green{0.14, 0.45, 0.091};
  const std::vector<Vec3d> light = {{0.343, 0.5488, 0.227},
                                    {0.343, 0.5488, 0.332},
                                    {0.213, 0.5488, 0.332},
                                    {0.213, 0.5488, 0.227}};
  std::vector<RadiositySurface> box = {
      {{{0.5528, 0, 0}, {0, 0, 0}, {0, 0, 0.5592}, {0.5496, 0, 0.5592}}, {}, white, {}},
      {{{0.556, 0.5488, 0}, {0.556, 0.5488, 0.5592}, {0, 0.5488, 0.5592}, {0, 0.5488, 0}},
       {{light.rbegin(), light.rend()}},
       white,
       {}},
      {{{0.5496, 0, 0.5592}, {0, 0, 0.5592}, {0, 0.5488, 0.5592}, {0.556, 0.5488, 0.5592}},
       {},
       white,
       {}},
      {{{0, 0, 0.5592}, {0, 0, 0}, {0, 0.5488, 0}, {0, 0.5488, 0.5592}}, {}, green, {}},
      {{{0.5528, 0, 0}, {0.5496, 0, 0.5592}, {0.556, 0.5488, 0.5592}}, {}, red, {}},
      {{{0.5528, 0, 0}, {0.556, 0.5488, 0.5592}, {0.556, 0.5488, 0}}, {}, red, {}},
      {light, {}, {}, {17, 12, 4}},
  };
  const std::vector<std::vector<Vec3d>> blocks = {
      // short
      {{0.13, 0.165, 0.065}, {0.082, 0.165, 0.225}, {0.24, 0.165, 0.272}, {0.29, 0.165, 0.114}},
      {{0.29, 0, 0.114}, {0.29, 0.165, 0.114}, {0.24, 0.165, 0.272}, {0.24, 0, 0.272}},
      {{0.13, 0, 0.065}, {0.13, 0.165, 0.065}, {0.29, 0.165, 0.114}, {0.29, 0, 0.114}},
      {{0.082, 0, 0.225}, {0.082, 0.165, 0.225}, {0.13, 0.165, 0.065}, {0.13, 0, 0.065}},
      {{0.24, 0, 0.272}, {0.24, 0.165, 0.272}, {0.082, 0.165, 0.225}, {0.082, 0, 0.225}},
      // tall
      {{0.423, 0.33, 0.247}, {0.265, 0.33, 0.296}, {0.314, 0.33, 0.456}, {0.472, 0.33, 0.406}},
      {{0.423, 0, 0.247}, {0.423, 0.33, 0.247}, {0.472, 0.33, 0.406}, {0.472, 0, 0.406}},
      {{0.472, 0, 0.406}, {0.472, 0.33, 0.406}, {0.314, 0.33, 0.456}, {0.314, 0, 0.456}},
      {{0.314, 0, 0.456}, {0.314, 0.33, 0.456}, {0.265, 0.33, 0.296}, {0.265, 0, 0.296}},
      {{0.265, 0, 0.296}, {0.265, 0.33, 0.296}, {0.423, 0.33, 0.247}, {0.423, 0, 0.247}},
  };
  for (const auto& face : blocks)
    box.push_back({face, {}, white, {}});
  return box;
}

// A rectangle x0..x1 by z0..z1 in the plane y = y, facing +y or -y; the
// others likewise. Counter-clockwise from the front.
inline std::vector<Vec3d> planeY(double y, double x0, double x1, double z0, double z1,
                                 bool facePlus) {
  if (facePlus) return {{x0, y, z0}, {x0, y, z1}, {x1, y, z1}, {x1, y, z0}};
  return {{x0, y, z0}, {x1, y, z0}, {x1, y, z1}, {x0, y, z1}};
}
inline std::vector<Vec3d> planeX(double x, double y0, double y1, double z0, double z1,
                                 bool facePlus) {
  if (facePlus) return {{x, y0, z0}, {x, y1, z0}, {x, y1, z1}, {x, y0, z1}};
  return {{x, y0, z0}, {x, y0, z1}, {x, y1, z1}, {x, y1, z0}};
}
inline std::vector<Vec3d> planeZ(double z, double x0, double x1, double y0, double y1,
                                 bool facePlus) {
  if (facePlus) return {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  return {{x0, y0, z}, {x0, y1, z}, {x1, y1, z}, {x1, y0, z}};
}
inline std::vector<Vec3d> reversed(std::vector<Vec3d> v) {
  std::reverse(v.begin(), v.end());
  return v;
}

// The inside of the box [x0, x1] x [y0, y1] x [0, h]: six faces facing
// inwards, a lamp under the ceiling, a desk top. `eastDoor` / `westDoor`:
// a door (a 0.9 x 2 m hole over a 0.1 m sill) in that wall, centred in y.
inline void addRoom(std::vector<RadiositySurface>& out, double x0, double x1, double y0, double y1,
                    double h, bool westDoor = false, bool eastDoor = false) {
  const double ym = (y0 + y1) / 2;
  const auto door = [&](double x, bool facePlus) {
    return std::vector<std::vector<Vec3d>>{
        reversed(planeX(x, ym - 0.45, ym + 0.45, 0.1, 2.1, facePlus))};
  };
  out.push_back(surface(planeZ(0, x0, x1, y0, y1, true)));   // floor
  out.push_back(surface(planeZ(h, x0, x1, y0, y1, false)));  // ceiling
  out.push_back(surface(planeX(x0, y0, y1, 0, h, true),
                        westDoor ? door(x0, true) : std::vector<std::vector<Vec3d>>{}));
  out.push_back(surface(planeX(x1, y0, y1, 0, h, false),
                        eastDoor ? door(x1, false) : std::vector<std::vector<Vec3d>>{}));
  out.push_back(surface(planeY(y0, x0, x1, 0, h, true)));
  out.push_back(surface(planeY(y1, x0, x1, 0, h, false)));
  const double xm = (x0 + x1) / 2;
  RadiositySurface lamp = surface(planeZ(h - 0.05, xm - 0.3, xm + 0.3, ym - 0.3, ym + 0.3, false));
  lamp.radiance = grey(100);
  out.push_back(lamp);
  out.push_back(surface(planeZ(0.75, xm - 0.6, xm + 0.6, ym - 0.4, ym + 0.4, true)));
}

// Segment against polygon (outer less holes), brute force.
inline bool crosses(const Vec3d& a, const Vec3d& b, const RadiositySurface& s) {
  const Vec3d n = normalize(newellNormal(s.outer));
  const double da = dot(n, a - s.outer[0]), db = dot(n, b - s.outer[0]);
  if ((da > 0) == (db > 0) || da == db) return false;
  const Vec3d p = a + (da / (da - db)) * (b - a);
  const Frame f = Frame::fromNormal(s.outer[0], n);
  const auto inside = [&](const std::vector<Vec3d>& loop) {
    bool in = false;
    const Vec3d q = f.toLocal(p);
    for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
      const Vec3d u = f.toLocal(loop[i]), v = f.toLocal(loop[j]);
      if ((u.y > q.y) != (v.y > q.y) && q.x < (v.x - u.x) * (q.y - u.y) / (v.y - u.y) + u.x)
        in = !in;
    }
    return in;
  };
  if (!inside(s.outer)) return false;
  for (const std::vector<Vec3d>& h : s.holes)
    if (inside(h)) return false;
  return true;
}

inline Vec3d pointOn(const std::vector<Vec3d>& quad, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.001, 0.999);
  const double s = u(rng), t = u(rng);
  return (1 - s) * (1 - t) * quad[0] + s * (1 - t) * quad[1] + s * t * quad[2] +
         (1 - s) * t * quad[3];
}

}  // namespace isolux::test
