// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/mission/results_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include "trench_finder/mission/output_writers.h"
#include "trench_finder/mission/plots.h"

namespace trench_finder::mission {
namespace {

namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kFewRuns = 10;  // below this a verdict is marked "few runs"
const std::vector<double> kCoverageTimes_h = {1.0, 2.0, 5.0, 10.0};
const std::vector<double> kAfterDetection_h = {1.0, 2.0, 5.0, 8.0};
const std::vector<double> kLevels = {0.5, 0.8, 0.9};
// Start distance bins [m] of the search table.
const std::vector<double> kDistanceEdges_m = {0.0, 100.0, 250.0, 500.0, 1000.0, kInf};

// Paper statements (Bennett & Leonard 2000), quoted.
constexpr const char* kQuoteReactive =
    "\"The problem with this approach was that it experienced difficulty in re-acquiring the "
    "feature once it lost track of it. Approximately half of the simulated missions performed "
    "with the behavior ended unsuccessfully in this way.\" (Sec. V, reactive system, Figs. 5-7)";
constexpr const char* kQuoteSclc =
    "\"the vehicle did much better in not losing a feature once it found it, but the actual "
    "trajectory that resulted was inefficient. The vehicle was prone to repeatedly revisit "
    "positions of the feature that were previously mapped.\" (Sec. V, SCLC, Figs. 8-9)";
constexpr const char* kQuoteTf =
    "\"In this mission, the vehicle can be seen to locate and map the entire main trench.\" "
    "(Sec. VI, Mission 1, Fig. 14); \"Efforts to perform this task using 'traditional' "
    "behaviors (without mapping and prediction) were unsuccessful\" (Sec. VII)";
constexpr const char* kQuoteM3 =
    "\"Note that while the dead-reckoner navigation error continued to increase, the "
    "trench_finder behavior continued to successfully map the feature.\" (Sec. VI, Mission 3, "
    "Fig. 26; one run with a -1.1 deg heading bias, -0.05 m/s speed bias and a 0.11 m/s "
    "current)";
constexpr const char* kQuoteParams =
    "\"Additional simulations which illustrate different cost function weightings, cell "
    "sizes, and variation of other parameters are contained in [8].\" (Sec. VI)";
constexpr const char* kQuoteBattery =
    "\"The duration of the missions was restricted to 5 h to simulate a limited battery "
    "life.\" (Sec. VI)";

void setError(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
}

// ---------------------------------------------------------------------------
// Text.
// ---------------------------------------------------------------------------

std::string fmt(double v, int decimals) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "never" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  std::string s = buf;
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string percent(double f) { return std::isfinite(f) ? fmt(100.0 * f, 0) + "%" : "n/a"; }

std::string rateText(const Rate& r) {
  if (r.total == 0) return "n/a (0 runs)";
  return percent(r.value()) + " (" + std::to_string(r.successes) + "/" + std::to_string(r.total) +
         ")";
}

// "median [Q1, Q3]" scaled by `scale`; " (n=K)" when K differs from `expected_n` (>= 0).
std::string quartText(const Quartiles& q, int decimals, double scale = 1.0, int expected_n = -1) {
  if (q.n == 0) return "n/a";
  std::string s = fmt(q.median * scale, decimals) + " [" + fmt(q.q1 * scale, decimals) + ", " +
                  fmt(q.q3 * scale, decimals) + "]";
  if (expected_n >= 0 && q.n != expected_n) s += " (n=" + std::to_string(q.n) + ")";
  return s;
}

std::string timeText(const TimeToStats& t) {
  if (t.runs == 0) return "n/a";
  if (t.reached == 0) return "never; 0/" + std::to_string(t.runs) + " reached";
  return quartText(t.quartiles_s, 1, 1.0 / 3600.0) + " h; " + std::to_string(t.reached) + "/" +
         std::to_string(t.runs) + " reached";
}

std::string hours(double h) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", h);
  return std::string(buf) + " h";
}

std::string code(const std::string& s) { return "`" + s + "`"; }

std::string behaviorTitle(const std::string& b) {
  if (b == "trench_finder") return "trench_finder";
  if (b == "reactive") return "reactive (Fig. 5)";
  if (b == "sclc") return "SCLC (Fig. 8)";
  if (b == "lawnmower") return "lawnmower survey";
  return b;
}

int behaviorColour(const std::string& b, int fallback) {
  if (b == "trench_finder") return 0;
  if (b == "reactive") return 1;
  if (b == "sclc") return 2;
  if (b == "lawnmower") return 3;
  return 4 + fallback;
}

std::string worldTitle(const std::string& w) {
  if (w == "basin") return "bundled basin (synthetic Charles River basin)";
  if (w == "merimbula") return "Merimbula";
  return w;
}

// A sweep's generated worlds (world_seeds: "<key>.w<seed>") form one family "<key>": the report
// pools them (one section and one figure per family, not one per seed).
std::string worldFamily(const std::string& w) {
  const std::size_t p = w.rfind(".w");
  if (p == std::string::npos || p == 0 || p + 2 >= w.size()) return w;
  for (std::size_t i = p + 2; i < w.size(); ++i) {
    if (w[i] < '0' || w[i] > '9') return w;
  }
  return w.substr(0, p);
}

// A family's name: the world's own, or "<key> (N generated worlds)".
std::string familyLabel(const std::string& family, const RunSet& runs) {
  std::set<std::string> worlds;
  for (const RunRecord* r : runs) worlds.insert(r->world);
  if (worlds.size() == 1 && *worlds.begin() == family) return family;
  return family + " (" + std::to_string(worlds.size()) + " generated worlds)";
}

// A section title: worldTitle() of a single world, else the family's label.
std::string familyTitle(const std::string& family, const RunSet& runs) {
  const std::string label = familyLabel(family, runs);
  return label == family ? worldTitle(family) : label;
}

int orderRank(const std::vector<std::string>& preferred, const std::string& s) {
  const auto it = std::find(preferred.begin(), preferred.end(), s);
  return it == preferred.end() ? static_cast<int>(preferred.size())
                               : static_cast<int>(it - preferred.begin());
}

// Groups sorted by a preferred order, the rest in order of appearance.
std::vector<RunGroup> ordered(std::vector<RunGroup> g, const std::vector<std::string>& preferred) {
  std::stable_sort(g.begin(), g.end(), [&](const RunGroup& a, const RunGroup& b) {
    return orderRank(preferred, a.key) < orderRank(preferred, b.key);
  });
  return g;
}

const std::vector<std::string> kBehaviorOrder = {"trench_finder", "reactive", "sclc", "lawnmower"};
const std::vector<std::string> kWorldOrder = {"basin", "merimbula"};

bool isParameterSweep(const std::string& name) { return name.rfind("param", 0) == 0; }

std::string slug(const std::string& s) {
  std::string out;
  for (const char c : s) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_';
    out += keep ? c : '_';
  }
  return out.empty() ? "x" : out;
}

std::string shellQuote(const std::string& s) {
  const bool plain = !s.empty() && s.find_first_not_of(
                                       "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNO"
                                       "PQRSTUVWXYZ0123456789._-/=:,+@%") == std::string::npos;
  if (plain) return s;
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// ---------------------------------------------------------------------------
// The report builder.
// ---------------------------------------------------------------------------

class Builder {
 public:
  Builder(const ResultsInput& in, ResultsOutput* out) : in_(in), out_(out) {}

  bool build(std::string* error) {
    all_ = allRuns(in_.runs);
    by_sweep_ = groupBy(all_, [](const RunRecord& r) { return r.sweep; });
    header();
    inputs();
    definitions();
    claims();
    behaviorSections();
    navigationSection();
    parameterSections();
    otherSections();
    errorsSection();
    if (!figure_error_.empty()) setError(error, figure_error_);
    out_->markdown = md_;
    return figure_error_.empty();
  }

 private:
  // -- helpers ----------------------------------------------------------------------------

  void line(const std::string& s = "") { md_ += s + "\n"; }

  RunSet sweepRuns(const std::string& name) const {
    for (const RunGroup& g : by_sweep_) {
      if (g.key == name) return g.runs;
    }
    return {};
  }

  bool hasSweep(const std::string& name) const { return !sweepRuns(name).empty(); }

  std::string batchCommand(const std::string& sweep) const {
    return "build/default/trench_finder_batch --sweep config/sweeps/" + sweep + ".yaml --out " +
           in_.runs_dir + " --jobs $(nproc)";
  }

  // "Source" line: the sweeps and commands of a table / figure.
  void source(const std::vector<std::string>& sweeps, const RunSet& runs) {
    std::string s = "Source: ";
    for (std::size_t i = 0; i < sweeps.size(); ++i) {
      if (i > 0) s += "; ";
      s += code(batchCommand(sweeps[i]));
    }
    s += ", then " + code(generatorCommand()) + " (" + std::to_string(runs.size()) + " runs).";
    line(s);
    if (!runs.empty()) {
      line("Reproduce one of them (" + code(runs.front()->run_id) +
           "): " + code(reproduceCommand(*runs.front())) + ".");
    }
    line();
  }

  std::string generatorCommand() const {
    if (!in_.command.empty()) return in_.command;
    std::string c =
        "build/default/trench_finder_results --runs " + in_.runs_dir + " --out " + in_.report_path;
    if (!in_.figures_dir.empty()) c += " --figures " + in_.figures_dir;
    return c;
  }

  static std::string reproduceCommand(const RunRecord& r) {
    std::string c = "build/default/trench_finder_mission_runner --mission " +
                    shellQuote(r.mission_file.empty() ? "MISSION" : r.mission_file) + " --seed " +
                    std::to_string(r.seed);
    auto set = [&c](const std::string& k, const std::string& v) {
      c += " --set " + shellQuote(k + "=" + v);
    };
    char buf[64];
    auto num = [&buf](double v) {
      std::snprintf(buf, sizeof(buf), "%.10g", v);
      return std::string(buf);
    };
    if (std::isfinite(r.duration_s)) set("duration_s", num(r.duration_s));
    // A generated world's seed is in its name (world_seeds), not in the run's overrides.
    const std::string family = worldFamily(r.world);
    if (family != r.world) set("world.seed", r.world.substr(family.size() + 2));
    if (std::isfinite(r.start_north_m)) set("start.north_m", num(r.start_north_m));
    if (std::isfinite(r.start_east_m)) set("start.east_m", num(r.start_east_m));
    if (std::isfinite(r.start_compass_heading_deg)) {
      set("start.compass_heading_deg", num(r.start_compass_heading_deg));
    }
    for (const auto& [k, v] : r.overrides) set(k, v);
    return c;
  }

  std::string figurePath(const std::string& name) const {
    return (fs::path(in_.figures_dir) / (name + ".png")).string();
  }

  std::string figureLink(const std::string& file) const {
    fs::path report_dir = fs::path(in_.report_path).parent_path();
    if (report_dir.empty()) report_dir = ".";
    std::error_code ec;
    const fs::path a = fs::absolute(file, ec);
    const fs::path b = fs::absolute(report_dir, ec);
    const fs::path rel = a.lexically_normal().lexically_relative(b.lexically_normal());
    return rel.empty() ? file : rel.generic_string();
  }

  // Draws and links a figure; records the first failure.
  void figure(const std::string& name, const std::vector<PlotSeries>& series,
              const LineChartOptions& options, const std::string& caption) {
    if (in_.figures_dir.empty() || series.empty()) return;
    const std::string path = figurePath(name);
    std::string e;
    if (!drawLineChart(path, series, options, &e)) {
      if (figure_error_.empty()) figure_error_ = e;
      line("(figure " + code(path) + " could not be drawn: " + e + ")");
      line();
      return;
    }
    out_->figures.push_back(path);
    ++figure_count_;
    line("![" + caption + "](" + figureLink(path) + ")");
    line();
    line("*Figure " + std::to_string(figure_count_) + ". " + caption + "*");
    line();
  }

  static double maxDuration_h(const RunSet& runs) {
    double d = 0.0;
    for (const RunRecord* r : runs) {
      if (!r->ok()) continue;
      if (std::isfinite(r->duration_s)) d = std::max(d, r->duration_s / 3600.0);
      if (!r->metrics.coverage_over_time.empty()) {
        d = std::max(d, r->metrics.coverage_over_time.back().t_h);
      }
    }
    return d;
  }

  static PlotSeries curveSeries(const std::string& label, const QuantileCurve& c, int colour) {
    PlotSeries s;
    s.label = label;
    s.x = c.t_h;
    s.y = c.median;
    s.y_low = c.q1;
    s.y_high = c.q3;
    s.colour_index = colour;
    return s;
  }

  static LineChartOptions coverageOptions(const std::string& title, const std::string& x_label) {
    LineChartOptions o;
    o.title = title;
    o.x_label = x_label;
    o.y_label = "contour coverage";
    o.y_min = 0.0;
    o.y_max = 1.0;
    o.x_min = 0.0;
    o.notes = {"line: median over runs", "band: interquartile range"};
    return o;
  }

  // Nominal value of every axis (the first value in run order) over `runs`.
  static std::map<std::string, std::string> nominalValues(const RunSet& runs) {
    std::map<std::string, std::string> nominal;
    for (const RunRecord* r : runs) {
      for (const auto& [k, v] : r->axes) nominal.emplace(k, v);
    }
    return nominal;
  }

  static bool atNominal(const RunRecord& r, const std::map<std::string, std::string>& nominal,
                        const std::string& except) {
    for (const auto& [k, v] : r.axes) {
      if (k == except) continue;
      const auto it = nominal.find(k);
      if (it != nominal.end() && it->second != v) return false;
    }
    return true;
  }

  // -- sections ---------------------------------------------------------------------------

  void header() {
    line("# Results: trench_finder against the paper's baselines");
    line();
    line("Generated by " + code("trench_finder_results") +
         " from the batch sweeps' run records; do not edit by hand. Regenerate everything "
         "(build, every sweep in " +
         code("config/sweeps/") + ", this file) with " + code("scripts/make_results.sh") + ".");
    line();
    line("This command wrote this file: " + code(generatorCommand()) + ".");
    line();
    line(
        "Paper: A. A. Bennett and J. J. Leonard, \"A behavior-based approach to adaptive "
        "feature detection and following with autonomous underwater vehicles\", IEEE J. "
        "Oceanic Eng. 25(2), 2000. The paper's runs are on the real Charles River basin; "
        "here the worlds are the bundled SYNTHETIC basin and Merimbula (not in the paper), so "
        "the comparison is of the qualitative claims, not of the paper's figures.");
    line();
  }

  void inputs() {
    line("## Inputs");
    line();
    line("Run records read from " + code(in_.runs_dir) + ":");
    line();
    if (in_.files.empty()) line("- (no JSONL files)");
    for (const std::string& f : in_.files) {
      std::size_t n = 0;
      for (const RunRecord& r : in_.runs) {
        if (r.source.compare(0, f.size() + 1, f + ":") == 0) ++n;
      }
      line("- " + code(f) + ": " + std::to_string(n) + " runs");
    }
    line();
    line("| sweep | runs | errors | worlds | axes | command |");
    line("|---|---|---|---|---|---|");
    for (const RunGroup& g : by_sweep_) {
      int errors = 0;
      for (const RunRecord* r : g.runs) errors += r->ok() ? 0 : 1;
      std::string worlds;
      for (const RunGroup& w :
           groupBy(g.runs, [](const RunRecord& r) { return worldFamily(r.world); })) {
        worlds += (worlds.empty() ? "" : ", ") + familyLabel(w.key, w.runs);
      }
      std::string axes;
      for (const std::string& a : axisNames(g.runs)) {
        const auto values = groupBy(g.runs, [&a](const RunRecord& r) { return r.axis(a); });
        axes += (axes.empty() ? "" : "; ") + a + " (" + std::to_string(values.size()) + ")";
      }
      line("| " + g.key + " | " + std::to_string(g.runs.size()) + " | " + std::to_string(errors) +
           " | " + worlds + " | " + axes + " | " + code(batchCommand(g.key)) + " |");
    }
    line();
    std::vector<std::string> missing;
    for (const std::string& s : expectedSweeps()) {
      if (!hasSweep(s)) missing.push_back(s);
    }
    if (missing.empty()) {
      line("Every expected sweep is present (" + joined(expectedSweeps()) + ").");
    } else {
      line("**Missing sweeps** (no records found; their sections say so): " + joined(missing) +
           ". Run them with " + code(batchCommand("<name>")) + ".");
    }
    line();
    for (const std::string& w : in_.warnings) line("- warning: " + w);
    if (!in_.warnings.empty()) line();
  }

  static std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }

  void definitions() {
    line("## Definitions");
    line();
    line("- **Coverage**: " + code("contour_coverage") +
         ", the fraction of the true target contour's cells in the zone held by the "
         "true-position feature map (docs/METRICS.md). **Coverage at t**: the last sample of " +
         code("coverage_over_time") +
         " at or before t; a run that grounded keeps its final coverage; a run shorter than t "
         "has none (the n in brackets says how many runs had a value).");
    line("- **Tracking success**: coverage >= " + fmt(kTrackingCoverage, 1) + " within " +
         fmt(kTrackingWindow_s / 3600.0, 0) +
         " h after the first detection. Runs whose mission ended less than 8 h after the first "
         "detection without reaching it count as failures (column \"cut short\").");
    line("- **Search success**: at least one detection of the target contour.");
    line(
        "- **Median [Q1, Q3]**: quantiles by linear interpolation between order statistics "
        "(Hyndman & Fan type 7, the R / NumPy default): h = (n-1)p, "
        "Q = x[floor h] + (h - floor h)(x[floor h + 1] - x[floor h]). IQR = [Q1, Q3].");
    line(
        "- **Time to 50/80/90 %**: first time coverage reached the level, over ALL runs; a run "
        "that never reached it counts as +infinity (\"never\"), so a median of \"never\" "
        "means fewer than half the runs reached it. \"k/n reached\" counts them.");
    line(
        "- **Revisit ratio**: cell entries over distinct cells entered (1 = no revisits). "
        "**Time on target**: fraction of the mission within one cell of the contour.");
    line("- **Features lost**: the baselines' count of contour losses (reactive and SCLC only).");
    line("- Behavior comparison: the " + code("main") + " and " + code("lawnmower") +
         " runs whose other axes (e.g. navigation) are at their nominal value, the first value "
         "of the axis in the sweep file.");
    line();
  }

  // -- claims -----------------------------------------------------------------------------

  struct Row {
    std::string claim, test, measured, verdict;
  };

  static std::string fewNote(int n) {
    return n < kFewRuns ? " (few runs: " + std::to_string(n) + ")" : "";
  }

  void claims() {
    line("## The paper's claims, tested");
    line();
    line("Verdict rules (fixed in advance, in " + code("src/mission/results_report.cc") +
         "): reactive failure rate (1 - tracking success) within [30%, 70%] agrees with "
         "\"about half\"; SCLC agrees when its tracking success exceeds reactive's by >= 10 "
         "points AND its median revisit ratio exceeds trench_finder's; trench_finder agrees "
         "when its tracking success is >= each of reactive's and SCLC's AND its median time to "
         "80 % is no later than SCLC's; Mission 3 agrees when trench_finder's median final "
         "coverage under a navigation-error level is >= 80 % of its median with perfect "
         "navigation.");
    line();
    const RunSet cmp = comparisonRuns();
    std::vector<Row> rows;
    for (const RunGroup& w :
         ordered(groupBy(cmp, [](const RunRecord& r) { return r.world; }), kWorldOrder)) {
      auto runsOf = [&w](const std::string& b) {
        return filterRuns(w.runs, [&b](const RunRecord& r) { return r.behavior() == b; });
      };
      const RunSet tf = runsOf("trench_finder");
      const RunSet re = runsOf("reactive");
      const RunSet sc = runsOf("sclc");
      const std::string where = " [" + w.key + "]";
      const Rate tf_rate = trackingSuccessRate(tf);
      const Rate re_rate = trackingSuccessRate(re);
      const Rate sc_rate = trackingSuccessRate(sc);
      auto revisit = [](const RunSet& s) {
        return metricQuartiles(s, [](const RunRecord& r) { return r.metrics.revisit_ratio; });
      };
      auto lost = [](const RunSet& s) {
        return metricQuartiles(
            s, [](const RunRecord& r) { return static_cast<double>(r.features_lost); });
      };
      // Reactive.
      {
        Row r{"Reactive loses the feature about half the time" + where,
              "reactive tracking failure rate; features lost per run", "", ""};
        if (re.empty()) {
          r.measured = "no reactive runs";
          r.verdict = "not tested";
        } else {
          const double fail = 1.0 - re_rate.value();
          r.measured = "failure " + percent(fail) + " (" +
                       std::to_string(re_rate.total - re_rate.successes) + "/" +
                       std::to_string(re_rate.total) + "); features lost " + quartText(lost(re), 0);
          r.verdict = (fail >= 0.3 && fail <= 0.7)
                          ? "agrees"
                          : (fail > 0.7 ? "does not agree: fails more often than the paper"
                                        : "does not agree: fails less often than the paper");
          r.verdict += fewNote(re_rate.total);
        }
        rows.push_back(r);
      }
      // SCLC.
      {
        Row r{"SCLC keeps the feature but revisits" + where,
              "SCLC vs reactive tracking success; SCLC vs trench_finder revisit ratio", "", ""};
        if (sc.empty() || re.empty() || tf.empty()) {
          r.measured = "needs SCLC, reactive and trench_finder runs";
          r.verdict = "not tested";
        } else {
          const Quartiles sc_rev = revisit(sc);
          const Quartiles tf_rev = revisit(tf);
          r.measured = "success SCLC " + rateText(sc_rate) + " vs reactive " + rateText(re_rate) +
                       "; revisit ratio SCLC " + quartText(sc_rev, 2) + " vs trench_finder " +
                       quartText(tf_rev, 2);
          const bool keeps = sc_rate.value() >= re_rate.value() + 0.1;
          const bool revisits = sc_rev.median > tf_rev.median;
          if (keeps && revisits) {
            r.verdict = "agrees";
          } else {
            r.verdict = "does not agree:";
            if (!keeps) r.verdict += " SCLC does not keep the feature much better than reactive;";
            if (!revisits) r.verdict += " SCLC does not revisit more than trench_finder;";
            r.verdict.pop_back();
          }
          r.verdict += fewNote(std::min(sc_rate.total, re_rate.total));
        }
        rows.push_back(r);
      }
      // trench_finder.
      {
        Row r{"trench_finder maps the feature, better than the baselines" + where,
              "tracking success vs reactive and SCLC; median time to 80 % vs SCLC", "", ""};
        if (tf.empty()) {
          r.measured = "no trench_finder runs";
          r.verdict = "not tested";
        } else {
          const TimeToStats tf80 = timeToCoverage(tf, 0.8);
          const TimeToStats sc80 = timeToCoverage(sc, 0.8);
          r.measured = "success " + rateText(tf_rate) + "; time to 80 % " + timeText(tf80);
          if (!sc.empty()) r.measured += " (SCLC " + timeText(sc80) + ")";
          if (re.empty() || sc.empty()) {
            r.verdict = "not tested against the baselines (missing runs)";
          } else {
            const bool better =
                tf_rate.value() >= re_rate.value() && tf_rate.value() >= sc_rate.value();
            const bool faster = tf80.quartiles_s.median <= sc80.quartiles_s.median;
            if (better && faster) {
              r.verdict = "agrees";
            } else {
              r.verdict = "does not agree:";
              if (!better) r.verdict += " a baseline has a higher tracking success;";
              if (!faster) r.verdict += " SCLC reaches 80 % sooner;";
              r.verdict.pop_back();
            }
          }
          r.verdict += fewNote(tf_rate.total);
        }
        rows.push_back(r);
      }
    }
    if (cmp.empty()) {
      rows.push_back({"Reactive / SCLC / trench_finder comparison", "needs the main sweep",
                      "no runs", "not tested (main sweep missing)"});
    }
    // Mission 3.
    for (const NavVerdict& v : navigationVerdicts()) rows.push_back(v.row);
    if (navigationVerdicts().empty()) {
      rows.push_back({"trench_finder maps the feature despite navigation error",
                      "needs the navigation sweep", "no runs",
                      "not tested (navigation sweep missing)"});
    }
    rows.push_back({"Lawnmower survey (no claim in the paper)",
                    "a reference: an exhaustive survey's time to coverage", "see the tables",
                    "no claim to test"});

    line("| claim | tested by | measured | verdict |");
    line("|---|---|---|---|");
    for (const Row& r : rows) {
      line("| " + r.claim + " | " + r.test + " | " + r.measured + " | " + r.verdict + " |");
    }
    line();
    line("The statements tested:");
    line();
    line("- Reactive: " + std::string(kQuoteReactive));
    line("- SCLC: " + std::string(kQuoteSclc));
    line("- trench_finder: " + std::string(kQuoteTf));
    line("- Mission 3: " + std::string(kQuoteM3));
    line();
  }

  // -- behavior comparison ----------------------------------------------------------------

  RunSet comparisonRuns() const {
    RunSet pool = sweepRuns("main");
    const RunSet lawn = sweepRuns("lawnmower");
    pool.insert(pool.end(), lawn.begin(), lawn.end());
    const auto nominal = nominalValues(pool);
    return filterRuns(pool,
                      [&nominal](const RunRecord& r) { return atNominal(r, nominal, "behavior"); });
  }

  std::string nominalText() const {
    RunSet pool = sweepRuns("main");
    const RunSet lawn = sweepRuns("lawnmower");
    pool.insert(pool.end(), lawn.begin(), lawn.end());
    std::string s;
    for (const auto& [k, v] : nominalValues(pool)) {
      if (k == "behavior") continue;
      s += (s.empty() ? "" : ", ") + k + " = " + v;
    }
    return s.empty() ? "no other axes" : s;
  }

  void behaviorSections() {
    line("## Behavior comparison per world");
    line();
    std::vector<std::string> sweeps;
    for (const char* s : {"main", "lawnmower"}) {
      if (hasSweep(s)) sweeps.emplace_back(s);
    }
    if (!hasSweep("main")) line("**The main sweep is missing**: no reactive / SCLC comparison.");
    if (!hasSweep("lawnmower")) line("**The lawnmower sweep is missing**: no lawnmower rows.");
    if (sweeps.empty()) {
      line();
      return;
    }
    line("Runs at the nominal conditions (" + nominalText() + "). " + kQuoteBattery +
         " The 5 h column is that budget.");
    line();
    const RunSet cmp = comparisonRuns();
    for (const RunGroup& w :
         ordered(groupBy(cmp, [](const RunRecord& r) { return r.world; }), kWorldOrder)) {
      worldSection(w, sweeps);
    }
  }

  void worldSection(const RunGroup& w, const std::vector<std::string>& sweeps) {
    line("### " + worldTitle(w.key));
    line();
    source(sweeps, w.runs);
    const auto behaviors =
        ordered(groupBy(w.runs, [](const RunRecord& r) { return r.behavior(); }), kBehaviorOrder);

    line("#### Outcome");
    line();
    line(
        "| behavior | runs | run errors | tracking success | cut short | search success | "
        "groundings | features lost |");
    line("|---|---|---|---|---|---|---|---|");
    for (const RunGroup& b : behaviors) {
      int errors = 0, grounded = 0, censored = 0;
      for (const RunRecord* r : b.runs) {
        errors += r->ok() ? 0 : 1;
        grounded += (r->ok() && r->metrics.grounded) ? 1 : 0;
        censored += trackingCensored(*r) ? 1 : 0;
      }
      const bool baseline = b.key == "reactive" || b.key == "sclc";
      const std::string lost =
          baseline ? quartText(metricQuartiles(b.runs,
                                               [](const RunRecord& r) {
                                                 return static_cast<double>(r.features_lost);
                                               }),
                               0)
                   : "-";
      line("| " + behaviorTitle(b.key) + " | " + std::to_string(b.runs.size()) + " | " +
           std::to_string(errors) + " | " + rateText(trackingSuccessRate(b.runs)) + " | " +
           std::to_string(censored) + " | " + rateText(searchSuccessRate(b.runs)) + " | " +
           std::to_string(grounded) + " | " + lost + " |");
    }
    line();

    line("#### Coverage over time (median [Q1, Q3])");
    line();
    std::string head = "| behavior |";
    std::string rule = "|---|";
    for (const double t : kCoverageTimes_h) {
      head += " " + hours(t) + " |";
      rule += "---|";
    }
    line(head + " end of mission |");
    line(rule + "---|");
    for (const RunGroup& b : behaviors) {
      const int n = okCount(b.runs);
      std::string row = "| " + behaviorTitle(b.key) + " |";
      for (const double t : kCoverageTimes_h) {
        row += " " + quartText(coverageQuartilesAt(b.runs, t), 2, 1.0, n) + " |";
      }
      row += " " +
             quartText(metricQuartiles(
                           b.runs, [](const RunRecord& r) { return r.metrics.contour_coverage; }),
                       2) +
             " |";
      line(row);
    }
    line();

    line("#### Time to coverage (hours, median [Q1, Q3]; never = not reached)");
    line();
    line("| behavior | 50 % | 80 % | 90 % |");
    line("|---|---|---|---|");
    for (const RunGroup& b : behaviors) {
      std::string row = "| " + behaviorTitle(b.key) + " |";
      for (const double level : kLevels)
        row += " " + timeText(timeToCoverage(b.runs, level)) + " |";
      line(row);
    }
    line();

    line("#### Efficiency (median [Q1, Q3])");
    line();
    line("| behavior | path length [km] | revisit ratio | time on target | feature precision |");
    line("|---|---|---|---|---|");
    for (const RunGroup& b : behaviors) {
      line("| " + behaviorTitle(b.key) + " | " +
           quartText(
               metricQuartiles(b.runs, [](const RunRecord& r) { return r.metrics.path_length_m; }),
               1, 1e-3) +
           " | " +
           quartText(
               metricQuartiles(b.runs, [](const RunRecord& r) { return r.metrics.revisit_ratio; }),
               2) +
           " | " +
           quartText(
               metricQuartiles(b.runs, [](const RunRecord& r) { return r.metrics.time_on_target; }),
               2) +
           " | " +
           quartText(metricQuartiles(
                         b.runs, [](const RunRecord& r) { return r.metrics.feature_precision; }),
                     2) +
           " |");
    }
    line();

    // Curves.
    // The adaptive behaviors' mission length: a longer lawnmower survey (48 h) would squash
    // their curves; its later coverage is in the tables.
    const RunSet adaptive =
        filterRuns(w.runs, [](const RunRecord& r) { return r.behavior() != "lawnmower"; });
    const double end_h = maxDuration_h(adaptive.empty() ? w.runs : adaptive);
    const std::vector<double> grid = timeGrid(end_h, 0.1);
    std::vector<PlotSeries> series;
    int k = 0;
    for (const RunGroup& b : behaviors) {
      series.push_back(
          curveSeries(behaviorTitle(b.key) + " (" + std::to_string(b.runs.size()) + ")",
                      coverageCurve(b.runs, grid), behaviorColour(b.key, k++)));
    }
    LineChartOptions o =
        coverageOptions("Coverage vs time: " + worldTitle(w.key), "mission time [h]");
    figure("coverage_" + slug(w.key), series, o,
           "Contour coverage vs mission time, " + worldTitle(w.key) +
               ": median (line) and interquartile range (band) over the runs of each behavior.");

    searchTable(w, behaviors);
    trackingTable(w, behaviors);
  }

  static int okCount(const RunSet& runs) {
    int n = 0;
    for (const RunRecord* r : runs) n += r->ok() ? 1 : 0;
    return n;
  }

  void searchTable(const RunGroup& w, const std::vector<RunGroup>& behaviors) {
    line("#### Search: time to first detection vs start distance to the contour");
    line();
    line(
        "Hours, median [Q1, Q3] over the runs starting in the distance bin, never detected = "
        "never; \"detected\" counts the runs with a detection.");
    line();
    std::string head = "| behavior |";
    std::string rule = "|---|";
    for (std::size_t i = 0; i + 1 < kDistanceEdges_m.size(); ++i) head += " " + binName(i) + " |";
    for (std::size_t i = 0; i + 1 < kDistanceEdges_m.size(); ++i) rule += "---|";
    line(head + " distance unknown |");
    line(rule + "---|");
    std::vector<PlotSeries> series;
    int k = 0;
    for (const RunGroup& b : behaviors) {
      std::string row = "| " + behaviorTitle(b.key) + " |";
      PlotSeries s;
      s.label = behaviorTitle(b.key);
      s.colour_index = behaviorColour(b.key, k++);
      s.markers = true;
      for (std::size_t i = 0; i + 1 <= kDistanceEdges_m.size(); ++i) {
        const bool unknown = i + 1 == kDistanceEdges_m.size();
        const RunSet in_bin = filterRuns(b.runs, [&](const RunRecord& r) {
          const double d = r.start_distance_to_contour_m;
          if (unknown) return r.ok() && !std::isfinite(d);
          return r.ok() && d >= kDistanceEdges_m[i] && d < kDistanceEdges_m[i + 1];
        });
        if (unknown && in_bin.empty()) {
          row += " - |";
          continue;
        }
        const Rate det = searchSuccessRate(in_bin);
        const Quartiles t =
            metricQuartiles(in_bin, [](const RunRecord& r) { return r.firstDetection_s(); });
        row +=
            " " +
            (in_bin.empty() ? std::string("no runs")
                            : quartText(t, 2, 1.0 / 3600.0) + "; detected " +
                                  std::to_string(det.successes) + "/" + std::to_string(det.total)) +
            " |";
        if (unknown || in_bin.empty()) continue;
        // Plot: never detected counts as the run's duration (censored), so the band is finite.
        const Quartiles dist = metricQuartiles(
            in_bin, [](const RunRecord& r) { return r.start_distance_to_contour_m; });
        const Quartiles cens = metricQuartiles(in_bin, [](const RunRecord& r) {
          const double t_s = r.firstDetection_s();
          return std::isfinite(t_s) ? t_s : r.duration_s;
        });
        s.x.push_back(dist.median);
        s.y.push_back(cens.median / 3600.0);
        s.y_low.push_back(cens.q1 / 3600.0);
        s.y_high.push_back(cens.q3 / 3600.0);
      }
      line(row);
      if (!s.x.empty()) series.push_back(std::move(s));
    }
    line();
    LineChartOptions o;
    o.title = "Search: time to first detection, " + worldTitle(w.key);
    o.x_label = "start distance to the contour [m] (median of the bin)";
    o.y_label = "time to first detection [h]";
    o.y_min = 0.0;
    o.x_min = 0.0;
    o.notes = {"points: distance bins", "line: median, band: IQR",
               "never detected = mission duration"};
    figure("search_" + slug(w.key), series, o,
           "Time to the first detection vs the start's distance to the true contour, " +
               worldTitle(w.key) +
               ", per distance bin (bins as in the table; a run that never detected the "
               "contour counts as its mission duration here).");
  }

  static std::string binName(std::size_t i) {
    const double a = kDistanceEdges_m[i];
    const double b = kDistanceEdges_m[i + 1];
    if (std::isinf(b)) return ">= " + fmt(a, 0) + " m";
    return fmt(a, 0) + "-" + fmt(b, 0) + " m";
  }

  void trackingTable(const RunGroup& w, const std::vector<RunGroup>& behaviors) {
    line("#### Tracking: coverage gained after the first detection");
    line();
    line(
        "Runs with a detection only; coverage at the given time after each run's own first "
        "detection (median [Q1, Q3]), and the time from the first detection to each level.");
    line();
    std::string head = "| behavior | detected runs |";
    std::string rule = "|---|---|";
    for (const double t : kAfterDetection_h) {
      head += " +" + hours(t) + " |";
      rule += "---|";
    }
    for (const double l : kLevels) {
      head += " to " + fmt(100.0 * l, 0) + " % [h] |";
      rule += "---|";
    }
    line(head);
    line(rule);
    std::vector<PlotSeries> series;
    // The adaptive behaviors' mission length: a longer lawnmower survey (48 h) would squash
    // their curves; its later coverage is in the tables.
    const RunSet adaptive =
        filterRuns(w.runs, [](const RunRecord& r) { return r.behavior() != "lawnmower"; });
    const double end_h = maxDuration_h(adaptive.empty() ? w.runs : adaptive);
    const std::vector<double> grid = timeGrid(end_h, 0.1);
    int k = 0;
    for (const RunGroup& b : behaviors) {
      const RunSet det = filterRuns(b.runs, [](const RunRecord& r) { return r.detected(); });
      std::string row = "| " + behaviorTitle(b.key) + " | " + std::to_string(det.size()) + " |";
      for (const double t : kAfterDetection_h) {
        row += " " +
               quartText(coverageAfterDetection(det, t), 2, 1.0, static_cast<int>(det.size())) +
               " |";
      }
      for (const double l : kLevels) {
        row += " " + timeText(timeToCoverageAfterDetection(det, l)) + " |";
      }
      line(row);
      if (!det.empty()) {
        // Drawn while at least half of the detected runs are still going (a median over a
        // shrinking set of runs would jump as the later detections drop out).
        QuantileCurve c = coverageCurveAfterDetection(det, grid);
        const int min_n = std::max<int>(1, static_cast<int>((det.size() + 1) / 2));
        for (std::size_t i = 0; i < c.n.size(); ++i) {
          if (c.n[i] < min_n) c.median[i] = c.q1[i] = c.q3[i] = kNaN;
        }
        series.push_back(curveSeries(behaviorTitle(b.key), c, behaviorColour(b.key, k)));
      }
      ++k;
    }
    line();
    figure(
        "tracking_" + slug(w.key), series,
        coverageOptions("Tracking: coverage after the first detection, " + worldTitle(w.key),
                        "time since the first detection [h]"),
        "Contour coverage vs time since each run's first detection, " + worldTitle(w.key) +
            " (runs with a detection; median and IQR; drawn while at least half of them are still "
            "running).");
  }

  // -- navigation error -------------------------------------------------------------------

  struct NavVerdict {
    Row row;
  };

  RunSet navigationRuns() const {
    const RunSet nav = sweepRuns("navigation");
    if (!nav.empty()) return nav;
    // No navigation sweep: the main sweep's navigation axis, when it has several levels.
    const RunSet main_runs = sweepRuns("main");
    const auto levels = groupBy(
        filterRuns(main_runs, [](const RunRecord& r) { return !r.axis("navigation").empty(); }),
        [](const RunRecord& r) { return r.axis("navigation"); });
    return levels.size() > 1 ? main_runs : RunSet{};
  }

  std::vector<NavVerdict> navigationVerdicts() const {
    std::vector<NavVerdict> out;
    const RunSet nav = filterRuns(navigationRuns(), [](const RunRecord& r) {
      return r.behavior() == "trench_finder" && !r.axis("navigation").empty();
    });
    for (const RunGroup& w :
         ordered(groupBy(nav, [](const RunRecord& r) { return r.world; }), kWorldOrder)) {
      const auto levels = groupBy(w.runs, [](const RunRecord& r) { return r.axis("navigation"); });
      if (levels.empty()) continue;
      const RunGroup& ref = levels.front();
      auto final_cov = [](const RunSet& s) {
        return metricQuartiles(s, [](const RunRecord& r) { return r.metrics.contour_coverage; });
      };
      const Quartiles ref_q = final_cov(ref.runs);
      for (std::size_t i = 1; i < levels.size(); ++i) {
        const Quartiles q = final_cov(levels[i].runs);
        NavVerdict v;
        v.row.claim = "trench_finder maps the feature despite navigation error (" + levels[i].key +
                      ") [" + w.key + "]";
        v.row.test = "median final coverage vs " + ref.key + "; tracking success";
        v.row.measured = quartText(q, 2) + " vs " + quartText(ref_q, 2) + "; success " +
                         rateText(trackingSuccessRate(levels[i].runs)) + " vs " +
                         rateText(trackingSuccessRate(ref.runs));
        if (ref_q.n == 0 || q.n == 0) {
          v.row.verdict = "not tested (no runs without error)";
        } else if (q.median >= 0.8 * ref_q.median) {
          v.row.verdict = "agrees" + fewNote(q.n);
        } else {
          v.row.verdict = "does not agree: coverage drops to " +
                          percent(ref_q.median > 0 ? q.median / ref_q.median : kNaN) + " of " +
                          ref.key + fewNote(q.n);
        }
        out.push_back(v);
      }
    }
    return out;
  }

  void navigationSection() {
    line("## Navigation error (Mission 3)");
    line();
    line(std::string("Tests: ") + kQuoteM3);
    line();
    const RunSet nav = navigationRuns();
    if (nav.empty()) {
      line(
          "**The navigation sweep is missing** (no records with sweep \"navigation\", and the "
          "main sweep has no navigation axis with several levels).");
      line();
      return;
    }
    const std::string sweep_name = nav.front()->sweep;
    line(
        "Levels in sweep order; the first level is the reference of the verdict. The navigation "
        "error is the distance between the true and the dead-reckoned position.");
    line();
    for (const RunGroup& w :
         ordered(groupBy(nav, [](const RunRecord& r) { return r.world; }), kWorldOrder)) {
      line("### " + worldTitle(w.key));
      line();
      source({sweep_name}, w.runs);
      const auto behaviors =
          ordered(groupBy(w.runs, [](const RunRecord& r) { return r.behavior(); }), kBehaviorOrder);
      std::vector<PlotSeries> level_series;
      // Every level of the world, in sweep order: the x position of the level plot.
      const auto all_levels =
          groupBy(w.runs, [](const RunRecord& r) { return r.axis("navigation"); });
      std::vector<std::pair<double, std::string>> ticks;
      for (std::size_t i = 0; i < all_levels.size(); ++i) {
        ticks.emplace_back(static_cast<double>(i),
                           all_levels[i].key.empty() ? "(none)" : all_levels[i].key);
      }
      auto levelX = [&all_levels](const std::string& key) {
        for (std::size_t i = 0; i < all_levels.size(); ++i) {
          if (all_levels[i].key == key) return static_cast<double>(i);
        }
        return kNaN;
      };
      int bk = 0;
      for (const RunGroup& b : behaviors) {
        line("#### " + behaviorTitle(b.key));
        line();
        line(
            "| navigation | runs | tracking success | search success | coverage 5 h | coverage "
            "end | time to 80 % [h] | nav error end [m] | nav error max [m] | groundings |");
        line("|---|---|---|---|---|---|---|---|---|---|");
        const auto levels =
            groupBy(b.runs, [](const RunRecord& r) { return r.axis("navigation"); });
        PlotSeries by_level;
        by_level.label = behaviorTitle(b.key);
        by_level.colour_index = behaviorColour(b.key, bk++);
        by_level.markers = true;
        std::vector<PlotSeries> curves;
        const std::vector<double> grid = timeGrid(maxDuration_h(b.runs), 0.1);
        int li = 0;
        for (const RunGroup& l : levels) {
          int grounded = 0;
          for (const RunRecord* r : l.runs) grounded += (r->ok() && r->metrics.grounded) ? 1 : 0;
          const int n = okCount(l.runs);
          const Quartiles end_cov = metricQuartiles(
              l.runs, [](const RunRecord& r) { return r.metrics.contour_coverage; });
          line(
              "| " + (l.key.empty() ? "(none)" : l.key) + " | " + std::to_string(l.runs.size()) +
              " | " + rateText(trackingSuccessRate(l.runs)) + " | " +
              rateText(searchSuccessRate(l.runs)) + " | " +
              quartText(coverageQuartilesAt(l.runs, 5.0), 2, 1.0, n) + " | " +
              quartText(end_cov, 2) + " | " + timeText(timeToCoverage(l.runs, 0.8)) + " | " +
              quartText(metricQuartiles(
                            l.runs, [](const RunRecord& r) { return r.metrics.nav_error_final_m; }),
                        0) +
              " | " +
              quartText(metricQuartiles(
                            l.runs, [](const RunRecord& r) { return r.metrics.nav_error_max_m; }),
                        0) +
              " | " + std::to_string(grounded) + " |");
          by_level.x.push_back(levelX(l.key));
          by_level.y.push_back(end_cov.median);
          by_level.y_low.push_back(end_cov.q1);
          by_level.y_high.push_back(end_cov.q3);
          if (b.key == "trench_finder") {
            PlotSeries c = curveSeries(l.key, coverageCurve(l.runs, grid), li);
            c.dashed = li > 0 && li % 2 == 1;
            curves.push_back(std::move(c));
          }
          ++li;
        }
        line();
        level_series.push_back(std::move(by_level));
        if (!curves.empty()) {
          figure("navigation_curves_" + slug(w.key), curves,
                 coverageOptions(
                     "trench_finder coverage vs time per navigation level, " + worldTitle(w.key),
                     "mission time [h]"),
                 "trench_finder contour coverage vs mission time for each navigation-error "
                 "level, " +
                     worldTitle(w.key) + " (median and IQR).");
        }
      }
      LineChartOptions o;
      o.title = "Final coverage vs navigation-error level, " + worldTitle(w.key);
      o.x_label = "navigation-error level (sweep order)";
      o.y_label = "contour coverage at the end";
      o.y_min = 0.0;
      o.y_max = 1.0;
      o.x_ticks = ticks;
      o.x_min = -0.5;
      o.x_max = ticks.empty() ? 0.5 : static_cast<double>(ticks.size()) - 0.5;
      o.notes = {"points: median, band: IQR"};
      figure("navigation_levels_" + slug(w.key), level_series, o,
             "Contour coverage at the end of the mission vs the navigation-error level, " +
                 worldTitle(w.key) + " (median and IQR per behavior).");
    }
  }

  // -- parameter sweeps -------------------------------------------------------------------

  void axisTables(const RunSet& runs, const std::string& sweep, bool with_quote) {
    if (with_quote) {
      line(std::string("The paper gives no numbers for these: ") + kQuoteParams +
           " These tables are therefore not compared with the paper.");
      line();
    }
    const double end_h = maxDuration_h(runs);
    const std::vector<double> grid = timeGrid(end_h, 0.1);
    for (const RunGroup& w : ordered(
             groupBy(runs, [](const RunRecord& r) { return worldFamily(r.world); }), kWorldOrder)) {
      const std::string title = familyTitle(w.key, w.runs);
      line("### " + sweep + ": " + title);
      line();
      source({sweep}, w.runs);
      for (const std::string& axis : axisNames(w.runs)) {
        const auto values = groupBy(w.runs, [&axis](const RunRecord& r) { return r.axis(axis); });
        if (values.size() < 2 && axis == "behavior") continue;
        line("#### Axis " + code(axis) + " (" + std::to_string(values.size()) +
             " values; the other axes pooled)");
        line();
        line("| " + axis +
             " | runs | tracking success | search success | coverage 5 h | coverage end | "
             "time to 80 % [h] | path length [km] | revisit ratio |");
        line("|---|---|---|---|---|---|---|---|---|");
        std::vector<PlotSeries> series;
        int k = 0;
        for (const RunGroup& v : values) {
          const int n = okCount(v.runs);
          line("| " + (v.key.empty() ? "(none)" : v.key) + " | " + std::to_string(v.runs.size()) +
               " | " + rateText(trackingSuccessRate(v.runs)) + " | " +
               rateText(searchSuccessRate(v.runs)) + " | " +
               quartText(coverageQuartilesAt(v.runs, 5.0), 2, 1.0, n) + " | " +
               quartText(metricQuartiles(
                             v.runs, [](const RunRecord& r) { return r.metrics.contour_coverage; }),
                         2) +
               " | " + timeText(timeToCoverage(v.runs, 0.8)) + " | " +
               quartText(metricQuartiles(
                             v.runs, [](const RunRecord& r) { return r.metrics.path_length_m; }),
                         1, 1e-3) +
               " | " +
               quartText(metricQuartiles(
                             v.runs, [](const RunRecord& r) { return r.metrics.revisit_ratio; }),
                         2) +
               " |");
          series.push_back(
              curveSeries(v.key.empty() ? "(none)" : v.key, coverageCurve(v.runs, grid), k++));
        }
        line();
        figure("sweep_" + slug(sweep) + "_" + slug(w.key) + "_" + slug(axis), series,
               coverageOptions(sweep + ": " + axis + ", " + title, "mission time [h]"),
               "Contour coverage vs mission time per value of " + code(axis) + " (sweep " +
                   code(sweep) + ", " + title + "; median and IQR; the other axes pooled).");
      }
    }
  }

  void parameterSections() {
    line("## Parameter sweeps");
    line();
    bool any = false;
    for (const RunGroup& g : by_sweep_) {
      if (!isParameterSweep(g.key)) continue;
      any = true;
      axisTables(g.runs, g.key, true);
    }
    if (!any) {
      line(
          "**The parameters sweep is missing** (no records with a sweep name starting with "
          "\"param\").");
      line();
    }
  }

  void otherSections() {
    for (const RunGroup& g : by_sweep_) {
      const auto& e = expectedSweeps();
      if (std::find(e.begin(), e.end(), g.key) != e.end() || isParameterSweep(g.key)) continue;
      line("## Other sweep: " + g.key);
      line();
      axisTables(g.runs, g.key, false);
    }
  }

  void errorsSection() {
    std::vector<const RunRecord*> bad;
    for (const RunRecord* r : all_) {
      if (!r->ok()) bad.push_back(r);
    }
    line("## Runs that could not run");
    line();
    if (bad.empty()) {
      line("None.");
      line();
      return;
    }
    line(std::to_string(bad.size()) +
         " runs have an error (bad start, world load failure) and no metrics; they count as "
         "failures in the success rates and are left out of the quartiles.");
    line();
    constexpr std::size_t kShown = 10;
    for (std::size_t i = 0; i < bad.size() && i < kShown; ++i) {
      line("- " + code(bad[i]->run_id) + " (" + bad[i]->source + "): " + bad[i]->error);
    }
    if (bad.size() > kShown) line("- ... and " + std::to_string(bad.size() - kShown) + " more");
    line();
  }

  const ResultsInput& in_;
  ResultsOutput* out_;
  RunSet all_;
  std::vector<RunGroup> by_sweep_;
  std::string md_;
  std::string figure_error_;
  int figure_count_ = 0;
};

}  // namespace

const std::vector<std::string>& expectedSweeps() {
  static const std::vector<std::string> kSweeps = {"main", "lawnmower", "navigation", "parameters"};
  return kSweeps;
}

bool listRunFiles(const std::string& dir, std::vector<std::string>* files, std::string* error) {
  if (files == nullptr) return false;
  try {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      setError(error, "'" + dir + "' is not a folder");
      return false;
    }
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (!e.is_regular_file(ec)) continue;
      const std::string n = e.path().filename().string();
      if (n.size() > 6 && n.compare(n.size() - 6, 6, ".jsonl") == 0) names.push_back(n);
    }
    if (ec) {
      setError(error, "cannot list '" + dir + "': " + ec.message());
      return false;
    }
    std::sort(names.begin(), names.end());
    std::set<std::string> merged;
    for (const std::string& n : names) {
      if (n.find(".shard-") == std::string::npos) merged.insert(n.substr(0, n.size() - 6));
    }
    files->clear();
    for (const std::string& n : names) {
      const auto shard = n.find(".shard-");
      if (shard != std::string::npos && merged.count(n.substr(0, shard)) > 0) continue;
      files->push_back((fs::path(dir) / n).string());
    }
    return true;
  } catch (const std::exception& e) {
    setError(error, "cannot list '" + dir + "': " + e.what());
    return false;
  }
}

bool loadRuns(const std::string& dir, std::vector<std::string>* files, std::vector<RunRecord>* runs,
              std::vector<std::string>* errors, std::vector<std::string>* warnings) {
  std::vector<std::string> local_files;
  std::vector<std::string>& f = files != nullptr ? *files : local_files;
  std::string e;
  if (!listRunFiles(dir, &f, &e)) {
    if (errors != nullptr) errors->push_back(e);
    return false;
  }
  bool ok = true;
  std::vector<RunRecord> read;
  for (const std::string& path : f) ok = readRunsJsonl(path, &read, errors) && ok;
  std::set<std::pair<std::string, std::int64_t>> seen;
  for (RunRecord& r : read) {
    if (!seen.insert({r.sweep, r.run_index}).second) {
      if (warnings != nullptr) {
        warnings->push_back(r.source + ": duplicate run_index " + std::to_string(r.run_index) +
                            " of sweep '" + r.sweep + "' dropped");
      }
      continue;
    }
    if (runs != nullptr) runs->push_back(std::move(r));
  }
  return ok;
}

bool buildResults(const ResultsInput& input, ResultsOutput* out, std::string* error) {
  if (out == nullptr) return false;
  *out = ResultsOutput{};
  try {
    if (!input.figures_dir.empty()) {
      std::error_code ec;
      fs::create_directories(input.figures_dir, ec);
      if (ec) {
        setError(error, "cannot create '" + input.figures_dir + "': " + ec.message());
        return false;
      }
    }
    Builder b(input, out);
    return b.build(error);
  } catch (const std::exception& e) {
    setError(error, std::string("cannot build the results: ") + e.what());
    return false;
  }
}

bool writeResults(const ResultsInput& input, ResultsOutput* out, std::string* error) {
  ResultsOutput local;
  ResultsOutput& o = out != nullptr ? *out : local;
  const bool built = buildResults(input, &o, error);
  if (o.markdown.empty()) return false;
  try {
    const fs::path parent = fs::path(input.report_path).parent_path();
    if (!parent.empty()) {
      std::error_code ec;
      fs::create_directories(parent, ec);
    }
  } catch (const std::exception& e) {
    setError(error, std::string("cannot create the report's folder: ") + e.what());
    return false;
  }
  std::string e;
  if (!writeTextFile(input.report_path, o.markdown, &e)) {
    setError(error, e);
    return false;
  }
  return built;
}

}  // namespace trench_finder::mission
