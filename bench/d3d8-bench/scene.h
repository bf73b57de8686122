// A benchmark scene: created once per run on a device, then drawn once per
// frame between the frame's Clear and Present.
#pragma once

#include <d3d8.h>

#include <memory>
#include <string>
#include <vector>

namespace d3d8bench {

class Scene {
public:
    virtual ~Scene() = default;
    // Creates the scene's resources and state. An empty result means ready;
    // otherwise it says why the scene cannot run (the JSON "skipped" field).
    virtual std::string create(IDirect3DDevice8* device, UINT width, UINT height) = 0;
    // The draws of one frame; false if a call failed.
    virtual bool draw(IDirect3DDevice8* device) = 0;
    virtual long triangles() const = 0;
    // Draw calls per frame (the divisor of api_us_per_draw).
    virtual long drawCalls() const = 0;
    // SCENES.md's pixels covered per frame, 0 where it lists none.
    virtual double pixels() const { return 0; }
    // Whether the scene samples textures (checked with texturesRender()).
    virtual bool textured() const { return false; }
    // After the warm-up frames: why the frame is not the scene's picture (a
    // feature the renderer does not have yet), or empty.
    virtual std::string verify(IDirect3DDevice8* device) {
        (void)device;
        return {};
    }
};

// The scene called `name`, or null.
std::unique_ptr<Scene> makeScene(const std::string& name);
// Every scene name, in SCENES.md's order.
const std::vector<std::string>& sceneNames();

// The back buffer's pixel at (x, y) as 0x00RRGGBB, or 0xFFFFFFFF if it cannot be read.
uint32_t backBufferPixel(IDirect3DDevice8* device, UINT x, UINT y);

// True when a textured draw shows its texture: a red 4x4 texture selected by
// stage 0 must colour a pre-transformed quad. Leaves the device's state as
// it found it (a state block) and clears the back buffer.
bool texturesRender(IDirect3DDevice8* device);

// Makes a MANAGED texture from square D3DCOLOR levels (one per mip).
IDirect3DTexture8* makeTexture(IDirect3DDevice8* device, const std::vector<std::vector<uint32_t>>& levels,
                               D3DFORMAT format);

}  // namespace d3d8bench
