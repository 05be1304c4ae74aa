#pragma once
/// \file vector_path.hpp
/// \brief Which vector instructions the fast renderer's loops use: chosen when a frame
/// starts, from what the CPU has, or forced (FastOptions::vector_path, or the environment
/// variable MOTOR_VECTOR_PATH = sse2, avx2 or avx512). Every path draws the same image, bit
/// for bit: the loops compute the same IEEE operations in the same order, only on more
/// pixels at once, and no multiply-add is fused (-ffp-contract=off).

namespace motor {

/// A set of vector instructions the fast renderer's loops are compiled for.
enum class VectorPath {
    best,    ///< the widest this CPU has (or MOTOR_VECTOR_PATH's, when it is set)
    sse2,    ///< 4 floats at a time: every x86-64 CPU (and the one path elsewhere)
    avx2,    ///< 8 floats at a time
    avx512,  ///< 16 floats at a time (AVX-512 F, VL, BW and DQ)
};

/// "best", "sse2", "avx2" or "avx512".
const char* vector_path_name(VectorPath path);

/// True when this build carries `path` and this CPU can run it (best: always).
bool vector_path_supported(VectorPath path);

/// The widest path this CPU can run.
VectorPath widest_vector_path();

/// The path a frame takes when `asked` is asked for: `asked` itself, or for best the
/// environment's MOTOR_VECTOR_PATH when it is set, else widest_vector_path(). Throws
/// motor::Error (one line) for an unknown name or a path this CPU cannot run.
VectorPath choose_vector_path(VectorPath asked);

}  // namespace motor
