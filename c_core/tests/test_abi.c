/* WXA-REQ-035: a caller compiled against the "small" headers linked with the "default" library gets
 * WXA_E_ABI_MISMATCH from every struct-taking entry point and no write past its (small) storage.
 * Built by `make test-abi` under ASan + UBSan: -Ic_core/generated/small, the default core's object. */
#include <stdio.h>
#include <string.h>

#include "wxa_planner.h"

static unsigned g_fail = 0u;
#define CHECK(cond)                                                    \
    do {                                                               \
        if (!(cond)) {                                                 \
            printf("FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond);     \
            g_fail++;                                                  \
        }                                                              \
    } while (0)

static wxa_problem_t pb;
static wxa_workspace_t ws;
static wxa_result_t res;
static wxa_weather_t scans[2];
static wxa_weather_t out[WXA_MAX_FORECASTS];

int main(void)
{
    wxa_params_t prm;
    wxa_forecast_params_t fp;
    wxa_error_t fe;
    wxa_point_t a = {9.0, 47.0};
    wxa_point_t b = {10.0, 48.0};
    wxa_point_t c;
    memset(&pb, 0xA5, sizeof pb);
    memset(&res, 0x5A, sizeof res);
    memset(&fp, 0, sizeof fp);
    CHECK(wxa_problem_init(&pb) == WXA_E_ABI_MISMATCH);
    CHECK(pb.frame == 0xA5A5A5A5u);                      /* untouched */
    CHECK(wxa_params_default(&prm) == WXA_E_ABI_MISMATCH);
    CHECK(wxa_plan(&pb, &ws, &res) == WXA_E_ABI_MISMATCH);
    CHECK(res.status == 0x5A5A5A5A);                     /* untouched: not even the status is written */
    memset(&fe, 0x5A, sizeof fe);
    CHECK(wxa_forecast(&scans[0], &scans[1], &fp, out, &fe) == WXA_E_ABI_MISMATCH);
    CHECK(fe.field == 0x5A5A5A5Au);                      /* untouched */
    CHECK(wxa_project(&a, &b, &a, &c) == WXA_E_ABI_MISMATCH);
    CHECK(wxa_unproject(&a, &b, &a, &c) == WXA_E_ABI_MISMATCH);
    CHECK(strcmp(wxa_status_name(WXA_E_ABI_MISMATCH), "abi_mismatch") == 0);
    printf("ABI check: spec %s headers against the library of spec digest %s: %s\n", WXA_SPEC_NAME, wxa_spec_digest(),
           (g_fail == 0u) ? "abi_mismatch everywhere, nothing written" : "FAILED");
    return (g_fail == 0u) ? 0 : 1;
}
