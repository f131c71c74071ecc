// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The drift estimator on synthetic missions: a vehicle dead-reckoning through a current it
// cannot sense, over bottoms with and without the slopes that make the current observable.
#include "trench_finder/core/drift_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace trench_finder::core {
namespace {

using Bottom = double (*)(const Point2&);

double rolling(const Point2& p) {  // slopes every way: the current is observable
  return 8.0 + 3.0 * std::sin(p.x() / 80.0) * std::cos(p.y() / 60.0) + 0.002 * p.x();
}
double flat(const Point2& /*p*/) { return 8.0; }
double trench(const Point2& p) {  // depth varies East-West only
  const double d = (p.x() - 300.0) / 60.0;
  return 3.0 + 8.0 * std::exp(-0.5 * d * d);
}

struct Flight {
  Point2 true_current{0.0, 0.0};
  Point2 end_truth{0.0, 0.0};
  Point2 end_dr{0.0, 0.0};
  Time end;
};

constexpr double kTickS = 0.2;

/// A vehicle flying 1 m/s legs through a current it cannot sense; every tick the estimator
/// gets the bottom depth under the true position (+ noise) at the dead-reckoned one.
struct Vehicle {
  Point2 truth;
  Point2 dr;
  Point2 current;
  Time t;

  /// Tick `k` along the unit heading `h`.
  void step(DriftEstimator& est, Bottom bottom, const Point2& h, std::int64_t k,
            std::normal_distribution<double>& noise, std::mt19937_64& rng) {
    dr += h * kTickS;
    truth += (h + current) * kTickS;
    t = Time::fromNanoseconds(k * 200'000'000LL);
    est.addSample(t, dr, bottom(truth) + noise(rng));
    (void)est.update(t);
  }
  [[nodiscard]] Flight flight() const { return Flight{current, truth, dr, t}; }
};

/// `hours` of 1 m/s legs between seeded waypoints in a 600 m square (in dead reckoning),
/// through `current`; the estimator gets the bottom depth (+ noise) every 0.2 s.
Flight fly(DriftEstimator& est, Bottom bottom, const Point2& current, double hours,
           std::uint64_t seed = 3) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> box(0.0, 600.0);
  std::normal_distribution<double> noise(0.0, 0.02);
  Vehicle v{Point2(300.0, 300.0), Point2(300.0, 300.0), current, Time()};
  Point2 goal(box(rng), box(rng));
  const auto ticks = static_cast<std::int64_t>(hours * 3600.0 / kTickS);
  for (std::int64_t k = 1; k <= ticks; ++k) {
    if ((goal - v.dr).norm() < 5.0) goal = Point2(box(rng), box(rng));
    v.step(est, bottom, (goal - v.dr).normalized(), k, noise, rng);
  }
  return v.flight();
}

double bank(const Point2& p) {  // deep to the West, shoaling to 2 m across x = 500 m
  return 2.0 + 8.0 / (1.0 + std::exp((p.x() - 500.0) / 80.0));
}

/// A vehicle pressed against a bank by the current (Mission 3 as printed): 2.5 h North in
/// deep water (a track that never crosses itself), then 1.5 h against the bank: East across
/// the slope, 40 s back West where the bottom is shallower than 5 m, East again, working
/// North and South along the bank in turn. Its passes cross only those minutes older.
Flight bounce(DriftEstimator& est, const Point2& current) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.04);  // a rough bottom
  const Point2 start(300.0, -9000.0);
  Vehicle v{start, start, current, Time()};
  double away_s = 0.0;
  const auto ticks = static_cast<std::int64_t>(4.0 * 3600.0 / kTickS);
  const auto deep = static_cast<std::int64_t>(2.5 * 3600.0 / kTickS);
  for (std::int64_t k = 1; k <= ticks; ++k) {
    double heading = 0.5 * kPi;
    if (k > deep) {
      // North for 15 min, then South for 15 min, and so on.
      const double north = (k * 200 / 900'000) % 2 == 0 ? 1.0 : -1.0;
      if (away_s <= 0.0 && bank(v.truth) < 5.0) away_s = 40.0;
      heading = away_s > 0.0 ? kPi - 0.6 * north : 0.6 * north;
      away_s -= kTickS;
    }
    v.step(est, bank, Point2(std::cos(heading), std::sin(heading)), k, noise, rng);
  }
  return v.flight();
}

DriftEstimator make() {
  DriftEstimator e;
  e.init(DriftConfig{}, Time());
  return e;
}

TEST(DriftEstimator, GivenARollingBottomAndAWeakCurrentThenTheCurrentIsFoundAndTheDriftRemoved) {
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    DriftEstimator e = make();
    const Flight r = fly(e, rolling, Point2(0.011, 0.004), 4.0, seed);
    const DriftEstimate& d = e.estimate();
    EXPECT_TRUE(d.observable) << "seed " << seed << ": locked " << d.locked << ", "
                              << d.observable_directions << " directions, " << d.crossovers
                              << " crossovers, rms " << d.rms_residual_m << " m, sigma "
                              << d.sigmaMax_mps();
    EXPECT_LT((d.current_mps - r.true_current).norm(), 0.002)
        << "seed " << seed << ": " << d.current_mps.transpose() << " (sigma " << d.sigmaMax_mps()
        << ", " << d.crossovers << " crossovers)";
    const double raw_error = (r.end_dr - r.end_truth).norm();
    const double corrected_error = (r.end_dr + e.offset_m(r.end) - r.end_truth).norm();
    EXPECT_GT(raw_error, 150.0);
    EXPECT_LT(corrected_error, 25.0) << "seed " << seed << ": raw " << raw_error;
  }
}

TEST(DriftEstimator, GivenTheSameSamplesThenTheSameEstimate) {
  DriftEstimator a = make();
  DriftEstimator b = make();
  (void)fly(a, rolling, Point2(0.02, -0.01), 2.0);
  (void)fly(b, rolling, Point2(0.02, -0.01), 2.0);
  EXPECT_EQ(a.estimate().current_mps, b.estimate().current_mps);
  EXPECT_EQ(a.estimate().crossovers, b.estimate().crossovers);
}

TEST(DriftEstimator, GivenTheStrongPrintedCurrentThenTheCoarseSearchFindsItToo) {
  DriftEstimator e = make();
  const Flight r = fly(e, rolling, Point2(0.11, 0.004), 3.0);
  const DriftEstimate& d = e.estimate();
  EXPECT_TRUE(d.observable);
  EXPECT_LT((d.current_mps - r.true_current).norm(), 0.003) << d.current_mps.transpose();
}

TEST(DriftEstimator, GivenNoCurrentThenItReportsNoDriftWithinItsUncertainty) {
  DriftEstimator e = make();
  const Flight r = fly(e, rolling, Point2(0.0, 0.0), 3.0);
  const DriftEstimate& d = e.estimate();
  // What it corrects is within its uncertainty, and small.
  const Point2 corrected_current = d.observable_projection * d.current_mps;
  EXPECT_LT(corrected_current.norm(), 3.0 * d.sigmaMax_mps() + 0.0005)
      << d.current_mps.transpose() << ", " << d.observable_directions << " directions";
  EXPECT_LT(e.offset_m(r.end).norm(), 10.0);
}

TEST(DriftEstimator, GivenAFlatBottomThenNothingIsObservableAndNothingCorrected) {
  DriftEstimator e = make();
  const Flight r = fly(e, flat, Point2(0.011, 0.004), 3.0);
  EXPECT_FALSE(e.estimate().observable);
  EXPECT_EQ(e.estimate().observable_directions, 0);
  EXPECT_EQ(e.offset_m(r.end), Point2(0.0, 0.0));
}

TEST(DriftEstimator, GivenAStraightTrenchThenOnlyTheAcrossTrenchComponentIsCorrected) {
  DriftEstimator e = make();
  const Flight r = fly(e, trench, Point2(0.011, 0.004), 4.0);
  const DriftEstimate& d = e.estimate();
  EXPECT_FALSE(d.observable);
  EXPECT_EQ(d.observable_directions, 1);
  const Point2 off = e.offset_m(r.end);
  const Point2 drift = r.end_truth - r.end_dr;
  EXPECT_LT(std::fabs(off.y()), 5.0) << "nothing along the trench's axis";
  EXPECT_LT(std::fabs(drift.x() - off.x()), 15.0) << "across: " << drift.x() << " vs " << off.x();
}

TEST(DriftEstimator, GivenCrossingsOnlyOfPassesMinutesApartThenTheAcrossBankDriftIsCorrected) {
  // The probe of a direction moves the crossings by its shift at the lag they span, not at
  // the store's whole span: here minutes of hours. Judged at the whole span, the across-bank
  // direction looked unconstrained and nothing was corrected (Mission 3 as printed on the
  // basin, starts 7 and 8, stayed pressed against the East bank that way).
  // Not asserted: the along-bank part of the correction. On this rough bottom the gradients
  // solved at the crossovers tilt the corrected direction by about 0.1 rad, and the
  // unconstrained along-bank current leaks through it (about 1 km over the 1.5 h here).
  DriftEstimator e = make();
  const Flight r = bounce(e, Point2(0.11, 0.004));
  const DriftEstimate& d = e.estimate();
  EXPECT_TRUE(d.locked);
  EXPECT_GE(d.observable_directions, 1) << d.current_mps.transpose();
  const Point2 off = e.offset_m(r.end);
  const Point2 drift = r.end_truth - r.end_dr;
  EXPECT_GT(drift.x(), 1000.0);
  EXPECT_LT(std::fabs(drift.x() - off.x()), 50.0) << "across: " << drift.x() << " vs " << off.x();
}

}  // namespace
}  // namespace trench_finder::core
