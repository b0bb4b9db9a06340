/* The generated headers compile clean as C++11/17 (-Wall -Wextra -Wpedantic -Wold-style-cast
 * -Wuseless-cast -Werror) and the core links into a C++ program. Built by `make test-cxx`. */
#include <cstdio>
#include <cstring>
#include <type_traits>

#include "wxa_config.h"
#include "wxa_planner.h"

static_assert(std::is_same<decltype(WXA_OK + 0), int>::value, "status literals are int");
static_assert(WXA_OK == 0 && WXA_E_NULL_POINTER == 1, "status codes");
static_assert(WXA_MAX_GRID_SIDE % 2u == 1u, "odd grid side");

static wxa_problem_t pb;
static wxa_workspace_t ws;
static wxa_result_t res;

int main()
{
    wxa_status_t st = wxa_problem_init(&pb);
    const wxa_status_t nul = wxa_plan(nullptr, &ws, &res);
    pb.frame = WXA_FRAME_LOCAL;
    pb.source.x = 0.0;
    pb.source.y = 0.0;
    pb.target.x = 0.0;
    pb.target.y = 100000.0;
    pb.n_forecasts = 1u;
    if (st == WXA_OK) {
        st = wxa_plan(&pb, &ws, &res);
    }
    std::printf("C++ (%ld): %s, null -> %s, n %u, spec %s\n", __cplusplus, wxa_status_name(st),
                wxa_status_name(nul), res.n, WXA_SPEC_NAME);
    return ((st == WXA_OK) && (nul == WXA_E_NULL_POINTER) && (std::strcmp(wxa_spec_digest(), WXA_SPEC_DIGEST) == 0)) ? 0 : 1;
}
