// The plain data the fused colour-fill kernels read, and the per-ISA entry
// points that hand out their template instances. Only plain structs here (no
// inline functions), so the -mavx2 object instantiates nothing that another
// object also defines.
#pragma once

#include <cstdint>

#include "pipeline/pixel/sampler_fast_kernels.h"
#include "pipeline/raster/plane.h"

namespace d3d8cpu::pipeline::kernels {

// The blend keys the fused kernel handles (BLENDOP ADD); anything else takes
// the generic path.
enum class FusedBlend : uint8_t { Off, SrcAlphaInvSrcAlpha, SrcAlphaOne, OneOne };

// The depth keys: a 24-bit depth in bits 31:8 of a 32-bit pixel (D24S8,
// D24X8, D24X4S4), LESS or LESSEQUAL, written or not.
enum class FusedDepth : uint8_t { None, Less, LessEqual, LessNoWrite, LessEqualNoWrite };

// The texture stage of the textured fill: none (the colour fill), or stage 0
// MODULATE(TEXTURE, DIFFUSE) sampled from one A8R8G8B8 / X8R8G8B8 level,
// point or bilinear, both axes wrapped (power-of-two sizes) or clamped.
// LinearAlpha is Linear on a level whose texels all have one colour: the
// four texels' alphas come from FusedTexture::alphaQuads in one load.
enum class FusedFilter : uint8_t { None, Point, Linear, LinearAlpha };

// The widest span of columns one kernel call covers (a tile's width).
constexpr int32_t kFusedMaxColumns = 64;

// q(px, py) = a + dadx * (px - x0) + dady * (py - y0): set-up's planes,
// read where set-up wrote them.
using FusedPlane = raster::Plane;

// The planes a kernel reads, as indices into FusedTriangle::planes through
// FusedTriangle::slots: diffuse r, g, b, a, 1/w, depth, stage 0's u and v,
// stage 1's u and v, specular r, g, b, fog.
constexpr unsigned kSlotDiffuse = 0, kSlotRhw = 4, kSlotDepth = 5, kSlotU = 6, kSlotV = 7, kSlotU1 = 8, kSlotV1 = 9,
                   kSlotSpecular = 10, kSlotFog = 13, kSlotCount = 14;

struct FusedQuadShading;

// One triangle clipped to a rectangle of at most kFusedMaxColumns columns.
struct FusedTriangle {
    // The edges that cross the rectangle (edges inside everywhere are left
    // out): pixel (x, y) is inside when edgeC + edgeDx * y - edgeDy * x >= 0;
    // for the quad kernels, the entries past edgeCount are 0 (inside
    // everywhere).
    int64_t edgeC[3];
    int32_t edgeDx[3], edgeDy[3];
    uint32_t edgeCount;
    // The quad kernels only: the covered pixels set-up recorded for a small
    // triangle (PrimitiveSetup::smallCoverage) inside the rectangle, bit
    // 8 * (y - (top & ~1)) + x - (left & ~1); 0 where the edges decide.
    uint64_t coverage;

    int32_t left, top, right, bottom;  // right and bottom exclusive
    float x0, y0;                      // the planes' reference point
    // Plane k of the kernel is planes[slots[k]] (set-up's planes of the
    // primitive, indexed per draw, or a copy where a value is absent). A
    // channel that does not vary (flat shading, absent diffuse) has the plane
    // {value, 0, 0} and smooth false, never divided by w.
    const FusedPlane* planes;
    const uint16_t* slots;
    bool smooth[4];
    // The quad kernels only: whether specular r, g, b and fog vary.
    bool specularSmooth[3];
    bool fogSmooth;
    const FusedQuadShading* quads;  // what the quad kernels shade
};

// The sampled level and the alpha rule of the textured kernels, as the fast
// sampler addresses it (sampler_fast_kernels.h's Level).
struct FusedTexture {
    const uint8_t* bits;
    uint32_t pitch;
    int32_t width, height;
    int32_t maskU, maskV;  // size - 1 (wrapping needs power-of-two sizes)
    int32_t alphaOr;       // 0xFF for X8R8G8B8 (alpha reads 255), else 0
    bool textureAlpha;     // alpha = texture alpha times ...
    bool diffuseAlpha;     // ... diffuse alpha (either or both)
    // FusedFilter::LinearAlpha only: per texel (x, y), the alphas of
    // (x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1) after addressing, in
    // bytes 0 to 3 of alphaQuads[y << alphaShift | x] (clamped: x and y are
    // one more, from -1 on); colour[] is every texel's r, g, b over 255.
    const uint32_t* alphaQuads;
    int32_t alphaShift;
    float colour[3];
};

// A texture stage as the quad kernels sample it: the fast sampler's levels
// and level-of-detail rule (texture_lod.cpp, sampler_fast_argb8.cpp).
struct FusedStageTexture {
    static constexpr unsigned kMaxLevels = 16;
    fast::Level levels[kMaxLevels];
    uint32_t firstLevel, lastLevel;
    float width0, height0;  // level 0's size: the derivatives' scale
    float lodBias;
    bool needsLod;  // MIPFILTER not NONE, or MAG and MIN differ in being POINT
    bool magLinear, minLinear;
    uint8_t mipFilter;  // 0 NONE, 1 POINT, 2 LINEAR
    bool clamp;         // both axes CLAMP (else both WRAP, power-of-two sizes)
    bool opaque;        // X8R8G8B8, or no one reads the stage's texture alpha: alpha reads 255
};

// What the quad kernels shade: stage 0 MODULATE(TEXTURE, DIFFUSE) (alpha as
// FusedTexture's flags), optionally stage 1 MODULATE or MODULATE2X(TEXTURE,
// CURRENT) with ALPHAOP DISABLE, the specular add, vertex fog; then the
// output of FusedKey's blend into an 8:8:8:8 target.
struct FusedQuadShading {
    FusedStageTexture stage[2];
    bool secondStage;
    bool modulate2x;  // stage 1's operation (else MODULATE)
    bool specular;
    bool fog;
    float fogColor[3];
    bool alphaTarget;  // A8R8G8B8 (else X8R8G8B8)
    FusedBlend blend;
};

struct FusedTarget {
    uint8_t* color;  // pixel (0, 0) of the X8R8G8B8 / A8R8G8B8 render target
    uint32_t pitch;
    uint8_t* depth;  // pixel (0, 0) of the depth buffer, with a depth key
    uint32_t depthPitch;
    FusedTexture texture;  // textured kernels only (the quad kernels: stage 0's alpha flags)
};

using FusedTriangleFn = void (*)(const FusedTarget& target, const FusedTriangle& triangle);

// The quad kernels' covered pixels that passed the depth test, queued
// until eight of one plan are there (fused_quads_avx2.cpp): their
// positions and level fractions, their plans' keys (both stages). Lanes
// [0, previous) are pixels of the piece before (`previousTriangle`,
// FusedQuadCarry), the rest the current piece's.
// (No initialisers on the arrays: a kernel's own queue is zeroed register
// by register, an aggregate initialisation became a rep stos per piece.)
struct FusedPixelQueue {
    alignas(32) int32_t x[8];
    alignas(32) int32_t y[8];
    alignas(32) float fraction0[8];
    alignas(32) float fraction1[8];
    uint32_t plan0 = 0, plan1 = 0;
    uint32_t count = 0, previous = 0;
    const FusedTriangle* previousTriangle = nullptr;
};

// The quad kernels' queue carried from one triangle piece to the next of
// the same tile and draw (blending off: no pixel reads a colour, so a
// piece's pixels may be written with the next piece's, before them in the
// same register), so that a piece's last pixels need not fill a register
// of their own. The queued pixels are `queued`'s, the first
// queue.previous of them `previous`'s (of `previous` only its planes and
// reference point are kept, of `queued` what the shading reads); `flush`
// shades and writes them (count 0 after). Whoever hands pieces to the
// kernels flushes before anything else writes the tile's colours and
// before the tile is done (FusedFill::finish).
struct FusedQuadCarry {
    FusedPixelQueue queue;
    FusedTriangle queued{}, previous{};
    const FusedTarget* target = nullptr;
    void (*flush)(FusedQuadCarry& carry) = nullptr;
};
using FusedQuadFn = void (*)(const FusedTarget& target, const FusedTriangle& triangle, FusedQuadCarry* carry);
struct FusedQuadKernelPair {
    FusedQuadFn affine;
    FusedQuadFn perspective;
};

struct FusedKernelPair {
    FusedTriangleFn affine;       // planes hold the values (w equal at every vertex)
    FusedTriangleFn perspective;  // planes hold value / w
};

// The instances for a key, one per instruction set; all give the same bits.
// Textured keys (filter not None) exist for depth None only, and in the AVX2
// build only (null elsewhere); `clamp` matters only for them.
struct FusedKey {
    bool alpha;  // A8R8G8B8 target (else X8R8G8B8)
    FusedBlend blend;
    FusedDepth depth;
    FusedFilter filter;
    bool clamp;
};
FusedKernelPair fusedKernelsSse2(const FusedKey& key);
FusedKernelPair fusedKernelsAvx2(const FusedKey& key);
FusedKernelPair fusedKernelsAvx512(const FusedKey& key);

// The quad kernels (fused_quads_avx2.cpp): every triangle as 2x2 quads, two
// per register, with the level of detail per quad -- the batch path's bits.
// AVX2 only (null without it in the build); depth keys as FusedKey's, the
// rest read from FusedTriangle::quads at run time.
FusedQuadKernelPair fusedQuadKernelsAvx2(FusedDepth depth);

}  // namespace d3d8cpu::pipeline::kernels
