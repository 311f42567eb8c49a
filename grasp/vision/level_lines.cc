// Marching squares on a pixel grid whose samples sit at integer coordinates (pixel centres).
#include <algorithm>
#include <map>

#include "grasp/vision/object_blob.h"

namespace graspsim {

namespace {
// An edge of the sample grid, identified by its lower-left sample and direction.
struct EdgeKey {
  int x, y;
  bool horizontal;  // between (x, y) and (x+1, y); else between (x, y) and (x, y+1)
  bool operator<(const EdgeKey& o) const {
    return std::tie(y, x, horizontal) < std::tie(o.y, o.x, o.horizontal);
  }
};
}  // namespace

std::vector<std::vector<Eigen::Vector2d>> levelLines(const std::vector<float>& f, int w, int h, float level) {
  auto at = [&](int x, int y) -> float {
    if (x < 0 || y < 0 || x >= w || y >= h) return level - 1.0f;  // outside counts as below
    return f[static_cast<size_t>(y) * w + x];
  };
  auto point = [&](const EdgeKey& e) {
    const float a = at(e.x, e.y);
    const float b = e.horizontal ? at(e.x + 1, e.y) : at(e.x, e.y + 1);
    const double t = (level - a) / (b - a);
    return e.horizontal ? Eigen::Vector2d(e.x + t, e.y) : Eigen::Vector2d(e.x, e.y + t);
  };
  // For every cell (x..x+1, y..y+1), including a one-cell border, link crossing edges pairwise so
  // the region above the level is on the left of each segment (loops come out consistently oriented).
  std::map<EdgeKey, EdgeKey> next;
  for (int y = -1; y < h; ++y) {
    for (int x = -1; x < w; ++x) {
      const bool a = at(x, y) > level, b = at(x + 1, y) > level, c = at(x + 1, y + 1) > level, d = at(x, y + 1) > level;
      const int code = a | (b << 1) | (c << 2) | (d << 3);
      if (code == 0 || code == 15) continue;
      const EdgeKey top{x, y, true}, right{x + 1, y, false}, bottom{x, y + 1, true}, left{x, y, false};
      auto link = [&](const EdgeKey& from, const EdgeKey& to) { next[from] = to; };
      switch (code) {  // corners: a = (x,y), b = (x+1,y), c = (x+1,y+1), d = (x,y+1)
        case 1: link(left, top); break;
        case 2: link(top, right); break;
        case 3: link(left, right); break;
        case 4: link(right, bottom); break;
        case 5: link(left, top), link(right, bottom); break;  // saddle: keep the diagonals apart
        case 6: link(top, bottom); break;
        case 7: link(left, bottom); break;
        case 8: link(bottom, left); break;
        case 9: link(bottom, top); break;
        case 10: link(top, right), link(bottom, left); break;
        case 11: link(bottom, right); break;
        case 12: link(right, left); break;
        case 13: link(right, top); break;
        case 14: link(top, left); break;
      }
    }
  }
  std::vector<std::vector<Eigen::Vector2d>> loops;
  while (!next.empty()) {
    const EdgeKey start = next.begin()->first;
    std::vector<Eigen::Vector2d> loop;
    EdgeKey e = start;
    while (true) {
      auto it = next.find(e);
      if (it == next.end()) break;
      loop.push_back(point(e));
      const EdgeKey n = it->second;
      next.erase(it);
      e = n;
      if (!(e < start) && !(start < e)) break;
    }
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  std::stable_sort(loops.begin(), loops.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return loops;
}

}  // namespace graspsim
