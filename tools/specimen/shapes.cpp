#include "shapes.h"

#include <algorithm>
#include <stdexcept>

namespace dem_specimen {

namespace {
const double kPi = 3.14159265358979323846;
}

Container Container::make(const std::string& name, const std::vector<double>& size,
                          const double org[3]) {
  Container c;
  for (int d = 0; d < 3; ++d) c.origin[d] = org ? org[d] : 0.0;
  auto need = [&](size_t n, const char* what) {
    if (size.size() != n)
      throw std::invalid_argument("shape '" + name + "' needs " + std::to_string(n) +
                                  " size value(s) (" + what + "), got " +
                                  std::to_string(size.size()));
    for (double v : size)
      if (!(v > 0) || !std::isfinite(v))
        throw std::invalid_argument("size values must be positive finite numbers");
  };
  if (name == "box" || name == "slab") {
    need(3, "lx ly lz");
    c.kind = name == "box" ? ShapeKind::Box : ShapeKind::Slab;
    c.lx = size[0];
    c.ly = size[1];
    c.lz = size[2];
  } else if (name == "cylinder") {
    need(2, "diameter height");
    c.kind = ShapeKind::Cylinder;
    c.radius = 0.5 * size[0];
    c.height = size[1];
  } else if (name == "sphere") {
    need(1, "diameter");
    c.kind = ShapeKind::Sphere;
    c.radius = 0.5 * size[0];
  } else {
    throw std::invalid_argument("unknown shape '" + name + "' (box, slab, cylinder, sphere)");
  }
  return c;
}

const char* Container::name() const {
  switch (kind) {
    case ShapeKind::Box:
      return "box";
    case ShapeKind::Slab:
      return "slab";
    case ShapeKind::Cylinder:
      return "cylinder";
    default:
      return "sphere";
  }
}

double Container::volume() const {
  switch (kind) {
    case ShapeKind::Box:
    case ShapeKind::Slab:
      return lx * ly * lz;
    case ShapeKind::Cylinder:
      return kPi * radius * radius * height;
    default:
      return 4.0 / 3.0 * kPi * radius * radius * radius;
  }
}

double Container::area() const {
  switch (kind) {
    case ShapeKind::Box:
    case ShapeKind::Slab:
      return 2 * (lx * ly + ly * lz + lx * lz);
    case ShapeKind::Cylinder:
      return 2 * kPi * radius * (radius + height);
    default:
      return 4 * kPi * radius * radius;
  }
}

void Container::bounds(double lo[3], double hi[3]) const {
  switch (kind) {
    case ShapeKind::Box:
    case ShapeKind::Slab: {
      const double len[3] = {lx, ly, lz};
      for (int d = 0; d < 3; ++d) lo[d] = origin[d], hi[d] = origin[d] + len[d];
      return;
    }
    case ShapeKind::Cylinder:
      for (int d = 0; d < 2; ++d) lo[d] = origin[d] - radius, hi[d] = origin[d] + radius;
      lo[2] = origin[2], hi[2] = origin[2] + height;
      return;
    default:
      for (int d = 0; d < 3; ++d) lo[d] = origin[d] - radius, hi[d] = origin[d] + radius;
  }
}

double Container::depth(double x, double y, double z) const {
  const double p[3] = {x - origin[0], y - origin[1], z - origin[2]};
  switch (kind) {
    case ShapeKind::Box:
    case ShapeKind::Slab: {
      const double len[3] = {lx, ly, lz};
      double m = 1e300;
      for (int d = 0; d < 3; ++d) m = std::min(m, std::min(p[d], len[d] - p[d]));
      return m;
    }
    case ShapeKind::Cylinder:
      return std::min(radius - std::sqrt(p[0] * p[0] + p[1] * p[1]), std::min(p[2], height - p[2]));
    default:
      return radius - std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  }
}

bool Container::random_centre(Rng& rng, double r, double c[3]) const {
  switch (kind) {
    case ShapeKind::Box:
    case ShapeKind::Slab: {
      const double len[3] = {lx, ly, lz};
      for (int d = 0; d < 3; ++d) {
        if (len[d] < 2 * r) return false;
        c[d] = origin[d] + rng.uniform(r, len[d] - r);
      }
      return true;
    }
    case ShapeKind::Cylinder: {
      const double R = radius - r;
      if (R < 0 || height < 2 * r) return false;
      double u, v;
      do {  // rejection in the unit disc keeps the RNG stream portable
        u = rng.uniform(-1, 1);
        v = rng.uniform(-1, 1);
      } while (u * u + v * v > 1);
      c[0] = origin[0] + R * u;
      c[1] = origin[1] + R * v;
      c[2] = origin[2] + rng.uniform(r, height - r);
      return true;
    }
    default: {
      const double R = radius - r;
      if (R < 0) return false;
      double u, v, w;
      do {
        u = rng.uniform(-1, 1);
        v = rng.uniform(-1, 1);
        w = rng.uniform(-1, 1);
      } while (u * u + v * v + w * w > 1);
      c[0] = origin[0] + R * u;
      c[1] = origin[1] + R * v;
      c[2] = origin[2] + R * w;
      return true;
    }
  }
}

}  // namespace dem_specimen
