/**
 * @file fms_loop.c
 * @brief FMS integration example (see fms_loop.h). Cells drift east by
 *        FMS_DRIFT_DEG per waypoint to stand in for new weather scans.
 */
#include "fms_loop.h"

#include <stddef.h>

#define FMS_DRIFT_DEG 0.02       /* deg of longitude per waypoint */
#define FMS_CELL_VERTICES 8u

/* Octagon around (lon, lat) with half-sizes (dlon, dlat), degrees. */
static void put_cell(wxa_cell_t *cp, double lon, double lat, double dlon, double dlat)
{
    static const double ux[FMS_CELL_VERTICES] = { 1.0, 0.7071, 0.0, -0.7071, -1.0, -0.7071, 0.0, 0.7071 };
    static const double uy[FMS_CELL_VERTICES] = { 0.0, 0.7071, 1.0, 0.7071, 0.0, -0.7071, -1.0, -0.7071 };
    uint32_t i;
    cp->n_vertices = FMS_CELL_VERTICES;
    for (i = 0u; i < FMS_CELL_VERTICES; i++) {
        cp->x[i] = lon + (dlon * ux[i]);
        cp->y[i] = lat + (dlat * uy[i]);
    }
}

/* wxa-deviation: DEV-001 (example entry point, called from fms_main.c) */
wxa_status_t fms_setup(fms_state_t *fms)
{
    wxa_status_t st = WXA_E_NULL_POINTER;
    if (fms != NULL) {
        wxa_problem_t *pb = &fms->problem;
        st = wxa_problem_init(pb);
        if (st == WXA_OK) {
            pb->frame = WXA_FRAME_GEO;
            pb->source.x = 9.2;
            pb->source.y = 47.5;
            pb->target.x = 12.0;
            pb->target.y = 50.0;
            pb->n_forecasts = 1u;
            pb->forecasts[0].n_cells = 2u;
            put_cell(&pb->forecasts[0].cells[0], 10.6, 48.6, 0.35, 0.25);
            put_cell(&pb->forecasts[0].cells[1], 11.3, 49.45, 0.2, 0.15);
            pb->params.radar_rule = WXA_RADAR_ON;   /* radar data: half-plane rule once a previous waypoint exists */
            pb->params.n_intent = 1u;
            fms->n_flown = 1u;
            fms->flown[0] = pb->source;
            fms->n_plans = 0u;
            fms->max_expanded = 0u;
            fms->weather_plans = 0u;
        }
    }
    return st;
}

/* Move every cell of the weather set east by FMS_DRIFT_DEG. */
static void drift_weather(wxa_weather_t *w)
{
    uint32_t c;
    uint32_t i;
    for (c = 0u; (c < WXA_MAX_CELLS) && (c < w->n_cells); c++) {
        for (i = 0u; (i < WXA_MAX_VERTICES) && (i < w->cells[c].n_vertices); i++) {
            w->cells[c].x[i] = w->cells[c].x[i] + FMS_DRIFT_DEG;
        }
    }
}

/* wxa-deviation: DEV-001 (example entry point, called from fms_main.c) */
wxa_status_t fms_run(fms_state_t *fms)
{
    wxa_status_t st = WXA_E_NULL_POINTER;
    if (fms != NULL) {
        wxa_problem_t *pb = &fms->problem;
        uint32_t k;
        uint32_t flying = 1u;
        st = WXA_OK;
        for (k = 0u; (k < FMS_MAX_FLOWN) && (flying != 0u) && (st == WXA_OK); k++) {
            /* the first plan has no previous waypoint: radar rule not yet applicable */
            pb->params.radar_rule = (pb->has_previous != 0u) ? WXA_RADAR_ON : WXA_RADAR_OFF;
            st = wxa_plan(pb, &fms->workspace, &fms->result);
            fms->n_plans++;
            if (st == WXA_OK) {
                if (fms->result.expanded > fms->max_expanded) {
                    fms->max_expanded = fms->result.expanded;
                }
                if (fms->result.through_weather != 0u) {
                    fms->weather_plans++;
                }
                if (fms->result.n_planned == 0u) {
                    flying = 0u;             /* active is the target */
                } else if (fms->n_flown < FMS_MAX_FLOWN) {
                    /* fly to the next waypoint, then replan from it */
                    pb->previous = (pb->has_active != 0u) ? pb->active : pb->source;
                    pb->has_previous = 1u;
                    pb->active = fms->result.planned[0];
                    pb->has_active = 1u;
                    fms->flown[fms->n_flown] = pb->active;
                    fms->n_flown++;
                    drift_weather(&pb->forecasts[0]);
                } else {
                    st = WXA_E_INTERNAL;     /* more waypoints than grid columns: cannot happen */
                }
            }
        }
    }
    return st;
}
