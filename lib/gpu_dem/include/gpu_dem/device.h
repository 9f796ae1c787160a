// Host-side queries of the CUDA devices (runtime API only; safe without a driver).
#ifndef GPU_DEM_DEVICE_H
#define GPU_DEM_DEVICE_H
#include <string>
#include <vector>

namespace gpu_dem {

struct DeviceInfo {
  int index;
  std::string name;
  int cc_major, cc_minor;
  double mem_gib;
  int sm_count;
};

// Number of usable CUDA devices; 0 (never an exception) when there is no device or no driver.
// 'why' receives the CUDA runtime's reason when the count is 0.
int device_count(std::string *why = nullptr);
std::vector<DeviceInfo> devices();
// CUDA runtime version the library was built with, as "major.minor".
std::string runtime_version();

}    // namespace gpu_dem
#endif
