#pragma once
// Progress of a long generation: once a generation has run a few seconds, a line every few
// seconds names the stage (meshing, filling, walls, writing), the time so far and, where the
// stage knows its fraction done, the time left. A short generation prints nothing of it.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <iosfwd>
#include <mutex>
#include <string>
#include <thread>

namespace sph {

class GenerationProgress {
public:
  /// Lines go to `out` once `quietSeconds` have passed, then every `everySeconds`.
  explicit GenerationProgress(std::ostream& out, double quietSeconds = 3, double everySeconds = 5);
  ~GenerationProgress();
  GenerationProgress(const GenerationProgress&) = delete;
  GenerationProgress& operator=(const GenerationProgress&) = delete;

  /// A new stage begins ("meshing", "filling", ...); its fraction is unknown until set.
  void stage(const std::string& name);
  /// The fraction of the current stage done, 0..1; cheap enough for an inner loop.
  void fraction(double f) { fraction_.store(f, std::memory_order_relaxed); }

  /// The line printed now: "sphGenerate: 12 s: filling 45%, about 15 s left".
  std::string line() const;

private:
  using Clock = std::chrono::steady_clock;
  void tick();

  std::ostream& out_;
  const double quiet_, every_;
  const Clock::time_point start_ = Clock::now();
  Clock::time_point stageStart_ = start_;
  std::string stage_;
  std::atomic<double> fraction_{-1};
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread ticker_;
};

} // namespace sph
