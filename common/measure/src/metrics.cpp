#include "motor/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "motor/error.hpp"

namespace motor {

namespace {

double luma(Rgb8 p) { return 0.299 * p.r + 0.587 * p.g + 0.114 * p.b; }

/// Mean SSIM of the luma of two images (Wang et al. 2004: 11×11 Gaussian window,
/// σ = 1.5, K1 = 0.01, K2 = 0.03, L = 255), over the windows that fit inside the image.
double mean_ssim(const Image& a, const Image& b) {
    constexpr int radius = 5;
    if (a.width < 2 * radius + 1 || a.height < 2 * radius + 1) return 1.0;
    double kernel[2 * radius + 1];
    double total = 0;
    for (int i = -radius; i <= radius; ++i) total += kernel[i + radius] = std::exp(-i * i / (2 * 1.5 * 1.5));
    for (double& k : kernel) k /= total;
    const int w = a.width, h = a.height;
    // Separable filtering of x, y, x², y², xy: rows first, then columns.
    std::vector<double> la(static_cast<std::size_t>(w) * h), lb(la.size());
    for (std::size_t i = 0; i < la.size(); ++i) {
        la[i] = luma(a.pixels[i]);
        lb[i] = luma(b.pixels[i]);
    }
    auto blur = [&](auto value) {
        std::vector<double> rows(la.size()), out(la.size());
        for (int y = 0; y < h; ++y)
            for (int x = radius; x < w - radius; ++x) {
                double s = 0;
                for (int k = -radius; k <= radius; ++k) s += kernel[k + radius] * value(static_cast<std::size_t>(y) * w + x + k);
                rows[static_cast<std::size_t>(y) * w + x] = s;
            }
        for (int y = radius; y < h - radius; ++y)
            for (int x = radius; x < w - radius; ++x) {
                double s = 0;
                for (int k = -radius; k <= radius; ++k) s += kernel[k + radius] * rows[static_cast<std::size_t>(y + k) * w + x];
                out[static_cast<std::size_t>(y) * w + x] = s;
            }
        return out;
    };
    const auto mu_a = blur([&](std::size_t i) { return la[i]; });
    const auto mu_b = blur([&](std::size_t i) { return lb[i]; });
    const auto aa = blur([&](std::size_t i) { return la[i] * la[i]; });
    const auto bb = blur([&](std::size_t i) { return lb[i] * lb[i]; });
    const auto ab = blur([&](std::size_t i) { return la[i] * lb[i]; });
    const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
    double sum = 0;
    long long n = 0;
    for (int y = radius; y < h - radius; ++y)
        for (int x = radius; x < w - radius; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            const double va = aa[i] - mu_a[i] * mu_a[i], vb = bb[i] - mu_b[i] * mu_b[i];
            const double cov = ab[i] - mu_a[i] * mu_b[i];
            sum += ((2 * mu_a[i] * mu_b[i] + c1) * (2 * cov + c2)) /
                   ((mu_a[i] * mu_a[i] + mu_b[i] * mu_b[i] + c1) * (va + vb + c2));
            ++n;
        }
    return sum / static_cast<double>(n);
}

}  // namespace

ImageError compare_images(const Image& image, const Image& reference, Rgb8 background) {
    if (image.width != reference.width || image.height != reference.height)
        throw Error("", "cannot compare a " + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + " image with a " +
                            std::to_string(reference.width) + "x" +
                            std::to_string(reference.height) + " one");
    ImageError e;
    double squares = 0;
    long long differing = 0;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const Rgb8 p = image.pixels[i], q = reference.pixels[i];
        const int d[3] = {std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)};
        const int worst = std::max({d[0], d[1], d[2]});
        e.max_abs = std::max(e.max_abs, worst);
        for (int c : d) squares += static_cast<double>(c) * c;
        differing += worst > 1;
        e.coverage_mismatch += (p == background) != (q == background);
    }
    const double n = static_cast<double>(image.pixels.size());
    e.rmse = n > 0 ? std::sqrt(squares / (3 * n)) : 0;
    e.psnr = e.rmse > 0 ? 20 * std::log10(255 / e.rmse) : std::numeric_limits<double>::infinity();
    e.pct_diff = n > 0 ? 100.0 * static_cast<double>(differing) / n : 0;
    e.ssim = mean_ssim(image, reference);
    return e;
}

Image difference_image(const Image& a, const Image& b) {
    Image diff(a.width, a.height);
    for (std::size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i) {
        auto amplify = [](int x, int y) {
            return static_cast<std::uint8_t>(std::min(255, 8 * std::abs(x - y)));
        };
        diff.pixels[i] = {amplify(a.pixels[i].r, b.pixels[i].r), amplify(a.pixels[i].g, b.pixels[i].g),
                          amplify(a.pixels[i].b, b.pixels[i].b)};
    }
    return diff;
}

}  // namespace motor
