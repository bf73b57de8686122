// The plain data the fused colour-fill kernels read, and the per-ISA entry
// points that hand out their template instances. Only plain structs here (no
// inline functions), so the -mavx2 object instantiates nothing that another
// object also defines.
#pragma once

#include <cstdint>

namespace d3d8cpu::pipeline::kernels {

// The blend keys the fused kernel handles (BLENDOP ADD); anything else takes
// the generic path.
enum class FusedBlend : uint8_t { Off, SrcAlphaInvSrcAlpha, SrcAlphaOne, OneOne };

// The depth keys: a 24-bit depth in bits 31:8 of a 32-bit pixel (D24S8,
// D24X8, D24X4S4), LESS or LESSEQUAL, written or not.
enum class FusedDepth : uint8_t { None, Less, LessEqual, LessNoWrite, LessEqualNoWrite };

// The widest span of columns one kernel call covers (a tile's width).
constexpr int32_t kFusedMaxColumns = 64;

// q(px, py) = a + dadx * (px - x0) + dady * (py - y0), as raster::Plane.
struct FusedPlane {
    float a, dadx, dady;
};

// One triangle clipped to a rectangle of at most kFusedMaxColumns columns.
struct FusedTriangle {
    // The edges that cross the rectangle (edges inside everywhere are left
    // out): pixel (x, y) is inside when edgeC + edgeDx * y - edgeDy * x >= 0.
    int64_t edgeC[3];
    int32_t edgeDx[3], edgeDy[3];
    uint32_t edgeCount;

    int32_t left, top, right, bottom;  // right and bottom exclusive
    float x0, y0;                      // the planes' reference point
    // Diffuse r, g, b, a; a channel that does not vary (flat shading, absent
    // diffuse) is {value, 0, 0} with smooth false, never divided by w.
    FusedPlane channel[4];
    bool smooth[4];
    FusedPlane rhw;    // used by the perspective kernel only
    FusedPlane depth;  // used with a depth test only
};

struct FusedTarget {
    uint8_t* color;  // pixel (0, 0) of the X8R8G8B8 / A8R8G8B8 render target
    uint32_t pitch;
    uint8_t* depth;  // pixel (0, 0) of the depth buffer, with a depth key
    uint32_t depthPitch;
};

using FusedTriangleFn = void (*)(const FusedTarget& target, const FusedTriangle& triangle);

struct FusedKernelPair {
    FusedTriangleFn affine;       // planes hold the values (w equal at every vertex)
    FusedTriangleFn perspective;  // planes hold value / w
};

// The instances for a key, one per instruction set; all give the same bits.
FusedKernelPair fusedKernelsSse2(bool alpha, FusedBlend blend, FusedDepth depth);
FusedKernelPair fusedKernelsAvx2(bool alpha, FusedBlend blend, FusedDepth depth);
FusedKernelPair fusedKernelsAvx512(bool alpha, FusedBlend blend, FusedDepth depth);

}  // namespace d3d8cpu::pipeline::kernels
