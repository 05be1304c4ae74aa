#pragma once
/// \file svg.hpp
/// \brief A tiny SVG writer for the explanatory figures (device axes, edge buffer, scene layout).

#include <filesystem>
#include <sstream>
#include <string>

namespace motor {

/// Builds an SVG drawing element by element; save() writes it atomically.
class Svg {
public:
    /// A drawing of width × height user units (pixels), white background.
    Svg(double width, double height);

    /// A line; `extra` holds further attributes, e.g. `stroke-dasharray="4 2"`.
    Svg& line(double x1, double y1, double x2, double y2, const std::string& stroke,
              double width = 1, const std::string& extra = "");
    /// A rectangle.
    Svg& rect(double x, double y, double w, double h, const std::string& fill,
              const std::string& stroke = "none", double stroke_width = 1);
    /// A circle.
    Svg& circle(double cx, double cy, double r, const std::string& fill,
                const std::string& stroke = "none");
    /// A closed polygon from "x,y x,y ..." points.
    Svg& polygon(const std::string& points, const std::string& fill, const std::string& stroke,
                 double width = 1);
    /// A line with an arrow head at (x2, y2).
    Svg& arrow(double x1, double y1, double x2, double y2, const std::string& stroke, double width = 1.5);
    /// Text; `anchor` is start, middle or end.
    Svg& text(double x, double y, const std::string& content, double size = 12,
              const std::string& anchor = "start", const std::string& fill = "#000");

    /// The document so far.
    std::string str() const;
    /// Writes the document (temporary name, then rename).
    void save(const std::filesystem::path& path) const;

private:
    double width_, height_;
    std::ostringstream body_;
};

}  // namespace motor
