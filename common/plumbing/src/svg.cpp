#include "motor/svg.hpp"

#include <cmath>

#include "motor/image.hpp"

namespace motor {

namespace {
std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '&': out += "&amp;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}
}  // namespace

Svg::Svg(double width, double height) : width_(width), height_(height) {
    body_ << "<rect x=\"0\" y=\"0\" width=\"" << width << "\" height=\"" << height
          << "\" fill=\"#fff\"/>\n";
}

Svg& Svg::line(double x1, double y1, double x2, double y2, const std::string& stroke, double width,
               const std::string& extra) {
    body_ << "<line x1=\"" << x1 << "\" y1=\"" << y1 << "\" x2=\"" << x2 << "\" y2=\"" << y2
          << "\" stroke=\"" << stroke << "\" stroke-width=\"" << width << "\" " << extra << "/>\n";
    return *this;
}

Svg& Svg::rect(double x, double y, double w, double h, const std::string& fill,
               const std::string& stroke, double stroke_width) {
    body_ << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h
          << "\" fill=\"" << fill << "\" stroke=\"" << stroke << "\" stroke-width=\""
          << stroke_width << "\"/>\n";
    return *this;
}

Svg& Svg::circle(double cx, double cy, double r, const std::string& fill, const std::string& stroke) {
    body_ << "<circle cx=\"" << cx << "\" cy=\"" << cy << "\" r=\"" << r << "\" fill=\"" << fill
          << "\" stroke=\"" << stroke << "\"/>\n";
    return *this;
}

Svg& Svg::polygon(const std::string& points, const std::string& fill, const std::string& stroke,
                  double width) {
    body_ << "<polygon points=\"" << points << "\" fill=\"" << fill << "\" stroke=\"" << stroke
          << "\" stroke-width=\"" << width << "\"/>\n";
    return *this;
}

Svg& Svg::arrow(double x1, double y1, double x2, double y2, const std::string& stroke, double width) {
    line(x1, y1, x2, y2, stroke, width);
    const double angle = std::atan2(y2 - y1, x2 - x1), head = 8 + 2 * width;
    std::ostringstream pts;
    pts << x2 << "," << y2 << " " << x2 - head * std::cos(angle - 0.4) << ","
        << y2 - head * std::sin(angle - 0.4) << " " << x2 - head * std::cos(angle + 0.4) << ","
        << y2 - head * std::sin(angle + 0.4);
    return polygon(pts.str(), stroke, stroke, 1);
}

Svg& Svg::text(double x, double y, const std::string& content, double size,
               const std::string& anchor, const std::string& fill) {
    body_ << "<text x=\"" << x << "\" y=\"" << y << "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\""
          << size << "\" text-anchor=\"" << anchor << "\" fill=\"" << fill << "\">" << escape(content)
          << "</text>\n";
    return *this;
}

std::string Svg::str() const {
    std::ostringstream doc;
    doc << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_ << "\" height=\"" << height_
        << "\" viewBox=\"0 0 " << width_ << " " << height_ << "\">\n"
        << body_.str() << "</svg>\n";
    return doc.str();
}

void Svg::save(const std::filesystem::path& path) const { write_text_file(str(), path); }

}  // namespace motor
