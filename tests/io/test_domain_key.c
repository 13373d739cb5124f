/* a domain run's checkpoint key names its inputs: a resume must not reuse the points of another
 * beam. Each parameter changes the key, and so do a table file's path however long and its
 * content (a profile edited between the run and its resume) */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "beamrider.h"
#include "check.h"

static void key_of(const struct br_params *p, char key[64]) { br_domain_key(p, "map", key, 64); }

static void write_table(const char *path, const char *text)
{
    FILE *fp = fopen(path, "w");
    if (!fp) {
        printf("FAIL: cannot write %s\n", path);
        exit(1);
    }
    fputs(text, fp);
    fclose(fp);
}

int main(void)
{
    char dir[] = "/tmp/beamrider-key-XXXXXX";
    if (!mkdtemp(dir)) return 1;
    /* a path longer than 64 characters, twice, differing only at its end */
    char a[512], b[512];
    snprintf(a, sizeof a,
             "%s/a-profile-with-a-name-long-enough-to-pass-sixty-four-characters-1.tab", dir);
    snprintf(b, sizeof b,
             "%s/a-profile-with-a-name-long-enough-to-pass-sixty-four-characters-2.tab", dir);
    write_table(a, "0 1\n0.1 0.5\n0.2 0\n");
    write_table(b, "0 1\n0.1 0.5\n0.2 0\n");

    struct br_params p = br_params_default();
    snprintf(p.beam, sizeof p.beam, "table");
    snprintf(p.beam_table, sizeof p.beam_table, "%s", a);
    char k0[64], k1[64];
    key_of(&p, k0);
    key_of(&p, k1);
    CHECK(!strcmp(k0, k1), "the same inputs, the same key");

    struct br_params q = p;
    snprintf(q.beam_table, sizeof q.beam_table, "%s", b);
    key_of(&q, k1);
    CHECK(strcmp(k0, k1), "another table file (paths alike in their first 64 characters)");

    write_table(a, "0 1\n0.1 0.6\n0.2 0\n");
    key_of(&p, k1);
    CHECK(strcmp(k0, k1), "the table file's content changed");

    q = p;
    snprintf(q.optics_table, sizeof q.optics_table, "%s", b);
    key_of(&p, k0);
    key_of(&q, k1);
    CHECK(strcmp(k0, k1), "an optics table");

    /* the new numbers, each by a rounding */
    const char *names[] = {"beam_waist", "ring_radius", "beam_tilt_x",    "power_mod_hz",
                           "jitter_rms", "diffuse",     "emissivity_back"};
    for (int i = 0; i < 7; i++) {
        q = p;
        char v[64];
        br_params_format(&q, names[i], v, sizeof v);
        double x = strtod(v, NULL);
        br_params_set_value(&q, names[i], x == 0 ? 0.25 : nextafter(x, 1e9), NULL);
        key_of(&q, k1);
        CHECK(strcmp(k0, k1), names[i]);
    }
    unlink(a);
    unlink(b);
    rmdir(dir);
    return check_summary();
}
