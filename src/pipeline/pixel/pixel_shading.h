// Pixel shading for the fixed-function pipeline: texture sampling, the
// texture-stage combiner, the specular add and fog blending, over a batch of
// 16 pixels. The kernels are chosen once per draw, in the constructor.
#pragma once

#include <array>
#include <type_traits>

#include "pipeline/pixel/fog_blend.h"
#include "pipeline/pixel/pixel_batch.h"
#include "pipeline/pixel/pixel_state.h"
#include "pipeline/pixel/texture_combiner.h"
#include "pipeline/pixel/texture_sampler.h"

namespace d3d8cpu::pipeline {

class PixelShading {
public:
    // `state` must outlive this object (it belongs to the frozen draw).
    explicit PixelShading(const PixelState& state);

    // Writes batch.color for every lane from the batch's interpolated inputs.
    // Every lane is shaded (uncovered lanes of a quad feed the derivatives).
    void shade(PixelBatch& batch) const;

private:
    // One stage of the cascade, resolved once per draw.
    struct StagePlan {
        TextureOp colorOp = TextureOp::Disable;
        TextureOp alphaOp = TextureOp::Disable;
        OpFn colorFn = nullptr;
        OpFn alphaFn = nullptr;
        OpFactor colorFactor = OpFactor::None;
        OpFactor alphaFactor = OpFactor::None;
        StageArg colorArg[3];
        StageArg alphaArg[3];
        unsigned colorArgs = 0;  // bit i: ARGi is read
        unsigned alphaArgs = 0;
        bool toTemp = false;

        bool samples = false;  // a texture is bound and read
        SamplerBinding binding;
        SampleBatchFn sampler = nullptr;
        int8_t projectComponent = -1;

        bool bump = false;           // BUMPENVMAP or BUMPENVMAPLUMINANCE: perturbs the next stage
        bool bumpLuminance = false;  // BUMPENVMAPLUMINANCE: also scales the next stage's texture
        float bumpMatrix[4] = {0, 0, 0, 0};
        float luminanceScale = 0, luminanceOffset = 0;
    };

    const PixelState& m_state;
    // Built for the stages before the first DISABLE only: a plan holds a
    // SamplerBinding of several hundred bytes, and zeroing all eight per
    // draw was most of the constructor's time (small_draws).
    union PlanSlot {
        PlanSlot() {}
        StagePlan plan;
    };
    static_assert(std::is_trivially_destructible_v<StagePlan>);
    std::array<PlanSlot, kMaxTextureStages> m_plans;
    unsigned m_stageCount = 0;  // stages before the first COLOROP DISABLE
    bool m_usesTemp = false;         // a stage reads or writes TEMP
    bool m_usesPreModulate = false;  // a stage is PREMODULATE
    alignas(64) LaneArray m_textureFactor[4];
    FogFn m_fog = nullptr;
};

}  // namespace d3d8cpu::pipeline
