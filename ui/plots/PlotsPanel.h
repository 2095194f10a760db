#pragma once
// The window's plot dock: every analysis plot of the session (timing, gaps, ROC, latency, scales),
// one shown at a time, with export as PNG, SVG or CSV and opening of the CLI's tables.

#include <QWidget>
#include <string>
#include <vector>

#include "ui/plots/Plot.h"

class QComboBox;
class QPushButton;
namespace QtCharts {
class QChartView;
}

namespace lidarscope::ui {

class PlotsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PlotsPanel(QWidget* parent = nullptr);

  /// Adds the plots, replacing any with the same id, and shows the first of them.
  void showPlots(const std::vector<Plot>& plots);
  /// Replaces (or adds) one plot without changing which is shown, unless it is the shown one:
  /// then it is redrawn (live curves).
  void updatePlot(const Plot& plot);
  /// Removes every plot (another cloud was opened: the plots were of the last one).
  void clear();
  /// Reads one of the CLI's CSV tables and shows its plots. Throws core::IoError naming the file.
  void openTable(const QString& path);
  /// Writes the shown plot (format by extension). Throws core::IoError.
  void exportCurrent(const QString& path) const;

  const std::vector<Plot>& plots() const { return m_plots; }
  const Plot* currentPlot() const;
  const Plot* findPlot(const std::string& id) const;
  bool selectPlot(const std::string& id);
  QtCharts::QChartView& chartView() { return *m_view; }

 signals:
  /// An open or export from the panel's buttons failed (the window shows it).
  void failed(const QString& what, const QString& message);

 private:
  void showIndex(int index);
  void chooseAndOpen();
  void chooseAndExport();

  std::vector<Plot> m_plots;
  QComboBox* m_choice;
  QtCharts::QChartView* m_view;
  QPushButton* m_export;
  int m_shown = -1;
};

}  // namespace lidarscope::ui
