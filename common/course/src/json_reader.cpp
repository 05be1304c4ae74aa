#include "motor/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>
#include <sstream>

#include "motor/error.hpp"

namespace motor {

using Json = nlohmann::json;

namespace {

std::string fmt(float v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

// The line of the first number in `text` spelled as the one `message` quotes ("number
// overflow parsing '1e400'"), or 0.
int line_of_quoted_number(const std::string& text, const std::string& message) {
    const auto open = message.find('\''), close = message.rfind('\'');
    if (open == std::string::npos || close <= open + 1) return 0;
    const std::string number = message.substr(open + 1, close - open - 1);
    const auto part_of_number = [](char c) {
        return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-';
    };
    for (std::size_t at = text.find(number); at != std::string::npos; at = text.find(number, at + 1)) {
        const std::size_t end = at + number.size();
        if ((at == 0 || !part_of_number(text[at - 1])) && (end == text.size() || !part_of_number(text[end])))
            return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    }
    return 0;
}

}  // namespace

void JsonNode::fail(const std::string& message) const {
    throw Error(file_, path_.empty() ? message : path_ + ": " + message);
}

JsonNode JsonNode::operator[](const char* key) const {
    expect_object();
    if (!value_.contains(key)) fail(std::string("missing key \"") + key + "\"");
    return {value_.at(key), path_.empty() ? key : path_ + "." + key, file_};
}

void JsonNode::only_keys(std::initializer_list<const char*> known) const {
    expect_object();
    for (const auto& item : value_.items()) {
        // Not a structured binding: clang 14 cannot capture one in the lambda below.
        const std::string& key = item.key();
        if (std::find_if(known.begin(), known.end(), [&](const char* k) { return key == k; }) != known.end())
            continue;
        std::string list;
        for (const char* k : known) list.append(list.empty() ? "" : ", ").append(k);
        JsonNode(value_, path_.empty() ? key : path_ + "." + key, file_)
            .fail("unknown key (known here: " + list + ")");
    }
}

std::vector<JsonNode> JsonNode::elements(std::size_t min_count) const {
    if (!value_.is_array()) fail("expected a list [...]");
    if (value_.size() < min_count)
        fail("expected at least " + std::to_string(min_count) + " element" + (min_count == 1 ? "" : "s"));
    std::vector<JsonNode> out;
    for (std::size_t i = 0; i < value_.size(); ++i)
        out.emplace_back(value_[i], path_ + "[" + std::to_string(i) + "]", file_);
    return out;
}

float JsonNode::number() const {
    if (!value_.is_number()) fail("expected a number, got " + shown());
    const double d = value_.get<double>();
    const float f = static_cast<float>(d);
    if (!std::isfinite(d) || !std::isfinite(f)) fail("expected a finite number, got " + shown());
    return f;
}

float JsonNode::number(float lo, float hi) const {
    const float f = number();
    if (f < lo || f > hi) fail("expected a number from " + fmt(lo) + " to " + fmt(hi) + ", got " + shown());
    return f;
}

float JsonNode::number_above(float lo) const {
    const float f = number();
    if (!(f > lo)) fail("expected a number greater than " + fmt(lo) + ", got " + shown());
    return f;
}

int JsonNode::integer(long long lo, long long hi) const {
    const bool whole = value_.is_number_integer() ||
                       (value_.is_number_float() && std::isfinite(value_.get<double>()) &&
                        value_.get<double>() == std::floor(value_.get<double>()));
    const double d = value_.is_number() ? value_.get<double>() : 0.0;
    if (!whole || d < static_cast<double>(lo) || d > static_cast<double>(hi))
        fail("expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
             shown());
    return static_cast<int>(d);
}

bool JsonNode::boolean() const {
    if (!value_.is_boolean()) fail("expected true or false, got " + shown());
    return value_.get<bool>();
}

std::string JsonNode::text() const {
    if (!value_.is_string()) fail("expected a string, got " + shown());
    return value_.get<std::string>();
}

std::string JsonNode::name() const {
    std::string s = text();
    if (s.empty()) fail("expected a name, got an empty string");
    // A name is printed in the program's lines: a newline in it forged a line of output, an
    // escape sequence drove the terminal, and "\u0000" cut the summary line short.
    for (const char c : s)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
            fail("expected a name without control characters (a newline, a tab, an escape, NUL), got " + shown());
    return s;
}

int JsonNode::choice(std::initializer_list<const char*> choices) const {
    int i = 0;
    for (const char* c : choices) {
        if (value_.is_string() && value_.get_ref<const std::string&>() == c) return i;
        ++i;
    }
    std::string list;
    for (const char* c : choices) list.append(list.empty() ? "" : "|").append(c);
    fail("expected " + list + ", got " + shown());
}

glm::vec3 JsonNode::vec3() const {
    if (!value_.is_array() || value_.size() != 3) fail("expected 3 numbers, got " + shown());
    const auto e = elements();
    return {e[0].number(), e[1].number(), e[2].number()};
}

glm::vec3 JsonNode::rgb(bool one_allowed) const {
    glm::vec3 v;
    if (one_allowed && value_.is_number()) {
        v = glm::vec3(number());
    } else if (value_.is_array() && value_.size() == 3 && value_[0].is_number() && value_[1].is_number() &&
               value_[2].is_number()) {
        v = vec3();
    } else {
        fail(std::string(one_allowed ? "expected 3 numbers or one" : "expected 3 numbers") + ", got " + shown());
    }
    if (v.r < 0.0f || v.g < 0.0f || v.b < 0.0f) fail("expected numbers >= 0, got " + shown());
    // Capped like intensity and shininess, so that no product of the illumination model
    // (coefficient × colour × intensity, summed over the lights) can overflow a float:
    // an infinity there meets a zero (a black texel, a vanished highlight) and makes NaN.
    if (v.r > 1e6f || v.g > 1e6f || v.b > 1e6f) fail("expected numbers up to 1e6, got " + shown());
    return v;
}

std::string JsonNode::shown() const {
    std::string s = value_.dump();
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return s;
}

void JsonNode::expect_object() const {
    if (!value_.is_object()) fail("expected an object {...}, got " + shown());
}

namespace {

// A first pass over the text as SAX events, before the tree is built: lists and objects
// nested deeper than max_json_depth, and the first key given twice in one object (which
// nlohmann would silently let the last one win). Not nlohmann's parser callback: its
// end_object() looks through the whole enclosing list each time, so 100,000 lights took
// 12 s to parse.
class ShapeCheck : public nlohmann::json_sax<Json> {
public:
    explicit ShapeCheck(const std::string& file) : file_(file) {}

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t, const string_t&) override { return value(); }
    bool string(string_t&) override { return value(); }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override { return open(false); }
    bool start_array(std::size_t) override { return open(true); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool key(string_t& key) override {
        frames_.back().key = key;
        if (!frames_.back().keys.insert(key).second && duplicate_.empty()) duplicate_ = path_of(key);
        return true;
    }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
        // Rethrown as itself, so that parse_json() words it as it always has.
        if (const auto* parse = dynamic_cast<const Json::parse_error*>(&e)) throw *parse;
        if (const auto* range = dynamic_cast<const Json::out_of_range*>(&e)) throw *range;
        throw Json::other_error::create(501, e.what(), nullptr);
    }

    /// The path of the first key given twice, or "".
    const std::string& duplicate() const { return duplicate_; }

private:
    struct Frame {
        bool array = false;
        int index = -1;
        std::string key;
        std::unordered_set<std::string> keys;
    };

    bool value() {
        if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
        return true;
    }
    bool open(bool array) {
        value();
        if (frames_.size() >= static_cast<std::size_t>(max_json_depth))
            throw Error(file_, "lists and objects nested more than " + std::to_string(max_json_depth) + " deep");
        frames_.push_back({array, -1, "", {}});
        return true;
    }
    bool close() {
        if (!frames_.empty()) frames_.pop_back();
        return true;
    }
    // Appended piece by piece: a chain of operator+ sets off a false -Wrestrict in GCC 12.
    std::string path_of(const std::string& last) const {
        std::string path;
        for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
            if (frames_[i].array) {
                path.append("[").append(std::to_string(frames_[i].index)).append("]");
            } else {
                if (!path.empty()) path.append(".");
                path.append(frames_[i].key);
            }
        }
        if (!path.empty()) path.append(".");
        return path.append(last);
    }

    const std::string& file_;
    std::vector<Frame> frames_;
    std::string duplicate_;
};

}  // namespace

Json parse_json(const std::string& text, const std::string& file) {
    try {
        ShapeCheck shape(file);
        Json::sax_parse(text, &shape);
        if (!shape.duplicate().empty()) throw Error(file, shape.duplicate() + ": key given twice");
        return Json::parse(text);
    } catch (const Json::parse_error& e) {
        // nlohmann's text starts "[json.exception.parse_error.101] parse error at line L,
        // column C: "; the line goes into the error's place, the rest is kept.
        std::string message = e.what();
        if (const auto colon = message.find(": "); colon != std::string::npos)
            message = message.substr(colon + 2);
        const std::size_t end = std::min<std::size_t>(e.byte, text.size());
        const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + end, '\n'));
        throw Error(file, line, "not valid JSON: " + message);
    } catch (const Json::exception& e) {
        // A number too large even for a double (1e999): nlohmann refuses it here, without a
        // place; the line is that of the number it quotes.
        std::string message = e.what();
        if (const auto bracket = message.find("] "); bracket != std::string::npos)
            message = message.substr(bracket + 2);
        throw Error(file, line_of_quoted_number(text, message), "not valid JSON: " + message);
    }
}

}  // namespace motor
