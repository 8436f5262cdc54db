#include "base/analysis_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace featc {
namespace {

Vec3 between(const Vec3& a, const Vec3& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

double distanceOf(const Vec3& a, const Vec3& b) {
  return std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
}

Vec3 polylineAt(const std::vector<Vec3>& points, double t) {
  double total = 0;
  for (std::size_t i = 1; i < points.size(); ++i) total += distanceOf(points[i - 1], points[i]);
  double wanted = t * total;
  for (std::size_t i = 1; i < points.size(); ++i) {
    double piece = distanceOf(points[i - 1], points[i]);
    if (wanted <= piece && piece > 0) return between(points[i - 1], points[i], wanted / piece);
    wanted -= piece;
  }
  return points.back();
}

}  // namespace

Vec3 AnalysisCurve::pointAt(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  switch (kind) {
    case Kind::Line: return between(start, end, t);
    case Kind::Arc: {
      double a = angle0 + t * (angle1 - angle0);
      double c = radius * std::cos(a), s = radius * std::sin(a);
      return {center[0] + c * xAxis[0] + s * yAxis[0], center[1] + c * xAxis[1] + s * yAxis[1],
              center[2] + c * xAxis[2] + s * yAxis[2]};
    }
    case Kind::Polyline: return polylineAt(points, t);
  }
  return start;
}

}  // namespace featc
