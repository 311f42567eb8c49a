#include "core/sensors/tactile_array.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace graspsim {

namespace {
// Fraction of a unit Gaussian load (std-dev sigma, centred at c) falling in [lo, hi].
double gaussianMass(double lo, double hi, double c, double sigma) {
  if (sigma <= 0) return (c >= lo && c < hi) ? 1.0 : 0.0;
  const double k = 1.0 / (std::sqrt(2.0) * sigma);
  return 0.5 * (std::erf((hi - c) * k) - std::erf((lo - c) * k));
}
}  // namespace

TactileArray::TactileArray(const SceneModel& model, int sensor, uint64_t seed)
    : model_(model), sensor_(sensor), body_(model.sensors[sensor].body),
      params_(std::get<TactileParams>(model.sensors[sensor].params)), surface_(params_),
      noise_(params_, seed, sensor) {
  const size_t n = static_cast<size_t>(params_.rows) * params_.cols;
  raw_force_.assign(n, 0.0);
  filtered_.assign(n, 0.0);
  reading_.assign(n, 0.0);
  output_.rows = params_.rows;
  output_.cols = params_.cols;
  output_.pressure.assign(n, 0.0f);
}

void TactileArray::reset() {
  std::fill(raw_force_.begin(), raw_force_.end(), 0.0);
  std::fill(filtered_.begin(), filtered_.end(), 0.0);
  std::fill(reading_.begin(), reading_.end(), 0.0);
  noise_.reset();
  std::fill(output_.pressure.begin(), output_.pressure.end(), 0.0f);
  output_.total_force = 0;
  output_.active_cells = 0;
  since_output_ = 0;
  first_ = true;
}

void TactileArray::spread(const Vec3& p_P, double force) {
  const int R = params_.rows, C = params_.cols;
  const double px = params_.pitch_x, py = params_.pitch_y;
  // Cells beyond 4 sigma get nothing worth computing.
  const double reach = 4 * params_.spread + std::max(px, py);
  std::vector<double> wy(C);
  for (int j = 0; j < C; ++j) {
    const double yc = (j - (C - 1) / 2.0) * py;
    wy[j] = std::abs(yc - p_P.y()) > reach ? 0.0 : gaussianMass(yc - py / 2, yc + py / 2, p_P.y(), params_.spread);
  }
  for (int i = 0; i < R; ++i) {
    const double xc = (i - (R - 1) / 2.0) * px;
    if (std::abs(xc - p_P.x()) > reach) continue;
    const double wx = gaussianMass(xc - px / 2, xc + px / 2, p_P.x(), params_.spread);
    for (int j = 0; j < C; ++j) raw_force_[i * C + j] += force * wx * wy[j];
  }
}

bool TactileArray::spreadPatch(const std::vector<std::pair<Eigen::Vector2d, double>>& points, double total) {
  // Convex hull of the points (monotone chain), in the pad plane.
  std::vector<Eigen::Vector2d> p;
  for (const auto& pt : points) p.push_back(pt.first);
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k > 0 ? k - 1 : 0);
  double area = 0;
  for (size_t i = 0; i < h.size(); ++i) area += 0.5 * (h[i].x() * h[(i + 1) % h.size()].y() - h[(i + 1) % h.size()].x() * h[i].y());
  if (h.size() < 3 || area < 0.25 * params_.pitch_x * params_.pitch_y) return false;  // a line, really
  auto inside = [&](const Eigen::Vector2d& q) {
    for (size_t i = 0; i < h.size(); ++i)
      if (cross(h[i], h[(i + 1) % h.size()], q) < 0) return false;
    return true;
  };
  // Each cell gets the load on the part of it the patch covers (4 x 4 sub-samples per cell).
  const int R = params_.rows, C = params_.cols, n = 4;
  const double px = params_.pitch_x, py = params_.pitch_y;
  const double pressure = total / area;
  // Cells whose sub-samples all lie outside the hull's bounding box (by more than any rounding of
  // the edge tests: 1 nm) get no hit, so they are skipped: the patch covers a few of the pad's
  // cells, and the result is the same to the bit (a cell without hits adds exactly 0, as long as
  // the pressure and the hull are finite: otherwise every cell is visited as before).
  Eigen::Vector2d lo = h[0], hi = h[0];
  bool finite = std::isfinite(pressure);
  for (const Eigen::Vector2d& v : h) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v), finite = finite && v.allFinite();
  const double margin = 1e-9;  // [m]
  const Eigen::Vector2d reach((0.5 - 0.5 / n) * std::abs(px) + margin, (0.5 - 0.5 / n) * std::abs(py) + margin);
  for (int i = 0; i < R; ++i) {
    for (int j = 0; j < C; ++j) {
      const Eigen::Vector2d centre((i - (R - 1) / 2.0) * px, (j - (C - 1) / 2.0) * py);
      if (finite && (centre.x() + reach.x() < lo.x() || centre.x() - reach.x() > hi.x() || centre.y() + reach.y() < lo.y() ||
                     centre.y() - reach.y() > hi.y()))
        continue;
      int hits = 0;
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) hits += inside(centre + Eigen::Vector2d(((a + 0.5) / n - 0.5) * px, ((b + 0.5) / n - 0.5) * py));
      raw_force_[i * C + j] += pressure * px * py * hits / double(n * n);
    }
  }
  return true;
}

void TactileArray::gatherLoads(const Pose& X_WP, const ContactList& contacts) {
  const Pose X_PW = X_WP.inverse();
  const Vec3 normal_W = X_WP.linear().col(2);
  std::fill(raw_force_.begin(), raw_force_.end(), 0.0);
  // Group the pad's pressing contacts by what they touch: a group of three or more points is the
  // engine's sampling of one contact patch, whose load we spread uniformly over the patch (the
  // points' convex hull); fewer points are point or line contacts, blurred by the elastic layer.
  // On a curved pad both happen on the unrolled surface, each point pressing along its own normal.
  std::map<std::pair<int, int>, std::vector<std::pair<Eigen::Vector2d, double>>> groups;
  for (const Contact& c : contacts) {
    if (c.body_a != body_ && c.body_b != body_) continue;
    if (c.body_a == c.body_b) continue;
    const SurfacePoint at = surface_.locate(X_PW * c.p_W);
    const Vec3 n_W = surface_.curved() ? Vec3(X_WP.linear() * at.normal_P) : normal_W;
    const Vec3 F_pad = c.body_b == body_ ? c.force_on_b() : Vec3(-c.force_on_b());
    const double pressing = -F_pad.dot(n_W);  // a load pushes against the outward normal
    if (!(pressing > 0)) continue;
    if (std::abs(at.height) > params_.depth) continue;  // on another face of the link
    const bool pad_is_b = c.body_b == body_;
    groups[{pad_is_b ? c.body_a : c.body_b, pad_is_b ? c.geom_a : c.geom_b}].push_back({at.uv, pressing});
  }
  for (const auto& [key, points] : groups) {
    double total = 0;
    for (const auto& pt : points) total += pt.second;
    if (points.size() >= 3 && spreadPatch(points, total)) continue;
    for (const auto& pt : points) spread(Vec3(pt.first.x(), pt.first.y(), 0), pt.second);
  }
}

void TactileArray::update(const SimState& state, const ContactList& contacts, double dt) {
  const Sensor& s = model_.sensors[sensor_];
  const Pose X_WP = state.X_WF[s.frame] * s.X_FS;
  gatherLoads(X_WP, contacts);
  // Pressure, clamped per cell, then the first-order low-pass y += a (x - y), a = dt / (tau + dt).
  const double area = cellArea();
  const double alpha = (params_.tau > 0 && !first_) ? dt / (params_.tau + dt) : 1.0;
  first_ = false;
  for (size_t k = 0; k < raw_force_.size(); ++k) {
    const double p = std::min(raw_force_[k] / area, params_.max_pressure);
    filtered_[k] += alpha * (p - filtered_[k]);
  }
  since_output_ += dt;
  const double period = params_.frame_rate > 0 ? 1.0 / params_.frame_rate : 0.0;
  if (since_output_ + 1e-12 >= period) {
    since_output_ = period > 0 ? std::fmod(since_output_, period) : 0.0;
    finishFrame(X_WP, state.time);
  }
}

void TactileArray::finishFrame(const Pose& X_WP, double time) {
  const int R = params_.rows, C = params_.cols;
  const double area = cellArea();
  noise_.read(filtered_, reading_);
  double total = 0;
  Vec3 weighted = Vec3::Zero();
  int active = 0;
  for (int i = 0; i < R; ++i) {
    for (int j = 0; j < C; ++j) {
      const double p = reading_[i * C + j];
      output_.pressure[i * C + j] = static_cast<float>(p);
      total += p * area;
      weighted += p * Vec3((i - (R - 1) / 2.0) * params_.pitch_x, (j - (C - 1) / 2.0) * params_.pitch_y, 0);
      active += p > active_threshold;
    }
  }
  output_.total_force = total;
  output_.active_cells = active;
  const Vec3 centroid_uv = total > 0 ? Vec3(weighted * area / total) : Vec3::Zero();
  output_.centroid_P = surface_.curved() ? surface_.point(centroid_uv.head<2>()) : centroid_uv;
  output_.centroid_W = X_WP * output_.centroid_P;
  output_.normal_W = surface_.curved() ? Vec3(X_WP.linear() * surface_.normal(centroid_uv.head<2>()))
                                       : Vec3(X_WP.linear().col(2));
  output_.time = time;
}

TactileSystem::TactileSystem(const SceneModel& model, uint64_t seed) : model_(model) {
  for (size_t s = 0; s < model.sensors.size(); ++s)
    if (model.sensors[s].kind == SensorKind::Tactile) arrays_.emplace_back(model, static_cast<int>(s), seed);
}

void TactileSystem::update(const SimState& state, const ContactList& contacts, double dt) {
  for (auto& a : arrays_) a.update(state, contacts, dt);
}

void TactileSystem::reset() {
  for (auto& a : arrays_) a.reset();
}

const TactileArray* TactileSystem::find(const std::string& name) const {
  for (const auto& a : arrays_)
    if (model_.sensors[a.sensor()].name == name) return &a;
  return nullptr;
}

}  // namespace graspsim
