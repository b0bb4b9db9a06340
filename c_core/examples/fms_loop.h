/**
 * @file fms_loop.h
 * @brief FMS integration example: how flight-management code drives the
 *        planner (plan -> fly to the next waypoint -> replan with previous).
 *        Hand-written, MISRA-C:2012 style, inside the MISRA check's scope.
 */
#ifndef FMS_LOOP_H
#define FMS_LOOP_H

#include <stdint.h>
#include "wxa_planner.h"

#define FMS_MAX_FLOWN WXA_MAX_GRID_SIDE  /* one waypoint per grid column at most */

/** All storage of the example, owned by the caller (static in fms_main.c). */
typedef struct {
    wxa_problem_t problem;
    wxa_workspace_t workspace;
    wxa_result_t result;
    uint32_t n_flown;                   /* waypoints reached, the source first */
    wxa_point_t flown[FMS_MAX_FLOWN];   /* lon, lat degrees */
    uint32_t n_plans;                   /* calls of wxa_plan */
    uint32_t max_expanded;              /* largest A* expansion count seen */
    uint32_t weather_plans;             /* plans whose path had to cross weather */
} fms_state_t;

/** Build the §4.11 leg with two drifting cells, in code. */
wxa_status_t fms_setup(fms_state_t *fms);

/** Fly the leg waypoint by waypoint; returns the first non-OK status, or OK at the target. */
wxa_status_t fms_run(fms_state_t *fms);

#endif /* FMS_LOOP_H */
