// The output stage of a draw: alpha test, stencil and depth, blending, write
// masks and the store, for each batch. The kernel is chosen once per draw from
// the state that matters: a templated fast path for the common keys, else the
// generic kernel (every state; the oracle the fast paths are tested against).
#pragma once

#include <cstdint>

#include "format/depth_stencil.h"
#include "pipeline/output/output_state.h"
#include "pipeline/output/sample_batch.h"
#include "pipeline/pixel/pixel_batch.h"

namespace d3d8cpu::pipeline::output {

// The draw's output state resolved for the kernels: base pointers, the
// depth-stencil fields, effective tests and masks.
struct OutputContext {
    const OutputState* state = nullptr;
    uint32_t samples = 1;
    uint32_t sampleMask = 1;  // bit s: sample s may be written

    uint8_t* color = nullptr;
    uint32_t colorPitch = 0;
    size_t colorSamplePitch = 0;
    uint32_t colorBytes = 0;
    const format::FormatInfo* colorFormat = nullptr;
    uint32_t colorWriteBits = 0;  // pixel bits COLORWRITEENABLE lets through
    uint32_t colorPixelBits = 0;  // every bit of a pixel
    float ditherScale[4] = {};    // 1 / (2^bits - 1) of channels dithered, else 0

    uint8_t* depth = nullptr;
    uint32_t depthPitch = 0;
    uint32_t depthWidth = 0, depthHeight = 0;
    size_t depthSamplePitch = 0;
    format::DepthStencilFields fields{};
    bool depthTest = false, depthWrite = false, stencil = false;
    uint32_t stencilRef = 0, stencilMask = 0, stencilWriteMask = 0;  // within the stencil bits
};

using OutputKernel = void (*)(const OutputContext& context, const PixelBatch& batch, const SampleBatch& samples);

OutputContext makeOutputContext(const OutputState& state);

// Every state; per-batch switches around per-lane loops.
void genericOutput(const OutputContext& context, const PixelBatch& batch, const SampleBatch& samples);
// The fast path for the context's key, or null if it has none.
OutputKernel fastOutputKernel(const OutputContext& context);

class OutputStage {
public:
    // `generic` forces the generic kernel (the reference device, and tests).
    explicit OutputStage(const OutputState& state, bool generic = false);

    void process(const PixelBatch& batch, const SampleBatch& samples) const { m_kernel(m_context, batch, samples); }
    bool fastPath() const { return m_kernel != &genericOutput; }

private:
    OutputContext m_context;
    OutputKernel m_kernel;
};

}  // namespace d3d8cpu::pipeline::output
