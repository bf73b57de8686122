// The viewport transform: clip space to render-target pixels. Pixel centres
// are at integer coordinates and NDC x = -1 maps to the viewport's X (the
// seed's rasterization rules; reference test_viewport and
// test_filling_convention), y points down, z maps onto [MinZ, MaxZ].
#pragma once

#include <cstdint>

#include "pipeline/primitive/primitive_state.h"

namespace d3d8cpu::pipeline {

struct ClipSpaceVertices;

struct ViewportTransform {
    float scaleX, offsetX, scaleY, offsetY, scaleZ, offsetZ;

    explicit ViewportTransform(const Viewport& vp)
        : scaleX(float(vp.width) * 0.5f),
          offsetX(float(vp.x) + float(vp.width) * 0.5f),
          scaleY(-float(vp.height) * 0.5f),
          offsetY(float(vp.y) + float(vp.height) * 0.5f),
          scaleZ(vp.maxZ - vp.minZ),
          offsetZ(vp.minZ) {}

    // clip-space x, y, z, w -> screen x, y, z, rhw (w > 0)
    void apply(const float* clip, float* screen) const {
        const float rhw = 1.0f / clip[3];
        screen[0] = clip[0] * rhw * scaleX + offsetX;
        screen[1] = clip[1] * rhw * scaleY + offsetY;
        screen[2] = clip[2] * rhw * scaleZ + offsetZ;
        screen[3] = rhw;
    }
};

// Writes the screen-space rows of vertices [begin, end) of `vertices` into
// rows[i * floatsPerVertex ...] (`rows` has room for all of them; threads
// project parts of a draw): position through the viewport transform
// (pre-transformed vertices as they are), attributes copied.
void projectVertexRange(const ClipSpaceVertices& vertices, const ViewportTransform& viewport,
                        unsigned floatsPerVertex, float* rows, uint32_t begin, uint32_t end);

}  // namespace d3d8cpu::pipeline
