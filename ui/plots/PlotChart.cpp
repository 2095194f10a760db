#include "ui/plots/PlotChart.h"

#include <QFontMetrics>
#include <QGraphicsScene>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QLogValueAxis>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "core/common/Error.h"

namespace lidarscope::ui {

using namespace QtCharts;

namespace {
struct Range {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void add(double v) {
    low = std::min(low, v);
    high = std::max(high, v);
  }
  bool valid() const { return low <= high; }
};

// Histogram bars as a filled outline: one area per series, so several methods overlay.
QAreaSeries* barSeries(const PlotSeries& s, double width) {
  auto* upper = new QLineSeries;
  auto* lower = new QLineSeries;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    upper->append(s.x[i], 0.0);
    upper->append(s.x[i], s.y[i]);
    upper->append(s.x[i] + width, s.y[i]);
    upper->append(s.x[i] + width, 0.0);
    lower->append(s.x[i], 0.0);
    lower->append(s.x[i], 0.0);
    lower->append(s.x[i] + width, 0.0);
    lower->append(s.x[i] + width, 0.0);
  }
  auto* area = new QAreaSeries(upper, lower);
  return area;
}

QLineSeries* lineSeries(const PlotSeries& s, bool steps) {
  auto* line = new QLineSeries;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (steps && i > 0) {
      line->append(s.x[i], s.y[i - 1]);
    }
    line->append(s.x[i], s.y[i]);
  }
  return line;
}

void writeAtomically(const QString& path, const std::function<bool(QSaveFile&)>& write) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || !write(file) || !file.commit()) {
    throw core::IoError(path.toStdString(), "",
                        "cannot be written: " + file.errorString().toStdString());
  }
}
}  // namespace

QChart* buildChart(const Plot& plot) {
  auto* chart = new QChart;
  chart->setTitle(QString::fromStdString(plot.title));
  chart->setAnimationOptions(QChart::NoAnimation);
  // Many series (models x cells) list better beside the plot than under it.
  chart->legend()->setAlignment(plot.series.size() > 4 ? Qt::AlignRight : Qt::AlignBottom);
  chart->legend()->setVisible(plot.series.size() > 1);
  if (plot.series.size() > 8) {
    // Every entry of a long list in view: a smaller font, not cut-off rows.
    QFont font = chart->legend()->font();
    font.setPointSizeF(std::max(6.0, font.pointSizeF() * 0.8));
    chart->legend()->setFont(font);
  }
  if (plot.series.size() > 4) {
    // A side legend's line series show a piece of their line (colour and dash), not a square.
    // Qt then sizes the legend by its markers, eliding the longest names: as wide as the longest
    // name and its piece of line. (A bottom legend of such markers elides every name in Qt 5.15:
    // it keeps squares, told apart by colour.)
    chart->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);
    const QFontMetrics metrics(chart->legend()->font());
    int widest = 0;
    for (const PlotSeries& s : plot.series) {
      widest = std::max(widest, metrics.horizontalAdvance(QString::fromStdString(s.name)));
    }
    chart->legend()->setMinimumWidth(widest + 4 * metrics.height());
  }
  Range xs;
  Range ys;
  for (const PlotSeries& s : plot.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      xs.add(s.x[i]);
      xs.add(s.x[i] + (plot.style == PlotStyle::Bars ? plot.binWidth : 0.0));
      if (!plot.logY || s.y[i] > 0.0) ys.add(s.y[i]);
    }
  }
  QAbstractAxis* xAxis = nullptr;
  QAbstractAxis* yAxis = nullptr;
  auto* valueX = new QValueAxis;
  valueX->setTitleText(QString::fromStdString(plot.xTitle));
  if (xs.valid()) {
    valueX->setRange(xs.low, xs.high > xs.low ? xs.high : xs.low + 1.0);
    valueX->applyNiceNumbers();
  }
  valueX->setLabelFormat("%g");
  xAxis = valueX;
  if (plot.logY) {
    auto* logY = new QLogValueAxis;
    logY->setBase(10.0);
    logY->setLabelFormat("%g");
    if (ys.valid()) logY->setRange(ys.low / 1.5, ys.high * 1.5);
    yAxis = logY;
  } else {
    auto* valueY = new QValueAxis;
    if (plot.fractionY) {
      valueY->setRange(0.0, 1.0);
      valueY->setTickCount(6);
    } else {
      const double low = plot.style == PlotStyle::Lines && ys.valid() ? std::min(0.0, ys.low) : 0.0;
      valueY->setRange(low, ys.valid() && ys.high > low ? ys.high * 1.05 : 1.0);
      valueY->applyNiceNumbers();
    }
    valueY->setLabelFormat("%g");
    yAxis = valueY;
  }
  yAxis->setTitleText(QString::fromStdString(plot.yTitle));
  chart->addAxis(xAxis, Qt::AlignBottom);
  chart->addAxis(yAxis, Qt::AlignLeft);
  for (const PlotSeries& s : plot.series) {
    QAbstractSeries* series = nullptr;
    if (plot.style == PlotStyle::Bars) {
      auto* area = barSeries(s, plot.binWidth);
      series = area;
    } else {
      series = lineSeries(s, plot.style == PlotStyle::Steps);
    }
    series->setName(QString::fromStdString(s.name));
    chart->addSeries(series);
    series->attachAxis(xAxis);
    series->attachAxis(yAxis);
    if (plot.style == PlotStyle::Bars) {
      // Translucent fill so overlaid histograms stay readable.
      auto* area = static_cast<QAreaSeries*>(series);
      QColor fill = area->color();
      fill.setAlpha(110);
      area->setColor(fill);
    } else {
      auto* line = static_cast<QLineSeries*>(series);
      QPen pen = line->pen();
      pen.setWidthF(2.0);
      if (s.colorIndex >= 0) {
        static const QColor kFamily[] = {QColor(31, 119, 180), QColor(214, 39, 40),
                                         QColor(44, 160, 44),  QColor(148, 103, 189),
                                         QColor(255, 127, 14), QColor(140, 86, 75)};
        // A family's members (one model's cell sizes) in its colour from dark to light, so that
        // their legend entries differ as their dashes do in the plot.
        const QColor family = kFamily[static_cast<std::size_t>(s.colorIndex) % std::size(kFamily)];
        const double towardWhite = 0.18 * static_cast<double>(s.dashIndex % 4);
        pen.setColor(QColor::fromRgbF(family.redF() + (1.0 - family.redF()) * towardWhite,
                                      family.greenF() + (1.0 - family.greenF()) * towardWhite,
                                      family.blueF() + (1.0 - family.blueF()) * towardWhite));
      }
      static const Qt::PenStyle kDash[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine,
                                           Qt::DashDotLine};
      pen.setStyle(kDash[static_cast<std::size_t>(s.dashIndex) % std::size(kDash)]);
      line->setPen(pen);
    }
  }
  return chart;
}

QImage renderPlot(const Plot& plot, int width, int height) {
  QGraphicsScene scene;
  QChart* chart = buildChart(plot);
  scene.addItem(chart);  // the scene owns and deletes it
  chart->setGeometry(0, 0, width, height);
  QImage image(width, height, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  scene.render(&painter, QRectF(0, 0, width, height), QRectF(0, 0, width, height));
  return image;
}

void exportPlot(const Plot& plot, const QString& path, int width, int height) {
  const QString lower = path.toLower();
  if (lower.endsWith(".png")) {
    const QImage image = renderPlot(plot, width, height);
    writeAtomically(path, [&](QSaveFile& file) { return image.save(&file, "PNG"); });
  } else if (lower.endsWith(".svg")) {
    writeAtomically(path, [&](QSaveFile& file) {
      QSvgGenerator svg;
      svg.setOutputDevice(&file);
      svg.setSize(QSize(width, height));
      svg.setViewBox(QRect(0, 0, width, height));
      svg.setTitle(QString::fromStdString(plot.title));
      QGraphicsScene scene;
      QChart* chart = buildChart(plot);
      scene.addItem(chart);
      chart->setGeometry(0, 0, width, height);
      QPainter painter(&svg);
      scene.render(&painter, QRectF(0, 0, width, height), QRectF(0, 0, width, height));
      return painter.end();
    });
  } else if (lower.endsWith(".csv")) {
    const std::string csv = plotCsv(plot);
    writeAtomically(path, [&](QSaveFile& file) {
      return file.write(csv.data(), static_cast<qint64>(csv.size())) ==
             static_cast<qint64>(csv.size());
    });
  } else {
    throw core::IoError(path.toStdString(), "", "unknown plot format (use .png, .svg or .csv)");
  }
}

}  // namespace lidarscope::ui
