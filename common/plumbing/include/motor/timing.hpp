#pragma once
/// \file timing.hpp
/// \brief How the programs report time: the median of repeated runs, and one line a stage.
/// (The clock itself, Stopwatch, is the course's: stopwatch.hpp.)

#include <string>
#include <vector>

#include "motor/stopwatch.hpp"

namespace motor {

/// Summary of repeated timings.
struct Timing {
    double median_ms = 0;  ///< median
    double min_ms = 0;     ///< fastest
    double max_ms = 0;     ///< slowest
};

/// Median, minimum and maximum of a set of timings (empty input gives zeros).
Timing summarize(std::vector<double> samples_ms);

/// Prints one line "  stage   12.345 ms  (what it made)" to stdout: how a chapter program
/// reports each of its stages.
void report_stage(const std::string& stage, double ms, const std::string& detail = "");

}  // namespace motor
