/**
 * @file same_bits.c
 * @brief The same bits on every C library (WXA-REQ-036): the generated core's trigonometry, projections and
 *        geo plans on inputs made by integer arithmetic only (xorshift64, doubles from bit patterns and exact
 *        integer-to-double conversions: no C-library call), every result printed as the hex bit pattern of its
 *        double (hand-formatted). tests/core/test_same_bits.py builds it against glibc and musl, statically,
 *        compares the outputs byte for byte and repeats every input on the Python reference.
 *
 * Usage: same_bits N_TRIG N_PLANS (decimal). First line: "libc glibc" or "libc other" (which headers the
 * build saw); then lines of tokens separated by one space, doubles as 16 hex digits:
 *   sc X SIN COS | at Y X ATAN2 | as A ASIN
 *   plan I STATUS N EXPANDED THROUGH COST N_PATH (LON LAT)... N_WAYPOINTS (LON LAT)...
 *   proj I LON LAT X Y | unproj I X Y LON LAT
 * The core is included whole so that its static trigonometry is reachable.
 */
#include "wxa_planner.c"

#include <stdio.h>

static uint64_t rng_state = 0x9E3779B97F4A7C15u;
static wxa_problem_t problem;
static wxa_workspace_t workspace;
static wxa_result_t result;

/* xorshift64 (Marsaglia): the Python side repeats it (tests/core/test_same_bits.py). */
static uint64_t next_u64(void)
{
    uint64_t x = rng_state;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    rng_state = x;
    return x;
}

/* In [0, 1): the top 53 bits, exactly. */
static double next_unit(void)
{
    return (double)(next_u64() >> 11) * (1.0 / 9007199254740992.0);
}

static double from_bits(uint64_t u)
{
    union {
        uint64_t u;
        double d;
    } v;
    v.u = u;
    return v.d;
}

static uint64_t to_bits(double d)
{
    union {
        uint64_t u;
        double d;
    } v;
    v.d = d;
    return v.u;
}

/* A double of random sign and mantissa with exponent in [lo, hi] (unbiased). */
static double next_scaled(int32_t lo, int32_t hi)
{
    const uint64_t r = next_u64();
    const uint64_t span = (uint64_t)(hi - lo + 1);
    const uint64_t e = (uint64_t)(lo + 1023) + ((r >> 52) % span);
    return from_bits((r & 0x800FFFFFFFFFFFFFu) | (e << 52));
}

static char line[16384];
static size_t used;

static void put_text(const char *s)
{
    while ((*s != '\0') && (used + 1u < sizeof line)) {
        line[used] = *s;
        used++;
        s++;
    }
}

static void put_hex(uint64_t u)
{
    static const char digits[] = "0123456789abcdef";
    int i;
    put_text(" ");
    for (i = 15; i >= 0; i--) {
        if (used + 1u < sizeof line) {
            line[used] = digits[(u >> (4 * i)) & 15u];
            used++;
        }
    }
}

static void put_double(double d)
{
    put_hex(to_bits(d));
}

static void end_line(void)
{
    line[used] = '\n';
    line[used + 1u] = '\0';
    fputs(line, stdout);
    used = 0u;
}

static uint32_t parse_count(const char *s)
{
    uint32_t n = 0u;
    while ((*s >= '0') && (*s <= '9') && (n < 100000000u)) {
        n = (n * 10u) + (uint32_t)(*s - '0');
        s++;
    }
    return n;
}

static void trig_vectors(uint32_t count)
{
    static const double ranges[4] = {0.8, 8.0, 30.0, 1024.0};
    uint32_t i;
    for (i = 0u; i < count; i++) {
        const double x = ((2.0 * next_unit()) - 1.0) * ranges[i % 4u];
        const double xs = next_scaled(-40, 9);
        const double y = next_scaled(-30, 30);
        const double yx = next_scaled(-30, 30);
        const double u = next_unit();
        const double a = ((i % 2u) == 0u) ? ((2.0 * u) - 1.0) : (1.0 - (((u * u) * u) * u));
        double s;
        double c;
        trig_sin_cos(x, &s, &c);
        put_text("sc");
        put_double(x);
        put_double(s);
        put_double(c);
        end_line();
        trig_sin_cos(xs, &s, &c);
        put_text("sc");
        put_double(xs);
        put_double(s);
        put_double(c);
        end_line();
        put_text("at");
        put_double(y);
        put_double(yx);
        put_double(trig_atan2(y, yx));
        end_line();
        put_text("as");
        put_double(a);
        put_double(trig_asin(a));
        end_line();
    }
}

/* Plan I: a leg from (lon, lat) in [-170, 170] x [-60, 60] to a point up to 4 deg away in each axis,
 * one square cell of half-size 0.1 .. 0.6 deg near the middle; then project the cell's first vertex
 * and unproject a point within 2e5 m. */
static void plan_one(uint32_t i)
{
    const double lon = -170.0 + (340.0 * next_unit());
    const double lat = -60.0 + (120.0 * next_unit());
    const double tlon = lon + ((8.0 * next_unit()) - 4.0);
    const double tlat = lat + ((8.0 * next_unit()) - 4.0);
    const double cx = (0.5 * (lon + tlon)) + ((next_unit() - 0.5) * 2.0);
    const double cy = (0.5 * (lat + tlat)) + ((next_unit() - 0.5) * 2.0);
    const double h = 0.1 + (0.5 * next_unit());
    const double ux = (next_unit() - 0.5) * 4.0e5;
    const double uy = (next_unit() - 0.5) * 4.0e5;
    wxa_cell_t *cell;
    wxa_point_t p;
    wxa_point_t q;
    uint32_t k;
    (void)wxa_problem_init(&problem);
    problem.frame = WXA_FRAME_GEO;
    problem.source.x = lon;
    problem.source.y = lat;
    problem.target.x = tlon;
    problem.target.y = tlat;
    problem.n_forecasts = 1u;
    problem.forecasts[0].n_cells = 1u;
    cell = &problem.forecasts[0].cells[0];
    cell->n_vertices = 4u;
    cell->x[0] = cx - h;
    cell->y[0] = cy - h;
    cell->x[1] = cx + h;
    cell->y[1] = cy - h;
    cell->x[2] = cx + h;
    cell->y[2] = cy + h;
    cell->x[3] = cx - h;
    cell->y[3] = cy + h;
    (void)wxa_plan(&problem, &workspace, &result);
    put_text("plan");
    put_hex(i);
    put_hex((uint64_t)result.status);
    if (result.status == WXA_OK) {
        put_hex(result.n);
        put_hex(result.expanded);
        put_hex(result.through_weather);
        put_double(result.cost);
        put_hex(result.n_path);
        for (k = 0u; (k < result.n_path) && (k < WXA_MAX_GRID_SIDE); k++) {
            put_double(result.path[k].x);
            put_double(result.path[k].y);
        }
        put_hex(result.n_waypoints);
        for (k = 0u; (k < result.n_waypoints) && (k < WXA_MAX_GRID_SIDE); k++) {
            put_double(result.waypoints[k].x);
            put_double(result.waypoints[k].y);
        }
    }
    end_line();
    p.x = cell->x[0];
    p.y = cell->y[0];
    put_text("proj");
    put_hex(i);
    put_hex((uint64_t)wxa_project(&problem.source, &problem.target, &p, &q));
    put_double(p.x);
    put_double(p.y);
    put_double(q.x);
    put_double(q.y);
    end_line();
    p.x = ux;
    p.y = uy;
    put_text("unproj");
    put_hex(i);
    put_hex((uint64_t)wxa_unproject(&problem.source, &problem.target, &p, &q));
    put_double(p.x);
    put_double(p.y);
    put_double(q.x);
    put_double(q.y);
    end_line();
}

int main(int argc, char **argv)
{
    uint32_t i;
    uint32_t n_trig = 0u;
    uint32_t n_plans = 0u;
#if defined(__GLIBC__)
    fputs("libc glibc\n", stdout);
#else
    fputs("libc other\n", stdout);
#endif
    if (argc > 2) {
        n_trig = parse_count(argv[1]);
        n_plans = parse_count(argv[2]);
    }
    trig_vectors(n_trig);
    for (i = 0u; i < n_plans; i++) {
        plan_one(i);
    }
    return 0;
}
