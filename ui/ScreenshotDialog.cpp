#include "ui/ScreenshotDialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace lidarscope::ui {

namespace {
constexpr int kMaxSide = 16384;  // what the offscreen renderer accepts
}

ScreenshotDialog::ScreenshotDialog(QSize view, QWidget* parent)
    : QDialog(parent), m_view(view.expandedTo(QSize(16, 16))) {
  setWindowTitle(tr("Save screenshot"));
  m_scale = new QDoubleSpinBox;
  m_scale->setRange(0.25, 16.0);
  m_scale->setSingleStep(0.5);
  m_scale->setSuffix(QStringLiteral(" x"));
  m_width = new QSpinBox;
  m_width->setRange(16, kMaxSide);
  m_width->setSuffix(tr(" px"));
  m_height = new QSpinBox;
  m_height->setRange(16, kMaxSide);
  m_height->setSuffix(tr(" px"));
  m_keepShape = new QCheckBox(tr("Keep the view's proportions"));
  m_keepShape->setChecked(true);
  m_transparent = new QCheckBox(tr("Transparent background"));
  auto* form = new QFormLayout;
  form->addRow(tr("Scale of the view (%1 x %2)").arg(m_view.width()).arg(m_view.height()), m_scale);
  form->addRow(tr("Width"), m_width);
  form->addRow(tr("Height"), m_height);
  form->addRow(m_keepShape);
  form->addRow(m_transparent);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Save | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);

  connect(m_scale, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this]() { followScale(); });
  // A typed width or height keeps the proportions (when asked) and shows the scale it means.
  const auto sideChanged = [this](bool widthChanged) {
    if (m_updating) {
      return;
    }
    m_updating = true;
    const double scale = widthChanged ? m_width->value() / static_cast<double>(m_view.width())
                                      : m_height->value() / static_cast<double>(m_view.height());
    if (m_keepShape->isChecked()) {
      (widthChanged ? m_height : m_width)
          ->setValue(static_cast<int>(
              std::lround(scale * (widthChanged ? m_view.height() : m_view.width()))));
    }
    m_scale->setValue(scale);
    m_updating = false;
  };
  connect(m_width, qOverload<int>(&QSpinBox::valueChanged), this,
          [sideChanged]() { sideChanged(true); });
  connect(m_height, qOverload<int>(&QSpinBox::valueChanged), this,
          [sideChanged]() { sideChanged(false); });
  // Twice the view by default: print quality for most views, within the renderer's limit.
  const double largest = static_cast<double>(std::max(m_view.width(), m_view.height()));
  m_scale->setValue(std::min(2.0, kMaxSide / largest));
  followScale();
}

void ScreenshotDialog::followScale() {
  if (m_updating) {
    return;
  }
  m_updating = true;
  m_width->setValue(static_cast<int>(std::lround(m_scale->value() * m_view.width())));
  m_height->setValue(static_cast<int>(std::lround(m_scale->value() * m_view.height())));
  m_updating = false;
}

bool ScreenshotDialog::transparent() const { return m_transparent->isChecked(); }

QSize ScreenshotDialog::imageSize() const { return {m_width->value(), m_height->value()}; }

}  // namespace lidarscope::ui
