// Batch evaluation of the concrete-link law on the device: one thread per link, the same
// demc::concrete_link_step the CPU bond style calls. Used by the CPU/GPU equivalence test and
// as the building block of the device-resident step.
#ifndef GPU_DEM_LINK_EVAL_H
#define GPU_DEM_LINK_EVAL_H

#include "demc/concrete_link.h"

#include <string>

namespace gpu_dem {

// Advances n links by one step of size dt on the current CUDA device: state[] is updated in
// place and result[] filled. Returns an empty string on success, else the failing call/kernel
// and the CUDA error.
std::string eval_concrete_links(const demc::ConcreteParams &p, const demc::PairKin *kin,
                                demc::LinkState *state, demc::LinkResult *result, int n,
                                double dt);

}    // namespace gpu_dem
#endif
