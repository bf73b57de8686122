// Everything the transform-and-lighting kernel needs for one draw, derived
// once from the frozen state: which inputs are fetched and how, the combined
// matrices, the lights in camera space, where each output goes. The kernel
// branches only on these per-draw constants, never per vertex.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "pipeline/primitive/primitive_state.h"
#include "pipeline/screen_primitives.h"
#include "pipeline/vertex/vertex_fetch.h"
#include "pipeline/vertex/vertex_state.h"

namespace d3d8cpu::pipeline {

struct ClipSpaceVertices;

struct FetchInput {
    bool present = false;
    FetchFunction fetch = nullptr;
    const uint8_t* base = nullptr;  // stream data + element offset (vertex 0)
    uint32_t stride = 0;
};

struct CameraLight {
    LightType type = LightType::Directional;
    float diffuse[3], specular[3], ambient[3];
    float position[3];     // point, spot: camera space
    float toLight[3];      // directional: normalised direction towards the light
    float spotAxis[3];     // spot: normalised direction the light travels
    float range = 0;
    float attenuation[3];
    float cosHalfTheta = 1, cosHalfPhi = 1, falloff = 1;
};

// Where a texture stage's output coordinates come from.
struct StageOutput {
    TexCoordSource source = TexCoordSource::PassThru;
    uint8_t inputSemantic = 0;   // PASSTHRU: Semantic::TexCoord0 + set
    uint8_t inputSize = 0;       // PASSTHRU: floats in that set (0: the set is missing)
    uint8_t transformCount = 0;  // 0: no texture transform
    uint8_t outputOffset = 0;
    uint8_t outputSize = 0;
    float matrix[4][4];
};

// The post-transform array as the kernel writes it: raw storage only, so
// that the kernel builds use no library code (see runTnl).
struct KernelOutput {
    float* data = nullptr;     // component c of vertex i at data[c * stride + i]
    uint32_t stride = 0;
    uint16_t* clipCodes = nullptr;
    uint32_t first = 0, count = 0;
};

struct TnlSetup {
    TnlSetup() = default;
    // Moves keep the vectors' storage, which the raw views below point into.
    TnlSetup(TnlSetup&&) = default;
    TnlSetup& operator=(TnlSetup&&) = default;
    TnlSetup(const TnlSetup&) = delete;
    TnlSetup& operator=(const TnlSetup&) = delete;

    bool preTransformed = false;
    FetchInput inputs[kSemanticCount] = {};

    // output component offsets (VertexLayout), kAbsent where absent
    VertexLayout layout;
    unsigned components = 4;  // layout floats + user plane distances
    unsigned userPlaneCount = 0;
    float userPlanes[kMaxUserClipPlanes][4];  // camera space
    uint16_t userPlaneBit[kMaxUserClipPlanes];  // D3DCS_PLANEn of each

    // guard band in clip space: outside when x < guardLeft * w, ...
    float guardLeft = -1, guardRight = 1, guardTop = 1, guardBottom = -1;
    // pre-transformed vertices: the guard band in screen pixels
    float guardMin = kGuardBandMin, guardMax = kGuardBandMax;

    // transform
    unsigned blendWeights = 0;    // weights read from the vertex (the last matrix gets 1 - sum)
    bool indexedBlend = false;
    bool tweening = false;
    float tweenFactor = 0;
    std::vector<std::array<float, 16>> worldView;    // row-major 4x4 per blend matrix
    std::vector<std::array<float, 9>> normalMatrix;  // inverse transpose of worldView's 3x3
    const float* worldViewData = nullptr;             // the two above, contiguous
    const float* normalMatrixData = nullptr;
    float projection[4][4];
    bool needNormal = false;

    // lighting
    bool lighting = false;
    bool hasNormal = false;
    bool normalizeNormals = false;
    bool specular = false;      // lit specular is computed
    bool localViewer = false;
    ColorSource diffuseSource = ColorSource::Material, specularSource = ColorSource::Material;
    ColorSource ambientSource = ColorSource::Material, emissiveSource = ColorSource::Material;
    Material material;
    float globalAmbient[3];
    std::vector<CameraLight> lights;
    const CameraLight* lightData = nullptr;
    unsigned lightCount = 0;

    // fog
    bool vertexFog = false;     // the fog factor from the distance (otherwise: the specular alpha)
    FogMode fogMode = FogMode::None;
    bool rangeFog = false;
    float fogStart = 0, fogEnd = 1, fogDensity = 1;
    bool fogDepthFromW = false; // table fog: eye w (w-friendly projection) or z

    // texture coordinates
    std::vector<StageOutput> stages;
    const StageOutput* stageData = nullptr;
    unsigned stageCount = 0;

    // point size
    bool pointSizeFromVertex = false;
    float pointSize = 1, pointSizeMin = 0, pointSizeMax = 64;
    bool pointScale = false;
    float pointScaleA = 1, pointScaleB = 0, pointScaleC = 0, viewportHeight = 1;
};

TnlSetup makeTnlSetup(const GeometryInput& input, const VertexState& vertex, const PrimitiveState& primitive);

// The last draw's TnlSetup, kept while the draw's geometry state version
// (DrawCall::versions.geometry, non-zero) and what else the setup depends on
// -- which inputs have a stream, whether points are drawn -- are the same;
// only the inputs' stream addresses and strides are set per draw.
class TnlSetupCache {
public:
    const TnlSetup& setup(const GeometryInput& input, const VertexState& vertex, const PrimitiveState& primitive,
                          uint64_t version);

private:
    uint64_t m_version = 0;
    uint32_t m_inputs = 0;  // bit e: semantic e is present and has a stream
    bool m_points = false;
    TnlSetup m_setup;
};

// Runs the kernel over out.count vertices starting at out.first (out already
// sized for setup.components), in the best build this CPU runs.
void runTnl(const TnlSetup& setup, ClipSpaceVertices& out);
// Vertices [begin, end) of `out` only (threads process parts of a draw);
// `begin` a multiple of kTnlRangeAlignment, so that no batch of the kernel
// (whose stores are whole batches) writes into another part.
constexpr uint32_t kTnlRangeAlignment = 16;
void runTnl(const TnlSetup& setup, ClipSpaceVertices& out, uint32_t begin, uint32_t end);

// The kernel's builds; they give the same bits (tests compare them). They
// read the setup's raw views and write through KernelOutput only: an inline
// library function instantiated in the -mavx2 file could otherwise be linked
// in place of the baseline copy everywhere.
void runTnlSse2(const TnlSetup& setup, const KernelOutput& out);
void runTnlAvx2(const TnlSetup& setup, const KernelOutput& out);
KernelOutput kernelOutput(ClipSpaceVertices& vertices);
bool cpuHasAvx2();

}  // namespace d3d8cpu::pipeline
