#include "motor/memory.hpp"

#include <fstream>
#include <string>

namespace motor {

namespace {

/// A "Name:   N kB" line of /proc/self/status, in bytes; 0 when absent.
std::size_t status_kilobytes(const std::string& name) {
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == name + ":") {
            std::size_t kilobytes = 0;
            status >> kilobytes;
            return kilobytes * 1024;
        }
        status.ignore(1 << 16, '\n');
    }
    return 0;
}

}  // namespace

std::size_t peak_resident_bytes() { return status_kilobytes("VmHWM"); }

std::size_t resident_bytes() { return status_kilobytes("VmRSS"); }

bool reset_peak_resident() {
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5";  // 5: reset the peak resident size to the current one
    clear.flush();
    return static_cast<bool>(clear);
}

std::size_t mesh_bytes(const Mesh& mesh) {
    return mesh.positions.size() * sizeof(mesh.positions[0]) + mesh.normals.size() * sizeof(mesh.normals[0]) +
           mesh.uvs.size() * sizeof(mesh.uvs[0]) + mesh.triangles.size() * sizeof(mesh.triangles[0]);
}

}  // namespace motor
