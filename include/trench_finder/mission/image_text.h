// Copyright 2026 trench_finder developers. Apache-2.0.
//
// What the figure writers (figures.h: maps and tracks; plots.h: line charts)
// share: writing an encoded image through writeTextFile, and the text they
// draw with OpenCV's Hershey simplex font (ASCII only, fixed decimals
// without "-0").
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace trench_finder::mission {

/// The font of every figure.
constexpr int kFigureFont = 0;  // cv::FONT_HERSHEY_SIMPLEX

/// Encodes `image` by the extension of `path` (".png" when there is none) and writes it.
/// False with `*error` (when not null) naming the path when encoding or writing fails.
[[nodiscard]] bool saveImage(const std::string& path, const cv::Mat& image, std::string* error);

/// `s` with every byte outside printable ASCII replaced by '?' (putText draws ASCII only).
[[nodiscard]] std::string asciiText(const std::string& s);

/// Width in pixels of `s` drawn in kFigureFont at `scale` and `thickness`.
[[nodiscard]] int textWidth(const std::string& s, double scale, int thickness);

/// `v` with printf "%.*f" (`decimals` places), "-0.0" written "0.0".
[[nodiscard]] std::string fixedText(double v, int decimals);

}  // namespace trench_finder::mission
