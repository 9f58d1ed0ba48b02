#pragma once
// Ctrl+C (SIGINT) and SIGTERM ask a headless job to stop after the cycle in hand, so that
// it writes what it has computed instead of dying with it.

#include <atomic>

namespace fpi::app {

// While one exists, SIGINT and SIGTERM only raise its flag; the previous handlers come
// back when it goes. One at a time.
class StopRequest {
 public:
  StopRequest();
  ~StopRequest();
  StopRequest(const StopRequest&) = delete;
  StopRequest& operator=(const StopRequest&) = delete;

  const std::atomic<bool>* flag() const;  // for runScenario and runSweep
  bool requested() const;
};

}  // namespace fpi::app
