/* generated from spec e9463e759f831e65 by codegen 1.0.0+35a2935f — do not edit */
/* cffi cdef of the "small_sweep" core: declarations only, checked by cffi
   against wxa_planner.h when the wrapper is compiled. */
#define WXA_MAX_GRID_SIDE ...
#define WXA_MAX_CELLS ...
#define WXA_MAX_VERTICES ...
#define WXA_MAX_FORECASTS ...
#define WXA_MAX_INTENT ...
#define WXA_MAX_STATES ...
#define WXA_FRAME_GEO ...
#define WXA_FRAME_LOCAL ...
#define WXA_OBST_SEGMENT ...
#define WXA_OBST_NODE ...
#define WXA_RADAR_AUTO ...
#define WXA_RADAR_OFF ...
#define WXA_RADAR_ON ...
#define WXA_STATUS_COUNT ...
#define WXA_AXIS_NONE ...
#define WXA_SEARCH_ASTAR ...
#define WXA_SEARCH_SWEEP ...
#define WXA_SEARCH ...
typedef int32_t wxa_status_t;
typedef struct { double x; double y; } wxa_point_t;
typedef struct {
    uint32_t n_vertices;
    double x[12];
    double y[12];
} wxa_cell_t;
typedef struct {
    uint32_t n_cells;
    wxa_cell_t cells[8];
} wxa_weather_t;
typedef struct {
    double d_corr_m;
    double zeta_c;
    double zeta_t;
    double w_obstacle;
    double epsilon;
    double a_wmin_m2;
    double speed_mps;
    uint32_t n_intent;
    uint32_t obstacle_test;
    uint32_t radar_rule;
} wxa_params_t;
typedef struct {
    uint32_t frame;
    wxa_point_t source;
    wxa_point_t target;
    uint32_t has_active;
    wxa_point_t active;
    uint32_t has_previous;
    wxa_point_t previous;
    uint32_t n_forecasts;
    wxa_weather_t forecasts[3];
    wxa_params_t params;
} wxa_problem_t;
typedef struct { uint16_t col; uint16_t row; } wxa_node_t;
typedef struct {
    uint32_t field;
    uint32_t forecast;
    uint32_t cell_index;
    uint32_t vertex;
    uint32_t axis;
    double value;
    double lo;
    double hi;
} wxa_error_t;
typedef struct {
    wxa_status_t status;
    uint32_t err_forecast;
    uint32_t err_cell;
    wxa_error_t err;
    uint32_t n;
    double spacing_m;
    double dt_s;
    double cost;
    uint32_t through_weather;
    uint32_t expanded;
    uint32_t search;
    uint32_t n_path;
    wxa_node_t path_nodes[15];
    wxa_point_t path[15];
    uint32_t n_planned;
    wxa_point_t planned[4];
    uint32_t n_waypoints;
    uint32_t waypoint_index[15];
    wxa_point_t waypoints[15];
} wxa_result_t;
typedef struct { ...; } wxa_workspace_t;
typedef struct {
    double t_s;
    double dt_s;
    double lead_s;
    double gate_mps;
    uint32_t n;
} wxa_forecast_params_t;
wxa_status_t wxa_params_default(wxa_params_t *params);
wxa_status_t wxa_problem_init(wxa_problem_t *problem);
wxa_status_t wxa_project(const wxa_point_t *source, const wxa_point_t *target, const wxa_point_t *lonlat, wxa_point_t *xy);
wxa_status_t wxa_unproject(const wxa_point_t *source, const wxa_point_t *target, const wxa_point_t *xy, wxa_point_t *lonlat);
wxa_status_t wxa_plan_abi(const wxa_problem_t *problem, wxa_workspace_t *workspace, wxa_result_t *result,
                          uint32_t digest, size_t size_problem, size_t size_workspace, size_t size_result);
wxa_status_t wxa_forecast_abi(const wxa_weather_t *scan1, const wxa_weather_t *scan2,
                              const wxa_forecast_params_t *params, wxa_weather_t *out, wxa_error_t *err,
                              uint32_t digest, size_t size_weather, size_t size_params, size_t size_error);
wxa_status_t wxa_problem_init_abi(wxa_problem_t *problem, uint32_t digest, size_t size_problem);
#define WXA_ABI_DIGEST ...
wxa_status_t wxa_plan(const wxa_problem_t *problem, wxa_workspace_t *workspace, wxa_result_t *result);
wxa_status_t wxa_forecast(const wxa_weather_t *scan1, const wxa_weather_t *scan2,
                          const wxa_forecast_params_t *params, wxa_weather_t *out, wxa_error_t *err);
const char *wxa_status_name(wxa_status_t status);
const char *wxa_spec_digest(void);
