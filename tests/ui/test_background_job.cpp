// ui/background_job.h: the end of a job comes on the context's thread, a newer start drops
// the end of an older one, a stopped job says so to its work, and a job destroyed before
// its end was delivered leaves nothing to deliver.
#include <atomic>
#include <chrono>
#include <thread>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTest>
#include <QThread>

#include "ui/background_job.h"

namespace fpi::ui {

class BackgroundJobTest : public QObject {
  Q_OBJECT

 private slots:
  void theEndComesOnTheContextsThreadAfterTheWork();
  void aNewStartDropsTheEndOfTheOldOne();
  void aStopIsSeenByTheWork();
  void aJobDestroyedBeforeItsEndIsDeliveredDeliversNothing();
};

namespace {

// Runs the event loop until `done` or 10 s.
template <class F>
bool waitFor(F done) {
  QElapsedTimer clock;
  clock.start();
  while (!done() && clock.elapsed() < 10000) QTest::qWait(5);
  return done();
}

}  // namespace

void BackgroundJobTest::theEndComesOnTheContextsThreadAfterTheWork() {
  QObject context;
  BackgroundJob job;
  std::atomic<bool> worked{false};
  QThread* workThread = nullptr;
  QThread* endThread = nullptr;
  int ends = 0;
  job.start(
      &context,
      [&](std::stop_token, BackgroundJob::Progress& p) {
        workThread = QThread::currentThread();
        p.total = 4;
        p.done = 3;
        worked = true;
      },
      [&] {
        endThread = QThread::currentThread();
        ++ends;
      });
  QVERIFY(waitFor([&] { return ends > 0; }));
  QVERIFY(worked);
  QVERIFY(workThread != nullptr && workThread != QThread::currentThread());
  QCOMPARE(endThread, QThread::currentThread());
  QCOMPARE(job.fraction(), 0.75);
  QVERIFY(!job.running());
  QTest::qWait(20);
  QCOMPARE(ends, 1);  // once
}

void BackgroundJobTest::aNewStartDropsTheEndOfTheOldOne() {
  QObject context;
  BackgroundJob job;
  std::atomic<bool> firstStopped{false};
  int firstEnds = 0, secondEnds = 0;
  const auto first = job.start(
      &context,
      [&](std::stop_token stop, BackgroundJob::Progress&) {
        while (!stop.stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        firstStopped = true;
      },
      [&] { ++firstEnds; });
  const auto second = job.start(&context, [](std::stop_token, BackgroundJob::Progress&) {}, [&] { ++secondEnds; });
  QVERIFY(firstStopped);  // start() stopped and joined the first work
  QVERIFY(second > first);
  QVERIFY(waitFor([&] { return secondEnds > 0; }));
  QTest::qWait(20);
  QCOMPARE(firstEnds, 0);
  QCOMPARE(secondEnds, 1);
}

void BackgroundJobTest::aStopIsSeenByTheWork() {
  QObject context;
  BackgroundJob job;
  std::atomic<bool> sawStop{false};
  int ends = 0;
  job.start(
      &context,
      [&](std::stop_token stop, BackgroundJob::Progress&) {
        while (!stop.stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        sawStop = true;
      },
      [&] { ++ends; });
  QVERIFY(job.running());
  job.requestStop();  // the work ends, and its end is delivered (requestStop is not wait)
  QVERIFY(waitFor([&] { return ends > 0; }));
  QVERIFY(sawStop);
}

void BackgroundJobTest::aJobDestroyedBeforeItsEndIsDeliveredDeliversNothing() {
  QObject context;
  int ends = 0;
  {
    BackgroundJob job;
    job.start(&context, [](std::stop_token, BackgroundJob::Progress&) {}, [&] { ++ends; });
    // The work is done and its end posted, not delivered: no event loop ran since.
    QElapsedTimer clock;
    clock.start();
    while (job.running() && clock.elapsed() < 10000) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    QVERIFY(!job.running());
  }
  QTest::qWait(20);  // delivers what was posted
  QCOMPARE(ends, 0);
}

}  // namespace fpi::ui

QTEST_GUILESS_MAIN(fpi::ui::BackgroundJobTest)
#include "test_background_job.moc"
