// The fused fill of a draw: triangles whose pixel colour is the interpolated
// diffuse colour, or (textured) stage 0 MODULATE(TEXTURE, DIFFUSE) of one
// A8R8G8B8 / X8R8G8B8 level without mipmapping, into an 8:8:8:8 target
// without stencil or alpha test, with no depth test or (untextured) LESS /
// LESSEQUAL on a 24-bit depth, opaque or with one of the common blends. Chosen
// once per draw; read-only afterwards, so every tile worker may share it.
#pragma once

#include <memory>
#include <optional>

#include "pipeline/draw_call.h"
#include "pipeline/kernels/fused_fill_kernel.h"
#include "pipeline/raster/interpolation_layout.h"
#include "pipeline/raster/primitive_setup.h"

namespace d3d8cpu::pipeline::kernels {

enum class FusedIsa : uint8_t { Sse2, Avx2, Avx512 };

// Whether this CPU (and its OS) runs `isa`.
bool cpuSupports(FusedIsa isa);

class FusedFill {
public:
    // The fused fill for `draw`, or nothing when its state needs the generic
    // path. `reference` (D3DDEVTYPE_REF, PixelState::genericKernels) always
    // gets nothing: the generic path is the oracle.
    static std::optional<FusedFill> choose(const DrawCall& draw, const raster::DrawInterpolation& interpolation,
                                           bool reference);

    // Draws the pixels of triangle `p` (planes at `planes`) inside `r` (one
    // tile, already inside the scissor), exactly those and with the colours
    // the batch path gives them; false (nothing drawn) when the rectangle is
    // too small to pay for the kernel's set-up: the batch path draws it.
    // `carry` (one per tile worker, or none): the quad kernels may leave a
    // piece's last pixels there, to be shaded with the next piece's; they
    // are written by the next piece, by a piece this call draws otherwise,
    // or by finish -- which the caller must call before anything else
    // writes the tile's colours and when the tile is done. Declining a
    // triangle (false), it writes them itself.
    bool triangle(const raster::PrimitiveSetup& p, const raster::Plane* planes, const PixelRect& r,
                  FusedQuadCarry* carry = nullptr) const;
    // Writes the pixels left in `carry`.
    static void finish(FusedQuadCarry& carry) {
        if (carry.queue.count != 0) carry.flush(carry);
    }

    // Rectangles of fewer pixels go to the batch path (measured on the
    // geometry scene's triangles of a few pixels: the batch path is faster
    // there; both give the same bits).
    static constexpr int32_t kMinPixels = 64;

    // Whether the quad kernels (mip-mapped, depth-tested, two-stage, fogged
    // textured draws; any triangle size) draw what the row kernels do not.
    bool quads() const { return m_quadKernels.affine != nullptr; }
    // Whether the row kernels (spans of rectangles of kMinPixels or more) draw.
    bool rows() const { return m_kernels.affine != nullptr; }
    // Whether the bilinear row kernels read a texture of one colour through
    // its table of alpha quads (FusedFilter::LinearAlpha) while its texels
    // stay as they were when the draw chose it.
    bool alphaQuads() const { return m_alphaKernels.affine != nullptr; }

    // The instruction set of the kernels: the widest the CPU has (textured:
    // AVX2), unless a test asks for another with useIsa (false: the CPU or
    // the build lacks it for this key).
    FusedIsa isa() const { return m_isa; }
    bool useIsa(FusedIsa isa);

    // A fill without kernels (declines every triangle); choose builds on it
    // in place.
    FusedFill() = default;

private:
    void prepareAlphaQuads(const TextureLevel& level);
    void assignSlots();
    void copyPlanes(const raster::Plane* planes, bool quads, FusedPlane* out) const;

    FusedTarget m_target{};
    FusedKernelPair m_kernels{};      // the row kernels, or none (quad kernels only)
    FusedQuadKernelPair m_quadKernels{};  // or none
    // Whether the quad kernels may carry pixels to the next piece: no blend
    // (no pixel reads a colour another may write) and set-up's planes read
    // in place (a per-piece copy does not outlive the piece).
    bool m_carry = false;
    FusedKey m_key{};
    FusedIsa m_isa = FusedIsa::Sse2;
    SampleOffset m_offset{};
    // Attribute plane of diffuse r, g, b, a (relative to the first attribute
    // plane), or -1; flat channels read m_flatPlane's value, absent ones 1.
    int16_t m_smoothPlane[4] = {-1, -1, -1, -1};
    int16_t m_flatPlane[4] = {-1, -1, -1, -1};
    int16_t m_uvPlane[2] = {-1, -1};  // textured: the planes of stage 0's u and v
    int16_t m_uv1Plane[2] = {-1, -1};  // quad kernels with two stages: stage 1's
    int16_t m_specularPlane[3] = {-1, -1, -1};  // smooth planes, as m_smoothPlane
    int16_t m_specularFlat[3] = {-1, -1, -1};
    int16_t m_fogPlane = -1, m_fogFlat = -1;
    // The kernels' planes (FusedTriangle::slots): set-up's, by index from the
    // primitive's first plane when every plane the kernels read exists
    // (m_direct); else a per-triangle copy (copyPlanes) with the constants of
    // absent values, m_slots[k] = k. Copying showed as a third of the
    // triangle's set-up in the textured scene.
    uint16_t m_slots[kSlotCount] = {};
    bool m_direct = false;
    bool m_smooth[4] = {}, m_specularSmooth[3] = {}, m_fogSmooth = false;
    FusedQuadShading m_quadShading{};
    // Keep the sampled levels alive as long as the draw (they are the draw's).
    std::shared_ptr<const SampledTexture> m_texture, m_texture1;
    // LinearAlpha: its row kernels and table, and the texels' version the
    // table was built from (a Lock keeps the view: a changed version takes
    // the Linear kernels again).
    FusedKernelPair m_alphaKernels{};
    std::shared_ptr<const uint32_t[]> m_alphaQuads;
    const core::ResourceMemory* m_alphaMemory = nullptr;
    uint64_t m_alphaVersion = 0;
};

}  // namespace d3d8cpu::pipeline::kernels
