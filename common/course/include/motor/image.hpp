#pragma once
/// \file image.hpp
/// \brief An 8-bit RGB image, top-left first, and PNG files in and out.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace motor {

/// One 8-bit RGB pixel.
struct Rgb8 {
    std::uint8_t r = 0;  ///< red
    std::uint8_t g = 0;  ///< green
    std::uint8_t b = 0;  ///< blue
    /// Channel-wise equality.
    friend bool operator==(const Rgb8&, const Rgb8&) = default;
};

/// An image of width × height pixels, row 0 at the top (the device of report Fig. 1).
struct Image {
    int width = 0;             ///< pixels per row
    int height = 0;            ///< rows
    std::vector<Rgb8> pixels;  ///< row-major, top row first

    Image() = default;
    /// A width × height image filled with `fill`.
    Image(int width, int height, Rgb8 fill = {});

    /// The pixel in column x of row y (no bounds check).
    Rgb8& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
    /// The pixel in column x of row y (no bounds check).
    const Rgb8& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
    /// True when (x, y) is inside the image.
    bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
};

/// The most pixels a chapter program renders (64 Mi, e.g. 8192 × 8192), whatever --size or a
/// scene's "image" asks: a chapter-08 frame holds about 32 bytes a pixel at its peak, so
/// 16384 × 16384 took 8 GB and would be killed by a smaller machine's OOM killer instead of
/// getting an error. Each side may still be up to 16384 (a 16384 × 4096 strip).
inline constexpr long long max_render_pixels = 64LL << 20;

/// Writes a PNG. The file appears whole or not at all: it is written under a temporary
/// name beside the target and renamed. Creates missing parent folders.
/// Throws motor::Error when the file cannot be written.
void write_png(const Image& image, const std::filesystem::path& path);

/// Reads a PNG as 8-bit RGB (through stb_image; other formats are refused, because Debian's
/// stb_image has memory-safety bugs in its other decoders: tests/fuzz/README.md).
/// Throws motor::Error for a missing, corrupt or non-PNG file, or one whose header claims
/// more than `max_pixels` pixels (checked before any pixel memory is allocated).
Image read_image(const std::filesystem::path& path, long long max_pixels = 64LL << 20);

/// The same from the bytes of an image file already in memory (what read_image does once it
/// has read the file); `name` is used in error messages. Throws motor::Error for corrupt or
/// truncated data, or a header that claims more than `max_pixels` pixels.
Image decode_image(const unsigned char* data, std::size_t size, const std::string& name,
                   long long max_pixels = 64LL << 20);

/// Writes `text` to `path` atomically (temporary name, then rename), creating parent folders.
/// The figures written as SVG and the CSV tables go through this.
void write_text_file(const std::string& text, const std::filesystem::path& path);

}  // namespace motor
