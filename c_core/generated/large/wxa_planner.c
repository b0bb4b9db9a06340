/* generated from spec 64294111ba4c30d5 by codegen 1.0.0+35a2935f — do not edit */
/**
 * @file wxa_planner.c
 * @brief Grid weather-avoidance planner, column sweep (WXA-REQ-038 with the decisions and
 *        errata of docs/design.md). Mirrors spec/ operation by operation: build
 *        with -ffp-contract=off and without fast-math.
 */
#define WXA_NO_ABI_CHECK  /* the entry points themselves: no ABI macros here (WXA-REQ-035) */
#include "wxa_planner.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

#define HEADING_START 3u          /* heading of the start state */
#define FLAG_SEEN 1u              /* g[] holds a value */
#define MOVE_UNKNOWN 0u
#define MOVE_CLEAR 1u
#define MOVE_WEATHER 2u

/** Projection and leg frame of one plan. */
typedef struct {
    uint32_t geo;                 /* 1: AEQD in use */
    double lon0;                  /* rad, projection centre */
    double sin_lat0;
    double cos_lat0;
    double radius;                /* m */
    double sx;                    /* m, source in the local frame */
    double sy;
    double ux;                    /* unit vector along track */
    double uy;
    double length;                /* m, L */
} frames_t;

/** Scalars of one search. */
typedef struct {
    uint32_t n;                   /* grid side */
    uint32_t mid;                 /* (n - 1) / 2 */
    double d;                     /* m, spacing */
    uint32_t col0;                /* active node */
    uint32_t row0;
    uint32_t has_vh;              /* 1: previous given */
    double vhx;                   /* m, active - previous */
    double vhy;
    double vh_len;                /* m, |vh| (only when has_vh) */
    uint32_t radar;               /* 1: radar rule in force */
    double qx;                    /* m, previous + (1 + eps) vh */
    double qy;
    const wxa_params_t *params;
} search_t;


/* Every loop runs to a count capped by a spec constant (Power of Ten rule 2):
 * counts are validated against the same constants, so the cap never bites
 * on valid input, but no input can make a loop exceed its array. */
/* Implements: WXA-REQ-025 */
static uint32_t cap(uint32_t n, uint32_t bound)
{
    return (n < bound) ? n : bound;
}

/* ---- Validation of parameters and inputs, in the order of WXA-REQ-026 (mirrors spec/core/problem.py) ---- */

/* Implements: WXA-REQ-002, WXA-REQ-003
 * mirrors: wxavoid.spec.core.params.Range.contains */
static wxa_status_t check_range_cc(double v, double lo, double hi)
{
    wxa_status_t st = WXA_OK;
    if (isfinite(v) == 0) {
        st = WXA_E_NONFINITE;
    } else if ((v < lo) || (v > hi)) {
        st = WXA_E_PARAM_RANGE;     /* range [lo, hi] */
    } else {
        st = WXA_OK;
    }
    return st;
}

/* Implements: WXA-REQ-002, WXA-REQ-003
 * mirrors: wxavoid.spec.core.params.Range.contains */
static wxa_status_t check_range_oc(double v, double lo, double hi)
{
    wxa_status_t st = WXA_OK;
    if (isfinite(v) == 0) {
        st = WXA_E_NONFINITE;
    } else if ((v <= lo) || (v > hi)) {
        st = WXA_E_PARAM_RANGE;     /* range (lo, hi] */
    } else {
        st = WXA_OK;
    }
    return st;
}

/* Implements: WXA-REQ-032 */
static void clear_error(wxa_error_t *e)
{
    e->field = WXA_FIELD_NONE;
    e->forecast = 0u;
    e->cell_index = 0u;
    e->vertex = 0u;
    e->axis = WXA_AXIS_NONE;
    e->value = 0.0;
    e->lo = 0.0;
    e->hi = 0.0;
}

/* Implements: WXA-REQ-032
 * mirrors: wxavoid.spec.core.errors.field_text */
static void locate_error(wxa_error_t *e, uint32_t field, double value, double lo, double hi)
{
    e->field = field;
    e->value = value;
    e->lo = lo;
    e->hi = hi;
}

/* Implements: WXA-REQ-032
 * mirrors: wxavoid.spec.core.errors.field_text */
static void locate(wxa_result_t *res, uint32_t field, double value, double lo, double hi)
{
    locate_error(&res->err, field, value, lo, hi);
}

/* Implements: WXA-REQ-002, WXA-REQ-003, WXA-REQ-026, WXA-REQ-032
 * mirrors: wxavoid.spec.core.params.Params.validated */
static wxa_status_t validate_params(const wxa_params_t *p, wxa_result_t *res)
{
    wxa_status_t st = check_range_cc(p->d_corr_m, WXA_D_CORR_M_MIN, WXA_D_CORR_M_MAX);
    if (st != WXA_OK) {
        locate(res, WXA_FIELD_D_CORR_M, p->d_corr_m, WXA_D_CORR_M_MIN, WXA_D_CORR_M_MAX);
    }
    if (st == WXA_OK) {
        st = check_range_cc(p->zeta_c, WXA_ZETA_C_MIN, WXA_ZETA_C_MAX);
        if (st != WXA_OK) {
            locate(res, WXA_FIELD_ZETA_C, p->zeta_c, WXA_ZETA_C_MIN, WXA_ZETA_C_MAX);
        }
    }
    if (st == WXA_OK) {
        st = check_range_cc(p->zeta_t, WXA_ZETA_T_MIN, WXA_ZETA_T_MAX);
        if (st != WXA_OK) {
            locate(res, WXA_FIELD_ZETA_T, p->zeta_t, WXA_ZETA_T_MIN, WXA_ZETA_T_MAX);
        }
    }
    if (st == WXA_OK) {
        st = check_range_cc(p->w_obstacle, WXA_W_OBSTACLE_MIN, WXA_W_OBSTACLE_MAX);
        if (st != WXA_OK) {
            locate(res, WXA_FIELD_W_OBSTACLE, p->w_obstacle, WXA_W_OBSTACLE_MIN, WXA_W_OBSTACLE_MAX);
        }
    }
    if (st == WXA_OK) {
        st = check_range_oc(p->epsilon, WXA_EPSILON_MIN, WXA_EPSILON_MAX);
        if (st != WXA_OK) {
            locate(res, WXA_FIELD_EPSILON, p->epsilon, WXA_EPSILON_MIN, WXA_EPSILON_MAX);
        }
    }
    if (st == WXA_OK) {
        st = check_range_cc(p->a_wmin_m2, WXA_A_WMIN_M2_MIN, WXA_A_WMIN_M2_MAX);
        if (st != WXA_OK) {
            locate(res, WXA_FIELD_A_WMIN_M2, p->a_wmin_m2, WXA_A_WMIN_M2_MIN, WXA_A_WMIN_M2_MAX);
        }
    }
    if (st == WXA_OK) {
        st = check_range_cc(p->speed_mps, WXA_SPEED_MPS_MIN, WXA_SPEED_MPS_MAX);
        if (st != WXA_OK) {
            locate(res, WXA_FIELD_SPEED_MPS, p->speed_mps, WXA_SPEED_MPS_MIN, WXA_SPEED_MPS_MAX);
        }
    }
    if (st == WXA_OK) {
        st = WXA_E_PARAM_RANGE;
        if ((p->n_intent < 1u) || (p->n_intent > WXA_MAX_INTENT)) {
            locate(res, WXA_FIELD_N_INTENT, (double)p->n_intent, 1.0, (double)WXA_MAX_INTENT);
        } else if (p->obstacle_test > WXA_OBST_NODE) {
            locate(res, WXA_FIELD_OBSTACLE_TEST, (double)p->obstacle_test, (double)WXA_OBST_SEGMENT, (double)WXA_OBST_NODE);
        } else if (p->radar_rule > WXA_RADAR_ON) {
            locate(res, WXA_FIELD_RADAR_RULE, (double)p->radar_rule, (double)WXA_RADAR_AUTO, (double)WXA_RADAR_ON);
        } else {
            st = WXA_OK;
        }
    }
    return st;
}

/* Implements: WXA-REQ-002, WXA-REQ-007, WXA-REQ-032
 * mirrors: wxavoid.spec.core.problem._check_point */
static wxa_status_t check_point(wxa_point_t p, uint32_t geo, uint32_t field, wxa_result_t *res)
{
    wxa_status_t st = WXA_OK;
    const double xlim = (geo != 0u) ? 180.0 : WXA_LOCAL_COORD_LIMIT_M;
    const double ylim = (geo != 0u) ? 90.0 : WXA_LOCAL_COORD_LIMIT_M;
    if (isfinite(p.x) == 0) {
        st = WXA_E_NONFINITE;
    } else if ((p.x < -xlim) || (p.x > xlim)) {
        st = WXA_E_COORDINATE_RANGE;
    } else if (isfinite(p.y) == 0) {
        st = WXA_E_NONFINITE;
    } else if ((p.y < -ylim) || (p.y > ylim)) {
        st = WXA_E_COORDINATE_RANGE;
    } else {
        st = WXA_OK;
    }
    if (st != WXA_OK) {
        const uint32_t on_y = ((isfinite(p.x) != 0) && (p.x >= -xlim) && (p.x <= xlim)) ? 1u : 0u;
        const double lim = (on_y != 0u) ? ylim : xlim;
        locate(res, field, (on_y != 0u) ? p.y : p.x, -lim, lim);
        res->err.axis = on_y;
    }
    return st;
}

/* Implements: WXA-REQ-002, WXA-REQ-004, WXA-REQ-007, WXA-REQ-026
 * mirrors: wxavoid.spec.core.problem.validate_inputs */
static wxa_status_t validate_inputs(const wxa_problem_t *pb, wxa_result_t *res)
{
    wxa_status_t st = validate_params(&pb->params, res);
    const uint32_t geo = (pb->frame == WXA_FRAME_GEO) ? 1u : 0u;
    uint32_t k;
    uint32_t c;
    uint32_t i;
    if ((st == WXA_OK) && ((pb->n_forecasts < 1u) || (pb->n_forecasts > WXA_MAX_FORECASTS))) {
        st = WXA_E_FORECAST_COUNT;
        locate(res, WXA_FIELD_FORECASTS, (double)pb->n_forecasts, 1.0, (double)WXA_MAX_FORECASTS);
    }
    if ((st == WXA_OK) && (pb->frame > WXA_FRAME_LOCAL)) {
        st = WXA_E_PARAM_RANGE;
        locate(res, WXA_FIELD_FRAME, (double)pb->frame, (double)WXA_FRAME_GEO, (double)WXA_FRAME_LOCAL);
    }
    if (st == WXA_OK) {
        st = check_point(pb->source, geo, WXA_FIELD_SOURCE, res);
    }
    if (st == WXA_OK) {
        st = check_point(pb->target, geo, WXA_FIELD_TARGET, res);
    }
    if ((st == WXA_OK) && (pb->has_active != 0u)) {
        st = check_point(pb->active, geo, WXA_FIELD_ACTIVE, res);
    }
    if ((st == WXA_OK) && (pb->has_previous != 0u)) {
        st = check_point(pb->previous, geo, WXA_FIELD_PREVIOUS, res);
    }
    /* (ACSL) unrolled by the Eva analysis: one precise cell per iteration, not a merged cell pointer */
    /*@ loop unroll WXA_MAX_FORECASTS; */
    for (k = 0u; (k < cap(pb->n_forecasts, WXA_MAX_FORECASTS)) && (st == WXA_OK); k++) {
        const wxa_weather_t *ws = &pb->forecasts[k];
        if (ws->n_cells > WXA_MAX_CELLS) {
            st = WXA_E_TOO_MANY_CELLS;
            res->err_forecast = k;
            locate(res, WXA_FIELD_FORECAST_SET, (double)ws->n_cells, 0.0, (double)WXA_MAX_CELLS);
            res->err.forecast = k;
        }
        /*@ loop unroll WXA_MAX_CELLS; */
        for (c = 0u; (c < cap(ws->n_cells, WXA_MAX_CELLS)) && (st == WXA_OK); c++) {
            const wxa_cell_t *cp = &ws->cells[c];
            if (cp->n_vertices > WXA_MAX_VERTICES) {
                st = WXA_E_TOO_MANY_VERTICES;
                locate(res, WXA_FIELD_CELL, (double)cp->n_vertices, 0.0, (double)WXA_MAX_VERTICES);
            }
            for (i = 0u; (i < cap(cp->n_vertices, WXA_MAX_VERTICES)) && (st == WXA_OK); i++) {
                wxa_point_t v;
                v.x = cp->x[i];
                v.y = cp->y[i];
                st = check_point(v, geo, WXA_FIELD_VERTEX, res);
                res->err.vertex = (st != WXA_OK) ? i : 0u;
            }
            if (st != WXA_OK) {
                res->err_forecast = k;
                res->err_cell = c;
                res->err.forecast = k;
                res->err.cell_index = c;
            }
        }
    }
    return st;
}

/* ---- Trigonometry of the projection (mirrors spec/core/trig.py) ----
 * sin/cos, atan2 and asin from fixed polynomial kernels with +, -, *, / and sqrt only, each operation
 * in the order of the Python reference, so both give the same bits on every C library (WXA-REQ-036).
 * Constants: spec/core/trig.py (kernels by the Remez exchange, tests/support/trig_remez.py). */

/* <float.h> defines FLT_EVAL_METHOD (C99 5.2.4.2.2); a tool that reads no system header sees none. */
#if defined(FLT_EVAL_METHOD) && (FLT_EVAL_METHOD != 0)
#error "wxa_planner.c needs FLT_EVAL_METHOD == 0: every double operation rounded to double (WXA-REQ-036)"
#endif
#if defined(__FAST_MATH__)
#error "wxa_planner.c must not be built with fast-math (WXA-REQ-036)"
#endif

#define TRIG_SIN_COS_MAX 1024.0   /* rad: domain of trig_sin_cos */
#define TRIG_ATAN2_MAX 1.3407807929942597e+154   /* domain of trig_atan2: |x|, |y| <= 2^512 */
#define TRIG_TINY 7.450580596923828e-09   /* 2^-27: sin x rounds to x, cos x to 1 */
#define TRIG_SPLITTER 134217729.0   /* 2^27 + 1 (Veltkamp) */
#define TRIG_TWO_OVER_PI 0.6366197723675814
#define TRIG_PIO4 0.7853981633974483
#define TRIG_PIO2_1 1.5707963267341256   /* pi/2 = PIO2_1 + PIO2_2 + PIO2_3: 33, 33 and 53 bits */
#define TRIG_PIO2_2 6.077100506303966e-11
#define TRIG_PIO2_3 2.0222662487959506e-21
#define TRIG_ATAN_B1 0.4375   /* 7/16 */
#define TRIG_ATAN_B2 0.6875   /* 11/16 */

/* Implements: WXA-REQ-036
 * mirrors: wxavoid.spec.core.trig.two_sum */
static void trig_two_sum(double a, double b, double *s, double *e)
{
    const double sum = a + b;
    const double bb = sum - a;
    *s = sum;
    *e = (a - (sum - bb)) + (b - bb);
}

/* Implements: WXA-REQ-036
 * mirrors: wxavoid.spec.core.trig.split */
static void trig_split(double a, double *hi, double *lo)
{
    const double c = TRIG_SPLITTER * a;
    const double h = c - (c - a);
    *hi = h;
    *lo = a - h;
}

/* Implements: WXA-REQ-036
 * mirrors: wxavoid.spec.core.trig.two_prod */
static void trig_two_prod(double a, double b, double *p, double *e)
{
    double a_hi;
    double a_lo;
    double b_hi;
    double b_lo;
    const double prod = a * b;
    trig_split(a, &a_hi, &a_lo);
    trig_split(b, &b_hi, &b_lo);
    *p = prod;
    *e = ((((a_hi * b_hi) - prod) + (a_hi * b_lo)) + (a_lo * b_hi)) + (a_lo * b_lo);
}

/* Implements: WXA-REQ-036
 * mirrors: wxavoid.spec.core.trig.quotient */
static void trig_quotient(double n, double nt, double d_hi, double d_lo, double *v, double *dv)
{
    double p_hi;
    double p_lo;
    const double q = n / d_hi;      /* d_hi > 0: every caller */
    trig_two_prod(q, d_hi, &p_hi, &p_lo);
    *v = q;
    *dv = ((((n - p_hi) - p_lo) + nt) - (q * d_lo)) / d_hi;
}

/* Implements: WXA-REQ-036
 * mirrors: wxavoid.spec.core.trig.reduce_quadrant */
static void trig_reduce_quadrant(double ax, uint32_t *q, double *r, double *t)
{
    const double kf = (ax * TRIG_TWO_OVER_PI) + 0.5;
    const uint32_t k = (uint32_t)kf;       /* 0 <= kf < 653: 0 <= ax <= TRIG_SIN_COS_MAX (the caller) */
    const double fk = (double)k;
    const double r1 = ax - (fk * TRIG_PIO2_1);
    double r2;
    double e2;
    trig_two_sum(r1, -(fk * TRIG_PIO2_2), &r2, &e2);
    trig_two_sum(r2, e2 - (fk * TRIG_PIO2_3), r, t);
    *q = k % 4u;
}

/* Implements: WXA-REQ-036
 * mirrors: wxavoid.spec.core.trig.sin_cos_kernel */
static void trig_sin_cos_kernel(double r, double t, double *s, double *c)
{
    const double z = r * r;
    const double hz = 0.5 * z;
    const double w = 1.0 - hz;
    *s = r + (((r * z) * (-0.1666666666666663 + (z * (0.008333333333322118 + (z * (-0.00019841269829589338 + (z * (2.75573136213127e-06 + (z * (-2.5050747750889754e-08 + (z * 1.5896229435312527e-10))))))))))) + (t * w));
    *c = w + ((((1.0 - w) - hz) + ((z * z) * (0.041666666666666595 + (z * (-0.0013888888888873056 + (z * (2.4801587288851507e-05 + (z * (-2.7557314179234483e-07 + (z * (2.0875700832949065e-09 + (z * -1.1358536028641773e-11)))))))))))) - (r * t));
}

/* Implements: WXA-REQ-036
 * mirrors: wxavoid.spec.core.trig.sin_cos */
static void trig_sin_cos(double x, double *s, double *c)
{
    const double ax = (x < 0.0) ? -x : x;
    double sv = (double)NAN;
    double cv = (double)NAN;
    if (ax < TRIG_TINY) {
        sv = x;
        cv = 1.0;
    } else if (ax <= TRIG_SIN_COS_MAX) {
        uint32_t q = 0u;
        double r = ax;
        double t = 0.0;
        double ks;
        double kc;
        if (ax > TRIG_PIO4) {
            trig_reduce_quadrant(ax, &q, &r, &t);
        }
        trig_sin_cos_kernel(r, t, &ks, &kc);
        if (q == 0u) {
            sv = ks;
            cv = kc;
        } else if (q == 1u) {
            sv = kc;
            cv = -ks;
        } else if (q == 2u) {
            sv = -ks;
            cv = -kc;
        } else {
            sv = -kc;
            cv = ks;
        }
        if (x < 0.0) {
            sv = -sv;
        }
    } else {
        /* outside the domain, or NaN: NaN */
    }
    *s = sv;
    *c = cv;
}

/* Implements: WXA-REQ-036
 * mirrors: wxavoid.spec.core.trig.atan_kernel */
static double trig_atan_kernel(double v, double dv)
{
    const double z = v * v;
    return v + (((v * z) * (-0.3333333333333292 + (z * (0.19999999999873677 + (z * (-0.14285714272261849 + (z * (0.1111111039507981 + (z * (-0.09090886876003539 + (z * (0.076918722478179 + (z * (-0.06661034197253947 + (z * (0.05833324484247232 + (z * (-0.049759170715056734 + (z * (0.036510351197518186 + (z * -0.016265596062566966))))))))))))))))))))) + (dv * (1.0 - z)));
}

/* Implements: WXA-REQ-036
 * mirrors: wxavoid.spec.core.trig.atan2_tail */
static double trig_atan2_tail(double y, double x, double xt)
{
    /* index 4 i + j: interval i of u (offset m = 0, atan(1/2), pi/4), j = 2 (x < 0) + (|y| > |x|) */
    static const double off_hi[12] = {
        0.0,
        1.5707963267948966,
        3.141592653589793,
        1.5707963267948966,
        0.4636476090008061,
        1.1071487177940904,
        2.677945044588987,
        2.0344439357957027,
        0.7853981633974483,
        0.7853981633974483,
        2.356194490192345,
        2.356194490192345
    };
    static const double off_lo[12] = {
        0.0,
        6.123233995736766e-17,
        1.2246467991473532e-16,
        6.123233995736766e-17,
        2.2698777452961687e-17,
        9.40447137356638e-17,
        1.5527705369303147e-16,
        2.841996617907152e-17,
        3.061616997868383e-17,
        3.061616997868383e-17,
        9.184850993605148e-17,
        9.184850993605148e-17
    };
    const double ax = (x < 0.0) ? -x : x;
    const double ay = (y < 0.0) ? -y : y;
    double a = (double)NAN;
    if ((ax <= TRIG_ATAN2_MAX) && (ay <= TRIG_ATAN2_MAX)) {
        const uint32_t swap = (ay > ax) ? 1u : 0u;
        const double big = (swap != 0u) ? ay : ax;
        const double small = (swap != 0u) ? ax : ay;
        const double st = (swap != 0u) ? xt : 0.0;
        const double bt = (swap != 0u) ? 0.0 : xt;
        const uint32_t j = ((x < 0.0) ? 2u : 0u) + swap;
        uint32_t i = 0u;
        double k = small;                  /* a zero when small or big is 0 (both zero: 0) */
        uint32_t n;
        if ((big > 0.0) && (small > 0.0)) {
            const double u = small / big;
            double v;
            double dv;
            double d_hi;
            double d_lo;
            if (u < TRIG_ATAN_B1) {
                trig_quotient(small, st, big, bt, &v, &dv);
            } else if (u < TRIG_ATAN_B2) {
                i = 1u;
                trig_two_sum(2.0 * big, small, &d_hi, &d_lo);
                trig_quotient((2.0 * small) - big, (2.0 * st) - bt, d_hi, d_lo + ((2.0 * bt) + st), &v, &dv);
            } else {
                i = 2u;
                trig_two_sum(small, big, &d_hi, &d_lo);
                trig_quotient(small - big, st - bt, d_hi, d_lo + (st + bt), &v, &dv);
            }
            k = trig_atan_kernel(v, dv);
        }
        n = (4u * i) + j;
        if (n == 0u) {
            a = k;                         /* offset 0: k itself (its sign of zero kept) */
        } else if ((j == 0u) || (j == 3u)) {
            a = off_hi[n] + (off_lo[n] + k);
        } else {
            a = off_hi[n] + (off_lo[n] - k);
        }
        if (y < 0.0) {
            a = -a;
        }
    }
    return a;
}

/* Implements: WXA-REQ-036
 * mirrors: wxavoid.spec.core.trig.atan2 */
static double trig_atan2(double y, double x)
{
    return trig_atan2_tail(y, x, 0.0);
}

/* Implements: WXA-REQ-036
 * mirrors: wxavoid.spec.core.trig.asin */
static double trig_asin(double a)
{
    double r = (double)NAN;
    if ((a >= -1.0) && (a <= 1.0)) {
        const double aa = (a < 0.0) ? -a : a;
        double q_hi;
        double q_lo;
        double x;
        double xt = 0.0;
        if (aa >= 0.5) {
            const double d = 1.0 - aa;
            double s_hi;
            double s_lo;
            trig_two_sum(1.0, aa, &s_hi, &s_lo);
            trig_two_prod(d, s_hi, &q_hi, &q_lo);
            q_lo = q_lo + (d * s_lo);
        } else {
            double p;
            double pe;
            double e;
            trig_two_prod(aa, aa, &p, &pe);
            trig_two_sum(1.0, -p, &q_hi, &e);
            q_lo = e - pe;
        }
        x = sqrt(q_hi);
        if (x > 0.0) {
            double x_hi;
            double x_lo;
            trig_two_prod(x, x, &x_hi, &x_lo);
            xt = (((q_hi - x_hi) - x_lo) + q_lo) / (2.0 * x);
        }
        r = trig_atan2_tail(a, x, xt);
    }
    return r;
}

/* ---- Orientation, its sign exact (mirrors spec/core/orient.py, WXA-REQ-037) ----
 * The sign of (bx - ax)(cy - ay) - (by - ay)(cx - ax): a filter (the plain determinant against its
 * forward error bound, derived in the Python module's docstring), else the exact stage (the six
 * products by Dekker's two_prod, summed exactly by grow-expansion, trig_two_sum / trig_two_prod
 * written once). Exact for every finite input with |coordinates| <= 2^32, subnormals included. */

#define ORIENT_FILTER_REL 5.551115123125783e-16   /* 5 * 2^-53 */
#define ORIENT_FILTER_ABS 2e-323   /* 2^-1072 */
#define ORIENT_LIFT_BELOW 1.0010415475915505e-146   /* 2^-485 */
#define ORIENT_LIFT 4.4989137945431964e+161   /* 2^537 */
#define ORIENT_SPLIT 6.879105134148699e-136   /* 2^-449 */
#define ORIENT_TERMS 12u   /* terms of an expansion of the exact stage (EH: twice) */

/* Implements: WXA-REQ-037
 * mirrors: wxavoid.spec.core.orient.magnitude */
static double orient_magnitude(double v)
{
    return (v < 0.0) ? -v : v;
}

/* Implements: WXA-REQ-037
 * mirrors: wxavoid.spec.core.orient.lift */
static double orient_lift(double v, uint32_t *lifted)
{
    double out = v;
    *lifted = 0u;
    if ((v > -ORIENT_LIFT_BELOW) && (v < ORIENT_LIFT_BELOW)) {
        out = v * ORIENT_LIFT;        /* exact: a power of two, |out| < 2^52 */
        *lifted = 1u;
    }
    return out;
}

/* Implements: WXA-REQ-037
 * mirrors: wxavoid.spec.core.orient.grow */
static uint32_t orient_grow(double *e, uint32_t n, double b, uint32_t size)
{
    double q = b;
    uint32_t i;
    const uint32_t m = cap(n, size - 1u);        /* n < size: every caller; the cap never bites */
    for (i = 0u; i < m; i++) {
        double s;
        double h;
        trig_two_sum(q, e[i], &s, &h);
        e[i] = h;
        q = s;
    }
    e[m] = q;
    return m + 1u;
}

/* Implements: WXA-REQ-037
 * mirrors: wxavoid.spec.core.orient.compress */
static uint32_t orient_compress(const double *e, uint32_t n, double *h)
{
    double g[ORIENT_TERMS] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    const uint32_t m = cap(n, ORIENT_TERMS);     /* 1 <= n <= ORIENT_TERMS: the caller's */
    uint32_t bottom = m - 1u;
    uint32_t top = 0u;
    double q = e[bottom];
    uint32_t j;
    for (j = 1u; j < m; j++) {                   /* the components m-2 .. 0, top down */
        double s;
        double t;
        trig_two_sum(q, e[(m - 1u) - j], &s, &t);
        if (t != 0.0) {
            g[cap(bottom, ORIENT_TERMS - 1u)] = s;    /* bottom >= m - j >= 1 here: the cap never bites */
            bottom--;
            q = t;
        } else {
            q = s;
        }
    }
    g[cap(bottom, ORIENT_TERMS - 1u)] = q;       /* bottom <= m - 1 (never below 0: one step per j) */
    for (j = bottom + 1u; j < m; j++) {          /* back up, each tail kept (zeros too) */
        double s;
        double t;
        trig_two_sum(g[j], q, &s, &t);
        h[cap(top, ORIENT_TERMS - 1u)] = t;      /* top = j - bottom - 1 < m - 1: the cap never bites */
        top++;
        q = s;
    }
    h[cap(top, ORIENT_TERMS - 1u)] = q;          /* top = m - bottom - 1 <= m - 1: the cap never bites */
    return top + 1u;
}

/* Implements: WXA-REQ-037
 * mirrors: wxavoid.spec.core.orient.expansion_sign */
static int32_t orient_expansion_sign(const double *e, uint32_t n)
{
    int32_t s = 0;
    uint32_t i;
    for (i = 0u; i < cap(n, 2u * ORIENT_TERMS); i++) {
        if (e[i] > 0.0) {
            s = 1;
        } else if (e[i] < 0.0) {
            s = -1;
        } else {
            /* zero: the sign so far stands */
        }
    }
    return s;
}

/* Implements: WXA-REQ-037
 * mirrors: wxavoid.spec.core.orient.orient_exact */
static int32_t orient_exact(double ax, double ay, double bx, double by, double cx, double cy)
{
    const double xs[6] = { ax, ax, bx, bx, cx, cx };
    const double ys[6] = { by, -cy, cy, -ay, ay, -by };
    double e0[ORIENT_TERMS] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    double eh[2u * ORIENT_TERMS] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    double h[ORIENT_TERMS] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
    uint32_t n0 = 0u;
    uint32_t nh = 0u;
    uint32_t m;
    uint32_t k;
    uint32_t i;
    uint32_t big = 0u;
    int32_t s;
    for (k = 0u; k < 6u; k++) {
        uint32_t kx;
        uint32_t ky;
        double p;
        double err;
        const double x = orient_lift(xs[k], &kx);
        const double y = orient_lift(ys[k], &ky);
        trig_two_prod(x, y, &p, &err);
        {
            const double w0 = ((kx + ky) == 0u) ? 1.0 : 0.0;                 /* the weight in E0: 1 or 0 */
            const double wh = ((kx + ky) == 0u) ? 0.0 : (((kx + ky) == 1u) ? ORIENT_LIFT : 1.0);   /* in EH */
            n0 = orient_grow(e0, n0, p * w0, ORIENT_TERMS);
            n0 = orient_grow(e0, n0, err * w0, ORIENT_TERMS);
            nh = orient_grow(eh, nh, p * wh, 2u * ORIENT_TERMS);
            nh = orient_grow(eh, nh, err * wh, 2u * ORIENT_TERMS);
        }
    }
    m = orient_compress(e0, n0, h);
    /* (ACSL) unrolled by the Eva analysis: each grow into EH bounded on its own, not widened over the loop */
    /*@ loop unroll ORIENT_TERMS; */
    for (i = 0u; i < cap(m, ORIENT_TERMS); i++) {
        if ((h[i] > -ORIENT_SPLIT) && (h[i] < ORIENT_SPLIT)) {
            nh = orient_grow(eh, nh, (h[i] * ORIENT_LIFT) * ORIENT_LIFT, 2u * ORIENT_TERMS);   /* below 2^625: exact */
        } else {
            big = 1u;                            /* then the top, the largest, is >= ORIENT_SPLIT too */
        }
    }
    if (big != 0u) {
        s = orient_expansion_sign(h, m);         /* |V0| > 2^-450 > |VH| */
    } else {
        s = orient_expansion_sign(eh, nh);       /* all of E0 in EH: the sign of 2^1074 D */
    }
    return s;
}

/* Implements: WXA-REQ-037, WXA-REQ-006, WXA-REQ-015
 * mirrors: wxavoid.spec.core.orient.orient */
static int32_t orient(double ax, double ay, double bx, double by, double cx, double cy)
{
    const double t1 = (bx - ax) * (cy - ay);
    const double t2 = (by - ay) * (cx - ax);
    const double d = t1 - t2;
    const double bound = (ORIENT_FILTER_REL * (orient_magnitude(t1) + orient_magnitude(t2))) + ORIENT_FILTER_ABS;
    int32_t s;
    if (d > bound) {
        s = 1;
    } else if (d < -bound) {
        s = -1;
    } else {
        s = orient_exact(ax, ay, bx, by, cx, cy);
    }
    return s;
}

/* ---- Projection and leg frame (mirrors spec/core/frame.py) ---- */

/* Implements: WXA-REQ-008, WXA-REQ-036
 * mirrors: wxavoid.spec.core.frame.Aeqd.forward */
static void aeqd_forward(const frames_t *fr, double lon_deg, double lat_deg, double *x, double *y)
{
    const double phi = lat_deg * WXA_DEG2RAD;
    const double dlam = (lon_deg * WXA_DEG2RAD) - fr->lon0;
    double sp;
    double cp;
    double sin_dlam;
    double cos_dlam;
    double e;
    double n;
    double cosc;
    double s;
    trig_sin_cos(phi, &sp, &cp);
    trig_sin_cos(dlam, &sin_dlam, &cos_dlam);
    e = cp * sin_dlam;
    n = (fr->cos_lat0 * sp) - ((fr->sin_lat0 * cp) * cos_dlam);
    cosc = (fr->sin_lat0 * sp) + ((fr->cos_lat0 * cp) * cos_dlam);
    s = sqrt((e * e) + (n * n));
    if (s == 0.0) {
        *x = 0.0;                 /* only the centre: for |lat| <= 90 no other point gives s == 0 exactly */
        *y = 0.0;
    } else {
        const double k = (trig_atan2(s, cosc) / s) * fr->radius;
        *x = k * e;
        *y = k * n;
    }
}

/* Implements: WXA-REQ-008, WXA-REQ-036
 * mirrors: wxavoid.spec.core.frame.Aeqd.inverse */
static void aeqd_inverse(const frames_t *fr, double x, double y, wxa_point_t *out)
{
    const double rho = sqrt((x * x) + (y * y));
    if (rho == 0.0) {
        out->x = fr->lon0 * WXA_RAD2DEG;
        out->y = trig_atan2(fr->sin_lat0, fr->cos_lat0) * WXA_RAD2DEG;
    } else {
        const double c = rho / fr->radius;
        double sc;
        double cc;
        double arg;
        double lon;
        trig_sin_cos(c, &sc, &cc);
        arg = (cc * fr->sin_lat0) + (((y * sc) * fr->cos_lat0) / rho);
        if (arg > 1.0) {
            arg = 1.0;
        }
        if (arg < -1.0) {
            arg = -1.0;
        }
        lon = (fr->lon0 + trig_atan2(x * sc, ((rho * fr->cos_lat0) * cc) - ((y * fr->sin_lat0) * sc))) * WXA_RAD2DEG;
        if (lon > 180.0) {
            lon = lon - 360.0;
        } else if (lon < -180.0) {
            lon = lon + 360.0;
        } else {
            /* in range */
        }
        out->x = lon;
        out->y = trig_asin(arg) * WXA_RAD2DEG;
    }
}

/* Implements: WXA-REQ-008, WXA-REQ-009 */
static void to_local(const frames_t *fr, double px, double py, double *x, double *y)
{
    if (fr->geo != 0u) {
        aeqd_forward(fr, px, py, x, y);
    } else {
        *x = px;
        *y = py;
    }
}

/* Implements: WXA-REQ-009
 * mirrors: wxavoid.spec.core.frame.LegFrame.to_leg */
static void to_leg(const frames_t *fr, double px, double py, double *x, double *y)
{
    double lx;
    double ly;
    double rx;
    double ry;
    to_local(fr, px, py, &lx, &ly);
    rx = lx - fr->sx;
    ry = ly - fr->sy;
    *x = (rx * fr->uy) - (ry * fr->ux);
    *y = (rx * fr->ux) + (ry * fr->uy);
}

/* Implements: WXA-REQ-008, WXA-REQ-009, WXA-REQ-022
 * mirrors: wxavoid.spec.core.frame.LegFrame.from_leg, wxavoid.spec.core.problem.Problem.to_scenario_frame */
static void from_leg(const frames_t *fr, double x, double y, wxa_point_t *out)
{
    const double px = (fr->sx + (x * fr->uy)) + (y * fr->ux);
    const double py = (fr->sy - (x * fr->ux)) + (y * fr->uy);
    if (fr->geo != 0u) {
        aeqd_inverse(fr, px, py, out);
    } else {
        out->x = px;
        out->y = py;
    }
}

/* Implements: WXA-REQ-008, WXA-REQ-036
 * mirrors: wxavoid.spec.core.frame.Aeqd.at_midpoint */
static void aeqd_at_midpoint(const wxa_point_t *source, const wxa_point_t *target, frames_t *fr)
{
    const double lam1 = source->x * WXA_DEG2RAD;
    const double phi1 = source->y * WXA_DEG2RAD;
    const double lam2 = target->x * WXA_DEG2RAD;
    const double phi2 = target->y * WXA_DEG2RAD;
    double s1;
    double c1;
    double sl1;
    double cl1;
    double s2;
    double c2;
    double sl2;
    double cl2;
    double mx;
    double my;
    double mz;
    double lat0;
    trig_sin_cos(phi1, &s1, &c1);
    trig_sin_cos(lam1, &sl1, &cl1);
    trig_sin_cos(phi2, &s2, &c2);
    trig_sin_cos(lam2, &sl2, &cl2);
    mx = (c1 * cl1) + (c2 * cl2);
    my = (c1 * sl1) + (c2 * sl2);
    mz = s1 + s2;
    lat0 = trig_atan2(mz, sqrt((mx * mx) + (my * my)));
    fr->geo = 1u;
    fr->radius = WXA_EARTH_RADIUS_M;
    fr->lon0 = trig_atan2(my, mx);
    trig_sin_cos(lat0, &fr->sin_lat0, &fr->cos_lat0);
}

/* Implements: WXA-REQ-008, WXA-REQ-009
 * mirrors: wxavoid.spec.core.problem.frames_init, wxavoid.spec.core.frame.LegFrame.between */
static void frames_init(const wxa_problem_t *pb, frames_t *fr)
{
    double sx;
    double sy;
    double tx;
    double ty;
    double dx;
    double dy;
    fr->geo = (pb->frame == WXA_FRAME_GEO) ? 1u : 0u;
    fr->radius = WXA_EARTH_RADIUS_M;
    fr->lon0 = 0.0;
    fr->sin_lat0 = 0.0;
    fr->cos_lat0 = 1.0;
    if (fr->geo != 0u) {
        aeqd_at_midpoint(&pb->source, &pb->target, fr);
    }
    fr->sx = 0.0;
    fr->sy = 0.0;
    fr->ux = 0.0;
    fr->uy = 1.0;
    to_local(fr, pb->source.x, pb->source.y, &sx, &sy);
    to_local(fr, pb->target.x, pb->target.y, &tx, &ty);
    fr->sx = sx;
    fr->sy = sy;
    dx = tx - sx;
    dy = ty - sy;
    fr->length = sqrt((dx * dx) + (dy * dy));
    if (fr->length != 0.0) {
        fr->ux = dx / fr->length;
        fr->uy = dy / fr->length;
    }
}

/* ---- Grid side, node coordinates, active node, previous waypoint (mirrors spec/core/problem.py) ---- */

/* Implements: WXA-REQ-010
 * mirrors: wxavoid.spec.core.problem.grid_side */
static wxa_status_t grid_side(double length, double d_corr, uint32_t *n)
{
    wxa_status_t st = WXA_OK;
    const double q = ceil(length / d_corr);
    const uint32_t q_max = WXA_MAX_GRID_SIDE - 1u;
    if (q > (double)q_max) {
        st = WXA_E_LEG_TOO_LONG;
    } else {
        uint32_t m = (uint32_t)q + 1u;
        if (m < 3u) {
            m = 3u;
        }
        if ((m % 2u) == 0u) {
            m = m + 1u;                 /* m even <= max - 1 (max is odd): stays <= max */
        }
        *n = m;
    }
    return st;
}

/* Implements: WXA-REQ-012, WXA-REQ-014
 * mirrors: wxavoid.spec.core.problem.Problem.node_xy */
static double node_x(const search_t *s, uint32_t row)
{
    const int32_t off = (int32_t)row - (int32_t)s->mid;
    return (double)off * s->d;
}

/* Implements: WXA-REQ-012
 * mirrors: wxavoid.spec.core.problem.Problem.node_xy */
static double node_y(const search_t *s, uint32_t col)
{
    return (double)col * s->d;
}

/* Implements: WXA-REQ-011, WXA-REQ-032
 * mirrors: wxavoid.spec.core.problem.match_active */
static wxa_status_t match_active(const wxa_problem_t *pb, const frames_t *fr, search_t *s, wxa_result_t *res)
{
    wxa_status_t st = WXA_OK;
    s->col0 = 0u;
    s->row0 = s->mid;
    if (pb->has_active != 0u) {
        double ax;
        double ay;
        double fc;
        double frw;
        const double hi = (double)s->n - 0.5;
        to_leg(fr, pb->active.x, pb->active.y, &ax, &ay);
        fc = ay / s->d;
        frw = (ax / s->d) + (double)s->mid;
        if (!((fc >= -0.5) && (fc < hi) && (frw >= -0.5) && (frw < hi))) {
            st = WXA_E_ACTIVE_OFF_GRID;
            locate(res, WXA_FIELD_ACTIVE, 0.0, -0.5, hi);       /* node units */
        } else {
            const double col_f = floor(fc + 0.5);     /* in [0, n]: range checked above */
            const double row_f = floor(frw + 0.5);
            const uint32_t col = (uint32_t)col_f;    /* <= n - 1: fc + 0.5 < n, and the sum cannot round up to n */
            const uint32_t row = (uint32_t)row_f;
            double ex;
            double ey;
            int32_t dr;
            ex = ax - node_x(s, row);
            ey = ay - node_y(s, col);
            dr = (int32_t)row - (int32_t)s->mid;
            if (dr < 0) {
                dr = -dr;
            }
            if (((ex * ex) + (ey * ey)) > (WXA_ACTIVE_TOL_M * WXA_ACTIVE_TOL_M)) {
                st = WXA_E_ACTIVE_OFF_GRID;
                locate(res, WXA_FIELD_ACTIVE, 0.0, 0.0, WXA_ACTIVE_TOL_M);
            } else if (dr > ((int32_t)s->n - 1 - (int32_t)col)) {
                const int32_t reach = (int32_t)s->n - 1 - (int32_t)col;
                st = WXA_E_ACTIVE_UNREACHABLE;
                locate(res, WXA_FIELD_ACTIVE, (double)dr, 0.0, (double)reach);
            } else {
                s->col0 = col;
                s->row0 = row;
            }
        }
    }
    return st;
}

/* Implements: WXA-REQ-013, WXA-REQ-017, WXA-REQ-024, WXA-REQ-032
 * mirrors: wxavoid.spec.core.problem.prepare_previous */
static wxa_status_t prepare_previous(const wxa_problem_t *pb, const frames_t *fr, search_t *s, wxa_result_t *res)
{
    wxa_status_t st = WXA_OK;
    const uint32_t rule = pb->params.radar_rule;
    if (rule == WXA_RADAR_ON) {
        s->radar = 1u;
    } else if ((rule == WXA_RADAR_AUTO) && (pb->has_previous != 0u)) {
        s->radar = 1u;
    } else {
        s->radar = 0u;
    }
    s->has_vh = 0u;
    s->vhx = 0.0;
    s->vhy = 0.0;
    s->vh_len = 1.0;
    s->qx = 0.0;
    s->qy = 0.0;
    if ((s->radar != 0u) && (pb->has_previous == 0u)) {
        st = WXA_E_PREVIOUS_INVALID;
        locate(res, WXA_FIELD_RADAR_RULE, (double)rule, 0.0, 0.0);
    } else if (pb->has_previous != 0u) {
        double px;
        double py;
        double len2;
        to_leg(fr, pb->previous.x, pb->previous.y, &px, &py);
        s->vhx = node_x(s, s->row0) - px;
        s->vhy = node_y(s, s->col0) - py;
        len2 = (s->vhx * s->vhx) + (s->vhy * s->vhy);
        if (len2 <= (WXA_ACTIVE_TOL_M * WXA_ACTIVE_TOL_M)) {
            st = WXA_E_PREVIOUS_INVALID;    /* no usable heading; also keeps |vh|^2 from underflowing */
            locate(res, WXA_FIELD_PREVIOUS, 0.0, WXA_ACTIVE_TOL_M, 0.0);
        } else {
            const double sc = 1.0 + pb->params.epsilon;
            s->has_vh = 1u;
            s->vh_len = sqrt(len2);   /* m, > active_tol_m: the twist of the first move divides by it */
            s->qx = px + (sc * s->vhx);
            s->qy = py + (sc * s->vhy);
        }
    } else {
        /* no previous waypoint: first move has no twist */
    }
    return st;
}

/* ---- Cells: shapes, obstacle tests, per-column index (mirrors spec/core/cells.py; prepare_cells: spec/core/problem.py, weather_on_move: spec/core/astar.py) ---- */

/* Implements: WXA-REQ-006
 * mirrors: wxavoid.spec.core.cells._dx_sign_changes */
static uint32_t dx_sign_changes(const double *xs, uint32_t n)
{
    uint32_t changes = 0u;
    uint32_t have = 0u;
    uint32_t first = 0u;
    uint32_t prev = 0u;
    uint32_t i;
    const uint32_t m = cap(n, WXA_MAX_VERTICES);      /* n validated <= max: never bites */
    for (i = 0u; i < m; i++) {
        const uint32_t j = ((i + 1u) < m) ? (i + 1u) : 0u;
        const double dx = xs[j] - xs[i];
        if (dx != 0.0) {
            const uint32_t sgn = (dx > 0.0) ? 1u : 0u;
            if (have == 0u) {
                first = sgn;
                have = 1u;
            } else if (sgn != prev) {
                changes++;
            } else {
                /* same sign */
            }
            prev = sgn;
        }
    }
    if (prev != first) {
        changes++;                /* closes the cycle; with no non-zero step both stay 0 */
    }
    return changes;
}

/* Implements: WXA-REQ-006
 * mirrors: wxavoid.spec.core.cells.ring_shape */
static wxa_status_t ring_shape(const double *xs, const double *ys, uint32_t n)
{
    wxa_status_t st = WXA_OK;
    uint32_t left = 0u;
    uint32_t right = 0u;
    uint32_t i;
    const uint32_t m = cap(n, WXA_MAX_VERTICES);      /* n validated <= max: never bites */
    if (m < 3u) {
        st = WXA_E_CELL_DEGENERATE;
    }
    for (i = 0u; (i < m) && (st == WXA_OK); i++) {
        const uint32_t j = ((i + 1u) < m) ? (i + 1u) : 0u;
        const uint32_t k = ((j + 1u) < m) ? (j + 1u) : 0u;
        const double ex = xs[j] - xs[i];
        const double ey = ys[j] - ys[i];
        const double fx = xs[k] - xs[j];
        const double fy = ys[k] - ys[j];
        const double cross = (ex * fy) - (ey * fx);
        if ((ex == 0.0) && (ey == 0.0)) {
            st = WXA_E_CELL_DEGENERATE;
        } else if (cross > 0.0) {
            left = 1u;
        } else if (cross < 0.0) {
            right = 1u;
        } else if (((ex * fx) + (ey * fy)) < 0.0) {
            st = WXA_E_CELL_DEGENERATE;
        } else {
            /* collinear, same direction: harmless */
        }
    }
    if (st == WXA_OK) {
        /* no turn at all is impossible here: a closed ring without a turn doubles back (a spike, above) */
        if ((left != 0u) && (right != 0u)) {
            st = WXA_E_CELL_NONCONVEX;
        } else if (dx_sign_changes(xs, m) != 2u) {
            st = WXA_E_CELL_NONCONVEX;
        } else {
            st = WXA_OK;
        }
    }
    if (st == WXA_OK) {
        double twice = 0.0;
        for (i = 0u; i < m; i++) {          /* m >= 3 here */
            const uint32_t j = ((i + 1u) < m) ? (i + 1u) : 0u;
            const uint32_t a = cap((right != 0u) ? ((m - 1u) - i) : i, WXA_MAX_VERTICES - 1u);   /* counter-clockwise */
            const uint32_t b = cap((right != 0u) ? ((m - 1u) - j) : j, WXA_MAX_VERTICES - 1u);
            twice = twice + ((xs[a] * ys[b]) - (xs[b] * ys[a]));
        }
        if (!((0.5 * twice) > 0.0)) {
            st = WXA_E_CELL_DEGENERATE;
        }
    }
    return st;
}

/* Implements: WXA-REQ-006, WXA-REQ-025, WXA-REQ-037
 * mirrors: wxavoid.spec.core.cells.hull_push */
static uint32_t hull_push(double *hx, double *hy, uint32_t k, uint32_t floor_k, double px, double py)
{
    uint32_t top = k;
    /* the points above the floor, which may be popped: top = k - step >= floor_k >= 2 in the loop, so
       hx[top - 2] exists; the chain holds fewer than 2 WXA_MAX_VERTICES points (fixed bound) */
    const uint32_t poppable = cap((k >= floor_k) ? ((k - floor_k) + 1u) : 0u, 2u * WXA_MAX_VERTICES);
    uint32_t step;
    uint32_t popping = 1u;
    uint32_t at;
    for (step = 0u; (step < poppable) && (popping != 0u); step++) {
        const uint32_t a = cap(top - 2u, (2u * WXA_MAX_VERTICES) - 2u);   /* top - 2: the cap never bites */
        if (orient(hx[a], hy[a], hx[a + 1u], hy[a + 1u], px, py) <= 0) {
            top--;
        } else {
            popping = 0u;
        }
    }
    at = cap(top, (2u * WXA_MAX_VERTICES) - 1u);     /* never bites (above) */
    hx[at] = px;
    hy[at] = py;
    return top + 1u;
}

/* Implements: WXA-REQ-006, WXA-REQ-025
 * mirrors: wxavoid.spec.core.cells.convex_hull */
static uint32_t convex_hull(double *xs, double *ys, uint32_t n, double *hx, double *hy)
{
    uint32_t i;
    uint32_t k = 0u;
    uint32_t t;
    const uint32_t m = cap(n, WXA_MAX_VERTICES);   /* n >= 3 (ring_shape) */
    for (i = 1u; i < m; i++) {    /* insertion sort by (x, y): ties keep their order */
        uint32_t j = i;
        uint32_t step;
        uint32_t moving = 1u;
        for (step = 0u; (step < i) && (moving != 0u); step++) {
            if ((xs[j - 1u] > xs[j]) || ((xs[j - 1u] == xs[j]) && (ys[j - 1u] > ys[j]))) {
                const double tx = xs[j];
                const double ty = ys[j];
                xs[j] = xs[j - 1u];
                ys[j] = ys[j - 1u];
                xs[j - 1u] = tx;
                ys[j - 1u] = ty;
                j--;
            } else {
                moving = 0u;
            }
        }
    }
    k = hull_push(hx, hy, k, 2u, xs[0], ys[0]);      /* the chain is never empty: k >= 1, t >= 2 */
    for (i = 1u; i < m; i++) {    /* lower chain: at most m pushes */
        k = hull_push(hx, hy, k, 2u, xs[i], ys[i]);
    }
    t = k + 1u;
    for (i = m; i > 1u; i--) {    /* upper chain, points m-2 .. 0: at most m - 1 more pushes */
        k = hull_push(hx, hy, k, t, xs[i - 2u], ys[i - 2u]);
    }
    return k - 1u;                /* the last point is the first again */
}

/* Implements: WXA-REQ-005, WXA-REQ-006
 * mirrors: wxavoid.spec.core.cells.hull_cell */
static wxa_status_t hull_cell(double *xs, double *ys, uint32_t n, wxa_workspace_t *ws, wxa_pcell_t *out)
{
    wxa_status_t st = WXA_OK;
    const uint32_t m = cap(convex_hull(xs, ys, n, ws->hull_x, ws->hull_y), WXA_MAX_VERTICES);
    if (m < 3u) {
        st = WXA_E_CELL_DEGENERATE;
    }
    if (st == WXA_OK) {
        double twice = 0.0;
        uint32_t i;
        out->n_vertices = m;
        for (i = 0u; i < m; i++) {
            out->x[i] = ws->hull_x[i];
            out->y[i] = ws->hull_y[i];
        }
        out->xmin = out->x[0];    /* the hull starts at the first point in (x, y) order: the least x */
        out->xmax = out->x[0];
        out->ymin = out->y[0];
        out->ymax = out->y[0];
        for (i = 0u; i < m; i++) {
            const uint32_t j = ((i + 1u) < m) ? (i + 1u) : 0u;
            twice = twice + ((out->x[i] * out->y[j]) - (out->x[j] * out->y[i]));
            if (out->x[i] > out->xmax) {
                out->xmax = out->x[i];
            }
            if (out->y[i] < out->ymin) {
                out->ymin = out->y[i];
            }
            if (out->y[i] > out->ymax) {
                out->ymax = out->y[i];
            }
        }
        out->area_m2 = 0.5 * twice;
        if (!(out->area_m2 > 0.0)) {
            st = WXA_E_CELL_DEGENERATE;
        }
    }
    return st;
}

/* Implements: WXA-REQ-005, WXA-REQ-006
 * mirrors: wxavoid.spec.core.cells.make_cell */
static wxa_status_t make_cell(const double *xs, const double *ys, uint32_t n, const frames_t *fr,
                              wxa_workspace_t *ws, wxa_pcell_t *out)
{
    wxa_status_t st = ring_shape(xs, ys, n);      /* in the frame the cell was given in */
    if (st == WXA_OK) {
        uint32_t i;
        for (i = 0u; (i < cap(n, WXA_MAX_VERTICES)); i++) {
            to_leg(fr, xs[i], ys[i], &ws->cell_x[i], &ws->cell_y[i]);
        }
        st = hull_cell(ws->cell_x, ws->cell_y, n, ws, out);
    }
    return st;
}

/* Implements: WXA-REQ-005, WXA-REQ-006, WXA-REQ-026
 * mirrors: wxavoid.spec.core.problem.prepare_cells */
static wxa_status_t prepare_cells(const wxa_problem_t *pb, const frames_t *fr, wxa_workspace_t *ws, wxa_result_t *res)
{
    wxa_status_t st = WXA_OK;
    uint32_t k;
    uint32_t c;
    ws->n_forecasts = pb->n_forecasts;
    /* (ACSL) unrolled by the Eva analysis: one precise cell per iteration, not a merged cell pointer */
    /*@ loop unroll WXA_MAX_FORECASTS; */
    for (k = 0u; (k < cap(pb->n_forecasts, WXA_MAX_FORECASTS)) && (st == WXA_OK); k++) {
        const wxa_weather_t *w = &pb->forecasts[k];
        ws->n_cells[k] = w->n_cells;
        /*@ loop unroll WXA_MAX_CELLS; */
        for (c = 0u; (c < cap(w->n_cells, WXA_MAX_CELLS)) && (st == WXA_OK); c++) {
            const wxa_cell_t *cp = &w->cells[c];
            uint32_t nv = cap(cp->n_vertices, WXA_MAX_VERTICES);     /* validated; capped at the point of use */
            if ((nv >= 2u) && (cp->x[0] == cp->x[nv - 1u]) && (cp->y[0] == cp->y[nv - 1u])) {
                nv = nv - 1u;
            }
            st = make_cell(cp->x, cp->y, nv, fr, ws, &ws->cells[k][c]);
            if (st != WXA_OK) {
                res->err_forecast = k;
                res->err_cell = c;
            }
        }
    }
    return st;
}

/* Implements: WXA-REQ-015, WXA-REQ-037
 * mirrors: wxavoid.spec.core.cells.point_in_cell */
static uint32_t point_in_cell(double px, double py, const wxa_pcell_t *c)
{
    uint32_t inside = 1u;
    uint32_t i;
    if ((px < c->xmin) || (px > c->xmax) || (py > c->ymax)) {
        inside = 0u;              /* py >= ymin: index_cells lists only such cells */
    }
    for (i = 0u; (i < cap(c->n_vertices, WXA_MAX_VERTICES)) && (inside != 0u); i++) {
        const uint32_t j = ((i + 1u) < c->n_vertices) ? (i + 1u) : 0u;
        if (orient(c->x[i], c->y[i], c->x[j], c->y[j], px, py) < 0) {
            inside = 0u;
        }
    }
    return inside;
}

/* Implements: WXA-REQ-015, WXA-REQ-037
 * mirrors: wxavoid.spec.core.cells.segment_touches_cell */
static uint32_t segment_touches_cell(double ax, double ay, double bx, double by, const wxa_pcell_t *c)
{
    uint32_t touch = 1u;
    uint32_t left = 0u;
    uint32_t right = 0u;
    uint32_t i;
    const double xlo = (ax < bx) ? ax : bx;
    const double xhi = (ax < bx) ? bx : ax;
    if ((xhi < c->xmin) || (xlo > c->xmax)) {
        touch = 0u;               /* the y-extent test is done exactly by index_cells */
    }
    for (i = 0u; (i < cap(c->n_vertices, WXA_MAX_VERTICES)) && (touch != 0u); i++) {
        const uint32_t j = ((i + 1u) < c->n_vertices) ? (i + 1u) : 0u;
        if ((orient(c->x[i], c->y[i], c->x[j], c->y[j], ax, ay) < 0) &&
            (orient(c->x[i], c->y[i], c->x[j], c->y[j], bx, by) < 0)) {
            touch = 0u;
        }
    }
    for (i = 0u; (i < cap(c->n_vertices, WXA_MAX_VERTICES)) && (touch != 0u); i++) {
        const int32_t o = orient(ax, ay, bx, by, c->x[i], c->y[i]);
        if (o >= 0) {
            left = 1u;
        }
        if (o <= 0) {
            right = 1u;
        }
    }
    if ((left == 0u) || (right == 0u)) {
        touch = 0u;
    }
    return touch;
}

/* Implements: WXA-REQ-015, WXA-REQ-016, WXA-REQ-018
 * mirrors: wxavoid.spec.core.astar.weather_on_move, wxavoid.spec.core.astar.weather_between, wxavoid.spec.core.astar.weather_set */
static uint32_t weather_on_move(const search_t *s, const wxa_workspace_t *ws, uint32_t col, uint32_t row, uint32_t brow)
{
    uint32_t hit = 0u;
    /* set min(k, F) of the F sets, k = columns ahead of the active node (>= 1);
     * each index capped at its array (visible to the analyser; never bites) */
    const uint32_t k = cap(cap((col + 1u) - s->col0, ws->n_forecasts) - 1u, WXA_MAX_FORECASTS - 1u);
    const uint32_t band = cap(col, WXA_MAX_GRID_SIDE - 2u);
    const double ax = node_x(s, row);
    const double ay = node_y(s, col);
    const double bx = node_x(s, brow);
    const double by = node_y(s, col + 1u);
    uint32_t c;
    for (c = 0u; (c < cap(ws->n_cand[k][band], WXA_MAX_CELLS)) && (hit == 0u); c++) {
        const wxa_pcell_t *cp = &ws->cells[k][cap(ws->cand[k][band][c], WXA_MAX_CELLS - 1u)];   /* area filter applied by index_cells */
        if (s->params->obstacle_test == WXA_OBST_NODE) {
            hit = point_in_cell(bx, by, cp);
        } else {
            hit = segment_touches_cell(ax, ay, bx, by, cp);
        }
    }
    return hit;
}

/* Index only: for the moves from column c to c+1, list the cells of each set
 * whose y-range meets [y(c), y(c+1)] and whose area passes the filter. Both
 * obstacle tests reject every other cp by their bounding-box test already,
 * so the index changes no result, only the work. */
/* Implements: WXA-REQ-015, WXA-REQ-016, WXA-REQ-018 */
static void index_cells(const search_t *s, wxa_workspace_t *ws)
{
    /* the loop bounds in locals: the stores into ws below cannot change them; the set count capped in
     * line, so that an analyser that does not follow cap() here still sees k < MAX_FORECASTS */
    const uint32_t n_sets = (ws->n_forecasts < WXA_MAX_FORECASTS) ? ws->n_forecasts : WXA_MAX_FORECASTS;
    const uint32_t n = cap(s->n, WXA_MAX_GRID_SIDE);
    uint32_t k;
    uint32_t col;
    uint32_t c;
    for (k = 0u; k < n_sets; k++) {
        const uint32_t n_cells = cap(ws->n_cells[k], WXA_MAX_CELLS);
        for (col = 0u; (col + 1u) < n; col++) {
            const double y0 = node_y(s, col);
            const double y1 = node_y(s, col + 1u);
            uint16_t m = 0u;
            for (c = 0u; c < n_cells; c++) {
                const wxa_pcell_t *cp = &ws->cells[k][c];
                if ((!(cp->area_m2 < s->params->a_wmin_m2)) && (!(y1 < cp->ymin)) && (!(y0 > cp->ymax))) {
                    ws->cand[k][col][cap(m, WXA_MAX_CELLS - 1u)] = (uint16_t)c;   /* m <= c: never bites */
                    m++;
                }
            }
            ws->n_cand[k][col] = m;
        }
    }
}

/* ---- Costs and moves, shared by both searches (mirrors spec/core/astar.py) ---- */

/* Implements: WXA-REQ-017
 * mirrors: wxavoid.spec.core.astar.in_radar_shadow */
static uint32_t in_radar_shadow(const search_t *s, double x, double y)
{
    uint32_t shadow = 0u;
    if (s->radar != 0u) {         /* radar on implies a previous waypoint (prepare_previous) */
        shadow = ((((x - s->qx) * s->vhx) + ((y - s->qy) * s->vhy)) < 0.0) ? 1u : 0u;
    }
    return shadow;
}

/* Implements: WXA-REQ-013
 * mirrors: wxavoid.spec.core.astar.first_move_twist, wxavoid.spec.core.astar.twist */
static double twist_cost(const search_t *s, uint32_t heading, int32_t dr)
{
    double tw = 0.0;
    if (heading == HEADING_START) {
        if (s->has_vh != 0u) {
            const double mlen = (dr != 0) ? WXA_SQRT2 : 1.0;
            double c = ((s->vhx * (double)dr) + s->vhy) / (s->vh_len * mlen);
            if (c > 1.0) {
                c = 1.0;
            }
            if (c < -1.0) {
                c = -1.0;
            }
            tw = sqrt((1.0 - c) * 0.5);
        }
    } else {
        int32_t k = dr - ((int32_t)heading - 1);
        if (k < 0) {
            k = -k;
        }
        tw = (k == 0) ? 0.0 : ((k == 1) ? WXA_TWIST_45 : WXA_TWIST_90);
    }
    return tw;
}

/* Per-plan tables (workspace): every entry is computed by the same operations,
 * in the same order, as the expression it replaces, so costs stay bit-identical:
 * row_base[r] = 1 + zeta_c * |x_r| / d_corr, twist_term[h][dr+1] = zeta_t * twist,
 * hx2[r] = (x_r - x_mid)^2, hy2[c] = (y_c - y_target)^2 (A* only). */
/* Implements: WXA-REQ-013, WXA-REQ-019, WXA-REQ-020
 * mirrors: wxavoid.spec.core.astar.edge_cost */
static void search_tables(const search_t *s, wxa_workspace_t *ws)
{
    uint32_t i;
    uint32_t h;
    int32_t dr;
    for (i = 0u; i < cap(s->n, WXA_MAX_GRID_SIDE); i++) {
        const double x = node_x(s, i);
        ws->row_base[i] = 1.0 + (s->params->zeta_c * (fabs(x) / s->params->d_corr_m));
    }
    for (h = 0u; h < 4u; h++) {
        for (dr = -1; dr <= 1; dr++) {
            const int32_t dr1 = dr + 1;        /* MISRA 10.8: cast a plain value, not a composite expression */
            ws->twist_term[(h * 3u) + (uint32_t)dr1] = s->params->zeta_t * twist_cost(s, h, dr);
        }
    }
    ws->move_len[0] = WXA_SQRT2 * s->d;
    ws->move_len[1] = s->d;
    ws->move_len[2] = WXA_SQRT2 * s->d;
}

/* Implements: WXA-REQ-014, WXA-REQ-017, WXA-REQ-019
 * mirrors: wxavoid.spec.core.astar.move_cost, wxavoid.spec.core.astar.edge_cost */
static double move_cost(const search_t *s, const wxa_workspace_t *ws, uint32_t c1, uint32_t brow, uint32_t heading, uint32_t head, uint32_t weather)
{
    double obst = 1.0;
    if (weather != 0u) {
        obst = s->params->w_obstacle;
    } else if ((s->radar != 0u) && (in_radar_shadow(s, node_x(s, brow), node_y(s, c1)) != 0u)) {
        obst = s->params->w_obstacle;
    } else {
        /* clear move */
    }
    return (obst * (ws->row_base[brow] + ws->twist_term[(heading * 3u) + head])) * ws->move_len[head];
}

/* The row changes dr in [*dlo, *dhi] (within -1..1; empty when *dlo > *dhi) of
 * the forward moves from (col, row) that stay on the grid and in the target
 * cone |r - mid| <= n - 1 - (col + 1) (WXA-REQ-012): the reference's per-move
 * test, solved once per expansion. */
/* Implements: WXA-REQ-012
 * mirrors: wxavoid.spec.core.astar.successors, wxavoid.spec.core.problem.in_target_cone */
static void move_range(const search_t *s, uint32_t col, uint32_t row, int32_t *dlo, int32_t *dhi)
{
    const uint32_t n = cap(s->n, WXA_MAX_GRID_SIDE);     /* values capped for the analyser; never bite */
    const uint32_t m = cap(s->mid, WXA_MAX_GRID_SIDE);
    const uint32_t c = cap(col, WXA_MAX_GRID_SIDE);
    const uint32_t rr = cap(row, WXA_MAX_GRID_SIDE);
    const int32_t n1 = (int32_t)n - 1;
    const int32_t reach = n1 - ((int32_t)c + 1);     /* < 0 on the last column: no move */
    const int32_t r = (int32_t)rr;
    int32_t lo = (int32_t)m - reach;
    int32_t hi = (int32_t)m + reach;
    if (lo < 0) {
        lo = 0;                   /* testcase: cone wider than the grid (first columns) */
    }
    if (hi > n1) {
        hi = n1;
    }
    *dlo = ((lo - r) > -1) ? (lo - r) : -1;
    *dhi = ((hi - r) < 1) ? (hi - r) : 1;
}

/* ---- Column sweep (mirrors spec/core/sweep.py; the core of a spec with search = "sweep") ----
 * Every move advances one column, so each state (node, incoming heading) of column c takes the
 * minimum over its predecessors in column c - 1 of g(predecessor) + move cost, summed in that
 * order (A*'s order along a path): the exact float minimum over the forward paths. No heap; the
 * same work for every plan of a grid. */

/* Implements: WXA-REQ-020, WXA-REQ-025, WXA-REQ-038 */
static void sweep_init(const search_t *s, wxa_workspace_t *ws)
{
    const uint32_t n = s->n;
    const uint32_t nstates = n * n * 4u;
    const uint32_t nmoves = n * n * 3u;
    const uint32_t start = cap((((s->col0 * n) + s->row0) * 4u) + HEADING_START, WXA_MAX_STATES - 1u);
    uint32_t i;
    for (i = 0u; i < cap(nstates, WXA_MAX_STATES); i++) {
        ws->flags[i] = 0u;
    }
    for (i = 0u; i < cap(nmoves, WXA_MAX_MOVES); i++) {
        ws->weather[i] = MOVE_UNKNOWN;
    }
    index_cells(s, ws);
    search_tables(s, ws);
    ws->g[start] = 0.0;
    ws->flags[start] = (uint8_t)FLAG_SEEN;
    ws->parent[start] = (uint8_t)HEADING_START;
}

/* State (col, row, heading), col > col0: its predecessors are the evaluated states (col - 1, prow, ph),
 * prow = row - dr, dr = heading - 1, whose move by dr is a forward move (move_range), taken in
 * predecessor heading order ph = 0, 1, 2, 3 and replaced only by a strictly smaller sum: on equal sums
 * the lowest predecessor heading (WXA-REQ-038). 1 and *g_best, *ph_best set when it has one, else 0.
 * The move's weather is judged once, into the workspace's move cache (build_result reads it). */
/* Implements: WXA-REQ-012, WXA-REQ-019, WXA-REQ-038
 * mirrors: wxavoid.spec.core.sweep.best_predecessor, wxavoid.spec.core.sweep.predecessors */
static uint32_t best_predecessor(const search_t *s, wxa_workspace_t *ws, uint32_t col, uint32_t row, uint32_t heading, double *g_best, uint32_t *ph_best)
{
    /* every index capped at its array (visible to the analyser; never bites) */
    const uint32_t n = cap(s->n, WXA_MAX_GRID_SIDE);
    const int32_t dr = (int32_t)heading - 1;
    const int32_t prow_s = (int32_t)row - dr;
    uint32_t found = 0u;
    if ((prow_s >= 0) && (prow_s < (int32_t)n)) {
        const uint32_t prow = (uint32_t)prow_s;
        const uint32_t pcol = cap(col - 1u, WXA_MAX_GRID_SIDE - 1u);       /* col >= col0 + 1 >= 1 */
        int32_t dlo;
        int32_t dhi;
        move_range(s, pcol, prow, &dlo, &dhi);
        if ((dr >= dlo) && (dr <= dhi)) {
            const uint32_t u_base = ((pcol * n) + prow) * 4u;
            const uint32_t mv = cap((((pcol * n) + prow) * 3u) + heading, WXA_MAX_MOVES - 1u);
            uint32_t ph;
            for (ph = 0u; ph < 4u; ph++) {
                const uint32_t u = cap(u_base + ph, WXA_MAX_STATES - 1u);
                if ((ws->flags[u] & FLAG_SEEN) != 0u) {
                    double cost;
                    if (ws->weather[mv] == MOVE_UNKNOWN) {
                        ws->weather[mv] = (weather_on_move(s, ws, pcol, prow, row) != 0u) ? MOVE_WEATHER : MOVE_CLEAR;
                    }
                    cost = ws->g[u] + move_cost(s, ws, col, row, ph, heading, (ws->weather[mv] == MOVE_WEATHER) ? 1u : 0u);
                    if ((found == 0u) || (cost < *g_best)) {
                        *g_best = cost;
                        *ph_best = ph;
                        found = 1u;
                    }
                }
            }
        }
    }
    return found;
}

/* Columns col0 + 1 .. n - 1, rows 0 .. n - 1, headings 0 .. 2 in that order; then the target state
 * of least cost, the lowest incoming heading on equal costs (WXA-REQ-038). *evaluated: the states
 * given a cost (start not counted). */
/* Implements: WXA-REQ-020, WXA-REQ-025, WXA-REQ-038
 * mirrors: wxavoid.spec.core.sweep.sweep */
static wxa_status_t sweep(const search_t *s, wxa_workspace_t *ws, uint32_t *goal, uint32_t *evaluated)
{
    wxa_status_t st = WXA_E_INTERNAL;
    const uint32_t n = cap(s->n, WXA_MAX_GRID_SIDE);
    const uint32_t target = (((n - 1u) * n) + s->mid) * 4u;
    uint32_t col;
    uint32_t row;
    uint32_t heading;
    uint32_t found = 0u;
    uint32_t best = 0u;
    sweep_init(s, ws);
    *evaluated = 0u;
    for (col = s->col0 + 1u; col < n; col++) {
        for (row = 0u; row < n; row++) {
            for (heading = 0u; heading < 3u; heading++) {
                double g = 0.0;
                uint32_t ph = 0u;
                if (best_predecessor(s, ws, col, row, heading, &g, &ph) != 0u) {
                    const uint32_t v = cap((((col * n) + row) * 4u) + heading, WXA_MAX_STATES - 1u);
                    ws->g[v] = g;
                    ws->parent[v] = (uint8_t)ph;
                    ws->flags[v] = (uint8_t)FLAG_SEEN;
                    *evaluated = *evaluated + 1u;
                }
            }
        }
    }
    for (heading = 0u; heading < 3u; heading++) {
        const uint32_t v = cap(target + heading, WXA_MAX_STATES - 1u);
        if ((ws->flags[v] & FLAG_SEEN) != 0u) {
            if ((found == 0u) || (ws->g[v] < ws->g[best])) {
                best = v;
                found = 1u;
                st = WXA_OK;
            }
        }
    }
    if ((found == 0u) && (s->col0 == (n - 1u))) {
        best = cap(target + HEADING_START, WXA_MAX_STATES - 1u);     /* active on the target: a path of one node */
        st = WXA_OK;
    }
    *goal = best;
    return st;
}

/* ---- Result record (mirrors spec/core/result.py) ---- */

/* Implements: WXA-REQ-022
 * mirrors: wxavoid.spec.core.result.plan_problem, wxavoid.spec.core.result.turn_points */
static void build_result(const search_t *s, const frames_t *fr, const wxa_workspace_t *ws, uint32_t goal, wxa_result_t *res)
{
    /* the caps below never bite (goal is a state of the grid, the path has one node per column
     * from the active one); they make every index's bound evident to the analyser */
    const uint32_t n = cap(s->n, WXA_MAX_GRID_SIDE);
    const uint32_t len = cap(n - s->col0, WXA_MAX_GRID_SIDE);
    uint32_t st = cap(goal, WXA_MAX_STATES - 1u);
    uint32_t i;
    res->cost = ws->g[st];
    res->n_path = len;
    res->through_weather = 0u;
    for (i = 0u; (i < cap(len, WXA_MAX_GRID_SIDE)); i++) {
        const uint32_t idx = cap((len - 1u) - i, WXA_MAX_GRID_SIDE - 1u);
        const uint32_t node = st / 4u;
        const uint32_t heading = st % 4u;
        const uint32_t col = node / n;
        const uint32_t row = node % n;
        res->path_nodes[idx].col = (uint16_t)col;
        res->path_nodes[idx].row = (uint16_t)row;
        from_leg(fr, node_x(s, row), node_y(s, col), &res->path[idx]);
        if (heading != HEADING_START) {
            const int32_t prow_s = (int32_t)row - ((int32_t)heading - 1);
            const uint32_t prow = (uint32_t)prow_s;
            const uint32_t pnode = ((col - 1u) * n) + prow;
            if ((ws->weather[cap((pnode * 3u) + heading, WXA_MAX_MOVES - 1u)] == MOVE_WEATHER) ||
                (in_radar_shadow(s, node_x(s, row), node_y(s, col)) != 0u)) {
                res->through_weather = 1u;
            }
            st = cap((pnode * 4u) + (uint32_t)ws->parent[st], WXA_MAX_STATES - 1u);
        }
    }
    res->n_planned = (s->params->n_intent < (len - 1u)) ? s->params->n_intent : (len - 1u);
    for (i = 0u; (i < cap(res->n_planned, WXA_MAX_INTENT)); i++) {
        res->planned[i] = res->path[i + 1u];
    }
    res->n_waypoints = 0u;
    for (i = 0u; (i < cap(len, WXA_MAX_GRID_SIDE)); i++) {
        uint32_t turn = ((i == 0u) || (i == (len - 1u))) ? 1u : 0u;
        if (turn == 0u) {
            const int32_t din = (int32_t)res->path_nodes[i].row - (int32_t)res->path_nodes[i - 1u].row;
            const int32_t dout = (int32_t)res->path_nodes[cap(i + 1u, WXA_MAX_GRID_SIDE - 1u)].row - (int32_t)res->path_nodes[i].row;
            turn = (din != dout) ? 1u : 0u;
        }
        if (turn != 0u) {
            const uint32_t w = cap(res->n_waypoints, WXA_MAX_GRID_SIDE - 1u);    /* at most one per node */
            res->waypoint_index[w] = i;
            res->waypoints[w] = res->path[i];
            res->n_waypoints = w + 1u;
        }
    }
}

/* Implements: WXA-REQ-001, WXA-REQ-022 */
static void clear_result(wxa_result_t *res)
{
    res->status = WXA_OK;
    res->err_forecast = 0u;
    res->err_cell = 0u;
    clear_error(&res->err);
    res->n = 0u;
    res->spacing_m = 0.0;
    res->dt_s = 0.0;
    res->cost = 0.0;
    res->through_weather = 0u;
    res->expanded = 0u;
    res->search = WXA_SEARCH;
    res->n_path = 0u;
    res->n_planned = 0u;
    res->n_waypoints = 0u;
}

/* ---- Public entry points: defaults, problem init, plan (mirrors spec/core/result.py) ---- */

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-001, WXA-REQ-003
 * mirrors: wxavoid.spec.core.params.PlannerSpec.defaults */
wxa_status_t wxa_params_default(wxa_params_t *params)  /* wxa-deviation: DEV-004 (ABI macro name) */
{
    wxa_status_t st = WXA_E_NULL_POINTER;
    if (params != NULL) {
        params->d_corr_m = WXA_DEFAULT_D_CORR_M;
        params->zeta_c = WXA_DEFAULT_ZETA_C;
        params->zeta_t = WXA_DEFAULT_ZETA_T;
        params->w_obstacle = WXA_DEFAULT_W_OBSTACLE;
        params->epsilon = WXA_DEFAULT_EPSILON;
        params->a_wmin_m2 = WXA_DEFAULT_A_WMIN_M2;
        params->speed_mps = WXA_DEFAULT_SPEED_MPS;
        params->n_intent = WXA_DEFAULT_N_INTENT;
        params->obstacle_test = WXA_DEFAULT_OBSTACLE_TEST;
        params->radar_rule = WXA_RADAR_AUTO;
        st = WXA_OK;
    }
    return st;
}

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-001 */
wxa_status_t wxa_problem_init(wxa_problem_t *problem)  /* wxa-deviation: DEV-004 (ABI macro name) */
{
    wxa_status_t st = WXA_E_NULL_POINTER;
    if (problem != NULL) {
        uint32_t k;
        problem->frame = WXA_FRAME_GEO;
        problem->source.x = 0.0;
        problem->source.y = 0.0;
        problem->target.x = 0.0;
        problem->target.y = 0.0;
        problem->has_active = 0u;
        problem->active.x = 0.0;
        problem->active.y = 0.0;
        problem->has_previous = 0u;
        problem->previous.x = 0.0;
        problem->previous.y = 0.0;
        problem->n_forecasts = 0u;
        for (k = 0u; k < WXA_MAX_FORECASTS; k++) {
            problem->forecasts[k].n_cells = 0u;
        }
        st = wxa_params_default(&problem->params);
    }
    return st;
}

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-001, WXA-REQ-010, WXA-REQ-020, WXA-REQ-023, WXA-REQ-026, WXA-REQ-032, WXA-REQ-033
 * mirrors: wxavoid.spec.core.problem.prepare, wxavoid.spec.core.result.plan_problem */
wxa_status_t wxa_plan(const wxa_problem_t *problem, wxa_workspace_t *workspace, wxa_result_t *result)  /* wxa-deviation: DEV-004 (ABI macro name) */
{
    wxa_status_t st = WXA_E_NULL_POINTER;
    if ((problem != NULL) && (workspace != NULL) && (result != NULL)) {
        frames_t fr;
        search_t s;
        uint32_t goal = 0u;
        uint32_t expanded = 0u;
        clear_result(result);
        s.params = &problem->params;
        s.n = 3u;                 /* the smallest grid until grid_side sets it: 3 <= n <= max on every path */
        s.mid = 1u;
        s.d = 0.0;
        st = validate_inputs(problem, result);
        if (st == WXA_OK) {
            frames_init(problem, &fr);
            if (fr.length == 0.0) {
                st = WXA_E_DEGENERATE_LEG;
                locate(result, WXA_FIELD_TARGET, 0.0, 0.0, 0.0);
            } else {
                st = grid_side(fr.length, problem->params.d_corr_m, &s.n);
                if (st != WXA_OK) {
                    locate(result, WXA_FIELD_TARGET, fr.length, 0.0, ((double)WXA_MAX_GRID_SIDE - 1.0) * problem->params.d_corr_m);
                }
            }
        }
        if (st == WXA_OK) {
            const uint32_t spans = s.n - 1u;
            s.mid = spans / 2u;
            s.d = fr.length / (double)spans;
            st = match_active(problem, &fr, &s, result);
        }
        if (st == WXA_OK) {
            st = prepare_previous(problem, &fr, &s, result);
        }
        if (st == WXA_OK) {
            st = prepare_cells(problem, &fr, workspace, result);
            if (st != WXA_OK) {
                locate(result, WXA_FIELD_CELL, 0.0, 0.0, 0.0);
                result->err.forecast = result->err_forecast;
                result->err.cell_index = result->err_cell;
            }
        }
        if (st == WXA_OK) {
            st = sweep(&s, workspace, &goal, &expanded);
        }
        if (st == WXA_OK) {
            result->n = s.n;
            result->spacing_m = s.d;
            result->dt_s = ((WXA_SQRT2 * s.d) + s.d) / (2.0 * problem->params.speed_mps);
            result->expanded = expanded;
            result->search = WXA_SEARCH;
            build_result(&s, &fr, workspace, goal, result);
        }
        result->status = st;
    }
    return st;
}

/* ---- Forecast from two scans, thesis Alg. 7 (mirrors spec/core/forecast.py) ---- */

/* Implements: WXA-REQ-027
 * mirrors: wxavoid.spec.core.forecast.centroid */
static void centroid(const wxa_cell_t *cp, double *cx, double *cy)
{
    const uint32_t k = cap(cp->n_vertices, WXA_MAX_VERTICES);
    const double x0 = cp->x[0];
    const double y0 = cp->y[0];
    double a2 = 0.0;
    double sx = 0.0;
    double sy = 0.0;
    uint32_t i;
    for (i = 0u; i < k; i++) {
        const uint32_t j = ((i + 1u) < k) ? (i + 1u) : 0u;
        const double xi = cp->x[i] - x0;
        const double yi = cp->y[i] - y0;
        const double xj = cp->x[j] - x0;
        const double yj = cp->y[j] - y0;
        const double c = (xi * yj) - (xj * yi);
        a2 = a2 + c;
        sx = sx + ((xi + xj) * c);
        sy = sy + ((yi + yj) * c);
    }
    if (a2 != 0.0) {
        *cx = x0 + (sx / (3.0 * a2));
        *cy = y0 + (sy / (3.0 * a2));
    } else {
        double mx = 0.0;
        double my = 0.0;
        for (i = 0u; i < k; i++) {
            mx = mx + (cp->x[i] - x0);
            my = my + (cp->y[i] - y0);
        }
        *cx = x0 + (mx / (double)k);
        *cy = y0 + (my / (double)k);
    }
}

/* Implements: WXA-REQ-032
 * mirrors: wxavoid.spec.core.errors.field_text */
static void locate_in(wxa_error_t *e, uint32_t k, uint32_t c, uint32_t i, uint32_t axis)
{
    e->forecast = k;
    e->cell_index = c;
    e->vertex = i;
    e->axis = axis;
}

/* Implements: WXA-REQ-002, WXA-REQ-004, WXA-REQ-030, WXA-REQ-032
 * mirrors: wxavoid.spec.core.forecast.check_scan */
static wxa_status_t check_scan(const wxa_weather_t *w, uint32_t s, wxa_error_t *err)
{
    wxa_status_t st = WXA_OK;
    uint32_t c;
    uint32_t i;
    if (w->n_cells > WXA_MAX_CELLS) {
        st = WXA_E_TOO_MANY_CELLS;
        locate_error(err, WXA_FIELD_SCAN, (double)w->n_cells, 0.0, (double)WXA_MAX_CELLS);
        locate_in(err, s, 0u, 0u, WXA_AXIS_NONE);
    }
    for (c = 0u; (c < cap(w->n_cells, WXA_MAX_CELLS)) && (st == WXA_OK); c++) {
        const wxa_cell_t *cp = &w->cells[c];
        if (cp->n_vertices > WXA_MAX_VERTICES) {
            st = WXA_E_TOO_MANY_VERTICES;
        } else if (cp->n_vertices < 3u) {
            st = WXA_E_CELL_DEGENERATE;
        } else {
            for (i = 0u; (i < cap(cp->n_vertices, WXA_MAX_VERTICES)) && (st == WXA_OK); i++) {
                if ((isfinite(cp->x[i]) == 0) || (isfinite(cp->y[i]) == 0)) {
                    const uint32_t on_y = (isfinite(cp->x[i]) != 0) ? 1u : 0u;
                    st = WXA_E_NONFINITE;
                    locate_error(err, WXA_FIELD_SCAN_VERTEX, (on_y != 0u) ? cp->y[i] : cp->x[i], 0.0, 0.0);
                    locate_in(err, s, c, i, on_y);
                }
            }
        }
        if ((st == WXA_E_TOO_MANY_VERTICES) || (st == WXA_E_CELL_DEGENERATE)) {
            locate_error(err, WXA_FIELD_SCAN_CELL, (double)cp->n_vertices, 3.0, (double)WXA_MAX_VERTICES);
            locate_in(err, s, c, 0u, WXA_AXIS_NONE);
        }
    }
    return st;
}

/* Implements: WXA-REQ-002, WXA-REQ-003, WXA-REQ-030, WXA-REQ-032
 * mirrors: wxavoid.spec.core.forecast.check_arguments */
static wxa_status_t check_positive(double v, uint32_t field, wxa_error_t *err)
{
    wxa_status_t st = WXA_OK;
    if (isfinite(v) == 0) {
        st = WXA_E_NONFINITE;
    } else if (v <= 0.0) {
        st = WXA_E_PARAM_RANGE;     /* range (0, +inf) */
    } else {
        st = WXA_OK;
    }
    if (st != WXA_OK) {
        locate_error(err, field, v, 0.0, HUGE_VAL);
    }
    return st;
}

/* Implements: WXA-REQ-002, WXA-REQ-003, WXA-REQ-030, WXA-REQ-032
 * mirrors: wxavoid.spec.core.forecast.check_arguments */
static wxa_status_t check_forecast_params(const wxa_forecast_params_t *fp, wxa_error_t *err)
{
    wxa_status_t st = check_positive(fp->t_s, WXA_FIELD_T_S, err);
    if (st == WXA_OK) {
        st = check_positive(fp->dt_s, WXA_FIELD_DT_S, err);
    }
    if (st == WXA_OK) {
        if (isfinite(fp->lead_s) == 0) {
            st = WXA_E_NONFINITE;
        } else if ((fp->lead_s + fp->dt_s) < 0.0) {
            st = WXA_E_PARAM_RANGE;     /* range [-dT, +inf): every horizon >= 0 */
        } else {
            st = WXA_OK;
        }
        if (st != WXA_OK) {
            locate_error(err, WXA_FIELD_LEAD_S, fp->lead_s, -fp->dt_s, HUGE_VAL);
        }
    }
    if (st == WXA_OK) {
        if (isnan(fp->gate_mps) != 0) {
            st = WXA_E_NONFINITE;       /* +inf is allowed: no gate */
        } else if (fp->gate_mps <= 0.0) {
            st = WXA_E_PARAM_RANGE;
        } else {
            st = WXA_OK;
        }
        if (st != WXA_OK) {
            locate_error(err, WXA_FIELD_GATE_MPS, fp->gate_mps, 0.0, HUGE_VAL);
        }
    }
    if ((st == WXA_OK) && ((fp->n < 1u) || (fp->n > WXA_MAX_FORECASTS))) {
        st = WXA_E_PARAM_RANGE;
        locate_error(err, WXA_FIELD_FORECAST_N, (double)fp->n, 1.0, (double)WXA_MAX_FORECASTS);
    }
    return st;
}

/* Implements: WXA-REQ-028
 * mirrors: wxavoid.spec.core.forecast.match, wxavoid.spec.core.forecast.velocities */
static void cell_velocity(const wxa_weather_t *scan1, const wxa_cell_t *cp, double t_s, double g2, double *vx, double *vy)
{
    double c2x;
    double c2y;
    double best_x = 0.0;
    double best_y = 0.0;
    double best_d2 = 0.0;
    uint32_t found = 0u;
    uint32_t j;
    centroid(cp, &c2x, &c2y);
    for (j = 0u; j < cap(scan1->n_cells, WXA_MAX_CELLS); j++) {
        double c1x;
        double c1y;
        double dx;
        double dy;
        double d2;
        centroid(&scan1->cells[j], &c1x, &c1y);
        dx = c2x - c1x;
        dy = c2y - c1y;
        d2 = (dx * dx) + (dy * dy);
        if ((d2 <= g2) && ((found == 0u) || (d2 < best_d2))) {
            found = 1u;
            best_d2 = d2;
            best_x = c1x;
            best_y = c1y;
        }
    }
    if (found != 0u) {
        *vx = (c2x - best_x) / t_s;
        *vy = (c2y - best_y) / t_s;
    } else {
        *vx = 0.0;
        *vy = 0.0;
    }
}

/* Implements: WXA-REQ-031, WXA-REQ-032
 * mirrors: wxavoid.spec.core.forecast._finite_or_raise */
static wxa_status_t finite_or_locate(double x, double y, uint32_t field, uint32_t k, uint32_t c, uint32_t i, wxa_error_t *err)
{
    wxa_status_t st = WXA_OK;
    if ((isfinite(x) == 0) || (isfinite(y) == 0)) {
        const uint32_t on_y = (isfinite(x) != 0) ? 1u : 0u;
        st = WXA_E_FORECAST_NONFINITE;
        locate_error(err, field, (on_y != 0u) ? y : x, 0.0, 0.0);
        locate_in(err, k, c, i, on_y);
    }
    return st;
}

/* Implements: WXA-REQ-029, WXA-REQ-031
 * mirrors: wxavoid.spec.core.forecast.forecast */
static wxa_status_t move_cell(const wxa_cell_t *cp, const wxa_forecast_params_t *fp, double vx, double vy,
                            wxa_weather_t *out, uint32_t c, wxa_error_t *err)
{
    const uint32_t nv = cap(cp->n_vertices, WXA_MAX_VERTICES);
    wxa_status_t st = finite_or_locate(vx, vy, WXA_FIELD_VELOCITY, 0u, c, 0u, err);
    uint32_t k;
    uint32_t i;
    for (k = 0u; (k < cap(fp->n, WXA_MAX_FORECASTS)) && (st == WXA_OK); k++) {
        const uint32_t nt = k + 1u;
        const double h = fp->lead_s + ((double)nt * fp->dt_s);
        wxa_cell_t *dst = &out[k].cells[c];
        dst->n_vertices = nv;
        for (i = 0u; (i < nv) && (st == WXA_OK); i++) {
            dst->x[i] = cp->x[i] + (h * vx);
            dst->y[i] = cp->y[i] + (h * vy);
            st = finite_or_locate(dst->x[i], dst->y[i], WXA_FIELD_OUT_VERTEX, k, c, i, err);
        }
    }
    return st;
}

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-001, WXA-REQ-029, WXA-REQ-030, WXA-REQ-032
 * mirrors: wxavoid.spec.core.forecast.forecast */
wxa_status_t wxa_forecast(const wxa_weather_t *scan1, const wxa_weather_t *scan2, const wxa_forecast_params_t *params,
                          wxa_weather_t *out, wxa_error_t *err)  /* wxa-deviation: DEV-004 (ABI macro name) */
{
    wxa_status_t st = WXA_E_NULL_POINTER;
    if (err != NULL) {
        clear_error(err);
    }
    if ((scan1 != NULL) && (scan2 != NULL) && (params != NULL) && (out != NULL) && (err != NULL)) {
        st = check_forecast_params(params, err);
        if (st == WXA_OK) {
            st = check_scan(scan1, 1u, err);
        }
        if (st == WXA_OK) {
            st = check_scan(scan2, 2u, err);
        }
        if (st == WXA_OK) {
            const double g = params->gate_mps * params->t_s;
            const double g2 = g * g;
            const uint32_t nc = cap(scan2->n_cells, WXA_MAX_CELLS);
            uint32_t c;
            uint32_t k;
            for (k = 0u; k < cap(params->n, WXA_MAX_FORECASTS); k++) {
                out[k].n_cells = nc;
            }
            for (c = 0u; (c < nc) && (st == WXA_OK); c++) {
                const wxa_cell_t *cp = &scan2->cells[c];
                double vx;
                double vy;
                cell_velocity(scan1, cp, params->t_s, g2, &vx, &vy);
                st = move_cell(cp, params, vx, vy, out, c, err);
            }
        }
    }
    return st;
}

/* ---- The leg's projection for FMS data: wxa_project / wxa_unproject (mirrors spec/core/frame.py) ---- */

/* Implements: WXA-REQ-034
 * mirrors: wxavoid.spec.core.frame.project */
static wxa_status_t check_geo_or_metres(wxa_point_t p, uint32_t metres)
{
    wxa_status_t st = WXA_OK;
    const double xlim = (metres != 0u) ? WXA_LOCAL_COORD_LIMIT_M : 180.0;
    const double ylim = (metres != 0u) ? WXA_LOCAL_COORD_LIMIT_M : 90.0;
    if (isfinite(p.x) == 0) {
        st = WXA_E_NONFINITE;
    } else if ((p.x < -xlim) || (p.x > xlim)) {
        st = WXA_E_COORDINATE_RANGE;
    } else if (isfinite(p.y) == 0) {
        st = WXA_E_NONFINITE;
    } else if ((p.y < -ylim) || (p.y > ylim)) {
        st = WXA_E_COORDINATE_RANGE;
    } else {
        st = WXA_OK;
    }
    return st;
}

/* Implements: WXA-REQ-008, WXA-REQ-034
 * mirrors: wxavoid.spec.core.frame.project */
static wxa_status_t project_point(const wxa_point_t *source, const wxa_point_t *target, const wxa_point_t *p,
                                  uint32_t inverse, wxa_point_t *out)
{
    wxa_status_t st = WXA_E_NULL_POINTER;
    if ((source != NULL) && (target != NULL) && (p != NULL) && (out != NULL)) {
        st = check_geo_or_metres(*source, 0u);
        if (st == WXA_OK) {
            st = check_geo_or_metres(*target, 0u);
        }
        if (st == WXA_OK) {
            st = check_geo_or_metres(*p, inverse);
        }
        if (st == WXA_OK) {
            frames_t fr;
            aeqd_at_midpoint(source, target, &fr);
            if (inverse != 0u) {
                aeqd_inverse(&fr, p->x, p->y, out);
            } else {
                aeqd_forward(&fr, p->x, p->y, &out->x, &out->y);
            }
        }
    }
    return st;
}

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-001, WXA-REQ-034
 * mirrors: wxavoid.spec.core.frame.project */
wxa_status_t wxa_project(const wxa_point_t *source, const wxa_point_t *target, const wxa_point_t *lonlat, wxa_point_t *xy)  /* wxa-deviation: DEV-004 (ABI macro name) */
{
    return project_point(source, target, lonlat, 0u, xy);
}

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-001, WXA-REQ-034
 * mirrors: wxavoid.spec.core.frame.project */
wxa_status_t wxa_unproject(const wxa_point_t *source, const wxa_point_t *target, const wxa_point_t *xy, wxa_point_t *lonlat)  /* wxa-deviation: DEV-004 (ABI macro name) */
{
    return project_point(source, target, xy, 1u, lonlat);
}

/* ---- Public entry points: status names, spec digest (mirrors spec/core/errors.py, spec/core/params.py) ---- */

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-001
 * mirrors: wxavoid.spec.core.errors.STATUS_NAMES */
const char *wxa_status_name(wxa_status_t status)
{
    static const char *const names[WXA_STATUS_COUNT] = {
        "ok",
        "null_pointer",
        "nonfinite",
        "param_range",
        "coordinate_range",
        "forecast_count",
        "too_many_cells",
        "too_many_vertices",
        "cell_degenerate",
        "cell_nonconvex",
        "degenerate_leg",
        "leg_too_long",
        "active_off_grid",
        "active_unreachable",
        "previous_invalid",
        "internal",
        "forecast_nonfinite",
        "abi_mismatch"
    };
    const char *out = "unknown";
    if ((status >= 0) && (status < WXA_STATUS_COUNT)) {
        out = names[status];
    }
    return out;
}

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-001
 * mirrors: wxavoid.spec.core.params.PlannerSpec.digest */
const char *wxa_spec_digest(void)
{
    return WXA_SPEC_DIGEST;
}

/* ---- ABI-checked entry points: the caller's spec digest and struct sizes (WXA-REQ-035) ---- */

/* Implements: WXA-REQ-035 */
static uint32_t abi_ok(uint32_t digest, size_t got, size_t want)
{
    return ((digest == WXA_ABI_DIGEST) && (got == want)) ? 1u : 0u;
}

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-035 */
wxa_status_t wxa_params_default_abi(wxa_params_t *params, uint32_t digest, size_t size_params)
{
    return (abi_ok(digest, size_params, sizeof(wxa_params_t)) != 0u) ? wxa_params_default(params) : WXA_E_ABI_MISMATCH;
}

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-035 */
wxa_status_t wxa_problem_init_abi(wxa_problem_t *problem, uint32_t digest, size_t size_problem)
{
    return (abi_ok(digest, size_problem, sizeof(wxa_problem_t)) != 0u) ? wxa_problem_init(problem) : WXA_E_ABI_MISMATCH;
}

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-035 */
wxa_status_t wxa_plan_abi(const wxa_problem_t *problem, wxa_workspace_t *workspace, wxa_result_t *result,
                          uint32_t digest, size_t size_problem, size_t size_workspace, size_t size_result)
{
    wxa_status_t st = WXA_E_ABI_MISMATCH;
    if ((abi_ok(digest, size_problem, sizeof(wxa_problem_t)) != 0u) && (size_workspace == sizeof(wxa_workspace_t)) &&
        (size_result == sizeof(wxa_result_t))) {
        st = wxa_plan(problem, workspace, result);
    }
    return st;
}

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-035 */
wxa_status_t wxa_forecast_abi(const wxa_weather_t *scan1, const wxa_weather_t *scan2,
                              const wxa_forecast_params_t *params, wxa_weather_t *out, wxa_error_t *err,
                              uint32_t digest, size_t size_weather, size_t size_params, size_t size_error)
{
    wxa_status_t st = WXA_E_ABI_MISMATCH;
    if ((abi_ok(digest, size_weather, sizeof(wxa_weather_t)) != 0u) && (size_params == sizeof(wxa_forecast_params_t)) &&
        (size_error == sizeof(wxa_error_t))) {
        st = wxa_forecast(scan1, scan2, params, out, err);
    }
    return st;
}

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-035 */
wxa_status_t wxa_project_abi(const wxa_point_t *source, const wxa_point_t *target, const wxa_point_t *lonlat,
                             wxa_point_t *xy, uint32_t digest, size_t size_point)
{
    return (abi_ok(digest, size_point, sizeof(wxa_point_t)) != 0u) ? wxa_project(source, target, lonlat, xy) : WXA_E_ABI_MISMATCH;
}

/* wxa-deviation: DEV-001 (public entry point, see c_core/misra/deviations.json) */
/* Implements: WXA-REQ-035 */
wxa_status_t wxa_unproject_abi(const wxa_point_t *source, const wxa_point_t *target, const wxa_point_t *xy,
                               wxa_point_t *lonlat, uint32_t digest, size_t size_point)
{
    return (abi_ok(digest, size_point, sizeof(wxa_point_t)) != 0u) ? wxa_unproject(source, target, xy, lonlat) : WXA_E_ABI_MISMATCH;
}
