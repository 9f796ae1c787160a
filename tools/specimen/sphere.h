// The one sphere record used everywhere: centre and radius [m].
#pragma once

namespace dem_specimen {

struct Sphere {
  double x, y, z, r;
};

}  // namespace dem_specimen
