#include "gpu_dem/link_eval.h"

#include <cuda_runtime.h>

namespace gpu_dem {

__global__ void k_concrete_link_step(demc::ConcreteParams p, const demc::PairKin *kin,
                                     demc::LinkState *state, demc::LinkResult *result, int n,
                                     double dt)
{
  int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  demc::LinkState s = state[i];
  result[i] = demc::concrete_link_step(p, kin[i], s, dt);
  state[i] = s;
}

namespace {
  struct DeviceBuffer {
    void *ptr = nullptr;
    ~DeviceBuffer() { if (ptr) cudaFree(ptr); }
  };
  std::string fail(const char *what, cudaError_t err)
  {
    cudaGetLastError();
    return std::string(what) + ": " + cudaGetErrorString(err);
  }
}    // namespace

std::string eval_concrete_links(const demc::ConcreteParams &p, const demc::PairKin *kin,
                                demc::LinkState *state, demc::LinkResult *result, int n, double dt)
{
  if (n <= 0) return "";
  DeviceBuffer dk, ds, dr;
  cudaError_t err;
  if ((err = cudaMalloc(&dk.ptr, sizeof(demc::PairKin) * n)) != cudaSuccess) return fail("cudaMalloc(kin)", err);
  if ((err = cudaMalloc(&ds.ptr, sizeof(demc::LinkState) * n)) != cudaSuccess) return fail("cudaMalloc(state)", err);
  if ((err = cudaMalloc(&dr.ptr, sizeof(demc::LinkResult) * n)) != cudaSuccess) return fail("cudaMalloc(result)", err);
  if ((err = cudaMemcpy(dk.ptr, kin, sizeof(demc::PairKin) * n, cudaMemcpyHostToDevice)) != cudaSuccess)
    return fail("cudaMemcpy(kin)", err);
  if ((err = cudaMemcpy(ds.ptr, state, sizeof(demc::LinkState) * n, cudaMemcpyHostToDevice)) != cudaSuccess)
    return fail("cudaMemcpy(state)", err);
  const int block = 128;
  k_concrete_link_step<<<(n + block - 1) / block, block>>>(
      p, static_cast<const demc::PairKin *>(dk.ptr), static_cast<demc::LinkState *>(ds.ptr),
      static_cast<demc::LinkResult *>(dr.ptr), n, dt);
  if ((err = cudaGetLastError()) != cudaSuccess) return fail("kernel k_concrete_link_step launch", err);
  if ((err = cudaDeviceSynchronize()) != cudaSuccess) return fail("kernel k_concrete_link_step", err);
  if ((err = cudaMemcpy(state, ds.ptr, sizeof(demc::LinkState) * n, cudaMemcpyDeviceToHost)) != cudaSuccess)
    return fail("cudaMemcpy(state back)", err);
  if ((err = cudaMemcpy(result, dr.ptr, sizeof(demc::LinkResult) * n, cudaMemcpyDeviceToHost)) != cudaSuccess)
    return fail("cudaMemcpy(result back)", err);
  return "";
}

}    // namespace gpu_dem
