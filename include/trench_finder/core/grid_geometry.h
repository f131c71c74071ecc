// Copyright 2026 trench_finder developers. Apache-2.0.
//
// A regular grid of square cells laid over the search zone.
// Column 0 is the west edge, row 0 the south edge (core frame, geometry.h).
// Real-time safe: all queries are allocation-free and noexcept.
#pragma once

#include <cstdint>

#include "trench_finder/core/geometry.h"

namespace trench_finder::core {

/// A cell address. Valid cells have 0 <= col < cols and 0 <= row < rows.
struct Cell {
  int col = 0;
  int row = 0;
  bool operator==(const Cell& o) const { return col == o.col && row == o.row; }
  bool operator!=(const Cell& o) const { return !(*this == o); }
};

class GridGeometry {
 public:
  GridGeometry() = default;
  /// Covers `zone` with ceil(width / cell) x ceil(height / cell) cells (with a
  /// 1e-6 cell slack, so 1800 m / 10 m gives exactly 180 columns); the last
  /// column/row may extend past the east/north edge. Preconditions (checked
  /// by validate.h): zone valid, 0 < cell_size_m <= zone extent. A non-finite
  /// or inverted zone or a non-positive cell gives an empty grid (0 x 0 cells)
  /// on which cellAt() always fails; cells per axis are capped at 46340.
  GridGeometry(const Box2& zone, double cell_size_m) noexcept;

  [[nodiscard]] int cols() const noexcept { return cols_; }
  [[nodiscard]] int rows() const noexcept { return rows_; }
  [[nodiscard]] int cellCount() const noexcept { return cols_ * rows_; }
  [[nodiscard]] double cellSize_m() const noexcept { return cell_size_m_; }
  [[nodiscard]] const Box2& zone() const noexcept { return zone_; }

  /// The cell containing `p`; false (and `out` untouched) when `p` is off the grid or not finite.
  /// The grid spans [west, max(east, west + cols * cell)] x [south, max(north, south + rows *
  /// cell)], edges included: a point on the east/north edge belongs to the last column/row.
  [[nodiscard]] bool cellAt(const Point2& p, Cell* out) const noexcept;
  [[nodiscard]] bool contains(const Cell& c) const noexcept {
    return c.col >= 0 && c.row >= 0 && c.col < cols_ && c.row < rows_;
  }
  [[nodiscard]] Point2 cellCentre(const Cell& c) const noexcept;
  [[nodiscard]] int index(const Cell& c) const noexcept { return c.row * cols_ + c.col; }
  /// Inverse of index(); {0, 0} on an empty grid.
  [[nodiscard]] Cell cellOf(int index) const noexcept {
    return cols_ > 0 ? Cell{index % cols_, index / cols_} : Cell{};
  }

 private:
  Box2 zone_{};
  double cell_size_m_ = 1.0;
  int cols_ = 0;
  int rows_ = 0;
};

}  // namespace trench_finder::core
