// The format table: one row per D3DFORMAT of the DirectX 8.1 SDK. Packed
// formats derive their bit fields from the codec's template arguments, so each
// layout is written exactly once.
#include <d3d8types.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <iterator>

#include "format/dxt_codec.h"
#include "format/format_info.h"
#include "format/packed_codec.h"
#include "format/palette_codec.h"
#include "format/yuv_codec.h"

namespace d3d8cpu::format {
namespace {

using packed::Codec;
using packed::kOneSource;
using packed::kZeroSource;
using packed::snorm;
using packed::unorm;

constexpr Support kTextures = Support::Texture | Support::CubeTexture | Support::VolumeTexture;
constexpr Support kRenderableTexture = kTextures | Support::RenderTarget;
constexpr Support kBackBuffer = kRenderableTexture | Support::BackBuffer;
constexpr Support kDisplay = kBackBuffer | Support::DisplayMode;

struct FieldList {
    uint8_t count = 0;
    BitField fields[4]{};
    constexpr void add(BitField f) { fields[count++] = f; }
};

template <uint32_t S>
constexpr void addSource(FieldList& list, Channel channel) {
    using Src = packed::Source<S>;
    if constexpr (Src::isField) {
        list.add(BitField{channel, uint8_t(Src::shift), uint8_t(Src::bits), Src::kind == packed::kSnorm});
    }
}

template <uint32_t S>
constexpr bool isSigned() { return packed::Source<S>::kind == packed::kSnorm; }

template <FormatKind Kind, class C>
constexpr FormatInfo packedRow(Format format, const char* name, Support support) {
    FieldList list;
    if constexpr (Kind == FormatKind::Luminance) {
        addSource<C::kRed>(list, Channel::Luminance);
    } else if constexpr (Kind == FormatKind::Bump) {
        addSource<C::kRed>(list, Channel::U);
        addSource<C::kGreen>(list, Channel::V);
        addSource<C::kBlue>(list, isSigned<C::kBlue>() ? Channel::W : Channel::Luminance);
    } else {
        addSource<C::kRed>(list, Channel::Red);
        addSource<C::kGreen>(list, Channel::Green);
        addSource<C::kBlue>(list, Channel::Blue);
    }
    addSource<C::kAlpha>(list, isSigned<C::kAlpha>() ? Channel::Q : Channel::Alpha);

    uint8_t maxBits = 0;
    for (uint32_t i = 0; i < list.count; ++i) maxBits = std::max(maxBits, list.fields[i].bits);
    if constexpr (C::kUnusedBits != 0) {
        static_assert(std::has_single_bit((C::kUnusedBits >> std::countr_zero(C::kUnusedBits)) + 1),
                      "the X bits of a packed format are contiguous");
        list.add(BitField{Channel::Unused, uint8_t(std::countr_zero(C::kUnusedBits)),
                          uint8_t(std::popcount(C::kUnusedBits)), false});
    }
    std::sort(list.fields, list.fields + list.count,
              [](const BitField& a, const BitField& b) { return a.shift < b.shift; });

    FormatInfo info{};
    info.format = format;
    info.name = name;
    info.kind = Kind;
    info.blockWidth = 1;
    info.blockHeight = 1;
    info.blockBytes = uint8_t(C::kBytes);
    info.bitsPerPixel = uint8_t(8 * C::kBytes);
    info.fieldCount = list.count;
    std::copy(list.fields, list.fields + list.count, info.fields);
    info.maxChannelBits = maxBits;
    info.hasAlpha = packed::Source<C::kAlpha>::isField;
    info.support = support;
    info.decodeFloat = &C::decodeFloat;
    info.encodeFloat = &C::encodeFloat;
    if constexpr (Kind != FormatKind::Bump) {  // signed components have no 8-bit unorm form
        info.decodeArgb8 = &C::decodeArgb8;
        info.encodeArgb8 = &C::encodeArgb8;
    }
    return info;
}

constexpr FormatInfo paletteRow(Format format, const char* name, uint8_t bytes, DecodeFloatFn decodeFloat,
                                DecodeArgb8Fn decodeArgb8) {
    FormatInfo info{format, name, FormatKind::Palette, 1, 1, bytes, uint8_t(8 * bytes), 1,
                    {{Channel::Index, 0, 8, false}}, 0, 0, 8, true, kTextures,
                    decodeFloat, decodeArgb8, nullptr, nullptr};
    if (bytes == 2) info.fields[info.fieldCount++] = BitField{Channel::Alpha, 8, 8, false};
    return info;
}

constexpr FormatInfo yuvRow(Format format, const char* name, DecodeFloatFn df, DecodeArgb8Fn da, EncodeFloatFn ef,
                            EncodeArgb8Fn ea) {
    return FormatInfo{format, name, FormatKind::Yuv, 2, 1, 4, 16, 0, {}, 0, 0, 8, false, Support::Texture,
                      df, da, ef, ea};
}

constexpr FormatInfo dxtRow(Format format, const char* name, uint8_t blockBytes, DecodeFloatFn df,
                            DecodeArgb8Fn da) {
    return FormatInfo{format, name, FormatKind::BlockCompressed, 4, 4, blockBytes, uint8_t(blockBytes / 2), 0, {},
                      0, 0, 8, true, kTextures, df, da, nullptr, nullptr};
}

// Fields LSB first; the SDK names depth formats MSB first (D24S8: depth in 31:8).
constexpr FormatInfo depthRow(Format format, const char* name, uint8_t bytes, uint8_t depthBits,
                              uint8_t stencilBits, uint8_t unusedBits, Support support) {
    FormatInfo info{format, name, stencilBits ? FormatKind::DepthStencil : FormatKind::Depth, 1, 1, bytes,
                    uint8_t(8 * bytes), 0, {}, depthBits, stencilBits, 0, false, support,
                    nullptr, nullptr, nullptr, nullptr};
    if (stencilBits) info.fields[info.fieldCount++] = BitField{Channel::Stencil, 0, stencilBits, false};
    uint8_t shift = stencilBits;
    if (unusedBits) info.fields[info.fieldCount++] = BitField{Channel::Unused, shift, unusedBits, false};
    shift = uint8_t(shift + unusedBits);
    info.fields[info.fieldCount++] = BitField{Channel::Depth, shift, depthBits, false};
    return info;
}

constexpr FormatInfo bufferRow(Format format, const char* name, uint8_t bytes, Support support) {
    return FormatInfo{format, name, FormatKind::Buffer, 1, 1, bytes, uint8_t(8 * bytes), 0, {}, 0, 0, 0, false,
                      support, nullptr, nullptr, nullptr, nullptr};
}

#define D3D8CPU_ROW(n) Format::n, "D3DFMT_" #n

using FK = FormatKind;
constexpr uint32_t u8(uint32_t shift) { return unorm(shift, 8); }

constexpr FormatInfo kTable[] = {
    packedRow<FK::Colour, Codec<3, u8(16), u8(8), u8(0), kOneSource>>(D3D8CPU_ROW(R8G8B8), kRenderableTexture),
    packedRow<FK::Colour, Codec<4, u8(16), u8(8), u8(0), u8(24)>>(D3D8CPU_ROW(A8R8G8B8), kBackBuffer),
    packedRow<FK::Colour, Codec<4, u8(16), u8(8), u8(0), kOneSource>>(D3D8CPU_ROW(X8R8G8B8), kDisplay),
    packedRow<FK::Colour, Codec<2, unorm(11, 5), unorm(5, 6), unorm(0, 5), kOneSource>>(D3D8CPU_ROW(R5G6B5),
                                                                                        kDisplay),
    packedRow<FK::Colour, Codec<2, unorm(10, 5), unorm(5, 5), unorm(0, 5), kOneSource>>(D3D8CPU_ROW(X1R5G5B5),
                                                                                        kDisplay),
    packedRow<FK::Colour, Codec<2, unorm(10, 5), unorm(5, 5), unorm(0, 5), unorm(15, 1)>>(D3D8CPU_ROW(A1R5G5B5),
                                                                                          kBackBuffer),
    packedRow<FK::Colour, Codec<2, unorm(8, 4), unorm(4, 4), unorm(0, 4), unorm(12, 4)>>(D3D8CPU_ROW(A4R4G4B4),
                                                                                         kRenderableTexture),
    packedRow<FK::Colour, Codec<1, unorm(5, 3), unorm(2, 3), unorm(0, 2), kOneSource>>(D3D8CPU_ROW(R3G3B2),
                                                                                       kRenderableTexture),
    // D3D8 A8 textures sample colour as 0 (the one exception to "missing channels read 1").
    packedRow<FK::Colour, Codec<1, kZeroSource, kZeroSource, kZeroSource, u8(0)>>(D3D8CPU_ROW(A8),
                                                                                  kRenderableTexture),
    packedRow<FK::Colour, Codec<2, unorm(5, 3), unorm(2, 3), unorm(0, 2), u8(8)>>(D3D8CPU_ROW(A8R3G3B2),
                                                                                  kRenderableTexture),
    packedRow<FK::Colour, Codec<2, unorm(8, 4), unorm(4, 4), unorm(0, 4), kOneSource>>(D3D8CPU_ROW(X4R4G4B4),
                                                                                       kRenderableTexture),
    packedRow<FK::Colour, Codec<4, unorm(0, 10), unorm(10, 10), unorm(20, 10), unorm(30, 2)>>(
        D3D8CPU_ROW(A2B10G10R10), kRenderableTexture),
    // The reference rasterizer reads G16R16's missing blue as 1.0.
    packedRow<FK::Colour, Codec<4, unorm(0, 16), unorm(16, 16), kOneSource, kOneSource>>(D3D8CPU_ROW(G16R16),
                                                                                         kRenderableTexture),
    paletteRow(D3D8CPU_ROW(A8P8), 2, palette::decodeA8P8Float, palette::decodeA8P8Argb8),
    paletteRow(D3D8CPU_ROW(P8), 1, palette::decodeP8Float, palette::decodeP8Argb8),
    packedRow<FK::Luminance, Codec<1, u8(0), u8(0), u8(0), kOneSource>>(D3D8CPU_ROW(L8), kTextures),
    packedRow<FK::Luminance, Codec<2, u8(0), u8(0), u8(0), u8(8)>>(D3D8CPU_ROW(A8L8), kTextures),
    packedRow<FK::Luminance, Codec<1, unorm(0, 4), unorm(0, 4), unorm(0, 4), unorm(4, 4)>>(D3D8CPU_ROW(A4L4),
                                                                                           kTextures),
    // Bump formats sample as (U, V, W or L, Q or A); a missing blue or alpha reads 1.0.
    packedRow<FK::Bump, Codec<2, snorm(0, 8), snorm(8, 8), kOneSource, kOneSource>>(D3D8CPU_ROW(V8U8), kTextures),
    packedRow<FK::Bump, Codec<2, snorm(0, 5), snorm(5, 5), unorm(10, 6), kOneSource>>(D3D8CPU_ROW(L6V5U5),
                                                                                      kTextures),
    packedRow<FK::Bump, Codec<4, snorm(0, 8), snorm(8, 8), u8(16), kOneSource>>(D3D8CPU_ROW(X8L8V8U8), kTextures),
    packedRow<FK::Bump, Codec<4, snorm(0, 8), snorm(8, 8), snorm(16, 8), snorm(24, 8)>>(D3D8CPU_ROW(Q8W8V8U8),
                                                                                        kTextures),
    packedRow<FK::Bump, Codec<4, snorm(0, 16), snorm(16, 16), kOneSource, kOneSource>>(D3D8CPU_ROW(V16U16),
                                                                                       kTextures),
    packedRow<FK::Bump, Codec<4, snorm(0, 10), snorm(10, 11), snorm(21, 11), kOneSource>>(D3D8CPU_ROW(W11V11U10),
                                                                                          kTextures),
    packedRow<FK::Bump, Codec<4, snorm(0, 10), snorm(10, 10), snorm(20, 10), unorm(30, 2)>>(
        D3D8CPU_ROW(A2W10V10U10), kTextures),
    yuvRow(D3D8CPU_ROW(UYVY), yuv::decodeUyvyFloat, yuv::decodeUyvyArgb8, yuv::encodeUyvyFloat,
           yuv::encodeUyvyArgb8),
    yuvRow(D3D8CPU_ROW(YUY2), yuv::decodeYuy2Float, yuv::decodeYuy2Argb8, yuv::encodeYuy2Float,
           yuv::encodeYuy2Argb8),
    dxtRow(D3D8CPU_ROW(DXT1), 8, dxt::decodeDxt1Float, dxt::decodeDxt1Argb8),
    dxtRow(D3D8CPU_ROW(DXT2), 16, dxt::decodeDxt3Float, dxt::decodeDxt3Argb8),
    dxtRow(D3D8CPU_ROW(DXT3), 16, dxt::decodeDxt3Float, dxt::decodeDxt3Argb8),
    dxtRow(D3D8CPU_ROW(DXT4), 16, dxt::decodeDxt5Float, dxt::decodeDxt5Argb8),
    dxtRow(D3D8CPU_ROW(DXT5), 16, dxt::decodeDxt5Float, dxt::decodeDxt5Argb8),
    depthRow(D3D8CPU_ROW(D16_LOCKABLE), 2, 16, 0, 0, Support::DepthStencil | Support::LockableDepth),
    depthRow(D3D8CPU_ROW(D32), 4, 32, 0, 0, Support::DepthStencil),
    depthRow(D3D8CPU_ROW(D15S1), 2, 15, 1, 0, Support::DepthStencil),
    depthRow(D3D8CPU_ROW(D24S8), 4, 24, 8, 0, Support::DepthStencil),
    depthRow(D3D8CPU_ROW(D16), 2, 16, 0, 0, Support::DepthStencil),
    depthRow(D3D8CPU_ROW(D24X8), 4, 24, 0, 8, Support::DepthStencil),
    depthRow(D3D8CPU_ROW(D24X4S4), 4, 24, 4, 4, Support::DepthStencil),
    bufferRow(D3D8CPU_ROW(VERTEXDATA), 0, Support::VertexBuffer),
    bufferRow(D3D8CPU_ROW(INDEX16), 2, Support::IndexBuffer),
    bufferRow(D3D8CPU_ROW(INDEX32), 4, Support::IndexBuffer),
};

#undef D3D8CPU_ROW

constexpr size_t kRowCount = std::size(kTable);
constexpr uint32_t kDirectCodes = 128;  // every non-FOURCC D3DFORMAT is below this

// Row index + 1 for each code below kDirectCodes, 0 for none.
constexpr std::array<uint8_t, kDirectCodes> kDirectIndex = [] {
    std::array<uint8_t, kDirectCodes> index{};
    for (size_t i = 0; i < kRowCount; ++i) {
        if (code(kTable[i].format) < kDirectCodes) index[code(kTable[i].format)] = uint8_t(i + 1);
    }
    return index;
}();

// The internal codes are the SDK's values.
#define D3D8CPU_CHECK(n) static_assert(code(Format::n) == uint32_t(D3DFMT_##n), "D3DFMT_" #n);
static_assert(code(Format::Unknown) == uint32_t(D3DFMT_UNKNOWN));
D3D8CPU_CHECK(R8G8B8) D3D8CPU_CHECK(A8R8G8B8) D3D8CPU_CHECK(X8R8G8B8) D3D8CPU_CHECK(R5G6B5)
D3D8CPU_CHECK(X1R5G5B5) D3D8CPU_CHECK(A1R5G5B5) D3D8CPU_CHECK(A4R4G4B4) D3D8CPU_CHECK(R3G3B2)
D3D8CPU_CHECK(A8) D3D8CPU_CHECK(A8R3G3B2) D3D8CPU_CHECK(X4R4G4B4) D3D8CPU_CHECK(A2B10G10R10)
D3D8CPU_CHECK(G16R16) D3D8CPU_CHECK(A8P8) D3D8CPU_CHECK(P8) D3D8CPU_CHECK(L8) D3D8CPU_CHECK(A8L8)
D3D8CPU_CHECK(A4L4) D3D8CPU_CHECK(V8U8) D3D8CPU_CHECK(L6V5U5) D3D8CPU_CHECK(X8L8V8U8)
D3D8CPU_CHECK(Q8W8V8U8) D3D8CPU_CHECK(V16U16) D3D8CPU_CHECK(W11V11U10) D3D8CPU_CHECK(A2W10V10U10)
D3D8CPU_CHECK(UYVY) D3D8CPU_CHECK(YUY2) D3D8CPU_CHECK(DXT1) D3D8CPU_CHECK(DXT2) D3D8CPU_CHECK(DXT3)
D3D8CPU_CHECK(DXT4) D3D8CPU_CHECK(DXT5) D3D8CPU_CHECK(D16_LOCKABLE) D3D8CPU_CHECK(D32)
D3D8CPU_CHECK(D15S1) D3D8CPU_CHECK(D24S8) D3D8CPU_CHECK(D16) D3D8CPU_CHECK(D24X8)
D3D8CPU_CHECK(D24X4S4) D3D8CPU_CHECK(VERTEXDATA) D3D8CPU_CHECK(INDEX16) D3D8CPU_CHECK(INDEX32)
#undef D3D8CPU_CHECK

// The device hands its PALETTEENTRY arrays to the decoders as they are.
static_assert(sizeof(PALETTEENTRY) == sizeof(PaletteEntry));
static_assert(offsetof(PALETTEENTRY, peRed) == offsetof(PaletteEntry, red));
static_assert(offsetof(PALETTEENTRY, peGreen) == offsetof(PaletteEntry, green));
static_assert(offsetof(PALETTEENTRY, peBlue) == offsetof(PaletteEntry, blue));
static_assert(offsetof(PALETTEENTRY, peFlags) == offsetof(PaletteEntry, flags));

}  // namespace

const FormatInfo* findFormat(uint32_t formatCode) {
    if (formatCode < kDirectCodes) {
        const uint8_t index = kDirectIndex[formatCode];
        return index ? &kTable[index - 1] : nullptr;
    }
    for (const FormatInfo& info : kTable) {
        if (code(info.format) == formatCode) return &info;
    }
    return nullptr;
}

const FormatInfo* formatTableBegin() { return kTable; }
const FormatInfo* formatTableEnd() { return kTable + kRowCount; }

const char* formatName(uint32_t formatCode) {
    if (formatCode == code(Format::Unknown)) return "D3DFMT_UNKNOWN";
    const FormatInfo* info = findFormat(formatCode);
    return info ? info->name : "unknown format";
}

uint32_t channelMask(const FormatInfo& info, Channel channel) {
    uint32_t mask = 0;
    for (uint32_t i = 0; i < info.fieldCount; ++i) {
        const BitField& f = info.fields[i];
        if (f.channel == channel) mask |= (f.bits >= 32 ? 0xffffffffu : (1u << f.bits) - 1) << f.shift;
    }
    return mask;
}

bool isArgb8888(const FormatInfo& info, bool& hasAlpha) {
    if (info.blockBytes != 4 || channelMask(info, Channel::Red) != 0x00FF0000u ||
        channelMask(info, Channel::Green) != 0x0000FF00u || channelMask(info, Channel::Blue) != 0x000000FFu) {
        return false;
    }
    const uint32_t alpha = channelMask(info, Channel::Alpha);
    hasAlpha = alpha == 0xFF000000u;
    return hasAlpha || alpha == 0;
}

}  // namespace d3d8cpu::format
