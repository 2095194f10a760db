#include "ui/plots/PlotsPanel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>

#include "ui/plots/CsvTable.h"
#include "ui/plots/PlotBuilders.h"
#include "ui/plots/PlotChart.h"

namespace lidarscope::ui {

PlotsPanel::PlotsPanel(QWidget* parent)
    : QWidget(parent),
      m_choice(new QComboBox),
      m_view(new QtCharts::QChartView),
      m_export(new QPushButton("Export…")) {
  auto* open = new QPushButton("Open table…");
  open->setToolTip(
      "Plot a CSV from lidarscope-cli: bench-support, --histograms, ndt-eval, playback, scales "
      "--trace-out");
  m_export->setToolTip("Save the shown plot as PNG, SVG or CSV");
  m_export->setEnabled(false);
  m_choice->setPlaceholderText("No plots yet: run an analysis or open a table");
  m_view->setRenderHint(QPainter::Antialiasing);
  m_view->setMinimumSize(360, 300);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_choice, 1);
  buttons->addWidget(open);
  buttons->addWidget(m_export);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(buttons);
  layout->addWidget(m_view, 1);
  connect(m_choice, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &PlotsPanel::showIndex);
  connect(open, &QPushButton::clicked, this, &PlotsPanel::chooseAndOpen);
  connect(m_export, &QPushButton::clicked, this, &PlotsPanel::chooseAndExport);
}

const Plot* PlotsPanel::currentPlot() const {
  return m_shown >= 0 ? &m_plots[static_cast<std::size_t>(m_shown)] : nullptr;
}

const Plot* PlotsPanel::findPlot(const std::string& id) const {
  for (const Plot& plot : m_plots) {
    if (plot.id == id) return &plot;
  }
  return nullptr;
}

bool PlotsPanel::selectPlot(const std::string& id) {
  for (std::size_t i = 0; i < m_plots.size(); ++i) {
    if (m_plots[i].id == id) {
      m_choice->setCurrentIndex(static_cast<int>(i));
      return true;
    }
  }
  return false;
}

void PlotsPanel::updatePlot(const Plot& plot) {
  for (std::size_t i = 0; i < m_plots.size(); ++i) {
    if (m_plots[i].id == plot.id) {
      m_plots[i] = plot;
      m_choice->setItemText(static_cast<int>(i), QString::fromStdString(plot.title));
      if (static_cast<int>(i) == m_shown) showIndex(m_shown);
      return;
    }
  }
  m_plots.push_back(plot);
  m_choice->addItem(QString::fromStdString(plot.title));
  if (m_shown < 0) m_choice->setCurrentIndex(0);
}

void PlotsPanel::showPlots(const std::vector<Plot>& plots) {
  if (plots.empty()) return;
  for (const Plot& plot : plots) {
    updatePlot(plot);
  }
  selectPlot(plots.front().id);
}

void PlotsPanel::clear() {
  m_plots.clear();
  m_choice->clear();
  showIndex(-1);
}

void PlotsPanel::showIndex(int index) {
  m_shown = index >= 0 && index < static_cast<int>(m_plots.size()) ? index : -1;
  m_export->setEnabled(m_shown >= 0);
  QtCharts::QChart* old = m_view->chart();
  m_view->setChart(m_shown >= 0 ? buildChart(m_plots[static_cast<std::size_t>(m_shown)])
                                : new QtCharts::QChart);
  delete old;  // setChart releases the previous chart without deleting it
}

void PlotsPanel::openTable(const QString& path) {
  showPlots(plotsFromTable(CsvTable::read(path.toStdString())));
}

void PlotsPanel::exportCurrent(const QString& path) const {
  if (const Plot* plot = currentPlot()) {
    exportPlot(*plot, path);
  }
}

void PlotsPanel::chooseAndOpen() {
  const QString path =
      QFileDialog::getOpenFileName(this, "Open a lidarscope-cli table", QString(), "CSV (*.csv)");
  if (path.isEmpty()) return;
  try {
    openTable(path);
  } catch (const std::exception& error) {
    emit failed("Cannot plot " + path, QString::fromStdString(error.what()));
  }
}

void PlotsPanel::chooseAndExport() {
  const Plot* plot = currentPlot();
  if (plot == nullptr) return;
  const QString path =
      QFileDialog::getSaveFileName(this, "Export plot", QString::fromStdString(plot->id) + ".png",
                                   "PNG image (*.png);;SVG drawing (*.svg);;CSV data (*.csv)");
  if (path.isEmpty()) return;
  try {
    exportCurrent(path);
  } catch (const std::exception& error) {
    emit failed("Cannot export " + path, QString::fromStdString(error.what()));
  }
}

}  // namespace lidarscope::ui
