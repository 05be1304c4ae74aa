#include "motor/image.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <random>
#include <system_error>

#include <stb_image.h>
#include <stb_image_write.h>

#include "motor/error.hpp"

namespace motor {

namespace fs = std::filesystem;

Image::Image(int width_, int height_, Rgb8 fill)
    : width(width_), height(height_), pixels(static_cast<std::size_t>(width_) * height_, fill) {}

namespace {

// ---- writing: whole or not at all ---------------------------------------------------------

// The temporary files being written, so that SIGINT or SIGTERM can remove them: a stopped run
// left NAME.png.tmp behind. Fixed-size storage, because a signal handler may not allocate.
// Standard C and C++ only (the course uses no POSIX header): std::signal, std::remove.
constexpr int max_pending = 8;
constexpr std::size_t max_pending_name = 4096;
char pending_name[max_pending][max_pending_name];
std::atomic<bool> pending_claimed[max_pending];  // a Temporary owns the slot
std::atomic<bool> pending_used[max_pending];     // and its name is complete: the handler may use it
constexpr int cleaned_signals[2] = {SIGINT, SIGTERM};
using Handler = void (*)(int);
Handler previous_handler[2] = {SIG_DFL, SIG_DFL};

extern "C" void remove_pending_and_reraise(int signal_number) {
    for (int i = 0; i < max_pending; ++i)
        if (pending_used[i].load()) std::remove(pending_name[i]);
    for (int k = 0; k < 2; ++k)
        if (cleaned_signals[k] == signal_number) {
            // The handler that was there before ours; the default ends the process with the
            // signal's status, as the shell expects.
            std::signal(signal_number, previous_handler[k]);
            if (previous_handler[k] != SIG_DFL) {
                if (previous_handler[k] != SIG_IGN) previous_handler[k](signal_number);
                return;
            }
        }
    std::raise(signal_number);
}

void install_cleanup_once() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (int k = 0; k < 2; ++k) {
            const Handler before = std::signal(cleaned_signals[k], remove_pending_and_reraise);
            if (before == SIG_ERR) continue;
            if (before == SIG_IGN) {  // ignored on purpose (nohup): leave it so
                std::signal(cleaned_signals[k], SIG_IGN);
                continue;
            }
            previous_handler[k] = before;
        }
    });
}

/// A temporary file beside the target (so the final rename never crosses file systems),
/// named uniquely for this run and call: two runs writing the same --out no longer share
/// one NAME.png.tmp, which made one of them fail "No such file or directory". Created with
/// fopen's "x" (exclusive), so a name another run holds is never opened twice.
class Temporary {
public:
    explicit Temporary(const fs::path& target) {
        install_cleanup_once();
        static std::atomic<unsigned> counter{0};
        static const unsigned run = std::random_device{}();
        for (int attempt = 0; attempt < 100 && !file_; ++attempt) {
            char suffix[40];
            std::snprintf(suffix, sizeof suffix, ".tmp-%08x-%u", run, counter++);
            path_ = target;
            path_ += suffix;
            errno = 0;
            file_ = std::fopen(path_.c_str(), "wbx");
            if (!file_ && errno != EEXIST) break;
        }
        if (!file_) throw Error(target.string(), std::string("cannot write: ") + std::strerror(errno));
        const std::string& name = path_.native();
        for (slot_ = 0; slot_ < max_pending && name.size() < max_pending_name; ++slot_) {
            bool expected = false;
            if (!pending_claimed[slot_].compare_exchange_strong(expected, true)) continue;
            std::memcpy(pending_name[slot_], name.c_str(), name.size() + 1);
            pending_used[slot_].store(true);
            return;
        }
        slot_ = -1;  // more than max_pending at once: written all the same, only not cleaned up
    }
    Temporary(const Temporary&) = delete;
    Temporary& operator=(const Temporary&) = delete;
    ~Temporary() {
        if (file_) std::fclose(file_);
        if (!renamed_) std::remove(path_.c_str());
        if (slot_ >= 0) {
            pending_used[slot_].store(false);
            pending_claimed[slot_].store(false);
        }
    }

    /// Writes every byte and closes the file; the errno of the first failure, or 0.
    int write_all_and_close(const unsigned char* data, std::size_t size) {
        errno = 0;
        int error = 0;
        if (std::fwrite(data, 1, size, file_) != size) error = errno ? errno : EIO;
        if (std::fflush(file_) != 0 && error == 0) error = errno ? errno : EIO;
        if (std::fclose(file_) != 0 && error == 0) error = errno ? errno : EIO;  // always closed
        file_ = nullptr;
        return error;
    }

    /// Moves the file into place; the errno of a failure, or 0.
    int rename_to(const fs::path& target) {
        errno = 0;
        if (std::rename(path_.c_str(), target.c_str()) != 0) return errno ? errno : EIO;
        renamed_ = true;
        return 0;
    }

private:
    fs::path path_;
    std::FILE* file_ = nullptr;
    int slot_ = -1;
    bool renamed_ = false;
};

void make_parent(const fs::path& path) {
    std::error_code ec;
    if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
    if (ec) throw Error(path.string(), "cannot create folder: " + ec.message());
}

// A rename over a device, a FIFO or a socket would replace it with a regular file (as root,
// `subdivide --out /dev/full` replaced the device node), and over a folder it fails.
void refuse_unless_regular_or_new(const fs::path& path) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (status.type() == fs::file_type::not_found) return;
    if (fs::is_directory(status)) throw Error(path.string(), "cannot write: is a folder");
    if (!fs::is_regular_file(status))
        throw Error(path.string(), "cannot write: not a regular file (a device, a FIFO or a socket); "
                                   "outputs are written only to regular files or new paths");
}

// `what` starts the message of a failed write ("cannot write PNG").
void write_whole(const fs::path& path, const unsigned char* data, std::size_t size, const char* what) {
    refuse_unless_regular_or_new(path);
    make_parent(path);
    Temporary tmp(path);
    if (const int why = tmp.write_all_and_close(data, size); why != 0)
        throw Error(path.string(), std::string(what) + ": " + std::strerror(why));
    if (const int why = tmp.rename_to(path); why != 0) {
        std::error_code ignored;
        if (fs::is_directory(path, ignored)) throw Error(path.string(), "cannot write: is a folder");
        throw Error(path.string(), std::string("cannot write: ") + std::strerror(why));
    }
}

// ---- reading ---------------------------------------------------------------------------

[[noreturn]] void out_of_memory(const std::string& name, double bytes) {
    const long long mb = static_cast<long long>(std::ceil(bytes / (1024.0 * 1024.0)));
    throw Error(name, "not enough memory to load " + name + " (" + std::to_string(std::max(mb, 1LL)) + " MB)");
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

/// What the chunk walk learns of a PNG: its header, and where its palette is.
struct PngLayout {
    std::uint32_t width = 0, height = 0;
    int bit_depth = 0, colour_type = 0;
    std::size_t palette_at = 0;        ///< offset of the PLTE chunk's length field, 0 if none
    std::uint32_t palette_length = 0;  ///< its data bytes
};

std::uint32_t be32(const unsigned char* p) {
    return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | std::uint32_t{p[3]};
}

// The header's numbers, checked as the PNG specification states them: stb_image says
// "unknown image type" for a bit depth of 7 or a width of 0 (its other decoders had the last
// word), which names nothing.
void check_header(const PngLayout& png, const std::string& name) {
    if (png.width == 0 || png.height == 0)
        throw Error(name, "corrupt image: its header says " + std::to_string(png.width) + "x" +
                              std::to_string(png.height) + " pixels (a PNG has at least one)");
    if (png.width > 0x7fffffffu || png.height > 0x7fffffffu)
        throw Error(name, "corrupt image: a side of " + std::to_string(std::max(png.width, png.height)) +
                              " pixels is more than a PNG may have (2^31 - 1)");
    const int d = png.bit_depth;
    const bool depth_ok = [&] {
        switch (png.colour_type) {
            case 0: return d == 1 || d == 2 || d == 4 || d == 8 || d == 16;
            case 3: return d == 1 || d == 2 || d == 4 || d == 8;
            case 2: case 4: case 6: return d == 8 || d == 16;
            default: return false;
        }
    }();
    if (png.colour_type != 0 && png.colour_type != 2 && png.colour_type != 3 && png.colour_type != 4 &&
        png.colour_type != 6)
        throw Error(name, "corrupt image: colour type " + std::to_string(png.colour_type) +
                              " is not a PNG colour type (0, 2, 3, 4 or 6)");
    if (!depth_ok)
        throw Error(name, "corrupt image: bit depth " + std::to_string(d) + " is not a PNG bit depth for colour type " +
                              std::to_string(png.colour_type));
}

// Walks the chunks (length, type, data, CRC) up to IEND as stb_image reads them, and refuses
// what it mishandles or misreports (found by fuzz_texture and by hand):
// - a chunk whose length runs past the end of the data: stb_image grows its IDAT buffer to
//   the length a chunk claims before reading it, so a 100-byte file made it allocate 2 GiB;
// - an empty IDAT chunk while no image data has arrived: stb_image then memcpy's 0 bytes to
//   its still-null buffer, which is undefined behaviour;
// - a file without IEND, which stb_image refuses with an empty reason.
PngLayout walk_png(const unsigned char* data, std::size_t size, const std::string& name) {
    if (!has_png_signature(data, size))
        throw Error(name, "not a readable image: not a PNG file (Motor reads PNG images only)");
    PngLayout png;
    bool image_data = false;  // an IDAT chunk with bytes in it has been seen
    bool ended = false;
    for (std::size_t at = sizeof png_signature; size - at >= 8;) {
        const std::uint32_t length = be32(data + at);
        const auto is = [&](const char* type) { return std::equal(data + at + 4, data + at + 8, type); };
        if (length > size - at - 8)
            throw Error(name, "corrupt image: a chunk claims " + std::to_string(length) +
                                  " bytes, more than the file holds (cut short?)");
        if (at == sizeof png_signature) {
            if (!is("IHDR") || length != 13)
                throw Error(name, "corrupt image: the first chunk is not a 13-byte IHDR header");
            png.width = be32(data + at + 8);
            png.height = be32(data + at + 12);
            png.bit_depth = data[at + 16];
            png.colour_type = data[at + 17];
            check_header(png, name);
        }
        if (is("IEND")) {
            ended = true;
            break;
        }
        if (is("PLTE") && png.palette_at == 0) {
            png.palette_at = at;
            png.palette_length = length;
        }
        if (is("IDAT")) {
            if (length == 0 && !image_data)
                throw Error(name, "corrupt image: an empty IDAT chunk before the image data");
            image_data = image_data || length > 0;
        }
        at += 8 + std::size_t{length};
        at += std::min<std::size_t>(4, size - at);  // the CRC, which stb_image does not check
    }
    if (png.width == 0) throw Error(name, "corrupt image: no IHDR header (cut short?)");
    if (!ended) throw Error(name, "corrupt image: the file ends before its IEND chunk (cut short?)");
    return png;
}
// [png_only]

// A palette image whose pixels name entries past the end of its PLTE chunk: stb_image reads
// those entries from a palette array it never filled, so the image was made of whatever the
// stack held (valgrind: conditional jumps on uninitialised values; three runs, three images).
// The palette is given all 256 entries here, the missing ones filled with `fill`, so every
// index reads a defined colour; decoding with two fills tells whether any pixel used one.
std::vector<unsigned char> with_full_palette(const unsigned char* data, std::size_t size,
                                             const PngLayout& png, unsigned char fill) {
    const std::size_t at = png.palette_at, length = png.palette_length;
    std::vector<unsigned char> out(data, data + at);
    const unsigned char full[4] = {0, 0, 3, 0};  // 768, big-endian
    out.insert(out.end(), full, full + 4);
    out.insert(out.end(), data + at + 4, data + at + 8 + length);  // "PLTE" and its colours
    out.insert(out.end(), 768 - length, fill);
    out.insert(out.end(), 4, 0);  // a CRC, which stb_image does not check
    const std::size_t rest = std::min(size, at + 12 + length);
    out.insert(out.end(), data + rest, data + size);
    return out;
}

using StbPixels = std::unique_ptr<unsigned char, void (*)(void*)>;

StbPixels stb_decode(const unsigned char* data, std::size_t size, const std::string& name, double bytes_needed) {
    int width = 0, height = 0, channels = 0;
    StbPixels pixels(stbi_load_from_memory(data, static_cast<int>(size), &width, &height, &channels, 3),
                     stbi_image_free);
    if (!pixels) {
        const std::string reason = stbi_failure_reason() ? stbi_failure_reason() : "";
        if (reason == "outofmem") out_of_memory(name, bytes_needed);
        throw Error(name, "corrupt image: " + (reason.empty() ? std::string("stb_image gave no reason") : reason));
    }
    return pixels;
}

}  // namespace

void write_png(const Image& image, const fs::path& path) {
    static_assert(sizeof(Rgb8) == 3, "stb_image_write wants packed RGB");
    // stb encodes to memory and Motor writes the bytes itself: stbi_write_png() ignores the
    // results of fwrite and fclose, so on a full disk it reported success for a cut-short
    // file, which was then renamed into place.
    std::vector<unsigned char> bytes;
    const auto put = [](void* context, void* data, int size) {
        auto& out = *static_cast<std::vector<unsigned char>*>(context);
        const auto* p = static_cast<const unsigned char*>(data);
        out.insert(out.end(), p, p + size);
    };
    if (stbi_write_png_to_func(put, &bytes, image.width, image.height, 3, image.pixels.data(),
                               image.width * 3) == 0)
        throw Error(path.string(), "cannot write PNG: the encoder failed");
    write_whole(path, bytes.data(), bytes.size(), "cannot write PNG");
}

Image decode_image(const unsigned char* data, std::size_t size, const std::string& name,
                   long long max_pixels) {
    // stb_image takes the length as an int.
    if (size > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw Error(name, "is " + std::to_string(size) + " bytes, too large for an image file");
    const PngLayout png = walk_png(data, size, name);
    // Checked on the header alone, so data that lies about its size cannot make us allocate
    // gigabytes.
    const long long pixels = static_cast<long long>(png.width) * png.height;
    if (pixels > max_pixels)
        throw Error(name, "image of " + std::to_string(png.width) + "x" + std::to_string(png.height) +
                              " pixels is larger than the limit of " + std::to_string(max_pixels));
    // What decoding holds at its peak: the inflated rows (up to 8 bytes a pixel), stb's RGB
    // result and the Image.
    const double bytes_needed = static_cast<double>(pixels) * (8 + 3 + 3);
    try {
        const bool short_palette = png.colour_type == 3 && png.palette_at != 0 &&
                                   png.palette_length < 768 && png.palette_length % 3 == 0;
        StbPixels decoded(nullptr, stbi_image_free);
        if (short_palette) {
            const std::vector<unsigned char> black = with_full_palette(data, size, png, 0x00);
            const std::vector<unsigned char> white = with_full_palette(data, size, png, 0xff);
            decoded = stb_decode(black.data(), black.size(), name, bytes_needed);
            const StbPixels other = stb_decode(white.data(), white.size(), name, bytes_needed);
            if (!std::equal(decoded.get(), decoded.get() + pixels * 3, other.get()))
                throw Error(name, "corrupt image: a pixel names a colour past the " +
                                      std::to_string(png.palette_length / 3) + " of its palette (PLTE)");
        } else {
            decoded = stb_decode(data, size, name, bytes_needed);
        }
        Image image(static_cast<int>(png.width), static_cast<int>(png.height));
        std::copy_n(decoded.get(), image.pixels.size() * 3, reinterpret_cast<unsigned char*>(image.pixels.data()));
        return image;
    } catch (const std::bad_alloc&) {
        out_of_memory(name, bytes_needed);
    }
}

Image read_image(const fs::path& path, long long max_pixels) {
    const std::string name = path.string();
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (status.type() == fs::file_type::not_found) throw Error(name, "no such file");
    if (ec) throw Error(name, "cannot be examined: " + ec.message());  // a symlink loop, a denied folder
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
    try {
        if (!ec) bytes.reserve(static_cast<std::size_t>(size));
        while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
            // A file that is not a PNG is refused from its first bytes, not after reading it all.
            if (bytes.empty() && !has_png_signature(buffer, got))
                throw Error(name, "not a readable image: not a PNG file (Motor reads PNG images only)");
            bytes.insert(bytes.end(), buffer, buffer + got);
            if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
                throw Error(name, "is too large for an image file");
        }
    } catch (const std::bad_alloc&) {
        out_of_memory(name, static_cast<double>(size));
    }
    if (std::ferror(file.get())) throw Error(name, std::string("cannot be read: ") + std::strerror(errno));
    return decode_image(bytes.data(), bytes.size(), name, max_pixels);
}

void write_text_file(const std::string& text, const fs::path& path) {
    write_whole(path, reinterpret_cast<const unsigned char*>(text.data()), text.size(), "cannot write");
}

}  // namespace motor
