#include "core/MemoryBudget.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace sph {

namespace {

constexpr double unlimited = std::numeric_limits<double>::infinity();

/// A "Key:   123 kB" line of /proc/meminfo, in bytes.
double meminfo(const std::string& key) {
  std::ifstream in("/proc/meminfo");
  std::string k, unit;
  double v = 0;
  while (in >> k >> v) {
    std::getline(in, unit);
    if (k == key + ":") return v * (unit.find("kB") != std::string::npos ? 1024.0 : 1.0);
  }
  return unlimited;
}

/// The process's mapped address space (ulimit -v counts it), from /proc/self/statm.
double mappedBytes() {
  std::ifstream in("/proc/self/statm");
  double pages = 0;
  return in >> pages ? pages * double(sysconf(_SC_PAGESIZE)) : 0.0;
}

double rlimitRoom(int resource) {
  rlimit r{};
  if (getrlimit(resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return unlimited;
  return std::max(0.0, double(r.rlim_cur) - mappedBytes());
}

/// cgroup v2: memory.max less memory.current of the process's own group.
double cgroupRoom() {
  std::ifstream self("/proc/self/cgroup");
  std::string line, path;
  while (std::getline(self, line))
    if (line.rfind("0::", 0) == 0) path = line.substr(3);
  if (path.empty()) return unlimited;
  const std::string dir = "/sys/fs/cgroup" + path;
  std::ifstream maxIn(dir + "/memory.max"), curIn(dir + "/memory.current");
  std::string max;
  double current = 0;
  if (!(maxIn >> max) || max == "max" || !(curIn >> current)) return unlimited;
  return std::max(0.0, std::stod(max) - current);
}

} // namespace

double availableMemoryBytes() {
  return std::min(
      {meminfo("MemAvailable"), rlimitRoom(RLIMIT_AS), rlimitRoom(RLIMIT_DATA), cgroupRoom()});
}

std::string bytesText(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB"};
  int u = 0;
  while (u < 4 && bytes >= 1000) {
    bytes /= 1000;
    ++u;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, bytes < 1e4 ? "%.3g %s" : "%.2g %s", bytes, units[u]);
  return buf;
}

std::string memoryRefusal(const std::string& what, double bytes, double available,
                          const std::string& remedy) {
  if (bytes <= available) return "";
  return what + " needs about " + bytesText(bytes) + "; this machine has " + bytesText(available) +
         " available: " + remedy + " (or -force to try anyway)";
}

} // namespace sph
