#include "motor/cli.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <new>

#include "motor/error.hpp"
#include "motor/image.hpp"

namespace motor {

namespace {
Error option_error(const std::string& name, const std::string& message) {
    return Error("", "option --" + name + ": " + message);
}
}  // namespace

Args::Args(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        std::string word = argv[i];
        if (word.rfind("--", 0) != 0 || word.size() < 3)
            throw Error("", "unexpected argument '" + word + "' (options look like --name value)");
        std::string name = word.substr(2);
        std::string value;
        if (const auto eq = name.find('='); eq != std::string::npos) {
            value = name.substr(eq + 1);
            name = name.substr(0, eq);
        } else if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0) {
            value = argv[++i];
        }
        if (values_.count(name)) throw option_error(name, "given twice");
        values_[name] = value;
        read_[name] = false;
    }
}

bool Args::has(const std::string& name) const { return values_.count(name) != 0; }

std::string Args::text(const std::string& name, const std::string& fallback) {
    if (!has(name)) return fallback;
    read_[name] = true;
    if (values_[name].empty()) throw option_error(name, "needs a value");
    return values_[name];
}

int Args::integer(const std::string& name, int fallback, int lo, int hi) {
    if (!has(name)) return fallback;
    const std::string value = text(name, "");
    char* end = nullptr;
    const long parsed = std::strtol(value.c_str(), &end, 10);
    if (*end != '\0' || parsed < lo || parsed > hi)
        throw option_error(name, "expected a whole number from " + std::to_string(lo) + " to " +
                                     std::to_string(hi) + ", got '" + value + "'");
    return static_cast<int>(parsed);
}

float Args::number(const std::string& name, float fallback) {
    if (!has(name)) return fallback;
    const std::string value = text(name, "");
    char* end = nullptr;
    const float parsed = std::strtof(value.c_str(), &end);
    if (*end != '\0' || !std::isfinite(parsed))
        throw option_error(name, "expected a finite number, got '" + value + "'");
    return parsed;
}

std::pair<int, int> Args::size(const std::string& name, std::pair<int, int> fallback) {
    if (!has(name)) return fallback;
    const std::string value = text(name, "");
    // Digits only, read by hand: sscanf("%dx%d") took "4294967696x400" as 400x400 (its
    // int overflow wraps), and also a sign, spaces and "0x10".
    const auto side = [&](std::size_t from, std::size_t to) {
        if (from == to || to - from > 5) return 0L;
        long n = 0;
        for (std::size_t i = from; i < to; ++i) {
            if (value[i] < '0' || value[i] > '9') return 0L;
            n = 10 * n + (value[i] - '0');
        }
        return n;
    };
    const std::size_t x = value.find('x');
    const long w = x == std::string::npos ? 0 : side(0, x);
    const long h = x == std::string::npos ? 0 : side(x + 1, value.size());
    if (w < 1 || h < 1 || w > 16384 || h > 16384)
        throw option_error(name, "expected WxH with 1 <= W, H <= 16384, got '" + value + "'");
    if (static_cast<long long>(w) * h > max_render_pixels)
        throw option_error(name, value + " is " + std::to_string(static_cast<long long>(w) * h) +
                                     " pixels, more than the " + std::to_string(max_render_pixels) +
                                     " (8192x8192) Motor renders");
    return {static_cast<int>(w), static_cast<int>(h)};
}

bool Args::on_off(const std::string& name, bool fallback) {
    return choice(name, fallback ? "on" : "off", {"on", "off"}) == "on";
}

std::string Args::choice(const std::string& name, const std::string& fallback,
                         const std::vector<std::string>& choices) {
    if (!has(name)) return fallback;
    const std::string value = text(name, "");
    for (const std::string& c : choices)
        if (c == value) return value;
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : "|") + c;
    throw option_error(name, "expected " + list + ", got '" + value + "'");
}

bool Args::flag(const std::string& name) {
    if (!has(name)) return false;
    read_[name] = true;
    if (!values_[name].empty())
        throw option_error(name, "takes no value, got '" + values_[name] + "'");
    return true;
}

void Args::finish() const {
    for (const auto& [name, was_read] : read_)
        if (!was_read) throw option_error(name, "unknown option (see the chapter's README.md)");
}

namespace {
/// The length of the valid UTF-8 sequence at text[i], or 0 when there is none.
std::size_t utf8_length(const std::string& text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    const std::size_t n = lead < 0xC2 ? 0 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : lead < 0xF5 ? 4 : 0;
    if (n == 0 || i + n > text.size()) return 0;
    for (std::size_t k = 1; k < n; ++k)
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
    return n;
}
}  // namespace

std::string one_line(const std::string& message) {
    // A message quotes what the input held: a file name with a newline, a JSON key with an
    // escaped "\n", a PNG chunk type of random bytes. Written raw, those break the promise
    // of one line on stderr (and a terminal shows garbage), so they are escaped here, at
    // the one place every error passes through.
    std::string out;
    out.reserve(message.size());
    for (std::size_t i = 0; i < message.size();) {
        const auto c = static_cast<unsigned char>(message[i]);
        if (c >= 0x20 && c < 0x7F) {
            out += message[i++];
        } else if (const std::size_t n = c >= 0x80 ? utf8_length(message, i) : 0; n > 0) {
            out.append(message, i, n);
            i += n;
        } else {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\x%02X", c);
            out += escaped;
            ++i;
        }
    }
    return out;
}

int run_program(const char* program, int argc, char** argv,
                const std::function<void(Args&)>& body) {
    try {
        Args args(argc, argv);
        body(args);
        return 0;
    } catch (const std::bad_alloc&) {
        // The loaders name the file they could not hold; this is what is left (a frame, an
        // image being encoded), said in words rather than as "std::bad_alloc".
        std::cerr << program << ": error: not enough memory\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << program << ": error: " << one_line(e.what()) << '\n';
        return 1;
    } catch (...) {
        // Not a std::exception (nothing in Motor throws one): still one line and status 1,
        // not std::terminate's abort.
        std::cerr << program << ": error: unexpected exception\n";
        return 1;
    }
}

}  // namespace motor
