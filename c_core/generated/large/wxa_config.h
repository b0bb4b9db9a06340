/* generated from spec 64294111ba4c30d5 by codegen 1.0.0+35a2935f — do not edit */
/**
 * @file wxa_config.h
 * @brief Sizes, defaults and constants of the "large" planner spec.
 *
 * The one configuration header of the generated core: every array size and
 * every default lives here. Units in the comments.
 */
#ifndef WXA_CONFIG_H
#define WXA_CONFIG_H

#define WXA_SPEC_NAME "large"  /* wxa-deviation: DEV-002 (interface macro) */
#define WXA_SPEC_DIGEST "64294111ba4c30d5"

/* ---- fixed sizes (WXA-REQ-004, WXA-REQ-010, WXA-REQ-025) ---- */
#define WXA_MAX_GRID_SIDE 255u  /* nodes per grid side (odd) */
#define WXA_MAX_STATES 260100u  /* nodes x 4 headings */
#define WXA_MAX_MOVES 195075u  /* nodes x 3 forward moves */
#define WXA_MAX_CELLS 64u  /* cells per weather set */
#define WXA_MAX_VERTICES 40u  /* vertices per cell, closing vertex included */
#define WXA_MAX_FORECASTS 3u  /* weather sets (t+dT .. t+3dT) */
#define WXA_MAX_INTENT 8u  /* largest n_intent */

/* ---- the search (WXA-REQ-020): the core holds only the one its spec names ---- */
#define WXA_SEARCH_ASTAR 0u  /* wxa-deviation: DEV-002 (interface macro); A* with the Euclidean heuristic (WXA-REQ-021) */
#define WXA_SEARCH_SWEEP 1u  /* wxa-deviation: DEV-002 (interface macro); the column sweep (WXA-REQ-038) */
#define WXA_SEARCH WXA_SEARCH_SWEEP  /* this core's search */

/* ---- parameter defaults ---- */
#define WXA_DEFAULT_D_CORR_M (18520.0)  /* m, corridor half-width */
#define WXA_DEFAULT_ZETA_C (0.5)  /* 1, corridor weight */
#define WXA_DEFAULT_ZETA_T (0.5)  /* 1, twist weight */
#define WXA_DEFAULT_W_OBSTACLE (1000000.0)  /* 1, weather cost factor W */
#define WXA_DEFAULT_EPSILON (0.05)  /* 1, radar half-plane margin */
#define WXA_DEFAULT_A_WMIN_M2 (0.0)  /* m^2, smallest significant cell */
#define WXA_DEFAULT_SPEED_MPS (92.60000000000001)  /* m/s, ground speed */
#define WXA_DEFAULT_N_INTENT 1u  /* waypoints reported ahead */
#define WXA_DEFAULT_OBSTACLE_TEST WXA_OBST_SEGMENT

/* ---- parameter ranges (WXA-REQ-003) ---- */
#define WXA_D_CORR_M_MIN (100.0)  /* m, inclusive */
#define WXA_D_CORR_M_MAX (200000.0)  /* m, inclusive */
#define WXA_ZETA_C_MIN (0.0)  /* 1, inclusive */
#define WXA_ZETA_C_MAX (100.0)  /* 1, inclusive */
#define WXA_ZETA_T_MIN (0.0)  /* 1, inclusive */
#define WXA_ZETA_T_MAX (100.0)  /* 1, inclusive */
#define WXA_W_OBSTACLE_MIN (2.0)  /* 1, inclusive */
#define WXA_W_OBSTACLE_MAX (1000000000000.0)  /* 1, inclusive */
#define WXA_EPSILON_MIN (0.0)  /* 1, exclusive */
#define WXA_EPSILON_MAX (0.1)  /* 1, inclusive */
#define WXA_A_WMIN_M2_MIN (0.0)  /* m^2, inclusive */
#define WXA_A_WMIN_M2_MAX (10000000000000.0)  /* m^2, inclusive */
#define WXA_SPEED_MPS_MIN (1.0)  /* m/s, inclusive */
#define WXA_SPEED_MPS_MAX (600.0)  /* m/s, inclusive */
#define WXA_LOCAL_COORD_LIMIT_M (100000000.0)  /* m, |x|, |y| bound in the local frame */
#define WXA_ACTIVE_TOL_M (1.0)  /* m, active waypoint to grid node match */
#define WXA_EARTH_RADIUS_M (6371008.8)  /* m, sphere of the AEQD projection */

/* ---- mathematical constants, emitted as the reference's exact doubles ---- */
#define WXA_SQRT2 (1.4142135623730951)  /* sqrt(2) */
#define WXA_TWIST_45 (0.3826834323650898)  /* sin(pi/8): twist of a 45 deg turn */
#define WXA_TWIST_90 (0.7071067811865475)  /* sin(pi/4): twist of a 90 deg turn */
#define WXA_DEG2RAD (0.017453292519943295)  /* rad/deg */
#define WXA_RAD2DEG (57.29577951308232)  /* deg/rad */

#endif /* WXA_CONFIG_H */
