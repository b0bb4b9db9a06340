// Bench-only harness (make bench-larcfm): larcfm's WeatherUtil::reRouteWx on the layouts of
// studies/peers/layouts.py. Written for wxavoid; calls the larcfm API only (no larcfm code here).
// stdin: "grid_m leg_m n_polys" then per polygon "k x1 y1 ... xk yk" (metres, leg from (0,0) to (0,leg)).
// stdout: {"s_per_reroute": s, "intrudes": bool, "points": n, "length_m": m, ...}
// "intrudes": some segment of the returned Plan passes through the open interior of an input polygon, checked
// here in plain metres (exact segment/edge crossings, not larcfm's own containment test); "max_depth_m": the
// deepest such point's distance to that polygon's boundary (larcfm documents intrusions up to one grid cell).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <utility>
#include <vector>
#include "Plan.h"
#include "PolyPath.h"
#include "Position.h"
#include "SimplePoly.h"
#include "WeatherUtil.h"

using namespace larcfm;

typedef std::vector<std::pair<double, double> > Ring;

// Distance from (x, y) to the ring's boundary, and whether it is inside (even-odd rule).
static double boundary_dist(const Ring& r, double x, double y, bool* inside) {
    double d = INFINITY;
    bool in = false;
    for (size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
        double ax = r[j].first, ay = r[j].second, bx = r[i].first, by = r[i].second;
        if ((ay > y) != (by > y) && x < ax + (y - ay) * (bx - ax) / (by - ay)) in = !in;
        double ex = bx - ax, ey = by - ay, l2 = ex * ex + ey * ey;
        double t = l2 > 0 ? std::max(0.0, std::min(1.0, ((x - ax) * ex + (y - ay) * ey) / l2)) : 0.0;
        d = std::min(d, std::hypot(x - (ax + t * ex), y - (ay + t * ey)));
    }
    *inside = in;
    return d;
}

// Deepest point (distance to boundary, 0 if none) where segment a-b is strictly inside the ring: the segment is cut
// at every crossing with an edge, and each piece (entirely inside or outside) is sampled.
static double seg_depth(const Ring& r, double ax, double ay, double bx, double by) {
    std::vector<double> ts(1, 0.0);
    ts.push_back(1.0);
    double dx = bx - ax, dy = by - ay;
    for (size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
        double px = r[j].first, py = r[j].second, ex = r[i].first - px, ey = r[i].second - py;
        double den = dx * ey - dy * ex;
        if (den == 0.0) continue;  // parallel: a collinear overlap lies on the boundary, not inside
        double t = ((px - ax) * ey - (py - ay) * ex) / den, u = ((px - ax) * dy - (py - ay) * dx) / den;
        if (t > 0.0 && t < 1.0 && u >= 0.0 && u <= 1.0) ts.push_back(t);
    }
    std::sort(ts.begin(), ts.end());
    double depth = 0.0;
    for (size_t k = 0; k + 1 < ts.size(); k++) {
        for (int s = 1; s < 64; s++) {
            double t = ts[k] + (ts[k + 1] - ts[k]) * s / 64.0;
            bool in = false;
            double d = boundary_dist(r, ax + t * dx, ay + t * dy, &in);
            if (in && d > 1e-3) depth = std::max(depth, d);  // > 1 mm: not merely on the boundary
        }
    }
    return depth;
}

int main() {
    double grid = 0.0, leg = 0.0;
    int np = 0;
    if (!(std::cin >> grid >> leg >> np)) return 2;
    std::vector<PolyPath> paths;
    std::vector<Ring> rings(np);
    for (int i = 0; i < np; i++) {
        int k = 0;
        std::cin >> k;
        SimplePoly sp(0.0, 20000.0);
        for (int j = 0; j < k; j++) {
            double x = 0.0, y = 0.0;
            std::cin >> x >> y;
            sp.add(Position::mkXYZ(x, y, 0.0));
            rings[i].push_back(std::make_pair(x, y));
        }
        paths.push_back(PolyPath("cell" + std::to_string(i), sp));
    }
    const double gs = 92.6;     // m/s, 180 kt
    const double alt = 3000.0;  // m
    Plan own("own");
    own.add(Position::mkXYZ(0.0, 0.0, alt), 0.0);
    own.add(Position::mkXYZ(0.0, leg, alt), leg / gs);
    std::vector<PolyPath> none;
    const double buffer = 0.5 * leg;  // the grid extends +-leg/2 across the track, as wxavoid's
    std::pair<Plan, DensityGrid> r;
    int reps = 0;
    auto t0 = std::chrono::steady_clock::now();
    double el = 0.0;
    do {
        std::vector<PolyPath> p = paths;
        r = WeatherUtil::reRouteWx(own, p, grid, buffer, 1.0, -1.0, none, false, 0.0, 0.0, false);
        reps++;
        el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    } while (el < 0.3 && reps < 1000);
    const Plan& sol = r.first;
    double depth = 0.0;
    double len = 0.0;
    for (int i = 0; i + 1 < sol.size(); i++) {
        Position a = sol.point(i).position(), b = sol.point(i + 1).position();
        len += a.distanceH(b);
        for (size_t c = 0; c < rings.size(); c++) depth = std::max(depth, seg_depth(rings[c], a.x(), a.y(), b.x(), b.y()));
    }
    const bool intr = depth > 0.0;
    std::printf("{\"s_per_reroute\": %.9g, \"intrudes\": %s, \"max_depth_m\": %.1f, \"points\": %d, \"length_m\": %.1f, "
                "\"error\": %s, \"reps\": %d}\n",
                el / reps, intr ? "true" : "false", depth, sol.size(), len, sol.hasError() ? "true" : "false", reps);
    return sol.size() >= 2 ? 0 : 1;
}
