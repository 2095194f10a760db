// Training a classifier in the window: on the loaded cloud's labels (a label field and a class
// column of the table beside the cloud), cross-validated over strips of the cloud, its scores in
// the scores window, then used or saved.

#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "core/pipeline/CrossValidation.h"
#include "ui/ConfusionView.h"
#include "ui/MainWindow.h"
#include "ui/TaskRunner.h"

namespace lidarscope::ui {

std::optional<TrainRequest> MainWindow::askTrainRequest() {
  if (!m_loaded || m_loaded->labelGroupings.empty()) {
    showError(tr("Train"), tr("Training needs a cloud with a label field and a class table beside "
                              "it (a *classes.csv with a code column and class columns)."));
    return std::nullopt;
  }
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Train a classifier on this cloud's labels"));
  auto* form = new QFormLayout;
  auto* column = new QComboBox(&dialog);
  for (const auto& entry : m_loaded->labelGroupings) {
    column->addItem(QString::fromStdString(entry.first));
  }
  column->setCurrentText(QStringLiteral("geometric"));
  auto* kind = new QComboBox(&dialog);
  kind->addItem(tr("mixtures (fast, one radius)"), QStringLiteral("mixtures"));
  kind->addItem(tr("random forest (accurate, four radii and context)"), QStringLiteral("forest"));
  auto* strips = new QSpinBox(&dialog);
  strips->setRange(2, 10);
  strips->setValue(4);
  form->addRow(tr("Classes from the table's column"), column);
  form->addRow(tr("Classifier"), kind);
  form->addRow(tr("Cross-validation strips"), strips);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  auto* layout = new QVBoxLayout(&dialog);
  layout->addLayout(form);
  layout->addWidget(buttons);
  if (dialog.exec() != QDialog::Accepted) {
    return std::nullopt;
  }
  return TrainRequest{column->currentText().toStdString(),
                      core::parseModelKind(kind->currentData().toString().toStdString()),
                      static_cast<std::size_t>(strips->value())};
}

bool MainWindow::trainFromLabels(const TrainRequest& request) {
  if (!m_loaded || m_loaded->cloud->findField("label") == nullptr) {
    showError(tr("Train"), tr("Open a cloud with a label field first."));
    return false;
  }
  const auto grouping = m_loaded->labelGroupings.find(request.classColumn);
  if (grouping == m_loaded->labelGroupings.end()) {
    showError(tr("Train"), tr("The class table beside the cloud has no column '%1'.")
                               .arg(QString::fromStdString(request.classColumn)));
    return false;
  }
  core::AnalysisSettings settings = m_parameters->analysisSettings();
  core::CvOptions options;
  options.classifier = request.kind;
  if (request.kind == core::ModelKind::Forest) {
    options.training.features = core::ForestModel::defaultFeatures();
    options.radii = core::ForestModel::defaultRadii();
    settings.supportRadius = options.radii.front();
  }
  const std::shared_ptr<const core::PointCloud> cloud = m_loaded->cloud;
  const core::LabelMap map = grouping->second;
  const std::size_t strips = request.strips;
  return m_tasks->start(
      tr("Training %1 on the labels").arg(QString::fromStdString(modelKindName(request.kind))),
      [this, cloud, map, options, settings, strips,
       path = m_loaded->path](core::TaskContext& task) {
        auto trained = std::make_shared<core::CloudTraining>(
            core::trainOnCloud(*cloud, map, options, settings, strips, task));
        return TaskRunner::Apply([this, trained, strips, path]() {
          if (!m_loaded || m_loaded->path != path) {
            return;  // another cloud was opened meanwhile
          }
          m_trained = std::move(trained->model);
          QString folds;
          for (const core::Evaluation& fold : trained->cv.folds) {
            folds += (folds.isEmpty() ? QString() : QStringLiteral(" ")) +
                     QString::number(fold.macroF1(), 'f', 3);
          }
          showScores(trained->cv.pooled,
                     tr("%1, cross-validated over %2 strips (macro-F1 per strip %3)")
                         .arg(QString::fromStdString(m_trained->describe()))
                         .arg(strips)
                         .arg(folds),
                     true);
        });
      });
}

bool MainWindow::useTrainedModel() {
  if (!m_trained) {
    showError(tr("Train"), tr("Train a model first (Analysis > Train a classifier)."));
    return false;
  }
  m_model = *m_trained;
  m_modelError.clear();
  m_parameters->setModel(m_model->kind(), tr("trained here"));
  adoptForestSettings();
  say(tr("Classifier: %1 trained on this cloud").arg(QString::fromStdString(m_model->describe())));
  return !m_loaded || compute();  // the classes of the model just chosen
}

void MainWindow::adoptForestSettings() {
  // A forest's radii are part of the model (its first is the support radius): the panel follows
  // so that it fits, where a mixture model leaves the radius to tune.
  if (m_model && m_model->forest() != nullptr) {
    m_parameters->setAnalysisSettings(m_model->trainedSettings(m_parameters->analysisSettings()));
  }
}

bool MainWindow::saveTrainedModel(const QString& path) {
  if (!m_trained) {
    showError(tr("Train"), tr("Train a model first (Analysis > Train a classifier)."));
    return false;
  }
  try {
    m_trained->save(path.toStdString());
  } catch (const std::exception& error) {
    showError(tr("Train"), QString::fromUtf8(error.what()));
    return false;
  }
  say(tr("Model saved to %1").arg(path));
  return true;
}

void MainWindow::showScores(const core::Evaluation& evaluation, const QString& source,
                            bool offerModel) {
  if (m_scoresDialog == nullptr) {
    m_scoresDialog = new QDialog(this);
    m_scoresDialog->setWindowTitle(tr("Scores against labels"));
    m_scoresView = new ConfusionView(m_scoresDialog);
    auto* buttons = new QDialogButtonBox(m_scoresDialog);
    m_useTrained = buttons->addButton(tr("Use this model"), QDialogButtonBox::AcceptRole);
    m_saveTrained = buttons->addButton(tr("Save model..."), QDialogButtonBox::ActionRole);
    connect(m_useTrained, &QPushButton::clicked, this, [this]() {
      m_scoresDialog->hide();  // the view shows the new classes
      useTrainedModel();
    });
    connect(m_saveTrained, &QPushButton::clicked, this, [this]() {
      const QString path = QFileDialog::getSaveFileName(this, tr("Save the trained model"),
                                                        QString(), tr("Models (*.json)"));
      if (!path.isEmpty()) {
        saveTrainedModel(path);
      }
    });
    auto* layout = new QVBoxLayout(m_scoresDialog);
    layout->addWidget(m_scoresView);
    layout->addWidget(buttons);
    m_scoresDialog->resize(680, 520);
  }
  m_useTrained->setVisible(offerModel);
  m_saveTrained->setVisible(offerModel);
  m_scoresView->showScores(evaluation, source);
  m_scoresDialog->show();
  m_scoresDialog->raise();
  say(tr("Scores: %1").arg(m_scoresView->summary()));
}

}  // namespace lidarscope::ui
