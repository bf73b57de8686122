// The format table against the SDK: every D3DFMT_ constant of
// tests/data/d3d8-constants.tsv has exactly one row with its name and value,
// and each row's bit fields match the layout the D3DFORMAT documentation gives.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "format/format_info.h"

namespace d3d8cpu::format {
namespace {

std::map<std::string, uint32_t> sdkFormatConstants() {
    std::map<std::string, uint32_t> constants;
    std::ifstream file(std::string(D3D8CPU_TEST_DATA_DIR) + "/d3d8-constants.tsv");
    std::string line;
    while (std::getline(file, line)) {
        if (line.rfind("D3DFMT_", 0) != 0) continue;
        std::istringstream fields(line);
        std::string name;
        long long value = 0;
        fields >> name >> value;
        constants[name] = static_cast<uint32_t>(value);
    }
    return constants;
}

TEST(FormatTable, HasOneRowPerSdkFormat) {
    const std::map<std::string, uint32_t> sdk = sdkFormatConstants();
    ASSERT_EQ(sdk.size(), 43u) << "could not read d3d8-constants.tsv";
    std::set<std::string> seen;
    for (const FormatInfo* row = formatTableBegin(); row != formatTableEnd(); ++row) {
        ASSERT_NE(row->name, nullptr);
        EXPECT_TRUE(seen.insert(row->name).second) << "duplicate row " << row->name;
        const auto it = sdk.find(row->name);
        ASSERT_NE(it, sdk.end()) << row->name << " is not an SDK format";
        EXPECT_EQ(code(row->format), it->second) << row->name;
        EXPECT_EQ(findFormat(it->second), row) << row->name;
        EXPECT_STREQ(formatName(it->second), row->name);
    }
    for (const auto& [name, value] : sdk) {
        if (name == "D3DFMT_UNKNOWN") continue;
        EXPECT_TRUE(seen.count(name)) << "no row for " << name;
    }
}

TEST(FormatTable, UnknownValuesHaveNoRow) {
    EXPECT_EQ(findFormat(0u), nullptr);
    EXPECT_STREQ(formatName(0u), "D3DFMT_UNKNOWN");
    for (uint32_t value : {1u, 19u, 32u, 33u, 35u, 66u, 72u, 127u, 128u, 0xffffffffu,
                           makeFourCc('D', 'X', 'T', '6'), makeFourCc('A', 'T', 'I', '2')}) {
        EXPECT_EQ(findFormat(value), nullptr) << value;
        EXPECT_STREQ(formatName(value), "unknown format") << value;
    }
}

TEST(FormatTable, FourCcValuesSpellTheirNames) {
    // MAKEFOURCC: the first character in the low byte.
    EXPECT_EQ(code(Format::DXT1), 0x31545844u);
    EXPECT_EQ(code(Format::YUY2), 0x32595559u);
    EXPECT_EQ(code(Format::UYVY), 0x59565955u);
}

struct Mask {
    Channel channel;
    uint32_t mask;
    bool isSigned;
};

struct Layout {
    Format format;
    FormatKind kind;
    uint32_t bytes;
    std::vector<Mask> masks;
};

constexpr Channel R = Channel::Red, G = Channel::Green, B = Channel::Blue, A = Channel::Alpha,
                  L = Channel::Luminance, P = Channel::Index, U = Channel::U, V = Channel::V, W = Channel::W,
                  Q = Channel::Q, X = Channel::Unused, D = Channel::Depth, S = Channel::Stencil;

// The layouts as the D3DFORMAT documentation names them: channels listed from
// the most significant bit down, with their widths.
const std::vector<Layout>& documentedLayouts() {
    static const std::vector<Layout> layouts = {
        {Format::R8G8B8, FormatKind::Colour, 3, {{R, 0xff0000, false}, {G, 0xff00, false}, {B, 0xff, false}}},
        {Format::A8R8G8B8, FormatKind::Colour, 4,
         {{A, 0xff000000, false}, {R, 0xff0000, false}, {G, 0xff00, false}, {B, 0xff, false}}},
        {Format::X8R8G8B8, FormatKind::Colour, 4,
         {{X, 0xff000000, false}, {R, 0xff0000, false}, {G, 0xff00, false}, {B, 0xff, false}}},
        {Format::R5G6B5, FormatKind::Colour, 2, {{R, 0xf800, false}, {G, 0x07e0, false}, {B, 0x001f, false}}},
        {Format::X1R5G5B5, FormatKind::Colour, 2,
         {{X, 0x8000, false}, {R, 0x7c00, false}, {G, 0x03e0, false}, {B, 0x001f, false}}},
        {Format::A1R5G5B5, FormatKind::Colour, 2,
         {{A, 0x8000, false}, {R, 0x7c00, false}, {G, 0x03e0, false}, {B, 0x001f, false}}},
        {Format::A4R4G4B4, FormatKind::Colour, 2,
         {{A, 0xf000, false}, {R, 0x0f00, false}, {G, 0x00f0, false}, {B, 0x000f, false}}},
        {Format::R3G3B2, FormatKind::Colour, 1, {{R, 0xe0, false}, {G, 0x1c, false}, {B, 0x03, false}}},
        {Format::A8, FormatKind::Colour, 1, {{A, 0xff, false}}},
        {Format::A8R3G3B2, FormatKind::Colour, 2,
         {{A, 0xff00, false}, {R, 0xe0, false}, {G, 0x1c, false}, {B, 0x03, false}}},
        {Format::X4R4G4B4, FormatKind::Colour, 2,
         {{X, 0xf000, false}, {R, 0x0f00, false}, {G, 0x00f0, false}, {B, 0x000f, false}}},
        {Format::A2B10G10R10, FormatKind::Colour, 4,
         {{A, 0xc0000000, false}, {B, 0x3ff00000, false}, {G, 0x000ffc00, false}, {R, 0x000003ff, false}}},
        {Format::G16R16, FormatKind::Colour, 4, {{G, 0xffff0000, false}, {R, 0x0000ffff, false}}},
        {Format::A8P8, FormatKind::Palette, 2, {{A, 0xff00, false}, {P, 0xff, false}}},
        {Format::P8, FormatKind::Palette, 1, {{P, 0xff, false}}},
        {Format::L8, FormatKind::Luminance, 1, {{L, 0xff, false}}},
        {Format::A8L8, FormatKind::Luminance, 2, {{A, 0xff00, false}, {L, 0xff, false}}},
        {Format::A4L4, FormatKind::Luminance, 1, {{A, 0xf0, false}, {L, 0x0f, false}}},
        {Format::V8U8, FormatKind::Bump, 2, {{V, 0xff00, true}, {U, 0xff, true}}},
        {Format::L6V5U5, FormatKind::Bump, 2, {{L, 0xfc00, false}, {V, 0x03e0, true}, {U, 0x001f, true}}},
        {Format::X8L8V8U8, FormatKind::Bump, 4,
         {{X, 0xff000000, false}, {L, 0xff0000, false}, {V, 0xff00, true}, {U, 0xff, true}}},
        {Format::Q8W8V8U8, FormatKind::Bump, 4,
         {{Q, 0xff000000, true}, {W, 0xff0000, true}, {V, 0xff00, true}, {U, 0xff, true}}},
        {Format::V16U16, FormatKind::Bump, 4, {{V, 0xffff0000, true}, {U, 0x0000ffff, true}}},
        {Format::W11V11U10, FormatKind::Bump, 4,
         {{W, 0xffe00000, true}, {V, 0x001ffc00, true}, {U, 0x000003ff, true}}},
        {Format::A2W10V10U10, FormatKind::Bump, 4,
         {{A, 0xc0000000, false}, {W, 0x3ff00000, true}, {V, 0x000ffc00, true}, {U, 0x000003ff, true}}},
        {Format::D16_LOCKABLE, FormatKind::Depth, 2, {{D, 0xffff, false}}},
        {Format::D32, FormatKind::Depth, 4, {{D, 0xffffffff, false}}},
        {Format::D15S1, FormatKind::DepthStencil, 2, {{D, 0xfffe, false}, {S, 0x0001, false}}},
        {Format::D24S8, FormatKind::DepthStencil, 4, {{D, 0xffffff00, false}, {S, 0xff, false}}},
        {Format::D16, FormatKind::Depth, 2, {{D, 0xffff, false}}},
        {Format::D24X8, FormatKind::Depth, 4, {{D, 0xffffff00, false}, {X, 0xff, false}}},
        {Format::D24X4S4, FormatKind::DepthStencil, 4,
         {{D, 0xffffff00, false}, {X, 0xf0, false}, {S, 0x0f, false}}},
    };
    return layouts;
}

TEST(FormatTable, BitFieldsMatchTheDocumentedLayouts) {
    for (const Layout& layout : documentedLayouts()) {
        const FormatInfo* info = findFormat(layout.format);
        ASSERT_NE(info, nullptr);
        SCOPED_TRACE(info->name);
        EXPECT_EQ(info->kind, layout.kind);
        EXPECT_EQ(info->blockBytes, layout.bytes);
        EXPECT_EQ(info->bitsPerPixel, 8 * layout.bytes);
        EXPECT_EQ(info->blockWidth, 1);
        EXPECT_EQ(info->blockHeight, 1);
        EXPECT_EQ(info->fieldCount, layout.masks.size());
        uint32_t covered = 0;
        for (const Mask& m : layout.masks) {
            EXPECT_EQ(channelMask(*info, m.channel), m.mask) << "channel " << int(m.channel);
            covered |= m.mask;
        }
        for (uint32_t i = 0; i < info->fieldCount; ++i) {
            for (const Mask& m : layout.masks) {
                if (m.channel == info->fields[i].channel) {
                    EXPECT_EQ(info->fields[i].isSigned, m.isSigned);
                }
            }
        }
        const uint32_t pixelBits = layout.bytes == 4 ? 0xffffffffu : (1u << (8 * layout.bytes)) - 1;
        EXPECT_EQ(covered, pixelBits) << "every bit of the pixel belongs to one field";
    }
}

TEST(FormatTable, DepthAndStencilBits) {
    struct Bits {
        Format format;
        uint8_t depth, stencil;
    };
    for (const Bits& b : {Bits{Format::D16_LOCKABLE, 16, 0}, Bits{Format::D32, 32, 0}, Bits{Format::D15S1, 15, 1},
                          Bits{Format::D24S8, 24, 8}, Bits{Format::D16, 16, 0}, Bits{Format::D24X8, 24, 0},
                          Bits{Format::D24X4S4, 24, 4}}) {
        const FormatInfo& info = *findFormat(b.format);
        EXPECT_EQ(info.depthBits, b.depth) << info.name;
        EXPECT_EQ(info.stencilBits, b.stencil) << info.name;
        EXPECT_TRUE(isDepthFormat(info)) << info.name;
    }
}

TEST(FormatTable, BlockFormats) {
    struct Block {
        Format format;
        FormatKind kind;
        uint8_t width, height, bytes, bitsPerPixel;
    };
    for (const Block& b : {Block{Format::DXT1, FormatKind::BlockCompressed, 4, 4, 8, 4},
                           Block{Format::DXT2, FormatKind::BlockCompressed, 4, 4, 16, 8},
                           Block{Format::DXT3, FormatKind::BlockCompressed, 4, 4, 16, 8},
                           Block{Format::DXT4, FormatKind::BlockCompressed, 4, 4, 16, 8},
                           Block{Format::DXT5, FormatKind::BlockCompressed, 4, 4, 16, 8},
                           Block{Format::UYVY, FormatKind::Yuv, 2, 1, 4, 16},
                           Block{Format::YUY2, FormatKind::Yuv, 2, 1, 4, 16}}) {
        const FormatInfo& info = *findFormat(b.format);
        SCOPED_TRACE(info.name);
        EXPECT_EQ(info.kind, b.kind);
        EXPECT_EQ(info.blockWidth, b.width);
        EXPECT_EQ(info.blockHeight, b.height);
        EXPECT_EQ(info.blockBytes, b.bytes);
        EXPECT_EQ(info.bitsPerPixel, b.bitsPerPixel);
        EXPECT_EQ(info.fieldCount, 0);
    }
    EXPECT_TRUE(findFormat(Format::DXT1)->hasAlpha);
    EXPECT_FALSE(findFormat(Format::YUY2)->hasAlpha);
}

TEST(FormatTable, BufferFormats) {
    EXPECT_EQ(findFormat(Format::INDEX16)->blockBytes, 2);
    EXPECT_EQ(findFormat(Format::INDEX32)->blockBytes, 4);
    for (Format f : {Format::VERTEXDATA, Format::INDEX16, Format::INDEX32}) {
        const FormatInfo& info = *findFormat(f);
        EXPECT_EQ(info.kind, FormatKind::Buffer) << info.name;
        EXPECT_EQ(info.decodeFloat, nullptr) << info.name;
        EXPECT_FALSE(has(info.support, Support::Texture)) << info.name;
    }
    EXPECT_TRUE(has(findFormat(Format::VERTEXDATA)->support, Support::VertexBuffer));
    EXPECT_TRUE(has(findFormat(Format::INDEX16)->support, Support::IndexBuffer));
    EXPECT_TRUE(has(findFormat(Format::INDEX32)->support, Support::IndexBuffer));
}

TEST(FormatTable, AlphaPresence) {
    for (Format f : {Format::A8R8G8B8, Format::A1R5G5B5, Format::A4R4G4B4, Format::A8, Format::A8R3G3B2,
                     Format::A2B10G10R10, Format::A8L8, Format::A4L4, Format::A8P8, Format::P8, Format::Q8W8V8U8,
                     Format::A2W10V10U10}) {
        EXPECT_TRUE(findFormat(f)->hasAlpha) << findFormat(f)->name;
    }
    for (Format f : {Format::R8G8B8, Format::X8R8G8B8, Format::R5G6B5, Format::X1R5G5B5, Format::R3G3B2,
                     Format::X4R4G4B4, Format::G16R16, Format::L8, Format::V8U8, Format::L6V5U5, Format::X8L8V8U8,
                     Format::V16U16, Format::W11V11U10}) {
        EXPECT_FALSE(findFormat(f)->hasAlpha) << findFormat(f)->name;
    }
}

// The 8888 layout of the fast kernels: red, green, blue in bits 16-23, 8-15,
// 0-7 of a 32-bit pixel (D3DFMT_A8R8G8B8 / X8R8G8B8 in the SDK's
// documentation), alpha in 24-31 or unused; nothing else qualifies.
TEST(FormatTable, Argb8888LayoutIsRecognised) {
    bool hasAlpha = false;
    EXPECT_TRUE(isArgb8888(*findFormat(Format::A8R8G8B8), hasAlpha));
    EXPECT_TRUE(hasAlpha);
    EXPECT_TRUE(isArgb8888(*findFormat(Format::X8R8G8B8), hasAlpha));
    EXPECT_FALSE(hasAlpha);
    for (Format f : {Format::R8G8B8, Format::R5G6B5, Format::A2B10G10R10, Format::A8, Format::Q8W8V8U8,
                     Format::D24S8, Format::DXT1})
        EXPECT_FALSE(isArgb8888(*findFormat(f), hasAlpha)) << findFormat(f)->name;
}

}  // namespace
}  // namespace d3d8cpu::format
