// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/image_text.h"

#include <cctype>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "trench_finder/mission/output_writers.h"

namespace trench_finder::mission {

static_assert(kFigureFont == cv::FONT_HERSHEY_SIMPLEX, "kFigureFont is the Hershey simplex font");

bool saveImage(const std::string& path, const cv::Mat& image, std::string* error) {
  std::string ext = ".png";
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) {
    ext = path.substr(dot);
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  std::vector<uchar> bytes;
  if (!cv::imencode(ext, image, bytes)) {
    if (error != nullptr)
      *error = "cannot write '" + path + "': OpenCV cannot encode '" + ext + "'";
    return false;
  }
  return writeTextFile(path, std::string(bytes.begin(), bytes.end()), error);
}

std::string asciiText(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u > 0x7e) c = '?';
  }
  return out;
}

int textWidth(const std::string& s, double scale, int thickness) {
  int baseline = 0;
  return cv::getTextSize(asciiText(s), kFigureFont, scale, thickness, &baseline).width;
}

std::string fixedText(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  std::string s = buf;
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace trench_finder::mission
