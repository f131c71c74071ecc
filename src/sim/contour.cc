// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/sim/contour.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <unordered_map>

namespace trench_finder::sim {
namespace {

// One oriented marching-squares segment between two crossed grid edges.
struct Segment {
  std::int64_t from_edge = 0;
  std::int64_t to_edge = 0;
};

class Marcher {
 public:
  Marcher(const std::vector<float>& values, int rows, int cols, double cell, double x0, double y0,
          double level)
      : values_(values), rows_(rows), cols_(cols), cell_(cell), x0_(x0), y0_(y0), level_(level) {}

  // Edge ids: 2 * (r * cols + c) is the edge from (r, c) east to (r, c + 1);
  // 2 * (r * cols + c) + 1 the edge from (r, c) south to (r + 1, c).
  [[nodiscard]] std::int64_t horizontal(int r, int c) const {
    return 2 * (static_cast<std::int64_t>(r) * cols_ + c);
  }
  [[nodiscard]] std::int64_t vertical(int r, int c) const { return horizontal(r, c) + 1; }

  [[nodiscard]] double value(int r, int c) const {
    return static_cast<double>(
        values_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols_) +
                static_cast<std::size_t>(c)]);
  }
  [[nodiscard]] core::Point2 centre(int r, int c) const {
    return {x0_ + (static_cast<double>(c) + 0.5) * cell_,
            y0_ + (static_cast<double>(rows_ - r) - 0.5) * cell_};
  }

  // The crossing on an edge, always computed from the edge's canonical end
  // points so that both squares sharing it get the same point, bit for bit.
  [[nodiscard]] core::Point2 crossing(std::int64_t edge) const {
    const std::int64_t cell_index = edge / 2;
    const int r = static_cast<int>(cell_index / cols_);
    const int c = static_cast<int>(cell_index % cols_);
    const int r1 = (edge % 2 == 0) ? r : r + 1;
    const int c1 = (edge % 2 == 0) ? c + 1 : c;
    const double a = value(r, c);
    const double b = value(r1, c1);
    const double t = (level_ - a) / (b - a);  // a and b are on opposite sides: b != a
    const core::Point2 pa = centre(r, c);
    const core::Point2 pb = centre(r1, c1);
    return pa + t * (pb - pa);
  }

  // Segments with the deeper side (value >= level) on their left.
  [[nodiscard]] std::vector<Segment> segments() const {
    std::vector<Segment> out;
    for (int r = 0; r + 1 < rows_; ++r) {
      for (int c = 0; c + 1 < cols_; ++c) {
        // Corners counter-clockwise in the world (x East, y North): SW, SE, NE, NW.
        const std::array<double, 4> v = {value(r + 1, c), value(r + 1, c + 1), value(r, c + 1),
                                         value(r, c)};
        if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]) || std::isnan(v[3])) {
          continue;
        }
        std::array<bool, 4> in{};
        int count = 0;
        for (int k = 0; k < 4; ++k) {
          in[static_cast<std::size_t>(k)] = v[static_cast<std::size_t>(k)] >= level_;
          count += in[static_cast<std::size_t>(k)] ? 1 : 0;
        }
        if (count == 0 || count == 4) continue;
        // Edge k runs from corner k to corner k + 1 (counter-clockwise): south, east, north, west.
        const std::array<std::int64_t, 4> edge = {horizontal(r + 1, c), vertical(r, c + 1),
                                                  horizontal(r, c), vertical(r, c)};
        // exits: in -> out going counter-clockwise; enters: out -> in.
        std::array<int, 4> kind{};  // 0 none, 1 exit, 2 enter
        for (int k = 0; k < 4; ++k) {
          const bool a = in[static_cast<std::size_t>(k)];
          const bool b = in[static_cast<std::size_t>((k + 1) % 4)];
          kind[static_cast<std::size_t>(k)] = (a == b) ? 0 : (a ? 1 : 2);
        }
        // A segment runs from an exit to an enter (deeper side on its left). In a
        // saddle (two of each), the mean of the corners decides: deep centre ->
        // pair each exit with the next enter counter-clockwise (the deep
        // diagonal is connected); shallow centre -> with the previous one.
        const bool saddle = count == 2 && in[0] == in[2];
        const bool centre_in = (v[0] + v[1] + v[2] + v[3]) * 0.25 >= level_;
        const int step = (!saddle || centre_in) ? 1 : 3;
        for (int k = 0; k < 4; ++k) {
          if (kind[static_cast<std::size_t>(k)] != 1) continue;
          int j = (k + step) % 4;
          while (kind[static_cast<std::size_t>(j)] != 2) j = (j + step) % 4;
          out.push_back({edge[static_cast<std::size_t>(k)], edge[static_cast<std::size_t>(j)]});
        }
      }
    }
    return out;
  }

 private:
  const std::vector<float>& values_;
  int rows_;
  int cols_;
  double cell_;
  double x0_;
  double y0_;
  double level_;
};

}  // namespace

std::vector<std::uint8_t> contourCells(const Bathymetry& bathymetry,
                                       const core::GridGeometry& geometry, double level_m,
                                       int samples_per_side) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(std::max(geometry.cellCount(), 0)), 0);
  if (out.empty() || !std::isfinite(level_m)) return out;
  const int n = std::max(samples_per_side, 2);
  const double cell = geometry.cellSize_m();
  const core::Box2& zone = geometry.zone();
  for (int row = 0; row < geometry.rows(); ++row) {
    for (int col = 0; col < geometry.cols(); ++col) {
      const double west = zone.west_m + static_cast<double>(col) * cell;
      const double south = zone.south_m + static_cast<double>(row) * cell;
      bool shallower = false;
      bool deeper = false;
      for (int i = 0; i < n && !(shallower && deeper); ++i) {
        for (int j = 0; j < n; ++j) {
          const core::Point2 p(west + cell * static_cast<double>(i) / static_cast<double>(n - 1),
                               south + cell * static_cast<double>(j) / static_cast<double>(n - 1));
          const double d = bathymetry.depth(p);
          if (std::isnan(d)) continue;
          if (d >= level_m) {
            deeper = true;
          } else {
            shallower = true;
          }
        }
      }
      if (shallower && deeper) out[static_cast<std::size_t>(geometry.index({col, row}))] = 1;
    }
  }
  return out;
}

std::vector<Polyline> contourLines(const std::vector<float>& values, int rows, int cols,
                                   double cell_size_m, double x0_m, double y0_m, double level) {
  std::vector<Polyline> lines;
  if (rows < 2 || cols < 2 || !std::isfinite(level) || !(cell_size_m > 0.0) ||
      values.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols)) {
    return lines;
  }
  const Marcher marcher(values, rows, cols, cell_size_m, x0_m, y0_m, level);
  const std::vector<Segment> segments = marcher.segments();
  if (segments.empty()) return lines;

  // Each crossed edge starts at most one segment and ends at most one.
  std::unordered_map<std::int64_t, int> starting;
  std::unordered_map<std::int64_t, int> ending;
  starting.reserve(segments.size());
  ending.reserve(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    starting.emplace(segments[i].from_edge, static_cast<int>(i));
    ending.emplace(segments[i].to_edge, static_cast<int>(i));
  }
  std::vector<bool> used(segments.size(), false);
  const auto follow = [&](int first) {
    Polyline line;
    line.push_back(marcher.crossing(segments[static_cast<std::size_t>(first)].from_edge));
    int s = first;
    while (s >= 0 && !used[static_cast<std::size_t>(s)]) {
      used[static_cast<std::size_t>(s)] = true;
      const std::int64_t to = segments[static_cast<std::size_t>(s)].to_edge;
      line.push_back(marcher.crossing(to));
      const auto next = starting.find(to);
      s = next == starting.end() ? -1 : next->second;
    }
    return line;
  };
  // Open lines first (they start where no segment ends: a NaN square or the grid edge) ...
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (!used[i] && ending.find(segments[i].from_edge) == ending.end()) {
      lines.push_back(follow(static_cast<int>(i)));
    }
  }
  // ... then closed loops (first == last: the loop returns to its starting edge).
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (!used[i]) lines.push_back(follow(static_cast<int>(i)));
  }
  return lines;
}

std::vector<Polyline> contourLines(const Bathymetry& bathymetry, double level_m) {
  const core::Box2 e = bathymetry.extent();
  return contourLines(bathymetry.data(), bathymetry.rows(), bathymetry.cols(),
                      bathymetry.cellSize_m(), e.west_m, e.south_m, level_m);
}

double totalLength_m(const std::vector<Polyline>& lines) {
  double total = 0.0;
  for (const Polyline& line : lines) {
    for (std::size_t i = 1; i < line.size(); ++i) total += (line[i] - line[i - 1]).norm();
  }
  return total;
}

}  // namespace trench_finder::sim
