#pragma once
// The points' legend: VTK's scalar bar, which also says where its parts are drawn, so that a click
// on an entry can hide that category and a drag can move the legend (VTK keeps its layout in
// its internal state, shared with subclasses only).

#include <vtkScalarBarActor.h>

#include <array>
#include <optional>

namespace lidarscope::ui {

class LegendBar : public vtkScalarBarActor {
 public:
  static LegendBar* New();
  vtkTypeMacro(LegendBar, vtkScalarBarActor)

      /// The swatch (categorical legends: the category's index, the first at the top) drawn at
      /// viewport pixel (x, y), origin bottom left, or beside it on the row of its name; nullopt
      /// elsewhere or before the legend is first drawn.
      std::optional<int> entryAt(int x, int y) const;
  /// Where entry `entry`'s swatch is drawn: left, bottom, width, height in viewport pixels.
  std::optional<std::array<int, 4>> entryBox(int entry) const;
  /// The drawn legend (swatches, labels and title) covers viewport pixel (x, y).
  bool covers(int x, int y) const;
  /// The size of the viewport it was last drawn in ({0, 0} before).
  const int* lastViewportSize() const { return m_viewportSize; }
  int RenderOverlay(vtkViewport* viewport) override;

 protected:
  LegendBar() = default;
  ~LegendBar() override = default;

 private:
  int m_viewportSize[2] = {0, 0};
};

}  // namespace lidarscope::ui
