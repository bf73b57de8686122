// processGeometry reads like the diagram: the referenced range, the vertex
// stage over it, projection, then primitive assembly with clipping and culling
// (or that last stage deferred, to run in parts: assemblePart).
#include "pipeline/geometry.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include <emmintrin.h>

#include "pipeline/primitive/primitive_assembly.h"
#include "pipeline/primitive/viewport_transform.h"
#include "pipeline/vertex/tnl_setup.h"
#include "pipeline/vertex/vertex_fetch.h"

namespace d3d8cpu::pipeline {

namespace {

// Referenced ranges of at least this many vertices are processed in parts
// when a pool is given.
constexpr uint32_t kPartedVertices = 1024;

// One past the last vertex every present element can be read for.
uint64_t readableVertexEnd(const GeometryInput& input) {
    uint64_t end = std::numeric_limits<uint64_t>::max();
    for (const VertexElement& el : input.layout.elements) {
        if (!el.present) continue;
        const StreamInput& stream = input.streams[el.stream];
        const uint64_t need = uint64_t(el.offset) + elementSize(el.type);
        if (stream.data == nullptr || stream.size < need) return 0;
        if (stream.stride == 0) continue;
        end = std::min<uint64_t>(end, (stream.size - need) / stream.stride + 1);
    }
    return end;
}

// The smallest and largest index. It runs on one thread before the vertex
// stage can start (4.6 instructions an index as a scalar loop: 3.6 M of
// the geometry scene's frame), so in SSE2 where the index type allows: the
// unsigned values with the sign bit flipped compare as signed ones.
template <class Index>
void indexRange(const uint8_t* bytes, uint64_t count, uint32_t& lo, uint32_t& hi) {
    uint32_t a = 0xFFFFFFFFu, b = 0;
    uint64_t i = 0;
    constexpr unsigned kLanes = 16 / sizeof(Index);
    if (count >= 2 * kLanes) {
        const __m128i flip = sizeof(Index) == 2 ? _mm_set1_epi16(int16_t(0x8000)) : _mm_set1_epi32(int32_t(0x80000000u));
        __m128i minimum = _mm_xor_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(bytes)), flip);
        __m128i maximum = minimum;
        for (; i + kLanes <= count; i += kLanes) {
            const __m128i v = _mm_xor_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(bytes + i * sizeof(Index))), flip);
            if constexpr (sizeof(Index) == 2) {
                minimum = _mm_min_epi16(minimum, v);
                maximum = _mm_max_epi16(maximum, v);
            } else {
                const __m128i less = _mm_cmplt_epi32(v, minimum), greater = _mm_cmpgt_epi32(v, maximum);
                minimum = _mm_or_si128(_mm_and_si128(less, v), _mm_andnot_si128(less, minimum));
                maximum = _mm_or_si128(_mm_and_si128(greater, v), _mm_andnot_si128(greater, maximum));
            }
        }
        alignas(16) Index lows[kLanes], highs[kLanes];
        _mm_store_si128(reinterpret_cast<__m128i*>(lows), _mm_xor_si128(minimum, flip));
        _mm_store_si128(reinterpret_cast<__m128i*>(highs), _mm_xor_si128(maximum, flip));
        for (unsigned k = 0; k < kLanes; ++k) {
            a = std::min<uint32_t>(a, lows[k]);
            b = std::max<uint32_t>(b, highs[k]);
        }
    }
    for (; i < count; ++i) {
        Index v;
        std::memcpy(&v, bytes + i * sizeof(Index), sizeof(Index));
        a = std::min<uint32_t>(a, v);
        b = std::max<uint32_t>(b, v);
    }
    lo = a;
    hi = b;
}

// sequence[i] = base + index[i] - first; kNoVertex where that is not a
// readable vertex (checked only when the index range says it can happen).
template <class Index>
void indexSequence(const uint8_t* bytes, uint64_t count, int64_t base, uint64_t first, uint64_t readable, bool checked,
                   uint32_t* sequence) {
    for (uint64_t i = 0; i < count; ++i) {
        Index raw;
        std::memcpy(&raw, bytes + i * sizeof(Index), sizeof(Index));
        const int64_t v = base + int64_t(raw);
        if (checked && (v < 0 || uint64_t(v) >= readable))
            sequence[i] = kNoVertex;
        else
            sequence[i] = uint32_t(uint64_t(v) - first);
    }
}

ClipPlanes clipPlanes(const TnlSetup& setup) {
    ClipPlanes p;
    p.floats = setup.components;
    p.userPlaneOffset = setup.layout.floatsPerVertex;
    p.userPlaneCount = setup.userPlaneCount;
    for (unsigned k = 0; k < setup.userPlaneCount; ++k) p.userPlaneBit[k] = setup.userPlaneBit[k];
    p.screenSpace = setup.preTransformed;
    p.guardLeft = setup.guardLeft;
    p.guardRight = setup.guardRight;
    p.guardTop = setup.guardTop;
    p.guardBottom = setup.guardBottom;
    p.guardMin = setup.guardMin;
    p.guardMax = setup.guardMax;
    return p;
}

// Projection overwrites every row, so the rows keep their old size through
// processGeometry's clear and resizing zero-fills only growth (a megabyte
// per draw of the geometry scene showed in its profile). On an early return
// (nothing projected) the rows are emptied, their memory kept.
class KeptRows {
public:
    explicit KeptRows(ScreenPrimitives& out) : m_out(out), m_rows(std::move(out.vertices)) { out.clear(); }
    ~KeptRows() {
        if (m_taken) return;
        m_rows.clear();
        m_out.vertices = std::move(m_rows);
    }
    KeptRows(const KeptRows&) = delete;
    KeptRows& operator=(const KeptRows&) = delete;

    // Hands `count` floats back to the primitives' rows (old values or zero).
    void take(size_t count) {
        m_rows.resize(count);
        m_out.vertices = std::move(m_rows);
        m_taken = true;
    }

private:
    ScreenPrimitives& m_out;
    std::vector<float> m_rows;
    bool m_taken = false;
};

}  // namespace

void processGeometry(const DrawCall& draw, ScreenPrimitives& out) {
    GeometryScratch scratch;
    processGeometry(draw, out, scratch);
}

void processGeometry(const DrawCall& draw, ScreenPrimitives& out, GeometryScratch& scratch, core::WorkerPool* pool,
                     DeferredAssembly* deferred) {
    KeptRows kept(out);
    if (deferred) *deferred = DeferredAssembly{};
    const GeometryInput& input = draw.input;
    const uint64_t needed = verticesForPrimitives(input.primitiveType, input.primitiveCount);
    const uint64_t readable = readableVertexEnd(input);
    if (needed == 0 || readable == 0) return;

    // The referenced range: the vertices the draw reads, whatever the index
    // order, each processed once.
    uint64_t first = 0, last = 0;
    bool sequenceChecked = false;
    std::vector<uint32_t>& sequence = scratch.sequence;
    const bool indexed = input.indices.indexSize != 0;
    if (indexed) {
        const IndexInput& ii = input.indices;
        if (ii.data == nullptr || ii.count < needed) return;
        uint32_t rawLo, rawHi;
        if (ii.indexSize == 4)
            indexRange<uint32_t>(ii.data, needed, rawLo, rawHi);
        else
            indexRange<uint16_t>(ii.data, needed, rawLo, rawHi);
        const int64_t lo = std::max<int64_t>(input.baseVertexIndex + rawLo, 0);
        const int64_t hi = std::min<int64_t>(input.baseVertexIndex + rawHi, int64_t(readable) - 1);
        if (hi < lo) return;
        // some indices fall outside the streams: those primitives are dropped
        const bool checked = input.baseVertexIndex + int64_t(rawLo) < lo || input.baseVertexIndex + int64_t(rawHi) > hi;
        first = uint64_t(lo);
        last = uint64_t(hi);
        sequenceChecked = checked;
        sequence.resize(needed);
    } else {
        first = input.firstVertex;
        last = std::min<uint64_t>(first + needed, readable);
        if (last <= first) return;
        last -= 1;
    }
    if (last - first + 1 > std::numeric_limits<uint32_t>::max() / 2) return;
    const uint32_t count = uint32_t(last - first + 1);

    const TnlSetup& setup = scratch.tnl.setup(input, draw.vertex, draw.primitive, draw.versions.geometry);
    ClipSpaceVertices& vertices = scratch.vertices;
    vertices.resize(uint32_t(first), count, setup.components);
    vertices.screenSpace = setup.preTransformed;
    // Big ranges in parts, one per participant: vertex processing then
    // projection (parts start on kTnlRangeAlignment vertices).
    const unsigned parts = pool && count >= kPartedVertices ? pool->participants() : 1;
    const ViewportTransform viewport(draw.primitive.viewport);
    const unsigned floatsPerVertex = setup.layout.floatsPerVertex;
    // The index sequence (sequence[i] = base + index[i] - first) of
    // [from, to), and the clip status codes of vertices [begin, end).
    auto fillSequence = [&](uint64_t from, uint64_t to) {
        if (!indexed || from >= to) return;
        const IndexInput& ii = input.indices;
        const uint8_t* bytes = ii.data + from * ii.indexSize;
        if (ii.indexSize == 4)
            indexSequence<uint32_t>(bytes, to - from, input.baseVertexIndex, first, readable, sequenceChecked,
                                    sequence.data() + from);
        else
            indexSequence<uint16_t>(bytes, to - from, input.baseVertexIndex, first, readable, sequenceChecked,
                                    sequence.data() + from);
    };
    const bool clipStatus = !setup.preTransformed && draw.primitive.clipping;
    struct ClipCodeFold {
        uint32_t unionCodes = 0, intersection = clip::kFrustum | clip::kUserPlanes;
    };
    auto foldClipCodes = [&](uint32_t begin, uint32_t end, ClipCodeFold& fold) {
        for (uint32_t i = begin; i < end; ++i) {
            fold.unionCodes |= vertices.clipCodes[i];
            fold.intersection &= vertices.clipCodes[i];
        }
    };
    ClipCodeFold folds[core::kMaxThreads];
    // With a pool each participant also converts its share of the indices
    // and folds its part's clip codes: nothing of the vertex stage is left on
    // one thread but the index range scan.
    kept.take(size_t(count) * floatsPerVertex);
    auto transformPart = [&](unsigned p) {
        fillSequence(sequence.size() * p / parts, sequence.size() * (p + 1) / parts);
        auto boundary = [&](unsigned q) {
            return q == parts ? count : uint32_t(uint64_t(count) * q / parts) & ~(kTnlRangeAlignment - 1);
        };
        const uint32_t begin = boundary(p), end = boundary(p + 1);
        if (begin >= end) return;
        runTnl(setup, vertices, begin, end);
        projectVertexRange(vertices, viewport, floatsPerVertex, out.vertices.data(), begin, end);
        if (clipStatus) foldClipCodes(begin, end, folds[p]);
    };
    if (parts > 1) {
        // Participant p transforms part p, where the renderer's set-up parts
        // of the same primitives run (renderer.cpp); a worker that wakes
        // late leaves its part to the others.
        core::OwnerCursor cursors[core::kMaxThreads];
        auto transform = [&](unsigned participant) {
            core::takeOwnedFirst(cursors, parts, participant, [&](unsigned owner, uint32_t i) {
                if (i != 0) return false;
                transformPart(owner);
                return true;
            });
        };
        pool->run(transform);
        for (unsigned p = 1; p < parts; ++p) {
            folds[0].unionCodes |= folds[p].unionCodes;
            folds[0].intersection &= folds[p].intersection;
        }
    } else {
        fillSequence(0, sequence.size());
        runTnl(setup, vertices);
        if (clipStatus) foldClipCodes(0, count, folds[0]);
    }

    if (clipStatus) {
        const uint32_t unionCodes = folds[0].unionCodes, intersection = folds[0].intersection;
        out.clipCodes = ScreenPrimitives::ClipCodes::Computed;
        out.clipUnion = unionCodes & (clip::kFrustum | clip::kUserPlanes);
        out.clipIntersection = intersection;
    } else if (!setup.preTransformed) {
        out.clipCodes = ScreenPrimitives::ClipCodes::Disabled;
    }

    out.layout = setup.layout;
    if (parts == 1) projectVertexRange(vertices, viewport, floatsPerVertex, out.vertices.data(), 0, count);

    AssemblyInput assembly;
    assembly.type = input.primitiveType;
    assembly.primitiveCount = input.primitiveCount;
    if (indexed) {
        assembly.sequence = sequence.data();
        assembly.sequenceLength = uint32_t(sequence.size());
    } else if (count < needed) {
        // a draw running past the end of its streams keeps what it can read
        sequence.resize(needed);
        for (uint64_t i = 0; i < needed; ++i) sequence[i] = i < count ? uint32_t(i) : kNoVertex;
        assembly.sequence = sequence.data();
        assembly.sequenceLength = uint32_t(needed);
    } else {
        assembly.sequenceLength = count;
    }
    if (deferred) {
        *deferred = DeferredAssembly{assembly, clipPlanes(setup), &draw.primitive, &vertices};
        return;
    }
    assemblePrimitives(assembly, draw.primitive, clipPlanes(setup), vertices, out);
}

void assemblePart(const DeferredAssembly& deferred, const ScreenPrimitives& shared, uint32_t first, uint32_t last,
                  ScreenPrimitives& part) {
    part.clear();
    part.layout = shared.layout;
    part.sharedRows = shared.vertices.data();
    part.sharedCount = shared.vertexCount();
    if (first >= last) return;
    AssemblyInput input = deferred.input;
    input.firstPrimitive = first;
    input.primitiveCount = last - first;
    assemblePrimitives(input, *deferred.state, deferred.planes, *deferred.vertices, part);
}

bool processVertexRange(const DrawCall& draw, uint32_t first, uint32_t count, ClipSpaceVertices& out, VertexLayout& layout) {
    const GeometryInput& input = draw.input;
    if (uint64_t(first) + count > readableVertexEnd(input)) return false;
    const TnlSetup setup = makeTnlSetup(input, draw.vertex, draw.primitive);
    out.resize(first, count, setup.components);
    out.screenSpace = setup.preTransformed;
    if (count != 0) runTnl(setup, out);
    layout = setup.layout;
    return true;
}

}  // namespace d3d8cpu::pipeline
