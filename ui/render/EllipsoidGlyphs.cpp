#include "ui/render/EllipsoidGlyphs.h"

#include <vtkActor.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <tuple>

#include "core/common/Error.h"

namespace lidarscope::ui {

std::array<std::uint8_t, 3> ndtClassColour(core::NdtCellClass cellClass) noexcept {
  switch (cellClass) {
    case core::NdtCellClass::Horizontal:
      return {60, 200, 60};
    case core::NdtCellClass::Vertical:
      return {40, 210, 220};
    case core::NdtCellClass::Inclined:
      return {50, 90, 230};
    case core::NdtCellClass::Rough:
      return {225, 50, 40};
  }
  return {200, 200, 200};
}

std::vector<Ellipsoid> ndtEllipsoids(const std::vector<core::NdtCell>& cells, double sigma) {
  std::vector<Ellipsoid> out;
  out.reserve(cells.size());
  for (const core::NdtCell& cell : cells) {
    Ellipsoid e;
    e.centre = cell.mean;
    e.axes = cell.axes;
    e.radii = sigma * cell.eigenvalues.cwiseMax(0.0).cwiseSqrt();
    e.rgb = ndtClassColour(cell.cellClass);
    e.points = cell.points;
    e.source = static_cast<std::uint32_t>(out.size());
    out.push_back(e);
  }
  return out;
}

std::vector<Ellipsoid> featureEllipsoids(const std::vector<core::EigenFeature>& features,
                                         double sigma, double roughness) {
  std::vector<Ellipsoid> out;
  out.reserve(features.size());
  for (std::size_t v = 0; v < features.size(); ++v) {
    const core::EigenFeature& f = features[v];
    if (!f.valid) {
      continue;
    }
    Ellipsoid e;
    e.centre = f.mean.cast<double>();
    const Eigen::Vector3d e0 = f.e0.cast<double>().normalized();
    const Eigen::Vector3d e2 = f.e2.cast<double>().normalized();
    e.axes.col(0) = e0;
    e.axes.col(1) = e2.cross(e0);
    e.axes.col(2) = e2;
    const Eigen::Vector3d lambda(f.lambda[0], f.lambda[1], f.lambda[2]);
    e.radii = sigma * lambda.cwiseMax(0.0).cwiseSqrt();
    const double sum = lambda.sum();
    e.rgb = ndtClassColour(
        core::orientationClass(sum > 0.0 ? lambda[2] / sum : 1.0, std::fabs(e2.z()), roughness));
    e.points = f.supportPoints;
    e.source = static_cast<std::uint32_t>(v);
    out.push_back(e);
  }
  return out;
}

std::string_view ellipsoidValueName(EllipsoidValue value) noexcept {
  switch (value) {
    case EllipsoidValue::OrientationClass:
      return "orientation-class";
    case EllipsoidValue::Points:
      return "points";
    case EllipsoidValue::Linearity:
      return "linearity";
    case EllipsoidValue::Planarity:
      return "planarity";
    case EllipsoidValue::Scattering:
      return "scattering";
    case EllipsoidValue::Verticality:
      return "verticality";
    case EllipsoidValue::PointColours:
      return "point-colours";
  }
  return "?";
}

const std::vector<EllipsoidValue>& ellipsoidValues() {
  static const std::vector<EllipsoidValue> values = {
      EllipsoidValue::OrientationClass, EllipsoidValue::Points,     EllipsoidValue::Linearity,
      EllipsoidValue::Planarity,        EllipsoidValue::Scattering, EllipsoidValue::Verticality,
      EllipsoidValue::PointColours};
  return values;
}

EllipsoidValue parseEllipsoidValue(std::string_view name) {
  for (const EllipsoidValue value : ellipsoidValues()) {
    if (name == ellipsoidValueName(value)) {
      return value;
    }
  }
  throw core::ParameterError(
      "unknown ellipsoid colouring '" + std::string(name) +
      "' (orientation-class, points, linearity, planarity, scattering, verticality)");
}

double ellipsoidValue(const Ellipsoid& e, EllipsoidValue value) noexcept {
  // Eigenvalues up to sigma^2 from the semi-axes, largest first.
  Eigen::Vector3d l = e.radii.cwiseProduct(e.radii);
  std::sort(l.data(), l.data() + 3, std::greater<>());
  const double l0 = l[0] > 0.0 ? l[0] : 1.0;
  switch (value) {
    case EllipsoidValue::Points:
      return e.points;
    case EllipsoidValue::Linearity:
      return (l[0] - l[1]) / l0;
    case EllipsoidValue::Planarity:
      return (l[1] - l[2]) / l0;
    case EllipsoidValue::Scattering:
      return l[2] / l0;
    case EllipsoidValue::Verticality: {
      // The axis of the smallest radius is the normal.
      int smallest = 0;
      e.radii.minCoeff(&smallest);
      return 1.0 - std::fabs(e.axes.col(smallest).normalized().z());
    }
    case EllipsoidValue::OrientationClass:
    case EllipsoidValue::PointColours:
      break;
  }
  return 0.0;
}

void colourEllipsoidsByPoints(std::vector<Ellipsoid>& ellipsoids,
                              const std::vector<std::uint32_t>& pointSource,
                              const PointColors& colours) {
  std::uint32_t sources = 0;
  for (const Ellipsoid& e : ellipsoids) {
    sources = std::max(sources, e.source + 1);
  }
  std::vector<std::array<std::uint64_t, 4>> sums(sources, {0, 0, 0, 0});  // r, g, b, count
  const std::size_t points = std::min(pointSource.size(), colours.rgb.size() / 3);
  for (std::size_t p = 0; p < points; ++p) {
    if (pointSource[p] < sources) {
      auto& sum = sums[pointSource[p]];
      for (int c = 0; c < 3; ++c) {
        sum[static_cast<std::size_t>(c)] += colours.rgb[3 * p + static_cast<std::size_t>(c)];
      }
      ++sum[3];
    }
  }
  for (Ellipsoid& e : ellipsoids) {
    const auto& sum = sums[e.source];
    if (sum[3] > 0) {
      for (std::size_t c = 0; c < 3; ++c) {
        e.rgb[c] = static_cast<std::uint8_t>((sum[c] + sum[3] / 2) / sum[3]);
      }
    }
  }
}

ColorLegend colourEllipsoids(std::vector<Ellipsoid>& ellipsoids, EllipsoidValue value) {
  ColorLegend legend;
  if (value == EllipsoidValue::OrientationClass || value == EllipsoidValue::PointColours) {
    legend.title = "orientation";
    legend.categorical = true;
    for (const auto c : {core::NdtCellClass::Horizontal, core::NdtCellClass::Vertical,
                         core::NdtCellClass::Inclined, core::NdtCellClass::Rough}) {
      legend.categories.emplace_back(std::string(core::ndtCellClassName(c)), ndtClassColour(c));
    }
    return legend;  // the builders colour by class already
  }
  std::vector<double> values;
  values.reserve(ellipsoids.size());
  for (const Ellipsoid& e : ellipsoids) {
    values.push_back(ellipsoidValue(e, value));
  }
  legend.title = std::string(ellipsoidValueName(value));
  std::tie(legend.min, legend.max) = robustRange(values);  // as the points' colour bars
  const double span = legend.max - legend.min;
  for (std::size_t i = 0; i < ellipsoids.size(); ++i) {
    ellipsoids[i].rgb = colorMap(std::clamp((values[i] - legend.min) / span, 0.0, 1.0));
  }
  return legend;
}

EllipsoidLayer::EllipsoidLayer() {
  m_sphere->SetRadius(1.0);  // the per-axis scale is the semi-axis
  m_sphere->SetThetaResolution(10);
  m_sphere->SetPhiResolution(6);
  vtkNew<vtkGlyph3DMapper> mapper;
  mapper->SetInputData(m_instances);
  mapper->SetSourceConnection(m_sphere->GetOutputPort());
  mapper->SetScaleArray("radii");
  mapper->SetScaleModeToScaleByVectorComponents();
  mapper->SetOrientationArray("orientation");
  mapper->SetOrientationModeToQuaternion();
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUsePointData();
  m_actor->SetMapper(mapper);
  m_actor->GetProperty()->SetInterpolationToFlat();
  m_actor->SetVisibility(false);
}

EllipsoidLayer::~EllipsoidLayer() = default;

vtkActor* EllipsoidLayer::actor() const { return m_actor; }

Eigen::Vector3d EllipsoidLayer::drawnRadii(std::size_t i) const {
  double r[3];
  m_instances->GetPointData()->GetArray("radii")->GetTuple(static_cast<vtkIdType>(i), r);
  return {r[0], r[1], r[2]};
}

std::array<std::uint8_t, 3> EllipsoidLayer::drawnColour(std::size_t i) const {
  std::array<std::uint8_t, 3> rgb{};
  vtkUnsignedCharArray::SafeDownCast(m_instances->GetPointData()->GetScalars())
      ->GetTypedTuple(static_cast<vtkIdType>(i), rgb.data());
  return rgb;
}

void EllipsoidLayer::set(const std::vector<Ellipsoid>& ellipsoids) {
  m_count = ellipsoids.size();
  // Level of detail by a triangle budget (software OpenGL rasterises ~10M triangles/s on two
  // cores): the finest sphere that fits, else the coarsest one on every n-th ellipsoid.
  struct Glyph {
    int theta, phi;
  };
  constexpr Glyph kGlyphs[] = {{10, 6}, {6, 4}, {4, 3}};
  const auto triangles = [](const Glyph& g) {
    return static_cast<std::size_t>(2 * g.theta * (g.phi - 1));
  };
  std::size_t cap = m_maxDrawn == 0 ? ellipsoids.size() : std::min(ellipsoids.size(), m_maxDrawn);
  Glyph glyph = kGlyphs[2];
  bool fits = false;
  for (const Glyph& g : kGlyphs) {
    if (m_triangleBudget == 0 || cap * triangles(g) <= m_triangleBudget) {
      glyph = g;
      fits = true;
      break;
    }
  }
  if (!fits) {
    cap = std::max<std::size_t>(1, m_triangleBudget / triangles(glyph));
  }
  const std::size_t stride =
      cap == 0 ? 1 : std::max<std::size_t>(1, (ellipsoids.size() + cap - 1) / cap);
  m_drawn = (ellipsoids.size() + stride - 1) / stride;
  m_trianglesPerGlyph = triangles(glyph);
  m_sphere->SetThetaResolution(glyph.theta);
  m_sphere->SetPhiResolution(glyph.phi);
  const auto n = static_cast<vtkIdType>(m_drawn);
  vtkNew<vtkPoints> centres;
  centres->SetDataTypeToDouble();
  centres->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> radii;
  radii->SetName("radii");
  radii->SetNumberOfComponents(3);
  radii->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> orientation;
  orientation->SetName("orientation");
  orientation->SetNumberOfComponents(4);
  orientation->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("colours");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    const Ellipsoid& e = ellipsoids[static_cast<std::size_t>(i) * stride];
    centres->SetPoint(i, e.centre.data());
    radii->SetTuple3(i, e.radii.x(), e.radii.y(), e.radii.z());
    // A proper rotation (eigenvector matrices may be reflections): flip the third axis if needed.
    Eigen::Matrix3d rotation = e.axes;
    if (rotation.determinant() < 0.0) {
      rotation.col(2) = -rotation.col(2);
    }
    const Eigen::Quaterniond q(rotation);
    orientation->SetTuple4(i, q.w(), q.x(), q.y(), q.z());  // VTK's order: w, x, y, z
    colours->SetTypedTuple(i, e.rgb.data());
  }
  m_instances->SetPoints(centres);
  m_instances->GetPointData()->AddArray(radii);
  m_instances->GetPointData()->AddArray(orientation);
  m_instances->GetPointData()->SetScalars(colours);
  m_instances->Modified();
  m_actor->SetVisibility(n > 0);
}

}  // namespace lidarscope::ui
