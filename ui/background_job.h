#pragma once
// One way for the window to compute off the GUI thread: the work runs on a std::jthread of
// its own and stops when its stop token says so; its progress is two atomics that the
// caller's timers read; its end is posted back to the thread of a QObject with a queued
// call. Each start has a generation, so that the end of a job started earlier (and stopped
// since) cannot be taken for the end of the one running now.
//
// The context must outlive the work's thread: make the job a member of the context, or
// declare it after the context, so that its destructor (which stops the work and waits for
// it) runs first. An end already posted but not yet delivered is then dropped: the posted
// call holds the generation counter, not the job, and sees that the job was stopped.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <stop_token>
#include <thread>

#include <QObject>

namespace fpi::ui {

class BackgroundJob {
 public:
  // What the work reports: `done` of `total` units (the caller's timers show the fraction).
  struct Progress {
    std::atomic<std::int64_t> done{0};
    std::atomic<std::int64_t> total{0};
  };
  using Work = std::function<void(std::stop_token, Progress&)>;

  BackgroundJob() = default;
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;
  ~BackgroundJob() { wait(); }

  // Stops and joins a job that runs, then runs `work` on a new thread. When `work` returns
  // (or throws: catch inside it), `finished` runs on the thread of `context`, unless this
  // job was started again or stopped with wait() meanwhile. Returns the generation.
  std::uint64_t start(QObject* context, Work work, std::function<void()> finished) {
    wait();
    progress_.done = 0;
    progress_.total = 0;
    const std::uint64_t generation = ++*generation_;
    running_ = true;
    thread_ = std::jthread([this, generation, context, current = generation_, work = std::move(work),
                            finished = std::move(finished)](std::stop_token stop) mutable {
      work(stop, progress_);
      running_ = false;
      QMetaObject::invokeMethod(
          context,
          [generation, current, finished = std::move(finished)] {
            if (generation == current->load() && finished) finished();
          },
          Qt::QueuedConnection);
    });
    return generation;
  }

  // Asks the work to stop (it sees its stop token); returns at once.
  void requestStop() { thread_.request_stop(); }
  // Asks the work to stop and waits for it; an end it posted meanwhile is not delivered.
  void wait() {
    if (!thread_.joinable()) return;
    ++*generation_;
    thread_.request_stop();
    thread_.join();
    running_ = false;
  }

  bool running() const { return running_.load(); }
  // The units done so far, as the work last said (0 before it says).
  std::int64_t done() const { return progress_.done.load(std::memory_order_relaxed); }
  // done / total in [0, 1]; 0 before the work says its total.
  double fraction() const {
    const auto total = progress_.total.load(std::memory_order_relaxed);
    if (total <= 0) return 0.0;
    const double f = static_cast<double>(progress_.done.load(std::memory_order_relaxed)) / static_cast<double>(total);
    return f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f);
  }

 private:
  Progress progress_;
  // Shared with the ends posted to the context: they may be delivered after the job is gone.
  std::shared_ptr<std::atomic<std::uint64_t>> generation_ = std::make_shared<std::atomic<std::uint64_t>>(0);
  std::atomic<bool> running_{false};
  std::jthread thread_;  // last: joined (by wait() in the destructor) before the rest goes
};

}  // namespace fpi::ui
