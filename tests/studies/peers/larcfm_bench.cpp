// Bench-only harness (make bench-larcfm): larcfm's WeatherUtil::reRouteWx on the layouts of
// tests/studies/peers/layouts.py. Written for wxavoid; calls the larcfm API only (no larcfm code here).
// stdin: "grid_m leg_m n_polys" then per polygon "k x1 y1 ... xk yk" (metres, leg from (0,0) to (0,leg)).
// stdout: {"s_per_reroute": s, "intrudes": bool, "points": n, "length_m": m}
#include <chrono>
#include <cstdio>
#include <iostream>
#include <vector>
#include "Plan.h"
#include "PolyPath.h"
#include "Position.h"
#include "SimplePoly.h"
#include "WeatherUtil.h"

using namespace larcfm;

int main() {
    double grid = 0.0, leg = 0.0;
    int np = 0;
    if (!(std::cin >> grid >> leg >> np)) return 2;
    std::vector<PolyPath> paths;
    for (int i = 0; i < np; i++) {
        int k = 0;
        std::cin >> k;
        SimplePoly sp(0.0, 20000.0);
        for (int j = 0; j < k; j++) {
            double x = 0.0, y = 0.0;
            std::cin >> x >> y;
            sp.add(Position::mkXYZ(x, y, 0.0));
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
    bool intr = false;
    double len = 0.0;
    for (int i = 0; i + 1 < sol.size(); i++) {
        Position a = sol.point(i).position(), b = sol.point(i + 1).position();
        len += a.distanceH(b);
        for (int s = 0; s <= 200 && !intr; s++) {
            double f = s / 200.0;
            Position q = Position::mkXYZ(a.x() + f * (b.x() - a.x()), a.y() + f * (b.y() - a.y()), alt);
            for (size_t c = 0; c < paths.size() && !intr; c++) {
                if (paths[c].contains2D(q, 0.0)) intr = true;
            }
        }
    }
    std::printf("{\"s_per_reroute\": %.9g, \"intrudes\": %s, \"points\": %d, \"length_m\": %.1f, \"error\": %s}\n",
                el / reps, intr ? "true" : "false", sol.size(), len, sol.hasError() ? "true" : "false");
    return sol.size() >= 2 ? 0 : 1;
}
