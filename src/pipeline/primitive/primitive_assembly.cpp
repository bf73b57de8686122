// Assembly, trivial accept/reject, clipping, culling and fill mode. Accepted
// primitives index the projected post-transform rows directly; only
// primitives whose clip codes demand it go through the clipper, whose
// vertices are appended as new rows.
#include "pipeline/primitive/primitive_assembly.h"

#include "pipeline/vertex/clip_space_vertices.h"

namespace d3d8cpu::pipeline {

uint64_t verticesForPrimitives(PrimitiveType type, uint64_t count) {
    if (count == 0) return 0;
    switch (type) {
    case PrimitiveType::PointList: return count;
    case PrimitiveType::LineList: return count * 2;
    case PrimitiveType::LineStrip: return count + 1;
    case PrimitiveType::TriangleList: return count * 3;
    case PrimitiveType::TriangleStrip:
    case PrimitiveType::TriangleFan: return count + 2;
    }
    return 0;
}

namespace {

// Entirely outside one plane: nothing of the primitive can be visible.
constexpr uint32_t kRejectMask = clip::kFrustum | clip::kUserPlanes | clip::kGuardBand;

class Assembler {
public:
    Assembler(const PrimitiveState& state, const ClipPlanes& planes, const ClipSpaceVertices& vertices, ScreenPrimitives& out)
        : m_state(state),
          m_planes(planes),
          m_vertices(vertices),
          m_out(out),
          m_viewport(state.viewport),
          m_floats(out.layout.floatsPerVertex),
          m_flat(state.shade == ShadeMode::Flat) {
        refreshProjectedRows();
    }

    void triangle(uint32_t a, uint32_t b, uint32_t c) {
        if (a == kNoVertex || b == kNoVertex || c == kNoVertex) return;
        const uint32_t ca = m_vertices.clipCodes[a], cb = m_vertices.clipCodes[b], cc = m_vertices.clipCodes[c];
        if (ca & cb & cc & kRejectMask) return;
        const uint32_t must = (ca | cb | cc) & clip::kMustClip;
        if (must == 0) {
            const float area = signedArea(projectedRow(a), projectedRow(b), projectedRow(c));
            if (culled(area)) return;
            emitTriangle(a, b, c, true, true, true);
            return;
        }
        clipTriangle(a, b, c, must);
    }

    // Out of line: the clipper's polygon buffers stay off the fast path's stack.
    __attribute__((noinline)) void clipTriangle(uint32_t a, uint32_t b, uint32_t c, uint32_t must) {
        ClipVertex poly[kMaxClipPolygon];
        bool edge[kMaxClipPolygon] = {true, true, true};
        gather(a, poly[0]);
        gather(b, poly[1]);
        gather(c, poly[2]);
        const unsigned n = clipPolygon(m_planes, must, poly, edge, 3, true);
        if (n < 3) return;
        if (m_flat) copyColors(poly[0], a);
        uint32_t rows[kMaxClipPolygon];
        if (!appendRows(poly, n, rows)) return;
        float area = 0;
        for (unsigned i = 1; i + 1 < n; ++i) area += signedArea(m_out.vertex(rows[0]), m_out.vertex(rows[i]), m_out.vertex(rows[i + 1]));
        if (culled(area)) return;
        if (m_state.fill == FillMode::Solid) {
            for (unsigned i = 1; i + 1 < n; ++i) emitTriangle(rows[0], rows[i], rows[i + 1], true, true, true);
        } else if (m_state.fill == FillMode::Wireframe) {
            for (unsigned i = 0; i < n; ++i)
                if (edge[i]) pushLine(rows[i], rows[(i + 1) % n]);
        } else {
            for (unsigned i = 0; i < n; ++i) m_out.points.push_back(rows[i]);
        }
    }

    void line(uint32_t a, uint32_t b) {
        if (a == kNoVertex || b == kNoVertex) return;
        const uint32_t ca = m_vertices.clipCodes[a], cb = m_vertices.clipCodes[b];
        if (ca & cb & kRejectMask) return;
        const uint32_t must = (ca | cb) & clip::kMustClip;
        if (must == 0) {
            pushLine(a, b);
            return;
        }
        clipLine(a, b, must);
    }

    __attribute__((noinline)) void clipLine(uint32_t a, uint32_t b, uint32_t must) {
        ClipVertex poly[kMaxClipPolygon];
        bool edge[kMaxClipPolygon] = {true, true};
        gather(a, poly[0]);
        gather(b, poly[1]);
        const unsigned n = clipPolygon(m_planes, must, poly, edge, 2, false);
        if (n < 2) return;
        if (m_flat) copyColors(poly[0], a);
        uint32_t rows[2];
        if (!appendRows(poly, 2, rows)) return;
        pushLine(rows[0], rows[1]);
    }

    void point(uint32_t a) {
        if (a == kNoVertex) return;
        // A point is kept or dropped whole, by its centre.
        if (m_vertices.clipCodes[a] & clip::kMustClip) return;
        m_out.points.push_back(a);
    }

private:
    // The projected post-transform rows (the draw's own, or a part's shared
    // ones): the rows unclipped primitives index, read without
    // ScreenPrimitives::vertex's check for a part's appended rows. Appending
    // rows may move the draw's own, hence the refresh after each append.
    void refreshProjectedRows() { m_projected = m_out.sharedRows ? m_out.sharedRows : m_out.vertices.data(); }
    const float* projectedRow(uint32_t index) const { return m_projected + size_t(index) * m_floats; }

    // Twice the signed screen area; positive is clockwise on screen (y down).
    static float signedArea(const float* p0, const float* p1, const float* p2) {
        return (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (p1[1] - p0[1]);
    }

    // D3DCULL_CCW removes counter-clockwise triangles, D3DCULL_CW clockwise
    // ones (the seed: clockwise is the front). Solid fill also drops
    // triangles without area, which cover no pixel.
    bool culled(float area) const {
        if (!(area == area)) return true;
        if (m_state.cull == CullMode::CounterClockwise && area < 0) return true;
        if (m_state.cull == CullMode::Clockwise && area > 0) return true;
        return area == 0 && m_state.fill == FillMode::Solid;
    }

    void emitTriangle(uint32_t a, uint32_t b, uint32_t c, bool eab, bool ebc, bool eca) {
        switch (m_state.fill) {
        case FillMode::Solid:
            m_out.triangles.push_back(a);
            m_out.triangles.push_back(b);
            m_out.triangles.push_back(c);
            break;
        case FillMode::Wireframe:
            if (eab) pushLine(a, b);
            if (ebc) pushLine(b, c);
            if (eca) pushLine(c, a);
            break;
        case FillMode::Point:
            m_out.points.push_back(a);
            m_out.points.push_back(b);
            m_out.points.push_back(c);
            break;
        }
    }

    void pushLine(uint32_t a, uint32_t b) {
        m_out.lines.push_back(a);
        m_out.lines.push_back(b);
    }

    void gather(uint32_t index, ClipVertex& v) const {
        for (unsigned c = 0; c < m_vertices.components; ++c) v.v[c] = m_vertices.component(c)[index];
    }

    // Flat shading: a clipped primitive's first vertex carries the provoking
    // vertex's colours (it may be a vertex the clipper made): diffuse and the
    // specular colour; the specular alpha stays interpolated (D3DSHADEMODE).
    void copyColors(ClipVertex& v, uint32_t provoking) const {
        const VertexLayout& l = m_out.layout;
        const uint8_t offsets[2] = {l.diffuse, l.specular};
        const unsigned counts[2] = {4, 3};
        for (unsigned k = 0; k < 2; ++k) {
            if (offsets[k] == VertexLayout::kAbsent) continue;
            for (unsigned c = 0; c < counts[k]; ++c) v.v[offsets[k] + c] = m_vertices.component(offsets[k] + c)[provoking];
        }
    }

    // Projects clipped vertices into new rows; false if one cannot be projected.
    bool appendRows(const ClipVertex* poly, unsigned n, uint32_t* rows) {
        if (!m_planes.screenSpace)
            for (unsigned i = 0; i < n; ++i)
                if (!(poly[i].v[3] > 0.0f)) return false;
        for (unsigned i = 0; i < n; ++i) {
            rows[i] = m_out.vertexCount();
            const size_t at = m_out.vertices.size();
            m_out.vertices.resize(at + m_floats);
            float* row = m_out.vertices.data() + at;
            if (m_planes.screenSpace) {
                for (unsigned c = 0; c < 4; ++c) row[c] = poly[i].v[c];
            } else {
                m_viewport.apply(poly[i].v, row);
            }
            for (unsigned c = 4; c < m_floats; ++c) row[c] = poly[i].v[c];
        }
        refreshProjectedRows();
        return true;
    }

    const PrimitiveState& m_state;
    const ClipPlanes& m_planes;
    const ClipSpaceVertices& m_vertices;
    ScreenPrimitives& m_out;
    const ViewportTransform m_viewport;
    const unsigned m_floats;
    const bool m_flat;
    const float* m_projected = nullptr;
};

}  // namespace

void assemblePrimitives(const AssemblyInput& input, const PrimitiveState& state, const ClipPlanes& planes,
                        const ClipSpaceVertices& vertices, ScreenPrimitives& out) {
    Assembler assembler(state, planes, vertices, out);
    const uint32_t* seq = input.sequence;
    auto at = [seq](uint64_t i) { return seq ? seq[i] : uint32_t(i); };
    const uint64_t first = input.firstPrimitive, count = input.primitiveCount, end = first + count;
    if (verticesForPrimitives(input.type, end) > input.sequenceLength) return;
    const bool triangles = input.type == PrimitiveType::TriangleList || input.type == PrimitiveType::TriangleStrip ||
                           input.type == PrimitiveType::TriangleFan;
    if (triangles && state.fill == FillMode::Solid) out.triangles.reserve(out.triangles.size() + count * 3);
    switch (input.type) {
    case PrimitiveType::PointList:
        for (uint64_t i = first; i < end; ++i) assembler.point(at(i));
        break;
    case PrimitiveType::LineList:
        for (uint64_t i = first; i < end; ++i) assembler.line(at(2 * i), at(2 * i + 1));
        break;
    case PrimitiveType::LineStrip:
        for (uint64_t i = first; i < end; ++i) assembler.line(at(i), at(i + 1));
        break;
    case PrimitiveType::TriangleList:
        for (uint64_t i = first; i < end; ++i) assembler.triangle(at(3 * i), at(3 * i + 1), at(3 * i + 2));
        break;
    case PrimitiveType::TriangleStrip:
        // odd triangles are wound (n+1, n, n+2); rotated to start at vertex n
        for (uint64_t i = first; i < end; ++i) {
            if (i & 1)
                assembler.triangle(at(i), at(i + 2), at(i + 1));
            else
                assembler.triangle(at(i), at(i + 1), at(i + 2));
        }
        break;
    case PrimitiveType::TriangleFan:
        // (0, i+1, i+2) rotated to start at vertex i + 1
        for (uint64_t i = first; i < end; ++i) assembler.triangle(at(i + 1), at(i + 2), at(0));
        break;
    }
}

}  // namespace d3d8cpu::pipeline
