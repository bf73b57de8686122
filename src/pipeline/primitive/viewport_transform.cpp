// Projection of the post-transform array into screen-space rows: the
// structure-of-arrays components become one row of floats per vertex.
#include "pipeline/primitive/viewport_transform.h"

#include "pipeline/vertex/clip_space_vertices.h"

namespace d3d8cpu::pipeline {

void projectVertexRange(const ClipSpaceVertices& vertices, const ViewportTransform& viewport,
                        unsigned floatsPerVertex, float* out, uint32_t begin, uint32_t end) {
    const float* x = vertices.component(0);
    const float* y = vertices.component(1);
    const float* z = vertices.component(2);
    const float* w = vertices.component(3);
    if (vertices.screenSpace) {
        for (uint32_t i = begin; i < end; ++i) {
            float* row = out + size_t(i) * floatsPerVertex;
            row[0] = x[i];
            row[1] = y[i];
            row[2] = z[i];
            row[3] = w[i];
        }
    } else {
        for (uint32_t i = begin; i < end; ++i) {
            const float clip[4] = {x[i], y[i], z[i], w[i]};
            viewport.apply(clip, out + size_t(i) * floatsPerVertex);
        }
    }
    for (unsigned c = 4; c < floatsPerVertex; ++c) {
        const float* src = vertices.component(c);
        for (uint32_t i = begin; i < end; ++i) out[size_t(i) * floatsPerVertex + c] = src[i];
    }
}

}  // namespace d3d8cpu::pipeline
