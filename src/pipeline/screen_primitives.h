// The interface between the geometry half of the pipeline (vertex, primitive:
// fetch, transform, lighting, clipping, culling, viewport) and the pixel half
// (set-up, binning, rasterisation, pixel processing, output).
//
// A vertex is a row of floats laid out by a per-draw VertexLayout: four
// position floats, then the attributes the draw needs and nothing else.
// Primitives index those rows; clipping appends the vertices it makes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace d3d8cpu::pipeline {

constexpr unsigned kMaxTextureCoordinateSets = 8;

// The guard band: every vertex x and y of a primitive handed to set-up lies in
// [kGuardBandMin, kGuardBandMax] render-target pixels. Geometry is clipped in
// x and y only where it leaves this band (reported as D3DCAPS8 GuardBand*).
constexpr float kGuardBandMin = -8192.0f;
constexpr float kGuardBandMax = 8192.0f;

// Offsets (in floats, from the start of a vertex row) of the attributes a draw
// carries; kAbsent where the draw has none.
struct VertexLayout {
    static constexpr uint8_t kAbsent = 0xFF;

    uint8_t floatsPerVertex = 4;        // position + every present attribute
    uint8_t diffuse = kAbsent;          // r, g, b, a in [0, 1]
    uint8_t specular = kAbsent;         // r, g, b, a in [0, 1]
    uint8_t fog = kAbsent;              // vertex fog factor f: 1 = no fog, 0 = fog colour
    uint8_t fogDepth = kAbsent;         // table fog: the depth the fog equation reads (z or eye w)
    uint8_t pointSize = kAbsent;        // pixels, already clamped to POINTSIZE_MIN/MAX
    // Per texture stage (not per FVF set): stage s's coordinates after
    // TEXCOORDINDEX selection, generation and the texture transform;
    // D3DTTFF_PROJECTED's divide by the last one is the pixel stage's.
    uint8_t texCoord[kMaxTextureCoordinateSets] = {kAbsent, kAbsent, kAbsent, kAbsent,
                                                   kAbsent, kAbsent, kAbsent, kAbsent};
    uint8_t texCoordSize[kMaxTextureCoordinateSets] = {};  // 1 to 4 floats per set

    // Appends `count` floats for an attribute and returns its offset.
    uint8_t add(uint8_t count) {
        const uint8_t offset = floatsPerVertex;
        floatsPerVertex = uint8_t(floatsPerVertex + count);
        return offset;
    }
};

// Primitives after clipping, culling and the viewport transform, in
// submission order. Each vertex row starts with
//   x, y   render-target pixels; pixel centres at integer coordinates
//   z      depth after the viewport's MinZ/MaxZ mapping (pre-transformed
//          vertices: their own z, unclipped and possibly outside [0, 1]; the
//          depth stage clamps)
//   rhw    1 / clip-space w (perspective-correct interpolation)
// followed by the attributes of `layout`.
//
// The first index of a primitive is its provoking vertex (flat shading takes
// its colours). Triangles are kept in their original winding.
struct ScreenPrimitives {
    VertexLayout layout;
    std::vector<float> vertices;     // layout.floatsPerVertex floats per vertex
    std::vector<uint32_t> triangles; // 3 vertex indices each
    std::vector<uint32_t> lines;     // 2 each
    std::vector<uint32_t> points;    // 1 each

    // D3DCLIPSTATUS8 of the draw's vertices (D3DCS_* bits): the union and the
    // intersection of their clip codes, for the device's clip status, when
    // `clipCodes` is Computed (D3DRS_CLIPPING on, untransformed vertices).
    // Disabled: CLIPPING off, which sets the device's status to zero.
    enum class ClipCodes : uint8_t { None, Computed, Disabled };
    ClipCodes clipCodes = ClipCodes::None;
    uint32_t clipUnion = 0;
    uint32_t clipIntersection = 0;

    // A part of a draw assembled on its own thread reads the draw's projected
    // rows where they are: rows [0, sharedCount) are sharedRows, and
    // `vertices` holds only what its clipping appended (rows sharedCount on).
    const float* sharedRows = nullptr;
    uint32_t sharedCount = 0;

    uint32_t vertexCount() const { return sharedCount + uint32_t(vertices.size() / layout.floatsPerVertex); }
    const float* vertex(uint32_t index) const {
        if (index < sharedCount) return sharedRows + size_t(index) * layout.floatsPerVertex;
        return &vertices[size_t(index - sharedCount) * layout.floatsPerVertex];
    }
    void clear() {
        sharedRows = nullptr;
        sharedCount = 0;
        vertices.clear();
        triangles.clear();
        lines.clear();
        points.clear();
        clipCodes = ClipCodes::None;
        clipUnion = 0;
        clipIntersection = 0;
    }
};

}  // namespace d3d8cpu::pipeline
