// How much memory a job may still take, so that a photo too large for the machine is refused
// before it is decoded (issue 13, item 11) rather than failing, or swapping, halfway.
#pragma once

#include "core/result.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace vitrail {

// The least of: the kernel's estimate of memory available without swapping (MemAvailable),
// what the cgroup still allows (memory.max - memory.current, cgroup v2), and what the address
// space limit (ulimit -v) leaves.  nullopt when none of them can be read.
std::optional<std::uint64_t> available_memory_bytes();

// "2.6 GB", "480 MB".
std::string format_bytes(std::uint64_t bytes);

// Refuses, with an input error naming `path` and --max-pixels, a job on a `width` x `height`
// photo that needs about `bytes_per_pixel` per pixel plus `fixed_bytes` when less than that is
// available.  `doing` says what for ("segment", "render").
Status check_fits_in_memory(const std::string& path, int width, int height, double bytes_per_pixel,
                            std::uint64_t fixed_bytes, const std::string& doing, std::int64_t max_pixels);

} // namespace vitrail
