/* the fast number formatting against the C library's printf, byte for byte: the memo's files
 * are written with "% .12e", the CSV with "%.15g" */
#include <stdint.h>
#include <string.h>

#include "check.h"
#include "io/io.h"

static uint64_t state = 88172645463325252ULL;
static uint64_t next(void)
{
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
}

static int same(double x, int *fails)
{
    char a[64], b[64];
    int ok = 1;
    br_format_e(a, x, 12, 1);
    snprintf(b, sizeof b, "% .12e", x);
    if (strcmp(a, b)) ok = 0;
    br_format_g(a, x, 15);
    snprintf(b, sizeof b, "%.15g", x);
    if (strcmp(a, b)) ok = 0;
    for (int p = 1; p <= 17; p += 4) {
        br_format_g(a, x, p);
        snprintf(b, sizeof b, "%.*g", p, x);
        if (strcmp(a, b)) ok = 0;
        br_format_e(a, x, p - 1, 0);
        snprintf(b, sizeof b, "%.*e", p - 1, x);
        if (strcmp(a, b)) ok = 0;
    }
    if (!ok && (*fails)++ < 5) printf("differs at %a (%.17g): ours %s, printf %s\n", x, x, a, b);
    return ok;
}

int main(void)
{
    int fails = 0, checked = 0;
    /* any bit pattern (every exponent, subnormals, NaN and infinities among them) */
    for (int i = 0; i < 100000; i++) {
        uint64_t u = next();
        double x;
        memcpy(&x, &u, sizeof x);
        same(x, &fails);
        checked++;
    }
    /* the magnitudes a run writes, and numbers with few digits (exact ties, round decades) */
    for (int i = 0; i < 100000; i++) {
        double x = ldexp((double)(next() >> 11), -53) * pow(10.0, (double)(next() % 40) - 25.0);
        same(i % 2 ? x : -x, &fails);
        double y = (double)(int64_t)(next() % 2000001 - 1000000) / pow(10.0, (double)(next() % 8));
        same(y, &fails);
        checked += 2;
    }
    const double special[] = {0.0, -0.0, 1.0, -1.0, 0.5, 0.125, 1e15, 1e-5, 9.9999999999999995e-5,
                              999999999999999.5, 0.1, 2.5, 1e308, 5e-324, 2.2250738585072014e-308};
    for (unsigned i = 0; i < sizeof special / sizeof special[0]; i++) same(special[i], &fails);
    CHECK(fails == 0, "identical to printf for every number tried (300 000 and the specials)");
    CHECK(checked == 300000, "all of them tried");
    return check_summary();
}
