// The SSE2 and AVX2 builds of the batch interpolator give the same bits:
// random planes, positions, sample offsets, w-buffer and flat components.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "pipeline/raster/batch_interpolator.h"

namespace d3d8cpu::pipeline::test {
namespace {

TEST(BatchInterpolatorSimd, Avx2GivesTheSse2Bits) {
    if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "no AVX2 on this CPU";
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> value(-3.0f, 3.0f), slope(-0.05f, 0.05f), rhw(0.2f, 2.0f);
    std::uniform_int_distribution<int32_t> position(0, 2047), offset(-100, 100);
    for (int round = 0; round < 200; ++round) {
        raster::PrimitiveSetup p{};
        p.kind = raster::PrimitiveKind::Triangle;
        p.perspective = round % 2 == 0;
        p.planes = 0;
        p.x0 = value(rng) * 100.0f;
        p.y0 = value(rng) * 100.0f;
        raster::Plane planes[2 + 12];
        for (raster::Plane& q : planes) q = raster::Plane{value(rng), slope(rng), slope(rng)};
        planes[raster::kRhwPlane].a = rhw(rng);

        raster::InterpolationLayout layout;
        const PixelBatch probe{};
        const auto base = reinterpret_cast<const float*>(&probe);
        const float* targets[12] = {probe.diffuse[0], probe.diffuse[1], probe.diffuse[2], probe.diffuse[3],
                                    probe.specular[0], probe.specular[1], probe.fog, probe.texCoord[0][0],
                                    probe.texCoord[0][1], probe.texCoord[1][0], probe.texCoord[1][1],
                                    probe.texCoord[2][0]};
        for (unsigned k = 0; k < 12; ++k) {
            layout.components[k] = raster::InterpolatedComponent{uint8_t(4 + k), uint16_t(targets[k] - base)};
        }
        layout.count = 12;
        layout.smoothCount = uint8_t(round % 3 == 0 ? 8 : 12);

        RasterState state;
        state.samples = round % 4 == 1 ? 4 : 1;
        state.wDepth = round % 5 == 2;
        state.wScale = 0.75f;
        for (SampleOffset& o : state.sampleOffsets) o = SampleOffset{int16_t(offset(rng)), int16_t(offset(rng))};

        PixelBatch sse{}, avx{};
        SampleBatch sseSamples{}, avxSamples{};
        for (unsigned i = 0; i < kBatchPixels; ++i) {
            sse.x[i] = avx.x[i] = position(rng);
            sse.y[i] = avx.y[i] = position(rng);
        }
        raster::interpolateBatchSse2(p, planes, layout, state, sse, sseSamples);
        raster::interpolateBatchAvx2(p, planes, layout, state, avx, avxSamples);
        ASSERT_EQ(std::memcmp(&sse, &avx, sizeof sse), 0) << "round " << round;
        ASSERT_EQ(std::memcmp(&sseSamples, &avxSamples, sizeof sseSamples), 0) << "round " << round;
    }
}

}  // namespace
}  // namespace d3d8cpu::pipeline::test
