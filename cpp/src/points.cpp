#include "shapequery/points.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "shapequery/error.hpp"

namespace shapequery {

void check_points(const PointsView& points, const char* name, index_t min_count) {
  const std::string label(name);
  if (points.dim != 2 && points.dim != 3)
    throw InvalidInput(label + " must have 2 or 3 columns, got " + std::to_string(points.dim));
  if (points.n < 0) throw InvalidInput(label + ": negative count " + std::to_string(points.n));
  if (points.n < min_count)
    throw InvalidInput(label + " needs at least " + std::to_string(min_count) + " points, got " +
                       std::to_string(points.n));
  if (points.n > 0 && points.data == nullptr) throw InvalidInput(label + ": null pointer");
  const std::size_t count = static_cast<std::size_t>(points.n) * points.dim;
  // x - x is NaN exactly when x is NaN or infinite: one branch-free sweep, then
  // a second look only to name the offending row.
  double probe = 0;
  for (std::size_t i = 0; i < count; ++i) probe += points.data[i] - points.data[i];
  if (probe == 0) return;
  for (std::size_t i = 0; i < count; ++i)
    if (!std::isfinite(points.data[i])) {
      const index_t row = static_cast<index_t>(i / points.dim);
      std::ostringstream s;
      s << label << '[' << row << "] is not finite: (";
      for (int c = 0; c < points.dim; ++c) s << (c ? ", " : "") << points.row(row)[c];
      s << ')';
      throw InvalidInput(s.str());
    }
}

void check_length(const char* name, index_t n, const char* per, index_t got) {
  if (got != n)
    throw InvalidInput(std::string(name) + " must have shape (" + std::to_string(n) +
                       ",): one entry per " + per + ", got " + std::to_string(got));
}

void check_balls(const BallsView& balls) {
  const PointsView& centers = balls.centers;
  check_points(centers, "centers");
  if (centers.dim != 3)
    throw InvalidInput("centers must have 3 columns, got " + std::to_string(centers.dim));
  check_length("radii", centers.n, "center", balls.radii.n);
  check_radii(balls.radii.data, centers.n, "radii");
}

double max_radius() { return std::sqrt(std::numeric_limits<double>::max()); }

void check_radii(const double* radii, index_t n, const char* name) {
  if (n > 0 && radii == nullptr) throw InvalidInput(std::string(name) + ": null pointer");
  const double limit = max_radius();
  for (index_t i = 0; i < n; ++i) {
    const double r = radii[i];
    if (r >= 0 && std::isfinite(r * r)) continue;
    std::ostringstream s;
    s << name << '[' << i << "] must be finite and >= 0, got " << r
      << "; its square is a power weight, so a radius is at most ";
    s.precision(17);
    s << limit;
    throw InvalidInput(s.str());
  }
}

}  // namespace shapequery
