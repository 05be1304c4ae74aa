#include "motor/vector_path.hpp"

#include <cstdlib>
#include <string>

#include "motor/error.hpp"

namespace motor {

const char* vector_path_name(VectorPath path) {
    switch (path) {
        case VectorPath::best: return "best";
        case VectorPath::sse2: return "sse2";
        case VectorPath::avx2: return "avx2";
        case VectorPath::avx512: return "avx512";
    }
    return "?";
}

bool vector_path_supported(VectorPath path) {
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
    switch (path) {
        case VectorPath::best:
        case VectorPath::sse2: return true;
        case VectorPath::avx2: return __builtin_cpu_supports("avx2");
        case VectorPath::avx512:
            return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                   __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
                   __builtin_cpu_supports("avx2");
    }
    return false;
#else
    // Elsewhere the loops are compiled once, for the target's own vectors, named sse2 here.
    return path == VectorPath::best || path == VectorPath::sse2;
#endif
}

VectorPath widest_vector_path() {
    for (const VectorPath p : {VectorPath::avx512, VectorPath::avx2})
        if (vector_path_supported(p)) return p;
    return VectorPath::sse2;
}

VectorPath choose_vector_path(VectorPath asked) {
    VectorPath path = asked;
    if (asked == VectorPath::best) {
        const char* name = std::getenv("MOTOR_VECTOR_PATH");
        if (!name || !*name) return widest_vector_path();
        const std::string text = name;
        if (text == "best") return widest_vector_path();
        if (text == "sse2") path = VectorPath::sse2;
        else if (text == "avx2") path = VectorPath::avx2;
        else if (text == "avx512") path = VectorPath::avx512;
        else throw Error("", "MOTOR_VECTOR_PATH=" + text + ": not a vector path (best, sse2, avx2 or avx512)");
    }
    if (!vector_path_supported(path))
        throw Error("", std::string("vector path ") + vector_path_name(path) + ": this CPU (or this build) cannot run it; "
                        "the widest it can is " + vector_path_name(widest_vector_path()));
    return path;
}

}  // namespace motor
