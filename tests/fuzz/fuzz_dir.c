/* the harnesses' private scratch directory and the checks they share */
#include "fuzz_dir.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "beamrider.h"

static char dir_path[256];

static void remove_dir(void)
{
    if (!dir_path[0]) return;
    fuzz_clear(dir_path);
    rmdir(dir_path);
}

const char *fuzz_dir(void)
{
    if (dir_path[0]) return dir_path;
    const char *tmp = getenv("TMPDIR");
    snprintf(dir_path, sizeof dir_path, "%s/beamrider-fuzz.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(dir_path)) {
        perror("fuzz: mkdtemp");
        abort();
    }
    atexit(remove_dir);
    return dir_path;
}

void fuzz_write(const char *dir, const char *name, const void *data, size_t size)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *fp = fopen(path, "wb");
    if (!fp || (size && fwrite(data, 1, size, fp) != size) || fclose(fp) != 0) {
        perror("fuzz: write");
        abort();
    }
}

void fuzz_clear(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        char path[512];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (unlink(path) != 0) { /* a directory of the harness's own */
            fuzz_clear(path);
            rmdir(path);
        }
    }
    closedir(d);
}

void fuzz_fail(const char *what, const char *detail)
{
    fprintf(stderr, "fuzz finding: %s: %s\n", what, detail ? detail : "");
    abort();
}

int fuzz_finite_row(void *ctx, const struct br_model *m, const struct br_sample *s)
{
    (void)ctx;
    (void)m;
    const double v[] = {s->t,        s->vehicle_cm[0], s->vehicle_cm[1], s->vehicle_cm[2],
                        s->hinge[0], s->hinge[1],      s->hinge_rate[0], s->hinge_rate[1],
                        s->slider,   s->slider_rate,   s->flux,          s->tilt};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i])) {
            char d[64];
            snprintf(d, sizeof d, "column %zu at t = %g", i, s->t);
            fuzz_fail("non-finite output row", d);
        }
    for (int i = 0; i < s->state->n; i++)
        if (!isfinite(s->state->x[i])) fuzz_fail("non-finite state in an output row", NULL);
    return 0;
}
