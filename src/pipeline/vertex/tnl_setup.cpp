// Per-draw set-up of the transform-and-lighting kernel: the output layout,
// the combined matrices, lights moved into camera space (seed: "Camera Space
// Transformation"), and the choice of kernel build for this CPU.
#include "pipeline/vertex/tnl_setup.h"

#include <algorithm>
#include <cmath>

#include "pipeline/primitive/primitive_state.h"
#include "pipeline/vertex/clip_space_vertices.h"
#include "pipeline/vertex/matrix_math.h"

namespace d3d8cpu::pipeline {

namespace {

// A margin inside the published guard band, so that vertices the clipper
// puts on a guard plane stay inside it after the divide by w.
constexpr float kGuardMargin = 64.0f;

void normalize3(double v[3]) {
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len > 0)
        for (unsigned i = 0; i < 3; ++i) v[i] /= len;
}

void copyRgb(const Color4& c, float out[3]) {
    out[0] = c.r;
    out[1] = c.g;
    out[2] = c.b;
}

CameraLight cameraLight(const Light& light, const Matrix4d& view) {
    CameraLight l;
    l.type = light.type;
    copyRgb(light.diffuse, l.diffuse);
    copyRgb(light.specular, l.specular);
    copyRgb(light.ambient, l.ambient);
    const double p[3] = {light.position.x, light.position.y, light.position.z};
    const double d[3] = {light.direction.x, light.direction.y, light.direction.z};
    double cp[3], cd[3];
    for (unsigned j = 0; j < 3; ++j) {
        cp[j] = p[0] * view[0][j] + p[1] * view[1][j] + p[2] * view[2][j] + view[3][j];
        cd[j] = d[0] * view[0][j] + d[1] * view[1][j] + d[2] * view[2][j];
    }
    normalize3(cd);
    for (unsigned j = 0; j < 3; ++j) {
        l.position[j] = float(cp[j]);
        l.spotAxis[j] = float(cd[j]);
        l.toLight[j] = float(-cd[j]);  // Ldi = -norm(Ld * Mv)
    }
    l.range = light.range;
    l.attenuation[0] = light.attenuation0;
    l.attenuation[1] = light.attenuation1;
    l.attenuation[2] = light.attenuation2;
    l.falloff = light.falloff;
    // Theta and Phi are total cone angles; the comparison uses their halves.
    l.cosHalfTheta = float(std::cos(double(light.theta) * 0.5));
    l.cosHalfPhi = float(std::cos(double(light.phi) * 0.5));
    return l;
}

ColorSource resolveSource(ColorSource source, bool colorVertex, const VertexInputLayout& layout) {
    // A source naming a colour the vertex lacks falls back to the material
    // (reference test_color_vertex).
    if (!colorVertex) return ColorSource::Material;
    if (source == ColorSource::Color1 && !layout[Semantic::Diffuse].present) return ColorSource::Material;
    if (source == ColorSource::Color2 && !layout[Semantic::Specular].present) return ColorSource::Material;
    return source;
}

unsigned requestedWeights(VertexBlend blend) {
    switch (blend) {
    case VertexBlend::Weights1: return 1;
    case VertexBlend::Weights2: return 2;
    case VertexBlend::Weights3: return 3;
    default: return 0;
    }
}

}  // namespace

TnlSetup makeTnlSetup(const GeometryInput& input, const VertexState& vs, const PrimitiveState& ps) {
    TnlSetup s;
    const VertexInputLayout& in = input.layout;
    s.preTransformed = in.preTransformed;
    for (unsigned e = 0; e < kSemanticCount; ++e) {
        const VertexElement& el = in.elements[e];
        if (!el.present) continue;
        const StreamInput& stream = input.streams[el.stream];
        if (stream.data == nullptr) continue;
        FetchInput& f = s.inputs[e];
        f.present = true;
        f.fetch = fetchFunction(el.type);
        f.base = stream.data + el.offset;
        f.stride = stream.stride;
    }
    auto has = [&](Semantic sem) { return s.inputs[unsigned(sem)].present; };
    s.hasNormal = !s.preTransformed && has(Semantic::Normal);
    s.lighting = vs.lighting && !s.preTransformed;

    // output layout
    VertexLayout& layout = s.layout;
    layout.diffuse = layout.add(4);
    const bool litSpecular = s.lighting && vs.specularEnable;
    if (s.lighting ? litSpecular : has(Semantic::Specular)) layout.specular = layout.add(4);
    s.specular = litSpecular;
    if (vs.fogEnable) {
        if (vs.tableFogMode != FogMode::None) {
            layout.fogDepth = layout.add(1);
        } else {
            layout.fog = layout.add(1);
            s.vertexFog = !s.preTransformed && vs.vertexFogMode != FogMode::None;
        }
    }
    s.fogMode = vs.vertexFogMode;
    s.rangeFog = vs.rangeFog;
    s.fogStart = vs.fogStart;
    s.fogEnd = vs.fogEnd;
    s.fogDensity = vs.fogDensity;
    const Matrix4& proj = vs.projection;
    // W-friendly projection (the seed's "A W-Friendly Projection Matrix"): w
    // carries the eye depth; an affine projection leaves w = 1 and fog reads z.
    s.fogDepthFromW = !s.preTransformed &&
                      !(proj.m[0][3] == 0 && proj.m[1][3] == 0 && proj.m[2][3] == 0 && proj.m[3][3] == 1);

    bool stagesNeedNormal = false;
    for (unsigned st = 0; st < kMaxTextureStages; ++st) {
        const TextureStageCoords& tc = vs.stages[st];
        if (!tc.used) continue;
        StageOutput o;
        o.source = s.preTransformed ? TexCoordSource::PassThru : tc.source;
        const unsigned set = tc.inputSet & 7u;
        o.inputSemantic = uint8_t(unsigned(Semantic::TexCoord0) + set);
        const VertexElement& el = in.elements[o.inputSemantic];
        o.inputSize = uint8_t(el.present && has(Semantic(o.inputSemantic)) ? componentCount(el.type) : 0);
        o.transformCount = s.preTransformed ? 0 : tc.transformCount;
        const unsigned generatedSize = o.source == TexCoordSource::PassThru ? std::max<unsigned>(o.inputSize, 1) : 3;
        o.outputSize = uint8_t(o.transformCount != 0 ? o.transformCount : generatedSize);
        o.outputOffset = layout.add(o.outputSize);
        for (unsigned r = 0; r < 4; ++r)
            for (unsigned c = 0; c < 4; ++c) o.matrix[r][c] = tc.transform.m[r][c];
        layout.texCoord[st] = o.outputOffset;
        layout.texCoordSize[st] = o.outputSize;
        if (o.source == TexCoordSource::CameraSpaceNormal || o.source == TexCoordSource::CameraSpaceReflectionVector)
            stagesNeedNormal = true;
        s.stages.push_back(o);
    }

    const bool points = input.primitiveType == PrimitiveType::PointList || ps.fill == FillMode::Point;
    if (points) layout.pointSize = layout.add(1);
    s.pointSizeFromVertex = has(Semantic::PointSize);
    s.pointSize = vs.pointSize;
    s.pointSizeMin = vs.pointSizeMin;
    s.pointSizeMax = vs.pointSizeMax;
    s.pointScale = vs.pointScaleEnable && !s.preTransformed;
    s.pointScaleA = vs.pointScaleA;
    s.pointScaleB = vs.pointScaleB;
    s.pointScaleC = vs.pointScaleC;
    s.viewportHeight = float(ps.viewport.height);

    // guard band, in clip space for transformed vertices
    const float width = float(std::max<uint32_t>(ps.viewport.width, 1));
    const float height = float(std::max<uint32_t>(ps.viewport.height, 1));
    const float lo = kGuardBandMin + kGuardMargin, hi = kGuardBandMax - kGuardMargin;
    s.guardMin = lo;
    s.guardMax = hi;
    s.guardLeft = (lo - float(ps.viewport.x)) * 2.0f / width - 1.0f;
    s.guardRight = (hi - float(ps.viewport.x)) * 2.0f / width - 1.0f;
    s.guardTop = 1.0f - (lo - float(ps.viewport.y)) * 2.0f / height;
    s.guardBottom = 1.0f - (hi - float(ps.viewport.y)) * 2.0f / height;

    s.stageData = s.stages.data();
    s.stageCount = unsigned(s.stages.size());
    if (s.preTransformed) {
        s.components = layout.floatsPerVertex;
        return s;
    }

    // transforms
    const Matrix4d view = toDouble(vs.view);
    s.tweening = vs.vertexBlend == VertexBlend::Tweening;
    s.tweenFactor = vs.tweenFactor;
    const unsigned available = has(Semantic::BlendWeight) ? componentCount(in[Semantic::BlendWeight].type) : 0;
    s.blendWeights = std::min(requestedWeights(vs.vertexBlend), std::min(available, kMaxBlendMatrices - 1));
    s.indexedBlend = vs.indexedVertexBlend && has(Semantic::BlendIndices) && vs.vertexBlend != VertexBlend::Disable &&
                     vs.vertexBlend != VertexBlend::Tweening;
    const size_t matrixCount = s.indexedBlend ? kMaxBlendMatrixIndex + 1 : s.blendWeights + 1;
    for (size_t k = 0; k < matrixCount; ++k) {
        const Matrix4 world = k < vs.world.size() ? vs.world[k] : Matrix4{};
        const Matrix4d wv = multiply(toDouble(world), view);
        s.worldView.push_back(toFloat16(wv));
        s.normalMatrix.push_back(normalMatrix(wv));
    }
    for (unsigned r = 0; r < 4; ++r)
        for (unsigned c = 0; c < 4; ++c) s.projection[r][c] = proj.m[r][c];
    s.normalizeNormals = vs.normalizeNormals;
    s.needNormal = s.hasNormal && (s.lighting || stagesNeedNormal);
    s.localViewer = vs.localViewer;

    // lighting
    if (s.lighting) {
        s.material = vs.material;
        s.diffuseSource = resolveSource(vs.diffuseSource, vs.colorVertex, in);
        s.specularSource = resolveSource(vs.specularSource, vs.colorVertex, in);
        s.ambientSource = resolveSource(vs.ambientSource, vs.colorVertex, in);
        s.emissiveSource = resolveSource(vs.emissiveSource, vs.colorVertex, in);
        copyRgb(vs.ambient, s.globalAmbient);
        for (const Light& light : vs.lights) s.lights.push_back(cameraLight(light, view));
    }

    // user clip planes into camera space: dot(plane, p_world) with
    // p_world = p_camera * inverse(view) is p_camera . (inverse(view) * plane).
    if (ps.clipping && ps.clipPlaneEnable != 0) {
        Matrix4d viewInverse;
        invert(view, viewInverse);
        for (unsigned k = 0; k < kMaxUserClipPlanes; ++k) {
            if (!(ps.clipPlaneEnable & (1u << k))) continue;
            s.userPlaneBit[s.userPlaneCount] = uint16_t(clip::kPlane0 << k);
            float* out = s.userPlanes[s.userPlaneCount++];
            for (unsigned i = 0; i < 4; ++i) {
                double sum = 0;
                for (unsigned j = 0; j < 4; ++j) sum += viewInverse[i][j] * ps.clipPlanes[k][j];
                out[i] = float(sum);
            }
        }
    }
    s.components = layout.floatsPerVertex + s.userPlaneCount;
    s.worldViewData = s.worldView[0].data();
    s.normalMatrixData = s.normalMatrix[0].data();
    s.lightData = s.lights.data();
    s.lightCount = unsigned(s.lights.size());
    return s;
}

const TnlSetup& TnlSetupCache::setup(const GeometryInput& input, const VertexState& vertex,
                                     const PrimitiveState& primitive, uint64_t version) {
    uint32_t inputs = 0;
    for (unsigned e = 0; e < kSemanticCount; ++e) {
        const VertexElement& el = input.layout.elements[e];
        if (el.present && input.streams[el.stream].data != nullptr) inputs |= 1u << e;
    }
    const bool points = input.primitiveType == PrimitiveType::PointList || primitive.fill == FillMode::Point;
    if (version == 0 || version != m_version || inputs != m_inputs || points != m_points) {
        m_setup = makeTnlSetup(input, vertex, primitive);
        m_version = version;
        m_inputs = inputs;
        m_points = points;
        return m_setup;
    }
    for (unsigned e = 0; e < kSemanticCount; ++e) {
        if (!(inputs & (1u << e))) continue;
        const VertexElement& el = input.layout.elements[e];
        const StreamInput& stream = input.streams[el.stream];
        m_setup.inputs[e].base = stream.data + el.offset;
        m_setup.inputs[e].stride = stream.stride;
    }
    return m_setup;
}

KernelOutput kernelOutput(ClipSpaceVertices& vertices) {
    KernelOutput out;
    out.data = vertices.data.data();
    out.stride = vertices.stride;
    out.clipCodes = vertices.clipCodes.data();
    out.first = vertices.first;
    out.count = vertices.count;
    return out;
}

bool cpuHasAvx2() {
    static const bool avx2 = __builtin_cpu_supports("avx2");
    return avx2;
}

void runTnl(const TnlSetup& setup, ClipSpaceVertices& out) { runTnl(setup, out, 0, out.count); }

void runTnl(const TnlSetup& setup, ClipSpaceVertices& out, uint32_t begin, uint32_t end) {
    KernelOutput part = kernelOutput(out);
    part.data += begin;
    part.clipCodes += begin;
    part.first += begin;
    part.count = end - begin;
    if (cpuHasAvx2())
        runTnlAvx2(setup, part);
    else
        runTnlSse2(setup, part);
}

}  // namespace d3d8cpu::pipeline
