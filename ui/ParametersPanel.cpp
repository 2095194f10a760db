#include "ui/ParametersPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>

namespace lidarscope::ui {

namespace {
QDoubleSpinBox* spin(double low, double high, double step, int decimals, const QString& suffix) {
  auto* box = new QDoubleSpinBox;
  box->setRange(low, high);
  box->setSingleStep(step);
  box->setDecimals(decimals);
  box->setSuffix(suffix);
  return box;
}

QSlider* slider() {
  auto* s = new QSlider(Qt::Horizontal);
  s->setRange(0, 100);
  return s;
}
}  // namespace

ParametersPanel::ParametersPanel(QWidget* parent) : QWidget(parent) {
  // The spin boxes' ranges are the valid ranges: a bad value cannot be typed in.
  m_voxel = spin(0.01, 5.0, 0.05, 2, " m");
  m_radius = spin(0.01, 12.0, 0.1, 2, " m");
  m_method = new QComboBox;
  for (const auto method : core::supportMethods(false)) {
    m_method->addItem(QString::fromStdString(std::string(core::methodName(method))));
    m_method->setItemData(m_method->count() - 1,
                          QString::fromStdString(std::string(core::methodSummary(method))),
                          Qt::ToolTipRole);
  }
  m_axis = new QComboBox;
  m_axis->addItems({"x", "y", "z"});
  m_minSupport = new QSpinBox;
  m_minSupport->setRange(3, 100000);

  auto* support = new QGroupBox(tr("Support region"));
  auto* supportForm = new QFormLayout(support);
  supportForm->addRow(tr("Voxel size"), m_voxel);
  supportForm->addRow(tr("Support radius"), m_radius);
  supportForm->addRow(tr("Method"), m_method);
  supportForm->addRow(tr("Scan axis"), m_axis);
  supportForm->addRow(tr("Min. support points"), m_minSupport);

  m_useModel = new QRadioButton(tr("Classifier model"));  // setModel names it
  m_useThresholds = new QRadioButton(tr("Thresholds"));
  m_priors = new QCheckBox(tr("Class priors (MAP)"));
  m_linear = slider();
  m_surface = slider();
  m_linearValue = new QLabel;
  m_surfaceValue = new QLabel;
  m_groupAngle = spin(0.0, 90.0, 5.0, 0, QString::fromUtf8(" \u00b0"));
  auto* classifier = new QGroupBox(tr("Classifier"));
  auto* classifierForm = new QFormLayout(classifier);
  classifierForm->addRow(m_useModel);
  classifierForm->addRow(m_priors);
  classifierForm->addRow(m_useThresholds);
  auto* linearRow = new QHBoxLayout;
  linearRow->addWidget(m_linear);
  linearRow->addWidget(m_linearValue);
  auto* surfaceRow = new QHBoxLayout;
  surfaceRow->addWidget(m_surface);
  surfaceRow->addWidget(m_surfaceValue);
  classifierForm->addRow(tr("Linearity \u2265"), linearRow);
  classifierForm->addRow(tr("Planarity \u2265"), surfaceRow);
  classifierForm->addRow(tr("Grouping angle"), m_groupAngle);

  m_compute = new QPushButton(tr("Compute features and classes"));
  auto* reset = new QPushButton(tr("Reset to defaults"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(support);
  layout->addWidget(classifier);
  layout->addWidget(m_compute);
  layout->addWidget(reset);
  layout->addStretch(1);

  resetToDefaults();
  connect(m_compute, &QPushButton::clicked, this, &ParametersPanel::computeRequested);
  connect(reset, &QPushButton::clicked, this, &ParametersPanel::resetToDefaults);
  for (QSlider* s : {m_linear, m_surface}) {
    connect(s, &QSlider::valueChanged, this, [this]() {
      updateLabels();
      emit classifierChanged();
    });
  }
  connect(m_useThresholds, &QRadioButton::toggled, this, [this]() {
    updateLabels();
    emit classifierChanged();
  });
  connect(m_priors, &QCheckBox::toggled, this, &ParametersPanel::classifierChanged);
  connect(m_groupAngle, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &ParametersPanel::classifierChanged);
  connect(m_method, &QComboBox::currentTextChanged, this, [this](const QString& method) {
    m_axis->setEnabled(core::methodFromName(method.toStdString()) ==
                       core::SupportMethod::DefaultScan);
  });
  m_axis->setEnabled(false);
  // One undoable step per finished edit, not per keystroke or slider tick.
  for (QDoubleSpinBox* box : {m_voxel, m_radius, m_groupAngle}) {
    connect(box, &QDoubleSpinBox::editingFinished, this, &ParametersPanel::edited);
  }
  connect(m_minSupport, &QSpinBox::editingFinished, this, &ParametersPanel::edited);
  for (QComboBox* box : {m_method, m_axis}) {
    connect(box, qOverload<int>(&QComboBox::activated), this, &ParametersPanel::edited);
  }
  connect(m_useThresholds, &QRadioButton::clicked, this, &ParametersPanel::edited);
  connect(m_useModel, &QRadioButton::clicked, this, &ParametersPanel::edited);
  connect(m_priors, &QCheckBox::clicked, this, &ParametersPanel::edited);
  for (QSlider* slider : {m_linear, m_surface}) {
    connect(slider, &QSlider::sliderReleased, this, &ParametersPanel::edited);
    connect(slider, &QSlider::actionTriggered, this, [this, slider]() {
      if (!slider->isSliderDown()) {
        QMetaObject::invokeMethod(this, &ParametersPanel::edited, Qt::QueuedConnection);
      }
    });
  }
}

bool ParametersPanel::State::operator==(const State& other) const {
  const core::AnalysisSettings& a = analysis;
  const core::AnalysisSettings& b = other.analysis;
  const ClassifierSettings& c = classifier;
  const ClassifierSettings& d = other.classifier;
  return a.voxelSize == b.voxelSize && a.supportRadius == b.supportRadius && a.method == b.method &&
         a.scanAxis == b.scanAxis && a.minSupportPoints == b.minSupportPoints &&
         c.useModel == d.useModel && c.usePriors == d.usePriors &&
         c.thresholds.linearThreshold == d.thresholds.linearThreshold &&
         c.thresholds.surfaceThreshold == d.thresholds.surfaceThreshold &&
         c.grouping.angleDegrees == d.grouping.angleDegrees;
}

void ParametersPanel::setState(const State& state) {
  setAnalysisSettings(state.analysis);
  setClassifierSettings(state.classifier);
}

void ParametersPanel::updateLabels() {
  m_linearValue->setText(QString::number(m_linear->value() / 100.0, 'f', 2));
  m_surfaceValue->setText(QString::number(m_surface->value() / 100.0, 'f', 2));
  const bool thresholds = m_useThresholds->isChecked();
  m_linear->setEnabled(thresholds);
  m_surface->setEnabled(thresholds);
  m_priors->setEnabled(!thresholds && m_mixtures);
}

void ParametersPanel::resetToDefaults() {
  setAnalysisSettings(core::AnalysisSettings{});
  setClassifierSettings(ClassifierSettings{});
  emit parametersReset();
}

core::AnalysisSettings ParametersPanel::analysisSettings() const {
  core::AnalysisSettings s;
  s.voxelSize = m_voxel->value();
  s.supportRadius = m_radius->value();
  s.method = core::methodFromName(m_method->currentText().toStdString())
                 .value_or(core::SupportMethod::Fast);
  s.scanAxis = *core::axisFromName(m_axis->currentText().toStdString());
  s.minSupportPoints = m_minSupport->value();
  return s;
}

void ParametersPanel::setAnalysisSettings(const core::AnalysisSettings& s) {
  m_voxel->setValue(s.voxelSize);
  m_radius->setValue(s.supportRadius);
  m_method->setCurrentText(QString::fromStdString(std::string(core::methodName(s.method))));
  m_axis->setCurrentIndex(static_cast<int>(s.scanAxis));
  m_minSupport->setValue(s.minSupportPoints);
}

ClassifierSettings ParametersPanel::classifierSettings() const {
  ClassifierSettings c;
  c.useModel = !m_useThresholds->isChecked();
  c.usePriors = m_priors->isChecked();
  c.thresholds.linearThreshold = m_linear->value() / 100.0;
  c.thresholds.surfaceThreshold = m_surface->value() / 100.0;
  c.grouping.angleDegrees = m_groupAngle->value();
  return c;
}

void ParametersPanel::setClassifierSettings(const ClassifierSettings& c) {
  const QSignalBlocker blockLinear(m_linear);
  const QSignalBlocker blockSurface(m_surface);
  const QSignalBlocker blockChoice(m_useThresholds);
  const QSignalBlocker blockPriors(m_priors);
  const QSignalBlocker blockAngle(m_groupAngle);
  m_useModel->setChecked(c.useModel);
  m_useThresholds->setChecked(!c.useModel);
  m_priors->setChecked(c.usePriors);
  m_linear->setValue(static_cast<int>(std::lround(c.thresholds.linearThreshold * 100)));
  m_surface->setValue(static_cast<int>(std::lround(c.thresholds.surfaceThreshold * 100)));
  m_groupAngle->setValue(c.grouping.angleDegrees);
  updateLabels();
}

void ParametersPanel::setBusy(bool busy) { m_compute->setEnabled(!busy); }

void ParametersPanel::setModel(core::ModelKind kind, const QString& name) {
  // Short enough that the panel keeps its width (the whole name is the tooltip).
  const QString shown = name.size() > 16 ? name.left(13) + QStringLiteral("...") : name;
  m_useModel->setText(kind == core::ModelKind::Forest ? tr("Random forest (%1)").arg(shown)
                                                      : tr("Gaussian mixtures (%1)").arg(shown));
  m_useModel->setToolTip(name);
  m_mixtures = kind == core::ModelKind::Mixtures;
  updateLabels();
}

}  // namespace lidarscope::ui
