#include "app/compare_export.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/progress.h"
#include "core/output_file.h"
#include "ui/language.h"

namespace fpi::app {
namespace {

namespace fs = std::filesystem;

nlohmann::ordered_json metricsObject(const ExportedRun& r) { return nlohmann::ordered_json::parse(metricsJsonOf(r)); }

// The ratio of each metric, variant ÷ baseline: below 1 where the variant does better.
nlohmann::ordered_json ratios(const Metrics& x, const Metrics& y) {
  nlohmann::ordered_json ratio;
  const std::pair<const char*, std::optional<double> Metrics::*> keys[] = {
      {"rms_error", &Metrics::rmsError}, {"max_abs_error", &Metrics::maxAbsError}, {"iae", &Metrics::iae},
      {"ise", &Metrics::ise},           {"rms_u", &Metrics::rmsU},               {"max_abs_u", &Metrics::maxAbsU},
      {"control_effort", &Metrics::controlEffort}};
  for (const auto& [key, member] : keys) {
    const auto& a = x.*member;
    const auto& b = y.*member;
    if (a && b && *b != 0.0) ratio[key] = *a / *b;
    else ratio[key] = nullptr;
  }
  return ratio;
}

}  // namespace

std::vector<ExportedRun> exportVariants(const Comparison& c, const fs::path& dir, const Options& o,
                                        const RunHooks& hooks, const std::function<void(const ExportedRun&)>& afterEach) {
  std::vector<ExportedRun> runs;
  RunHooks next = hooks;
  for (const Variant& v : c.variants) {
    makeDirectory(dir / v.tag);
    runs.push_back(exportRun(v.scenario, dir / v.tag, o, ui::coreText(v.label), next));
    next.cyclesBefore += static_cast<std::uint64_t>(v.scenario.cycleCount());
    if (afterEach) afterEach(runs.back());
    if (runs.back().stopped) break;
  }
  return runs;
}

int runCompare(const Options& o, const fs::path& dir, const RunHooks& hooks) {
  const Comparison c = controllerComparison(o.scenario, o.controllers);
  const std::vector<ExportedRun> runs = exportVariants(c, dir, o, hooks);
  if (hooks.progress) hooks.progress->finish();
  const bool stopped = runs.back().stopped;
  const bool all = runs.size() == c.variants.size() && !stopped;
  const Variant& base = c.variants[c.baseline];
  if (o.formats.json) {
    nlohmann::ordered_json j;
    if (stopped) {
      j["status"] = "stopped";
      j["reason"] = kInterruptedReason;
    }
    for (std::size_t i = 0; i < runs.size(); ++i) j[c.variants[i].tag] = metricsObject(runs[i]);
    if (all && !o.compareList && runs.size() == 2) {  // the pair, as before --compare took a list
      j["ratio_adaptive_to_nonadaptive"] = ratios(runs[0].metrics, runs[1].metrics);
    } else if (all) {
      j["baseline"] = base.tag;
      nlohmann::ordered_json r = nlohmann::ordered_json::object();
      for (std::size_t i = 0; i < runs.size(); ++i)
        if (i != c.baseline) r[c.variants[i].tag] = ratios(runs[i].metrics, runs[c.baseline].metrics);
      j["ratio_to_" + base.tag] = r;
    }
    writeFileAtomically(dir / "metrics.json", j.dump(2) + "\n");
  }
  if (all) {
    std::vector<ui::RunView> views;
    for (std::size_t i = 0; i < runs.size(); ++i)
      views.push_back(ui::RunView{&runs[i].record, ui::coreText(c.variants[i].label)});
    for (auto format : imageFormats(o.formats))
      for (auto figure : ui::kFigures) {
        const QString path = QString::fromStdString(
            (dir / ("compare-" + std::string(ui::figureName(figure)) + "." + std::string(ui::formatExtension(format))))
                .string());
        QString error;
        if (!ui::saveFigure(figure, views, format, path, o.imageWidth, o.imageHeight, &error))
          throw OutputError(error.toStdString());
      }
  }
  for (std::size_t i = 0; i < runs.size(); ++i)
    printSummary(o.sourceDescription + " (" + QString::fromStdString(c.variants[i].label) + ")", runs[i],
                 dir / c.variants[i].tag);
  if (stopped) {
    std::fprintf(stderr, "fpisim: interrupted: the cycles computed are written to %s%s\n", absoluteText(dir).c_str(),
                 all ? "" : " (the controllers after it were not started)");
    return 1;
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Metrics& m = runs[i].metrics;
    const Metrics& b = runs[c.baseline].metrics;
    if (i != c.baseline && m.rmsError && b.rmsError && *b.rmsError > 0)
      std::printf("rms_error %s / %s = %.4g\n", c.variants[i].label.c_str(), base.label.c_str(), *m.rmsError / *b.rmsError);
  }
  return 0;
}

}  // namespace fpi::app
