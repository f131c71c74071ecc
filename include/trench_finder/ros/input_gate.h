// Copyright 2026 trench_finder developers. Apache-2.0.
//
// The behavior node's gate for sensor messages, before anything reaches the
// core: a message in the wrong frame, with a non-finite field, older than the
// previous message of its topic (or a duplicate stamp), or older than
// max_age at the time it is checked is rejected and counted, never fed to the
// maps. ROS-free (the node passes frame ids and stamps), so it is tested in
// the default build.
#pragma once

#include <cstdint>
#include <string>

#include "trench_finder/core/time.h"

namespace trench_finder::ros1 {

enum class InputVerdict { kAccept, kWrongFrame, kNotFinite, kOutOfOrder, kStale };

constexpr const char* toString(InputVerdict v) noexcept {
  switch (v) {
    case InputVerdict::kAccept:
      return "accepted";
    case InputVerdict::kWrongFrame:
      return "wrong frame";
    case InputVerdict::kNotFinite:
      return "not finite";
    case InputVerdict::kOutOfOrder:
      return "out of order";
    case InputVerdict::kStale:
      return "stale";
  }
  return "?";
}

struct InputCounters {
  std::uint64_t accepted = 0;
  std::uint64_t wrong_frame = 0;
  std::uint64_t not_finite = 0;
  std::uint64_t out_of_order = 0;
  std::uint64_t stale = 0;

  InputCounters& operator+=(const InputCounters& o) noexcept {
    accepted += o.accepted;
    wrong_frame += o.wrong_frame;
    not_finite += o.not_finite;
    out_of_order += o.out_of_order;
    stale += o.stale;
    return *this;
  }
};

/// A frame id without a leading '/' (tf2 frame ids carry none; old tf ones did).
inline std::string normalizedFrame(const std::string& frame_id) {
  return !frame_id.empty() && frame_id.front() == '/' ? frame_id.substr(1) : frame_id;
}

class InputGate {
 public:
  /// `expected_frame`: the frame_id every message must carry; `max_age`: the largest
  /// accepted (now - stamp); a non-positive max_age disables the staleness check.
  InputGate(const std::string& expected_frame, core::Duration max_age)
      : frame_(normalizedFrame(expected_frame)), max_age_(max_age) {}

  /// Checks one message (checks in this order: frame, finite, order, age) and counts the
  /// verdict. An accepted stamp becomes the one later messages must follow.
  InputVerdict check(const std::string& frame_id, core::Time stamp, core::Time now,
                     bool all_finite) {
    InputVerdict v = InputVerdict::kAccept;
    if (normalizedFrame(frame_id) != frame_) {
      v = InputVerdict::kWrongFrame;
    } else if (!all_finite) {
      v = InputVerdict::kNotFinite;
    } else if (has_last_ && stamp <= last_) {
      v = InputVerdict::kOutOfOrder;
    } else if (max_age_.nanoseconds() > 0 && now - stamp > max_age_) {
      v = InputVerdict::kStale;
    }
    switch (v) {
      case InputVerdict::kAccept:
        ++counters_.accepted;
        has_last_ = true;
        last_ = stamp;
        break;
      case InputVerdict::kWrongFrame:
        ++counters_.wrong_frame;
        break;
      case InputVerdict::kNotFinite:
        ++counters_.not_finite;
        break;
      case InputVerdict::kOutOfOrder:
        ++counters_.out_of_order;
        break;
      case InputVerdict::kStale:
        ++counters_.stale;
        break;
    }
    return v;
  }

  [[nodiscard]] const InputCounters& counters() const noexcept { return counters_; }
  [[nodiscard]] const std::string& expectedFrame() const noexcept { return frame_; }

 private:
  std::string frame_;
  core::Duration max_age_;
  bool has_last_ = false;
  core::Time last_;
  InputCounters counters_;
};

}  // namespace trench_finder::ros1
