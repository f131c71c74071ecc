// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Embeds the installed core as vehicle firmware would: Table I defaults, validate(), one
// BehaviorStack ticked at its period with navigation and altimeter samples from a small
// kinematic vehicle over an analytic bottom whose 7 m contour runs North-South at x = 800 m
// (bottom depth 5 m + 0.02 m/m east of x = 700 m). Exit 0 when the behavior found the contour
// and mapped feature cells within 30 simulated minutes, 1 otherwise (with the reason).
#include <cmath>
#include <cstdio>

#include "trench_finder/core/behavior_stack.h"
#include "trench_finder/core/validate.h"

namespace core = trench_finder::core;

namespace {

double bottomDepth_m(double x_m) { return 5.0 + 0.02 * (x_m - 700.0); }

}  // namespace

int main() {
  core::TrenchFinderConfig cfg;  // Table I
  if (!core::validate(cfg).empty()) {
    std::puts("consumer: the default configuration does not validate");
    return 1;
  }
  core::BehaviorStack stack(cfg);
  const double dt_s = stack.period().seconds();
  double x_m = 700.0;  // Table I's search origin [800N, 700E]
  double y_m = 800.0;
  double heading_rad = 0.0;  // East
  double speed_mps = 0.0;
  constexpr double kMaxYawRateRadps = 0.2;  // 1 m/s, ~5 m turning radius
  const double vehicle_depth_m = cfg.mission.vehicle_depth_m;
  int rejected = 0;
  for (int k = 1; k <= 18000; ++k) {  // 30 min at 10 Hz
    const core::Time now = core::Time::fromSeconds(k * dt_s);
    core::NavigationSample nav;
    nav.stamp = now;
    nav.pose.position_m = core::Point2(x_m, y_m);
    nav.pose.heading_rad = heading_rad;
    nav.vehicle_depth_m = vehicle_depth_m;
    nav.speed_mps = speed_mps;
    if (!stack.addNavigation(nav)) ++rejected;
    if (k % 2 == 0) {  // a 5 Hz altimeter
      core::AltimeterSample alt;
      alt.stamp = now;
      alt.altitude_m = bottomDepth_m(x_m) - vehicle_depth_m;
      if (!stack.addAltimeter(alt)) ++rejected;
    }
    const core::ArbiterResult r = stack.tick(now);
    if (!r.has_command) continue;
    constexpr double kTwoPi = 6.283185307179586;
    const double error = std::remainder(r.command.heading_rad - heading_rad, kTwoPi);
    const double max_step = kMaxYawRateRadps * dt_s;
    heading_rad += error > max_step ? max_step : (error < -max_step ? -max_step : error);
    speed_mps = r.command.speed_mps;
    x_m += speed_mps * std::cos(heading_rad) * dt_s;
    y_m += speed_mps * std::sin(heading_rad) * dt_s;
  }
  const int features = stack.adaptive().adaptiveMaps().featureCount();
  const int visited = stack.adaptive().adaptiveMaps().visitedCount();
  std::printf(
      "consumer: %d feature cells, %d visited cells, %d samples rejected, at (%.0f E, %.0f N)\n",
      features, visited, rejected, x_m, y_m);
  if (rejected != 0) return 1;
  return features >= 10 && visited > features ? 0 : 1;
}
