#pragma once
/// \file metrics.hpp
/// \brief How far one image is from another: the numbers tests, benchmarks and grading use.

#include "motor/image.hpp"

namespace motor {

/// The error of an image against a reference of the same size, on 8-bit RGB.
struct ImageError {
    int max_abs = 0;               ///< largest channel difference, 0…255
    double rmse = 0;               ///< root mean square channel difference, in 8-bit units
    double psnr = 0;               ///< 20·log10(255 / rmse) dB; +∞ for identical images
    double pct_diff = 0;           ///< % of pixels where some channel differs by more than 1
    long long coverage_mismatch = 0;  ///< pixels one image covers and the other does not
    double ssim = 1;               ///< mean structural similarity on luma (11×11 Gaussian, σ = 1.5)
};

/// Compares `image` with `reference`. A pixel counts as covered when it differs from
/// `background`. Both images must have the same size (throws motor::Error otherwise).
ImageError compare_images(const Image& image, const Image& reference, Rgb8 background = {});

/// An image showing where two images differ: black where equal, brighter where the
/// difference is larger (×8, so a difference of 32 is full white).
Image difference_image(const Image& a, const Image& b);

}  // namespace motor
