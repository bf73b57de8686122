// Resolving a draw's output state once (pointers, masks, effective tests) and
// choosing its kernel.
#include "pipeline/output/output_stage.h"

#include <algorithm>

namespace d3d8cpu::pipeline::output {
namespace {

uint32_t fieldBits(const format::FormatInfo& info, format::Channel channel) {
    for (uint32_t i = 0; i < info.fieldCount; ++i) {
        if (info.fields[i].channel == channel) return info.fields[i].bits;
    }
    return 0;
}

constexpr format::Channel kChannels[4] = {format::Channel::Red, format::Channel::Green, format::Channel::Blue,
                                          format::Channel::Alpha};

}  // namespace

OutputContext makeOutputContext(const OutputState& state) {
    OutputContext c;
    c.state = &state;
    c.samples = std::clamp<uint32_t>(state.color.samples, 1, kMaxSamples);
    // MULTISAMPLEMASK has no effect on a target with one sample.
    c.sampleMask = c.samples == 1 ? 1u : state.sampleMask & ((1u << c.samples) - 1);

    const format::FormatInfo& info = *state.color.format;
    c.color = state.color.bits();
    c.colorPitch = state.color.pitch;
    c.colorSamplePitch = state.color.samplePitch;
    c.colorFormat = &info;
    c.colorBytes = info.blockBytes;
    c.colorPixelBits = c.colorBytes >= 4 ? 0xFFFFFFFFu : (1u << (8 * c.colorBytes)) - 1;
    if ((state.colorWriteMask & 0xF) == 0xF) {
        c.colorWriteBits = c.colorPixelBits;
    } else {
        for (unsigned ch = 0; ch < 4; ++ch) {
            if (state.colorWriteMask & (1u << ch)) c.colorWriteBits |= format::channelMask(info, kChannels[ch]);
        }
    }
    if (state.dither) {
        for (unsigned ch = 0; ch < 4; ++ch) {
            const uint32_t bits = fieldBits(info, kChannels[ch]);
            if (bits > 0 && bits < 8) c.ditherScale[ch] = 1.0f / float((1u << bits) - 1);
        }
    }

    if (state.depthStencil) {
        c.fields = format::depthStencilFields(*state.depthStencil.format);
        c.depth = state.depthStencil.bits();
        c.depthPitch = state.depthStencil.pitch;
        c.depthWidth = state.depthStencil.width;
        c.depthHeight = state.depthStencil.height;
        c.depthSamplePitch = state.depthStencil.samplePitch;
        c.depthTest = state.depthTest;
        // D3D8 writes depth only while z-buffering is enabled.
        c.depthWrite = state.depthTest && state.depthWrite;
        // A buffer without stencil bits has no stencil test.
        c.stencil = state.stencil && c.fields.stencilBits > 0;
        c.stencilRef = state.stencilRef & c.fields.stencilMax;
        c.stencilMask = state.stencilMask & c.fields.stencilMax;
        c.stencilWriteMask = state.stencilWriteMask & c.fields.stencilMax;
    }
    return c;
}

OutputStage::OutputStage(const OutputState& state, bool generic) : m_context(makeOutputContext(state)) {
    const OutputKernel fast = generic ? nullptr : fastOutputKernel(m_context);
    m_kernel = fast ? fast : &genericOutput;
}

}  // namespace d3d8cpu::pipeline::output
