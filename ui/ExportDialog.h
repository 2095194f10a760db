#pragma once
// The choices of File > Export cloud: which fields to write (every one by default: a labelled
// cloud with every feature is large) and, for LAS/LAZ, whether the classes go into the standard
// classification field that GIS tools colour by.

#include <QDialog>
#include <QStringList>

class QCheckBox;
class QListWidget;

namespace lidarscope::ui {

struct ExportChoices {
  QStringList fields;  ///< fields to write (x, y, z always)
  bool classesToLasClassification = true;
};

class ExportDialog : public QDialog {
  Q_OBJECT
 public:
  /// fields: the cloud's fields; lasOutput: the path is .las or .laz; hasClasses: the cloud has
  /// computed classes to map.
  ExportDialog(const QStringList& fields, bool lasOutput, bool hasClasses,
               QWidget* parent = nullptr);
  ExportChoices choices() const;

 private:
  QListWidget* m_fields;
  QCheckBox* m_classes;
};

}  // namespace lidarscope::ui
