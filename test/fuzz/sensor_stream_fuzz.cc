// Copyright 2026 trench_finder developers. Apache-2.0.
//
// libFuzzer target: the sensor stream into core::BehaviorStack (core/behavior_stack.h). The
// bytes decode into a configuration (the adaptive kind, the detection type and mode, the
// tracker, the escape, the depth envelope) and a sequence of operations: navigation and
// altimeter samples with any values (NaN, infinities, 1e300, DBL_MAX, denormals, -0),
// stamps that go backwards, repeat or jump by hours to years, bursts of up to 64 samples
// between two ticks, ticks at repeated or earlier times, and stretches of plausible flight
// (a small kinematic vehicle obeying the stack's commands over a corrugated bottom whose
// 7 m contour runs through the start, so that features are detected and followed).
//
// Properties (an abort otherwise):
//  - a sample is accepted exactly when sensor_processor.h says it is (finite values, positions
//    and depth within kMaxNavigationCoordinateM and speed within kMaxNavigationSpeedMps, an
//    altitude within [min_valid, max_valid], a stamp not older than the stream's last
//    accepted one, a navigation estimate before the first altimeter sample, no dropout; the
//    jump and outlier gates are off, their defaults);
//  - invalid samples change nothing: a second stack fed only the samples the first accepted
//    gives the same command on every tick and the same visitation and feature maps (so no
//    feature cell or contour cell ever comes from an invalid sample);
//  - every command is finite (heading, speed, depth), the speed within [0, 10] m/s and the
//    depth not negative;
//  - every feature cell lies on the map and is a visited cell.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "fuzz/fuzz_support.h"
#include "trench_finder/core/behavior_stack.h"
#include "trench_finder/core/validate.h"

namespace tf = trench_finder;
using tf::core::AltimeterSample;
using tf::core::ArbiterResult;
using tf::core::BehaviorStack;
using tf::core::NavigationSample;
using tf::core::Time;
using tf::fuzz::require;

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  [[nodiscard]] bool empty() const { return pos_ >= size_; }
  std::uint8_t u8() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8U)); }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

// A value in [lo, hi], or one of the values sensors and drivers produce when they fail.
double value(Bytes& b, double lo, double hi) {
  const std::uint8_t sel = b.u8();
  switch (sel % 24) {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return std::numeric_limits<double>::infinity();
    case 2:
      return -std::numeric_limits<double>::infinity();
    case 3:
      return 1e300;
    case 4:
      return -1e300;
    case 5:
      return std::numeric_limits<double>::max();
    case 6:
      return std::numeric_limits<double>::denorm_min();
    case 7:
      return -0.0;
    case 8:
      return 1e9;
    case 9:
      return -1e9;
    default:
      return lo + (hi - lo) * static_cast<double>(b.u16()) / 65535.0;
  }
}

constexpr std::int64_t kSecond = 1000000000;
constexpr std::int64_t kClockLimit = std::int64_t{1} << 61;  // |stamps| stay below: no overflow

// A stamp offset [ns]: mostly small steps, sometimes back in time, sometimes far ahead.
std::int64_t offset(Bytes& b) {
  const std::uint8_t sel = b.u8();
  switch (sel % 16) {
    case 0:
      return 0;
    case 1:
      return -1;
    case 2:
      return -kSecond;
    case 3:
      return -3600 * kSecond;
    case 4:
      return 3600 * kSecond;
    case 5:
      return 86400 * kSecond;
    case 6:
      return 365 * 86400 * kSecond;
    case 7:
      return -365 * 86400 * kSecond;
    default:
      return static_cast<std::int64_t>(b.u16()) * 1000000;  // 0 .. 65 s
  }
}

std::int64_t clampClock(std::int64_t t) { return std::max(-kClockLimit, std::min(kClockLimit, t)); }

tf::core::TrenchFinderConfig configFrom(std::uint8_t b) {
  tf::core::TrenchFinderConfig c;
  c.adaptive.kind = static_cast<tf::core::BehaviorKind>(b & 3U);
  if ((b & 4U) != 0) {
    c.detection.type = tf::core::DetectionType::kGradient;
    c.detection.threshold = 0.02;
    c.detection.dead_band = 0.001;
  }
  c.detection.mode = static_cast<tf::core::FeatureMode>(((b >> 3U) & 3U) % 3U);
  if ((b & 32U) != 0) c.planner.tracking = tf::core::TrackingMode::kPaper;
  if ((b & 64U) != 0) c.safety.escape = tf::core::EscapeMode::kRetrace;
  if ((b & 128U) != 0) c.safety.depth_envelope = false;
  c.mission.vehicle_depth_m = 2.0;
  // A 600 m x 600 m zone round the search origin (60 x 60 cells): small maps, fast executions.
  const tf::core::Point2 o = c.mission.search_origin_m;
  c.mission.zone = tf::core::Box2{o.x() - 300.0, o.y() - 300.0, o.x() + 300.0, o.y() + 300.0};
  return c;
}

// The validity rule of sensor_processor.h, kept independently of it.
struct Mirror {
  bool has_nav = false;
  bool has_alt = false;
  std::int64_t last_nav = 0;
  std::int64_t last_alt = 0;
  double min_alt = 0.0;
  double max_alt = 0.0;

  bool navigation(const NavigationSample& s) {
    const double kMaxM = tf::core::kMaxNavigationCoordinateM;
    const bool ok = std::isfinite(s.pose.position_m.x()) && std::isfinite(s.pose.position_m.y()) &&
                    std::isfinite(s.pose.heading_rad) && std::isfinite(s.vehicle_depth_m) &&
                    std::isfinite(s.speed_mps) && std::fabs(s.pose.position_m.x()) <= kMaxM &&
                    std::fabs(s.pose.position_m.y()) <= kMaxM &&
                    std::fabs(s.vehicle_depth_m) <= kMaxM &&
                    std::fabs(s.speed_mps) <= tf::core::kMaxNavigationSpeedMps &&
                    (!has_nav || s.stamp.nanoseconds() >= last_nav);
    if (ok) has_nav = true, last_nav = s.stamp.nanoseconds();
    return ok;
  }
  bool altimeter(const AltimeterSample& s) {
    const bool ok = s.valid && std::isfinite(s.altitude_m) && s.altitude_m >= min_alt &&
                    s.altitude_m <= max_alt && (!has_alt || s.stamp.nanoseconds() >= last_alt) &&
                    has_nav;
    if (ok) has_alt = true, last_alt = s.stamp.nanoseconds();
    return ok;
  }
};

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void compare(const ArbiterResult& a, const ArbiterResult& b) {
  require(a.has_command == b.has_command && a.winner == b.winner && a.rejected == b.rejected &&
              a.active_mask == b.active_mask,
          "an invalid sample changed the arbiter's result");
  require(sameBits(a.command.heading_rad, b.command.heading_rad) &&
              sameBits(a.command.speed_mps, b.command.speed_mps) &&
              sameBits(a.command.depth_m, b.command.depth_m),
          "an invalid sample changed the command");
  if (a.has_command) {
    require(std::isfinite(a.command.heading_rad) && std::isfinite(a.command.speed_mps) &&
                std::isfinite(a.command.depth_m),
            "a non-finite command");
    require(a.command.speed_mps >= 0.0 && a.command.speed_mps <= 10.0,
            "a command speed out of range");
    require(a.command.depth_m >= 0.0, "a negative command depth");
  }
}

void compareMaps(const BehaviorStack& a, const BehaviorStack& b) {
  const tf::core::FeatureMaps& ma = a.adaptive().adaptiveMaps();
  const tf::core::FeatureMaps& mb = b.adaptive().adaptiveMaps();
  require(ma.featureCount() == mb.featureCount() && ma.visitedCount() == mb.visitedCount() &&
              ma.version() == mb.version(),
          "an invalid sample changed the maps");
}

// The corrugated bottom [m]: its 7 m contour runs through the start (x0), lines every 40*pi m.
double bottomDepth(double x, double x0) { return 7.0 + 3.0 * std::sin((x - x0) / 40.0); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes b(data, size);
  const tf::core::TrenchFinderConfig cfg = configFrom(b.u8());
  require(tf::core::validate(cfg).empty(), "the fuzz configuration is invalid");
  BehaviorStack full(cfg);   // every sample
  BehaviorStack clean(cfg);  // the samples the first one accepted
  Mirror mirror;
  mirror.min_alt = cfg.sensor.min_valid_altitude_m;
  mirror.max_alt = cfg.sensor.max_valid_altitude_m;

  const std::int64_t period = full.period().nanoseconds();
  std::int64_t clock = kSecond;  // sample time
  std::int64_t now = 0;          // tick time
  // The plant of the flight stretches.
  const tf::core::Point2 start = cfg.mission.search_origin_m;
  double x = start.x();
  double y = start.y();
  double heading = 0.0;
  double speed = 1.0;
  double depth = cfg.mission.vehicle_depth_m;
  int ticks = 0;
  constexpr int kMaxTicks = 800;  // 80 s of mission at 10 Hz

  const auto nav = [&](const NavigationSample& s) {
    const bool expect = mirror.navigation(s);
    const bool got = full.addNavigation(s);
    require(got == expect, "a navigation sample accepted against sensor_processor.h's rule");
    if (got) require(clean.addNavigation(s), "the clean stack rejected a valid navigation sample");
  };
  const auto alt = [&](const AltimeterSample& s) {
    const bool expect = mirror.altimeter(s);
    const bool got = full.addAltimeter(s);
    require(got == expect, "an altimeter sample accepted against sensor_processor.h's rule");
    if (got) require(clean.addAltimeter(s), "the clean stack rejected a valid altimeter sample");
  };
  const auto tick = [&](std::int64_t at) {
    ++ticks;
    const ArbiterResult ra = full.tick(Time::fromNanoseconds(at));
    const ArbiterResult rb = clean.tick(Time::fromNanoseconds(at));
    compare(ra, rb);
    compareMaps(full, clean);
    if (ra.has_command && !ra.rejected) {
      heading = ra.command.heading_rad;
      speed = std::min(ra.command.speed_mps, 3.0);
      depth = ra.command.depth_m;
    }
  };

  while (!b.empty() && ticks < kMaxTicks) {
    const std::uint8_t op = b.u8();
    switch (op % 8) {
      case 0:
      case 6: {  // a navigation sample, any values (6: plausible but for one field)
        NavigationSample s;
        clock = clampClock(clock + offset(b));
        s.stamp = Time::fromNanoseconds(clock);
        const bool glitch = op % 8 == 6;
        const std::uint8_t which = b.u8();
        s.pose.position_m = tf::core::Point2(glitch && which % 5 != 0 ? x : value(b, -5000, 5000),
                                             glitch && which % 5 != 1 ? y : value(b, -5000, 5000));
        s.pose.heading_rad = glitch && which % 5 != 2 ? heading : value(b, -10.0, 10.0);
        s.vehicle_depth_m = glitch && which % 5 != 3 ? depth : value(b, -5.0, 60.0);
        s.speed_mps = glitch && which % 5 != 4 ? speed : value(b, -1.0, 5.0);
        nav(s);
        break;
      }
      case 1:
      case 7: {  // an altimeter sample (7: with a dropout flag)
        AltimeterSample s;
        clock = clampClock(clock + offset(b));
        s.stamp = Time::fromNanoseconds(clock);
        s.altitude_m = value(b, -5.0, 60.0);
        s.valid = op % 8 == 1 || (b.u8() & 1U) != 0;
        alt(s);
        break;
      }
      case 2: {  // a tick: on time, repeated, late or early
        const std::uint8_t k = b.u8();
        if (k == 0) {
          // the same time again
        } else if (k == 255) {
          now -= period;
        } else if (k >= 250) {
          now += offset(b);
        } else {
          now += period * static_cast<std::int64_t>(1 + k % 8);
        }
        now = clampClock(now);
        tick(now);
        break;
      }
      case 3: {  // a burst of altimeter samples between two ticks
        const int n = 1 + b.u8() % 64;
        const std::int64_t step = b.u8() % 4 == 0 ? 0 : 1000000;  // equal stamps, or 1 ms apart
        const double base = value(b, 0.0, 20.0);
        for (int i = 0; i < n; ++i) {
          AltimeterSample s;
          clock = clampClock(clock + step);
          s.stamp = Time::fromNanoseconds(clock);
          s.altitude_m = base + 0.01 * i;
          alt(s);
        }
        break;
      }
      case 4: {  // flight: the vehicle obeys the commands, the sensors read true values
        const int n = 1 + b.u8() % 128;
        for (int i = 0; i < n && ticks < kMaxTicks; ++i) {
          const double dt = static_cast<double>(period) * 1e-9;
          x += speed * std::cos(heading) * dt;
          y += speed * std::sin(heading) * dt;
          if (!std::isfinite(x) || !std::isfinite(y)) x = start.x(), y = start.y();
          now = clampClock(now + period);
          clock = std::max(clock, now);
          NavigationSample s;
          s.stamp = Time::fromNanoseconds(clock);
          s.pose = tf::core::Pose2{tf::core::Point2(x, y), heading};
          s.vehicle_depth_m = depth;
          s.speed_mps = speed;
          nav(s);
          AltimeterSample a;
          a.stamp = s.stamp;
          a.altitude_m = bottomDepth(x, start.x()) - depth;
          alt(a);
          tick(now);
        }
        break;
      }
      case 5:  // the sample clock jumps
        clock = clampClock(clock + offset(b));
        break;
      default:
        break;
    }
  }
  // The maps in full: the same cells, every feature cell on the map and visited.
  const tf::core::FeatureMaps& ma = full.adaptive().adaptiveMaps();
  const tf::core::FeatureMaps& mb = clean.adaptive().adaptiveMaps();
  require(ma.featureLayer() == mb.featureLayer() && ma.visitLayer() == mb.visitLayer(),
          "an invalid sample changed a map cell");
  const std::vector<std::uint8_t>& features = ma.featureLayer();
  const std::vector<std::uint16_t>& visits = ma.visitLayer();
  require(features.size() == visits.size(), "the map layers differ in size");
  for (std::size_t i = 0; i < features.size(); ++i) {
    if (features[i] != 0) require(visits[i] != 0, "a feature cell that was never visited");
  }
  return 0;
}
