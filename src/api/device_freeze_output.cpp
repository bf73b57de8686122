// Freezing the rasteriser's and the output stage's part of a draw: the
// render target and depth-stencil buffer (memory, format, pitch, size,
// samples), the scissor, shading and point rules, the sample pattern, and
// the alpha, depth, stencil and blend states in the pipeline's terms.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "api/device.h"
#include "api/frozen_state.h"
#include "api/surface.h"
#include "api/surface_view.h"
#include "pipeline/draw_call.h"
#include "pipeline/raster/sample_pattern.h"

namespace d3d8cpu::api {
namespace {

using pipeline::BlendFactor;
using pipeline::CompareFunc;
using pipeline::StencilOp;

float asFloat(DWORD v) {
    float f;
    std::memcpy(&f, &v, sizeof f);
    return f;
}

// D3DCMPFUNC (1..8) to the pipeline's order; values outside pass (ALWAYS).
CompareFunc compareOf(DWORD v) { return v >= D3DCMP_NEVER && v <= D3DCMP_ALWAYS ? CompareFunc(v - 1) : CompareFunc::Always; }
StencilOp stencilOpOf(DWORD v) {
    return v >= D3DSTENCILOP_KEEP && v <= D3DSTENCILOP_DECR ? StencilOp(v - 1) : StencilOp::Keep;
}
BlendFactor factorOf(DWORD v, BlendFactor fallback) {
    return v >= D3DBLEND_ZERO && v <= D3DBLEND_SRCALPHASAT ? BlendFactor(v - 1) : fallback;
}

// The w-buffer stores w / w_far, w_far being the w of the projection's far
// plane (seed: "Direct3D uses the currently set projection matrix in its
// w-based depth calculations"). With row vectors, z_clip = z P33 + P43 and
// w = z P34 + P44; the far plane is where z_clip = w.
float wBufferScale(const D3DMATRIX& p) {
    const double den = double(p._33) - p._34;
    if (den == 0.0) return 1.0f;
    const double zFar = (double(p._44) - p._43) / den;
    const double wFar = zFar * p._34 + p._44;
    return wFar > 0.0 && std::isfinite(wFar) ? float(1.0 / wFar) : 1.0f;
}

FrozenTarget frozenTarget(const Surface* surface) {
    if (!surface) return {};
    const SurfaceAddress storage = surface->storageAddress();
    return {surface, storage.memory, storage.offset, storage.pitch};
}

}  // namespace

const FrozenOutput& Device::currentOutput() const {
    FrozenState& frozen = frozenState();
    FrozenOutput& f = frozen.output;
    // The frozen group holds the targets' memory, so an equal address is the same memory.
    const FrozenTarget color = frozenTarget(m_renderTarget.get());
    const FrozenTarget depth = frozenTarget(m_depthStencil.get());
    if ((frozen.changed & kFrozenOutput) || color != f.color || depth != f.depth) {
        f.output = pipeline::OutputState{};
        f.raster = pipeline::RasterState{};
        f.drawable = freezeOutputState(f.output, f.raster);
        f.color = color;
        f.depth = depth;
        f.version = frozen.nextVersion();
        frozen.changed &= ~unsigned(kFrozenOutput);
    }
    return f;
}

bool Device::freezeOutput(pipeline::DrawCall& draw) const {
    const FrozenOutput& f = currentOutput();
    if (!f.drawable) return false;
    if (draw.versions.output != f.version) {
        draw.output = f.output;
        draw.raster = f.raster;
        draw.versions.output = f.version;
    } else {
        // The slot holds this version, but may have let go of the targets
        // (DrawQueue::finish); assigned only when not the same, so that no
        // reference count changes per draw.
        if (draw.output.color.memory != f.output.color.memory) draw.output.color.memory = f.output.color.memory;
        if (draw.output.depthStencil.memory != f.output.depthStencil.memory)
            draw.output.depthStencil.memory = f.output.depthStencil.memory;
    }
    return true;
}

// The targets' views and the render states of the output stage and the
// rasteriser; false when a draw can change no pixel.
bool Device::freezeOutputState(pipeline::OutputState& out, pipeline::RasterState& raster) const {
    const auto& rs = m_state.renderStates;
    Surface* target = m_renderTarget.get();
    if (!target) return false;
    out.color = surfaceView(*target);
    if (!out.color.format || !out.color.format->encodeFloat || !out.color.format->decodeFloat) return false;

    const bool zEnable = rs[D3DRS_ZENABLE] == D3DZB_TRUE || rs[D3DRS_ZENABLE] == D3DZB_USEW;
    Surface* depth = m_depthStencil.get();
    if (depth) {
        out.depthStencil = surfaceView(*depth);
        // SetRenderTarget keeps the sample counts equal; a buffer that is not
        // a depth format, or smaller than the target, is not used.
        if (!out.depthStencil.format || !format::isDepthFormat(*out.depthStencil.format) ||
            out.depthStencil.samples != out.color.samples || out.depthStencil.width < out.color.width ||
            out.depthStencil.height < out.color.height) {
            out.depthStencil = pipeline::RenderTargetView{};
        }
    }

    out.alphaTest = rs[D3DRS_ALPHATESTENABLE] != FALSE;
    out.alphaFunc = compareOf(rs[D3DRS_ALPHAFUNC]);
    out.alphaRef = uint8_t(rs[D3DRS_ALPHAREF] & 0xFF);  // the low 8 bits (reference test_alphatest)
    out.depthTest = zEnable;
    out.depthFunc = compareOf(rs[D3DRS_ZFUNC]);
    out.depthWrite = rs[D3DRS_ZWRITEENABLE] != FALSE;
    out.stencil = rs[D3DRS_STENCILENABLE] != FALSE;
    out.stencilFunc = compareOf(rs[D3DRS_STENCILFUNC]);
    out.stencilFail = stencilOpOf(rs[D3DRS_STENCILFAIL]);
    out.stencilDepthFail = stencilOpOf(rs[D3DRS_STENCILZFAIL]);
    out.stencilPass = stencilOpOf(rs[D3DRS_STENCILPASS]);
    out.stencilRef = rs[D3DRS_STENCILREF];
    out.stencilMask = rs[D3DRS_STENCILMASK];
    out.stencilWriteMask = rs[D3DRS_STENCILWRITEMASK];

    out.blend = rs[D3DRS_ALPHABLENDENABLE] != FALSE;
    out.srcBlend = factorOf(rs[D3DRS_SRCBLEND], BlendFactor::One);
    out.destBlend = factorOf(rs[D3DRS_DESTBLEND], BlendFactor::Zero);
    // BOTHSRCALPHA / BOTHINVSRCALPHA as the source factor set both factors;
    // as the destination factor they stand for their destination half.
    if (rs[D3DRS_SRCBLEND] == D3DBLEND_BOTHSRCALPHA) {
        out.srcBlend = BlendFactor::SrcAlpha;
        out.destBlend = BlendFactor::InvSrcAlpha;
    } else if (rs[D3DRS_SRCBLEND] == D3DBLEND_BOTHINVSRCALPHA) {
        out.srcBlend = BlendFactor::InvSrcAlpha;
        out.destBlend = BlendFactor::SrcAlpha;
    } else if (rs[D3DRS_DESTBLEND] == D3DBLEND_BOTHSRCALPHA) {
        out.destBlend = BlendFactor::InvSrcAlpha;
    } else if (rs[D3DRS_DESTBLEND] == D3DBLEND_BOTHINVSRCALPHA) {
        out.destBlend = BlendFactor::SrcAlpha;
    }
    const DWORD op = rs[D3DRS_BLENDOP];
    out.blendOp = op >= D3DBLENDOP_ADD && op <= D3DBLENDOP_MAX ? pipeline::BlendOp(op - 1) : pipeline::BlendOp::Add;
    out.colorWriteMask = uint8_t(rs[D3DRS_COLORWRITEENABLE] & 0xF);
    out.dither = rs[D3DRS_DITHERENABLE] != FALSE;
    out.sampleMask = rs[D3DRS_MULTISAMPLEMASK];

    const D3DVIEWPORT8& vp = m_state.viewport;
    int32_t right = int32_t(std::min<uint64_t>(uint64_t(vp.X) + vp.Width, out.color.width));
    int32_t bottom = int32_t(std::min<uint64_t>(uint64_t(vp.Y) + vp.Height, out.color.height));
    raster.scissor = pipeline::PixelRect{int32_t(std::min<DWORD>(vp.X, out.color.width)),
                                         int32_t(std::min<DWORD>(vp.Y, out.color.height)), right, bottom};
    if (raster.scissor.empty()) return false;
    raster.flatShading = rs[D3DRS_SHADEMODE] == D3DSHADE_FLAT;
    raster.pointSprite = rs[D3DRS_POINTSPRITEENABLE] != FALSE;
    const float pointMin = asFloat(rs[D3DRS_POINTSIZE_MIN]);
    const float pointMax = std::min(asFloat(rs[D3DRS_POINTSIZE_MAX]), m_caps.MaxPointSize);
    raster.pointSize = std::max(std::min(asFloat(rs[D3DRS_POINTSIZE]), pointMax), pointMin);
    raster.lastPixel = rs[D3DRS_LASTPIXEL] != FALSE;
    raster.needsDepth = out.depthStencil && (out.depthTest || out.stencil);
    raster.wDepth = rs[D3DRS_ZENABLE] == D3DZB_USEW;
    raster.wScale = raster.wDepth ? wBufferScale(m_state.projection) : 1.0f;
    // ZBIAS 0..16: each step moves the depth by one 16-bit depth unit
    // towards the viewer, so higher values draw in front of lower ones.
    raster.depthBias = float(std::min<DWORD>(rs[D3DRS_ZBIAS], 16)) / 65535.0f;
    raster.samples = out.color.samples;
    if (rs[D3DRS_MULTISAMPLEANTIALIAS] != FALSE) pipeline::raster::samplePattern(raster.samples, raster.sampleOffsets);
    return true;
}

}  // namespace d3d8cpu::api
