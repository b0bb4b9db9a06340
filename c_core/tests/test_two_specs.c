/* Two specs in one program (Issue 9 item 10): the default core (prefix wxa_) and the small spec
 * generated with prefix wxs_ (c_core/tests/two_specs_small_wxs.toml) link together and both plan.
 * Built by `make test-two-specs` under ASan + UBSan. */
#include <stdio.h>

#include "default/wxa_planner.h"
#include "wxs/wxa_planner.h"

static wxa_problem_t pa;
static wxa_workspace_t wa;
static wxa_result_t ra;
static wxs_problem_t pb;
static wxs_workspace_t wb;
static wxs_result_t rb;

int main(void)
{
    wxa_status_t sa;
    wxs_status_t sb;
    (void)wxa_problem_init(&pa);
    (void)wxs_problem_init(&pb);
    pa.frame = WXA_FRAME_LOCAL;
    pb.frame = WXS_FRAME_LOCAL;
    pa.target.y = 200000.0;
    pb.target.y = 200000.0;
    pa.n_forecasts = 1u;
    pb.n_forecasts = 1u;
    sa = wxa_plan(&pa, &wa, &ra);
    sb = wxs_plan(&pb, &wb, &rb);
    printf("spec %s (%s): %s, n %u, cost %.3f | spec %s (%s): %s, n %u, cost %.3f\n", WXA_SPEC_NAME, wxa_spec_digest(),
           wxa_status_name(sa), ra.n, ra.cost, WXS_SPEC_NAME, wxs_spec_digest(), wxs_status_name(sb), rb.n, rb.cost);
    return ((sa == WXA_OK) && (sb == WXS_OK) && (ra.cost == rb.cost) && (WXA_MAX_GRID_SIDE != WXS_MAX_GRID_SIDE)) ? 0 : 1;
}
