#pragma once
// The shortest route of the robot centre between two points of a costmap, for the physical bound
// L / v_max + v_max / a_max of closed-loop tests (issue 13). Same definition as L in
// benchmarks/closed_loop.py, so the tests and the benchmark judge runs by one bound:
//   1. an 8-connected shortest grid path over the cells whose cost is below a threshold (the
//      costmap's "inscribed": the centre farther than the inscribed radius from every obstacle),
//      Dijkstra from the goal's cell, the path read from the start's cell downhill;
//   2. that path pulled taut: from each kept vertex the farthest later vertex whose straight
//      segment stays on usable cells (sampled every quarter cell) is kept next, since an
//      8-connected path is up to 8.2 % longer than the straight route it stands for; repeated on
//      the taut route resampled every cell until it stops getting shorter (one greedy pass
//      depends on where the grid path's vertices happen to lie).

#include "kinonav/map/Costmap.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace kinonav::test {

struct RoutePoint {
  double x = 0.0, y = 0.0;
};

inline double routeLength(const std::vector<RoutePoint>& route) {
  double length = 0.0;
  for (std::size_t k = 1; k < route.size(); ++k)
    length += std::hypot(route[k].x - route[k - 1].x, route[k].y - route[k - 1].y);
  return length;
}

/// The taut route from (sx, sy) to (gx, gy) over the cells with cost below \p threshold; empty
/// when the two are not connected. Start and goal cells count as usable.
inline std::vector<RoutePoint> shortestRoute(const Costmap& costmap, std::uint8_t threshold, double sx, double sy,
                                             double gx, double gy) {
  const OccupancyGrid& grid = costmap.grid();
  const int w = grid.width(), h = grid.height();
  const double res = costmap.resolution();
  auto cellOf = [&](double x, double y, int& cx, int& cy) {
    cx = static_cast<int>(std::floor((x - grid.originX()) / res));
    cy = static_cast<int>(std::floor((y - grid.originY()) / res));
    return cx >= 0 && cy >= 0 && cx < w && cy < h;
  };
  int scx, scy, gcx, gcy;
  if (!cellOf(sx, sy, scx, scy) || !cellOf(gx, gy, gcx, gcy)) return {};
  const int start = scy * w + scx, goal = gcy * w + gcx;
  auto usable = [&](int index) {
    return index == start || index == goal || costmap.cellCost(index % w, index / w) < threshold;
  };

  // 1. Dijkstra from the goal; diagonal moves need both orthogonal neighbours usable.
  std::vector<double> dist(static_cast<std::size_t>(w) * h, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  dist[goal] = 0.0;
  open.push({0.0, goal});
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  auto neighbour = [&](int index, int k, int& next) {
    const int cx = index % w + dx[k], cy = index / w + dy[k];
    if (cx < 0 || cy < 0 || cx >= w || cy >= h) return false;
    next = cy * w + cx;
    if (!usable(next)) return false;
    if (k >= 4 && (!usable(index / w * w + cx) || !usable(cy * w + index % w))) return false;
    return true;
  };
  while (!open.empty()) {
    const auto [d, index] = open.top();
    open.pop();
    if (d > dist[index]) continue;
    if (index == start) break;
    for (int k = 0; k < 8; ++k) {
      int next;
      if (!neighbour(index, k, next)) continue;
      const double nd = d + (k < 4 ? res : res * std::sqrt(2.0));
      if (nd < dist[next]) {
        dist[next] = nd;
        open.push({nd, next});
      }
    }
  }
  if (!std::isfinite(dist[start])) return {};

  // The grid path, start to goal, through cell centres (the end points themselves at its ends).
  auto centre = [&](int index) {
    return RoutePoint{grid.originX() + (index % w + 0.5) * res, grid.originY() + (index / w + 0.5) * res};
  };
  std::vector<RoutePoint> path{{sx, sy}};
  for (int index = start; index != goal;) {
    int best = -1;
    double bestDist = dist[index];
    for (int k = 0; k < 8; ++k) {
      int next;
      if (!neighbour(index, k, next)) continue;
      const double through = dist[next] + (k < 4 ? res : res * std::sqrt(2.0));
      if (dist[next] < bestDist && through <= dist[index] + 1e-9) {
        best = next;
        bestDist = dist[next];
      }
    }
    if (best < 0) return {};  // cannot happen on a Dijkstra field; guards the loop
    index = best;
    if (index != goal) path.push_back(centre(index));
  }
  path.push_back({gx, gy});

  // 2. Pull taut, then again over the taut route resampled every cell (so a later pass may cut
  //    to a point between two vertices), until the length stops shrinking.
  auto visible = [&](const RoutePoint& a, const RoutePoint& b) {
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / (0.25 * res))));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      int cx, cy;
      if (!cellOf(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), cx, cy) || !usable(cy * w + cx)) return false;
    }
    return true;
  };
  auto pull = [&](const std::vector<RoutePoint>& points) {
    std::vector<RoutePoint> taut{points.front()};
    for (std::size_t k = 0; k + 1 < points.size();) {
      std::size_t far = k + 1;
      while (far + 1 < points.size() && visible(points[k], points[far + 1])) ++far;
      taut.push_back(points[far]);
      k = far;
    }
    return taut;
  };
  auto resample = [&](const std::vector<RoutePoint>& points) {
    std::vector<RoutePoint> dense{points.front()};
    for (std::size_t k = 1; k < points.size(); ++k) {
      const RoutePoint a = points[k - 1], b = points[k];
      const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / res)));
      for (int i = 1; i <= n; ++i) dense.push_back({a.x + (b.x - a.x) * i / n, a.y + (b.y - a.y) * i / n});
    }
    return dense;
  };
  std::vector<RoutePoint> taut = pull(path);
  for (int pass = 0; pass < 20; ++pass) {
    std::vector<RoutePoint> next = pull(resample(taut));
    if (routeLength(next) > routeLength(taut) - 1e-6) break;
    taut = std::move(next);
  }
  return taut;
}

}  // namespace kinonav::test
