#include "ui/render/LegendBar.h"

#include <vtkObjectFactory.h>
#include <vtkScalarBarActorInternal.h>
#include <vtkScalarsToColors.h>
#include <vtkViewport.h>

namespace lidarscope::ui {

vtkStandardNewMacro(LegendBar);

int LegendBar::RenderOverlay(vtkViewport* viewport) {
  const int* size = viewport->GetSize();
  m_viewportSize[0] = size[0];
  m_viewportSize[1] = size[1];
  return vtkScalarBarActor::RenderOverlay(viewport);
}

bool LegendBar::covers(int x, int y) const {
  const vtkScalarBarBox& frame = P->Frame;
  // The layout's boxes are relative to where the legend was last drawn; sizes are (thickness,
  // length), which a vertical legend's TL leaves as (width, height).
  const int left = LastOrigin[0] + frame.Posn[0];
  const int bottom = LastOrigin[1] + frame.Posn[1];
  const int width = frame.Size[P->TL[0]];
  const int height = frame.Size[P->TL[1]];
  return x >= left && x < left + width && y >= bottom && y < bottom + height;
}

std::optional<int> LegendBar::entryAt(int x, int y) const {
  if (LookupTable == nullptr || !LookupTable->GetIndexedLookup() || P->NumColors <= 0 ||
      !covers(x, y)) {
    return std::nullopt;
  }
  // Indexed swatches split the bar's length evenly, the first at the top; the names beside
  // them count as theirs.
  const vtkScalarBarBox& bar = P->ScalarBarBox;
  const int fromTop = LastOrigin[1] + bar.Posn[1] + bar.Size[1] - 1 - y;
  const int length = bar.Size[1];
  if (fromTop < 0 || fromTop >= length) {
    return std::nullopt;
  }
  return static_cast<int>(static_cast<long long>(fromTop) * P->NumColors / length);
}

std::optional<std::array<int, 4>> LegendBar::entryBox(int entry) const {
  if (LookupTable == nullptr || !LookupTable->GetIndexedLookup() || entry < 0 ||
      entry >= P->NumColors) {
    return std::nullopt;
  }
  const vtkScalarBarBox& bar = P->ScalarBarBox;
  const int length = bar.Size[1];
  const int begin = static_cast<int>(static_cast<long long>(entry) * length / P->NumColors);
  const int end = static_cast<int>(static_cast<long long>(entry + 1) * length / P->NumColors);
  const int top = LastOrigin[1] + bar.Posn[1] + length;
  return std::array<int, 4>{LastOrigin[0] + bar.Posn[0], top - end, bar.Size[0], end - begin};
}

}  // namespace lidarscope::ui
