// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/scratch_dir.h"
#include "trench_finder/mission/output_writers.h"

namespace trench_finder::mission {
namespace {

const std::string kScratchRoot = test::scratchRoot("tf_report_");
[[maybe_unused]] ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new test::ScratchCleanup(kScratchRoot));
std::string scratchDir() { return test::scratchDirIn(kScratchRoot); }

using test::readFile;

bool has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

Metrics sampleMetrics() {
  Metrics m;
  m.contour_coverage = 0.8125;
  m.feature_precision = 0.97;
  m.time_on_target = 0.41;
  m.path_length_m = 24512.345;
  m.revisit_ratio = 1.75;
  m.time_to_first_detection_s = 312.5;
  m.nav_error_final_m = 351.25;
  m.nav_error_max_m = 362.5;
  m.grounded = false;
  m.sim_time_s = 30000.0;
  m.wall_time_s = 12.5;
  m.real_time_factor = 2400.0;
  m.contour_cells = 160;
  m.contour_cells_mapped = 130;
  m.feature_cells = 141;
  m.visited_cells = 2088;
  m.contour_length_m = 1687.5;
  m.coverage_over_time = {{0.5, 0.1}, {1.0, 0.25}};
  return m;
}

ReportInput sampleRun(std::vector<ReportFigure> figures = {}) {
  ReportInput run;
  run.mission_name = "mission_3";
  run.mission_file = "config/missions/mission_3.yaml";
  run.description = "Mission 3 of the paper: dead reckoning with biases and a current.";
  run.world = "charles_basin (synthetic)";
  run.seed = 42;
  run.duration_s = 30000.0;
  run.extra_lines = {"**Current:** 0.004 m/s N, 0.011 m/s E", "**Heading bias:** -1.1 deg"};
  run.metrics = sampleMetrics();
  run.figures = std::move(figures);
  return run;
}

TEST(ReportMarkdown, GivenMetricsWhenRenderedThenEveryMetricKeyInTheTable) {
  const std::string md = reportMarkdown("/out/report.md", sampleRun());
  for (const MetricEntry& e : metricEntries(sampleMetrics())) {
    EXPECT_TRUE(has(md, "| `" + e.key + "` | ")) << e.key;
  }
  EXPECT_TRUE(has(md, "| key | value | meaning |"));
  EXPECT_TRUE(has(md, "| `path_length_m` | 24512.3 m | "));
  EXPECT_TRUE(has(md, "| `contour_coverage` | 0.8125 (81.2 %) | "));
  EXPECT_TRUE(has(md, "| `grounded` | false | "));
  EXPECT_TRUE(has(md, "| `contour_cells` | 160 | "));
  EXPECT_TRUE(has(md, "| `time_to_first_detection_s` | 312.5 s | "));
}

TEST(ReportMarkdown, GivenRunWhenRenderedThenTitleAndWhatWasRun) {
  const std::string md = reportMarkdown("/out/report.md", sampleRun());
  EXPECT_EQ(md.rfind("# trench_finder mission report: mission_3\n", 0), 0u) << md;
  EXPECT_TRUE(has(md, "Mission 3 of the paper"));
  EXPECT_TRUE(has(md, "- **Mission:** mission_3"));
  EXPECT_TRUE(has(md, "- **Mission file:** `config/missions/mission_3.yaml`"));
  EXPECT_TRUE(has(md, "- **World:** charles_basin (synthetic)"));
  EXPECT_TRUE(has(md, "- **Seed:** 42"));
  EXPECT_TRUE(has(md,
                  "- **Duration:** 30000 s (8 h 20 min) commanded, 30000 s (8 h 20 min) "
                  "simulated"))
      << md;
  EXPECT_TRUE(has(md, "- **Wall time:** 12.5 s (real-time factor 2400)"));
  EXPECT_TRUE(has(md, "- **Current:** 0.004 m/s N, 0.011 m/s E\n- **Heading bias:** -1.1 deg\n"));
}

TEST(ReportMarkdown, GivenUnstatedRunFieldsWhenRenderedThenSaidSo) {
  ReportInput run;
  run.metrics.wall_time_s = std::numeric_limits<double>::quiet_NaN();
  run.metrics.time_to_first_detection_s = -1.0;
  const std::string md = reportMarkdown("report.md", run);
  EXPECT_TRUE(has(md, "# trench_finder mission report: unnamed mission"));
  EXPECT_TRUE(has(md, "- **World:** not stated"));
  EXPECT_FALSE(has(md, "Mission file"));
  EXPECT_TRUE(has(md, "- **Seed:** not stated"));
  EXPECT_TRUE(has(md, "- **Wall time:** n/a"));
  EXPECT_TRUE(has(md, "| `time_to_first_detection_s` | never (-1) | "));
  EXPECT_TRUE(has(md, "| `time_to_90pct_s` | never (-1) | "));
  EXPECT_TRUE(has(md, "| `tracking_rate_cells_per_h` | never (-1) | "));
  EXPECT_TRUE(has(md, "_No coverage samples were recorded._"));
  EXPECT_TRUE(has(md, "_No figures._"));
}

TEST(ReportMarkdown, GivenCoverageSamplesWhenRenderedThenCoverageTable) {
  const std::string md = reportMarkdown("/out/report.md", sampleRun());
  EXPECT_TRUE(has(md,
                  "## Coverage over time\n\n| t [h] | contour_coverage |\n|---|---|\n"
                  "| 0.5 | 0.1 (10.0 %) |\n| 1 | 0.25 (25.0 %) |\n"))
      << md;
}

TEST(ReportMarkdown, GivenFiguresWhenRenderedThenRelativeImageLinksWithCaptions) {
  const std::vector<ReportFigure> figures = {
      {"track.png", "Vehicle path (cf. Fig. 25)"},
      {"/out/m3/maps/overlay.png", "Feature map over the visitation map (cf. Fig. 18)"},
      {"/elsewhere/contour.png", ""},
      {"my figure (1).png", "Caption with [brackets] and *stars*"},
  };
  const std::string md = reportMarkdown("/out/m3/report.md", sampleRun(figures));
  EXPECT_TRUE(has(md,
                  "![Vehicle path (cf. Fig. 25)](track.png)\n\n*Figure 1: Vehicle path (cf. "
                  "Fig. 25)*"))
      << md;
  EXPECT_TRUE(has(md, "](maps/overlay.png)")) << "absolute path under the report's folder";
  EXPECT_TRUE(has(md, "![contour.png](../../elsewhere/contour.png)")) << md;
  EXPECT_TRUE(has(md, "](my%20figure%20%281%29.png)")) << md;
  EXPECT_TRUE(has(md, "![Caption with \\[brackets\\] and \\*stars\\*]")) << md;
  EXPECT_TRUE(has(md, "*Figure 4: "));
  EXPECT_FALSE(has(md, "_No figures._"));
}

TEST(WriteReport, GivenFolderWhenWrittenThenFileHasEveryKeyAndFigureLink) {
  const std::string dir = scratchDir();
  const std::string path = dir + "/report.md";
  const std::vector<ReportFigure> figures = {{dir + "/track.png", "Track"},
                                             {"overlay.png", "Overlay"}};
  std::string error;
  ASSERT_TRUE(writeReport(path, sampleRun(figures), &error)) << error;
  const std::string md = readFile(path);
  EXPECT_EQ(md, reportMarkdown(path, sampleRun(figures)));
  for (const MetricEntry& e : metricEntries(sampleMetrics())) {
    EXPECT_TRUE(has(md, "`" + e.key + "`")) << e.key;
  }
  EXPECT_TRUE(has(md, "](track.png)")) << md;
  EXPECT_TRUE(has(md, "](overlay.png)")) << md;
}

TEST(WriteReport, GivenMissingFolderWhenWrittenThenErrorNamesPath) {
  const std::string path = scratchDir() + "/missing/report.md";
  std::string error;
  EXPECT_FALSE(writeReport(path, sampleRun(), &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
}

}  // namespace
}  // namespace trench_finder::mission
