#pragma once
/// \file json_reader.hpp
/// \brief JSON text read for the course's file readers (the scene file, scene.hpp): parsed
/// strictly (no key twice, no deep nesting), and every value read through a JsonNode, which
/// knows where it is in the file, so each complaint names its place:
/// `report.json: lights[1].color: expected 3 numbers, got [1,2]`.
///
/// What the keys mean is the reader's business (the schema); this file only knows JSON.

#include <initializer_list>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "motor/enum_names.hpp"

namespace motor {

/// How deep lists and objects may nest. A scene file needs 5 levels (cameras[0].world_to_camera
/// rows); nlohmann's dump(), which error messages use, recurses once per level, so a file
/// of 100,000 '[' overflowed the stack before this limit (found by probing past the fuzzer's
/// input size: tests/fuzz/README.md).
inline constexpr int max_json_depth = 64;

/// Parses JSON text, refusing what nlohmann would silently accept: a key given twice in one
/// object (the first value would be lost without a word), and nesting deeper than
/// max_json_depth. Throws motor::Error naming `file`, and the line for a syntax error.
nlohmann::json parse_json(const std::string& text, const std::string& file);

/// A JSON value together with where it is in the file ("lights[1].color"), so that every
/// complaint about it can say so. It refers to the value and the file name: both must
/// outlive it.
class JsonNode {
public:
    /// The value at `path` ("" for the top) of `file`.
    JsonNode(const nlohmann::json& value, std::string path, const std::string& file)
        : value_(value), path_(std::move(path)), file_(file) {}

    /// Throws the error "file: path: message".
    [[noreturn]] void fail(const std::string& message) const;

    /// Where the value is: "lights[1].color", "" at the top.
    const std::string& path() const { return path_; }

    /// Whether this is an object with the member `key`.
    bool has(const char* key) const { return value_.is_object() && value_.contains(key); }

    /// The member `key`, which must be there.
    JsonNode operator[](const char* key) const;

    /// An object whose keys are all among `known`; anything else is a typing mistake.
    void only_keys(std::initializer_list<const char*> known) const;

    /// The elements of an array, at least `min_count` of them.
    std::vector<JsonNode> elements(std::size_t min_count = 0) const;

    bool is_array() const { return value_.is_array(); }    ///< a list [...]
    bool is_string() const { return value_.is_string(); }  ///< a string
    bool is_object() const { return value_.is_object(); }  ///< an object {...}

    /// A number that is finite as a float (JSON's 1e39 is a fine double but an infinite float).
    float number() const;
    /// A number in [lo, hi].
    float number(float lo, float hi) const;
    /// A number greater than `lo`.
    float number_above(float lo) const;
    /// A whole number in [lo, hi].
    int integer(long long lo, long long hi) const;
    /// true or false.
    bool boolean() const;
    /// A string.
    std::string text() const;
    /// A string that is not empty.
    std::string name() const;

    /// One of `choices`, returned as its position in the list.
    int choice(std::initializer_list<const char*> choices) const;

    /// The value of enum E that this string names (enum_names.hpp); anything else fails with
    /// the list of names: "expected flat|gouraud|phong, got \"toon\"".
    template <class E>
    E choice() const {
        if (value_.is_string())
            if (const std::optional<E> e = parse_enum<E>(value_.get_ref<const std::string&>())) return *e;
        fail("expected " + enum_name_list<E>() + ", got " + shown());
    }

    /// Exactly three numbers.
    glm::vec3 vec3() const;

    /// Three numbers from 0 to 10⁶ (an RGB colour or coefficient); `one_allowed` also takes a
    /// single number for a grey (R = G = B).
    glm::vec3 rgb(bool one_allowed) const;

    /// The value as the file wrote it, cut short when long (for messages).
    std::string shown() const;

private:
    void expect_object() const;

    const nlohmann::json& value_;
    std::string path_;
    const std::string& file_;
};

}  // namespace motor
