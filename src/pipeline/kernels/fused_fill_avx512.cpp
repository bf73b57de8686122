// The fused colour-fill kernel built with -mavx512f -mavx512bw -mavx512vl
// -mavx512dq (chosen at run time): the same source as the SSE2 and AVX2
// builds, sixteen lanes per register, the same bits.
#include "pipeline/kernels/fused_fill_impl.h"

namespace d3d8cpu::pipeline::kernels {

FusedKernelPair fusedKernelsAvx512(const FusedKey& key) { return kernelsFor(key); }

}  // namespace d3d8cpu::pipeline::kernels
