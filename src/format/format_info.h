// One row per D3DFORMAT: what the bits mean, how texels are grouped in blocks,
// what the device supports the format for, and the row codecs chosen once per
// format so that no inner loop switches on the format.
#pragma once

#include <cstdint>

#include "format/format.h"

namespace d3d8cpu::format {

enum class FormatKind : uint8_t {
    Colour,           // RGB(A) unorm channels
    Luminance,        // L, optionally with alpha
    Bump,             // signed U/V(/W/Q) channels, possibly with unsigned L or A
    Palette,          // 8-bit index into a 256-entry palette
    Yuv,              // 4:2:2 video formats in 2x1 blocks
    BlockCompressed,  // DXTn, 4x4 blocks
    Depth,            // depth only
    DepthStencil,     // depth and stencil
    Buffer,           // vertex and index buffer formats
};

// What a bit field of a pixel holds. Unused marks the X bits.
enum class Channel : uint8_t {
    Red, Green, Blue, Alpha, Luminance, Index, U, V, W, Q, Depth, Stencil, Unused,
};

// A field of the pixel read as a little-endian integer of blockBytes bytes.
struct BitField {
    Channel channel;
    uint8_t shift;
    uint8_t bits;
    bool isSigned;  // two's complement (the U/V/W/Q of bump formats)
};

// What the device supports a format for (CheckDeviceFormat and friends).
enum class Support : uint32_t {
    None = 0,
    Texture = 1u << 0,
    CubeTexture = 1u << 1,
    VolumeTexture = 1u << 2,
    RenderTarget = 1u << 3,   // rendering into it works (the encoders write it)
    DepthStencil = 1u << 4,
    DisplayMode = 1u << 5,    // an adapter display format
    BackBuffer = 1u << 6,     // a swap-chain back-buffer format
    LockableDepth = 1u << 7,  // a depth format whose surfaces can be locked
    VertexBuffer = 1u << 8,
    IndexBuffer = 1u << 9,
};

constexpr Support operator|(Support a, Support b) {
    return static_cast<Support>(static_cast<uint32_t>(a) | static_cast<uint32_t>(b));
}
constexpr bool has(Support set, Support flag) {
    return (static_cast<uint32_t>(set) & static_cast<uint32_t>(flag)) != 0;
}

// Row codecs. A row call covers texels x .. x+count-1 of one texel row;
// `blockRow` is the start of the block row holding that texel row (surface
// base + (y / blockHeight) * pitch) and `yInBlock` is y % blockHeight. Texels
// are written to out[0 .. count-1]. `palette` (256 entries) is used by the
// palette formats only and may be null for the others.
using DecodeFloatFn = void (*)(const uint8_t* blockRow, uint32_t yInBlock, uint32_t x,
                               uint32_t count, Rgba* out, const PaletteEntry* palette);
// 8-bit output is D3DCOLOR: 0xAARRGGBB.
using DecodeArgb8Fn = void (*)(const uint8_t* blockRow, uint32_t yInBlock, uint32_t x,
                               uint32_t count, uint32_t* out, const PaletteEntry* palette);
// Encoders round to nearest and clamp; X bits are written as ones. `row` is
// the start of the (1-texel-high) row.
using EncodeFloatFn = void (*)(uint8_t* row, uint32_t x, uint32_t count, const Rgba* in);
using EncodeArgb8Fn = void (*)(uint8_t* row, uint32_t x, uint32_t count, const uint32_t* in);

struct FormatInfo {
    Format format;
    const char* name;  // the SDK name, "D3DFMT_A8R8G8B8"
    FormatKind kind;
    uint8_t blockWidth;    // texels per block horizontally (1 unless YUV or DXT)
    uint8_t blockHeight;   // 4 for DXT, else 1
    uint8_t blockBytes;    // bytes per block (bytes per pixel for unblocked formats)
    uint8_t bitsPerPixel;  // bits per texel on average (4 for DXT1, 16 for YUY2)
    uint8_t fieldCount;
    BitField fields[4];    // fieldCount entries; none for YUV, DXT and buffers
    uint8_t depthBits;
    uint8_t stencilBits;
    uint8_t maxChannelBits;  // widest colour field; 8 for YUV/DXT/palette (their 8-bit path is exact)
    bool hasAlpha;           // alpha is stored (palette formats: in the palette or texel)
    Support support;
    DecodeFloatFn decodeFloat;  // null: not a texel format (depth, buffers)
    DecodeArgb8Fn decodeArgb8;  // null: no meaningful 8-bit form (signed formats)
    EncodeFloatFn encodeFloat;  // null: not encodable texel by texel (palette, DXT)
    EncodeArgb8Fn encodeArgb8;
};

// The row for a D3DFORMAT value, or null for D3DFMT_UNKNOWN and values D3D8 does not define.
const FormatInfo* findFormat(uint32_t formatCode);
inline const FormatInfo* findFormat(Format f) { return findFormat(code(f)); }

// The rows of every format, in the order of the SDK's enumeration.
const FormatInfo* formatTableBegin();
const FormatInfo* formatTableEnd();

// "D3DFMT_X8R8G8B8", or "D3DFMT_UNKNOWN" / "unknown format" for values without a row.
const char* formatName(uint32_t formatCode);

// The mask of the bits of `channel` in the pixel integer, 0 if the format has none.
uint32_t channelMask(const FormatInfo& info, Channel channel);

// Whether pixels are 32-bit integers with red, green and blue in bits 16-23,
// 8-15 and 0-7 (A8R8G8B8, X8R8G8B8): the layout the fast kernels write.
// `hasAlpha` says whether bits 24-31 hold alpha (else they are unused).
bool isArgb8888(const FormatInfo& info, bool& hasAlpha);

inline bool isBlockCompressed(const FormatInfo& info) { return info.kind == FormatKind::BlockCompressed; }
inline bool isDepthFormat(const FormatInfo& info) {
    return info.kind == FormatKind::Depth || info.kind == FormatKind::DepthStencil;
}

}  // namespace d3d8cpu::format
