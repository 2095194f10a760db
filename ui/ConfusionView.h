#pragma once
// Scores of a classification against the cloud's labels, as eval prints them: the confusion
// matrix (labelled class by row, predicted by column, unknown last; each cell's count and its
// share of the row, shaded by it) and per-class precision, recall and F1 with accuracy and
// macro-F1 under it.

#include <QWidget>

#include "core/classify/Evaluation.h"

class QLabel;
class QTableWidget;

namespace lidarscope::ui {

class ConfusionView : public QWidget {
  Q_OBJECT
 public:
  explicit ConfusionView(QWidget* parent = nullptr);
  /// Shows `evaluation`; `source` says what was scored ("bundled mixtures on part3_am").
  void showScores(const core::Evaluation& evaluation, const QString& source);
  /// The matrix and the scores as CSV (what Copy puts on the clipboard).
  QString csv() const;
  const QTableWidget* matrix() const { return m_matrix; }
  QString summary() const;

 private:
  QTableWidget* m_matrix;
  QTableWidget* m_scores;
  QLabel* m_summary;
};

}  // namespace lidarscope::ui
