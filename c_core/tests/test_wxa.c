/* C tests of the generated core, spec-independent (sizes from wxa_config.h).
 * Built and run under ASan + UBSan by `make test-c`. Prints "N passed, N failed". */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "wxa_planner.h"

/* WXA-REQ-033: the budgets of wxa_planner.h hold for this compiler (a negative array size stops the build). */
typedef char check_sizeof_problem[(sizeof(wxa_problem_t) == WXA_SIZEOF_PROBLEM) ? 1 : -1];
typedef char check_sizeof_workspace[(sizeof(wxa_workspace_t) == WXA_SIZEOF_WORKSPACE) ? 1 : -1];
typedef char check_sizeof_result[(sizeof(wxa_result_t) == WXA_SIZEOF_RESULT) ? 1 : -1];
typedef char check_sizeof_weather[(sizeof(wxa_weather_t) == WXA_SIZEOF_WEATHER) ? 1 : -1];
typedef char check_expansion_bound[(WXA_MAX_EXPANDED == 3u * WXA_MAX_GRID_SIDE * WXA_MAX_GRID_SIDE + 1u) ? 1 : -1];

static unsigned g_pass = 0u;
static unsigned g_fail = 0u;

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (cond) {                                                        \
            g_pass++;                                                      \
        } else {                                                           \
            g_fail++;                                                      \
            printf("FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond);         \
        }                                                                  \
    } while (0)

static wxa_problem_t pb;
static wxa_workspace_t ws;
static wxa_result_t res;
static wxa_result_t res2;

#define D 18520.0

/* A 10-spacing leg north in the local frame with one square cell ahead. */
static void base_problem(void)
{
    wxa_problem_init(&pb);
    pb.frame = WXA_FRAME_LOCAL;
    pb.source.x = 0.0;
    pb.source.y = 0.0;
    pb.target.x = 0.0;
    pb.target.y = 10.0 * D;
    pb.n_forecasts = 1u;
    pb.forecasts[0].n_cells = 1u;
    pb.forecasts[0].cells[0].n_vertices = 4u;
    pb.forecasts[0].cells[0].x[0] = -D;
    pb.forecasts[0].cells[0].y[0] = 3.0 * D;
    pb.forecasts[0].cells[0].x[1] = D;
    pb.forecasts[0].cells[0].y[1] = 3.0 * D;
    pb.forecasts[0].cells[0].x[2] = D;
    pb.forecasts[0].cells[0].y[2] = 5.0 * D;
    pb.forecasts[0].cells[0].x[3] = -D;
    pb.forecasts[0].cells[0].y[3] = 5.0 * D;
}

/* Verifies: WXA-REQ-001 */
static void test_null_pointers(void)
{
    base_problem();
    CHECK(wxa_plan(NULL, &ws, &res) == WXA_E_NULL_POINTER);
    CHECK(wxa_plan(&pb, NULL, &res) == WXA_E_NULL_POINTER);
    CHECK(wxa_plan(&pb, &ws, NULL) == WXA_E_NULL_POINTER);
    CHECK(wxa_params_default(NULL) == WXA_E_NULL_POINTER);
    CHECK(wxa_problem_init(NULL) == WXA_E_NULL_POINTER);
}

/* Verifies: WXA-REQ-012, WXA-REQ-020, WXA-REQ-022 */
static void test_plan_around_a_cell(void)
{
    uint32_t i;
    uint32_t forward = 1u;
    base_problem();
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_OK);
    CHECK(res.status == WXA_OK);
    CHECK(res.n == 11u);
    CHECK(res.n_path == 11u);
    CHECK(res.through_weather == 0u);
    CHECK(res.path_nodes[0].col == 0u && res.path_nodes[0].row == 5u);
    CHECK(res.path_nodes[10].col == 10u && res.path_nodes[10].row == 5u);
    for (i = 1u; i < res.n_path; i++) {
        const int dr = (int)res.path_nodes[i].row - (int)res.path_nodes[i - 1u].row;
        if ((res.path_nodes[i].col != res.path_nodes[i - 1u].col + 1u) || (dr < -1) || (dr > 1)) {
            forward = 0u;
        }
    }
    CHECK(forward == 1u);
    CHECK(res.n_waypoints >= 4u);     /* it has to leave the leg and come back */
    CHECK(res.n_planned == 1u);
    CHECK(res.cost > 10.0 * D);
    CHECK(fabs(res.path[10].y - 10.0 * D) < 1e-6);
}

/* Verifies: WXA-REQ-025 */
static void test_repeatable_and_reentrant(void)
{
    base_problem();
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_OK);
    /* dirty the workspace with another plan, then repeat */
    pb.params.zeta_c = 3.0;
    CHECK(wxa_plan(&pb, &ws, &res2) == WXA_OK);
    pb.params.zeta_c = WXA_DEFAULT_ZETA_C;
    CHECK(wxa_plan(&pb, &ws, &res2) == WXA_OK);
    CHECK(res.cost == res2.cost);
    CHECK(res.n_path == res2.n_path);
    CHECK(memcmp(res.path_nodes, res2.path_nodes, sizeof(res.path_nodes[0]) * res.n_path) == 0);
    CHECK(res.expanded == res2.expanded);
}

/* Verifies: WXA-REQ-002, WXA-REQ-003, WXA-REQ-004, WXA-REQ-006, WXA-REQ-007, WXA-REQ-010, WXA-REQ-011, WXA-REQ-024 */
static void test_bad_inputs(void)
{
    base_problem();
    pb.source.x = NAN;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_NONFINITE && res.status == WXA_E_NONFINITE);
    base_problem();
    pb.target.y = INFINITY;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_NONFINITE);
    base_problem();
    pb.target.y = 0.0;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_DEGENERATE_LEG);
    base_problem();
    pb.target.y = 1000.0 * D;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_LEG_TOO_LONG);
    base_problem();
    pb.forecasts[0].n_cells = WXA_MAX_CELLS + 1u;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_TOO_MANY_CELLS);
    base_problem();
    pb.forecasts[0].cells[0].n_vertices = WXA_MAX_VERTICES + 1u;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_TOO_MANY_VERTICES);
    base_problem();
    pb.forecasts[0].cells[0].n_vertices = 0xFFFFFFFFu;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_TOO_MANY_VERTICES);
    base_problem();
    pb.forecasts[0].cells[0].n_vertices = 2u;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_CELL_DEGENERATE);
    base_problem();
    pb.forecasts[0].cells[0].x[1] = -0.5 * D;     /* reflex vertex */
    pb.forecasts[0].cells[0].y[1] = 4.0 * D;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_CELL_NONCONVEX);
    base_problem();
    pb.n_forecasts = 0u;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_FORECAST_COUNT);
    base_problem();
    pb.n_forecasts = WXA_MAX_FORECASTS + 1u;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_FORECAST_COUNT);
    base_problem();
    pb.params.n_intent = 0u;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_PARAM_RANGE);
    base_problem();
    pb.params.obstacle_test = 7u;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_PARAM_RANGE);
    base_problem();
    pb.params.radar_rule = 9u;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_PARAM_RANGE);
    base_problem();
    pb.frame = 5u;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_PARAM_RANGE);
    base_problem();
    pb.params.epsilon = 0.0;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_PARAM_RANGE);
    base_problem();
    pb.params.radar_rule = WXA_RADAR_ON;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_PREVIOUS_INVALID);
    base_problem();
    pb.has_active = 1u;
    pb.active.x = 0.3 * D;
    pb.active.y = 2.0 * D;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_ACTIVE_OFF_GRID);
    pb.active.x = -5.0 * D;
    pb.active.y = 8.0 * D;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_ACTIVE_UNREACHABLE);
    base_problem();
    pb.frame = WXA_FRAME_GEO;
    pb.source.x = 9.2;
    pb.source.y = 91.0;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_COORDINATE_RANGE);
}

/* A leg along the 60th parallel, lon 0 -> 3.5 deg, and a thin cell north of it over 80 % of
 * the leg: southern edge on lat 60.05 (middle vertex raised by south_dent), northern edge on
 * lat 60.1 (middle vertex raised by north_bulge). Projected, parallels sag towards the equator
 * by about a kilometre here, so a lon/lat-convex ring can be reflex in the leg frame and back. */
static void thin_cell_problem(double south_dent, double north_bulge)
{
    static const double lon[6] = {0.35, 1.75, 3.15, 3.15, 1.75, 0.35};
    const double lat[6] = {60.05, 60.05 + south_dent, 60.05, 60.1, 60.1 + north_bulge, 60.1};
    uint32_t i;
    wxa_problem_init(&pb);
    pb.frame = WXA_FRAME_GEO;
    pb.source.x = 0.0;
    pb.source.y = 60.0;
    pb.target.x = 3.5;
    pb.target.y = 60.0;
    pb.n_forecasts = 1u;
    pb.forecasts[0].n_cells = 1u;
    pb.forecasts[0].cells[0].n_vertices = 6u;
    for (i = 0u; i < 6u; i++) {
        pb.forecasts[0].cells[0].x[i] = lon[i];
        pb.forecasts[0].cells[0].y[i] = lat[i];
    }
}

/* Verifies: WXA-REQ-005, WXA-REQ-006 */
static void test_cells_judged_in_their_own_frame(void)
{
    /* convex in lon/lat (northern middle vertex raised 0.001 deg), reflex in the leg frame: plans */
    thin_cell_problem(0.0, 0.001);
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_OK);
    CHECK(res.through_weather == 0u);
    /* the same in clockwise order, closed GeoJSON-style: the same plan */
    {
        wxa_cell_t *c = &pb.forecasts[0].cells[0];
        uint32_t i;
        for (i = 0u; i < 3u; i++) {
            const double tx = c->x[i];
            const double ty = c->y[i];
            c->x[i] = c->x[5u - i];
            c->y[i] = c->y[5u - i];
            c->x[5u - i] = tx;
            c->y[5u - i] = ty;
        }
        c->x[6] = c->x[0];
        c->y[6] = c->y[0];
        c->n_vertices = 7u;
    }
    CHECK(wxa_plan(&pb, &ws, &res2) == WXA_OK);
    CHECK(res.cost == res2.cost && res.expanded == res2.expanded);
    /* not convex in lon/lat (southern middle vertex dented inwards), convex in the leg frame: rejected */
    thin_cell_problem(0.001, 0.0);
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_CELL_NONCONVEX);
    CHECK(res.err_forecast == 0u && res.err_cell == 0u);
    /* collinear vertices on every edge: planned exactly as the plain square (same hull) */
    base_problem();
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_OK);
    {
        static const double sx[8] = {D, D, D, 0.0, -D, -D, -D, 0.0};
        static const double sy[8] = {3.0 * D, 4.0 * D, 5.0 * D, 5.0 * D, 5.0 * D, 4.0 * D, 3.0 * D, 3.0 * D};
        uint32_t i;
        pb.forecasts[0].cells[0].n_vertices = 8u;
        for (i = 0u; i < 8u; i++) {
            pb.forecasts[0].cells[0].x[i] = sx[i];
            pb.forecasts[0].cells[0].y[i] = sy[i];
        }
    }
    CHECK(wxa_plan(&pb, &ws, &res2) == WXA_OK);
    CHECK(res.cost == res2.cost && res.n_path == res2.n_path && res.expanded == res2.expanded);
    CHECK(memcmp(res.path_nodes, res2.path_nodes, sizeof(res.path_nodes[0]) * res.n_path) == 0);
    /* all vertices on one line in the leg frame after a convex ring in its own frame cannot happen
       for real cells; a ring collinear in its own frame is degenerate already */
    base_problem();
    pb.forecasts[0].cells[0].x[2] = 3.0 * D;
    pb.forecasts[0].cells[0].y[2] = 3.0 * D;
    pb.forecasts[0].cells[0].n_vertices = 3u;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_CELL_DEGENERATE);
}

/* Verifies: WXA-REQ-001 */
static void test_status_names(void)
{
    CHECK(strcmp(wxa_status_name(WXA_OK), "ok") == 0);
    CHECK(strcmp(wxa_status_name(WXA_E_NONFINITE), "nonfinite") == 0);
    CHECK(strcmp(wxa_status_name(-1), "unknown") == 0);
    CHECK(strcmp(wxa_status_name(WXA_STATUS_COUNT), "unknown") == 0);
    CHECK(strlen(wxa_spec_digest()) == 16u);
}

/* xorshift64: deterministic garbage */
static uint64_t rng_state = 0x9E3779B97F4A7C15u;
static uint64_t next_u64(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return rng_state;
}

/* Random bytes everywhere (with small counts half the time): any status, no UB. */
/* Verifies: WXA-REQ-001, WXA-REQ-002, WXA-REQ-025 */
static void test_garbage_never_crashes(void)
{
    unsigned i;
    unsigned ok = 0u;
    unsigned answered = 0u;
    for (i = 0u; i < 300u; i++) {
        unsigned char *p = (unsigned char *)&pb;
        size_t k;
        wxa_status_t st;
        for (k = 0u; k < sizeof(pb); k += 8u) {
            const uint64_t r = next_u64();
            memcpy(p + k, &r, (sizeof(pb) - k) < 8u ? (sizeof(pb) - k) : 8u);
        }
        if ((i % 2u) == 0u) {
            base_problem();
            pb.source.x = (double)(int64_t)(next_u64() % 200001u) - 100000.0;
            pb.target.y = (double)(next_u64() % 1000000u);
            pb.params.n_intent = (uint32_t)(next_u64() % 10u);
            pb.forecasts[0].cells[0].x[next_u64() % 4u] = (double)(int64_t)(next_u64() % 100000u) - 50000.0;
        }
        st = wxa_plan(&pb, &ws, &res);
        if ((st >= 0) && (st < WXA_STATUS_COUNT) && (res.status == st)) {
            answered++;
        }
        if (st == WXA_OK) {
            ok++;
        }
    }
    CHECK(answered == 300u);
    CHECK(ok > 0u);
    printf("garbage: %u of 300 planned, the rest rejected with a status\n", ok);
}

/* WXA-REQ-034: the leg's projection on its own; the centre maps to (0, 0) and back. */
static void test_project(void)
{
    wxa_point_t s = {9.2, 47.5};
    wxa_point_t t = {12.0, 50.0};
    wxa_point_t m;
    wxa_point_t back;
    wxa_point_t bad = {181.0, 0.0};
    CHECK(wxa_project(&s, &t, &s, &m) == WXA_OK);
    CHECK(wxa_unproject(&s, &t, &m, &back) == WXA_OK);
    CHECK(fabs(back.x - s.x) < 1e-9 && fabs(back.y - s.y) < 1e-9);
    CHECK(wxa_project(&s, &t, &bad, &m) == WXA_E_COORDINATE_RANGE);
    CHECK(wxa_project(NULL, &t, &s, &m) == WXA_E_NULL_POINTER);
    CHECK(wxa_unproject(&s, &t, &m, NULL) == WXA_E_NULL_POINTER);
}

/* WXA-REQ-032: every error names its field; "no error" is WXA_FIELD_NONE, distinct from cell 0 of set 0. */
static void test_located_errors(void)
{
    base_problem();
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_OK && res.err.field == WXA_FIELD_NONE);
    pb.target.y = INFINITY;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_NONFINITE && res.err.field == WXA_FIELD_TARGET && res.err.axis == 1u);
    base_problem();
    pb.params.zeta_c = -1.0;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_PARAM_RANGE && res.err.field == WXA_FIELD_ZETA_C &&
          res.err.value == -1.0 && res.err.lo == WXA_ZETA_C_MIN && res.err.hi == WXA_ZETA_C_MAX);
    base_problem();
    pb.forecasts[0].cells[0].y[2] = 2.0e8;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_COORDINATE_RANGE && res.err.field == WXA_FIELD_VERTEX &&
          res.err.forecast == 0u && res.err.cell_index == 0u && res.err.vertex == 2u && res.err.axis == 1u &&
          res.err.hi == WXA_LOCAL_COORD_LIMIT_M);
    base_problem();
    pb.forecasts[0].cells[0].n_vertices = 2u;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_CELL_DEGENERATE && res.err.field == WXA_FIELD_CELL && res.err.axis == WXA_AXIS_NONE);
    base_problem();
    pb.n_forecasts = 0u;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_FORECAST_COUNT && res.err.field == WXA_FIELD_FORECASTS);
    base_problem();
    pb.params.radar_rule = WXA_RADAR_ON;
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_PREVIOUS_INVALID && res.err.field == WXA_FIELD_RADAR_RULE);
}

/* WXA-REQ-031: finite inputs whose forecast overflows give a status, never inf/NaN with ok. */
static wxa_weather_t fc_scans[2];
static wxa_weather_t fc_out[WXA_MAX_FORECASTS];
static wxa_error_t fc_err;
static wxa_status_t forecast_case(double t_s, double dt_s, double lead_s, double gate_mps)
{
    wxa_forecast_params_t fp;
    uint32_t s;
    memset(fc_scans, 0, sizeof fc_scans);
    for (s = 0u; s < 2u; s++) {
        wxa_cell_t *cp = &fc_scans[s].cells[0];
        const double off = (s == 0u) ? 0.0 : 500.0;
        fc_scans[s].n_cells = 1u;
        cp->n_vertices = 3u;
        cp->x[0] = off;           cp->y[0] = off;
        cp->x[1] = off + 1000.0;  cp->y[1] = off;
        cp->x[2] = off;           cp->y[2] = off + 1000.0;
    }
    fp.t_s = t_s;
    fp.dt_s = dt_s;
    fp.lead_s = lead_s;
    fp.gate_mps = gate_mps;
    fp.n = WXA_MAX_FORECASTS;
    return wxa_forecast(&fc_scans[0], &fc_scans[1], &fp, fc_out, &fc_err);
}

/* WXA-REQ-030, WXA-REQ-032: every bad forecast input is located (field, scan, cell, vertex, axis, limits);
 * an ok call and a NULL-pointer call leave err at "no location". */
static void test_forecast_errors_located(void)
{
    wxa_forecast_params_t fp = {120.0, 100.0, 0.0, 40.0, 1u};
    CHECK(forecast_case(0.0, 100.0, 0.0, 40.0) == WXA_E_PARAM_RANGE && fc_err.field == WXA_FIELD_T_S);
    CHECK(forecast_case(0.0, NAN, 0.0, 40.0) == WXA_E_PARAM_RANGE && fc_err.field == WXA_FIELD_T_S);  /* T_s first */
    CHECK(forecast_case(120.0, INFINITY, 0.0, 40.0) == WXA_E_NONFINITE && fc_err.field == WXA_FIELD_DT_S);
    CHECK(forecast_case(120.0, 100.0, -150.0, 40.0) == WXA_E_PARAM_RANGE && fc_err.field == WXA_FIELD_LEAD_S &&
          fc_err.value == -150.0 && fc_err.lo == -100.0);
    CHECK(forecast_case(120.0, 100.0, 0.0, NAN) == WXA_E_NONFINITE && fc_err.field == WXA_FIELD_GATE_MPS);
    CHECK(forecast_case(120.0, 100.0, 0.0, -1.0) == WXA_E_PARAM_RANGE && fc_err.field == WXA_FIELD_GATE_MPS);
    CHECK(forecast_case(120.0, 100.0, 0.0, 40.0) == WXA_OK && fc_err.field == WXA_FIELD_NONE &&
          fc_err.axis == WXA_AXIS_NONE);
    fc_scans[1].cells[0].y[2] = NAN;
    CHECK(wxa_forecast(&fc_scans[0], &fc_scans[1], &fp, fc_out, &fc_err) == WXA_E_NONFINITE);
    CHECK(fc_err.field == WXA_FIELD_SCAN_VERTEX && fc_err.forecast == 2u && fc_err.cell_index == 0u &&
          fc_err.vertex == 2u && fc_err.axis == 1u);
    fc_scans[0].cells[0].n_vertices = WXA_MAX_VERTICES + 1u;
    CHECK(wxa_forecast(&fc_scans[0], &fc_scans[1], &fp, fc_out, &fc_err) == WXA_E_TOO_MANY_VERTICES);
    CHECK(fc_err.field == WXA_FIELD_SCAN_CELL && fc_err.forecast == 1u && fc_err.value == (double)(WXA_MAX_VERTICES + 1u) &&
          fc_err.hi == (double)WXA_MAX_VERTICES && fc_err.axis == WXA_AXIS_NONE);
    fc_scans[0].n_cells = WXA_MAX_CELLS + 1u;
    CHECK(wxa_forecast(&fc_scans[0], &fc_scans[1], &fp, fc_out, &fc_err) == WXA_E_TOO_MANY_CELLS);
    CHECK(fc_err.field == WXA_FIELD_SCAN && fc_err.forecast == 1u && fc_err.hi == (double)WXA_MAX_CELLS);
    fp.n = 0u;
    CHECK(wxa_forecast(&fc_scans[0], &fc_scans[1], &fp, fc_out, &fc_err) == WXA_E_PARAM_RANGE);
    CHECK(fc_err.field == WXA_FIELD_FORECAST_N && fc_err.value == 0.0 && fc_err.hi == (double)WXA_MAX_FORECASTS);
    CHECK(wxa_forecast(&fc_scans[0], &fc_scans[1], &fp, NULL, &fc_err) == WXA_E_NULL_POINTER && fc_err.field == WXA_FIELD_NONE);
    CHECK(wxa_forecast(&fc_scans[0], &fc_scans[1], &fp, fc_out, NULL) == WXA_E_NULL_POINTER);
}

static void test_forecast_outputs_finite(void)
{
    const double sub = 4.9406564584124654e-324;   /* smallest subnormal */
    CHECK(forecast_case(120.0, 100.0, 0.0, 40.0) == WXA_OK);
    CHECK(forecast_case(120.0, 100.0, -100.0, 40.0) == WXA_OK);
    CHECK(forecast_case(sub, 100.0, 0.0, INFINITY) == WXA_E_FORECAST_NONFINITE);
    CHECK(forecast_case(sub, 100.0, -100.0, INFINITY) == WXA_E_FORECAST_NONFINITE);
    CHECK(forecast_case(120.0, 1e308, 0.0, 40.0) == WXA_E_FORECAST_NONFINITE);
    /* WXA-REQ-032: the moved vertex 0 of cell 0 in out[0] overflows first (x: vx > 0) */
    CHECK(fc_err.field == WXA_FIELD_OUT_VERTEX && fc_err.forecast == 0u && fc_err.cell_index == 0u &&
          fc_err.vertex == 0u && fc_err.axis == 0u && isinf(fc_err.value));
    CHECK(forecast_case(sub, 100.0, 0.0, INFINITY) == WXA_E_FORECAST_NONFINITE);
    CHECK(fc_err.field == WXA_FIELD_VELOCITY && fc_err.cell_index == 0u && fc_err.axis == 0u);
    CHECK(strcmp(wxa_status_name(WXA_E_FORECAST_NONFINITE), "forecast_nonfinite") == 0);
}

/* WXA-REQ-035: every checked entry point refuses another spec's digest or a wrong struct size and writes
 * nothing; with this header's digest and sizes it runs (the header's macros pass them everywhere else). */
static void test_abi_mismatch(void)
{
    wxa_params_t prm;
    wxa_forecast_params_t fp;
    wxa_point_t s = {9.2, 47.5};
    wxa_point_t t = {12.0, 50.0};
    wxa_point_t o = {7.0, 8.0};
    const uint32_t dg = WXA_ABI_DIGEST;
    memset(&prm, 0xA5, sizeof prm);
    CHECK(wxa_params_default_abi(&prm, dg ^ 1u, sizeof prm) == WXA_E_ABI_MISMATCH);
    CHECK(wxa_params_default_abi(&prm, dg, sizeof prm + 8u) == WXA_E_ABI_MISMATCH);
    CHECK(prm.n_intent == 0xA5A5A5A5u);
    CHECK(wxa_params_default_abi(&prm, dg, sizeof prm) == WXA_OK && prm.n_intent >= 1u);
    CHECK(forecast_case(120.0, 100.0, 0.0, 40.0) == WXA_OK);      /* fc_scans filled, fc_out written */
    memset(fc_out, 0x5A, sizeof fc_out);
    fp.t_s = 120.0;
    fp.dt_s = 100.0;
    fp.lead_s = 0.0;
    fp.gate_mps = 40.0;
    fp.n = 1u;
    CHECK(wxa_forecast_abi(&fc_scans[0], &fc_scans[1], &fp, fc_out, &fc_err, dg ^ 1u, sizeof(wxa_weather_t), sizeof fp, sizeof fc_err) == WXA_E_ABI_MISMATCH);
    CHECK(wxa_forecast_abi(&fc_scans[0], &fc_scans[1], &fp, fc_out, &fc_err, dg, sizeof(wxa_weather_t) - 8u, sizeof fp, sizeof fc_err) == WXA_E_ABI_MISMATCH);
    CHECK(wxa_forecast_abi(&fc_scans[0], &fc_scans[1], &fp, fc_out, &fc_err, dg, sizeof(wxa_weather_t), sizeof fp + 8u, sizeof fc_err) == WXA_E_ABI_MISMATCH);
    CHECK(wxa_forecast_abi(&fc_scans[0], &fc_scans[1], &fp, fc_out, &fc_err, dg, sizeof(wxa_weather_t), sizeof fp, sizeof fc_err - 8u) == WXA_E_ABI_MISMATCH);
    CHECK(fc_out[0].n_cells == 0x5A5A5A5Au);
    CHECK(wxa_forecast_abi(&fc_scans[0], &fc_scans[1], &fp, fc_out, &fc_err, dg, sizeof(wxa_weather_t), sizeof fp, sizeof fc_err) == WXA_OK &&
          fc_out[0].n_cells == 1u);
    CHECK(wxa_project_abi(&s, &t, &s, &o, dg ^ 1u, sizeof o) == WXA_E_ABI_MISMATCH);
    CHECK(wxa_project_abi(&s, &t, &s, &o, dg, sizeof o / 2u) == WXA_E_ABI_MISMATCH);
    CHECK(wxa_unproject_abi(&s, &t, &s, &o, dg ^ 1u, sizeof o) == WXA_E_ABI_MISMATCH);
    CHECK(wxa_unproject_abi(&s, &t, &s, &o, dg, sizeof o * 2u) == WXA_E_ABI_MISMATCH);
    CHECK(o.x == 7.0 && o.y == 8.0);
    CHECK(wxa_project_abi(&s, &t, &s, &o, dg, sizeof o) == WXA_OK && o.x != 7.0);
    CHECK(wxa_unproject_abi(&s, &t, &o, &o, dg, sizeof o) == WXA_OK && fabs(o.x - s.x) < 1e-9 && fabs(o.y - s.y) < 1e-9);
}

int main(void)
{
    test_null_pointers();
    test_plan_around_a_cell();
    test_repeatable_and_reentrant();
    test_bad_inputs();
    test_cells_judged_in_their_own_frame();
    test_status_names();
    test_garbage_never_crashes();
    test_forecast_outputs_finite();
    test_forecast_errors_located();
    test_located_errors();
    test_project();
    test_abi_mismatch();
    printf("spec %s: sizeof problem %zu, workspace %zu, result %zu bytes\n", WXA_SPEC_NAME, sizeof(pb), sizeof(ws), sizeof(res));
    printf("%u passed, %u failed\n", g_pass, g_fail);
    return (g_fail == 0u) ? 0 : 1;
}
