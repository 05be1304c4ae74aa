#pragma once
/// \file stopwatch.hpp
/// \brief A wall-clock stopwatch: how a frame measures its own stages (render.hpp's StageTimes).

#include <chrono>

namespace motor {

/// Measures elapsed wall-clock time from construction or the last restart().
class Stopwatch {
public:
    Stopwatch() : start_(std::chrono::steady_clock::now()) {}
    /// Milliseconds since construction or the last restart.
    double ms() const {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
            .count();
    }
    /// Starts counting again from now.
    void restart() { start_ = std::chrono::steady_clock::now(); }

private:
    std::chrono::steady_clock::time_point start_;
};

}  // namespace motor
