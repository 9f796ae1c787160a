#include "gpu_dem/device.h"

#include <cuda_runtime.h>

namespace gpu_dem {

int device_count(std::string *why)
{
  int n = 0;
  cudaError_t err = cudaGetDeviceCount(&n);
  if (err != cudaSuccess) {
    if (why) *why = cudaGetErrorString(err);
    cudaGetLastError();    // clear the sticky error so later calls are not confused by it
    return 0;
  }
  if (n == 0 && why) *why = "no CUDA device";
  return n;
}

std::vector<DeviceInfo> devices()
{
  std::vector<DeviceInfo> out;
  int n = device_count();
  for (int i = 0; i < n; i++) {
    cudaDeviceProp p;
    if (cudaGetDeviceProperties(&p, i) != cudaSuccess) continue;
    out.push_back({i, p.name, p.major, p.minor, p.totalGlobalMem / (1024.0 * 1024.0 * 1024.0),
                   p.multiProcessorCount});
  }
  return out;
}

std::string runtime_version()
{
  return std::to_string(CUDART_VERSION / 1000) + "." + std::to_string((CUDART_VERSION % 1000) / 10);
}

}    // namespace gpu_dem
