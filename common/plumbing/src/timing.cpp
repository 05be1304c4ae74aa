#include "motor/timing.hpp"

#include <algorithm>
#include <cstdio>

namespace motor {

Timing summarize(std::vector<double> samples) {
    if (samples.empty()) return {};
    std::sort(samples.begin(), samples.end());
    const std::size_t n = samples.size();
    const double median = n % 2 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
    return {median, samples.front(), samples.back()};
}

void report_stage(const std::string& stage, double ms, const std::string& detail) {
    std::printf("  %-22s %10.3f ms  %s\n", stage.c_str(), ms, detail.c_str());
    std::fflush(stdout);
}

}  // namespace motor
