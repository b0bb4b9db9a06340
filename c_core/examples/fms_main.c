/* Demo I/O for the FMS integration example (outside the MISRA scope: stdio). */
#include <stdio.h>

#include "fms_loop.h"

static fms_state_t fms;

int main(void)
{
    wxa_status_t st = fms_setup(&fms);
    uint32_t i;
    if (st == WXA_OK) {
        st = fms_run(&fms);
    }
    printf("FMS example (spec %s, digest %s): %s after %u plans, max %u states expanded, %u plans crossed weather\n",
           WXA_SPEC_NAME, wxa_spec_digest(), wxa_status_name(st), (unsigned)fms.n_plans,
           (unsigned)fms.max_expanded, (unsigned)fms.weather_plans);
    for (i = 0u; i < fms.n_flown; i++) {
        printf("  wp %2u: %10.6f %10.6f\n", (unsigned)i, fms.flown[i].x, fms.flown[i].y);
    }
    return ((st == WXA_OK) && (fms.n_flown >= 2u) && (fms.weather_plans == 0u)) ? 0 : 1;
}
