// Big draws are assembled, clipped and culled in parts, one per thread, each
// part appending its own clipped vertices: the same bits at 1, 2 and 8
// threads for list, strip and fan draws (strip parity and the fan's centre
// across part boundaries) that cross the near plane and the guard band, in
// solid and wireframe fill.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "support/readback.h"
#include "support/test_device.h"

namespace d3d8cpu::test {
namespace {

constexpr UINT kWidth = 256, kHeight = 192;
constexpr DWORD kBackground = 0x00102030;

struct Vertex {
    float x, y, z;
    DWORD color;
};
constexpr DWORD kFvf = D3DFVF_XYZ | D3DFVF_DIFFUSE;

// A (cols+1) x (rows+1) grid on the plane y = -1 from z = -3 (behind the
// eye) to z = 40, x from -120 to 120 (far outside the guard band at the
// near end), colours varying per vertex.
std::vector<Vertex> grid(int cols, int rows) {
    std::vector<Vertex> v;
    for (int r = 0; r <= rows; ++r) {
        for (int c = 0; c <= cols; ++c) {
            const float x = -120.0f + 240.0f * float(c) / float(cols), z = -3.0f + 43.0f * float(r) / float(rows);
            const DWORD red = DWORD(c * 255 / cols), green = DWORD(r * 255 / rows), blue = DWORD((c * 7 + r * 13) & 0xFF);
            v.push_back(Vertex{x, -1.0f + 0.3f * std::sin(0.7f * float(c + r)), z, 0xFF000000 | red << 16 | green << 8 | blue});
        }
    }
    return v;
}

void setCamera(IDirect3DDevice8* device) {
    // Eye at the origin looking down +z, 90 degrees wide, near 0.5, far 50
    // (D3DXMatrixPerspectiveFovLH's matrix, written out).
    const float n = 0.5f, f = 50.0f, yScale = 1.0f, xScale = yScale * float(kHeight) / float(kWidth);
    D3DMATRIX proj = {};
    proj._11 = xScale;
    proj._22 = yScale;
    proj._33 = f / (f - n);
    proj._34 = 1.0f;
    proj._43 = -n * f / (f - n);
    D3DMATRIX identity = {};
    identity._11 = identity._22 = identity._33 = identity._44 = 1.0f;
    device->SetTransform(D3DTS_WORLD, &identity);
    device->SetTransform(D3DTS_VIEW, &identity);
    device->SetTransform(D3DTS_PROJECTION, &proj);
}

std::vector<uint32_t> render(unsigned threads, D3DFILLMODE fill) {
    support::TestDevice device({.width = kWidth, .height = kHeight, .format = D3DFMT_X8R8G8B8, .threads = threads});
    if (!device) {
        ADD_FAILURE() << "CreateDevice failed";
        return {};
    }
    constexpr int kCols = 48, kRows = 40;  // 3,840 triangles in the list
    const std::vector<Vertex> vertices = grid(kCols, kRows);
    std::vector<WORD> list, strip;
    for (int r = 0; r < kRows; ++r) {
        for (int c = 0; c < kCols; ++c) {
            const WORD a = WORD(r * (kCols + 1) + c), b = WORD(a + 1), d = WORD(a + kCols + 1), e = WORD(d + 1);
            list.insert(list.end(), {a, d, b, b, d, e});
        }
    }
    // One long strip over every row pair (degenerate joins), an odd count.
    for (int r = 0; r < kRows; ++r) {
        for (int c = 0; c <= kCols; ++c) {
            strip.push_back(WORD(r * (kCols + 1) + c));
            strip.push_back(WORD((r + 1) * (kCols + 1) + c));
        }
        strip.push_back(WORD((r + 1) * (kCols + 1) + kCols));
        strip.push_back(WORD((r + 1) * (kCols + 1)));
    }
    strip.resize(strip.size() - 3);
    // A fan round a vertex near the eye over the far rows.
    std::vector<WORD> fan{WORD(2 * (kCols + 1) + kCols / 2)};
    for (int c = 0; c <= kCols; ++c) fan.push_back(WORD(kRows * (kCols + 1) + c));
    for (int r = kRows; r >= 0; --r) fan.push_back(WORD(r * (kCols + 1) + kCols));

    setCamera(device.get());
    device->SetRenderState(D3DRS_LIGHTING, FALSE);
    device->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW);  // the grid faces the eye clockwise
    device->SetRenderState(D3DRS_ZFUNC, D3DCMP_LESSEQUAL);
    device->SetRenderState(D3DRS_FILLMODE, fill);
    device->SetVertexShader(kFvf);
    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, kBackground, 1.0f, 0), D3D_OK);
    EXPECT_EQ(device->BeginScene(), D3D_OK);
    const UINT n = UINT(vertices.size());
    EXPECT_EQ(device->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, n, UINT(list.size() / 3), list.data(),
                                             D3DFMT_INDEX16, vertices.data(), sizeof(Vertex)), D3D_OK);
    // The strip and the fan lie above the list (world y + 0.4), so that they show.
    D3DMATRIX raised = {};
    raised._11 = raised._22 = raised._33 = raised._44 = 1.0f;
    raised._42 = 0.4f;
    device->SetTransform(D3DTS_WORLD, &raised);
    EXPECT_EQ(device->DrawIndexedPrimitiveUP(D3DPT_TRIANGLESTRIP, 0, n, UINT(strip.size() - 2), strip.data(),
                                             D3DFMT_INDEX16, vertices.data(), sizeof(Vertex)), D3D_OK);
    device->SetRenderState(D3DRS_ZFUNC, D3DCMP_ALWAYS);
    device->SetRenderState(D3DRS_ZWRITEENABLE, FALSE);
    EXPECT_EQ(device->DrawIndexedPrimitiveUP(D3DPT_TRIANGLEFAN, 0, n, UINT(fan.size() - 2), fan.data(),
                                             D3DFMT_INDEX16, vertices.data(), sizeof(Vertex)), D3D_OK);
    EXPECT_EQ(device->EndScene(), D3D_OK);
    return support::renderTargetImage(device.get()).argb;
}

class ThreadClippedParts : public ::testing::TestWithParam<D3DFILLMODE> {};

TEST_P(ThreadClippedParts, SameBytesForEveryThreadCount) {
    const std::vector<uint32_t> one = render(1, GetParam());
    ASSERT_EQ(one.size(), size_t(kWidth) * kHeight);
    // The grid covers the lower part of the picture (it would not if the
    // primitives crossing the near plane were lost).
    size_t drawn = 0;
    for (uint32_t p : one) drawn += (p & 0xFFFFFF) != kBackground;
    EXPECT_GT(drawn, one.size() / (GetParam() == D3DFILL_SOLID ? 4 : 20));
    for (unsigned threads : {2u, 8u}) {
        const std::vector<uint32_t> other = render(threads, GetParam());
        ASSERT_EQ(other.size(), one.size());
        size_t differing = 0;
        for (size_t i = 0; i < one.size(); ++i) differing += one[i] != other[i];
        EXPECT_EQ(differing, 0u) << threads << " threads against 1";
    }
}

INSTANTIATE_TEST_SUITE_P(Fill, ThreadClippedParts, ::testing::Values(D3DFILL_SOLID, D3DFILL_WIREFRAME),
                         [](const ::testing::TestParamInfo<D3DFILLMODE>& info) {
                             return std::string(info.param == D3DFILL_SOLID ? "Solid" : "Wireframe");
                         });

// Big draws fold their vertices' clip codes in parts (D3DCLIPSTATUS8: the
// union ORs and the intersection ANDs every processed vertex's codes). With
// identity transforms clip space is the position with w = 1: RIGHT x > 1,
// TOP y > 1, BACK z > 1, FRONT z < 0 (the documented planes).
D3DCLIPSTATUS8 bigDrawClipStatus(unsigned threads) {
    support::TestDevice device({.width = 64, .height = 64, .threads = threads});
    if (!device) {
        ADD_FAILURE() << "CreateDevice failed";
        return {};
    }
    D3DMATRIX identity = {};
    identity._11 = identity._22 = identity._33 = identity._44 = 1.0f;
    device->SetTransform(D3DTS_WORLD, &identity);
    device->SetTransform(D3DTS_VIEW, &identity);
    device->SetTransform(D3DTS_PROJECTION, &identity);
    device->SetRenderState(D3DRS_LIGHTING, FALSE);
    device->SetVertexShader(kFvf);
    // 3 x 4,400 vertices, all right of the frustum, the first also behind it,
    // one in the last third also above it and the very last one inside in x
    // but in front: only a fold over every part gets both codes right.
    std::vector<Vertex> v(3 * 4400, Vertex{2.0f, 0.0f, 0.5f, 0xFFFFFFFF});
    v.front().z = 1.5f;
    v[v.size() - 7].y = 3.0f;
    v.back() = Vertex{0.0f, 0.0f, -0.5f, 0xFFFFFFFF};
    const D3DCLIPSTATUS8 start{0, 0xFFFFFFFF};  // so that the draw's intersection shows
    EXPECT_EQ(device->SetClipStatus(&start), D3D_OK);
    EXPECT_EQ(device->BeginScene(), D3D_OK);
    EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, UINT(v.size() / 3), v.data(), sizeof(Vertex)), D3D_OK);
    EXPECT_EQ(device->EndScene(), D3D_OK);
    D3DCLIPSTATUS8 status{};
    EXPECT_EQ(device->GetClipStatus(&status), D3D_OK);
    return status;
}

TEST(ThreadClippedParts, ClipStatusOfABigDrawFoldsEveryPart) {
    // Without the last vertex the intersection would be RIGHT.
    for (unsigned threads : {1u, 2u, 8u}) {
        const D3DCLIPSTATUS8 status = bigDrawClipStatus(threads);
        EXPECT_EQ(status.ClipUnion, DWORD(D3DCS_RIGHT | D3DCS_TOP | D3DCS_BACK | D3DCS_FRONT)) << threads << " threads";
        EXPECT_EQ(status.ClipIntersection, 0u) << threads << " threads";
    }
}

}  // namespace
}  // namespace d3d8cpu::test
