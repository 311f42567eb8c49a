// Qhull (reentrant C API, libqhull_r) lives here and nowhere else in graspsim.
#include "grasp/quality/convex_hull.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <Eigen/SVD>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace graspsim {

int affineDimension(const MatX& points, double rel_tol) {
  if (points.cols() == 0) return -1;
  if (points.cols() == 1) return 0;
  const MatX centred = points.colwise() - points.rowwise().mean();
  const VecX s = Eigen::JacobiSVD<MatX>(centred).singularValues();
  if (s.size() == 0 || s[0] <= 0) return 0;
  int rank = 0;
  for (int i = 0; i < s.size(); ++i) rank += s[i] > rel_tol * s[0];
  return rank;
}

namespace {

// First line of what Qhull wrote, for a one-line note.
std::string firstLine(const char* text, size_t size) {
  std::string s(text ? text : "", text ? size : 0);
  const size_t end = s.find('\n');
  if (end != std::string::npos) s.resize(end);
  return s.empty() ? "qhull failed without a message" : s;
}

// Copies Qhull's facet list out; called only after a successful qh_new_qhull.
void collectFacets(qhT* qh, int dim, ConvexHull& hull) {
  facetT* facet;
  vertexT *vertex, **vertexp;
  FORALLfacets {
    HullFacet f;
    f.normal = Eigen::Map<const VecX>(facet->normal, dim);
    f.offset = facet->offset;
    FOREACHvertex_(facet->vertices) f.vertices.push_back(qh_pointid(qh, vertex->point));
    hull.facets.push_back(std::move(f));
  }
  hull.volume = qh->hasAreaVolume ? qh->totvol : 0;
  hull.joggle = qh->JOGGLEmax < REALmax / 2 ? qh->JOGGLEmax : 0;  // REALmax: no joggle asked for
}

// Qhull's option string for a precision mode; FA: compute the volume. Q5 skips Qhull's final
// check of outer planes (how far points lie above their facets, which graspsim never reads): 7 %
// of a wrench hull's time, the facets, ε and volume bit for bit the same on 134 campaign wrench
// sets (docs/performance.md, "Qhull's outer planes").
const char* qhullOptions(HullPrecision precision) {
  switch (precision) {
    case HullPrecision::PreMerge: return "qhull C-0 Q5 FA";
    case HullPrecision::Joggle: return "qhull QJ FA";  // joggled output is simplicial already
    case HullPrecision::Default: break;
  }
  return "qhull Qt FA";
}

}  // namespace

ConvexHull convexHull(const MatX& points, double rank_tolerance, HullPrecision precision) {
  ConvexHull hull;
  hull.dim = static_cast<int>(points.rows());
  hull.affine_dim = affineDimension(points, rank_tolerance);
  if (hull.dim < 2 || hull.dim > 8) {
    hull.status = ConvexHull::Status::Failed;
    hull.message = "convexHull: dimension must be 2..8";
    return hull;
  }
  // Qhull cannot build a flat hull; a set spanning fewer dimensions has no interior anyway.
  if (hull.affine_dim < hull.dim) {
    hull.message = "points span " + std::to_string(std::max(hull.affine_dim, 0)) + " of " + std::to_string(hull.dim) +
                   " dimensions";
    return hull;
  }
  // Column-major dim × n is exactly Qhull's row-per-point layout.
  std::vector<coordT> coords(points.data(), points.data() + points.size());
  char* text = nullptr;
  size_t text_size = 0;
  FILE* messages = open_memstream(&text, &text_size);
  if (!messages) {
    hull.status = ConvexHull::Status::Failed;
    hull.message = "convexHull: cannot open a message buffer";
    return hull;
  }
  std::string options = qhullOptions(precision);  // Qhull wants a mutable string
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, messages);
  const int exitcode = qh_new_qhull(qh, hull.dim, static_cast<int>(points.cols()), coords.data(), False, options.data(),
                                    nullptr, messages);
  if (exitcode == 0) {
    collectFacets(qh, hull.dim, hull);
    hull.status = ConvexHull::Status::Ok;
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(messages);
  if (exitcode != 0) {
    hull.status = ConvexHull::Status::Failed;
    hull.message = "qhull: " + firstLine(text, text_size);
  }
  std::free(text);
  return hull;
}

}  // namespace graspsim
