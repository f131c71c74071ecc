// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Checkpoints: the whole mutable state of an object (a BehaviorStack, or the
// simulator's models) written into a caller's byte buffer and read back, so a
// mission killed mid-way resumes with its maps, candidates, state machine,
// pattern progress and filters as they were.
//
// One function per class, `void checkpoint(CheckpointArchive& a) noexcept`,
// names each mutable member once (`a.field(member_)`); the same function sizes,
// saves, verifies and loads, so a member cannot be saved and forgotten on load.
// What a class was built with (its config, its grid geometry, pointers to its
// parts) is not saved: a checkpoint restores into an object built from the
// same configuration, and the sizes of its buffers are checked.
//
// The file layout (checkpointWrite / checkpointRead below; little-endian, the
// host's layout of its own members, so a checkpoint belongs to one build of
// one architecture, which the header's layout word checks):
//
//   bytes  0..7   magic "TFCKPT\0\1"
//   bytes  8..11  uint32 format version (kCheckpointFormatVersion)
//   bytes 12..15  uint32 what (the kind of object: kCheckpointWhatBehaviorStack, ...)
//   bytes 16..23  uint64 config tag (the caller's hash of the configuration used)
//   bytes 24..31  uint64 layout (payload size of an object of this configuration)
//   bytes 32..39  int64  time of the checkpoint [ns] (the last tick)
//   bytes 40..47  uint64 FNV-1a 64 hash of the payload
//   bytes 48..    the payload (the members, in checkpoint() order)
//
// The payload hash detects a damaged file; a checkpoint is otherwise trusted input, like the
// configuration: a crafted one with a valid hash is checked for its sizes, enumerations,
// booleans and the indices of the rings it restores, not for the sense of every value.
//
// Real-time: the archive writes into and reads from the caller's buffer only;
// nothing allocates, locks or throws. A restore is all or nothing: the payload
// is verified first (hash, sizes, enumerations in range), then loaded.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "trench_finder/core/geometry.h"
#include "trench_finder/core/time.h"

namespace trench_finder::core {

constexpr std::uint32_t kCheckpointFormatVersion = 1;
constexpr std::size_t kCheckpointHeaderBytes = 48;
constexpr std::uint32_t kCheckpointWhatBehaviorStack = 1;
constexpr std::uint32_t kCheckpointWhatSimulator = 2;

enum class CheckpointStatus : std::uint8_t {
  kOk,
  kTooSmall,        ///< the buffer is smaller than the checkpoint
  kNotACheckpoint,  ///< no magic: not a trench_finder checkpoint
  kOtherVersion,    ///< written by another format version
  kOtherObject,     ///< a checkpoint of another kind of object
  kOtherConfig,     ///< written under another configuration (config tag)
  kOtherLayout,     ///< another build or map size: the payload does not fit this object
  kCorrupt,         ///< the payload's hash, a size or an enumeration is wrong
};
const char* toString(CheckpointStatus s) noexcept;

/// What a checkpoint's header says (checkpointInfo()).
struct CheckpointInfo {
  std::uint32_t format_version = 0;
  std::uint32_t what = 0;
  std::uint64_t config_tag = 0;
  std::uint64_t payload_bytes = 0;
  Time time;  ///< the time of the checkpoint (its last tick)
};

class CheckpointArchive;

// The core's structs whose checkpoint layout is written field by field (they hold a Point2,
// an enumeration to check, a static string pointer or padding), defined in
// src/core/checkpoint_fields.cc. They are declared here, before CheckpointArchive::field(),
// so that every translation unit sees the same set: field() prefers them to a raw copy, and a
// struct with a pointer or padding is never saved as its bytes (a pointer would not survive a
// restart in another process; padding bytes would make two equal states' checkpoints differ).
struct SensedPoint;
struct Detection;
struct Blackboard;
struct TrenchFinderStatus;
struct StateTransition;
struct AdaptiveStatus;
struct AdaptiveTransition;
struct SearchStatus;
struct ArbiterResult;
struct TrackLine;
struct TrackHole;
struct PatternParams;
struct SpiralPath;
struct BoxPath;
struct WagonWheelPath;
struct CarrotState;
struct UnmappedRegion;
struct FeatureEnd;
struct Breadcrumb;
void checkpointFields(CheckpointArchive& a, Pose2& p) noexcept;
void checkpointFields(CheckpointArchive& a, SensedPoint& p) noexcept;
void checkpointFields(CheckpointArchive& a, Detection& d) noexcept;
void checkpointFields(CheckpointArchive& a, Blackboard& b) noexcept;
void checkpointFields(CheckpointArchive& a, TrenchFinderStatus& s) noexcept;
void checkpointFields(CheckpointArchive& a, StateTransition& t) noexcept;
void checkpointFields(CheckpointArchive& a, AdaptiveStatus& s) noexcept;  ///< not `state`
void checkpointFields(CheckpointArchive& a, AdaptiveTransition& t) noexcept;
void checkpointFields(CheckpointArchive& a, SearchStatus& s) noexcept;
void checkpointFields(CheckpointArchive& a, ArbiterResult& r) noexcept;  ///< not winner_name
void checkpointFields(CheckpointArchive& a, TrackLine& l) noexcept;
void checkpointFields(CheckpointArchive& a, TrackHole& h) noexcept;
void checkpointFields(CheckpointArchive& a, PatternParams& p) noexcept;
void checkpointFields(CheckpointArchive& a, SpiralPath& p) noexcept;
void checkpointFields(CheckpointArchive& a, BoxPath& p) noexcept;
void checkpointFields(CheckpointArchive& a, WagonWheelPath& p) noexcept;
void checkpointFields(CheckpointArchive& a, CarrotState& c) noexcept;
void checkpointFields(CheckpointArchive& a, UnmappedRegion& r) noexcept;
void checkpointFields(CheckpointArchive& a, FeatureEnd& e) noexcept;
void checkpointFields(CheckpointArchive& a, Breadcrumb& b) noexcept;

/// Sizes, saves, verifies or loads the members of an object; see the file comment.
class CheckpointArchive {
 public:
  enum class Mode : std::uint8_t { kSize, kSave, kVerify, kLoad };

  /// kSize: counts bytes only (data may be null).
  static CheckpointArchive sizer() noexcept { return CheckpointArchive(Mode::kSize, nullptr, 0); }
  static CheckpointArchive saver(std::uint8_t* data, std::size_t capacity) noexcept {
    return CheckpointArchive(Mode::kSave, data, capacity);
  }
  /// kVerify reads and checks without writing the object; kLoad writes it.
  static CheckpointArchive reader(Mode mode, const std::uint8_t* data, std::size_t size) noexcept {
    return CheckpointArchive(mode, const_cast<std::uint8_t*>(data), size);  // NOLINT: read only
  }

  [[nodiscard]] Mode mode() const noexcept { return mode_; }
  [[nodiscard]] bool loading() const noexcept { return mode_ == Mode::kLoad; }
  /// Bytes sized, written or read so far.
  [[nodiscard]] std::size_t bytes() const noexcept { return pos_; }
  /// False once a write overran the buffer, a read ran past its end or a check failed.
  [[nodiscard]] bool ok() const noexcept { return ok_; }
  void fail() noexcept { ok_ = false; }

  /// A member: a type with a free `checkpointFields(CheckpointArchive&, T&)` (declared above)
  /// or its own `checkpoint(CheckpointArchive&)` member writes itself field by field; any
  /// other plain value (arithmetic, enumeration, or a trivially copyable struct of such values
  /// without padding) is saved as its bytes.
  template <class T>
  void field(T& v) noexcept {
    if constexpr (std::is_same_v<T, bool>) {
      boolean(v);
    } else if constexpr (HasFields<T>::value) {
      checkpointFields(*this, v);
    } else if constexpr (HasMember<T>::value) {
      v.checkpoint(*this);
    } else {
      static_assert(isRaw<T>(), "a checkpoint member that is neither plain nor checkpointed");
      raw(&v, sizeof(T));
    }
  }
  void field(Point2& p) noexcept {
    double x = p.x();
    double y = p.y();
    field(x);
    field(y);
    if (mode_ == Mode::kLoad) p = Point2(x, y);
  }
  template <class T, std::size_t N>
  void field(std::array<T, N>& a) noexcept {
    if constexpr (isRaw<T>()) {
      raw(a.data(), sizeof(T) * N);
    } else {
      for (T& v : a) field(v);
    }
  }
  /// A buffer sized at construction: its size is saved and must match on load (no
  /// allocation: a checkpoint never resizes a buffer).
  template <class T>
  void field(std::vector<T>& v) noexcept {
    std::uint64_t n = v.size();
    if (mode_ == Mode::kSave || mode_ == Mode::kSize) {
      raw(&n, sizeof n);
    } else {
      std::uint64_t stored = 0;
      read(&stored, sizeof stored);
      if (stored != n) ok_ = false;
    }
    if (!ok_) return;
    if constexpr (isRaw<T>()) {
      raw(v.data(), sizeof(T) * v.size());
    } else {
      for (T& x : v) field(x);
    }
  }
  /// An enumeration whose values are 0 .. count - 1 (checked on load).
  template <class E>
  void enumeration(E& e, int count) noexcept {
    static_assert(std::is_enum_v<E>);
    auto u = static_cast<std::int32_t>(e);
    if (mode_ == Mode::kSize || mode_ == Mode::kSave) {
      raw(&u, sizeof u);
      return;
    }
    read(&u, sizeof u);
    if (u < 0 || u >= count) ok_ = false;
    if (ok_ && mode_ == Mode::kLoad) e = static_cast<E>(u);
  }
  /// An integer that indexes or counts into a buffer: lo <= v <= hi is checked on load
  /// (so that a crafted checkpoint cannot index outside a ring).
  template <class T>
  void bounded(T& v, T lo, T hi) noexcept {
    static_assert(std::is_integral_v<T>);
    T u = v;
    if (mode_ == Mode::kSize || mode_ == Mode::kSave) {
      raw(&u, sizeof u);
      return;
    }
    read(&u, sizeof u);
    if (u < lo || u > hi) ok_ = false;
    if (ok_ && mode_ == Mode::kLoad) v = u;
  }
  /// A bool, saved as one byte 0 or 1 (anything else fails the load).
  void boolean(bool& b) noexcept {
    std::uint8_t u = b ? 1 : 0;
    if (mode_ == Mode::kSize || mode_ == Mode::kSave) {
      raw(&u, 1);
      return;
    }
    read(&u, 1);
    if (u > 1) ok_ = false;
    if (ok_ && mode_ == Mode::kLoad) b = u == 1;
  }
  /// `n` bytes at `p`, saved or loaded as they are.
  void raw(void* p, std::size_t n) noexcept {
    if (n == 0) return;  // an empty buffer's data() may be null, which memcpy may not take
    switch (mode_) {
      case Mode::kSize:
        pos_ += n;
        break;
      case Mode::kSave:
        if (n > cap_ - pos_ || pos_ > cap_) {
          ok_ = false;
          pos_ = cap_ + 1;
          return;
        }
        std::memcpy(data_ + pos_, p, n);
        pos_ += n;
        break;
      case Mode::kVerify:
        skip(n);
        break;
      case Mode::kLoad:
        read(p, n);
        break;
    }
  }

 private:
  CheckpointArchive(Mode mode, std::uint8_t* data, std::size_t capacity) noexcept
      : mode_(mode), data_(data), cap_(capacity) {}
  template <class T, class = void>
  struct HasFields : std::false_type {};
  template <class T>
  struct HasFields<T, std::void_t<decltype(checkpointFields(std::declval<CheckpointArchive&>(),
                                                            std::declval<T&>()))>>
      : std::true_type {};
  template <class T, class = void>
  struct HasMember : std::false_type {};
  template <class T>
  struct HasMember<
      T, std::void_t<decltype(std::declval<T&>().checkpoint(std::declval<CheckpointArchive&>()))>>
      : std::true_type {};
  void skip(std::size_t n) noexcept {
    if (!ok_ || n > cap_ - pos_) {
      ok_ = false;
      return;
    }
    pos_ += n;
  }
  void read(void* p, std::size_t n) noexcept {
    if (!ok_ || n > cap_ - pos_) {
      ok_ = false;
      return;
    }
    std::memcpy(p, data_ + pos_, n);
    pos_ += n;
  }

  /// Saved as its bytes: trivially copyable, no pointer, no bool, not checkpointed field
  /// by field.
  template <class T>
  static constexpr bool isRaw() noexcept {
    return std::is_trivially_copyable_v<T> && !std::is_pointer_v<T> && !std::is_same_v<T, bool> &&
           !HasFields<T>::value && !HasMember<T>::value;
  }

  Mode mode_;
  std::uint8_t* data_;
  std::size_t cap_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

/// FNV-1a 64 of `n` bytes.
std::uint64_t checkpointHash(const std::uint8_t* data, std::size_t n) noexcept;

/// Writes the header for a payload already at data + kCheckpointHeaderBytes (of
/// `payload_bytes`); the buffer must hold kCheckpointHeaderBytes + payload_bytes.
void checkpointWriteHeader(std::uint8_t* data, std::uint32_t what, std::uint64_t config_tag,
                           std::uint64_t payload_bytes, Time time) noexcept;

/// Reads and checks a checkpoint's header (magic, version, size, payload hash) into `info`.
CheckpointStatus checkpointInfo(const std::uint8_t* data, std::size_t size,
                                CheckpointInfo* info) noexcept;

/// checkpointInfo() plus what the reader expects: the object, the config tag (0: any)
/// and the payload size of its own layout.
CheckpointStatus checkpointCheck(const std::uint8_t* data, std::size_t size, std::uint32_t what,
                                 std::uint64_t config_tag, std::uint64_t payload_bytes,
                                 CheckpointInfo* info) noexcept;

/// Saves `object` (anything with checkpoint(CheckpointArchive&)) with a header into
/// `data`; returns the bytes written, or 0 when `capacity` is too small
/// (checkpointBytes(object) is the size needed).
template <class T>
std::size_t checkpointBytes(T& object) noexcept {
  CheckpointArchive a = CheckpointArchive::sizer();
  object.checkpoint(a);
  return kCheckpointHeaderBytes + a.bytes();
}
template <class T>
std::size_t checkpointSave(T& object, std::uint32_t what, std::uint64_t config_tag, Time time,
                           std::uint8_t* data, std::size_t capacity) noexcept {
  if (data == nullptr || capacity < kCheckpointHeaderBytes) return 0;
  CheckpointArchive a =
      CheckpointArchive::saver(data + kCheckpointHeaderBytes, capacity - kCheckpointHeaderBytes);
  object.checkpoint(a);
  if (!a.ok()) return 0;
  checkpointWriteHeader(data, what, config_tag, a.bytes(), time);
  return kCheckpointHeaderBytes + a.bytes();
}
/// Restores `object` from a checkpoint; the object is unchanged unless kOk.
template <class T>
CheckpointStatus checkpointRestore(T& object, std::uint32_t what, std::uint64_t config_tag,
                                   const std::uint8_t* data, std::size_t size,
                                   CheckpointInfo* info = nullptr) noexcept {
  CheckpointInfo local;
  CheckpointInfo* out = info != nullptr ? info : &local;
  const std::size_t payload = checkpointBytes(object) - kCheckpointHeaderBytes;
  const CheckpointStatus s = checkpointCheck(data, size, what, config_tag, payload, out);
  if (s != CheckpointStatus::kOk) return s;
  const std::uint8_t* body = data + kCheckpointHeaderBytes;
  CheckpointArchive verify =
      CheckpointArchive::reader(CheckpointArchive::Mode::kVerify, body, payload);
  object.checkpoint(verify);
  if (!verify.ok() || verify.bytes() != payload) return CheckpointStatus::kCorrupt;
  CheckpointArchive load = CheckpointArchive::reader(CheckpointArchive::Mode::kLoad, body, payload);
  object.checkpoint(load);
  return load.ok() ? CheckpointStatus::kOk : CheckpointStatus::kCorrupt;
}

}  // namespace trench_finder::core
