// Plane evaluation over the 16 lanes of a batch, included once per
// instruction set (batch_interpolator.cpp: SSE2, batch_interpolator_avx2.cpp:
// -mavx2). The same arithmetic for every lane -- a + dadx * fx + dady * fy in
// that order, then the division by the 1/w plane -- with correctly rounded
// operations only, so both builds give the same bits and results do not
// depend on how quads are grouped into batches. Internal linkage or
// simd8.h's per-ISA namespace only, so the builds share no definition.
#pragma once

#include <cstring>

#include "pipeline/output/sample_batch.h"
#include "pipeline/pixel/pixel_batch.h"
#include "pipeline/raster/interpolation_layout.h"
#include "pipeline/raster/primitive_setup.h"
#include "pipeline/vertex/simd8.h"

namespace d3d8cpu::pipeline::raster {
namespace {

using simd::F8;
using simd::I8;
using simd::splat;

constexpr unsigned kHalves = kBatchPixels / simd::kLanes;
static_assert(kHalves * simd::kLanes == kBatchPixels);

using Lanes = F8[kHalves];

D3D8CPU_SIMD_INLINE float* lanesOf(PixelBatch& batch, uint16_t target) {
    return reinterpret_cast<float*>(&batch) + target;
}

D3D8CPU_SIMD_INLINE void evaluate(const Plane& p, const Lanes& fx, const Lanes& fy, Lanes& out) {
    for (unsigned h = 0; h < kHalves; ++h) out[h] = splat(p.a) + splat(p.dadx) * fx[h] + splat(p.dady) * fy[h];
}

D3D8CPU_SIMD_INLINE void store(float* out, const Lanes& v) {
    for (unsigned h = 0; h < kHalves; ++h) simd::store(out + h * simd::kLanes, v[h]);
}

D3D8CPU_SIMD_INLINE void interpolate(const PrimitiveSetup& primitive, const Plane* planes,
                                     const InterpolationLayout& layout, const RasterState& state, PixelBatch& batch,
                                     SampleBatch& samples) {
    Lanes fx, fy;
    for (unsigned h = 0; h < kHalves; ++h) {
        I8 x, y;
        std::memcpy(&x, batch.x + h * simd::kLanes, sizeof x);
        std::memcpy(&y, batch.y + h * simd::kLanes, sizeof y);
        fx[h] = __builtin_convertvector(x, F8) - splat(primitive.x0);
        fy[h] = __builtin_convertvector(y, F8) - splat(primitive.y0);
    }

    // Depth at each sample position, when the output stage tests it.
    const Plane depthPlane = planes[state.wDepth ? kRhwPlane : kDepthPlane];
    for (uint32_t s = 0; state.needsDepth && s < state.samples; ++s) {
        const SampleOffset o = state.sampleOffsets[s];
        Lanes depth;
        if (o.x == 0 && o.y == 0) {
            evaluate(depthPlane, fx, fy, depth);
        } else {
            const float ox = static_cast<float>(o.x) / kSubPixelScale, oy = static_cast<float>(o.y) / kSubPixelScale;
            Lanes sx, sy;
            for (unsigned h = 0; h < kHalves; ++h) {
                sx[h] = fx[h] + splat(ox);
                sy[h] = fy[h] + splat(oy);
            }
            evaluate(depthPlane, sx, sy, depth);
        }
        if (state.wDepth) {
            for (unsigned h = 0; h < kHalves; ++h) depth[h] = splat(state.wScale) / depth[h];
        }
        store(samples.depth[s], depth);
    }

    // Attributes at the pixel centres.
    const Plane* attributes = planes + kFirstAttributePlane;
    if (primitive.perspective) {
        Lanes w;
        evaluate(planes[kRhwPlane], fx, fy, w);
        for (unsigned h = 0; h < kHalves; ++h) w[h] = splat(1.0f) / w[h];
        for (unsigned k = 0; k < layout.smoothCount; ++k) {
            Lanes q;
            evaluate(attributes[k], fx, fy, q);
            for (unsigned h = 0; h < kHalves; ++h) q[h] = q[h] * w[h];
            store(lanesOf(batch, layout.components[k].target), q);
        }
    } else {
        for (unsigned k = 0; k < layout.smoothCount; ++k) {
            Lanes q;
            evaluate(attributes[k], fx, fy, q);
            store(lanesOf(batch, layout.components[k].target), q);
        }
    }
    for (unsigned k = layout.smoothCount; k < layout.count; ++k) {
        Lanes value;
        for (unsigned h = 0; h < kHalves; ++h) value[h] = splat(attributes[k].a);
        store(lanesOf(batch, layout.components[k].target), value);
    }
    if (layout.spriteCoordinates) {
        for (unsigned set = 1; set < kMaxTextureCoordinateSets; ++set) {
            std::memcpy(batch.texCoord[set][0], batch.texCoord[0][0], sizeof batch.texCoord[0][0]);
            std::memcpy(batch.texCoord[set][1], batch.texCoord[0][1], sizeof batch.texCoord[0][1]);
        }
    }
}

}  // namespace
}  // namespace d3d8cpu::pipeline::raster
