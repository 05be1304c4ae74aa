#include "motor/cli.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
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

// The readings of a value's text, one per kind of option; each throws option_error().

int read_integer(const std::string& name, const std::string& value, int lo, int hi) {
    char* end = nullptr;
    const long parsed = std::strtol(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || parsed < lo || parsed > hi)
        throw option_error(name, "expected a whole number from " + std::to_string(lo) + " to " +
                                     std::to_string(hi) + ", got '" + value + "'");
    return static_cast<int>(parsed);
}

float read_number(const std::string& name, const std::string& value) {
    char* end = nullptr;
    const float parsed = std::strtof(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(parsed))
        throw option_error(name, "expected a finite number, got '" + value + "'");
    return parsed;
}

std::pair<int, int> read_size(const std::string& name, const std::string& value) {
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

std::string joined(const std::vector<std::string>& words, const std::string& between) {
    std::string out;
    for (const std::string& w : words) out += (out.empty() ? "" : between) + w;
    return out;
}

std::string read_choice(const std::string& name, const std::string& value,
                        const std::vector<std::string>& choices) {
    if (std::find(choices.begin(), choices.end(), value) == choices.end())
        throw option_error(name, "expected " + joined(choices, "|") + ", got '" + value + "'");
    return value;
}

/// Edits (insert, delete, replace, swap two neighbours) from `a` to `b`: how far a
/// mistyped option is from a declared one.
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}
/// What a word that is no declared option (`word`) is told: an unknown option names the
/// nearest of `names` when it is close enough to be a slip of the fingers.
std::string stray_word_message(const std::string& word, const std::vector<std::string>& names) {
    const std::string typed = word.substr(0, word.find('='));
    const std::size_t letters = typed.find_first_not_of('-');
    if (typed.empty() || typed[0] != '-' || letters == std::string::npos)
        return "unexpected argument '" + word + "' (options look like --name value; --help lists them)";
    const std::string name = typed.substr(letters);
    std::string nearest = names.front();
    for (const std::string& candidate : names)
        if (edit_distance(name, candidate) < edit_distance(name, nearest)) nearest = candidate;
    // At most a third of the letters wrong (one for a short name): "--frmaes", not "--fast".
    const bool close = edit_distance(name, nearest) <= std::max<std::size_t>(1, nearest.size() / 3);
    return "option " + typed + ": unknown option (" + (close ? "did you mean --" + nearest + "? " : "") +
           "--help lists them)";
}
}  // namespace

struct Options::Declared {
    std::string name;        // without the dashes
    std::string value_name;  // empty for a flag
    std::string help;        // the line of help
    std::string range;       // the values allowed, when the value's name does not say
    std::string shown;       // the default as --help states it; empty: none stated
    std::function<void(const std::string&)> read;  // the value's text into its place
    CLI::Option* option = nullptr;
};

Options::Options(std::string program, std::string about, std::vector<std::string> words)
    : program_(std::move(program)), words_(std::move(words)),
      app_(std::make_unique<CLI::App>(std::move(about), program_)) {
    app_->set_help_flag("-h,--help", "print this list and exit");
    // Every word CLI11 does not place is ours to refuse (with a nearest name), and a repeat
    // reaches parse() too: these checks and their messages are Motor's, in one place.
    app_->allow_extras(true);
}

Options::~Options() = default;

Options::Declared& Options::declare(const std::string& name, const std::string& value_name,
                                    std::string help) {
    for (const Declared& d : declared_)
        if (d.name == name) throw Error("", "option --" + name + " declared twice (a bug in " + program_ + ")");
    Declared& d = declared_.emplace_back();
    d.name = name;
    d.value_name = value_name;
    d.help = std::move(help);
    d.option = value_name.empty() ? app_->add_flag("--" + name) : app_->add_option("--" + name);
    // Zero or one value, any number of times: a missing value and a repeat are parse()'s.
    if (!value_name.empty()) d.option->expected(0, 1);
    d.option->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    return d;
}

template <class T>
const T& Options::store(Declared& declared, T fallback, std::function<T(const std::string&)> read) {
    T& slot = std::get<T>(values_.emplace_back(std::move(fallback)));
    declared.read = [&slot, read = std::move(read)](const std::string& value) { slot = read(value); };
    return slot;
}

const std::string& Options::text(const std::string& name, const std::string& value_name,
                                 const std::string& fallback, const std::string& help) {
    Declared& d = declare(name, value_name, help);
    d.shown = fallback;
    return store<std::string>(d, fallback, [](const std::string& value) { return value; });
}

const int& Options::integer(const std::string& name, int fallback, int lo, int hi, const std::string& help) {
    Declared& d = declare(name, "N", help);
    d.range = std::to_string(lo) + " to " + std::to_string(hi);
    d.shown = std::to_string(fallback);
    return store<int>(d, fallback, [name, lo, hi](const std::string& value) {
        return read_integer(name, value, lo, hi);
    });
}

const float& Options::number(const std::string& name, const std::string& value_name, float fallback,
                             const std::string& help) {
    Declared& d = declare(name, value_name, help);
    char shown[32];
    std::snprintf(shown, sizeof shown, "%g", fallback);
    d.shown = shown;
    return store<float>(d, fallback, [name](const std::string& value) { return read_number(name, value); });
}

const std::pair<int, int>& Options::size(const std::string& name, std::pair<int, int> fallback,
                                         const std::string& help) {
    Declared& d = declare(name, "WxH", help);
    d.range = "each side 1 to 16384, at most 8192x8192 pixels";
    d.shown = std::to_string(fallback.first) + "x" + std::to_string(fallback.second);
    return store<std::pair<int, int>>(d, fallback, [name](const std::string& value) {
        return read_size(name, value);
    });
}

const bool& Options::on_off(const std::string& name, bool fallback, const std::string& help) {
    Declared& d = declare(name, "on|off", help);
    d.shown = fallback ? "on" : "off";
    return store<bool>(d, fallback, [name](const std::string& value) {
        return read_choice(name, value, {"on", "off"}) == "on";
    });
}

const std::string& Options::choice(const std::string& name, const std::string& fallback,
                                   const std::vector<std::string>& choices, const std::string& help) {
    Declared& d = declare(name, joined(choices, "|"), help);
    d.shown = fallback;
    return store<std::string>(d, fallback, [name, choices](const std::string& value) {
        return read_choice(name, value, choices);
    });
}

const bool& Options::flag(const std::string& name, const std::string& help) {
    Declared& d = declare(name, "", help);
    return store<bool>(d, false, [name](const std::string& value) {
        // CLI11 records a bare flag as "true"; anything else came as --name=value.
        if (value != "true") throw option_error(name, "takes no value, got '" + value + "'");
        return true;
    });
}

const std::string& Options::assets() {
    const std::string& folder = text("assets", "DIR", "", "the folder of meshes/, textures/ and scenes/");
    describe_default("assets", "$MOTOR_ASSETS, else the committed assets/");
    return folder;
}

void Options::describe_default(const std::string& name, const std::string& words) {
    for (Declared& d : declared_)
        if (d.name == name) {
            d.shown = words;
            return;
        }
    throw Error("", "option --" + name + " not declared (a bug in " + program_ + ")");
}

std::string Options::help() const {
    std::size_t width = 0;
    for (const Declared& d : declared_) {
        std::vector<std::string> notes;
        if (!d.range.empty()) notes.push_back(d.range);
        if (!d.shown.empty()) notes.push_back("default: " + d.shown);
        d.option->description(d.help + (notes.empty() ? "" : " (" + joined(notes, "; ") + ")"));
        d.option->type_name(d.value_name);
        width = std::max(width, d.name.size() + d.value_name.size() + 8);  // indent, --, gaps
    }
    app_->get_formatter()->column_width(std::max<std::size_t>(width, 14));
    return app_->help();
}

void Options::parse() {
    std::vector<std::string> reversed(words_.rbegin(), words_.rend());  // CLI11 pops from the back
    try {
        app_->parse(reversed);
    } catch (const CLI::CallForHelp&) {
        std::cout << help();
        throw HelpShown{};
    } catch (const CLI::ParseError& e) {
        throw Error("", e.what());  // not expected: every check is below
    }
    if (const std::vector<std::string> extra = app_->remaining(); !extra.empty()) {
        std::vector<std::string> names = {"help"};
        for (const Declared& d : declared_) names.push_back(d.name);
        throw Error("", stray_word_message(extra.front(), names));
    }
    for (const Declared& d : declared_) {
        if (d.option->count() == 0) continue;
        if (d.option->count() > 1) throw option_error(d.name, "given twice");
        const std::vector<std::string>& results = d.option->results();
        // A value beginning with -- is the next option: this one's value is missing.
        if (!d.value_name.empty() && (results.empty() || results.front().empty() || results.front().rfind("--", 0) == 0))
            throw option_error(d.name, "needs a value");
        d.read(results.empty() ? std::string("true") : results.front());
    }
}

bool Options::given(const std::string& name) const {
    for (const Declared& d : declared_)
        if (d.name == name) return d.option->count() > 0;
    throw Error("", "option --" + name + " not declared (a bug in " + program_ + ")");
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

int run_program(const char* program, const char* about, int argc, char** argv,
                const std::function<void(Options&)>& body) {
    try {
        Options options(program, about, std::vector<std::string>(argv + 1, argv + argc));
        body(options);
        return 0;
    } catch (const Options::HelpShown&) {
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
