/* numbers as text, fast: the C library's "%.Ne" and "%.Ng" byte for byte, at a fraction of
 * their cost. The digits come from one extended-precision product x 10^k, whose error is
 * bounded; when that bound leaves the rounding in doubt (a near-tie, ~1e-3 of cases) the C
 * library decides. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "io.h"

/* 10^0 .. 10^27, exact in the 64-bit significand of long double */
static const long double exact_pow10[28] = {
    1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,  1e8L,  1e9L,
    1e10L, 1e11L, 1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L,
    1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L};

/* |x| 10^k, and the number of roundings made computing it */
static long double scaled(double x, int k, int *roundings)
{
    long double v = fabsl((long double)x);
    int n = k < 0 ? -k : k;
    *roundings = 0;
    while (n > 0) {
        int step = n > 27 ? 27 : n;
        v = k < 0 ? v / exact_pow10[step] : v * exact_pow10[step];
        ++*roundings;
        n -= step;
    }
    return v;
}

/* the p significant digits (1 <= p <= 17) of finite non-zero x, rounded to nearest, as an
 * integer in [10^(p-1), 10^p), and the decimal exponent of the first; 0 when in doubt */
static int digits(double x, int p, uint64_t *d, int *e10)
{
    int e2;
    frexp(x, &e2);
    int e = (int)floor((e2 - 1) * 0.30102999566398120); /* floor(log10 |x|) or one below */
    for (int tries = 0; tries < 3; tries++) {
        int roundings;
        long double v = scaled(x, p - 1 - e, &roundings);
        if (v >= exact_pow10[p]) {
            e++;
            continue;
        }
        if (v < exact_pow10[p - 1]) {
            e--;
            continue;
        }
        long double whole = floorl(v), frac = v - whole;
        /* each rounding moves v by at most 2^-64 of it */
        long double doubt = v * (long double)(roundings + 1) * 0x1p-63L;
        if (fabsl(frac - 0.5L) <= doubt) return 0;
        uint64_t n = (uint64_t)whole + (frac > 0.5L);
        if (n == (uint64_t)exact_pow10[p]) { /* 9.99..95 rounds up to the next decade */
            n /= 10;
            e++;
        }
        *d = n;
        *e10 = e;
        return 1;
    }
    return 0;
}

/* the decimal digits of n, p of them, into s */
static void put_digits(char *s, uint64_t n, int p)
{
    for (int i = p - 1; i >= 0; i--) {
        s[i] = (char)('0' + n % 10);
        n /= 10;
    }
}

static char *put_exponent(char *s, int e)
{
    *s++ = 'e';
    *s++ = e < 0 ? '-' : '+';
    if (e < 0) e = -e;
    if (e >= 100) *s++ = (char)('0' + e / 100);
    *s++ = (char)('0' + e / 10 % 10);
    *s++ = (char)('0' + e % 10);
    return s;
}

int br_format_e(char *buf, double x, int prec, int space)
{
    uint64_t d;
    int e;
    if (x == 0.0 || !isfinite(x) || prec < 0 || prec > 16 || !digits(x, prec + 1, &d, &e))
        return snprintf(buf, 32, space ? "% .*e" : "%.*e", prec, x);
    char *s = buf;
    if (signbit(x)) *s++ = '-';
    else if (space) *s++ = ' ';
    char dig[17] = {0};
    put_digits(dig, d, prec + 1);
    *s++ = dig[0];
    if (prec > 0) {
        *s++ = '.';
        memcpy(s, dig + 1, (size_t)prec);
        s += prec;
    }
    s = put_exponent(s, e);
    *s = '\0';
    return (int)(s - buf);
}

int br_format_g(char *buf, double x, int prec)
{
    uint64_t d;
    int e;
    if (prec < 1) prec = 1;
    if (x == 0.0 || !isfinite(x) || prec > 17 || !digits(x, prec, &d, &e))
        return snprintf(buf, 40, "%.*g", prec, x);
    char dig[17] = {0}, *s = buf;
    put_digits(dig, d, prec);
    int n = prec; /* significant digits left after dropping trailing zeros */
    while (n > 1 && dig[n - 1] == '0') n--;
    if (signbit(x)) *s++ = '-';
    if (e < -4 || e >= prec) { /* d.ddd e+XX */
        *s++ = dig[0];
        if (n > 1) {
            *s++ = '.';
            memcpy(s, dig + 1, (size_t)(n - 1));
            s += n - 1;
        }
        s = put_exponent(s, e);
    } else if (e < 0) { /* 0.000ddd */
        *s++ = '0';
        *s++ = '.';
        for (int i = 0; i < -e - 1; i++) *s++ = '0';
        memcpy(s, dig, (size_t)n);
        s += n;
    } else { /* ddd.ddd */
        int whole = e + 1;
        memcpy(s, dig, (size_t)whole);
        s += whole;
        if (n > whole) {
            *s++ = '.';
            memcpy(s, dig + whole, (size_t)(n - whole));
            s += n - whole;
        }
    }
    *s = '\0';
    return (int)(s - buf);
}
