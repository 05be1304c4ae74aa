#include "motor/image.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <system_error>

#include <stb_image.h>
#include <stb_image_write.h>

#include "motor/error.hpp"

namespace motor {

namespace fs = std::filesystem;

Image::Image(int width_, int height_, Rgb8 fill)
    : width(width_), height(height_), pixels(static_cast<std::size_t>(width_) * height_, fill) {}

namespace {

/// A temporary name beside `path`, so the final rename never crosses file systems.
fs::path temporary_beside(const fs::path& path) {
    fs::path tmp = path;
    tmp += ".tmp";
    return tmp;
}

void make_parent(const fs::path& path) {
    std::error_code ec;
    if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
    if (ec) throw Error(path.string(), "cannot create folder: " + ec.message());
}

void rename_into_place(const fs::path& tmp, const fs::path& path) {
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        // Its own error code: reusing `ec` for the clean-up reported "cannot write: Success".
        std::error_code ignored;
        fs::remove(tmp, ignored);
        if (fs::is_directory(path, ignored)) throw Error(path.string(), "cannot write: is a folder");
        throw Error(path.string(), "cannot write: " + ec.message());
    }
}

// [png_only]
// Only PNG reaches stb_image. Debian 12's stb_image (2.27) has memory-safety bugs in its
// other decoders that crafted files trigger: a JPEG Huffman table of more than 256 codes
// writes past its arrays (found by tests/fuzz/fuzz_texture). Every texture Motor ships or
// writes is a PNG, so the other formats are refused before stb_image sees a byte.
constexpr unsigned char png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

bool has_png_signature(const unsigned char* data, std::size_t size) {
    return size >= sizeof png_signature &&
           std::equal(png_signature, png_signature + sizeof png_signature, data);
}

// Walks the chunks (length, type, data, CRC) up to IEND as stb_image reads them, and refuses
// two things it mishandles (both found by fuzz_texture):
// - a chunk whose length runs past the end of the data: stb_image grows its IDAT buffer to
//   the length a chunk claims before reading it, so a 100-byte file made it allocate 2 GiB;
// - an empty IDAT chunk while no image data has arrived: stb_image then memcpy's 0 bytes to
//   its still-null buffer, which is undefined behaviour.
void refuse_unless_png(const unsigned char* data, std::size_t size, const std::string& name) {
    if (!has_png_signature(data, size))
        throw Error(name, "not a readable image: not a PNG file (Motor reads PNG images only)");
    const auto be32 = [&](std::size_t at) {
        return std::uint32_t{data[at]} << 24 | std::uint32_t{data[at + 1]} << 16 |
               std::uint32_t{data[at + 2]} << 8 | std::uint32_t{data[at + 3]};
    };
    bool image_data = false;  // an IDAT chunk with bytes in it has been seen
    for (std::size_t at = sizeof png_signature; size - at >= 8;) {
        const std::uint32_t length = be32(at);
        const auto is = [&](const char* type) { return std::equal(data + at + 4, data + at + 8, type); };
        if (length > size - at - 8)
            throw Error(name, "corrupt image: a chunk claims " + std::to_string(length) +
                                  " bytes, more than the file holds (cut short?)");
        if (is("IEND")) break;
        if (is("IDAT")) {
            if (length == 0 && !image_data)
                throw Error(name, "corrupt image: an empty IDAT chunk before the image data");
            image_data = image_data || length > 0;
        }
        at += 8 + std::size_t{length};
        at += std::min<std::size_t>(4, size - at);  // the CRC, which stb_image does not check
    }
}
// [png_only]

}  // namespace

void write_png(const Image& image, const fs::path& path) {
    make_parent(path);
    const fs::path tmp = temporary_beside(path);
    static_assert(sizeof(Rgb8) == 3, "stb_image_write wants packed RGB");
    // stb encodes to memory and Motor writes the bytes itself: stbi_write_png() ignores the
    // results of fwrite and fclose, so on a full disk it reported success for a cut-short
    // file, which was then renamed into place.
    std::FILE* file = std::fopen(tmp.c_str(), "wb");
    if (!file) throw Error(path.string(), std::string("cannot write: ") + std::strerror(errno));
    struct Sink {
        std::FILE* file;
        int error = 0;  // errno of the first failed write, flush or close
    } sink{file};
    const auto put = [](void* context, void* data, int size) {
        auto& s = *static_cast<Sink*>(context);
        const auto n = static_cast<std::size_t>(size);
        if (s.error == 0 && std::fwrite(data, 1, n, s.file) != n) s.error = errno ? errno : EIO;
    };
    const bool encoded = stbi_write_png_to_func(put, &sink, image.width, image.height, 3,
                                                image.pixels.data(), image.width * 3) != 0;
    if (std::fflush(file) != 0 && sink.error == 0) sink.error = errno ? errno : EIO;
    if (std::fclose(file) != 0 && sink.error == 0) sink.error = errno ? errno : EIO;  // always closed
    if (!encoded || sink.error != 0) {
        const int why = sink.error;
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw Error(path.string(), std::string("cannot write PNG") +
                                       (why != 0 ? std::string(": ") + std::strerror(why) : std::string()));
    }
    rename_into_place(tmp, path);
}

Image decode_image(const unsigned char* data, std::size_t size, const std::string& name,
                   long long max_pixels) {
    // stb_image takes the length as an int.
    if (size > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw Error(name, "is " + std::to_string(size) + " bytes, too large for an image file");
    refuse_unless_png(data, size, name);
    const int length = static_cast<int>(size);
    int width = 0, height = 0, channels = 0;
    // Read the header alone first, so data that lies about its size cannot make us
    // allocate gigabytes.
    if (!stbi_info_from_memory(data, length, &width, &height, &channels))
        throw Error(name, std::string("not a readable image: ") + stbi_failure_reason());
    if (width <= 0 || height <= 0 || static_cast<long long>(width) * height > max_pixels)
        throw Error(name, "image of " + std::to_string(width) + "x" + std::to_string(height) +
                              " pixels is larger than the limit of " + std::to_string(max_pixels));
    std::unique_ptr<unsigned char, void (*)(void*)> pixels(
        stbi_load_from_memory(data, length, &width, &height, &channels, 3), stbi_image_free);
    if (!pixels) throw Error(name, std::string("corrupt image: ") + stbi_failure_reason());
    Image image(width, height);
    std::copy_n(pixels.get(), image.pixels.size() * 3,
                reinterpret_cast<unsigned char*>(image.pixels.data()));
    return image;
}

Image read_image(const fs::path& path, long long max_pixels) {
    const std::string name = path.string();
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (status.type() == fs::file_type::not_found) throw Error(name, "no such file");
    if (fs::is_directory(status)) throw Error(name, "is a folder, not an image");
    // The whole file is read before decoding: a FIFO would block and /dev/zero never end.
    if (!fs::is_regular_file(status)) throw Error(name, "is not a regular file");
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > static_cast<std::uintmax_t>(std::numeric_limits<int>::max()))
        throw Error(name, "is " + std::to_string(size) + " bytes, too large for an image file");
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                               &std::fclose);
    if (!file) throw Error(name, std::string("cannot be opened: ") + std::strerror(errno));
    std::vector<unsigned char> bytes;
    unsigned char buffer[1 << 16];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        // A file that is not a PNG is refused from its first bytes, not after reading it all.
        if (bytes.empty() && !has_png_signature(buffer, got))
            throw Error(name, "not a readable image: not a PNG file (Motor reads PNG images only)");
        bytes.insert(bytes.end(), buffer, buffer + got);
        if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
            throw Error(name, "is too large for an image file");
    }
    if (std::ferror(file.get())) throw Error(name, std::string("cannot be read: ") + std::strerror(errno));
    return decode_image(bytes.data(), bytes.size(), name, max_pixels);
}

void write_text_file(const std::string& text, const fs::path& path) {
    make_parent(path);
    const fs::path tmp = temporary_beside(path);
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.flush();
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw Error(path.string(), "cannot write");
        }
    }
    rename_into_place(tmp, path);
}

}  // namespace motor
