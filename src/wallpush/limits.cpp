// wallpush/limits.cpp: physical and cgroup memory, and byte counts as text.
#include "wallpush/limits.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

namespace wallpush {

std::uint64_t usable_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  std::uint64_t m = pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page)
                                          : (std::uint64_t{4} << 30);
  // cgroup v2 ("max" or a number), then v1.
  for (const char* f : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(f);
    std::string v;
    if (in >> v && !v.empty() && v != "max") {
      try {
        m = std::min<std::uint64_t>(m, std::stoull(v));
      } catch (const std::exception&) {
      }
      break;
    }
  }
  return m;
}

std::uint64_t default_memory_budget() { return usable_memory_bytes() / 2; }

std::string bytes_text(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB", "ZB", "YB"};
  double v = bytes;
  int u = 0;
  while (v >= 999.5 && u < 8) v /= 1000, ++u;
  char b[48];
  if (u == 0) std::snprintf(b, sizeof b, "%.0f B", v);
  else std::snprintf(b, sizeof b, v < 9.995 ? "%.2f %s" : v < 99.95 ? "%.1f %s" : "%.0f %s", v, units[u]);
  return b;
}

std::string count_text(double count) {
  char b[40];
  std::snprintf(b, sizeof b, count < 1e15 ? "%.0f" : "%.3g", count);
  return b;
}

std::string budget_text(std::uint64_t budget, bool from_option) {
  if (from_option) return bytes_text(budget) + " (--max-memory)";
  return bytes_text(budget) + " (half of this machine's " + bytes_text(usable_memory_bytes()) +
         " of memory; raise it with --max-memory SIZE)";
}

}  // namespace wallpush
