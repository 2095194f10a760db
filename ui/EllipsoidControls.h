#pragma once
// The ellipsoid toolbar: what to draw as ellipsoids (NDT-Octree or NDT-Grid cells, or the voxels'
// support covariances), the NDT cell size, the sigma scale and the colouring. A new source or
// cell size needs a background run; sigma and colour restyle what is drawn at once.

#include <QWidget>

#include "ui/render/EllipsoidGlyphs.h"

class QComboBox;
class QDoubleSpinBox;

namespace lidarscope::ui {

enum class EllipsoidSource { None, NdtOctree, NdtGrid, VoxelCovariances };

struct EllipsoidRequest {
  EllipsoidSource source = EllipsoidSource::None;
  double cell = 0.5;   ///< NDT: the (smallest) cell size, m
  double sigma = 1.0;  ///< semi-axes in standard deviations
  EllipsoidValue colour = EllipsoidValue::OrientationClass;
};

class EllipsoidControls : public QWidget {
  Q_OBJECT
 public:
  explicit EllipsoidControls(QWidget* parent = nullptr);
  EllipsoidRequest request() const;
  /// Shows `request` without emitting anything (a run started elsewhere).
  void setRequest(const EllipsoidRequest& request);

 signals:
  /// The source or the cell size changed: the ellipsoids must be rebuilt.
  void rebuildRequested();
  /// Sigma or colour changed: restyle the ellipsoids drawn.
  void restyleRequested();

 private:
  QComboBox* m_source;
  QDoubleSpinBox* m_cell;
  QDoubleSpinBox* m_sigma;
  QComboBox* m_colour;
};

}  // namespace lidarscope::ui
