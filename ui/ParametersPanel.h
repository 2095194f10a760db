#pragma once
// The parameters a user tunes: voxel size, support radius and method, minimum support, the
// classifier (model with ML/MAP, or thresholds on sliders) and grouping. Threshold moves are
// announced at once (recolour, no recomputation); the rest waits for "Compute".

#include <QWidget>

#include "core/classify/ClassifierModel.h"
#include "core/settings/AnalysisSettings.h"
#include "ui/Analysis.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QRadioButton;
class QSlider;
class QSpinBox;

namespace lidarscope::ui {

class ParametersPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParametersPanel(QWidget* parent = nullptr);

  core::AnalysisSettings analysisSettings() const;
  ClassifierSettings classifierSettings() const;
  /// Every value the panel holds, to compare and to restore (undo).
  struct State {
    core::AnalysisSettings analysis;
    ClassifierSettings classifier;
    bool operator==(const State& other) const;
    bool operator!=(const State& other) const { return !(*this == other); }
  };
  State state() const { return {analysisSettings(), classifierSettings()}; }
  void setState(const State& state);
  void setAnalysisSettings(const core::AnalysisSettings& settings);
  void setClassifierSettings(const ClassifierSettings& settings);
  void setBusy(bool busy);
  /// Names the model the radio button stands for: its kind and where it comes from ("bundled
  /// model", a file name, elided to keep the panel's width). The priors apply to mixtures only.
  void setModel(core::ModelKind kind, const QString& name);
  /// For tests and the threshold shortcut: slider values 0..100.
  QSlider* linearSlider() const { return m_linear; }
  QSlider* surfaceSlider() const { return m_surface; }
  QPushButton* computeButton() const { return m_compute; }
  QRadioButton* thresholdsChoice() const { return m_useThresholds; }
  QRadioButton* modelChoice() const { return m_useModel; }

 signals:
  void computeRequested();
  /// The classifier changed (threshold, ML/MAP, grouping): reclassify from the same features.
  void classifierChanged();
  /// Reset to defaults was pressed (or called).
  void parametersReset();
  /// The user finished changing a value (a spin box left or confirmed, a slider released, a
  /// choice made): one undoable step.
  void edited();

 public slots:
  void resetToDefaults();

 private:
  void updateLabels();

  QDoubleSpinBox* m_voxel;
  QDoubleSpinBox* m_radius;
  QComboBox* m_method;
  QComboBox* m_axis;
  QSpinBox* m_minSupport;
  QRadioButton* m_useModel;
  QRadioButton* m_useThresholds;
  QCheckBox* m_priors;
  bool m_mixtures = true;  ///< the model is mixtures (priors apply)
  QSlider* m_linear;
  QSlider* m_surface;
  QLabel* m_linearValue;
  QLabel* m_surfaceValue;
  QDoubleSpinBox* m_groupAngle;
  QPushButton* m_compute;
};

}  // namespace lidarscope::ui
