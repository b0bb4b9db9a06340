/**
 * @file sa_canary.c
 * @brief Seeded defects for the static-analysis evidence check: every line
 *        marked CANARY holds a defect that each analyzer must report. If an
 *        analyzer (or its configuration) stops seeing them, the check fails,
 *        so a clean report on the planner cannot come from a blind tool.
 *        Not part of the product; never linked.
 */
#include <stddef.h>
#include <stdint.h>

int32_t canary_null(const int32_t *p);
int32_t canary_uninit(uint32_t k);
int32_t canary_index(uint32_t k);

int32_t canary_null(const int32_t *p)
{
    int32_t v = 0;
    if (p == NULL) {
        v = *p; /* CANARY: NULL dereference */
    }
    return v;
}

int32_t canary_uninit(uint32_t k)
{
    int32_t v;
    if (k > 3u) {
        v = 1;
    }
    return v; /* CANARY: uninitialized value returned when k <= 3 */
}

int32_t canary_index(uint32_t k)
{
    int32_t a[4] = { 0, 1, 2, 3 };
    int32_t r = 0;
    if (k == 4u) {
        r = a[k]; /* CANARY: read one past the end of a[4] */
    }
    return r;
}
