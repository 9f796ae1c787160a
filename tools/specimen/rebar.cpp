#include "rebar.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dem_specimen {

namespace {
const double kPi = 3.14159265358979323846;
}

double bar_length(const BarSpec& s) {
  const double d[3] = {s.b[0] - s.a[0], s.b[1] - s.a[1], s.b[2] - s.a[2]};
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

std::vector<Bar> layout_bars(const std::vector<BarSpec>& specs, const RebarOptions& opt,
                             const Container& c, std::vector<Sphere>& steel) {
  std::vector<Bar> bars;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const BarSpec& s = specs[k];
    auto fail = [&](const std::string& why) {
      throw std::invalid_argument("--rebar #" + std::to_string(k + 1) + ": " + why);
    };
    if (!(s.diameter > 0)) fail("diameter must be > 0");
    const double len = bar_length(s);
    if (!(len > 0)) fail("end points coincide");
    Bar bar;
    bar.spec = s;
    bar.radius = opt.de_radius > 0 ? opt.de_radius : 0.5 * s.diameter;
    const double target = opt.spacing > 0 ? opt.spacing : 2 * bar.radius;
    // DEs at both end points, spacing as close to the target as a whole number allows
    bar.count = std::max(2L, std::lround(len / target) + 1);
    bar.spacing = len / (bar.count - 1);
    bar.mass_per_length = opt.steel_density * kPi * s.diameter * s.diameter / 4;
    const double mass = bar.mass_per_length * bar.spacing;
    bar.density = mass / (4.0 / 3.0 * kPi * bar.radius * bar.radius * bar.radius);
    bar.first = static_cast<long>(steel.size());
    for (long i = 0; i < bar.count; ++i) {
      const double t = static_cast<double>(i) / (bar.count - 1);
      const Sphere sp{s.a[0] + t * (s.b[0] - s.a[0]), s.a[1] + t * (s.b[1] - s.a[1]),
                      s.a[2] + t * (s.b[2] - s.a[2]), bar.radius};
      if (c.depth(sp.x, sp.y, sp.z) < bar.radius * (1 - 1e-12)) {
        std::ostringstream os;
        os << "DE " << i + 1 << " at (" << sp.x << ", " << sp.y << ", " << sp.z << ") of radius "
           << bar.radius << " does not fit inside the " << c.name();
        fail(os.str());
      }
      steel.push_back(sp);
    }
    bars.push_back(bar);
  }
  return bars;
}

}  // namespace dem_specimen
