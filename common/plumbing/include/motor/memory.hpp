#pragma once
/// \file memory.hpp
/// \brief How much memory the process holds: peak resident size, for the benchmark's
/// memory budget (issue: peak ≤ 4× the mesh's vertex and index data plus framebuffers).

#include <cstddef>

#include "motor/mesh.hpp"

namespace motor {

/// The most memory the process has held resident since it started (or since the last
/// reset_peak_resident()), in bytes; 0 where the system does not say (Linux: VmHWM).
std::size_t peak_resident_bytes();

/// The memory the process holds resident now, in bytes (Linux: VmRSS); 0 where unknown.
std::size_t resident_bytes();

/// Starts peak_resident_bytes() again from the present size (Linux ≥ 4.0: /proc/self/clear_refs),
/// so that a phase — the frames after loading — can be measured alone. False where it cannot.
bool reset_peak_resident();

/// The bytes of a mesh's vertex and index data: positions, normals, uvs and triangles.
std::size_t mesh_bytes(const Mesh& mesh);

}  // namespace motor
