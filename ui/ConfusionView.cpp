#include "ui/ConfusionView.h"

#include <QApplication>
#include <QClipboard>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace lidarscope::ui {

namespace {
QTableWidgetItem* cell(const QString& text, Qt::Alignment alignment = Qt::AlignRight) {
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(static_cast<int>(alignment | Qt::AlignVCenter));
  item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  return item;
}
}  // namespace

ConfusionView::ConfusionView(QWidget* parent)
    : QWidget(parent),
      m_matrix(new QTableWidget(this)),
      m_scores(new QTableWidget(this)),
      m_summary(new QLabel(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Labelled class (rows) against predicted class (columns)")));
  layout->addWidget(m_matrix, 3);
  layout->addWidget(m_scores, 2);
  m_summary->setWordWrap(true);
  m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(m_summary);
  auto* copy = new QPushButton(tr("Copy as CSV"), this);
  connect(copy, &QPushButton::clicked, this,
          [this]() { QApplication::clipboard()->setText(csv()); });
  layout->addWidget(copy, 0, Qt::AlignRight);
  for (QTableWidget* table : {m_matrix, m_scores}) {
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  }
}

void ConfusionView::showScores(const core::Evaluation& evaluation, const QString& source) {
  const auto classes = static_cast<int>(evaluation.classCount());
  QStringList names;
  for (const std::string& name : evaluation.names()) {
    names << QString::fromStdString(name);
  }
  m_matrix->clear();
  m_matrix->setRowCount(classes);
  m_matrix->setColumnCount(classes + 1);
  m_matrix->setVerticalHeaderLabels(names);
  m_matrix->setHorizontalHeaderLabels(QStringList(names) << tr("unknown"));
  const QColor base = palette().color(QPalette::Base);
  const QColor right(46, 160, 67);
  const QColor wrong(207, 34, 46);
  for (int truth = 0; truth < classes; ++truth) {
    const auto& row = evaluation.confusion()[static_cast<std::size_t>(truth)];
    std::size_t total = 0;
    for (const std::size_t count : row) {
      total += count;
    }
    for (int predicted = 0; predicted <= classes; ++predicted) {
      const std::size_t count = row[static_cast<std::size_t>(predicted)];
      const double share = total > 0 ? static_cast<double>(count) / static_cast<double>(total) : 0;
      QTableWidgetItem* item =
          cell(QStringLiteral("%1  (%2 %)").arg(count).arg(100.0 * share, 0, 'f', 1));
      // Shaded by the row's share: the diagonal green, the confusions red.
      const QColor tint = predicted == truth ? right : wrong;
      const double a = 0.15 + 0.6 * share;
      item->setBackground(count == 0 ? base
                                     : QColor::fromRgbF(base.redF() * (1 - a) + tint.redF() * a,
                                                        base.greenF() * (1 - a) + tint.greenF() * a,
                                                        base.blueF() * (1 - a) + tint.blueF() * a));
      m_matrix->setItem(truth, predicted, item);
    }
  }
  m_scores->clear();
  m_scores->setRowCount(classes);
  m_scores->setColumnCount(4);
  m_scores->setVerticalHeaderLabels(names);
  m_scores->setHorizontalHeaderLabels({tr("precision"), tr("recall"), tr("F1"), tr("points")});
  for (int c = 0; c < classes; ++c) {
    const core::ClassScore s = evaluation.score(static_cast<std::size_t>(c));
    m_scores->setItem(c, 0, cell(QString::number(s.precision, 'f', 3)));
    m_scores->setItem(c, 1, cell(QString::number(s.recall, 'f', 3)));
    m_scores->setItem(c, 2, cell(QString::number(s.f1, 'f', 3)));
    m_scores->setItem(c, 3, cell(QString::number(s.support)));
  }
  m_summary->setText(tr("%1: %2 labelled points scored, accuracy %3, macro-F1 %4")
                         .arg(source)
                         .arg(evaluation.scored())
                         .arg(evaluation.accuracy(), 0, 'f', 3)
                         .arg(evaluation.macroF1(), 0, 'f', 3));
}

QString ConfusionView::summary() const { return m_summary->text(); }

QString ConfusionView::csv() const {
  QString text = QStringLiteral("labelled/predicted");
  for (int c = 0; c < m_matrix->columnCount(); ++c) {
    text += QLatin1Char(',') + m_matrix->horizontalHeaderItem(c)->text();
  }
  text += QStringLiteral(",precision,recall,f1\n");
  for (int r = 0; r < m_matrix->rowCount(); ++r) {
    text += m_matrix->verticalHeaderItem(r)->text();
    for (int c = 0; c < m_matrix->columnCount(); ++c) {
      text += QLatin1Char(',') + m_matrix->item(r, c)->text().section(QLatin1Char(' '), 0, 0);
    }
    for (int s = 0; s < 3; ++s) {
      text += QLatin1Char(',') + m_scores->item(r, s)->text();
    }
    text += QLatin1Char('\n');
  }
  return text + m_summary->text() + QLatin1Char('\n');
}

}  // namespace lidarscope::ui
