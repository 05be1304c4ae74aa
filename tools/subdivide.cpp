// subdivide: 4-to-1 midpoint subdivision of a triangle mesh, for the benchmark's large bunny.
//
//   subdivide --in bunny69k.obj --out bunny1m.obj [--levels 2]
//
// Each level splits every triangle (a, b, c) into four through its edge midpoints:
// (a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca). The midpoint of an edge is made once
// and shared by both triangles on that edge (keyed by the edge's two vertex indices), so no
// crack or T-junction appears and a closed mesh stays closed. Positions move nowhere: the
// surface is the same polyhedron, only with 4^levels times as many triangles. Winding is kept.
// Run by `tools/assets_large.sh` (make assets-large); not a chapter program.

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <unistd.h>

#include <glm/vec3.hpp>

#include "motor/cli.hpp"
#include "motor/error.hpp"
#include "motor/image.hpp"
#include "motor/obj.hpp"
#include "motor/output.hpp"
#include "motor/timing.hpp"

namespace {

/// Positions and index triples: all the subdivision needs (normals and uvs are dropped;
/// the benchmark scene computes its own normals).
struct Soup {
    std::vector<glm::vec3> positions;          ///< vertex positions
    std::vector<std::array<int, 3>> triangles;  ///< indices into positions, CCW from the front
};

/// A key for the undirected edge {a, b}.
std::uint64_t edge_key(int a, int b) {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b));
    const auto hi = static_cast<std::uint64_t>(std::max(a, b));
    return (hi << 32) | lo;
}

/// One level of 4-to-1 midpoint subdivision.
Soup subdivide_once(const Soup& in) {
    Soup out;
    out.positions = in.positions;
    out.positions.reserve(in.positions.size() + in.triangles.size() * 3 / 2 + 16);
    out.triangles.reserve(in.triangles.size() * 4);
    std::unordered_map<std::uint64_t, int> midpoint_of;
    midpoint_of.reserve(in.triangles.size() * 2);
    auto midpoint = [&](int a, int b) {
        const auto [it, fresh] = midpoint_of.try_emplace(edge_key(a, b), 0);
        if (fresh) {
            // Both triangles on the edge get the same index, so this runs once per edge and
            // the rounding of 0.5f*(pa+pb) cannot differ between the two sides.
            it->second = static_cast<int>(out.positions.size());
            out.positions.push_back(0.5f * (in.positions[a] + in.positions[b]));
        }
        return it->second;
    };
    for (const auto& [a, b, c] : in.triangles) {
        const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
        out.triangles.push_back({a, ab, ca});
        out.triangles.push_back({ab, b, bc});
        out.triangles.push_back({ca, bc, c});
        out.triangles.push_back({ab, bc, ca});
    }
    return out;
}

/// What the edges of a mesh look like: closed means every edge is used by exactly two
/// triangles, once in each direction (a closed, consistently oriented surface).
struct EdgeCheck {
    std::size_t edges = 0;     ///< undirected edges
    std::size_t boundary = 0;  ///< edges used by one triangle
    std::size_t other = 0;     ///< edges used by three or more, or twice in the same direction
};

/// Counts the edges of a mesh by how they are used.
EdgeCheck check_edges(const Soup& soup) {
    // Per undirected edge: how often it is used a→b with a<b, and how often b→a.
    std::unordered_map<std::uint64_t, std::pair<int, int>> uses;
    uses.reserve(soup.triangles.size() * 2);
    for (const auto& t : soup.triangles)
        for (int k = 0; k < 3; ++k) {
            const int a = t[k], b = t[(k + 1) % 3];
            auto& u = uses[edge_key(a, b)];
            (a < b ? u.first : u.second) += 1;
        }
    EdgeCheck check;
    check.edges = uses.size();
    for (const auto& entry : uses) {
        const auto& u = entry.second;
        if (u.first + u.second == 1)
            ++check.boundary;
        else if (u.first != 1 || u.second != 1)
            ++check.other;
    }
    return check;
}

/// One line about a mesh: its counts and whether it is closed.
std::string describe(const Soup& soup) {
    const EdgeCheck e = check_edges(soup);
    std::string text = std::to_string(soup.positions.size()) + " vertices, " +
                       std::to_string(soup.triangles.size()) + " triangles, " +
                       std::to_string(e.edges) + " edges";
    if (e.boundary == 0 && e.other == 0) return text + ", closed and consistently oriented";
    return text + ", " + std::to_string(e.boundary) + " boundary edges, " +
           std::to_string(e.other) + " non-manifold or misoriented edges";
}

/// Appends the shortest decimal that reads back as exactly `value` (std::to_chars), so the
/// original vertices keep their text ("0.296502") and every midpoint survives bit for bit.
void append_number(std::string& line, float value) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);
    line += ' ';
    line.append(text, result.ptr);
}

/// The mesh as v/f lines, written by write_text_file (image.hpp): under a temporary name of
/// its own, then renamed, so a stopped run leaves no half-written mesh behind, and only over a
/// regular file (as root, --out /dev/full replaced the device with a regular file).
void write_obj(const Soup& soup, const std::filesystem::path& path, const std::string& header) {
    std::string text = header;
    text.reserve(header.size() + soup.positions.size() * 36 + soup.triangles.size() * 24);
    for (const glm::vec3& p : soup.positions) {
        text += 'v';
        append_number(text, p.x);
        append_number(text, p.y);
        append_number(text, p.z);
        text += '\n';
    }
    for (const auto& [a, b, c] : soup.triangles) {
        text += 'f';
        for (const int index : {a, b, c}) text.append(1, ' ').append(std::to_string(index + 1));
        text += '\n';
    }
    motor::write_text_file(text, path);
}

/// The count of levels done and the time the rest should take: each level makes four times
/// the triangles of the one before and takes about four times as long, and the final check of
/// the edges and the writing take about five times the last level (measured: 0.7 s for the
/// level that makes 940,544 triangles, then 2.5 s and 1.0 s). On a terminal one line, redrawn
/// in place; otherwise a line a level.
void report_level(int done, int levels, double level_ms, std::size_t triangles) {
    static const bool terminal = isatty(fileno(stdout)) != 0;
    double left_ms = 0.0, last_ms = level_ms;
    for (int k = done; k < levels; ++k) left_ms += (last_ms *= 4.0);
    left_ms += 5.0 * last_ms;
    std::printf("%s  level %d/%d: %zu triangles in %.0f ms, ~%.1f s left (the levels, the check, the writing)%s",
                terminal ? "\r\033[K" : "", done, levels, triangles, level_ms, left_ms / 1000.0,
                terminal && done < levels ? "" : "\n");
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    return motor::run_program("subdivide", "4-to-1 midpoint subdivision of a triangle mesh (make assets-large).",
                              argc, argv, [](motor::Options& options) {
        const std::string& in_path = options.text("in", "FILE.obj", "", "the mesh to subdivide (required)");
        const std::string& out_path = options.text("out", "FILE.obj", "", "the OBJ file written (required)");
        const int& levels = options.integer("levels", 2, 0, 4, "levels of subdivision, each 4 times the triangles");
        options.parse();
        if (in_path.empty() || out_path.empty())
            throw motor::Error("", "usage: subdivide --in FILE.obj --out FILE.obj [--levels N]");
        // Before the mesh is read: --out X naming --in X overwrote the input.
        motor::refuse_overwriting_inputs(out_path, {{in_path, "--in"}});

        motor::Stopwatch clock;
        const motor::Mesh mesh = motor::load_obj(in_path);
        Soup soup;
        soup.positions = mesh.positions;
        soup.triangles.reserve(mesh.triangles.size());
        for (const motor::Triangle& t : mesh.triangles)
            soup.triangles.push_back(
                {t.corners[0].position, t.corners[1].position, t.corners[2].position});
        motor::report_stage("load", clock.ms(), in_path + ": " + describe(soup));

        clock.restart();
        for (int level = 1; level <= levels; ++level) {
            motor::Stopwatch level_clock;
            soup = subdivide_once(soup);
            report_level(level, levels, level_clock.ms(), soup.triangles.size());
        }
        motor::report_stage("subdivide", clock.ms(),
                            std::to_string(levels) + " levels: " + describe(soup));

        clock.restart();
        const std::string header =
            "# " + std::filesystem::path(out_path).filename().string() + ": " +
            std::filesystem::path(in_path).filename().string() + " after " +
            std::to_string(levels) +
            " levels of 4-to-1 midpoint subdivision (tools/subdivide.cpp); shared edge "
            "midpoints; each coordinate is the shortest decimal that reads back as the same float\n";
        write_obj(soup, out_path, header);
        motor::report_stage("write", clock.ms(), out_path);
    });
}
