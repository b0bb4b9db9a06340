/**
 * @file eva_main.c
 * @brief Frama-C Eva analysis drivers for the generated planner core (build
 *        against the generated headers of one spec: c_core/generated/small
 *        or c_core/generated/default). Not part of the product.
 *
 * EVA_CELLS, EVA_VERTICES (preprocessor, default WXA_MAX_CELLS and
 * WXA_MAX_VERTICES): the most cells per weather set and vertices per cell the
 * drivers build. The small spec's runs take every count, the counts one over
 * the spec's limits included (too_many_cells, too_many_vertices); the default
 * spec's runs (64 cells x 40 vertices x 3 sets) take 0 .. EVA_CELLS cells of
 * 0 .. EVA_VERTICES vertices, since the unrolled cell loops and the hull's
 * sort of 40 abstract vertices would take days; the code they run is the
 * default spec's, every array at its size.
 *
 * Each entry point (frama-c -eva -main <entry>) builds one problem whose
 * fields are abstract values over the stated ranges, then calls wxa_plan
 * once, so Eva covers every execution of wxa_plan on any input in the ranges
 * (the analysis is sound for run-time errors: out-of-bounds accesses,
 * overflows, invalid shifts, uninitialized reads, non-finite floats).
 *
 *   eva_local_y  local frame, source at the origin, target x anywhere in
 *                [-EVA_BOX_M, EVA_BOX_M] and target y in
 *                [EVA_MIN_LEG_M, EVA_BOX_M] (a leg of any heading within
 *                the northern half-plane, at least 1 km long; EVA_BOX_M is
 *                beyond the validated 1e8 m limit, so the range errors are
 *                reached too); active, previous and every cell vertex
 *                anywhere in the box; every count (weather sets, cells,
 *                vertices, n_intent) in 0 .. max + 1; every real parameter
 *                anywhere in its documented range; obstacle_test 0..2,
 *                radar_rule 0..3, has_active and has_previous 0..1.
 *   eva_leg      the search in depth: local frame, a leg of 1 to
 *                WXA_MAX_GRID_SIDE - 1 grid spacings along y, 1 to
 *                WXA_MAX_FORECASTS sets of 0 to EVA_CELLS squares (as 4
 *                vertices: the vertices are independent for Eva, so any
 *                quadrilateral in that hull) with centre x in +-60 km, y
 *                from -10 km to 10 km past the longest leg and half-size
 *                0.5 .. 30 km, default parameters.
 *
 * Not covered here (Eva's interval domain cannot bound |dx| / L for a leg
 * whose both components may be near 0, nor the projection's trigonometry
 * within the time budget): legs shorter than 1 km, southward legs (the
 * mirror image), the geographic frame. They are exercised by the fuzzer and
 * the tests.
 *
 * Non-finite inputs (NaN, infinities) are outside these ranges: Frama-C's
 * interval builtins produce finite values only. They are exercised by the
 * fuzzer and the C tests.
 */
#include "__fc_builtin.h"
#include "wxa_planner.h"

#define EVA_BOX_M 1.5e8      /* m, local coordinates: beyond WXA_LOCAL_COORD_LIMIT_M */
#ifndef EVA_CELLS
#define EVA_CELLS WXA_MAX_CELLS
#endif
#ifndef EVA_VERTICES
#define EVA_VERTICES WXA_MAX_VERTICES
#endif

static wxa_problem_t pb;
static wxa_workspace_t ws;
static wxa_result_t res;

static double any_between(double lo, double hi)
{
    return Frama_C_double_interval(lo, hi);
}

static uint32_t any_count(uint32_t max)
{
    return Frama_C_unsigned_int_interval(0u, max + 1u);
}

/* 0 .. max + 1 when most == max; else 0 .. most (no count over the limit: a count the
 * validation refuses would still reach the capped loops of the later steps in Eva's
 * non-relational state, which then run to max) */
static uint32_t any_count_upto(uint32_t most, uint32_t max)
{
    return Frama_C_unsigned_int_interval(0u, (most < max) ? most : (max + 1u));
}

static void any_params(wxa_params_t *p)
{
    p->d_corr_m = any_between(WXA_D_CORR_M_MIN, WXA_D_CORR_M_MAX);
    p->zeta_c = any_between(WXA_ZETA_C_MIN, WXA_ZETA_C_MAX);
    p->zeta_t = any_between(WXA_ZETA_T_MIN, WXA_ZETA_T_MAX);
    p->w_obstacle = any_between(WXA_W_OBSTACLE_MIN, WXA_W_OBSTACLE_MAX);
    p->epsilon = any_between(WXA_EPSILON_MIN, WXA_EPSILON_MAX);
    p->a_wmin_m2 = any_between(WXA_A_WMIN_M2_MIN, WXA_A_WMIN_M2_MAX);
    p->speed_mps = any_between(WXA_SPEED_MPS_MIN, WXA_SPEED_MPS_MAX);
    p->n_intent = any_count(WXA_MAX_INTENT);
    p->obstacle_test = Frama_C_unsigned_int_interval(0u, 2u);
    p->radar_rule = Frama_C_unsigned_int_interval(0u, 3u);
}

static void any_point(wxa_point_t *pt, double xlim, double ylim)
{
    pt->x = any_between(-xlim, xlim);
    pt->y = any_between(-ylim, ylim);
}

/* Every field of the problem abstract over its range (xlim, ylim: coordinate box). */
static void any_problem(uint32_t frame, double xlim, double ylim)
{
    uint32_t k;
    uint32_t c;
    uint32_t i;
    (void)wxa_problem_init(&pb);
    pb.frame = frame;
    any_params(&pb.params);
    any_point(&pb.source, xlim, ylim);
    any_point(&pb.target, xlim, ylim);
    pb.has_active = Frama_C_unsigned_int_interval(0u, 1u);
    any_point(&pb.active, xlim, ylim);
    pb.has_previous = Frama_C_unsigned_int_interval(0u, 1u);
    any_point(&pb.previous, xlim, ylim);
    pb.n_forecasts = any_count(WXA_MAX_FORECASTS);
    /* unrolled, so that every write is a strong update of one field (a merged,
     * imprecise cell pointer would smear doubles over the count fields) */
    /*@ loop unroll WXA_MAX_FORECASTS; */
    for (k = 0u; k < WXA_MAX_FORECASTS; k++) {
        pb.forecasts[k].n_cells = any_count_upto(EVA_CELLS, WXA_MAX_CELLS);
        /*@ loop unroll EVA_CELLS; */
        for (c = 0u; c < EVA_CELLS; c++) {
            wxa_cell_t *cp = &pb.forecasts[k].cells[c];
            cp->n_vertices = any_count_upto(EVA_VERTICES, WXA_MAX_VERTICES);
            /*@ loop unroll EVA_VERTICES; */
            for (i = 0u; i < EVA_VERTICES; i++) {
                cp->x[i] = any_between(-xlim, xlim);
                cp->y[i] = any_between(-ylim, ylim);
            }
        }
    }
}

int eva_local_y(void);
int eva_leg(void);

#define EVA_MIN_LEG_M 1000.0

int eva_local_y(void)
{
    any_problem(WXA_FRAME_LOCAL, EVA_BOX_M, EVA_BOX_M);
    pb.source.x = 0.0;
    pb.source.y = 0.0;
    pb.target.y = any_between(EVA_MIN_LEG_M, EVA_BOX_M);
    return (int)wxa_plan(&pb, &ws, &res);
}

#define EVA_D 18520.0        /* m, default corridor half-width */

int eva_leg(void)
{
    uint32_t k;
    uint32_t c;
    (void)wxa_problem_init(&pb);
    pb.frame = WXA_FRAME_LOCAL;
    pb.source.x = 0.0;
    pb.source.y = 0.0;
    pb.target.x = 0.0;
    pb.target.y = any_between(1.0 * EVA_D, (double)(WXA_MAX_GRID_SIDE - 1u) * EVA_D);
    pb.n_forecasts = Frama_C_unsigned_int_interval(1u, WXA_MAX_FORECASTS);
    /*@ loop unroll WXA_MAX_FORECASTS; */
    for (k = 0u; k < WXA_MAX_FORECASTS; k++) {
        pb.forecasts[k].n_cells = Frama_C_unsigned_int_interval(0u, EVA_CELLS);
        /*@ loop unroll EVA_CELLS; */
        for (c = 0u; c < EVA_CELLS; c++) {
            wxa_cell_t *cp = &pb.forecasts[k].cells[c];
            const double cx = any_between(-60000.0, 60000.0);
            const double cy = any_between(-10000.0, ((double)(WXA_MAX_GRID_SIDE - 1u) * EVA_D) + 10000.0);
            const double h = any_between(500.0, 30000.0);
            cp->n_vertices = 4u;
            cp->x[0] = cx - h;
            cp->y[0] = cy - h;
            cp->x[1] = cx + h;
            cp->y[1] = cy - h;
            cp->x[2] = cx + h;
            cp->y[2] = cy + h;
            cp->x[3] = cx - h;
            cp->y[3] = cy + h;
        }
    }
    return (int)wxa_plan(&pb, &ws, &res);
}
