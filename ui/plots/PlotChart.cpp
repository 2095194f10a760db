#include "ui/plots/PlotChart.h"

#include <QFontMetrics>
#include <QGraphicsScene>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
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

namespace {
QColor familyColor(int index) {
  static const QColor kFamily[] = {QColor(31, 119, 180), QColor(214, 39, 40),
                                   QColor(44, 160, 44),  QColor(148, 103, 189),
                                   QColor(255, 127, 14), QColor(140, 86, 75)};
  return kFamily[static_cast<std::size_t>(index) % std::size(kFamily)];
}

Qt::PenStyle dashStyle(int index) {
  static const Qt::PenStyle kDash[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine, Qt::DashDotLine};
  return kDash[static_cast<std::size_t>(index) % std::size(kDash)];
}

// Many curves of a few families (models x cell sizes): the legend is a key, each family once in
// its colour and each member once in its dash, instead of one entry per curve (sixteen entries
// do not fit beside a plot; eight do). Fewer curves keep an entry each.
void addFamilyKey(const Plot& plot, QChart* chart, QAbstractAxis* xAxis, QAbstractAxis* yAxis) {
  const bool families =
      plot.series.size() > 4 &&
      std::all_of(plot.series.begin(), plot.series.end(), [](const PlotSeries& s) {
        return s.colorIndex >= 0 && !s.family.empty() && !s.member.empty();
      });
  if (!families) {
    return;
  }
  for (QLegendMarker* marker : chart->legend()->markers()) {
    marker->setVisible(false);
  }
  const auto addKey = [&](const std::string& name, const QPen& pen) {
    auto* key = new QLineSeries;  // no points: drawn in the legend only
    key->setName(QString::fromStdString(name));
    key->setPen(pen);
    chart->addSeries(key);
    key->attachAxis(xAxis);
    key->attachAxis(yAxis);
  };
  std::vector<std::string> seen;
  for (const PlotSeries& s : plot.series) {
    if (std::find(seen.begin(), seen.end(), s.family) == seen.end()) {
      seen.push_back(s.family);
      addKey(s.family, QPen(familyColor(s.colorIndex), 2.0));
    }
  }
  seen.clear();
  for (const PlotSeries& s : plot.series) {
    if (std::find(seen.begin(), seen.end(), s.member) == seen.end()) {
      seen.push_back(s.member);
      QPen pen(QColor(90, 90, 90), 2.0);
      pen.setStyle(dashStyle(s.dashIndex));
      addKey(s.member, pen);
    }
  }
  // Pieces of line, so the dashes show; Qt then sizes a side legend by its markers and elides
  // the names: as wide as the longest name and its piece of line. (A bottom legend of such
  // markers elides every name in Qt 5.15.)
  QLegend* legend = chart->legend();
  legend->setMarkerShape(QLegend::MarkerShapeFromSeries);
  const QFontMetrics metrics(legend->font());
  int widest = 0;
  for (QLegendMarker* marker : legend->markers()) {
    if (marker->isVisible()) {
      widest = std::max(widest, metrics.horizontalAdvance(marker->label()));
    }
  }
  legend->setMinimumWidth(widest + 4 * metrics.height());
}
}  // namespace

QChart* buildChart(const Plot& plot) {
  auto* chart = new QChart;
  chart->setTitle(QString::fromStdString(plot.title));
  chart->setAnimationOptions(QChart::NoAnimation);
  // Many series (models x cells) list better beside the plot than under it.
  chart->legend()->setAlignment(plot.series.size() > 4 ? Qt::AlignRight : Qt::AlignBottom);
  chart->legend()->setVisible(plot.series.size() > 1);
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
        // A family's members (one model's cell sizes) in its colour from dark to light, so that
        // they differ in colour as well as in dash.
        const QColor family = familyColor(s.colorIndex);
        const double towardWhite = 0.18 * static_cast<double>(s.dashIndex % 4);
        pen.setColor(QColor::fromRgbF(family.redF() + (1.0 - family.redF()) * towardWhite,
                                      family.greenF() + (1.0 - family.greenF()) * towardWhite,
                                      family.blueF() + (1.0 - family.blueF()) * towardWhite));
      }
      pen.setStyle(dashStyle(s.dashIndex));
      line->setPen(pen);
    }
  }
  addFamilyKey(plot, chart, xAxis, yAxis);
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
