#include "grasp/planning/contour.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <optional>

namespace graspsim {

double Contour2D::signedArea() const {
  double a = 0;
  for (size_t i = 0, n = points.size(); i < n; ++i) a += cross2(points[i], points[(i + 1) % n]);
  return a / 2;
}

double Contour2D::area() const { return std::abs(signedArea()); }

Vec2 Contour2D::centroid() const {
  double a = 0;
  Vec2 c = Vec2::Zero();
  for (size_t i = 0, n = points.size(); i < n; ++i) {
    const Vec2& p = points[i];
    const Vec2& q = points[(i + 1) % n];
    const double w = cross2(p, q);
    a += w;
    c += w * (p + q);
  }
  if (std::abs(a) < 1e-30) {
    Vec2 mean = Vec2::Zero();
    for (const auto& p : points) mean += p;
    return points.empty() ? mean : Vec2(mean / double(points.size()));
  }
  return c / (3 * a);
}

bool Contour2D::contains(const Vec2& p) const {
  bool inside = false;
  for (size_t i = 0, n = points.size(), j = n - 1; i < n; j = i++) {
    const Vec2& a = points[i];
    const Vec2& b = points[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

void Contour2D::makeCounterClockwise() {
  if (signedArea() < 0) std::reverse(points.begin(), points.end());
}

std::optional<RayHit> firstHit(const Contour2D& c, const Vec2& o, const Vec2& d) {
  std::optional<RayHit> best;
  const size_t n = c.points.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = c.points[i];
    const Vec2 e = c.points[(i + 1) % n] - a;
    const double denom = cross2(d, e);
    if (std::abs(denom) < 1e-15) continue;  // parallel
    const Vec2 ao = a - o;
    const double s = cross2(ao, e) / denom;  // along the ray
    const double u = cross2(ao, d) / denom;  // along the edge
    if (s <= 0 || u < 0 || u > 1) continue;
    if (!best || s < best->s) {
      RayHit h;
      h.s = s;
      h.point = o + s * d;
      h.outward_normal = Vec2(e.y(), -e.x()).normalized();  // right of the edge: outside for CCW
      h.edge = i;
      best = h;
    }
  }
  return best;
}

namespace {
double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double L2 = e.squaredNorm();
  const double t = L2 > 0 ? std::clamp((p - a).dot(e) / L2, 0.0, 1.0) : 0.0;
  return (p - (a + t * e)).norm();
}

void douglasPeucker(const std::vector<Vec2>& pts, size_t first, size_t last, double tol, std::vector<char>& keep) {
  if (last <= first + 1) return;
  double worst = -1;
  size_t index = first;
  for (size_t i = first + 1; i < last; ++i) {
    const double d = pointSegmentDistance(pts[i], pts[first], pts[last]);
    if (d > worst) worst = d, index = i;
  }
  if (worst > tol) {
    keep[index] = 1;
    douglasPeucker(pts, first, index, tol, keep);
    douglasPeucker(pts, index, last, tol, keep);
  }
}
}  // namespace

Contour2D simplify(const Contour2D& c, double tol) {
  const size_t n = c.points.size();
  if (n < 4) return c;
  // Split the closed loop at the vertex farthest from vertex 0, so both halves are open chains.
  size_t far = 0;
  double best = -1;
  for (size_t i = 1; i < n; ++i) {
    const double d = (c.points[i] - c.points[0]).squaredNorm();
    if (d > best) best = d, far = i;
  }
  std::vector<Vec2> loop(c.points.begin(), c.points.end());
  loop.push_back(c.points[0]);
  std::vector<char> keep(loop.size(), 0);
  keep[0] = keep[far] = keep.back() = 1;
  douglasPeucker(loop, 0, far, tol, keep);
  douglasPeucker(loop, far, loop.size() - 1, tol, keep);
  Contour2D out;
  for (size_t i = 0; i + 1 < loop.size(); ++i)
    if (keep[i]) out.points.push_back(loop[i]);
  return out.points.size() >= 3 ? out : c;
}

std::vector<std::array<int, 3>> triangulate(const Contour2D& contour) {
  Contour2D c = contour;
  c.makeCounterClockwise();
  const bool flipped = contour.signedArea() < 0;
  const int n = static_cast<int>(c.points.size());
  std::vector<int> idx(n);
  for (int i = 0; i < n; ++i) idx[i] = flipped ? n - 1 - i : i;  // indices into the caller's order
  std::vector<int> ring(n);
  for (int i = 0; i < n; ++i) ring[i] = i;
  std::vector<std::array<int, 3>> tris;
  auto isEar = [&](size_t k) {
    const size_t m = ring.size();
    const Vec2& a = c.points[ring[(k + m - 1) % m]];
    const Vec2& b = c.points[ring[k]];
    const Vec2& d = c.points[ring[(k + 1) % m]];
    if (cross2(b - a, d - b) <= 0) return false;  // reflex
    for (size_t j = 0; j < m; ++j) {
      if (j == k || j == (k + 1) % m || j == (k + m - 1) % m) continue;
      const Vec2& p = c.points[ring[j]];
      if (cross2(b - a, p - a) >= 0 && cross2(d - b, p - b) >= 0 && cross2(a - d, p - d) >= 0) return false;
    }
    return true;
  };
  size_t guard = 0;
  while (ring.size() > 3 && guard < 10 * static_cast<size_t>(n) * static_cast<size_t>(n)) {
    bool clipped = false;
    for (size_t k = 0; k < ring.size(); ++k) {
      if (!isEar(k)) continue;
      const size_t m = ring.size();
      tris.push_back({idx[ring[(k + m - 1) % m]], idx[ring[k]], idx[ring[(k + 1) % m]]});
      ring.erase(ring.begin() + static_cast<long>(k));
      clipped = true;
      break;
    }
    if (!clipped) break;  // not simple (self-intersecting): stop with what we have
    ++guard;
  }
  if (ring.size() == 3) tris.push_back({idx[ring[0]], idx[ring[1]], idx[ring[2]]});
  return tris;
}

namespace {

// The loop `poly` turned so that it starts at vertex `first`.
std::vector<int> startingAt(const std::vector<int>& poly, int first) {
  const auto at = std::find(poly.begin(), poly.end(), first);
  std::vector<int> out(at, poly.end());
  out.insert(out.end(), poly.begin(), at);
  return out;
}

bool convexAt(const std::vector<Vec2>& p, const std::vector<int>& loop, size_t k) {
  const size_t n = loop.size();
  const Vec2& a = p[loop[(k + n - 1) % n]];
  const Vec2& b = p[loop[k]];
  const Vec2& c = p[loop[(k + 1) % n]];
  return cross2(b - a, c - b) >= 0;
}

// P and Q (counter-clockwise) share the diagonal u-v, P running u -> v and Q v -> u: their union,
// when it is convex at u and v (everywhere else it is, as P and Q are).
std::optional<std::vector<int>> mergedIfConvex(const std::vector<Vec2>& points, const std::vector<int>& P,
                                               const std::vector<int>& Q, int u, int v) {
  std::vector<int> merged = startingAt(P, v);  // v ... u
  const std::vector<int> q = startingAt(Q, u);  // u ... v
  merged.insert(merged.end(), q.begin() + 1, q.end() - 1);
  const size_t at_u = std::find(merged.begin(), merged.end(), u) - merged.begin();
  if (!convexAt(points, merged, 0) || !convexAt(points, merged, at_u)) return std::nullopt;
  return merged;
}

}  // namespace

std::vector<std::vector<int>> convexPartition(const Contour2D& contour) {
  std::vector<std::vector<int>> polys;
  for (const auto& t : triangulate(contour)) {
    const Vec2 &a = contour.points[t[0]], &b = contour.points[t[1]], &c = contour.points[t[2]];
    const double twice_area = cross2(b - a, c - a);
    if (std::abs(twice_area) < 1e-12) continue;  // sliver
    polys.push_back(twice_area > 0 ? std::vector<int>{t[0], t[1], t[2]} : std::vector<int>{t[0], t[2], t[1]});
  }
  // The directed edges of the triangles: a diagonal is an edge both of whose directions are there.
  std::map<std::pair<int, int>, size_t> directed;  // (u, v) -> piece with the edge u -> v
  for (size_t k = 0; k < polys.size(); ++k)
    for (size_t i = 0; i < 3; ++i) directed[{polys[k][i], polys[k][(i + 1) % 3]}] = k;
  std::vector<size_t> owner(polys.size());  // a piece merged away points at the one that took it
  std::iota(owner.begin(), owner.end(), size_t{0});
  auto find = [&](size_t k) {
    while (owner[k] != k) k = owner[k] = owner[owner[k]];
    return k;
  };
  for (const auto& [edge, k] : directed) {  // in vertex index order
    const auto [u, v] = edge;
    if (u > v) continue;  // a diagonal appears in both directions: take it once
    const auto other = directed.find({v, u});
    if (other == directed.end()) continue;  // a boundary edge
    const size_t p = find(k), q = find(other->second);
    if (p == q) continue;
    if (auto merged = mergedIfConvex(contour.points, polys[p], polys[q], u, v)) {
      polys[p] = std::move(*merged);
      polys[q].clear();
      owner[q] = p;
    }
  }
  polys.erase(std::remove_if(polys.begin(), polys.end(), [](const std::vector<int>& poly) { return poly.empty(); }),
              polys.end());
  return polys;
}

Contour2D convexHull(const std::vector<Vec2>& input) {
  std::vector<Vec2> p = input;
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return Contour2D{p};
  std::vector<Vec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {  // lower hull
    while (k >= 2 && cross2(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross2(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return Contour2D{h};
}

Contour2D scaledTowards(const Contour2D& c, const Vec2& centre, double k) {
  Contour2D out = c;
  for (auto& p : out.points) p = centre + (p - centre) * (1.0 - k);
  return out;
}

double boundaryDistance(const Contour2D& c, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0, n = c.points.size(); i < n; ++i)
    best = std::min(best, pointSegmentDistance(p, c.points[i], c.points[(i + 1) % n]));
  return best;
}

}  // namespace graspsim
