// Copyright 2026 trench_finder developers. Apache-2.0.
//
// report.md of a headless mission: a title, what was run (mission, world,
// seed, duration), the metrics table (key, value, meaning; the keys of
// metrics.json, see output_writers.h metricEntries()), the coverage over
// time and the figures as Markdown images with captions and relative links.
// Deterministic text (numbers "%.6g"). Not real-time code; never throws.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "trench_finder/mission/metrics.h"
#include "trench_finder/mission/provenance.h"

namespace trench_finder::mission {

struct ReportFigure {
  /// The image. A relative path (usually a bare file name next to report.md) is taken as
  /// relative to the report's folder and linked as is; an absolute path is linked relative
  /// to the report's folder (e.g. "/out/m1/track.png" from "/out/m1/report.md" -> "track.png").
  std::string file;
  std::string caption;  ///< "" -> the file name
};

/// Everything the report shows.
struct ReportInput {
  std::string mission_name;           ///< the title
  std::string description;            ///< a paragraph under the title ("" -> none)
  std::string mission_file;           ///< the mission's config file ("" -> not stated)
  std::string world;                  ///< bathymetry name or file ("" -> not stated)
  std::optional<std::uint64_t> seed;  ///< random seed of the run
  double duration_s = std::numeric_limits<double>::quiet_NaN();  ///< commanded; NaN: not stated
  std::vector<std::string> extra_lines;  ///< more "what was run" bullets (Markdown), in order
  std::string build_version;             ///< buildVersion() ("" -> not stated)
  std::vector<InputFile> inputs;         ///< every input file (a table: role, path, SHA-256)
  Metrics metrics;
  std::vector<ReportFigure> figures;  ///< in order, numbered "Figure 1", "Figure 2", ...
};

/// The report's Markdown. `report_path` only serves to make absolute figure paths relative.
[[nodiscard]] std::string reportMarkdown(const std::string& report_path, const ReportInput& input);

/// Writes reportMarkdown() to `path`. False with `*error` naming the path when it cannot be
/// written (e.g. a missing folder).
[[nodiscard]] bool writeReport(const std::string& path, const ReportInput& input,
                               std::string* error);

}  // namespace trench_finder::mission
