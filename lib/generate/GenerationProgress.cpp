#include "generate/GenerationProgress.hpp"

#include <cstdio>
#include <ostream>

namespace sph {

namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

GenerationProgress::GenerationProgress(std::ostream& out, double quietSeconds, double everySeconds)
    : out_(out), quiet_(quietSeconds), every_(everySeconds), ticker_([this] { tick(); }) {}

GenerationProgress::~GenerationProgress() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  ticker_.join();
}

void GenerationProgress::stage(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  stage_ = name;
  stageStart_ = Clock::now();
  fraction_.store(-1, std::memory_order_relaxed);
}

std::string GenerationProgress::line() const {
  std::lock_guard<std::mutex> lock(mutex_);
  char buf[160];
  const double f = fraction_.load(std::memory_order_relaxed);
  const double inStage = since(stageStart_);
  int n = std::snprintf(buf, sizeof buf, "sphGenerate: %.0f s: %s", since(start_), stage_.c_str());
  if (f > 0.01 && f < 1)
    std::snprintf(buf + n, sizeof buf - n, " %.0f%%, about %.0f s left", 100 * f,
                  inStage * (1 - f) / f);
  else
    std::snprintf(buf + n, sizeof buf - n, " (%.0f s in it)", inStage);
  return buf;
}

void GenerationProgress::tick() {
  std::unique_lock<std::mutex> lock(mutex_);
  double next = quiet_;
  while (!stop_) {
    const double now = since(start_);
    if (now >= next && !stage_.empty()) {
      lock.unlock();
      out_ << line() << std::endl;
      lock.lock();
      next = now + every_;
    }
    wake_.wait_for(lock, std::chrono::milliseconds(250));
  }
}

} // namespace sph
