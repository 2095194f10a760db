#include "ui/EllipsoidControls.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>

namespace lidarscope::ui {

EllipsoidControls::EllipsoidControls(QWidget* parent)
    : QWidget(parent),
      m_source(new QComboBox),
      m_cell(new QDoubleSpinBox),
      m_sigma(new QDoubleSpinBox),
      m_colour(new QComboBox) {
  m_source->addItems(
      {tr("none"), tr("NDT-Octree cells"), tr("NDT-Grid cells"), tr("voxel covariances")});
  m_source->setToolTip(
      tr("Draw a 3D-NDT map's cells, or each voxel's support covariance, as ellipsoids"));
  m_cell->setRange(0.05, 8.0);
  m_cell->setSingleStep(0.25);
  m_cell->setValue(0.5);
  m_cell->setSuffix(tr(" m"));
  m_cell->setToolTip(tr("NDT cell size (the octree's smallest cell)"));
  m_sigma->setRange(0.1, 5.0);
  m_sigma->setSingleStep(0.5);
  m_sigma->setValue(1.0);
  m_sigma->setPrefix(tr("σ "));
  m_sigma->setToolTip(tr("Semi-axes in standard deviations"));
  for (const EllipsoidValue value : ellipsoidValues()) {
    m_colour->addItem(QString::fromUtf8(ellipsoidValueName(value).data()).replace('-', ' '));
  }
  m_colour->setToolTip(
      tr("Orientation class: horizontal green, vertical cyan, inclined blue, rough red"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(new QLabel(tr(" Ellipsoids ")));
  layout->addWidget(m_source);
  layout->addWidget(m_cell);
  layout->addWidget(m_sigma);
  layout->addWidget(m_colour);
  connect(m_source, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &EllipsoidControls::rebuildRequested);
  connect(m_cell, &QDoubleSpinBox::editingFinished, this, [this]() {
    if (request().source == EllipsoidSource::NdtOctree ||
        request().source == EllipsoidSource::NdtGrid) {
      emit rebuildRequested();
    }
  });
  connect(m_sigma, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          &EllipsoidControls::restyleRequested);
  connect(m_colour, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &EllipsoidControls::restyleRequested);
}

EllipsoidRequest EllipsoidControls::request() const {
  EllipsoidRequest r;
  r.source = static_cast<EllipsoidSource>(std::max(0, m_source->currentIndex()));
  r.cell = m_cell->value();
  r.sigma = m_sigma->value();
  r.colour = ellipsoidValues()[static_cast<std::size_t>(std::max(0, m_colour->currentIndex()))];
  return r;
}

void EllipsoidControls::setRequest(const EllipsoidRequest& request) {
  const QSignalBlocker a(m_source), b(m_cell), c(m_sigma), d(m_colour);
  m_source->setCurrentIndex(static_cast<int>(request.source));
  m_cell->setValue(request.cell);
  m_sigma->setValue(request.sigma);
  const auto& values = ellipsoidValues();
  m_colour->setCurrentIndex(
      static_cast<int>(std::find(values.begin(), values.end(), request.colour) - values.begin()));
}

}  // namespace lidarscope::ui
