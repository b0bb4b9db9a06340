/**
 * @file replay_main.c
 * @brief Runs the fuzz target once on each file named on the command line,
 *        without libFuzzer (gcc or clang, under ASan + UBSan). Used by
 *        tests/core/test_fuzz_regressions.py to replay the seed corpus and every
 *        saved crash input. Exit status 0 only if every file was read and
 *        replayed; a contract violation traps, a sanitizer error aborts.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "wxa_planner.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

extern unsigned long wxa_fuzz_inputs;
extern unsigned long wxa_fuzz_status[WXA_STATUS_COUNT];
extern unsigned long wxa_fuzz_replans;
extern int32_t wxa_fuzz_first_status;

#define REPLAY_MAX_BYTES (1u << 20)

static uint8_t buf[REPLAY_MAX_BYTES];

int main(int argc, char **argv)
{
    int i;
    int k;
    int bad = 0;
    int replayed = 0;
    for (i = 1; i < argc; i++) {
        FILE *f = fopen(argv[i], "rb");
        size_t n;
        if (f == NULL) {
            fprintf(stderr, "replay: cannot open %s\n", argv[i]);
            bad = 1;
            continue;
        }
        n = fread(buf, 1u, sizeof buf, f);
        if ((ferror(f) != 0) || (fgetc(f) != EOF)) {
            fprintf(stderr, "replay: cannot read %s (or larger than %u bytes)\n", argv[i], REPLAY_MAX_BYTES);
            bad = 1;
            fclose(f);
            continue;
        }
        fclose(f);
        printf("replay: %s (%zu bytes) ...", argv[i], n);
        fflush(stdout);
        (void)LLVMFuzzerTestOneInput(buf, n);
        printf(" %s\n", (wxa_fuzz_first_status < 0) ? "no-plan" : wxa_status_name(wxa_fuzz_first_status));
        replayed++;
    }
    printf("replayed %d inputs, %lu replans; statuses:", replayed, wxa_fuzz_replans);
    for (k = 0; k < WXA_STATUS_COUNT; k++) {
        if (wxa_fuzz_status[k] != 0u) {
            printf(" %s=%lu", wxa_status_name(k), wxa_fuzz_status[k]);
        }
    }
    printf("\n");
    return (bad != 0) ? 2 : 0;
}
