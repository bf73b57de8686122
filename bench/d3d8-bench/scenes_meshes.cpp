// The transformed scenes: geometry (lit spheres), textured (lit, textured
// tori), multitex_fog (two-stage terrain with fog) and shader (the tori
// through vs.1.1 / ps.1.1).
#include <d3dx8math.h>

#include <cstring>

#include "procedural.h"
#include "scene.h"

namespace d3d8bench {
namespace {

constexpr float kPi = 3.14159265358979323846f;

struct Camera {
    D3DXMATRIX view, projection;
};

Camera camera(const D3DXVECTOR3& eye, UINT width, UINT height) {
    Camera c;
    const D3DXVECTOR3 at(0, 0, 0), up(0, 1, 0);
    D3DXMatrixLookAtLH(&c.view, &eye, &at, &up);
    D3DXMatrixPerspectiveFovLH(&c.projection, kPi / 4, float(width) / float(height), 1.0f, 100.0f);
    return c;
}

void setCamera(IDirect3DDevice8* device, const Camera& c) {
    device->SetTransform(D3DTS_VIEW, &c.view);
    device->SetTransform(D3DTS_PROJECTION, &c.projection);
}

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
    std::memcpy(p, mesh.vertices.data(), vbBytes);
    (*vb)->Unlock();
    if (FAILED((*ib)->Lock(0, 0, &p, 0))) return false;
    std::memcpy(p, mesh.indices.data(), ibBytes);
    (*ib)->Unlock();
    return true;
}

// The directional light of `geometry` and the scenes' material: diffuse =
// ambient = (0.8, 0.6, 0.4), ambient render state 0x00202020.
void lighting(IDirect3DDevice8* device, bool specular) {
    D3DLIGHT8 light{};
    light.Type = D3DLIGHT_DIRECTIONAL;
    light.Diffuse = {1, 1, 1, 1};
    if (specular) light.Specular = light.Diffuse;
    light.Direction = {0.3f, -1.0f, 0.5f};
    device->SetLight(0, &light);
    device->LightEnable(0, TRUE);
    D3DMATERIAL8 material{};
    material.Diffuse = material.Ambient = {0.8f, 0.6f, 0.4f, 1.0f};
    if (specular) {
        material.Specular = {1, 1, 1, 1};
        material.Power = 20;
    }
    device->SetMaterial(&material);
    device->SetRenderState(D3DRS_LIGHTING, TRUE);
    device->SetRenderState(D3DRS_AMBIENT, 0x00202020);
    device->SetRenderState(D3DRS_SPECULARENABLE, specular);
}

class MeshScene : public Scene {
public:
    ~MeshScene() override {
        if (m_vb) m_vb->Release();
        if (m_ib) m_ib->Release();
        for (IDirect3DTexture8* t : m_textures) {
            if (t) t->Release();
        }
    }
    long triangles() const override { return long(m_triangles) * long(m_worlds.size()); }
    long drawCalls() const override { return long(m_worlds.size()); }
    bool draw(IDirect3DDevice8* device) override {
        if (FAILED(device->SetStreamSource(0, m_vb, m_stride)) || FAILED(device->SetIndices(m_ib, 0))) return false;
        for (const D3DXMATRIX& world : m_worlds) {
            if (!setWorld(device, world)) return false;
            if (FAILED(device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, m_vertices, 0, m_triangles))) return false;
        }
        return true;
    }

protected:
    virtual bool setWorld(IDirect3DDevice8* device, const D3DXMATRIX& world) {
        return SUCCEEDED(device->SetTransform(D3DTS_WORLD, &world));
    }
    template <class Vertex, class Index>
    bool load(IDirect3DDevice8* device, const Mesh<Vertex, Index>& mesh, DWORD fvf) {
        m_stride = sizeof(Vertex);
        m_vertices = UINT(mesh.vertices.size());
        m_triangles = UINT(mesh.indices.size() / 3);
        return upload(device, mesh, fvf, &m_vb, &m_ib);
    }

    IDirect3DVertexBuffer8* m_vb = nullptr;
    IDirect3DIndexBuffer8* m_ib = nullptr;
    IDirect3DTexture8* m_textures[2] = {};
    UINT m_stride = 0, m_vertices = 0, m_triangles = 0;
    std::vector<D3DXMATRIX> m_worlds;
    Camera m_camera{};
};

class GeometryScene : public MeshScene {
public:
    std::string create(IDirect3DDevice8* device, UINT width, UINT height) override {
        if (!load(device, sphere(), D3DFVF_XYZ | D3DFVF_NORMAL)) return "buffer creation failed";
        for (const float x : {-1.2f, 1.2f}) {
            for (const float y : {-1.2f, 1.2f}) {
                D3DXMATRIX m;
                D3DXMatrixTranslation(&m, x, y, 0);
                m_worlds.push_back(m);
            }
        }
        m_camera = camera(D3DXVECTOR3(0, 3, -8), width, height);
        setCamera(device, m_camera);
        device->SetVertexShader(D3DFVF_XYZ | D3DFVF_NORMAL);
        lighting(device, false);
        device->SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE);
        device->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
        device->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW);
        device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
        device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_DIFFUSE);
        return {};
    }
};

std::vector<std::vector<uint32_t>> levelsOf(const std::vector<Image>& images) {
    std::vector<std::vector<uint32_t>> levels;
    for (const Image& i : images) levels.push_back(i.texels);
    return levels;
}

// The 3x3 grid of tori: row 0 on top, world = RotationY(0.3 i) * Translation.
std::vector<D3DXMATRIX> toriWorlds() {
    std::vector<D3DXMATRIX> worlds;
    for (int i = 0; i < 9; ++i) {
        const int row = i / 3, col = i % 3;
        D3DXMATRIX rotation, translation, world;
        D3DXMatrixRotationY(&rotation, 0.3f * float(i));
        D3DXMatrixTranslation(&translation, float(col - 1) * 2, float(1 - row) * 2, 0);
        D3DXMatrixMultiply(&world, &rotation, &translation);
        worlds.push_back(world);
    }
    return worlds;
}

void trilinearChecker(IDirect3DDevice8* device, IDirect3DTexture8* texture) {
    device->SetTexture(0, texture);
    device->SetTextureStageState(0, D3DTSS_MINFILTER, D3DTEXF_LINEAR);
    device->SetTextureStageState(0, D3DTSS_MAGFILTER, D3DTEXF_LINEAR);
    device->SetTextureStageState(0, D3DTSS_MIPFILTER, D3DTEXF_LINEAR);
}

class TexturedScene : public MeshScene {
public:
    bool textured() const override { return true; }
    std::string create(IDirect3DDevice8* device, UINT width, UINT height) override {
        if (!load(device, torus(), D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1)) return "buffer creation failed";
        m_textures[0] = makeTexture(device, levelsOf(checkerMips()), D3DFMT_A8R8G8B8);
        if (!m_textures[0]) return "texture creation failed";
        m_worlds = toriWorlds();
        m_camera = camera(D3DXVECTOR3(0, 3, -8), width, height);
        setCamera(device, m_camera);
        device->SetVertexShader(D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1);
        lighting(device, true);
        D3DLIGHT8 point{};
        point.Type = D3DLIGHT_POINT;
        point.Diffuse = point.Specular = {0.6f, 0.6f, 1.0f, 1.0f};
        point.Position = {0, 2, -2};
        point.Range = 10;
        point.Attenuation0 = 1;
        point.Attenuation1 = 0.1f;
        device->SetLight(1, &point);
        device->LightEnable(1, TRUE);
        trilinearChecker(device, m_textures[0]);
        device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
        device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        device->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
        device->SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE);
        device->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW);
        return {};
    }
};

class MultitexFogScene : public MeshScene {
public:
    bool textured() const override { return true; }
    std::string create(IDirect3DDevice8* device, UINT width, UINT height) override {
        if (!load(device, terrain(), D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX2)) return "buffer creation failed";
        m_textures[0] = makeTexture(device, levelsOf(checkerMips()), D3DFMT_A8R8G8B8);
        m_textures[1] = makeTexture(device, {noise().texels}, D3DFMT_X8R8G8B8);
        if (!m_textures[0] || !m_textures[1]) return "texture creation failed";
        D3DXMATRIX identity;
        D3DXMatrixIdentity(&identity);
        m_worlds = {identity};
        m_camera = camera(D3DXVECTOR3(0, 4, -12), width, height);
        setCamera(device, m_camera);
        device->SetVertexShader(D3DFVF_XYZ | D3DFVF_DIFFUSE | D3DFVF_TEX2);
        device->SetRenderState(D3DRS_LIGHTING, FALSE);
        device->SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE);
        device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
        trilinearChecker(device, m_textures[0]);
        device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_MODULATE);
        device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        device->SetTextureStageState(0, D3DTSS_COLORARG2, D3DTA_DIFFUSE);
        device->SetTexture(1, m_textures[1]);
        device->SetTextureStageState(1, D3DTSS_COLOROP, D3DTOP_MODULATE2X);
        device->SetTextureStageState(1, D3DTSS_COLORARG1, D3DTA_TEXTURE);
        device->SetTextureStageState(1, D3DTSS_COLORARG2, D3DTA_CURRENT);
        device->SetTextureStageState(1, D3DTSS_TEXCOORDINDEX, 1);
        device->SetTextureStageState(1, D3DTSS_MINFILTER, D3DTEXF_LINEAR);
        device->SetTextureStageState(1, D3DTSS_MAGFILTER, D3DTEXF_LINEAR);
        device->SetTextureStageState(1, D3DTSS_MIPFILTER, D3DTEXF_NONE);
        const float start = 5, end = 25;
        DWORD bits;
        device->SetRenderState(D3DRS_FOGENABLE, TRUE);
        device->SetRenderState(D3DRS_FOGCOLOR, 0x00808090);
        device->SetRenderState(D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR);
        std::memcpy(&bits, &start, 4);
        device->SetRenderState(D3DRS_FOGSTART, bits);
        std::memcpy(&bits, &end, 4);
        device->SetRenderState(D3DRS_FOGEND, bits);
        return {};
    }
};

// vs.1.1 and ps.1.1 of SCENES.md, as tokens.
const DWORD kVertexShader[] = {
    0xFFFE0101,                                   // vs.1.1
    0x00000014, 0xC00F0000, 0x90E40000, 0xA0E40000,  // m4x4 oPos, v0, c0
    0x00000008, 0x80010000, 0x90E40003, 0xA0E40004,  // dp3 r0.x, v3, c4
    0x0000000B, 0x80010000, 0x80000000, 0xA0000007,  // max r0.x, r0.x, c7.x
    0x00000004, 0xD00F0000, 0x80000000, 0xA0E40005, 0xA0E40006,  // mad oD0, r0.x, c5, c6
    0x00000001, 0xE00F0000, 0x90E40007,           // mov oT0, v7
    0x0000FFFF,
};
const DWORD kPixelShader[] = {
    0xFFFF0101,                                   // ps.1.1
    0x00000042, 0xB00F0000,                       // tex t0
    0x00000005, 0x800F0000, 0xB0E40000, 0x90E40000,  // mul r0, t0, v0
    0x0000FFFF,
};
const DWORD kDeclaration[] = {
    D3DVSD_STREAM(0), D3DVSD_REG(0, D3DVSDT_FLOAT3), D3DVSD_REG(3, D3DVSDT_FLOAT3), D3DVSD_REG(7, D3DVSDT_FLOAT2),
    D3DVSD_END(),
};

class ShaderScene : public MeshScene {
public:
    bool textured() const override { return true; }
    ~ShaderScene() override = default;
    std::string create(IDirect3DDevice8* device, UINT width, UINT height) override {
        if (!load(device, torus(), D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1)) return "buffer creation failed";
        m_textures[0] = makeTexture(device, levelsOf(checkerMips()), D3DFMT_A8R8G8B8);
        if (!m_textures[0]) return "texture creation failed";
        if (FAILED(device->CreateVertexShader(kDeclaration, kVertexShader, &m_vs, 0))) return "vertex shaders not supported yet";
        if (FAILED(device->CreatePixelShader(kPixelShader, &m_ps))) return "pixel shaders not supported yet";
        m_worlds = toriWorlds();
        m_camera = camera(D3DXVECTOR3(0, 3, -8), width, height);
        m_width = width;
        m_height = height;
        device->SetVertexShader(m_vs);
        device->SetPixelShader(m_ps);
        trilinearChecker(device, m_textures[0]);
        device->SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE);
        device->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW);
        const float c5[4] = {0.8f, 0.6f, 0.4f, 1.0f}, c6[4] = {0.125f, 0.125f, 0.125f, 1.0f}, c7[4] = {0, 0, 0, 0};
        device->SetVertexShaderConstant(5, c5, 1);
        device->SetVertexShaderConstant(6, c6, 1);
        device->SetVertexShaderConstant(7, c7, 1);
        return {};
    }

    // The middle torus covers the centre; an untouched centre means the
    // programmable pipeline drew nothing.
    std::string verify(IDirect3DDevice8* device) override {
        return backBufferPixel(device, m_width / 2, m_height / 2) == 0x00202040u ? "vertex and pixel shaders do not render yet"
                                                                                  : std::string();
    }

protected:
    bool setWorld(IDirect3DDevice8* device, const D3DXMATRIX& world) override {
        D3DXMATRIX wvp, t;
        D3DXMatrixMultiply(&wvp, &world, &m_camera.view);
        D3DXMatrixMultiply(&wvp, &wvp, &m_camera.projection);
        D3DXMatrixTranspose(&t, &wvp);
        // c4: the direction towards the light, in object space.
        D3DXMATRIX inverse;
        D3DXMatrixInverse(&inverse, nullptr, &world);
        D3DXVECTOR3 toLight(-0.3f, 1.0f, -0.5f), object;
        D3DXVec3TransformNormal(&object, &toLight, &inverse);
        D3DXVec3Normalize(&object, &object);
        const float c4[4] = {object.x, object.y, object.z, 0};
        return SUCCEEDED(device->SetVertexShaderConstant(0, &t, 4)) &&
               SUCCEEDED(device->SetVertexShaderConstant(4, c4, 1));
    }

private:
    DWORD m_vs = 0, m_ps = 0;
    UINT m_width = 0, m_height = 0;
};

}  // namespace

std::unique_ptr<Scene> makeGeometry() { return std::make_unique<GeometryScene>(); }
std::unique_ptr<Scene> makeTextured() { return std::make_unique<TexturedScene>(); }
std::unique_ptr<Scene> makeMultitexFog() { return std::make_unique<MultitexFogScene>(); }
std::unique_ptr<Scene> makeShader() { return std::make_unique<ShaderScene>(); }

}  // namespace d3d8bench
