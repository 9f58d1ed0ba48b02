#include "ui/data_export.h"

#include <algorithm>
#include <string>

#include <QCoreApplication>

#include "core/simulation.h"
#include "core/trajectory_csv.h"
#include "ui/background_job.h"
#include "ui/job_progress.h"

namespace fpi::ui {

QString writeRecomputed(QWidget* parent, const std::vector<Recompute>& sides) {
  std::int64_t total = 0;
  for (const Recompute& r : sides) total += r.cycles;
  std::string error;
  bool stopped = false;  // Cancel came before the last file was committed
  // The window's texts (their translations are the main window's).
  JobProgress progress(parent, QCoreApplication::translate("fpi::ui::MainWindow", "Export data"),
                       QCoreApplication::translate("fpi::ui::MainWindow", "Computing the run again for its full trajectory…"),
                       QCoreApplication::translate("fpi::ui::MainWindow", "Cancel"), Qt::WindowModal);
  progress.setObjectName(QStringLiteral("dataExportProgress"));
  BackgroundJob job;  // after the progress window: stopped and joined before it goes
  QObject::connect(&progress, &JobProgress::stopRequested, &progress, [&job] { job.requestStop(); });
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
      [&progress] { progress.finish(); });
  // Shown only for an export that takes longer than 0.3 s.
  progress.wait([&job] { return job.fraction(); }, 300);
  if (stopped)
    return QCoreApplication::translate("fpi::ui::MainWindow", "the export was cancelled");
  return QString::fromStdString(error);
}

}  // namespace fpi::ui
