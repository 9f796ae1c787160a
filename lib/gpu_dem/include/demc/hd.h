// Host-and-device basics for the DEMCONCRETE interaction laws: the DEMC_HD marker and a small
// 3-vector. Plain structs only (no LAMMPS types) so the same code runs in the CPU styles, the
// CUDA kernels and the unit tests.
#ifndef DEMC_HD_H
#define DEMC_HD_H

#include <cmath>

#if defined(__CUDACC__)
#define DEMC_HD __host__ __device__ __forceinline__
#else
#define DEMC_HD inline
#endif

namespace demc {

struct vec3 {
  double x, y, z;
};

DEMC_HD vec3 make_vec3(double x, double y, double z) { return vec3{x, y, z}; }
DEMC_HD vec3 operator+(vec3 a, vec3 b) { return vec3{a.x + b.x, a.y + b.y, a.z + b.z}; }
DEMC_HD vec3 operator-(vec3 a, vec3 b) { return vec3{a.x - b.x, a.y - b.y, a.z - b.z}; }
DEMC_HD vec3 operator-(vec3 a) { return vec3{-a.x, -a.y, -a.z}; }
DEMC_HD vec3 operator*(double s, vec3 a) { return vec3{s * a.x, s * a.y, s * a.z}; }
DEMC_HD double dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
DEMC_HD vec3 cross(vec3 a, vec3 b)
{
  return vec3{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
DEMC_HD double norm(vec3 a) { return sqrt(dot(a, a)); }

DEMC_HD double dmin(double a, double b) { return a < b ? a : b; }
DEMC_HD double dmax(double a, double b) { return a > b ? a : b; }

constexpr double PI = 3.14159265358979323846;

}    // namespace demc
#endif
