/**
 * @file fuzz_plan.c
 * @brief libFuzzer target for the public API of the generated planner core
 *        (build against c_core/generated/default). Outside the MISRA scope:
 *        test code.
 *
 * The input bytes are decoded into a wxa_problem_t in a structured way so
 * that many inputs pass validation and reach the search (see the byte layout
 * below and evidence/make_corpus.py, which writes seeds in the same
 * format). Exhausted input reads as zero bytes, and all-zero fields decode to
 * the defaults, so short inputs are meaningful too.
 *
 * After every call the harness checks the API contract and traps
 * (__builtin_trap) on a violation:
 *   - the status is one of the codes, result->status repeats it;
 *   - wxa_plan does not modify the (const) problem;
 *   - on WXA_OK: 3 <= n <= WXA_MAX_GRID_SIDE and odd, n_path == n - col0,
 *     every move goes one column forward and at most one row sideways, the
 *     path ends at (n-1, (n-1)/2) and starts at (0, mid) when there is no
 *     active waypoint, n_planned == min(n_intent, n_path - 1),
 *     planned[i] == path[i + 1], cost finite and >= 0, spacing and dT finite
 *     and > 0, every output point finite (geo: lon/lat in range), the turn
 *     points are increasing path indices from 0 to n_path - 1;
 *   - replanning from a planned node (FMS loop) succeeds and starts there
 *     (when the grid spacing is at least 2 * WXA_ACTIVE_TOL_M);
 *   - planning twice with a dirty workspace gives the same answer, byte for byte;
 *   - wxa_problem_init gives the documented empty problem and defaults;
 *   - NULL arguments give WXA_E_NULL_POINTER; wxa_status_name never returns
 *     NULL and answers "unknown" exactly outside 0..WXA_STATUS_COUNT-1.
 *
 * Byte layout (little endian):
 *   ctl   u8  bits 0-1 frame (0,2 local; 1 geo; 3 raw u32 follows),
 *             bit 2 has_active, bit 3 has_previous, bit 4 replan from a
 *             planned node, bit 5 plan twice, bits 6-7 == 2: NULL-pointer and
 *             status-name calls only, == 3: a status-name call first
 *   nf    u8  n_forecasts = nf % (WXA_MAX_FORECASTS + 2); 255: 0xFFFFFFFF
 *   7 x real parameter selector (d_corr, zeta_c, zeta_t, W, epsilon, a_wmin,
 *         speed): < 128 default; 128..223 u16 scaled into [min, max];
 *         224..239 a boundary value; 240..255 raw f64
 *   n_intent u8 (0 default, else (b - 1) % (WXA_MAX_INTENT + 2); 255: 0xFFFFFFFF),
 *   obstacle_test u8 % 3, radar_rule u8 % 4
 *   leg   u8 mode % 4 (0 scaled, 1 raw f64, 2 tiny leg, 3 long leg), then
 *         source i16 x2 (or f64 x2) and delta i16 x2 (or target f64 x2)
 *   active (if has_active) u8 mode % 3: 0 a grid node (col u8, row u8,
 *         jitter i8 x2), 1 offset from the source i16 x2, 2 raw f64 x2
 *   previous (if has_previous) u8 mode % 3: 0 offset i16 x2, 1 raw f64 x2,
 *         2 equal to the active point
 *   per weather set: count u8 (< 128: % 5; 128..253: (b - 128) % (MAX + 1);
 *         254: 0xFFFFFFFF; 255: MAX + 1), then per cell: shape u8
 *         (bits 0-1: 0,1 regular polygon, 2 jittered polygon, 3 raw f64
 *         vertices; bit 2 closing vertex; bit 3 clockwise), n_vertices u8,
 *         position t u8, offset i8 x2, radius u8, rotation u8
 *         [, jitter i8 x2 per vertex] / raw: n u8 then f64 x2 per vertex
 *   replan index u8 (if bit 4)
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "wxa_planner.h"

/* Report the violated contract clause, then trap (libFuzzer saves the input). */
__attribute__((noinline, noreturn)) static void fuzz_fail(int line, const char *what)
{
    fprintf(stderr, "fuzz_plan.c:%d: contract violated: %s\n", line, what);
    fflush(stderr);
    __builtin_trap();
}

#define FUZZ_CHECK(cond)                      \
    do {                                      \
        if (!(cond)) {                        \
            fuzz_fail(__LINE__, #cond);       \
        }                                     \
    } while (0)

/* Statistics for the replay driver and the regression test (not used by libFuzzer). */
unsigned long wxa_fuzz_inputs = 0u;
unsigned long wxa_fuzz_status[WXA_STATUS_COUNT];
unsigned long wxa_fuzz_replans = 0u;
int32_t wxa_fuzz_first_status = -1;   /* status of the input's first wxa_plan call, -1: none */

static wxa_problem_t g_pb;
static wxa_problem_t g_pb_copy;
static wxa_workspace_t g_ws;
static wxa_result_t g_res;
static wxa_result_t g_res2;

typedef struct {
    const uint8_t *p;
    size_t n;
    size_t i;
} reader_t;

static uint8_t rd_u8(reader_t *r)
{
    uint8_t v = 0u;
    if (r->i < r->n) {
        v = r->p[r->i];
        r->i++;
    }
    return v;
}

static uint16_t rd_u16(reader_t *r)
{
    const uint16_t lo = rd_u8(r);
    const uint16_t hi = rd_u8(r);
    return (uint16_t)(lo | (uint16_t)(hi << 8));
}

static int16_t rd_i16(reader_t *r)
{
    const uint16_t u = rd_u16(r);
    int16_t v;
    memcpy(&v, &u, sizeof v);
    return v;
}

static int8_t rd_i8(reader_t *r)
{
    const uint8_t u = rd_u8(r);
    int8_t v;
    memcpy(&v, &u, sizeof v);
    return v;
}

static uint32_t rd_u32(reader_t *r)
{
    uint32_t v = 0u;
    unsigned k;
    for (k = 0u; k < 4u; k++) {
        v |= (uint32_t)rd_u8(r) << (8u * k);
    }
    return v;
}

static double rd_f64(reader_t *r)
{
    uint64_t u = 0u;
    double d;
    unsigned k;
    for (k = 0u; k < 8u; k++) {
        u |= (uint64_t)rd_u8(r) << (8u * k);
    }
    memcpy(&d, &u, sizeof d);
    return d;
}

static double real_param(reader_t *r, double def, double lo, double hi)
{
    const uint8_t sel = rd_u8(r);
    double v = def;
    if (sel < 128u) {
        v = def;
    } else if (sel < 224u) {
        v = lo + ((hi - lo) * ((double)rd_u16(r) / 65535.0));
    } else if (sel < 240u) {
        switch (sel & 7u) {
        case 0: v = lo; break;
        case 1: v = hi; break;
        case 2: v = nextafter(lo, -INFINITY); break;
        case 3: v = nextafter(hi, INFINITY); break;
        case 4: v = 0.0; break;
        case 5: v = -0.0; break;
        case 6: v = -1.0; break;
        default: v = 1e308; break;
        }
    } else {
        v = rd_f64(r);
    }
    return v;
}

static uint32_t count_field(uint8_t b, uint32_t max, uint32_t small_mod)
{
    uint32_t v;
    if (b == 255u) {
        v = max + 1u;
    } else if (b == 254u) {
        v = 0xFFFFFFFFu;
    } else if (b >= 128u) {
        v = (uint32_t)(b - 128u) % (max + 1u);
    } else {
        v = (uint32_t)b % small_mod;
    }
    return v;
}

/* Grid side and spacing as the core computes them (local frame only). */
static void grid_of(double length, double d_corr, uint32_t *n, double *d)
{
    double q = ceil(length / d_corr);
    uint32_t m;
    if (!(q < 1e6)) {
        q = 1e6;
    }
    m = (uint32_t)q + 1u;
    if (m < 3u) {
        m = 3u;
    }
    if ((m % 2u) == 0u) {
        m++;
    }
    *n = m;
    *d = length / (double)(m - 1u);
}

static void decode_cell(reader_t *r, uint32_t geo, wxa_point_t s, wxa_point_t t, wxa_cell_t *cp)
{
    const uint8_t shape = rd_u8(r);
    const uint32_t kind = shape & 3u;
    uint32_t i;
    if (kind == 3u) {
        const uint8_t nb = rd_u8(r);
        uint32_t nv = (nb == 255u) ? (WXA_MAX_VERTICES + 1u) : ((nb == 254u) ? 0xFFFFFFFFu : ((uint32_t)nb % (WXA_MAX_VERTICES + 1u)));
        cp->n_vertices = nv;
        for (i = 0u; (i < nv) && (i < WXA_MAX_VERTICES); i++) {
            cp->x[i] = rd_f64(r);
            cp->y[i] = rd_f64(r);
        }
    } else {
        const uint8_t nb = rd_u8(r);
        const double tt = (double)rd_u8(r) / 255.0;
        const double ox = (double)rd_i8(r);
        const double oy = (double)rd_i8(r);
        const double rad_u = 1.0 + (double)rd_u8(r);
        const double rot = (double)rd_u8(r) * (6.283185307179586 / 256.0);
        const double unit = (geo != 0u) ? 0.01 : 1000.0;
        const double rad = rad_u * ((geo != 0u) ? 0.005 : 500.0);
        const double cx = s.x + (tt * (t.x - s.x)) + (ox * unit);
        const double cy = s.y + (tt * (t.y - s.y)) + (oy * unit);
        const uint32_t closing = ((shape & 4u) != 0u) ? 1u : 0u;
        const uint32_t cw = ((shape & 8u) != 0u) ? 1u : 0u;
        /* 3..MAX vertices; with a closing vertex up to MAX + 1 (one above the limit) */
        uint32_t nv = 3u + ((uint32_t)nb % (WXA_MAX_VERTICES - 2u));
        uint32_t total;
        if ((closing != 0u) && (nv > (WXA_MAX_VERTICES - 1u)) && ((nb & 128u) == 0u)) {
            nv = WXA_MAX_VERTICES - 1u;
        }
        total = nv + closing;
        cp->n_vertices = total;
        for (i = 0u; (i < nv) && (i < WXA_MAX_VERTICES); i++) {
            const double a = rot + ((cw != 0u) ? -1.0 : 1.0) * (6.283185307179586 * (double)i / (double)nv);
            double vx = cx + (rad * cos(a));
            double vy = cy + (rad * sin(a));
            if (kind == 2u) {
                vx += (double)rd_i8(r) * (rad / 64.0);
                vy += (double)rd_i8(r) * (rad / 64.0);
            }
            cp->x[i] = vx;
            cp->y[i] = vy;
        }
        if ((closing != 0u) && (nv < WXA_MAX_VERTICES)) {
            cp->x[nv] = cp->x[0];
            cp->y[nv] = cp->y[0];
        }
    }
}

static void check_name(int32_t code)
{
    const char *name = wxa_status_name(code);
    FUZZ_CHECK(name != NULL);
    if ((code >= 0) && (code < WXA_STATUS_COUNT)) {
        FUZZ_CHECK(strcmp(name, "unknown") != 0);
    } else {
        FUZZ_CHECK(strcmp(name, "unknown") == 0);
    }
}

static void check_point_out(wxa_point_t p, uint32_t geo)
{
    FUZZ_CHECK(isfinite(p.x) && isfinite(p.y));
    if (geo != 0u) {
        FUZZ_CHECK((p.x >= -180.0) && (p.x <= 180.0) && (p.y >= -90.0) && (p.y <= 90.0));
    }
}

/* The API contract of one answered call. */
static void check_result(const wxa_problem_t *pb, const wxa_result_t *res, wxa_status_t st)
{
    uint32_t i;
    const uint32_t geo = (pb->frame == WXA_FRAME_GEO) ? 1u : 0u;
    FUZZ_CHECK((st >= 0) && (st < WXA_STATUS_COUNT));
    FUZZ_CHECK(st != WXA_E_NULL_POINTER);
    FUZZ_CHECK(res->status == st);
    check_name(st);
    if (st != WXA_OK) {
        return;
    }
    {
        const uint32_t n = res->n;
        const uint32_t mid = (n - 1u) / 2u;
        const uint32_t n_intent = pb->params.n_intent;
        uint32_t expect_planned;
        FUZZ_CHECK((n >= 3u) && (n <= WXA_MAX_GRID_SIDE) && ((n % 2u) == 1u));
        FUZZ_CHECK((res->n_path >= 1u) && (res->n_path <= n));
        FUZZ_CHECK(res->n_path == n - res->path_nodes[0].col);
        FUZZ_CHECK(res->path_nodes[res->n_path - 1u].col == n - 1u);
        FUZZ_CHECK(res->path_nodes[res->n_path - 1u].row == mid);
        if (pb->has_active == 0u) {
            FUZZ_CHECK((res->path_nodes[0].col == 0u) && (res->path_nodes[0].row == mid));
        }
        for (i = 0u; i < res->n_path; i++) {
            FUZZ_CHECK(res->path_nodes[i].row < n);
            check_point_out(res->path[i], geo);
            if (i > 0u) {
                const int32_t dr = (int32_t)res->path_nodes[i].row - (int32_t)res->path_nodes[i - 1u].row;
                FUZZ_CHECK(res->path_nodes[i].col == res->path_nodes[i - 1u].col + 1u);
                FUZZ_CHECK((dr >= -1) && (dr <= 1));
            }
        }
        expect_planned = (n_intent < (res->n_path - 1u)) ? n_intent : (res->n_path - 1u);
        FUZZ_CHECK(res->n_planned <= n_intent);
        FUZZ_CHECK(res->n_planned == expect_planned);
        for (i = 0u; i < res->n_planned; i++) {
            FUZZ_CHECK(memcmp(&res->planned[i], &res->path[i + 1u], sizeof(wxa_point_t)) == 0);
        }
        FUZZ_CHECK(isfinite(res->cost) && (res->cost >= 0.0));
        FUZZ_CHECK(isfinite(res->spacing_m) && (res->spacing_m > 0.0));
        FUZZ_CHECK(isfinite(res->dt_s) && (res->dt_s > 0.0));
        FUZZ_CHECK(res->through_weather <= 1u);
        FUZZ_CHECK(res->expanded <= WXA_MAX_STATES);
        FUZZ_CHECK((res->n_waypoints >= 1u) && (res->n_waypoints <= res->n_path));
        FUZZ_CHECK(res->waypoint_index[0] == 0u);
        FUZZ_CHECK(res->waypoint_index[res->n_waypoints - 1u] == res->n_path - 1u);
        for (i = 0u; i < res->n_waypoints; i++) {
            FUZZ_CHECK(res->waypoint_index[i] < res->n_path);
            FUZZ_CHECK(memcmp(&res->waypoints[i], &res->path[res->waypoint_index[i]], sizeof(wxa_point_t)) == 0);
            if (i > 0u) {
                FUZZ_CHECK(res->waypoint_index[i] > res->waypoint_index[i - 1u]);
            }
        }
    }
}

static void null_calls(void)
{
    (void)wxa_problem_init(&g_pb);
    FUZZ_CHECK(wxa_plan(NULL, &g_ws, &g_res) == WXA_E_NULL_POINTER);
    FUZZ_CHECK(wxa_plan(&g_pb, NULL, &g_res) == WXA_E_NULL_POINTER);
    FUZZ_CHECK(wxa_plan(&g_pb, &g_ws, NULL) == WXA_E_NULL_POINTER);
    FUZZ_CHECK(wxa_plan(NULL, NULL, NULL) == WXA_E_NULL_POINTER);
    FUZZ_CHECK(wxa_problem_init(NULL) == WXA_E_NULL_POINTER);
    FUZZ_CHECK(wxa_params_default(NULL) == WXA_E_NULL_POINTER);
    FUZZ_CHECK(wxa_spec_digest() != NULL);
    FUZZ_CHECK(strlen(wxa_spec_digest()) == 16u);
}

/* WXA_FUZZ_DUMP=1 in the environment: print each decoded problem and its result (debugging a crash). */
static void dump(const wxa_problem_t *pb, const wxa_result_t *res, wxa_status_t st)
{
    static int enabled = -1;
    uint32_t k;
    uint32_t c;
    uint32_t i;
    if (enabled < 0) {
        enabled = (getenv("WXA_FUZZ_DUMP") != NULL) ? 1 : 0;
    }
    if (enabled == 0) {
        return;
    }
    fprintf(stderr, "problem: frame %u source (%.17g, %.17g) target (%.17g, %.17g)\n", pb->frame, pb->source.x,
            pb->source.y, pb->target.x, pb->target.y);
    fprintf(stderr, "  active %u (%.17g, %.17g) previous %u (%.17g, %.17g) n_forecasts %u\n", pb->has_active,
            pb->active.x, pb->active.y, pb->has_previous, pb->previous.x, pb->previous.y, pb->n_forecasts);
    fprintf(stderr, "  params d_corr %.17g zeta_c %.17g zeta_t %.17g W %.17g eps %.17g a_wmin %.17g speed %.17g"
            " n_intent %u obst %u radar %u\n", pb->params.d_corr_m, pb->params.zeta_c, pb->params.zeta_t,
            pb->params.w_obstacle, pb->params.epsilon, pb->params.a_wmin_m2, pb->params.speed_mps,
            pb->params.n_intent, pb->params.obstacle_test, pb->params.radar_rule);
    for (k = 0u; (k < pb->n_forecasts) && (k < WXA_MAX_FORECASTS); k++) {
        fprintf(stderr, "  set %u: %u cells\n", k, pb->forecasts[k].n_cells);
        for (c = 0u; (c < pb->forecasts[k].n_cells) && (c < WXA_MAX_CELLS); c++) {
            const wxa_cell_t *cp = &pb->forecasts[k].cells[c];
            fprintf(stderr, "    cell %u, %u vertices:", c, cp->n_vertices);
            for (i = 0u; (i < cp->n_vertices) && (i < WXA_MAX_VERTICES); i++) {
                fprintf(stderr, " (%.17g, %.17g)", cp->x[i], cp->y[i]);
            }
            fprintf(stderr, "\n");
        }
    }
    fprintf(stderr, "result: %s n %u d %.17g cost %.17g expanded %u n_path %u:", wxa_status_name(st), res->n,
            res->spacing_m, res->cost, res->expanded, res->n_path);
    for (i = 0u; (st == WXA_OK) && (i < res->n_path) && (i < WXA_MAX_GRID_SIDE); i++) {
        fprintf(stderr, " (%u,%u)", res->path_nodes[i].col, res->path_nodes[i].row);
    }
    fprintf(stderr, "\n");
}

static wxa_status_t plan_checked(const wxa_problem_t *pb, wxa_result_t *res)
{
    wxa_status_t st;
    memset(res, 0xA5, sizeof *res);   /* stale fields must not look valid */
    memcpy(&g_pb_copy, pb, sizeof g_pb_copy);
    st = wxa_plan(pb, &g_ws, res);
    dump(pb, res, st);
    FUZZ_CHECK(memcmp(&g_pb_copy, pb, sizeof g_pb_copy) == 0);
    check_result(pb, res, st);
    if ((st >= 0) && (st < WXA_STATUS_COUNT)) {
        wxa_fuzz_status[st]++;
    }
    if (wxa_fuzz_first_status < 0) {
        wxa_fuzz_first_status = st;
    }
    return st;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    reader_t r;
    uint8_t ctl;
    uint32_t mode;
    uint32_t geo;
    uint32_t k;
    uint32_t c;
    uint32_t nf;
    wxa_point_t src;
    wxa_point_t dst;
    wxa_status_t st;
    wxa_params_t *pp = &g_pb.params;

    r.p = data;
    r.n = size;
    r.i = 0u;
    wxa_fuzz_inputs++;
    wxa_fuzz_first_status = -1;
#if defined(WXA_FUZZ_SELFTEST) && (WXA_FUZZ_SELFTEST != 0)
    /* Test builds only: this input violates the contract on purpose, so the
     * regression test can see that a violation fails the replay. */
    if ((size == 12u) && (memcmp(data, "WXA_SELFTEST", 12u) == 0)) {
        FUZZ_CHECK(size != 12u);
    }
#endif

    ctl = rd_u8(&r);
    mode = (uint32_t)(ctl >> 6);
    if (mode == 2u) {
        null_calls();
        check_name((int32_t)rd_u32(&r));
        return 0;
    }
    if (mode == 3u) {
        check_name((int32_t)rd_u32(&r));
    }

    /* poison everything, then the documented initialisation */
    memset(&g_pb, 0xFF, sizeof g_pb);
    FUZZ_CHECK(wxa_problem_init(&g_pb) == WXA_OK);
    FUZZ_CHECK((g_pb.frame == WXA_FRAME_GEO) && (g_pb.n_forecasts == 0u) && (g_pb.has_active == 0u) &&
               (g_pb.has_previous == 0u));
    FUZZ_CHECK((g_pb.params.d_corr_m == WXA_DEFAULT_D_CORR_M) && (g_pb.params.w_obstacle == WXA_DEFAULT_W_OBSTACLE) &&
               (g_pb.params.n_intent == WXA_DEFAULT_N_INTENT) && (g_pb.params.radar_rule == WXA_RADAR_AUTO));
    switch (ctl & 3u) {
    case 1u:
        g_pb.frame = WXA_FRAME_GEO;
        break;
    case 3u:
        g_pb.frame = rd_u32(&r);
        break;
    default:
        g_pb.frame = WXA_FRAME_LOCAL;
        break;
    }
    geo = (g_pb.frame == WXA_FRAME_GEO) ? 1u : 0u;

    {
        const uint8_t b = rd_u8(&r);
        g_pb.n_forecasts = (b == 255u) ? 0xFFFFFFFFu : ((uint32_t)b % (WXA_MAX_FORECASTS + 2u));
    }

    pp->d_corr_m = real_param(&r, WXA_DEFAULT_D_CORR_M, WXA_D_CORR_M_MIN, WXA_D_CORR_M_MAX);
    pp->zeta_c = real_param(&r, WXA_DEFAULT_ZETA_C, WXA_ZETA_C_MIN, WXA_ZETA_C_MAX);
    pp->zeta_t = real_param(&r, WXA_DEFAULT_ZETA_T, WXA_ZETA_T_MIN, WXA_ZETA_T_MAX);
    pp->w_obstacle = real_param(&r, WXA_DEFAULT_W_OBSTACLE, WXA_W_OBSTACLE_MIN, WXA_W_OBSTACLE_MAX);
    pp->epsilon = real_param(&r, WXA_DEFAULT_EPSILON, WXA_EPSILON_MIN, WXA_EPSILON_MAX);
    pp->a_wmin_m2 = real_param(&r, WXA_DEFAULT_A_WMIN_M2, WXA_A_WMIN_M2_MIN, WXA_A_WMIN_M2_MAX);
    pp->speed_mps = real_param(&r, WXA_DEFAULT_SPEED_MPS, WXA_SPEED_MPS_MIN, WXA_SPEED_MPS_MAX);
    {
        const uint8_t b = rd_u8(&r);
        pp->n_intent = (b == 0u) ? WXA_DEFAULT_N_INTENT
                     : ((b == 255u) ? 0xFFFFFFFFu : ((uint32_t)(b - 1u) % (WXA_MAX_INTENT + 2u)));
    }
    pp->obstacle_test = (uint32_t)rd_u8(&r) % 3u;
    pp->radar_rule = (uint32_t)rd_u8(&r) % 4u;

    /* the leg */
    {
        const uint32_t lm = (uint32_t)rd_u8(&r) % 4u;
        if (lm == 1u) {
            src.x = rd_f64(&r);
            src.y = rd_f64(&r);
            dst.x = rd_f64(&r);
            dst.y = rd_f64(&r);
        } else {
            const double s_unit = (geo != 0u) ? (180.0 / 32767.0) : 1000.0;
            const double s_unit_y = (geo != 0u) ? (90.0 / 32767.0) : 1000.0;
            const double d_unit = (lm == 2u) ? ((geo != 0u) ? 1e-8 : 1e-3)
                                : ((lm == 3u) ? ((geo != 0u) ? 0.01 : 1000.0)
                                : ((geo != 0u) ? 0.0004 : 40.0));
            src.x = (double)rd_i16(&r) * s_unit;
            src.y = (double)rd_i16(&r) * s_unit_y;
            dst.x = src.x + ((double)rd_i16(&r) * d_unit);
            dst.y = src.y + ((double)rd_i16(&r) * d_unit);
        }
        g_pb.source = src;
        g_pb.target = dst;
    }

    /* active and previous waypoints */
    g_pb.has_active = ((ctl & 4u) != 0u) ? 1u : 0u;
    if (g_pb.has_active != 0u) {
        const uint32_t am = (uint32_t)rd_u8(&r) % 3u;
        if (am == 0u) {
            const double dx = dst.x - src.x;
            const double dy = dst.y - src.y;
            const double len = sqrt((dx * dx) + (dy * dy));
            const uint8_t cb = rd_u8(&r);
            const uint8_t rb = rd_u8(&r);
            const double jx = (double)rd_i8(&r) * 0.01;
            const double jy = (double)rd_i8(&r) * 0.01;
            if ((geo == 0u) && isfinite(len) && (len > 0.0) && isfinite(pp->d_corr_m) && (pp->d_corr_m > 0.0)) {
                uint32_t n;
                double d;
                grid_of(len, pp->d_corr_m, &n, &d);
                {
                    const double ux = dx / len;
                    const double uy = dy / len;
                    const double col = (double)((uint32_t)cb % n);
                    const double row = (double)((uint32_t)rb % n) - (double)((n - 1u) / 2u);
                    /* leg frame x is right of track: right = (uy, -ux) */
                    g_pb.active.x = src.x + (col * d * ux) + (row * d * uy) + jx;
                    g_pb.active.y = src.y + (col * d * uy) - (row * d * ux) + jy;
                }
            } else {
                g_pb.active.x = src.x + jx;
                g_pb.active.y = src.y + jy;
            }
        } else if (am == 1u) {
            const double unit = (geo != 0u) ? 0.0005 : 50.0;
            g_pb.active.x = src.x + ((double)rd_i16(&r) * unit);
            g_pb.active.y = src.y + ((double)rd_i16(&r) * unit);
        } else {
            g_pb.active.x = rd_f64(&r);
            g_pb.active.y = rd_f64(&r);
        }
    }
    g_pb.has_previous = ((ctl & 8u) != 0u) ? 1u : 0u;
    if (g_pb.has_previous != 0u) {
        const uint32_t pm = (uint32_t)rd_u8(&r) % 3u;
        const wxa_point_t from = (g_pb.has_active != 0u) ? g_pb.active : src;
        if (pm == 0u) {
            const double unit = (geo != 0u) ? 0.0005 : 50.0;
            g_pb.previous.x = from.x + ((double)rd_i16(&r) * unit);
            g_pb.previous.y = from.y + ((double)rd_i16(&r) * unit);
        } else if (pm == 1u) {
            g_pb.previous.x = rd_f64(&r);
            g_pb.previous.y = rd_f64(&r);
        } else {
            g_pb.previous = from;
        }
    }

    /* weather sets */
    nf = (g_pb.n_forecasts < WXA_MAX_FORECASTS) ? g_pb.n_forecasts : WXA_MAX_FORECASTS;
    for (k = 0u; k < nf; k++) {
        wxa_weather_t *w = &g_pb.forecasts[k];
        const uint32_t ncells = count_field(rd_u8(&r), WXA_MAX_CELLS, 5u);
        w->n_cells = ncells;
        for (c = 0u; (c < ncells) && (c < WXA_MAX_CELLS); c++) {
            decode_cell(&r, geo, src, dst, &w->cells[c]);
        }
    }

#if defined(WXA_FUZZ_SKIP_KNOWN) && (WXA_FUZZ_SKIP_KNOWN != 0)
    /* Exploration builds only (-DWXA_FUZZ_SKIP_KNOWN=1): steer around the open defect of
     * c_core/fuzz/regressions/previous-underflow-nan-cost (a previous waypoint within ~1e-154 m
     * of the active node: |vh|^2 underflows to 0, the first-move twist is 0/0 = NaN) so that
     * a run can find other defects. The gate builds never define it. */
    if (g_pb.has_previous != 0u) {
        const wxa_point_t a = (g_pb.has_active != 0u) ? g_pb.active : g_pb.source;
        if (((fabs(g_pb.previous.x - a.x) < 1e-100) && (fabs(g_pb.previous.y - a.y) < 1e-100)) ||
            ((fabs(g_pb.previous.x - g_pb.source.x) < 1e-100) && (fabs(g_pb.previous.y - g_pb.source.y) < 1e-100))) {
            return 0;
        }
    }
#endif
    st = plan_checked(&g_pb, &g_res);

    if ((st == WXA_OK) && ((ctl & 32u) != 0u)) {
        /* same problem, dirty workspace: same answer */
        const wxa_status_t st2 = plan_checked(&g_pb, &g_res2);
        FUZZ_CHECK(st2 == WXA_OK);
        /* both results were pre-filled with the same pattern: every byte must agree */
        FUZZ_CHECK(memcmp(&g_res, &g_res2, sizeof g_res) == 0);
    }

    if ((st == WXA_OK) && ((ctl & 16u) != 0u) && (g_res.n_path >= 2u)) {
        /* FMS loop: fly to a planned node, replan from it with the node before as previous */
        const uint32_t j = (uint32_t)rd_u8(&r) % (g_res.n_path - 1u);
        const wxa_node_t want = g_res.path_nodes[j];
        wxa_status_t st3;
        g_pb.has_active = 1u;
        g_pb.active = g_res.path[j];
        if (j > 0u) {
            g_pb.has_previous = 1u;
            g_pb.previous = g_res.path[j - 1u];
        } else {
            g_pb.has_previous = 0u;
        }
        if ((g_pb.has_previous == 0u) && (pp->radar_rule == WXA_RADAR_ON)) {
            pp->radar_rule = WXA_RADAR_OFF;
        }
        wxa_fuzz_replans++;
        st3 = plan_checked(&g_pb, &g_res2);
        /* Only where matching within WXA_ACTIVE_TOL_M is unambiguous (nodes >= 2 tolerances
         * apart). Below that, output round-off (asin near the poles: ~0.1 m) can make two
         * planned waypoints coincide, and the replan answers previous_invalid: reported to
         * the lead as a spec question (minimum leg length), not a contract of the API. */
        if (g_res.spacing_m >= (2.0 * WXA_ACTIVE_TOL_M)) {
            FUZZ_CHECK(st3 == WXA_OK);
            FUZZ_CHECK((g_res2.path_nodes[0].col == want.col) && (g_res2.path_nodes[0].row == want.row));
        }
    }
    return 0;
}
