// The pre-transformed scenes: fill, blend, particles, small_draws.
#include <cmath>

#include "procedural.h"
#include "scene.h"

namespace d3d8bench {
namespace {

constexpr DWORD kFvfColor = D3DFVF_XYZRHW | D3DFVF_DIFFUSE;
constexpr DWORD kFvfTextured = D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1;

// Uploads an indexed mesh into WRITEONLY vertex and index buffers.
template <class Vertex, class Index>
bool upload(IDirect3DDevice8* device, const Mesh<Vertex, Index>& mesh, DWORD fvf, IDirect3DVertexBuffer8** vb,
            IDirect3DIndexBuffer8** ib) {
    const UINT vbBytes = UINT(mesh.vertices.size() * sizeof(Vertex)), ibBytes = UINT(mesh.indices.size() * sizeof(Index));
    if (FAILED(device->CreateVertexBuffer(vbBytes, D3DUSAGE_WRITEONLY, fvf, D3DPOOL_MANAGED, vb))) return false;
    if (FAILED(device->CreateIndexBuffer(ibBytes, D3DUSAGE_WRITEONLY, sizeof(Index) == 2 ? D3DFMT_INDEX16 : D3DFMT_INDEX32,
                                         D3DPOOL_MANAGED, ib))) {
        return false;
    }
    BYTE* p = nullptr;
    if (FAILED((*vb)->Lock(0, 0, &p, 0))) return false;
    std::copy(reinterpret_cast<const BYTE*>(mesh.vertices.data()), reinterpret_cast<const BYTE*>(mesh.vertices.data()) + vbBytes, p);
    (*vb)->Unlock();
    if (FAILED((*ib)->Lock(0, 0, &p, 0))) return false;
    std::copy(reinterpret_cast<const BYTE*>(mesh.indices.data()), reinterpret_cast<const BYTE*>(mesh.indices.data()) + ibBytes, p);
    (*ib)->Unlock();
    return true;
}

class IndexedScene : public Scene {
public:
    ~IndexedScene() override {
        if (m_vb) m_vb->Release();
        if (m_ib) m_ib->Release();
        if (m_texture) m_texture->Release();
    }
    bool draw(IDirect3DDevice8* device) override {
        return SUCCEEDED(device->SetStreamSource(0, m_vb, m_stride)) && SUCCEEDED(device->SetIndices(m_ib, 0)) &&
               SUCCEEDED(device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, m_vertices, 0, m_triangles));
    }
    long triangles() const override { return long(m_triangles); }
    long drawCalls() const override { return 1; }

protected:
    IDirect3DVertexBuffer8* m_vb = nullptr;
    IDirect3DIndexBuffer8* m_ib = nullptr;
    IDirect3DTexture8* m_texture = nullptr;
    UINT m_stride = 0, m_vertices = 0, m_triangles = 0;
};

// `fill` and `blend`: 16 full-screen Gouraud quads, no depth test, no culling.
class QuadsScene : public IndexedScene {
public:
    explicit QuadsScene(bool blend) : m_blend(blend) {}
    std::string create(IDirect3DDevice8* device, UINT width, UINT height) override {
        const auto mesh = fullScreenQuads(width, height, m_blend ? 0x80 : 0xFF);
        if (!upload(device, mesh, kFvfColor, &m_vb, &m_ib)) return "buffer creation failed";
        m_stride = sizeof(XyzrhwDiffuse);
        m_vertices = UINT(mesh.vertices.size());
        m_triangles = UINT(mesh.indices.size() / 3);
        m_pixels = 16.0 * width * height;
        device->SetVertexShader(kFvfColor);
        device->SetRenderState(D3DRS_LIGHTING, FALSE);
        device->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE);
        device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        device->SetRenderState(D3DRS_ALPHABLENDENABLE, m_blend);
        device->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
        device->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_INVSRCALPHA);
        // Untextured: stage 0 passes the diffuse colour.
        device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
        device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_DIFFUSE);
        device->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
        device->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_DIFFUSE);
        return {};
    }
    double pixels() const override { return m_pixels; }

private:
    bool m_blend;
    double m_pixels = 0;
};

// Common state of the textured pre-transformed scenes.
void texturedQuadState(IDirect3DDevice8* device, IDirect3DTexture8* texture, D3DTEXTUREFILTERTYPE filter) {
    device->SetVertexShader(kFvfTextured);
    device->SetRenderState(D3DRS_LIGHTING, FALSE);
    device->SetRenderState(D3DRS_ZENABLE, D3DZB_FALSE);
    device->SetTexture(0, texture);
    device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
    device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
    device->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
    device->SetTextureStageState(0, D3DTSS_MINFILTER, filter);
    device->SetTextureStageState(0, D3DTSS_MAGFILTER, filter);
    device->SetTextureStageState(0, D3DTSS_MIPFILTER, D3DTEXF_NONE);
}

// `particles`: 10,000 additive, textured 16x16 quads in one draw.
class ParticlesScene : public IndexedScene {
public:
    bool textured() const override { return true; }
    std::string create(IDirect3DDevice8* device, UINT width, UINT height) override {
        const auto mesh = particles(width, height);
        if (!upload(device, mesh, kFvfTextured, &m_vb, &m_ib)) return "buffer creation failed";
        m_stride = sizeof(XyzrhwDiffuseTex1);
        m_vertices = UINT(mesh.vertices.size());
        m_triangles = UINT(mesh.indices.size() / 3);
        m_texture = makeTexture(device, {radialAlpha().texels}, D3DFMT_A8R8G8B8);
        if (!m_texture) return "texture creation failed";
        texturedQuadState(device, m_texture, D3DTEXF_LINEAR);
        device->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_MODULATE);
        device->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE);
        device->SetTextureStageState(0, D3DTSS_ALPHAARG2, D3DTA_DIFFUSE);
        device->SetRenderState(D3DRS_ALPHABLENDENABLE, TRUE);
        device->SetRenderState(D3DRS_SRCBLEND, D3DBLEND_SRCALPHA);
        device->SetRenderState(D3DRS_DESTBLEND, D3DBLEND_ONE);
        return {};
    }
    double pixels() const override { return 10000.0 * 256; }
};

// `small_draws`: 20,000 DrawPrimitiveUP calls of one 8x8 quad each, the
// texture switched every 10 draws.
class SmallDrawsScene : public Scene {
public:
    bool textured() const override { return true; }
    ~SmallDrawsScene() override {
        for (IDirect3DTexture8* t : m_textures) {
            if (t) t->Release();
        }
    }
    std::string create(IDirect3DDevice8* device, UINT width, UINT height) override {
        m_quads = smallQuads(width, height);
        m_textures[0] = makeTexture(device, {std::vector<uint32_t>(64, 0xFFFFFFFFu)}, D3DFMT_A8R8G8B8);
        m_textures[1] = makeTexture(device, {std::vector<uint32_t>(64, 0xFF808080u)}, D3DFMT_A8R8G8B8);
        if (!m_textures[0] || !m_textures[1]) return "texture creation failed";
        texturedQuadState(device, m_textures[0], D3DTEXF_POINT);
        return {};
    }
    bool draw(IDirect3DDevice8* device) override {
        for (size_t k = 0; k < m_quads.size() / 4; ++k) {
            if (k % 10 == 0 && FAILED(device->SetTexture(0, m_textures[(k / 10) % 2]))) return false;
            if (FAILED(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, &m_quads[4 * k], sizeof(XyzrhwDiffuseTex1)))) {
                return false;
            }
        }
        return true;
    }
    long triangles() const override { return long(m_quads.size() / 2); }
    long drawCalls() const override { return long(m_quads.size() / 4); }
    double pixels() const override { return 20000.0 * 64; }

private:
    std::vector<XyzrhwDiffuseTex1> m_quads;
    IDirect3DTexture8* m_textures[2] = {};
};

}  // namespace

std::unique_ptr<Scene> makeFill() { return std::make_unique<QuadsScene>(false); }
std::unique_ptr<Scene> makeBlend() { return std::make_unique<QuadsScene>(true); }
std::unique_ptr<Scene> makeParticles() { return std::make_unique<ParticlesScene>(); }
std::unique_ptr<Scene> makeSmallDraws() { return std::make_unique<SmallDrawsScene>(); }

}  // namespace d3d8bench
