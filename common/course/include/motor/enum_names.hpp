#pragma once
/// \file enum_names.hpp
/// \brief The one table of names for each setting a scene file or a program option names
/// (`"shading": "gouraud"`, `--shading flat`): enum_name() one way, parse_enum() the other.
///
/// The enums themselves stay with what they choose (shading.hpp, raster.hpp, texture.hpp,
/// projection.hpp); scene_prepare.hpp adds the tables of its own two. Every reader, writer
/// and message uses these tables, so a name is spelled in one place.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "motor/error.hpp"
#include "motor/projection.hpp"
#include "motor/raster.hpp"
#include "motor/shading.hpp"
#include "motor/texture.hpp"

namespace motor {

/// One enumerator and its name.
template <class E>
struct EnumName {
    E value;                ///< the enumerator
    std::string_view name;  ///< as files and options spell it
};

/// The names of enum E, specialised for each enum that is named: `table` (every value
/// once, in the order messages list them) and `what` (what a value of it is, for messages).
template <class E>
struct EnumNames;

/// Where the illumination model is evaluated.
template <>
struct EnumNames<ShadingMode> {
    static constexpr std::string_view what = "shading mode";  ///< for messages
    /// Every mode with its name.
    static constexpr std::array<EnumName<ShadingMode>, 3> table{
        {{ShadingMode::flat, "flat"}, {ShadingMode::gouraud, "gouraud"}, {ShadingMode::phong, "phong"}}};
};

/// The specular term.
template <>
struct EnumNames<SpecularModel> {
    static constexpr std::string_view what = "specular model";  ///< for messages
    /// Every model with its name.
    static constexpr std::array<EnumName<SpecularModel>, 2> table{
        {{SpecularModel::phong, "phong"}, {SpecularModel::blinn_phong, "blinn_phong"}}};
};

/// How attributes are interpolated.
template <>
struct EnumNames<Interpolation> {
    static constexpr std::string_view what = "interpolation";  ///< for messages
    /// Both ways with their names.
    static constexpr std::array<EnumName<Interpolation>, 2> table{
        {{Interpolation::perspective, "perspective"}, {Interpolation::affine, "affine"}}};
};

/// Which faces are dropped.
template <>
struct EnumNames<CullMode> {
    static constexpr std::string_view what = "culling";  ///< for messages
    /// Both modes with their names.
    static constexpr std::array<EnumName<CullMode>, 2> table{{{CullMode::none, "none"}, {CullMode::back, "back"}}};
};

/// How a texture is read between texel centres.
template <>
struct EnumNames<Filter> {
    static constexpr std::string_view what = "texture filter";  ///< for messages
    /// Both filters with their names.
    static constexpr std::array<EnumName<Filter>, 2> table{{{Filter::nearest, "nearest"}, {Filter::bilinear, "bilinear"}}};
};

/// What uv outside [0, 1] means.
template <>
struct EnumNames<Wrap> {
    static constexpr std::string_view what = "texture wrap";  ///< for messages
    /// Both modes with their names.
    static constexpr std::array<EnumName<Wrap>, 2> table{{{Wrap::repeat, "repeat"}, {Wrap::clamp, "clamp"}}};
};

/// Which projection a camera has.
template <>
struct EnumNames<ProjectionKind> {
    static constexpr std::string_view what = "projection";  ///< for messages
    /// Both kinds with their names.
    static constexpr std::array<EnumName<ProjectionKind>, 2> table{
        {{ProjectionKind::perspective, "perspective"}, {ProjectionKind::orthographic, "orthographic"}}};
};

/// The name of `value` ("?" for a value outside the table, which a cast can make).
template <class E>
constexpr std::string_view enum_name(E value) {
    for (const EnumName<E>& entry : EnumNames<E>::table)
        if (entry.value == value) return entry.name;
    return "?";
}

/// The value named `text`, or nothing when no value has that name (names are exact:
/// lower case, as the table spells them).
template <class E>
constexpr std::optional<E> parse_enum(std::string_view text) {
    for (const EnumName<E>& entry : EnumNames<E>::table)
        if (entry.name == text) return entry.value;
    return std::nullopt;
}

/// Every name of E in the table's order, for an option's list of choices.
template <class E>
std::vector<std::string> enum_names() {
    std::vector<std::string> names;
    for (const EnumName<E>& entry : EnumNames<E>::table) names.emplace_back(entry.name);
    return names;
}

/// Every name of E joined by `separator`: "flat|gouraud|phong".
template <class E>
std::string enum_name_list(std::string_view separator = "|") {
    std::string list;
    for (const EnumName<E>& entry : EnumNames<E>::table) list.append(list.empty() ? "" : separator).append(entry.name);
    return list;
}

/// The value named `text`; otherwise throws motor::Error("", "<where>: expected
/// flat|gouraud|phong, got \"text\"") with the valid names.
template <class E>
E parse_enum_or_throw(std::string_view text, const std::string& where) {
    if (const std::optional<E> value = parse_enum<E>(text)) return *value;
    std::string message = where;
    message.append(where.empty() ? "" : ": ").append("expected ").append(enum_name_list<E>());
    message.append(", got \"").append(text).append("\" (not a ").append(EnumNames<E>::what).append(")");
    throw Error("", message);
}

}  // namespace motor
