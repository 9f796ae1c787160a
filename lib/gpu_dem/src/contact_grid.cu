// Contact detection on the device: DEs hashed into a uniform grid of cells no smaller than the
// largest cut-off (2 Rmax + skin), a stable radix sort by cell, the cell start table, and a
// search of the 27 neighbouring cells by each DE for partners of higher index (each pair once;
// demc/contact_grid.h, shared with the unit tests). The new list is written next to the old one, from which each pair takes over its
// contact history; pairs held by an intact link are kept as candidates flagged linked, so that a
// link removed later lets its pair touch at the next step, as fix update/special/bonds does on
// the CPU. Everything is deterministic: the same positions give the same list in the same order.
#include "engine_impl.cuh"

#include "demc/contact_grid.h"

#include <cub/cub.cuh>

namespace gpu_dem {

namespace {
  using namespace detail;

  constexpr int MAXC = demc::GRID_MAXC;
  using demc::cell_hash;
  using demc::cell_of;
  using Grid = demc::GridView;

  __global__ void k_hash(int n, const double *x, double inv, unsigned mask, unsigned *hash,
                         int *idx, DevStatus *st)
  {
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= n) return;
    int c[3] = {0, 0, 0};
    if (!cell_of(x, i, inv, c)) {
      st->error = 4;
      st->error_index = i;
      c[0] = c[1] = c[2] = 0;
    }
    hash[i] = cell_hash(c[0], c[1], c[2], mask);
    idx[i] = i;
  }

  // start table of sorted keys (demc::key_starts_at)
  __global__ void k_key_starts(int m, const unsigned *keys, int nkeys, int *start)
  {
    const int p = blockIdx.x * blockDim.x + threadIdx.x;
    if (p < m) demc::key_starts_at(p, keys, m, nkeys, start);
  }

  __global__ void k_count(int n, Grid g, const double *x, const double *radius, int *count,
                          DevStatus *st)
  {
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= n) return;
    int list[MAXC];
    bool over = false;
    count[i] = demc::grid_partners(i, g, x, radius, list, over);
    if (over && st->error != 4) {    // a non-finite position is the cause to report
      st->error = 3;
      st->error_index = i;
    }
  }

  struct OldList {
    const int *gstart, *cb, *touch;
    const double *fs;
  };
  struct LinkLists {
    const int *start, *entry, *i1, *i2, *type;
    int *cand;
  };

  __global__ void k_fill(int n, Grid g, const double *x, const double *radius, const int *off,
                         OldList old, LinkLists L, int *ca, int *cb, int *cown, double *cfs,
                         int *ctouch, int *clinked)
  {
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= n) return;
    int list[MAXC];
    bool over = false;
    const int u = demc::grid_partners(i, g, x, radius, list, over);
    const int o = off[i];
    int q0 = old.gstart[i];
    const int q1 = old.gstart[i + 1];
    for (int k = 0; k < u; k++) {
      const int j = list[k], c = o + k;
      ca[c] = i;
      cb[c] = j;
      cown[c] = 1;
      // the history of the same pair in the old list (both sorted by partner: one merge pass)
      double f0 = 0.0, f1 = 0.0, f2 = 0.0;
      int touch = 0;
      while (q0 < q1 && old.cb[q0] < j) q0++;
      if (q0 < q1 && old.cb[q0] == j) {
        f0 = old.fs[3 * q0];
        f1 = old.fs[3 * q0 + 1];
        f2 = old.fs[3 * q0 + 2];
        touch = old.touch[q0];
      }
      cfs[3 * c] = f0;
      cfs[3 * c + 1] = f1;
      cfs[3 * c + 2] = f2;
      ctouch[c] = touch;
      int linked = 0;
      for (int e = L.start[i]; e < L.start[i + 1]; e++) {
        const int l = L.entry[e] >> 1;
        if (L.type[l] <= 0) continue;
        const int partner = (L.entry[e] & 1) ? L.i1[l] : L.i2[l];
        if (partner != j) continue;
        linked = 1;
        L.cand[l] = c;
      }
      clinked[c] = linked;
    }
  }

  // keys (DE) and values (c << 1 | end) of both ends of every pair, in pair order
  __global__ void k_pair_ends(int m, const int *ca, const int *cb, unsigned *keys, int *vals)
  {
    const int c = blockIdx.x * blockDim.x + threadIdx.x;
    if (c >= m) return;
    keys[2 * c] = (unsigned) ca[c];
    vals[2 * c] = c << 1;
    keys[2 * c + 1] = (unsigned) cb[c];
    vals[2 * c + 1] = (c << 1) | 1;
  }

  int bits_for(long long n)
  {
    int b = 1;
    while ((1LL << b) < n + 1) b++;
    return b;
  }
}    // namespace

// stable radix sort of (key, value) pairs on the engine's stream, with its scratch space
void Engine::Impl::sort_pairs(const unsigned *kin, unsigned *kout, const int *vin, int *vout,
                              int m, int bits)
{
  Impl &D = *this;
  size_t need = 0;
  check(cub::DeviceRadixSort::SortPairs(nullptr, need, kin, kout, vin, vout, m, 0, bits,
                                        D.stream),
        "cub radix sort (size)");
  D.cubtmp.reserve(need + 1, "cudaMalloc sort scratch");
  check(cub::DeviceRadixSort::SortPairs(D.cubtmp.p, need, kin, kout, vin, vout, m, 0, bits,
                                        D.stream),
        "cub radix sort");
}

// cstart/centry of the deterministic gather for the current list, built on the device: both
// ends of every pair sorted (stably) by DE, so each DE sums its pairs in ascending order
void Engine::Impl::device_contact_csr()
{
  const int m = 2 * nc;
  cstart.reserve(nall + 1, "cudaMalloc contact lists");
  centry.reserve(m > 0 ? m : 1, "cudaMalloc contact lists");
  if (m == 0) {
    check(cudaMemsetAsync(cstart.p, 0, (nall + 1) * sizeof(int), stream), "contact lists");
    return;
  }
  ckey.reserve(m, "cudaMalloc contact keys");
  ckey_s.reserve(m, "cudaMalloc contact keys");
  cval.reserve(m, "cudaMalloc contact keys");
  k_pair_ends<<<blocks(nc), BLOCK, 0, stream>>>(nc, ca.p, cb.p, ckey.p, cval.p);
  check_kernel("k_pair_ends (contact lists)");
  sort_pairs(ckey.p, ckey_s.p, cval.p, centry.p, m, bits_for(nall));
  k_key_starts<<<blocks(m), BLOCK, 0, stream>>>(m, ckey_s.p, nall, cstart.p);
  check_kernel("k_key_starts (contact lists)");
}

int Engine::Impl::rebuild_contacts(int &bad_index)
{
  bad_index = -1;
  const int n = nall;
  unsigned T = 1024;
  while (T < 2u * (unsigned) n) T <<= 1;
  Grid g;
  g.inv = 1.0 / (2.0 * rmax + s.skin);
  g.skin = s.skin;
  g.mask = T - 1;
  const int tbits = bits_for(T - 1);

  ghash.reserve(n + 1, "cudaMalloc grid");
  ghash_s.reserve(n + 1, "cudaMalloc grid");
  gidx.reserve(n + 1, "cudaMalloc grid");
  gidx_s.reserve(n + 1, "cudaMalloc grid");
  cellstart.reserve(T + 1, "cudaMalloc cell table");
  ccount.reserve(n + 1, "cudaMalloc candidate counts");
  coff.reserve(n + 1, "cudaMalloc candidate counts");
  ogstart.reserve(n + 1, "cudaMalloc candidate counts");

  k_hash<<<blocks(n), BLOCK, 0, stream>>>(n, x.p, g.inv, g.mask, ghash.p, gidx.p, st.p);
  check_kernel("k_hash (contact grid)");
  if (n > 0) sort_pairs(ghash.p, ghash_s.p, gidx.p, gidx_s.p, n, tbits);
  if (n == 0)
    check(cudaMemsetAsync(cellstart.p, 0, (T + 1) * sizeof(int), stream), "cell table");
  else
    k_key_starts<<<blocks(n), BLOCK, 0, stream>>>(n, ghash_s.p, (int) T, cellstart.p);
  check_kernel("k_key_starts (cell table)");
  g.cellstart = cellstart.p;
  g.idx_s = gidx_s.p;

  // where each DE's pairs start in the old list (grouped by lower index, as this builds them)
  if (nc == 0) {
    check(cudaMemsetAsync(ogstart.p, 0, (n + 1) * sizeof(int), stream), "old list");
  } else {
    // the keys are ca itself: non-negative indices, the same bits as unsigned
    k_key_starts<<<blocks(nc), BLOCK, 0, stream>>>(nc, reinterpret_cast<const unsigned *>(ca.p),
                                                   n, ogstart.p);
    check_kernel("k_key_starts (old list)");
  }

  check(cudaMemsetAsync(ccount.p + n, 0, sizeof(int), stream), "candidate counts");
  k_count<<<blocks(n), BLOCK, 0, stream>>>(n, g, x.p, radius.p, ccount.p, st.p);
  check_kernel("k_count (contact candidates)");
  size_t need = 0;
  check(cub::DeviceScan::ExclusiveSum(nullptr, need, ccount.p, coff.p, n + 1, stream),
        "cub scan (size)");
  cubtmp.reserve(need + 1, "cudaMalloc scan scratch");
  check(cub::DeviceScan::ExclusiveSum(cubtmp.p, need, ccount.p, coff.p, n + 1, stream),
        "cub scan");
  int total = 0;
  check(cudaMemcpyAsync(&total, coff.p + n, sizeof(int), cudaMemcpyDeviceToHost, stream),
        "candidate total");
  check(cudaMemcpyAsync(h_st, st.p, sizeof(DevStatus), cudaMemcpyDeviceToHost, stream),
        "candidate status");
  check(cudaStreamSynchronize(stream), "contact detection (asynchronous kernel failure)");
  if (h_st->error == 3 || h_st->error == 4) {
    bad_index = h_st->error_index;
    return h_st->error == 3 ? -1 : -2;
  }

  const size_t m = total > 0 ? total : 1;
  ca2.reserve(m, "cudaMalloc contact candidates");
  cb2.reserve(m, "cudaMalloc contact candidates");
  cown2.reserve(m, "cudaMalloc contact candidates");
  ctouch2.reserve(m, "cudaMalloc contact candidates");
  clinked2.reserve(m, "cudaMalloc contact candidates");
  cfs2.reserve(3 * m, "cudaMalloc contact candidates");
  if (nl > 0) check(cudaMemsetAsync(lcand.p, 0xff, nl * sizeof(int), stream), "link candidates");
  OldList old{ogstart.p, cb.p, ctouch.p, cfs.p};
  LinkLists L{lstart.p, lentry.p, li1.p, li2.p, ltype.p, lcand.p};
  k_fill<<<blocks(n), BLOCK, 0, stream>>>(n, g, x.p, radius.p, coff.p, old, L, ca2.p, cb2.p,
                                          cown2.p, cfs2.p, ctouch2.p, clinked2.p);
  check_kernel("k_fill (contact candidates)");
  ca.swap(ca2);
  cb.swap(cb2);
  cown.swap(cown2);
  ctouch.swap(ctouch2);
  clinked.swap(clinked2);
  cfs.swap(cfs2);
  nc = total;
  ce_el.reserve(m, "cudaMalloc contact energies");
  check(cudaMemsetAsync(ce_el.p, 0, m * sizeof(double), stream), "contact energies");
  if (s.deterministic) {
    cout.reserve(m, "cudaMalloc contact results");
    device_contact_csr();
  }
  // the displacement check starts again from here
  check(cudaMemcpyAsync(xhold.p, x.p, 3 * (size_t) nlocal * sizeof(double),
                        cudaMemcpyDeviceToDevice, stream),
        "xhold");
  check(cudaMemsetAsync(&st.p->reneighbor, 0, sizeof(int), stream), "reset flag");
  generation++;
  return nc;
}

int Engine::rebuild_contacts(int &bad_index)
{
  if (d->nall != d->nlocal)
    throw std::runtime_error("contact detection on the device needs a rank without ghost DEs");
  return d->rebuild_contacts(bad_index);
}

void Engine::download_contact_list(std::vector<int> &a, std::vector<int> &b,
                                   std::vector<double> &fs, std::vector<int> &touch)
{
  const int nc = d->nc;
  a.resize(nc);
  b.resize(nc);
  fs.resize(3 * (size_t) nc);
  touch.resize(nc);
  download_contacts(fs.data(), touch.data());    // synchronises first
  d->ca.download(a.data(), nc, "download contact list");
  d->cb.download(b.data(), nc, "download contact list");
}

}    // namespace gpu_dem
