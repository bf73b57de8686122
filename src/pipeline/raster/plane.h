// The plane equation of one value interpolated across a primitive: set-up
// writes them, the tile rasterizer and the fused kernels read them in place.
#pragma once

namespace d3d8cpu::pipeline::raster {

// q(px, py) = a + dadx * (px - x0) + dady * (py - y0).
struct Plane {
    float a, dadx, dady;
};

}  // namespace d3d8cpu::pipeline::raster
