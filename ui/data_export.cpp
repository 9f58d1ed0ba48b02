#include "ui/data_export.h"

#include <algorithm>
#include <string>

#include <QApplication>
#include <QCoreApplication>
#include <QEventLoop>
#include <QProgressDialog>
#include <QTimer>

#include "core/simulation.h"
#include "core/trajectory_csv.h"
#include "ui/background_job.h"

namespace fpi::ui {

QString writeRecomputed(QWidget* parent, const std::vector<Recompute>& sides) {
  std::int64_t total = 0;
  for (const Recompute& r : sides) total += r.cycles;
  std::string error;
  bool stopped = false;  // Cancel came before the last file was committed
  // The window's texts (their translations are the main window's).
  QProgressDialog progress(
      QCoreApplication::translate("fpi::ui::MainWindow", "Computing the run again for its full trajectory…"),
      QCoreApplication::translate("fpi::ui::MainWindow", "Cancel"), 0, 1000, parent);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(300);
  progress.setAutoReset(false);
  progress.setAutoClose(false);
  QEventLoop loop;
  QTimer poll;  // the progress as the job counts it
  poll.setInterval(50);
  BackgroundJob job;  // after the dialog and the loop: stopped and joined before they go
  QObject::connect(&poll, &QTimer::timeout, &progress, [&] {
    if (progress.wasCanceled()) job.requestStop();  // also a cancel() that emitted nothing
    else progress.setValue(static_cast<int>(1000.0 * job.fraction()));
  });
  QObject::connect(&progress, &QProgressDialog::canceled, &progress, [&] { job.requestStop(); });
  job.start(
      &progress,
      [&sides, &error, &stopped, total](std::stop_token stop, BackgroundJob::Progress& p) {
        p.total = std::max<std::int64_t>(total, 1);
        try {
          for (const Recompute& r : sides) {
            TrajectoryCsvWriter writer(r.target);
            Simulation sim(r.scenario);
            Sample row;
            for (std::int64_t i = 0; i < r.cycles && sim.step(row); ++i) {
              writer.append(row);
              if ((i & 4095) == 4095) {
                p.done.fetch_add(4096, std::memory_order_relaxed);
                if (stop.stop_requested()) {
                  stopped = true;
                  return;  // no commit: the unfinished file goes
                }
              }
            }
            writer.commit();
          }
        } catch (const std::exception& e) {
          error = e.what();
        }
      },
      [&loop] { loop.quit(); });
  poll.start();
  QApplication::setOverrideCursor(Qt::BusyCursor);
  loop.exec();
  QApplication::restoreOverrideCursor();
  poll.stop();
  progress.reset();
  if (stopped)
    return QCoreApplication::translate("fpi::ui::MainWindow", "the export was cancelled");
  return QString::fromStdString(error);
}

}  // namespace fpi::ui
