#pragma once
// How much memory a tool may use, and the refusal of work that would not fit: a mistyped dp
// or a huge case ends with a message and the figure, not with hours of swapping or the
// kernel's out-of-memory killer (share/docs/reliability.md, "A case from someone else").
#include <string>

namespace sph {

/// Bytes this process can still get: the least of the kernel's MemAvailable, the address
/// space and data limits (ulimit -v, -d) less what the process already maps, and the cgroup's
/// memory.max less its memory.current. A limit that cannot be read does not count.
double availableMemoryBytes();

/// "1.5 GB", "320 MB", "3.2e+04 TB": a byte count for messages.
std::string bytesText(double bytes);

/// "<what> needs about <bytes>; this machine has <available> available: <remedy> (or
/// -force to try anyway)" when `bytes` exceed `available`; "" when the work fits.
std::string memoryRefusal(const std::string& what, double bytes, double available,
                          const std::string& remedy);

} // namespace sph
