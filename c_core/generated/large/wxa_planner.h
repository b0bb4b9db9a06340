/* generated from spec fc37d9d04aed1063 by codegen 1.0.0+7480e766 — do not edit */
/**
 * @file wxa_planner.h
 * @brief Weather-avoidance grid A* planner: types and API.
 *
 * Reentrant: no global state; the caller owns the problem, the workspace and
 * the result (static or stack storage, no heap). Every function validates its
 * inputs and answers with a wxa_status_t.
 */
#ifndef WXA_PLANNER_H
#define WXA_PLANNER_H

#include <stdint.h>
#include "wxa_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Status codes (WXA-REQ-001..011, -024): 0 = success. */
typedef int32_t wxa_status_t;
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
#define WXA_STATUS_COUNT 16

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

/** The plan (valid when status == WXA_OK). */
typedef struct {
    wxa_status_t status;
    uint32_t err_forecast;          /* weather set of a cell error, else 0 */
    uint32_t err_cell;              /* cell of a cell error, else 0 */
    uint32_t n;                     /* grid side */
    double spacing_m;               /* m, node spacing d */
    double dt_s;                    /* s, time per column dT */
    double cost;                    /* path cost (WXA-REQ-019) */
    uint32_t through_weather;       /* 1 when a move on the path costs W */
    uint32_t expanded;              /* A* states expanded */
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
    double heap_f[WXA_MAX_STATES];    /* OPEN: 4-ary heap, f = g + heuristic of each slot */
    uint32_t heap[WXA_MAX_STATES];    /* OPEN: state id of each slot */
    uint32_t heap_pos[WXA_MAX_STATES]; /* slot of a state in OPEN */
    uint8_t flags[WXA_MAX_STATES];    /* bit 0: g valid, bit 1: in OPEN, bit 2: closed */
    uint8_t parent[WXA_MAX_STATES];   /* heading of the predecessor state */
    uint8_t weather[WXA_MAX_MOVES];   /* move cache: 0 unknown, 1 clear, 2 weather */
    uint16_t n_cand[WXA_MAX_FORECASTS][WXA_MAX_GRID_SIDE];  /* cells whose y-range meets column band c..c+1 */
    uint16_t cand[WXA_MAX_FORECASTS][WXA_MAX_GRID_SIDE][WXA_MAX_CELLS];
    double row_base[WXA_MAX_GRID_SIDE];  /* 1 + zeta_c * corr of a move ending in row r */
    double hx2[WXA_MAX_GRID_SIDE];       /* m^2, heuristic: (x_r - x_target)^2 */
    double hy2[WXA_MAX_GRID_SIDE];       /* m^2, heuristic: (y_c - y_target)^2 */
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

/** Fill params with the spec's defaults. */
wxa_status_t wxa_params_default(wxa_params_t *params);

/** Empty problem: geo frame, no weather sets, default parameters. */
wxa_status_t wxa_problem_init(wxa_problem_t *problem);

/** Plan a path; result->status repeats the returned status. */
wxa_status_t wxa_plan(const wxa_problem_t *problem, wxa_workspace_t *workspace, wxa_result_t *result);

/** Forecasts for t2 + lead + N_t dT, N_t = 1..n, from scans at t2 - T (scan1) and t2 (scan2).
 *  Scans and output in one planar frame (metres); out points to WXA_MAX_FORECASTS weather sets. */
wxa_status_t wxa_forecast(const wxa_weather_t *scan1, const wxa_weather_t *scan2,
                          const wxa_forecast_params_t *params, wxa_weather_t *out);

/** Name of a status code ("ok", "nonfinite", ...; "unknown" if out of range). */
const char *wxa_status_name(wxa_status_t status);

/** The spec digest this core was generated from. */
const char *wxa_spec_digest(void);

#ifdef __cplusplus
}
#endif

#endif /* WXA_PLANNER_H */
