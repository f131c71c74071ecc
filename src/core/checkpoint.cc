// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/core/checkpoint.h"

namespace trench_finder::core {
namespace {

constexpr std::array<std::uint8_t, 8> kMagic{{'T', 'F', 'C', 'K', 'P', 'T', 0, 1}};

template <class T>
void put(std::uint8_t* data, std::size_t offset, T v) noexcept {
  std::memcpy(data + offset, &v, sizeof v);
}
template <class T>
T get(const std::uint8_t* data, std::size_t offset) noexcept {
  T v{};
  std::memcpy(&v, data + offset, sizeof v);
  return v;
}

}  // namespace

const char* toString(CheckpointStatus s) noexcept {
  switch (s) {
    case CheckpointStatus::kOk:
      return "ok";
    case CheckpointStatus::kTooSmall:
      return "truncated: shorter than its header says";
    case CheckpointStatus::kNotACheckpoint:
      return "not a trench_finder checkpoint";
    case CheckpointStatus::kOtherVersion:
      return "written by another checkpoint format version";
    case CheckpointStatus::kOtherObject:
      return "a checkpoint of another kind of object";
    case CheckpointStatus::kOtherConfig:
      return "written under another configuration";
    case CheckpointStatus::kOtherLayout:
      return "written by another build or for other map sizes (its payload does not fit)";
    case CheckpointStatus::kCorrupt:
      return "corrupt (hash, size or value check failed)";
  }
  return "unknown";
}

void checkpointFields(CheckpointArchive& a, Pose2& p) noexcept {
  a.field(p.position_m);
  a.field(p.heading_rad);
}

std::uint64_t checkpointHash(const std::uint8_t* data, std::size_t n) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= data[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

void checkpointWriteHeader(std::uint8_t* data, std::uint32_t what, std::uint64_t config_tag,
                           std::uint64_t payload_bytes, Time time) noexcept {
  std::memcpy(data, kMagic.data(), kMagic.size());
  put(data, 8, kCheckpointFormatVersion);
  put(data, 12, what);
  put(data, 16, config_tag);
  put(data, 24, payload_bytes);
  put(data, 32, time.nanoseconds());
  put(data, 40, checkpointHash(data + kCheckpointHeaderBytes, payload_bytes));
}

CheckpointStatus checkpointInfo(const std::uint8_t* data, std::size_t size,
                                CheckpointInfo* info) noexcept {
  if (data == nullptr || size < kCheckpointHeaderBytes) {
    return size >= kMagic.size() && data != nullptr &&
                   std::memcmp(data, kMagic.data(), kMagic.size()) == 0
               ? CheckpointStatus::kTooSmall
               : CheckpointStatus::kNotACheckpoint;
  }
  if (std::memcmp(data, kMagic.data(), kMagic.size()) != 0) {
    return CheckpointStatus::kNotACheckpoint;
  }
  CheckpointInfo i;
  i.format_version = get<std::uint32_t>(data, 8);
  i.what = get<std::uint32_t>(data, 12);
  i.config_tag = get<std::uint64_t>(data, 16);
  i.payload_bytes = get<std::uint64_t>(data, 24);
  i.time = Time::fromNanoseconds(get<std::int64_t>(data, 32));
  if (info != nullptr) *info = i;
  if (i.format_version != kCheckpointFormatVersion) return CheckpointStatus::kOtherVersion;
  if (i.payload_bytes > size - kCheckpointHeaderBytes) return CheckpointStatus::kTooSmall;
  if (i.payload_bytes < size - kCheckpointHeaderBytes) return CheckpointStatus::kCorrupt;
  if (checkpointHash(data + kCheckpointHeaderBytes, i.payload_bytes) !=
      get<std::uint64_t>(data, 40)) {
    return CheckpointStatus::kCorrupt;
  }
  return CheckpointStatus::kOk;
}

CheckpointStatus checkpointCheck(const std::uint8_t* data, std::size_t size, std::uint32_t what,
                                 std::uint64_t config_tag, std::uint64_t payload_bytes,
                                 CheckpointInfo* info) noexcept {
  CheckpointInfo local;
  CheckpointInfo* out = info != nullptr ? info : &local;
  const CheckpointStatus s = checkpointInfo(data, size, out);
  if (s != CheckpointStatus::kOk) return s;
  if (out->what != what) return CheckpointStatus::kOtherObject;
  if (config_tag != 0 && out->config_tag != config_tag) return CheckpointStatus::kOtherConfig;
  if (out->payload_bytes != payload_bytes) return CheckpointStatus::kOtherLayout;
  return CheckpointStatus::kOk;
}

}  // namespace trench_finder::core
