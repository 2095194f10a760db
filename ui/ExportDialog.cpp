#include "ui/ExportDialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace lidarscope::ui {

ExportDialog::ExportDialog(const QStringList& fields, bool lasOutput, bool hasClasses,
                           QWidget* parent)
    : QDialog(parent), m_fields(new QListWidget(this)), m_classes(new QCheckBox(this)) {
  setWindowTitle(tr("Export cloud"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Fields to write (x, y, z always):"), this));
  for (const QString& field : fields) {
    auto* item = new QListWidgetItem(field, m_fields);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Checked);
  }
  layout->addWidget(m_fields);
  auto* toggles = new QHBoxLayout;
  auto* all = new QPushButton(tr("All"), this);
  auto* none = new QPushButton(tr("None"), this);
  const auto checkAll = [this](Qt::CheckState state) {
    for (int i = 0; i < m_fields->count(); ++i) {
      m_fields->item(i)->setCheckState(state);
    }
  };
  connect(all, &QPushButton::clicked, this, [checkAll] { checkAll(Qt::Checked); });
  connect(none, &QPushButton::clicked, this, [checkAll] { checkAll(Qt::Unchecked); });
  toggles->addWidget(all);
  toggles->addWidget(none);
  toggles->addStretch();
  layout->addLayout(toggles);
  m_classes->setText(
      tr("Classes into the LAS classification field (ASPRS codes: scatter 5, "
         "linear 14, surface 2)"));
  m_classes->setChecked(lasOutput && hasClasses);
  m_classes->setEnabled(lasOutput && hasClasses);
  m_classes->setVisible(lasOutput);
  layout->addWidget(m_classes);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

ExportChoices ExportDialog::choices() const {
  ExportChoices choices;
  for (int i = 0; i < m_fields->count(); ++i) {
    if (m_fields->item(i)->checkState() == Qt::Checked) {
      choices.fields << m_fields->item(i)->text();
    }
  }
  choices.classesToLasClassification = m_classes->isEnabled() && m_classes->isChecked();
  return choices;
}

}  // namespace lidarscope::ui
