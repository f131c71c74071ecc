// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/report.h"

#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <utility>

#include "trench_finder/mission/output_writers.h"

namespace trench_finder::mission {
namespace {

constexpr double kSecondsPerMinute = 60.0;

std::string number(double v) {
  if (!std::isfinite(v)) return "n/a";
  return jsonNumber(v);  // "%.6g", "-0" normalised
}

std::string percent(double fraction) {
  if (!std::isfinite(fraction)) return "";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f %%", 100.0 * fraction);
  return buf;
}

// "18000 s (5 h 00 min)".
std::string duration(double s) {
  if (!std::isfinite(s)) return "n/a";
  std::string out = number(s) + " s";
  if (s >= kSecondsPerMinute) {
    const std::int64_t total_min = std::lround(s / kSecondsPerMinute);
    char buf[48];
    std::snprintf(buf, sizeof(buf), " (%" PRId64 " h %02" PRId64 " min)", total_min / 60,
                  total_min % 60);
    out += buf;
  }
  return out;
}

// Text inside a Markdown table cell: pipes escaped, line breaks folded.
std::string cell(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

// Image alt text / caption: Markdown punctuation escaped, line breaks folded.
std::string altText(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '[' || c == ']' || c == '\\' || c == '*' || c == '_') out += '\\';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out;
}

// A link target: spaces, parentheses and angle brackets percent-encoded.
std::string linkTarget(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case ' ':
        out += "%20";
        break;
      case '(':
        out += "%28";
        break;
      case ')':
        out += "%29";
        break;
      case '<':
        out += "%3C";
        break;
      case '>':
        out += "%3E";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// The figure's path as seen from the report's folder (see ReportFigure::file).
std::string relativeLink(const std::string& report_path, const std::string& file) {
  namespace fs = std::filesystem;
  try {
    const fs::path f(file);
    if (!f.is_absolute()) return f.generic_string();
    const fs::path report_dir = fs::absolute(fs::path(report_path)).parent_path();
    const fs::path rel = f.lexically_normal().lexically_relative(report_dir.lexically_normal());
    return rel.empty() ? f.generic_string() : rel.generic_string();
  } catch (const std::exception&) {
    return file;  // fs::absolute may fail without a current directory: link as given
  }
}

std::string fileName(const std::string& file) {
  const auto slash = file.find_last_of('/');
  return slash == std::string::npos ? file : file.substr(slash + 1);
}

bool isFraction(const std::string& key) {
  return key == "contour_coverage" || key == "feature_precision" || key == "time_on_target";
}

std::string metricValue(const MetricEntry& e) {
  const Json& v = e.value;
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
  if (v.is_string()) return cell(v.get<std::string>());
  const double x = v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
  if ((e.key == "time_to_first_detection_s" || e.key == "time_to_90pct_s" ||
       e.key == "tracking_rate_cells_per_h") &&
      x < 0.0) {
    return "never (-1)";
  }
  std::string text = number(x);
  if (std::isfinite(x) && !e.unit.empty()) text += " " + e.unit;
  if (isFraction(e.key) && std::isfinite(x)) text += " (" + percent(x) + ")";
  return text;
}

}  // namespace

std::string reportMarkdown(const std::string& report_path, const ReportInput& run) {
  const Metrics& metrics = run.metrics;
  std::string md;
  const std::string name = run.mission_name.empty() ? "unnamed mission" : run.mission_name;
  md += "# trench_finder mission report: " + name + "\n\n";
  if (!run.description.empty()) md += run.description + "\n\n";

  md += "## What was run\n\n";
  md += "- **Mission:** " + name + "\n";
  if (!run.mission_file.empty()) md += "- **Mission file:** `" + run.mission_file + "`\n";
  md += "- **World:** " + (run.world.empty() ? std::string("not stated") : run.world) + "\n";
  md += "- **Seed:** " + (run.seed ? std::to_string(*run.seed) : std::string("not stated")) + "\n";
  md +=
      "- **Duration:** " +
      (std::isfinite(run.duration_s) ? duration(run.duration_s) + " commanded, " : std::string()) +
      duration(metrics.sim_time_s) + " simulated\n";
  md += "- **Wall time:** " + duration(metrics.wall_time_s) + " (real-time factor " +
        number(metrics.real_time_factor) + ")\n";
  if (!run.build_version.empty()) md += "- **Build:** `" + run.build_version + "`\n";
  for (const std::string& line : run.extra_lines) md += "- " + line + "\n";
  md += "\n";
  if (!run.inputs.empty()) {
    md += "Input files (the SHA-256 of each as it was read, as `sha256sum` prints it):\n\n";
    md += "| role | file | SHA-256 |\n";
    md += "|---|---|---|\n";
    for (const InputFile& f : run.inputs) {
      md += "| " + cell(f.role) + " | `" + f.path + "` | " +
            (f.sha256.empty() ? "unreadable: " + cell(f.error) : "`" + f.sha256 + "`") + " |\n";
    }
    md += "\n";
  }

  md += "## Metrics\n\n";
  md += "| key | value | meaning |\n";
  md += "|---|---|---|\n";
  for (const MetricEntry& e : metricEntries(metrics)) {
    md += "| `" + e.key + "` | " + metricValue(e) + " | " + cell(e.meaning) + " |\n";
  }
  md += "\nThe same values are in metrics.json (`coverage_over_time` below).\n\n";

  md += "## Coverage over time\n\n";
  if (metrics.coverage_over_time.empty()) {
    md += "_No coverage samples were recorded._\n\n";
  } else {
    md += "| t [h] | contour_coverage |\n";
    md += "|---|---|\n";
    for (const CoverageAt& c : metrics.coverage_over_time) {
      md += "| " + number(c.t_h) + " | " + number(c.contour_coverage);
      if (std::isfinite(c.contour_coverage)) md += " (" + percent(c.contour_coverage) + ")";
      md += " |\n";
    }
    md += "\n";
  }

  md += "## Figures\n\n";
  if (run.figures.empty()) md += "_No figures._\n\n";
  int n = 0;
  for (const ReportFigure& f : run.figures) {
    ++n;
    const std::string caption = f.caption.empty() ? fileName(f.file) : f.caption;
    md += "![" + altText(caption) + "](" + linkTarget(relativeLink(report_path, f.file)) + ")\n\n";
    md += "*Figure " + std::to_string(n) + ": " + altText(caption) + "*\n\n";
  }
  return md;
}

bool writeReport(const std::string& path, const ReportInput& input, std::string* error) {
  try {
    return writeTextFile(path, reportMarkdown(path, input), error);
  } catch (const std::exception& e) {  // allocation failure
    if (error != nullptr) *error = "cannot write '" + path + "': " + e.what();
    return false;
  }
}

}  // namespace trench_finder::mission
