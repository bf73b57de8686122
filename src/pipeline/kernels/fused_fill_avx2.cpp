// The fused colour-fill kernel built with -mavx2 (chosen at run time): the
// same source as the SSE2 one, eight lanes per register instead of two
// halves, so the same bits.
#include "pipeline/kernels/fused_fill_impl.h"

namespace d3d8cpu::pipeline::kernels {

FusedKernelPair fusedKernelsAvx2(const FusedKey& key) { return kernelsFor(key); }

}  // namespace d3d8cpu::pipeline::kernels
