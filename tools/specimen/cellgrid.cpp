#include "cellgrid.h"

#include <algorithm>
#include <cmath>

namespace dem_specimen {

void CellGrid::build(const Sphere* s, std::size_t n, const double lo[3], const double hi[3],
                     double h, long tile_cells) {
  double len[3];
  for (int d = 0; d < 3; ++d) len[d] = std::max(hi[d] - lo[d], 1e-300);
  long m[3];
  for (;;) {
    for (int d = 0; d < 3; ++d) m[d] = std::max(1L, static_cast<long>(std::floor(len[d] / h)));
    if (static_cast<double>(m[0]) * m[1] * m[2] <= 4.0 * n + 64) break;
    h *= 1.25;  // sparse points in a large region: fewer, larger cells
  }
  nx_ = m[0] + 2;
  ny_ = m[1] + 2;
  nz_ = m[2] + 2;
  // ~2048 cells per tile plane keep two planes of spheres and forces in L2
  tile_ = std::min(ny_, std::max(3L, tile_cells / nx_));
  ntiles_ = (ny_ + tile_ - 1) / tile_;
  const std::size_t ncell = static_cast<std::size_t>(nx_ * ny_ * nz_);

  // rank of each cell in (tile, z, y, x) order
  rank_.resize(ncell);
  std::uint32_t r = 0;
  for (long t = 0; t < ntiles_; ++t)
    for (long z = 0; z < nz_; ++z)
      for (long y = t * tile_; y < std::min(ny_, (t + 1) * tile_); ++y)
        for (long x = 0; x < nx_; ++x) rank_[x + nx_ * (y + ny_ * z)] = r++;

  double inv[3];
  for (int d = 0; d < 3; ++d) inv[d] = m[d] / len[d];
  cell_.resize(n);
  first_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const double p[3] = {s[i].x, s[i].y, s[i].z};
    long k[3];
    for (int d = 0; d < 3; ++d) {
      // truncation instead of floor: negative values are clamped to 0 anyway
      const long q = static_cast<long>((p[d] - lo[d]) * inv[d]);
      k[d] = (q < 0 ? 0 : q >= m[d] ? m[d] - 1 : q) + 1;
    }
    cell_[i] = rank_[k[0] + nx_ * (k[1] + ny_ * k[2])];
    ++first_[cell_[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) first_[c + 1] += first_[c];
  order_.resize(n);
  fill_.assign(first_.begin(), first_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[fill_[cell_[i]]++] = static_cast<std::uint32_t>(i);
}

int CellGrid::forward_rows(long y, long z, long* base) const {
  // a row (y', z') is later in slot order if its (tile, z, y) key is larger
  int n = 0;
  const long t = tile_of(y);
  for (long dz = -1; dz <= 1; ++dz)
    for (long dy = -1; dy <= 1; ++dy) {
      if (dy == 0 && dz == 0) continue;
      const long y2 = y + dy, z2 = z + dz, t2 = tile_of(y2);
      const bool later = t2 != t ? t2 > t : z2 != z ? z2 > z : y2 > y;
      if (later) base[n++] = nx_ * (y2 + ny_ * z2);
    }
  return n;
}

}  // namespace dem_specimen
