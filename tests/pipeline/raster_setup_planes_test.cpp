// Triangle set-up's attribute planes (two components at a time in SSE2)
// against the plane formula evaluated here in scalar double arithmetic:
// gradients over the snapped vertex positions, q = value (times 1/w when the
// vertices' w differ), dq/dx = x1 (q1 - q0) + x2 (q2 - q0). Bit for bit, for
// odd and even component counts, flat shading, perspective and affine.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "raster_test_support.h"

namespace d3d8cpu::pipeline::test {
namespace {

struct Expected {
    float a, dadx, dady;
};

Expected expectedPlane(const double x[3], const double y[3], double q0, double q1, double q2) {
    const double d1x = x[1] - x[0], d1y = y[1] - y[0], d2x = x[2] - x[0], d2y = y[2] - y[0];
    const double det = d1x * d2y - d2x * d1y;
    const double gx1 = d2y / det, gx2 = -d1y / det, gy1 = -d2x / det, gy2 = d1x / det;
    const double d1 = q1 - q0, d2 = q2 - q0;
    return Expected{float(q0), float(gx1 * d1 + gx2 * d2), float(gy1 * d1 + gy2 * d2)};
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void checkPlanes(unsigned texCoordSize, bool flat, bool perspective, uint32_t seed) {
    ScreenPrimitives primitives;
    primitives.layout.diffuse = primitives.layout.add(4);
    primitives.layout.specular = primitives.layout.add(4);
    primitives.layout.texCoord[0] = primitives.layout.add(uint8_t(texCoordSize));
    primitives.layout.texCoordSize[0] = uint8_t(texCoordSize);
    RasterState state = rasterState(64, 64);
    state.flatShading = flat;
    state.depthBias = 0.0625f;
    const raster::DrawInterpolation interpolation = raster::makeInterpolation(primitives.layout, state);
    const raster::InterpolationLayout& layout = interpolation.polygons;
    ASSERT_GT(layout.smoothCount, 2);

    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> position(2.0f, 60.0f), value(-2.0f, 2.0f), rhw(0.1f, 1.0f);
    const unsigned floats = primitives.layout.floatsPerVertex;
    for (int t = 0; t < 200; ++t) {
        primitives.vertices.clear();
        primitives.triangles.clear();
        const float w = rhw(rng);
        for (int i = 0; i < 3; ++i) {
            std::vector<float> row(floats);
            row[0] = position(rng);
            row[1] = position(rng);
            row[2] = value(rng);
            row[3] = perspective ? rhw(rng) : w;
            for (unsigned c = 4; c < floats; ++c) row[c] = value(rng);
            primitives.vertices.insert(primitives.vertices.end(), row.begin(), row.end());
            primitives.triangles.push_back(uint32_t(i));
        }
        raster::SetupBuffer setup;
        raster::setupPrimitives(primitives, state, interpolation, setup);
        if (setup.primitives.empty()) continue;  // no area or no sample
        ASSERT_EQ(setup.primitives.size(), 1u);
        const raster::PrimitiveSetup& p = setup.primitives[0];
        ASSERT_EQ(setup.planes.size(), size_t(raster::kFirstAttributePlane) + layout.count);

        double x[3], y[3];
        const float* v[3];
        for (int i = 0; i < 3; ++i) {
            v[i] = primitives.vertex(uint32_t(i));
            x[i] = double(float(std::lrint(double(v[i][0]) * 256.0)) / 256.0f);
            y[i] = double(float(std::lrint(double(v[i][1]) * 256.0)) / 256.0f);
        }
        const bool perspectivePlanes = !(v[0][3] == v[1][3] && v[1][3] == v[2][3]);
        EXPECT_EQ(p.perspective, perspectivePlanes);
        auto check = [&](const raster::Plane& got, const Expected& want, unsigned which) {
            EXPECT_TRUE(sameBits(got.a, want.a) && sameBits(got.dadx, want.dadx) && sameBits(got.dady, want.dady))
                << "triangle " << t << " plane " << which << ": " << got.a << " " << got.dadx << " " << got.dady
                << " want " << want.a << " " << want.dadx << " " << want.dady;
        };
        const double bias = state.depthBias;
        check(setup.planes[p.planes + raster::kDepthPlane],
              expectedPlane(x, y, v[0][2] - bias, v[1][2] - bias, v[2][2] - bias), 0);
        check(setup.planes[p.planes + raster::kRhwPlane], expectedPlane(x, y, v[0][3], v[1][3], v[2][3]), 1);
        for (unsigned k = 0; k < layout.count; ++k) {
            const unsigned s = layout.components[k].source;
            const raster::Plane& got = setup.planes[p.planes + raster::kFirstAttributePlane + k];
            if (k >= layout.smoothCount) {
                check(got, Expected{v[0][s], 0.0f, 0.0f}, 2 + k);
            } else if (perspectivePlanes) {
                check(got, expectedPlane(x, y, double(v[0][s]) * v[0][3], double(v[1][s]) * v[1][3], double(v[2][s]) * v[2][3]), 2 + k);
            } else {
                check(got, expectedPlane(x, y, v[0][s], v[1][s], v[2][s]), 2 + k);
            }
        }
    }
}

TEST(RasterSetupPlanes, PerspectiveEvenAndOddComponentCounts) {
    checkPlanes(2, false, true, 1);
    checkPlanes(3, false, true, 2);
}

TEST(RasterSetupPlanes, AffineWhenEveryWIsTheSame) {
    checkPlanes(2, false, false, 3);
    checkPlanes(1, false, false, 4);
}

TEST(RasterSetupPlanes, FlatShadingKeepsTheProvokingColours) { checkPlanes(3, true, true, 5); }

}  // namespace
}  // namespace d3d8cpu::pipeline::test
