// The fused colour-fill kernel for the SSE2 baseline (the x86-64 default).
#include "pipeline/kernels/fused_fill_impl.h"

namespace d3d8cpu::pipeline::kernels {

FusedKernelPair fusedKernelsSse2(const FusedKey& key) { return kernelsFor(key); }

}  // namespace d3d8cpu::pipeline::kernels
