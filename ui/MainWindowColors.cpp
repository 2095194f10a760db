// MainWindow: how the points are coloured. Colour by (the toolbar), the Colour scale dock
// (range, histogram, palette of continuous colourings) and the legend that explains them.

#include <QComboBox>
#include <QSettings>

#include "ui/CloudView.h"
#include "ui/ColorScalePanel.h"
#include "ui/MainWindow.h"
#include "ui/render/PointColoring.h"

namespace lidarscope::ui {

void MainWindow::recolor(const QString& preferred) {
  const core::PointCloud* cloud = shownCloud();
  if (cloud == nullptr) {
    return;
  }
  // Keep the colour choices in step with the fields (features appear after Compute).
  const QString wanted = preferred.isEmpty() ? m_colorBy->currentText() : preferred;
  QStringList choices;
  for (const std::string& choice : colorChoices(*cloud)) {
    choices << QString::fromStdString(choice);
  }
  m_colorBy->blockSignals(true);
  m_colorBy->clear();
  m_colorBy->addItems(choices);
  m_colorBy->setCurrentText(choices.contains(wanted) ? wanted : QStringLiteral("elevation"));
  m_colorBy->blockSignals(false);
  try {
    const std::string by = m_colorBy->currentText().toStdString();
    const auto precomputed = std::exchange(m_precomputedColors, nullptr);
    PointColors colors = precomputed && precomputed->first == by
                             ? std::move(precomputed->second)
                             : colorPoints(*cloud, by, colorScaleOf(by),
                                           categoryNamer(m_loaded ? &*m_loaded : nullptr, by),
                                           categoryColorer(m_loaded ? &*m_loaded : nullptr, by));
    m_legendEntries.clear();
    for (const auto& category : colors.legend.categories) {
      m_legendEntries.push_back(category.first);
    }
    m_colorScalePanel->showColoring(colors.legend,
                                    colors.sample);  // a histogram of the same values
    m_view->scene().setColors(std::move(colors));
    markLegendHidden();
    if (m_ellipsoidBase && m_ellipsoidControls->request().colour == EllipsoidValue::PointColours) {
      restyleEllipsoids();  // they follow the points' colouring
    }
  } catch (const std::exception& error) {
    showError(tr("Colour"), QString::fromUtf8(error.what()));
  }
  applyVisibilityFilter();
  m_view->refresh();
}

void MainWindow::setColorBy(const QString& field) {
  m_colorBy->setCurrentText(field);
  recolor();
}

QString MainWindow::colorBy() const { return m_colorBy->currentText(); }

std::vector<std::string> MainWindow::legendEntries() const { return m_legendEntries; }

ColorScale MainWindow::colorScaleOf(const std::string& by) const {
  ColorScale scale;
  scale.palette = m_palette;
  if (const auto chosen = m_colorRanges.find(by); chosen != m_colorRanges.end()) {
    scale.range = chosen->second;
  }
  return scale;
}

void MainWindow::chooseColorRange(std::optional<std::pair<double, double>> range) {
  const std::string by = m_colorBy->currentText().toStdString();
  if (range) {
    m_colorRanges[by] = *range;
  } else {
    m_colorRanges.erase(by);
  }
  recolor();
}

void MainWindow::connectColorScale() {
  connect(m_colorScalePanel, &ColorScalePanel::rangeChosen, this,
          [this](double low, double high) { chooseColorRange(std::make_pair(low, high)); });
  connect(m_colorScalePanel, &ColorScalePanel::robustRangeRequested, this,
          [this]() { chooseColorRange(std::nullopt); });
  connect(m_colorScalePanel, &ColorScalePanel::paletteChosen, this, [this](Palette palette) {
    m_palette = palette;
    QSettings().setValue("view/palette", QString::fromUtf8(paletteName(palette)));
    recolor();
  });
  if (const auto remembered =
          paletteNamed(QSettings().value("view/palette").toString().toStdString())) {
    m_palette = *remembered;
    m_colorScalePanel->setPalette(*remembered);
  }
}

}  // namespace lidarscope::ui
