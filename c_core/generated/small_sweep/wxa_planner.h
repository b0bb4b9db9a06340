/* generated from spec e9463e759f831e65 by codegen 1.0.0+35a2935f — do not edit */
/**
 * @file wxa_planner.h
 * @brief Weather-avoidance grid planner (column sweep): types and API.
 *
 * Reentrant: no global state; the caller owns the problem, the workspace and
 * the result (static or stack storage, no heap). Every function validates its
 * inputs and answers with a wxa_status_t.
 */
#ifndef WXA_PLANNER_H
#define WXA_PLANNER_H

#include <stddef.h>
#include <stdint.h>
#include "wxa_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Status codes (WXA-REQ-001..011, -024): 0 = success. */
typedef int32_t wxa_status_t;
#ifdef __cplusplus
/* C++ (-Wold-style-cast, -Wuseless-cast clean): plain int literals, int32_t is int on every target of this core. */
#define WXA_OK 0
#define WXA_E_NULL_POINTER 1
#define WXA_E_NONFINITE 2
#define WXA_E_PARAM_RANGE 3
#define WXA_E_COORDINATE_RANGE 4
#define WXA_E_FORECAST_COUNT 5
#define WXA_E_TOO_MANY_CELLS 6
#define WXA_E_TOO_MANY_VERTICES 7
#define WXA_E_CELL_DEGENERATE 8
#define WXA_E_CELL_NONCONVEX 9
#define WXA_E_DEGENERATE_LEG 10
#define WXA_E_LEG_TOO_LONG 11
#define WXA_E_ACTIVE_OFF_GRID 12
#define WXA_E_ACTIVE_UNREACHABLE 13
#define WXA_E_PREVIOUS_INVALID 14
#define WXA_E_INTERNAL 15
#define WXA_E_FORECAST_NONFINITE 16
#define WXA_E_ABI_MISMATCH 17
#else
#define WXA_OK ((wxa_status_t)0)  /* plan computed */
#define WXA_E_NULL_POINTER ((wxa_status_t)1)  /* a required pointer argument is NULL */
#define WXA_E_NONFINITE ((wxa_status_t)2)  /* a coordinate or parameter is NaN or infinite */
#define WXA_E_PARAM_RANGE ((wxa_status_t)3)  /* a parameter is outside its allowed range */
#define WXA_E_COORDINATE_RANGE ((wxa_status_t)4)  /* a coordinate is outside its allowed range */
#define WXA_E_FORECAST_COUNT ((wxa_status_t)5)  /* the number of weather sets is not 1..max_forecasts */
#define WXA_E_TOO_MANY_CELLS ((wxa_status_t)6)  /* a weather set holds more cells than the spec allows */
#define WXA_E_TOO_MANY_VERTICES ((wxa_status_t)7)  /* a cell holds more vertices than the spec allows */
#define WXA_E_CELL_DEGENERATE ((wxa_status_t)8)  /* a cell has fewer than 3 distinct vertices, a repeated vertex, a spike or no area */
#define WXA_E_CELL_NONCONVEX ((wxa_status_t)9)  /* a cell is not convex or winds more than once */
#define WXA_E_DEGENERATE_LEG ((wxa_status_t)10)  /* source and target coincide */
#define WXA_E_LEG_TOO_LONG ((wxa_status_t)11)  /* the leg needs a grid larger than the spec allows */
#define WXA_E_ACTIVE_OFF_GRID ((wxa_status_t)12)  /* the active waypoint is not a node of the leg's grid */
#define WXA_E_ACTIVE_UNREACHABLE ((wxa_status_t)13)  /* no forward path leads from the active node to the target */
#define WXA_E_PREVIOUS_INVALID ((wxa_status_t)14)  /* previous waypoint within active_tol_m of active, or the radar rule was asked for without one */
#define WXA_E_INTERNAL ((wxa_status_t)15)  /* internal consistency check failed (never expected) */
#define WXA_E_FORECAST_NONFINITE ((wxa_status_t)16)  /* a forecast velocity or vertex would be NaN or infinite (overflow from finite inputs) */
#define WXA_E_ABI_MISMATCH ((wxa_status_t)17)  /* the caller was compiled against another spec's header or struct layout than this library */
#endif
#define WXA_STATUS_COUNT 18

/* Input frames of wxa_problem_t.frame. */
#define WXA_FRAME_GEO 0u    /* x = longitude, y = latitude, degrees WGS84 */
#define WXA_FRAME_LOCAL 1u  /* x, y metres in a planar frame */

/* Obstacle tests of wxa_params_t.obstacle_test (WXA-REQ-015). */
#define WXA_OBST_SEGMENT 0u  /* the closed segment a->b touches a cell (default) */
#define WXA_OBST_NODE 1u     /* the end node b lies inside or on a cell (thesis) */

/* Radar half-plane rule of wxa_params_t.radar_rule (WXA-REQ-017, -024). */
#define WXA_RADAR_AUTO 0u  /* on when a previous waypoint is given */
#define WXA_RADAR_OFF 1u
#define WXA_RADAR_ON 2u

/** A point in the problem's frame (degrees or metres, see frame). */
typedef struct {
    double x;
    double y;
} wxa_point_t;

/** One convex weather cell, vertices in either orientation. */
typedef struct {
    uint32_t n_vertices;          /* 0..WXA_MAX_VERTICES, a closing vertex included */
    double x[WXA_MAX_VERTICES];   /* longitude deg or x m */
    double y[WXA_MAX_VERTICES];   /* latitude deg or y m */
} wxa_cell_t;

/** One weather set: the cells in force at one forecast time. */
typedef struct {
    uint32_t n_cells;             /* 0..WXA_MAX_CELLS */
    wxa_cell_t cells[WXA_MAX_CELLS];
} wxa_weather_t;

/** Run-time parameters; wxa_params_default() fills the spec's defaults. */
typedef struct {
    double d_corr_m;      /* m, corridor half-width */
    double zeta_c;        /* 1, corridor cost weight */
    double zeta_t;        /* 1, twist cost weight */
    double w_obstacle;    /* 1, weather cost factor W */
    double epsilon;       /* 1, radar half-plane margin */
    double a_wmin_m2;     /* m^2, cells of smaller area are ignored */
    double speed_mps;     /* m/s, ground speed (for dT) */
    uint32_t n_intent;    /* waypoints reported ahead, 1..WXA_MAX_INTENT */
    uint32_t obstacle_test; /* WXA_OBST_SEGMENT or WXA_OBST_NODE */
    uint32_t radar_rule;  /* WXA_RADAR_AUTO, _OFF or _ON */
} wxa_params_t;

/** A planning problem: one leg, its weather sets and the parameters. */
typedef struct {
    uint32_t frame;                 /* WXA_FRAME_GEO or WXA_FRAME_LOCAL */
    wxa_point_t source;
    wxa_point_t target;
    uint32_t has_active;            /* 0: plan from the source */
    wxa_point_t active;
    uint32_t has_previous;          /* 1: previous sets the incoming heading */
    wxa_point_t previous;
    uint32_t n_forecasts;           /* 1..WXA_MAX_FORECASTS weather sets */
    wxa_weather_t forecasts[WXA_MAX_FORECASTS];
    wxa_params_t params;
} wxa_problem_t;

/** A grid node: column along track, row across (row (n-1)/2 on the leg). */
typedef struct {
    uint16_t col;
    uint16_t row;
} wxa_node_t;

/* Fields of wxa_error_t.field (WXA-REQ-032): where an input error lies. */
#define WXA_FIELD_NONE 0u
#define WXA_FIELD_SOURCE 1u
#define WXA_FIELD_TARGET 2u
#define WXA_FIELD_ACTIVE 3u
#define WXA_FIELD_PREVIOUS 4u
#define WXA_FIELD_FORECASTS 5u
#define WXA_FIELD_FORECAST_SET 6u
#define WXA_FIELD_CELL 7u
#define WXA_FIELD_VERTEX 8u
#define WXA_FIELD_FRAME 9u
#define WXA_FIELD_D_CORR_M 10u
#define WXA_FIELD_ZETA_C 11u
#define WXA_FIELD_ZETA_T 12u
#define WXA_FIELD_W_OBSTACLE 13u
#define WXA_FIELD_EPSILON 14u
#define WXA_FIELD_A_WMIN_M2 15u
#define WXA_FIELD_SPEED_MPS 16u
#define WXA_FIELD_N_INTENT 17u
#define WXA_FIELD_OBSTACLE_TEST 18u
#define WXA_FIELD_RADAR_RULE 19u
#define WXA_FIELD_T_S 20u
#define WXA_FIELD_DT_S 21u
#define WXA_FIELD_LEAD_S 22u
#define WXA_FIELD_GATE_MPS 23u
#define WXA_FIELD_FORECAST_N 24u
#define WXA_FIELD_SCAN 25u
#define WXA_FIELD_SCAN_CELL 26u
#define WXA_FIELD_SCAN_VERTEX 27u
#define WXA_FIELD_VELOCITY 28u
#define WXA_FIELD_OUT_VERTEX 29u
#define WXA_AXIS_NONE 2u  /* wxa_error_t.axis of a field that is not a coordinate */

/** Where an input error lies (WXA-REQ-032); field == WXA_FIELD_NONE: no error, no location. */
typedef struct {
    uint32_t field;                 /* WXA_FIELD_* */
    uint32_t forecast;              /* k of forecasts[k], forecasts[k][c] and their vertices; wxa_forecast():
                                     * the scan (1, 2) of FIELD_SCAN*, k of out[k] (FIELD_OUT_VERTEX); else 0 */
    uint32_t cell_index;            /* c of forecasts[k][c] (scan or out cell) and its vertices, else 0 */
    uint32_t vertex;                /* i of WXA_FIELD_VERTEX, _SCAN_VERTEX, _OUT_VERTEX, else 0 */
    uint32_t axis;                  /* 0: x / longitude, 1: y / latitude, WXA_AXIS_NONE */
    double value;                   /* the offending value (a count as a double), else 0 */
    double lo;                      /* the limits applied, [lo, hi] (see the status; hi = +inf: none), else 0 */
    double hi;
} wxa_error_t;

/** The plan (valid when status == WXA_OK). */
typedef struct {
    wxa_status_t status;
    uint32_t err_forecast;          /* weather set of a cell error, else 0 (see err) */
    uint32_t err_cell;              /* cell of a cell error, else 0 (see err) */
    wxa_error_t err;                /* where an input error lies (WXA-REQ-032) */
    uint32_t n;                     /* grid side */
    double spacing_m;               /* m, node spacing d */
    double dt_s;                    /* s, time per column dT */
    double cost;                    /* path cost (WXA-REQ-019) */
    uint32_t through_weather;       /* 1 when a move on the path costs W */
    uint32_t expanded;              /* states the sweep evaluated */
    uint32_t search;                /* WXA_SEARCH_ASTAR or WXA_SEARCH_SWEEP: the search that planned (= WXA_SEARCH) */
    uint32_t n_path;                /* nodes from active to target */
    wxa_node_t path_nodes[WXA_MAX_GRID_SIDE];
    wxa_point_t path[WXA_MAX_GRID_SIDE];        /* problem frame */
    uint32_t n_planned;             /* = min(n_intent, n_path - 1) */
    wxa_point_t planned[WXA_MAX_INTENT];        /* path[1 .. n_planned] */
    uint32_t n_waypoints;           /* turn points: active, heading changes, target */
    uint32_t waypoint_index[WXA_MAX_GRID_SIDE]; /* indices into path */
    wxa_point_t waypoints[WXA_MAX_GRID_SIDE];   /* problem frame */
} wxa_result_t;

/** A prepared cell (leg frame, counter-clockwise). Internal to the workspace. */
typedef struct {
    uint32_t n_vertices;
    double area_m2;               /* m^2 */
    double xmin;                  /* m, bounding box */
    double xmax;
    double ymin;
    double ymax;
    double x[WXA_MAX_VERTICES];   /* m */
    double y[WXA_MAX_VERTICES];   /* m */
} wxa_pcell_t;

/** Caller-owned working storage of wxa_plan(); contents are private. */
typedef struct {
    uint32_t n_forecasts;
    uint32_t n_cells[WXA_MAX_FORECASTS];
    wxa_pcell_t cells[WXA_MAX_FORECASTS][WXA_MAX_CELLS];
    double cell_x[WXA_MAX_VERTICES];        /* make_cell scratch: a cell's vertices in the leg frame, m */
    double cell_y[WXA_MAX_VERTICES];
    double hull_x[2u * WXA_MAX_VERTICES];   /* convex_hull scratch: the monotone chain (< 2 n pushes), m */
    double hull_y[2u * WXA_MAX_VERTICES];
    double g[WXA_MAX_STATES];         /* cost from active */
    uint8_t flags[WXA_MAX_STATES];    /* bit 0: g valid (the state was evaluated) */
    uint8_t parent[WXA_MAX_STATES];   /* heading of the predecessor state */
    uint8_t weather[WXA_MAX_MOVES];   /* move cache: 0 unknown, 1 clear, 2 weather */
    uint16_t n_cand[WXA_MAX_FORECASTS][WXA_MAX_GRID_SIDE];  /* cells whose y-range meets column band c..c+1 */
    uint16_t cand[WXA_MAX_FORECASTS][WXA_MAX_GRID_SIDE][WXA_MAX_CELLS];
    double row_base[WXA_MAX_GRID_SIDE];  /* 1 + zeta_c * corr of a move ending in row r */
    double twist_term[12];               /* zeta_t * twist by (incoming heading, row change + 1) */
    double move_len[3];                  /* m, move length by row change + 1 */
} wxa_workspace_t;

/** Parameters of wxa_forecast() (thesis Alg. 7). */
typedef struct {
    double t_s;           /* s, time between the two scans, > 0 */
    double dt_s;          /* s, dT: time per grid column, > 0 */
    double lead_s;        /* s, offset of the first horizon, >= -dt_s */
    double gate_mps;      /* m/s, largest credible cell speed for pairing (> 0; +inf: no gate) */
    uint32_t n;           /* forecasts to make, 1..WXA_MAX_FORECASTS */
} wxa_forecast_params_t;

/* ---- Memory and time budgets of the "small_sweep" spec (WXA-REQ-033; README "Integrating in an FMS") ---- */
/* sizeof the caller-owned structs, bytes (computed by codegen/layout.py, confirmed by the compiler below);
 * WXA_SIZEOF_FORECAST_OUT: the out array of wxa_forecast(), WXA_MAX_FORECASTS weather sets. */
#define WXA_SIZEOF_PROBLEM 4992u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_SIZEOF_WORKSPACE 17080u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_SIZEOF_RESULT 792u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_SIZEOF_WEATHER 1608u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_SIZEOF_FORECAST_OUT 4824u  /* wxa-deviation: DEV-003 (budget constant) */
/* Worst-case stack of one call, bytes, per entry point: the spec's bound max_stack_bytes, which
 * make evidence checks against the deepest call path of every entry point (gcc -fstack-usage, -O2). */
#define WXA_STACK_BYTES_PLAN 4096u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_STACK_BYTES_FORECAST 4096u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_STACK_BYTES_PROJECT 4096u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_STACK_BYTES_UNPROJECT 4096u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_STACK_BYTES_PROBLEM_INIT 4096u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_STACK_BYTES_PARAMS_DEFAULT 4096u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_STACK_BYTES_STATUS_NAME 4096u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_STACK_BYTES_SPEC_DIGEST 4096u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_STACK_BYTES_PLAN_ABI 4096u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_STACK_BYTES_FORECAST_ABI 4096u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_STACK_BYTES_PROJECT_ABI 4096u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_STACK_BYTES_UNPROJECT_ABI 4096u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_STACK_BYTES_PROBLEM_INIT_ABI 4096u  /* wxa-deviation: DEV-003 (budget constant) */
#define WXA_STACK_BYTES_PARAMS_DEFAULT_ABI 4096u  /* wxa-deviation: DEV-003 (budget constant) */
/* States the sweep evaluates per wxa_plan call: at most 3n^2 + 1 states are reachable (n <= WXA_MAX_GRID_SIDE). */
#define WXA_MAX_EXPANDED 676u  /* wxa-deviation: DEV-003 (budget constant) */

#if defined(__cplusplus) && (__cplusplus >= 201103L)
static_assert(sizeof(wxa_problem_t) == WXA_SIZEOF_PROBLEM, "wxa_problem_t size differs from the budget");
static_assert(sizeof(wxa_workspace_t) == WXA_SIZEOF_WORKSPACE, "wxa_workspace_t size differs from the budget");
static_assert(sizeof(wxa_result_t) == WXA_SIZEOF_RESULT, "wxa_result_t size differs from the budget");
static_assert(sizeof(wxa_weather_t) == WXA_SIZEOF_WEATHER, "wxa_weather_t size differs from the budget");
#elif defined(__STDC_VERSION__) && (__STDC_VERSION__ >= 201112L) && !defined(__FRAMAC__)
_Static_assert(sizeof(wxa_problem_t) == WXA_SIZEOF_PROBLEM, "wxa_problem_t size differs from the budget");
_Static_assert(sizeof(wxa_workspace_t) == WXA_SIZEOF_WORKSPACE, "wxa_workspace_t size differs from the budget");
_Static_assert(sizeof(wxa_result_t) == WXA_SIZEOF_RESULT, "wxa_result_t size differs from the budget");
_Static_assert(sizeof(wxa_weather_t) == WXA_SIZEOF_WEATHER, "wxa_weather_t size differs from the budget");
#else
/* C99 (the core's own build): the C tests (c_core/tests/test_wxa.c) check the sizes at compile time. */
#endif

/** Fill params with the spec's defaults. */
wxa_status_t wxa_params_default(wxa_params_t *params);

/** Empty problem: geo frame, no weather sets, default parameters. */
wxa_status_t wxa_problem_init(wxa_problem_t *problem);

/** Plan a path; result->status repeats the returned status. */
wxa_status_t wxa_plan(const wxa_problem_t *problem, wxa_workspace_t *workspace, wxa_result_t *result);

/** Forecasts for t2 + lead + N_t dT, N_t = 1..n, from scans at t2 - T (scan1) and t2 (scan2).
 *  Scans and output in one planar frame (metres); out points to WXA_MAX_FORECASTS weather sets.
 *  Every output is finite: an overflow gives WXA_E_FORECAST_NONFINITE (out is then not to be used).
 *  err (required) locates a bad input or output like wxa_result_t.err (WXA-REQ-032): the field
 *  (WXA_FIELD_T_S ... _OUT_VERTEX), scan or output set, cell, vertex, axis, value, limits. */
wxa_status_t wxa_forecast(const wxa_weather_t *scan1, const wxa_weather_t *scan2,
                          const wxa_forecast_params_t *params, wxa_weather_t *out, wxa_error_t *err);

/** The planar frame wxa_plan uses for a geo leg source -> target (azimuthal equidistant at the leg's
 *  great-circle midpoint, metres; WXA-REQ-034): wxa_project maps a lon/lat point (degrees) into it,
 *  wxa_unproject maps metres back, so an FMS runs wxa_forecast (metres) and wxa_plan (lon/lat) on the
 *  same data. source, target and the point are checked like wxa_plan's (nonfinite, coordinate_range). */
wxa_status_t wxa_project(const wxa_point_t *source, const wxa_point_t *target, const wxa_point_t *lonlat, wxa_point_t *xy);
wxa_status_t wxa_unproject(const wxa_point_t *source, const wxa_point_t *target, const wxa_point_t *xy, wxa_point_t *lonlat);

/** Name of a status code ("ok", "nonfinite", ...; "unknown" if out of range). */
const char *wxa_status_name(wxa_status_t status);

/** The spec digest this core was generated from. */
const char *wxa_spec_digest(void);

/* ---- ABI check (WXA-REQ-035) ----
 * The entry points above are reached through the macros below, which pass what the caller was
 * compiled with: the spec digest (its first 32 bits) and the sizes of the structs the call takes.
 * A library built from another spec, or by a compiler with another layout, answers
 * WXA_E_ABI_MISMATCH and touches nothing, instead of writing past the caller's storage. Define
 * WXA_NO_ABI_CHECK before including this header to call the unchecked functions directly. */
#define WXA_ABI_DIGEST 0xe9463e75u  /* wxa-deviation: DEV-004 (ABI check macro) */
wxa_status_t wxa_params_default_abi(wxa_params_t *params, uint32_t digest, size_t size_params);
wxa_status_t wxa_problem_init_abi(wxa_problem_t *problem, uint32_t digest, size_t size_problem);
wxa_status_t wxa_plan_abi(const wxa_problem_t *problem, wxa_workspace_t *workspace, wxa_result_t *result,
                          uint32_t digest, size_t size_problem, size_t size_workspace, size_t size_result);
wxa_status_t wxa_forecast_abi(const wxa_weather_t *scan1, const wxa_weather_t *scan2,
                              const wxa_forecast_params_t *params, wxa_weather_t *out, wxa_error_t *err,
                              uint32_t digest, size_t size_weather, size_t size_params, size_t size_error);
wxa_status_t wxa_project_abi(const wxa_point_t *source, const wxa_point_t *target, const wxa_point_t *lonlat,
                             wxa_point_t *xy, uint32_t digest, size_t size_point);
wxa_status_t wxa_unproject_abi(const wxa_point_t *source, const wxa_point_t *target, const wxa_point_t *xy,
                               wxa_point_t *lonlat, uint32_t digest, size_t size_point);
#ifndef WXA_NO_ABI_CHECK
#define wxa_params_default(p) wxa_params_default_abi((p), WXA_ABI_DIGEST, sizeof(wxa_params_t))  /* wxa-deviation: DEV-004 */
#define wxa_problem_init(p) wxa_problem_init_abi((p), WXA_ABI_DIGEST, sizeof(wxa_problem_t))  /* wxa-deviation: DEV-004 */
#define wxa_plan(p, w, r) wxa_plan_abi((p), (w), (r), WXA_ABI_DIGEST, sizeof(wxa_problem_t), sizeof(wxa_workspace_t), sizeof(wxa_result_t))  /* wxa-deviation: DEV-004 */
#define wxa_forecast(s1, s2, fp, out, err) wxa_forecast_abi((s1), (s2), (fp), (out), (err), WXA_ABI_DIGEST, sizeof(wxa_weather_t), sizeof(wxa_forecast_params_t), sizeof(wxa_error_t))  /* wxa-deviation: DEV-004 */
#define wxa_project(s, t, p, o) wxa_project_abi((s), (t), (p), (o), WXA_ABI_DIGEST, sizeof(wxa_point_t))  /* wxa-deviation: DEV-004 */
#define wxa_unproject(s, t, p, o) wxa_unproject_abi((s), (t), (p), (o), WXA_ABI_DIGEST, sizeof(wxa_point_t))  /* wxa-deviation: DEV-004 */
#endif

#ifdef __cplusplus
}
#endif

#endif /* WXA_PLANNER_H */
