/**
 * @file fuzz_forecast.c
 * @brief libFuzzer target for wxa_forecast() (thesis Alg. 7) of the generated core (build against
 *        c_core/generated/default). Outside the MISRA scope: test code. Replayed without libFuzzer by
 *        c_core/fuzz/replay_main.c (tests/core/test_fuzz_regressions.py).
 *
 * After every call the harness checks the contract and traps (__builtin_trap) on a violation:
 *   - the status is one of the codes; the (const) scans and parameters are not modified;
 *   - on WXA_OK: n in 1..WXA_MAX_FORECASTS, every forecast holds scan 2's cell count and each cell
 *     scan 2's vertex count, and every output vertex is finite (WXA-REQ-031);
 *   - a second call gives the same status and, on WXA_OK, the same output bytes;
 *   - NULL arguments give WXA_E_NULL_POINTER.
 *
 * Byte layout (little endian; exhausted input reads as zero bytes):
 *   4 x real selector (t_s, dt_s, lead_s, gate_mps): < 128: u16 scaled (t, dt: 1..6554 s;
 *         lead: -dt..+dt; gate: 1..656 m/s); 128..191: a boundary value (index % 12: 0, -0, smallest
 *         subnormal, DBL_MIN, 1e-300, 1, 1e300, DBL_MAX, +inf, -inf, NaN, -dt_s for lead);
 *         192..255: raw f64
 *   n u8 (% (WXA_MAX_FORECASTS + 2); 255: 0xFFFFFFFF)
 *   per scan (1 then 2): count u8 (% (WXA_MAX_CELLS + 2)), per cell: n_vertices u8
 *         (% (WXA_MAX_VERTICES + 2)), mode u8 (even: a regular polygon, centre i16 x2 * 100 m,
 *         radius u8 * 100 m + 1; odd: raw f64 x2 per vertex)
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "wxa_planner.h"

__attribute__((noinline, noreturn)) static void fuzz_fail(int line, const char *what)
{
    fprintf(stderr, "fuzz_forecast.c:%d: contract violated: %s\n", line, what);
    fflush(stderr);
    __builtin_trap();
}

#define FUZZ_CHECK(cond)                \
    do {                                \
        if (!(cond)) {                  \
            fuzz_fail(__LINE__, #cond); \
        }                               \
    } while (0)

/* Statistics read by replay_main.c (the same names as fuzz_plan.c's). */
unsigned long wxa_fuzz_inputs = 0u;
unsigned long wxa_fuzz_status[WXA_STATUS_COUNT];
unsigned long wxa_fuzz_replans = 0u;
int32_t wxa_fuzz_first_status = -1;

static wxa_weather_t g_scan[2];
static wxa_weather_t g_copy[2];
static wxa_weather_t g_out[WXA_MAX_FORECASTS];
static wxa_weather_t g_out2[WXA_MAX_FORECASTS];
static wxa_error_t g_err;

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

static double rd_f64(reader_t *r)
{
    uint8_t b[8];
    double v;
    size_t k;
    for (k = 0u; k < 8u; k++) {
        b[k] = rd_u8(r);
    }
    memcpy(&v, b, sizeof v);
    return v;
}

/* which: 0 t_s, 1 dt_s, 2 lead_s, 3 gate_mps */
static double rd_real(reader_t *r, int which, double dt_s)
{
    const uint8_t sel = rd_u8(r);
    double v;
    if (sel < 128u) {
        const double u = (double)rd_u16(r);
        if (which == 2) {
            v = dt_s * ((u / 32767.5) - 1.0);
        } else if (which == 3) {
            v = 1.0 + (u / 100.0);
        } else {
            v = 1.0 + (u / 10.0);
        }
    } else if (sel < 192u) {
        static const double table[11] = {0.0, -0.0, 4.9406564584124654e-324, 2.2250738585072014e-308, 1e-300,
                                         1.0, 1e300, 1.7976931348623157e308, INFINITY, -INFINITY, NAN};
        const unsigned idx = (unsigned)(sel - 128u) % 12u;
        v = (idx == 11u) ? -dt_s : table[idx];
    } else {
        v = rd_f64(r);
    }
    return v;
}

static void rd_scan(reader_t *r, wxa_weather_t *w)
{
    const uint32_t count = (uint32_t)rd_u8(r) % (WXA_MAX_CELLS + 2u);
    uint32_t c;
    uint32_t i;
    memset(w, 0, sizeof *w);
    w->n_cells = count;
    for (c = 0u; (c < count) && (c < WXA_MAX_CELLS); c++) {
        wxa_cell_t *cp = &w->cells[c];
        const uint32_t nv = (uint32_t)rd_u8(r) % (WXA_MAX_VERTICES + 2u);
        const uint8_t mode = rd_u8(r);
        cp->n_vertices = nv;
        if ((mode % 2u) == 0u) {
            const double cx = 100.0 * (double)(int16_t)rd_u16(r);
            const double cy = 100.0 * (double)(int16_t)rd_u16(r);
            const double rad = 100.0 * (double)rd_u8(r) + 1.0;
            for (i = 0u; (i < nv) && (i < WXA_MAX_VERTICES); i++) {
                const double a = 6.283185307179586 * (double)i / (double)((nv > 0u) ? nv : 1u);
                cp->x[i] = cx + rad * cos(a);
                cp->y[i] = cy + rad * sin(a);
            }
        } else {
            for (i = 0u; (i < nv) && (i < WXA_MAX_VERTICES); i++) {
                cp->x[i] = rd_f64(r);
                cp->y[i] = rd_f64(r);
            }
        }
    }
}

static void check_ok(const wxa_forecast_params_t *fp)
{
    uint32_t k;
    uint32_t c;
    uint32_t i;
    FUZZ_CHECK((fp->n >= 1u) && (fp->n <= WXA_MAX_FORECASTS));
    for (k = 0u; k < fp->n; k++) {
        FUZZ_CHECK(g_out[k].n_cells == g_scan[1].n_cells);
        for (c = 0u; c < g_out[k].n_cells; c++) {
            const wxa_cell_t *cp = &g_out[k].cells[c];
            FUZZ_CHECK(cp->n_vertices == g_scan[1].cells[c].n_vertices);
            for (i = 0u; i < cp->n_vertices; i++) {
                FUZZ_CHECK(isfinite(cp->x[i]) && isfinite(cp->y[i]));    /* WXA-REQ-031 */
            }
        }
    }
}

/* WXA-REQ-032: ok <=> no location; an error names one of the forecast's fields, with indices within
 * the inputs it names, and a scan vertex it names is indeed not finite. */
static void check_located(wxa_status_t st)
{
    const wxa_error_t *e = &g_err;
    FUZZ_CHECK((st == WXA_OK) == (e->field == WXA_FIELD_NONE));
    FUZZ_CHECK((e->axis == 0u) || (e->axis == 1u) || (e->axis == WXA_AXIS_NONE));
    if (st != WXA_OK) {
        FUZZ_CHECK((e->field >= WXA_FIELD_T_S) && (e->field <= WXA_FIELD_OUT_VERTEX));
        FUZZ_CHECK(((st == WXA_E_FORECAST_NONFINITE) != 0) ==
                   ((e->field == WXA_FIELD_VELOCITY) || (e->field == WXA_FIELD_OUT_VERTEX)));
    }
    if ((e->field == WXA_FIELD_SCAN) || (e->field == WXA_FIELD_SCAN_CELL) || (e->field == WXA_FIELD_SCAN_VERTEX)) {
        FUZZ_CHECK((e->forecast == 1u) || (e->forecast == 2u));
    }
    if ((e->field == WXA_FIELD_SCAN_CELL) || (e->field == WXA_FIELD_SCAN_VERTEX)) {
        const wxa_weather_t *w = &g_scan[(e->forecast == 2u) ? 1u : 0u];
        FUZZ_CHECK(e->cell_index < w->n_cells);
        if ((e->field == WXA_FIELD_SCAN_VERTEX) && (e->cell_index < WXA_MAX_CELLS) && (e->vertex < WXA_MAX_VERTICES)) {
            const wxa_cell_t *cp = &w->cells[e->cell_index];
            FUZZ_CHECK(e->axis != WXA_AXIS_NONE);
            FUZZ_CHECK(!isfinite((e->axis == 0u) ? cp->x[e->vertex] : cp->y[e->vertex]));
        }
    }
    if ((e->field == WXA_FIELD_VELOCITY) || (e->field == WXA_FIELD_OUT_VERTEX)) {
        FUZZ_CHECK(e->cell_index < g_scan[1].n_cells);
        FUZZ_CHECK(!isfinite(e->value));
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    reader_t r = {data, size, 0u};
    wxa_forecast_params_t fp;
    wxa_forecast_params_t fp_copy;
    wxa_status_t st;
    wxa_status_t st2;
    wxa_error_t err_copy;
    uint8_t nb;
    wxa_fuzz_inputs++;
    wxa_fuzz_first_status = -1;
    fp.t_s = rd_real(&r, 0, 0.0);
    fp.dt_s = rd_real(&r, 1, 0.0);
    fp.lead_s = rd_real(&r, 2, fp.dt_s);
    fp.gate_mps = rd_real(&r, 3, fp.dt_s);
    nb = rd_u8(&r);
    fp.n = (nb == 255u) ? 0xFFFFFFFFu : ((uint32_t)nb % (WXA_MAX_FORECASTS + 2u));
    rd_scan(&r, &g_scan[0]);
    rd_scan(&r, &g_scan[1]);
    memcpy(g_copy, g_scan, sizeof g_scan);
    fp_copy = fp;
    FUZZ_CHECK(wxa_forecast(NULL, &g_scan[1], &fp, g_out, &g_err) == WXA_E_NULL_POINTER);
    FUZZ_CHECK(wxa_forecast(&g_scan[0], &g_scan[1], &fp, NULL, &g_err) == WXA_E_NULL_POINTER);
    FUZZ_CHECK(wxa_forecast(&g_scan[0], &g_scan[1], &fp, g_out, NULL) == WXA_E_NULL_POINTER);
    st = wxa_forecast(&g_scan[0], &g_scan[1], &fp, g_out, &g_err);
    check_located(st);
    FUZZ_CHECK((st >= 0) && (st < WXA_STATUS_COUNT));
    FUZZ_CHECK(memcmp(g_copy, g_scan, sizeof g_scan) == 0);
    FUZZ_CHECK(memcmp(&fp_copy, &fp, sizeof fp) == 0);
    wxa_fuzz_status[st]++;
    if (wxa_fuzz_first_status < 0) {
        wxa_fuzz_first_status = st;
    }
    if (st == WXA_OK) {
        check_ok(&fp);
        memcpy(g_out2, g_out, sizeof g_out);
    }
    err_copy = g_err;
    st2 = wxa_forecast(&g_scan[0], &g_scan[1], &fp, g_out, &g_err);
    FUZZ_CHECK(memcmp(&err_copy, &g_err, sizeof g_err) == 0);
    FUZZ_CHECK(st2 == st);
    if (st == WXA_OK) {
        FUZZ_CHECK(memcmp(g_out2, g_out, sizeof g_out) == 0);
    }
    return 0;
}
