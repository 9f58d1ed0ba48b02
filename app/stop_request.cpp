#include "app/stop_request.h"

#include <csignal>

namespace fpi::app {
namespace {

// Set in a signal handler: it must be lock-free there, and nothing else happens in it.
std::atomic<bool> gStopRequested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

struct sigaction gPreviousInt, gPreviousTerm;

void onStopSignal(int) { gStopRequested.store(true, std::memory_order_relaxed); }

}  // namespace

StopRequest::StopRequest() {
  gStopRequested.store(false);
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write in progress goes on rather than failing with EINTR
  sigaction(SIGINT, &action, &gPreviousInt);
  sigaction(SIGTERM, &action, &gPreviousTerm);
}

StopRequest::~StopRequest() {
  sigaction(SIGINT, &gPreviousInt, nullptr);
  sigaction(SIGTERM, &gPreviousTerm, nullptr);
}

const std::atomic<bool>* StopRequest::flag() const { return &gStopRequested; }

bool StopRequest::requested() const { return gStopRequested.load(); }

}  // namespace fpi::app
