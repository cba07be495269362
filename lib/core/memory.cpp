#include "core/memory.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

namespace vitrail {
namespace {

std::optional<std::uint64_t> read_number(const std::string& path) {
  std::ifstream f(path);
  std::string word;
  if (!(f >> word) || word == "max") return std::nullopt;
  try {
    return static_cast<std::uint64_t>(std::stoull(word));
  } catch (...) {
    return std::nullopt;
  }
}

std::optional<std::uint64_t> mem_available() {
  std::ifstream f("/proc/meminfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("MemAvailable:", 0) == 0) {
      std::istringstream in(line.substr(13));
      std::uint64_t kb = 0;
      if (in >> kb) return kb * 1024;
    }
  return std::nullopt;
}

// The cgroup (v2) this process is in: "0::/path" in /proc/self/cgroup.
std::optional<std::uint64_t> cgroup_room() {
  std::ifstream f("/proc/self/cgroup");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("0::", 0) != 0) continue;
    const std::string dir = "/sys/fs/cgroup" + line.substr(3);
    const auto max = read_number(dir + "/memory.max"), used = read_number(dir + "/memory.current");
    if (!max) return std::nullopt;
    return *max > used.value_or(0) ? *max - used.value_or(0) : 0;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> address_space_room() {
  rlimit rl{};
  if (::getrlimit(RLIMIT_AS, &rl) != 0 || rl.rlim_cur == RLIM_INFINITY) return std::nullopt;
  std::ifstream f("/proc/self/statm");
  std::uint64_t pages = 0;
  f >> pages;
  const std::uint64_t used = pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
  return rl.rlim_cur > used ? rl.rlim_cur - used : 0;
}

} // namespace

std::optional<std::uint64_t> available_memory_bytes() {
  std::optional<std::uint64_t> best;
  for (const auto& v : {mem_available(), cgroup_room(), address_space_room()})
    if (v) best = best ? std::min(*best, *v) : *v;
  return best;
}

std::string format_bytes(std::uint64_t bytes) {
  char buf[32];
  if (bytes >= (1ull << 30)) std::snprintf(buf, sizeof buf, "%.1f GB", static_cast<double>(bytes) / (1ull << 30));
  else std::snprintf(buf, sizeof buf, "%.0f MB", static_cast<double>(bytes) / (1ull << 20));
  return buf;
}

Status check_fits_in_memory(const std::string& path, int width, int height, double bytes_per_pixel,
                            std::uint64_t fixed_bytes, const std::string& doing, std::int64_t max_pixels) {
  const double pixels = static_cast<double>(width) * height;
  const auto need = static_cast<std::uint64_t>(pixels * bytes_per_pixel) + fixed_bytes;
  const auto room = available_memory_bytes();
  if (!room || need <= *room) return {};
  char mp[32];
  std::snprintf(mp, sizeof mp, "%.1f", pixels / 1e6);
  return Error::input(path, "is " + std::to_string(width) + "x" + std::to_string(height) + " (" + mp +
                                " MP): to " + doing + " it needs about " + format_bytes(need) + " of memory, and " +
                                format_bytes(*room) + " is available; give a smaller photo (--max-pixels, now " +
                                std::to_string(max_pixels) + ", refuses larger ones before they are read)");
}

} // namespace vitrail
