// The fused colour-fill kernel for the SSE2 baseline (the x86-64 default).
#include "pipeline/kernels/fused_fill_impl.h"

namespace d3d8cpu::pipeline::kernels {

FusedKernelPair fusedKernelsSse2(bool alpha, FusedBlend blend, FusedDepth depth) {
    return kernelsFor(alpha, blend, depth);
}

}  // namespace d3d8cpu::pipeline::kernels
