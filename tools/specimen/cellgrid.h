// Uniform cell grid with spheres sorted cell by cell (contiguous slots), padded by one empty
// layer so that neighbour cells need no bounds checks. Cells are laid out in y-tiles
// (tile, z, y, x order) so that the cells around the one being visited stay in the L2 cache
// on large grids. Each candidate pair of nearby slots (a < b) is visited exactly once.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sphere.h"

namespace dem_specimen {

class CellGrid {
 public:
  // cell edge >= h over [lo, hi]; centres outside are clamped into the border cells.
  // The edge is enlarged if needed to keep the number of cells below ~4 n + 64.
  // tile_cells: cells per tile plane (nx times the tile width along y).
  void build(const Sphere* s, std::size_t n, const double lo[3], const double hi[3], double h,
             long tile_cells = 2048);
  // slot -> index of the sphere given to build(), cell by cell
  const std::vector<std::uint32_t>& order() const { return order_; }
  std::size_t size() const { return order_.size(); }

  // The neighbours of a cell that come later in slot order, as contiguous slot ranges:
  // the rest of the cell itself with the next cell along x, [a + 1, next_last), then up to
  // 5 rows of 3 cells (x - 1 .. x + 1) of other (y, z).
  struct View {
    std::uint32_t first, last;  // slots of the cell
    std::uint32_t next_last;    // end of the next cell along x
    int nrows;
    std::uint32_t row_first[5], row_last[5];
  };
  // f(const View&) for every non-empty cell, in slot order
  template <class F>
  void for_each_cell(F&& f) const {
    View v;
    long base[5];
    for (long t = 0; t < ntiles_; ++t) {
      const long y0 = std::max(1L, t * tile_), y1 = std::min(ny_ - 1, (t + 1) * tile_);
      for (long z = 1; z + 1 < nz_; ++z)
        for (long y = y0; y < y1; ++y) {
          v.nrows = forward_rows(y, z, base);
          const long c0 = nx_ * (y + ny_ * z);
          for (long x = 1; x + 1 < nx_; ++x) {
            const long c = c0 + x;
            v.first = begin(c);
            v.last = end(c);
            if (v.first == v.last) continue;
            v.next_last = end(c + 1);
            for (int k = 0; k < v.nrows; ++k) {
              v.row_first[k] = begin(base[k] + x - 1);
              v.row_last[k] = end(base[k] + x + 1);
            }
            f(v);
          }
        }
    }
  }

  // begin(a) once per slot a, in increasing order, then pair(a, b) for its later neighbours
  template <class Begin, class Pair>
  void for_each_pair(Begin&& begin_slot, Pair&& pair) const {
    for_each_cell([&](const View& v) {
      for (std::uint32_t a = v.first; a < v.last; ++a) {
        begin_slot(a);
        for (std::uint32_t b = a + 1; b < v.next_last; ++b) pair(a, b);
        for (int k = 0; k < v.nrows; ++k)
          for (std::uint32_t b = v.row_first[k]; b < v.row_last[k]; ++b) pair(a, b);
      }
    });
  }
  template <class Pair>
  void for_each_pair(Pair&& pair) const {
    for_each_pair([](std::uint32_t) {}, pair);
  }

 private:
  // slots of cell c (linear index x + nx (y + ny z)); the cells of a row along x are
  // consecutive in slot order, so [begin(c - 1), end(c + 1)) is a row of three
  std::uint32_t begin(long c) const { return first_[rank_[c]]; }
  std::uint32_t end(long c) const { return first_[rank_[c] + 1]; }
  long tile_of(long y) const { return y / tile_; }
  // linear index of the x = 0 cell of each row (y', z') next to (y, z) that comes later
  int forward_rows(long y, long z, long* base) const;

  long nx_ = 0, ny_ = 0, nz_ = 0;     // padded dimensions
  long tile_ = 1, ntiles_ = 0;        // tile width along y (padded cells), number of tiles
  std::vector<std::uint32_t> rank_;   // linear cell index -> position in slot order
  std::vector<std::uint32_t> first_;  // by rank: first slot (size ncell + 1)
  std::vector<std::uint32_t> order_;
  std::vector<std::uint32_t> cell_, fill_;  // scratch, kept between builds
};

}  // namespace dem_specimen
