// The fast output kernels against the generic kernel, their oracle: for every
// fast key, random colours, depths, coverage and target contents give the
// same bytes in the colour and depth buffers.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "output_test_support.h"

namespace d3d8cpu::pipeline::test {
namespace {

using format::Format;

void randomize(RenderTargetView& v, std::mt19937& rng) {
    for (size_t i = 0; i < v.memory->size(); ++i) v.memory->data()[i] = uint8_t(rng());
}

RenderTargetView copyOf(const RenderTargetView& v) {
    RenderTargetView c = v;
    c.memory = core::ResourceMemory::allocate(v.memory->size());
    std::memcpy(c.memory->data(), v.memory->data(), v.memory->size());
    return c;
}

TEST(OutputFastPath, EveryFastKeyMatchesTheGenericKernel) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> unit(-0.1f, 1.1f);
    struct Depth {
        bool test;
        Format format;
        CompareFunc func;
        bool write;
    };
    const Depth depths[] = {{false, Format::D24S8, CompareFunc::Less, true},  {true, Format::D24S8, CompareFunc::Less, true},
                            {true, Format::D24S8, CompareFunc::LessEqual, true}, {true, Format::D24X8, CompareFunc::Less, false},
                            {true, Format::D24X4S4, CompareFunc::LessEqual, false}};
    const std::pair<BlendFactor, BlendFactor> blends[] = {{BlendFactor::One, BlendFactor::Zero},
                                                          {BlendFactor::SrcAlpha, BlendFactor::InvSrcAlpha},
                                                          {BlendFactor::SrcAlpha, BlendFactor::One},
                                                          {BlendFactor::One, BlendFactor::One}};
    int keys = 0;
    for (const Format color : {Format::A8R8G8B8, Format::X8R8G8B8}) {
        for (const Depth& depth : depths) {
            for (int b = 0; b < 4; ++b) {
                OutputState fast;
                fast.color = makeSurface(color, 8, 2, 0);
                fast.depthStencil = makeSurface(depth.format, 8, 2, 0);
                randomize(fast.color, rng);
                randomize(fast.depthStencil, rng);
                fast.depthTest = depth.test;
                fast.depthFunc = depth.func;
                fast.depthWrite = depth.write;
                fast.blend = b != 0;
                fast.srcBlend = blends[b].first;
                fast.destBlend = blends[b].second;
                OutputState generic = fast;
                generic.color = copyOf(fast.color);
                generic.depthStencil = copyOf(fast.depthStencil);
                const output::OutputStage fastStage(fast), genericStage(generic, true);
                ASSERT_TRUE(fastStage.fastPath()) << "key " << keys;
                ASSERT_FALSE(genericStage.fastPath());
                for (int round = 0; round < 50; ++round) {
                    const float c[4] = {unit(rng), unit(rng), unit(rng), unit(rng)};
                    Batches batch = uniformBatches(c, 0.5f, uint32_t(rng()) & 0xFFFF);
                    for (unsigned i = 0; i < kBatchPixels; ++i) {
                        for (unsigned ch = 0; ch < 4; ++ch) batch.pixels.color[ch][i] = unit(rng);
                        batch.samples.depth[0][i] = unit(rng);
                    }
                    fastStage.process(batch.pixels, batch.samples);
                    genericStage.process(batch.pixels, batch.samples);
                }
                ASSERT_EQ(std::memcmp(fast.color.memory->data(), generic.color.memory->data(), fast.color.memory->size()), 0)
                    << "colour, key " << keys;
                ASSERT_EQ(std::memcmp(fast.depthStencil.memory->data(), generic.depthStencil.memory->data(),
                                      fast.depthStencil.memory->size()),
                          0)
                    << "depth, key " << keys;
                ++keys;
            }
        }
    }
    EXPECT_EQ(keys, 40);
}

// Partially covered quads test their depth as whole quads only where all
// four pixels lie in the depth surface; on a 7x1 surface every quad has
// pixels outside it (the last column, the second row), and the covered
// lanes inside must still match the generic kernel (ASan catches a read
// past the surface).
TEST(OutputFastPath, PartialQuadsAtTheSurfaceEdgeMatchTheGenericKernel) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(-0.1f, 1.1f);
    for (const CompareFunc func : {CompareFunc::Less, CompareFunc::LessEqual}) {
        OutputState fast;
        fast.color = makeSurface(Format::X8R8G8B8, 7, 1, 0);
        fast.depthStencil = makeSurface(Format::D24S8, 7, 1, 0);
        randomize(fast.color, rng);
        randomize(fast.depthStencil, rng);
        fast.depthTest = true;
        fast.depthFunc = func;
        fast.depthWrite = true;
        OutputState generic = fast;
        generic.color = copyOf(fast.color);
        generic.depthStencil = copyOf(fast.depthStencil);
        const output::OutputStage fastStage(fast), genericStage(generic, true);
        ASSERT_TRUE(fastStage.fastPath());
        // Lanes in row 0 with x < 7: 0, 1, 4, 5, 8, 9, 12.
        const uint32_t inside = 0x1333;
        for (int round = 0; round < 50; ++round) {
            const float c[4] = {unit(rng), unit(rng), unit(rng), unit(rng)};
            Batches batch = uniformBatches(c, 0.5f, uint32_t(rng()) & inside);
            for (unsigned i = 0; i < kBatchPixels; ++i) batch.samples.depth[0][i] = unit(rng);
            fastStage.process(batch.pixels, batch.samples);
            genericStage.process(batch.pixels, batch.samples);
        }
        EXPECT_EQ(std::memcmp(fast.color.memory->data(), generic.color.memory->data(), fast.color.memory->size()), 0);
        EXPECT_EQ(std::memcmp(fast.depthStencil.memory->data(), generic.depthStencil.memory->data(),
                              fast.depthStencil.memory->size()),
                  0);
    }
}

TEST(OutputFastPath, OtherStatesTakeTheGenericKernel) {
    OutputState s;
    s.color = makeSurface(Format::A8R8G8B8, 8, 2, 0);
    s.depthStencil = makeSurface(Format::D24S8, 8, 2, 0);
    EXPECT_TRUE(output::OutputStage(s).fastPath());
    OutputState stencil = s;
    stencil.stencil = true;
    EXPECT_FALSE(output::OutputStage(stencil).fastPath());
    OutputState alpha = s;
    alpha.alphaTest = true;
    EXPECT_FALSE(output::OutputStage(alpha).fastPath());
    OutputState mask = s;
    mask.colorWriteMask = 0x7;
    EXPECT_FALSE(output::OutputStage(mask).fastPath());
    OutputState depth16 = s;
    depth16.depthStencil = makeSurface(Format::D16, 8, 2, 0);
    depth16.depthTest = true;
    EXPECT_FALSE(output::OutputStage(depth16).fastPath());
    OutputState rgb565 = s;
    rgb565.color = makeSurface(Format::R5G6B5, 8, 2, 0);
    EXPECT_FALSE(output::OutputStage(rgb565).fastPath());
}

}  // namespace
}  // namespace d3d8cpu::pipeline::test
