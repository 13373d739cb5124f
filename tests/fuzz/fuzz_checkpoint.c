/* fuzz target: resuming a domain map from a checkpoint. The input is the content of a
 * checkpoint file of this rank; br_checkpoint_open with resume loads it (through the public
 * API only, so the harness outlives changes to the format). A load must succeed or fail with a
 * status and a message; after a load a finished point is appended, and the file, resumed
 * again, must load what it held plus that point. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "beamrider.h"
#include "fuzz_dir.h"

/* the key the seeds were written with (checkpoint_seeds.c) */
#define FUZZ_KEY "0123456789abcdef"

static void check_error(enum br_status s, const struct br_error *err,
                        const struct br_checkpoint *ck)
{
    char detail[1400];
    snprintf(detail, sizeof detail, "status %d: %s", (int)s, err->message);
    if (s != BR_ERR_INPUT && s != BR_ERR_IO && s != BR_ERR_NOMEM)
        fuzz_fail("unexpected status from br_checkpoint_open", detail);
    if (err->status != s) fuzz_fail("error record's status differs", detail);
    if (!err->message[0]) fuzz_fail("rejection without a message", detail);
    if (ck) fuzz_fail("a refused checkpoint was opened", detail);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *dir = fuzz_dir();
    fuzz_clear(dir);
    fuzz_write(dir, "domain.ckpt.0", data, size);

    struct br_domain_cache *cache;
    if (br_domain_cache_create(2, &cache, NULL)) return 0;
    struct br_checkpoint *ck = NULL;
    struct br_error err;
    int loaded = -1;
    enum br_status s =
        br_checkpoint_open(dir, "domain.ckpt", 0, FUZZ_KEY, 1, cache, &loaded, &ck, &err);
    if (s) {
        check_error(s, &err, ck);
        br_domain_cache_free(cache);
        return 0;
    }
    if (!ck || loaded < 0) fuzz_fail("an open checkpoint without a count", NULL);

    /* a fresh start next to this rank's file must refuse */
    struct br_checkpoint *fresh = NULL;
    int none = -1;
    s = br_checkpoint_open(dir, "domain.ckpt", 0, FUZZ_KEY, 0, cache, &none, &fresh, &err);
    if (s != BR_ERR_INPUT || fresh) fuzz_fail("a fresh start overwrote a checkpoint", NULL);

    const struct br_domain_point pt = {{0.0123, -0.0456, 0.0}, BR_FELL_OVER, 12.5};
    if (br_checkpoint_append(ck, &pt, &err)) fuzz_fail("an append failed", err.message);
    br_checkpoint_close(ck, 0);

    /* what this process appended must resume, and nothing that loaded before may be lost */
    struct br_domain_cache *again;
    if (br_domain_cache_create(2, &again, NULL)) return 0;
    int reloaded = -1;
    s = br_checkpoint_open(dir, "domain.ckpt", 0, FUZZ_KEY, 1, again, &reloaded, &ck, &err);
    if (s) fuzz_fail("a checkpoint appended to no longer resumes", err.message);
    if (reloaded != loaded + 1) {
        char d[80];
        snprintf(d, sizeof d, "loaded %d, then %d after one append", loaded, reloaded);
        fuzz_fail("resume after an append lost or invented points", d);
    }
    br_checkpoint_close(ck, 1);
    br_domain_cache_free(again);
    br_domain_cache_free(cache);
    return 0;
}
