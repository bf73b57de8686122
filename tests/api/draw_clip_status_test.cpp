// The device's clip status after draws (D3DCLIPSTATUS8): with D3DRS_CLIPPING
// on, ClipUnion ORs in the clip codes of the vertices a draw processes and
// ClipIntersection ANDs them in; CLIPPING FALSE sets both to zero (DirectX
// documentation of D3DCLIPSTATUS). The expected codes are computed here from
// the documented planes: with identity transforms clip space is the vertex
// position with w = 1, LEFT x < -w, RIGHT x > w, TOP y > w, BOTTOM y < -w,
// FRONT z < 0, BACK z > w, PLANEn where the plane's dot product is negative.
#include <gtest/gtest.h>

#include <vector>

#include "support/test_device.h"

namespace d3d8cpu::test {
namespace {

struct Vertex {
    float x, y, z;
    DWORD color;
};
constexpr DWORD kFvf = D3DFVF_XYZ | D3DFVF_DIFFUSE;

DWORD frustumCode(const Vertex& v) {
    const float w = 1.0f;
    DWORD code = 0;
    if (v.x < -w) code |= D3DCS_LEFT;
    if (v.x > w) code |= D3DCS_RIGHT;
    if (v.y > w) code |= D3DCS_TOP;
    if (v.y < -w) code |= D3DCS_BOTTOM;
    if (v.z < 0) code |= D3DCS_FRONT;
    if (v.z > w) code |= D3DCS_BACK;
    return code;
}

void draw(IDirect3DDevice8* device, const std::vector<Vertex>& vertices) {
    ASSERT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, UINT(vertices.size() / 3), vertices.data(), sizeof(Vertex)),
              D3D_OK);
}

D3DCLIPSTATUS8 clipStatus(IDirect3DDevice8* device) {
    D3DCLIPSTATUS8 status{};
    EXPECT_EQ(device->GetClipStatus(&status), D3D_OK);
    return status;
}

void prepare(IDirect3DDevice8* device) {
    D3DMATRIX identity{};
    identity._11 = identity._22 = identity._33 = identity._44 = 1.0f;
    ASSERT_EQ(device->SetTransform(D3DTS_WORLD, &identity), D3D_OK);
    ASSERT_EQ(device->SetTransform(D3DTS_VIEW, &identity), D3D_OK);
    ASSERT_EQ(device->SetTransform(D3DTS_PROJECTION, &identity), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_LIGHTING, FALSE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
    ASSERT_EQ(device->SetVertexShader(kFvf), D3D_OK);
}

const std::vector<Vertex> kPartlyRight = {
    {-0.5f, -0.5f, 0.5f, 0xffffffff}, {2.0f, 0.0f, 0.5f, 0xffffffff}, {0.0f, 0.5f, 0.5f, 0xffffffff}};
const std::vector<Vertex> kUpperLeft = {
    {-2.0f, 3.0f, 0.5f, 0xffffffff}, {-3.0f, 2.0f, 1.5f, 0xffffffff}, {-2.5f, 2.5f, -0.5f, 0xffffffff}};

TEST(DrawClipStatus, UnionOrsAndIntersectionAndsTheVertexCodes) {
    D3D8CPU_DEVICE(device);
    prepare(device.get());
    const D3DCLIPSTATUS8 initial = clipStatus(device.get());
    EXPECT_EQ(initial.ClipUnion, 0u);
    EXPECT_EQ(initial.ClipIntersection, 0xffffffffu);

    DWORD unionCodes = initial.ClipUnion, intersection = initial.ClipIntersection;
    for (const Vertex& v : kPartlyRight) {
        unionCodes |= frustumCode(v);
        intersection &= frustumCode(v);
    }
    draw(device.get(), kPartlyRight);
    D3DCLIPSTATUS8 status = clipStatus(device.get());
    EXPECT_EQ(status.ClipUnion, unionCodes);
    EXPECT_EQ(status.ClipUnion, DWORD(D3DCS_RIGHT));
    EXPECT_EQ(status.ClipIntersection, intersection);
    EXPECT_EQ(status.ClipIntersection, 0u);

    // Back to the initial values: the status of one object (the documented use).
    const D3DCLIPSTATUS8 reset{0, 0xffffffff};
    ASSERT_EQ(device->SetClipStatus(&reset), D3D_OK);
    unionCodes = 0;
    intersection = 0xffffffff;
    for (const Vertex& v : kUpperLeft) {
        unionCodes |= frustumCode(v);
        intersection &= frustumCode(v);
    }
    draw(device.get(), kUpperLeft);
    status = clipStatus(device.get());
    EXPECT_EQ(status.ClipUnion, unionCodes);
    EXPECT_EQ(status.ClipUnion, DWORD(D3DCS_LEFT | D3DCS_TOP | D3DCS_BACK | D3DCS_FRONT));
    EXPECT_EQ(status.ClipIntersection, intersection);
    EXPECT_EQ(status.ClipIntersection, DWORD(D3DCS_LEFT | D3DCS_TOP));

    // A further draw accumulates.
    for (const Vertex& v : kPartlyRight) {
        unionCodes |= frustumCode(v);
        intersection &= frustumCode(v);
    }
    draw(device.get(), kPartlyRight);
    status = clipStatus(device.get());
    EXPECT_EQ(status.ClipUnion, unionCodes);
    EXPECT_EQ(status.ClipIntersection, intersection);
}

TEST(DrawClipStatus, UserClipPlanesSetTheirBits) {
    D3D8CPU_DEVICE(device);
    prepare(device.get());
    // Plane 1: x >= 0 is inside (a x + b y + c z + d w >= 0).
    const float plane[4] = {1.0f, 0.0f, 0.0f, 0.0f};
    ASSERT_EQ(device->SetClipPlane(1, plane), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_CLIPPLANEENABLE, D3DCLIPPLANE1), D3D_OK);
    DWORD unionCodes = 0, intersection = 0xffffffff;
    for (const Vertex& v : kPartlyRight) {
        const DWORD code = frustumCode(v) | (plane[0] * v.x + plane[3] < 0 ? DWORD(D3DCS_PLANE1) : 0);
        unionCodes |= code;
        intersection &= code;
    }
    draw(device.get(), kPartlyRight);
    const D3DCLIPSTATUS8 status = clipStatus(device.get());
    EXPECT_EQ(status.ClipUnion, unionCodes);
    EXPECT_EQ(status.ClipUnion, DWORD(D3DCS_RIGHT | D3DCS_PLANE1));
    EXPECT_EQ(status.ClipIntersection, intersection);
}

TEST(DrawClipStatus, ClippingOffSetsBothToZero) {
    D3D8CPU_DEVICE(device);
    prepare(device.get());
    ASSERT_EQ(device->SetRenderState(D3DRS_CLIPPING, FALSE), D3D_OK);
    draw(device.get(), kUpperLeft);
    const D3DCLIPSTATUS8 status = clipStatus(device.get());
    EXPECT_EQ(status.ClipUnion, 0u);
    EXPECT_EQ(status.ClipIntersection, 0u);
}

TEST(DrawClipStatus, PretransformedVerticesLeaveItAlone) {
    D3D8CPU_DEVICE(device);
    struct ScreenVertex {
        float x, y, z, rhw;
        DWORD color;
    };
    const ScreenVertex quad[3] = {{-50, -50, 0.5f, 1, 0xffffffff}, {700, 0, 0.5f, 1, 0xffffffff},
                                  {0, 500, 0.5f, 1, 0xffffffff}};
    const D3DCLIPSTATUS8 set{D3DCS_BACK, D3DCS_BACK};
    ASSERT_EQ(device->SetClipStatus(&set), D3D_OK);
    ASSERT_EQ(device->SetVertexShader(D3DFVF_XYZRHW | D3DFVF_DIFFUSE), D3D_OK);
    ASSERT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, quad, sizeof(ScreenVertex)), D3D_OK);
    const D3DCLIPSTATUS8 status = clipStatus(device.get());
    EXPECT_EQ(status.ClipUnion, DWORD(D3DCS_BACK));
    EXPECT_EQ(status.ClipIntersection, DWORD(D3DCS_BACK));
}

}  // namespace
}  // namespace d3d8cpu::test
