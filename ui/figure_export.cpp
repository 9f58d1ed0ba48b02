// Writing figures and plots to PNG, SVG and PDF files (ui/figures.h).
#include "ui/figures.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <QApplication>
#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPixmap>
#include <QRegularExpression>
#include <QSvgGenerator>
#include <QThread>

#include <qcustomplot.h>

#include "core/output_file.h"
#include "ui/figure_data.h"

namespace fpi::ui {
namespace {

QString qtPath(const QString& p) { return QDir::toNativeSeparators(p); }

// The SVG text of `plot`, drawn in memory; empty when drawing failed.
QByteArray svgBytes(QCustomPlot& plot, int width, int height, const QString& title) {
  QByteArray drawn;
  {
    QBuffer buffer(&drawn);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(QSize(width, height));
    generator.setViewBox(QRect(0, 0, width, height));
    generator.setResolution(96);  // as the PNG, so text has the same size relative to the plot
    generator.setTitle(title);
    generator.setDescription(QStringLiteral("FPI Lab"));
    QCPPainter painter;
    if (!painter.begin(&generator)) return {};
    painter.setMode(QCPPainter::pmVectorized);
    plot.toPainter(&painter, width, height);
    if (!painter.end()) return {};
  }
  QString text = QString::fromUtf8(drawn);
  if (!text.contains(QLatin1String("</svg>"))) return {};
  // A viewer without the font falls back to its sans-serif rather than its default serif.
  text.replace(QRegularExpression(QStringLiteral("font-family=\"([^\",]*)\"")),
               QStringLiteral("font-family=\"\\1, sans-serif\""));
  return text.toUtf8();
}

// The PNG of `plot` in memory, as QCustomPlot::savePng writes it (96 dots per inch).
QByteArray pngBytes(QCustomPlot& plot, int width, int height) {
  QImage image = plot.toPixmap(width, height, 1.0).toImage();
  if (image.isNull()) return {};
  const int dotsPerMeter = static_cast<int>(96 / 0.0254);
  image.setDotsPerMeterX(dotsPerMeter);
  image.setDotsPerMeterY(dotsPerMeter);
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) return {};
  return bytes;
}

}  // namespace

using namespace figure_parts;

std::string_view formatExtension(ImageFormat f) {
  switch (f) {
    case ImageFormat::Png: return "png";
    case ImageFormat::Svg: return "svg";
    case ImageFormat::Pdf: return "pdf";
  }
  return "png";
}

void thinNoisyLines(QCustomPlot& plot) {
  for (int i = 0; i < plot.plottableCount(); ++i) {
    QCPAbstractPlottable* p = plot.plottable(i);
    if (p->pen().widthF() <= 1.0) continue;
    DrawnLength walk;
    if (isDrawnTooLong(*p, walk)) {
      QPen pen = p->pen();
      pen.setWidthF(1.0);
      p->setPen(pen);
    }
  }
}

bool savePlot(QCustomPlot& plot, ImageFormat format, const QString& path, int width, int height, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = QCoreApplication::translate("fpi::ui::Figures", "cannot write '%1': %2").arg(qtPath(path), why);
    return false;
  };
  if (width <= 0 || height <= 0)
    return fail(QCoreApplication::translate("fpi::ui::Figures", "invalid image size %1 × %2").arg(width).arg(height));
  if (QThread::currentThread() != plot.thread())
    return fail(QCoreApplication::translate("fpi::ui::Figures", "a plot can only be drawn in the GUI thread"));
  const QFileInfo target(path);
  const QDir dir = target.absoluteDir();
  if (!dir.exists())
    return fail(
        QCoreApplication::translate("fpi::ui::Figures", "the directory '%1' does not exist").arg(qtPath(dir.path())));
  if (target.isDir()) return fail(QCoreApplication::translate("fpi::ui::Figures", "it is a directory"));

  // The image is drawn in memory and written by the checked writer of every output
  // (core/output_file.h): under a hidden temporary of the same directory, renamed when whole,
  // and a failure names its cause ("No space left on device"). QPrinter writes only files: a
  // PDF is drawn into such a temporary, read back and written the same way.
  const std::filesystem::path finalPath(QFile::encodeName(target.absoluteFilePath()).toStdString());
  const QString title = plot.property(kFigureProp).isValid()
                            ? figureTitle(static_cast<Figure>(plot.property(kFigureProp).toInt() - 1))
                            : QFileInfo(path).completeBaseName();
  // The pixel lengths need a laid-out plot; a plot that was never drawn is laid out first.
  if (plot.axisRect() && plot.axisRect()->height() <= 1) plot.replot(QCustomPlot::rpImmediateRefresh);
  thinNoisyLines(plot);
  // Pixmap dots would be one embedded image per point in SVG and PDF: painted discs there.
  std::vector<std::pair<QCPCurve*, QCPScatterStyle>> dots;
  if (format != ImageFormat::Png)
    for (int i = 0; i < plot.plottableCount(); ++i)
      if (auto* curve = qobject_cast<QCPCurve*>(plot.plottable(i));
          curve && curve->scatterStyle().shape() == QCPScatterStyle::ssPixmap) {
        dots.emplace_back(curve, curve->scatterStyle());
        curve->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, curve->pen().color(), curve->scatterStyle().size()));
      }
  QByteArray bytes;
  switch (format) {
    case ImageFormat::Png: bytes = pngBytes(plot, width, height); break;
    case ImageFormat::Svg: bytes = svgBytes(plot, width, height, title); break;
    case ImageFormat::Pdf: {
      const std::filesystem::path partPath = temporaryNameFor(finalPath);
      const QString part = QFile::decodeName(QByteArray::fromStdString(partPath.string()));
      if (plot.savePdf(part, width, height, QCP::epAllowCosmetic, QStringLiteral("FPI Lab"), title)) {
        QFile drawn(part);
        if (drawn.open(QIODevice::ReadOnly)) bytes = drawn.readAll();
      }
      QFile::remove(part);
      // QPrinter does not say when a write failed: a PDF cut short has no end-of-file mark.
      if (!bytes.trimmed().endsWith("%%EOF")) {
        for (auto& [curve, style] : dots) curve->setScatterStyle(style);
        std::error_code ec;
        const auto space = std::filesystem::space(finalPath.parent_path(), ec);
        if (!ec && space.available < 64 * 1024) return fail(QString::fromLocal8Bit(std::strerror(ENOSPC)));
        return fail(QCoreApplication::translate("fpi::ui::Figures", "the image could not be written"));
      }
      break;
    }
  }
  for (auto& [curve, style] : dots) curve->setScatterStyle(style);
  if (bytes.isEmpty()) return fail(QCoreApplication::translate("fpi::ui::Figures", "the image could not be drawn"));
  try {
    writeFileAtomically(finalPath, std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
  } catch (const OutputError& e) {
    // "cannot write 'PATH': CAUSE": the cause, after the path as the user gave it.
    QString why = QString::fromLocal8Bit(e.what());
    const QString prefix = QStringLiteral("cannot write '%1': ").arg(QString::fromStdString(finalPath.string()));
    if (why.startsWith(prefix)) why = why.mid(prefix.size());
    return fail(why);
  }
  return true;
}

bool saveFigure(Figure f, const std::vector<RunView>& runs, ImageFormat format, const QString& path, int width,
                int height, QString* error) {
  if (!qobject_cast<QApplication*>(QCoreApplication::instance())) {
    if (error)
      *error =
          QCoreApplication::translate("fpi::ui::Figures", "cannot write '%1': drawing a figure needs a QApplication")
              .arg(qtPath(path));
    return false;
  }
  QCustomPlot plot;
  plot.resize(std::max(width, 1), std::max(height, 1));
  std::vector<QString> labels;
  for (const RunView& r : runs) labels.push_back(r.label);
  setupFigure(plot, f, labels, kExportPenWidth);
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (runs[i].run) setFigureData(plot, f, static_cast<int>(i), *runs[i].run);
  return savePlot(plot, format, path, width, height, error);
}

}  // namespace fpi::ui
