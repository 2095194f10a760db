#include "core/objects/ObjectExport.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/io/AtomicFile.h"

namespace lidarscope::core {

namespace {
/// A measurement, or empty where it does not apply (NaN).
std::string number(double value, int decimals = 3) {
  if (!std::isfinite(value)) {
    return "";
  }
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

nlohmann::json position(const Eigen::Vector3d& local, const Eigen::Vector3d& origin) {
  const Eigen::Vector3d world = local + origin;
  const auto round = [](double v) { return std::round(v * 1000.0) / 1000.0; };
  return {round(world.x()), round(world.y()), round(world.z())};
}
}  // namespace

void writeObjectsCsv(const std::string& path, const ObjectExtraction& objects,
                     const Eigen::Vector3d& origin) {
  io::AtomicFile file(path);
  file.write(
      "id,kind,points,x,y,z,ground_z,height,diameter,lean_deg,span,sag,clearance,width,"
      "normal_x,normal_y,normal_z,fit_rms,min_x,min_y,min_z,max_x,max_y,max_z\n");
  for (const MeasuredObject& o : objects.objects) {
    const Eigen::Vector3d at = objectAnchor(o) + origin;
    const Eigen::Vector3d low = o.min + origin;
    const Eigen::Vector3d high = o.max + origin;
    const ObjectMeasurements m = measurementsOf(o);
    const bool facade = o.kind == ObjectKind::Facade;
    const double none = std::nan("");
    std::string line = std::to_string(o.id) + "," + std::string(objectKindName(o.kind)) + "," +
                       std::to_string(o.points);
    for (const double value : {at.x(),
                               at.y(),
                               at.z(),
                               o.groundZ + origin.z(),
                               m.height,
                               m.diameter,
                               m.leanDegrees,
                               m.span,
                               m.sag,
                               m.clearance,
                               m.width,
                               facade ? o.normal.x() : none,
                               facade ? o.normal.y() : none,
                               facade ? o.normal.z() : none,
                               o.fitResidual,
                               low.x(),
                               low.y(),
                               low.z(),
                               high.x(),
                               high.y(),
                               high.z()}) {
      line += "," + number(value);
    }
    file.write(line + "\n");
  }
  file.commit();
}

void writeObjectsGeoJson(const std::string& path, const ObjectExtraction& objects,
                         const Eigen::Vector3d& origin, const std::optional<std::string>& crs) {
  nlohmann::json features = nlohmann::json::array();
  for (const MeasuredObject& o : objects.objects) {
    nlohmann::json properties = {{"id", o.id},
                                 {"kind", std::string(objectKindName(o.kind))},
                                 {"points", o.points},
                                 {"fit_rms", o.fitResidual}};
    nlohmann::json geometry;
    if (o.kind == ObjectKind::Wire) {
      nlohmann::json line = nlohmann::json::array();
      for (const Eigen::Vector3d& p : o.curve) {
        line.push_back(position(p, origin));
      }
      geometry = {{"type", "LineString"}, {"coordinates", line}};
      properties["span"] = o.span;
      properties["sag"] = o.sag;
      properties["clearance"] = o.clearance;
    } else if (o.kind == ObjectKind::Facade) {
      const auto [a, b] = facadeFootprint(o);
      geometry = {{"type", "LineString"},
                  {"coordinates", {position(a, origin), position(b, origin)}}};
      properties["height"] = o.height;
      properties["width"] = o.width;
    } else {
      geometry = {{"type", "Point"}, {"coordinates", position(o.base, origin)}};
      properties["height"] = o.height;
      if (std::isfinite(o.diameter)) {
        properties["diameter"] = o.diameter;
      }
      if (std::isfinite(o.leanDegrees)) {
        properties["lean_deg"] = o.leanDegrees;
      }
    }
    features.push_back({{"type", "Feature"}, {"geometry", geometry}, {"properties", properties}});
  }
  nlohmann::json json = {{"type", "FeatureCollection"}, {"features", features}};
  if (crs && crs->rfind("EPSG:", 0) == 0) {
    json["crs"] = {{"type", "name"},
                   {"properties", {{"name", "urn:ogc:def:crs:EPSG::" + crs->substr(5)}}}};
  }
  io::AtomicFile file(path);
  file.write(json.dump(1) + "\n");
  file.commit();
}

}  // namespace lidarscope::core
