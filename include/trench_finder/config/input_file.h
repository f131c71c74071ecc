// Copyright 2026 trench_finder developers. Apache-2.0.
//
// Opening an input file safely, for every reader of one (behavior configs, mission and sweep
// files through config_yaml.h, the bathymetry loaders of sim/): only a regular file is read.
// A folder, a FIFO, a device or a socket given as a file is refused with a message naming the
// path, without blocking (a FIFO with no writer would block an ordinary open forever) and
// without reading it (a device may never end). No function here throws.
//
// Messages: "<path>: cannot open file" (no such file), "<path>: cannot open file (<reason>)"
// (permission denied, a name or component too long, ...), "<path>: cannot open file: a
// folder, not a regular file" (likewise a FIFO, a device, a socket), "<path>: cannot read
// file (<reason>)", "<path>: too large (N bytes, at most M)". Setup only.
#pragma once

#include <cstddef>
#include <string>

namespace trench_finder::config {

/// Largest input file read whole [bytes]: 256 MiB.
constexpr std::size_t kMaxInputFileBytes = std::size_t{256} << 20U;

/// "" when `path` names a regular file that can be opened for reading; else the message
/// (above), with `*missing` (when given) true when nothing is there (no such file or folder).
/// Opens and closes it (non-blocking), reads nothing.
[[nodiscard]] std::string inputFileProblem(const std::string& path, bool* missing = nullptr);

/// Reads the regular file `path` whole into `*text`: false with `*error` set (the messages
/// above) when it is not a regular file, cannot be opened or read, or is larger than
/// `max_bytes`.
[[nodiscard]] bool readInputFile(const std::string& path, std::string* text, std::string* error,
                                 std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace trench_finder::config
