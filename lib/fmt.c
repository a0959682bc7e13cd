/*
 * fmt.c: locale-independent number text.
 *
 * snprintf and strtod follow LC_NUMERIC, which a program may have set to a
 * locale with a decimal comma. Both are run here under a private "C"
 * locale made current for this thread only (POSIX uselocale), so the
 * caller's locale and other threads are untouched.
 */
#include <langinfo.h>
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

static locale_t c_locale_enter(locale_t *old)
{
    locale_t c = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    *old = c ? uselocale(c) : (locale_t)0;
    return c;
}

static void c_locale_leave(locale_t c, locale_t old)
{
    if (c) {
        uselocale(old);
        freelocale(c);
    }
}

static int fmt_put(char *buf, size_t size, const char *q, int n)
{
    if ((size_t)n < size) {
        memcpy(buf, q, (size_t)n);
        buf[n] = 0;
    } else {
        memcpy(buf, q, size - 1);
        buf[size - 1] = 0;
    }
    return n;
}

/* An integer below 1e15 in magnitude: the text "%.15g" gives, without
 * printf (emitters print thousands of small integers). */
static int fmt_integer(char *buf, size_t size, double v)
{
    char tmp[24], *e = tmp + sizeof(tmp), *q = e;
    unsigned long long u = (unsigned long long)(v < 0 ? -v : v);
    int neg = v < 0 || (v == 0 && 1 / v < 0), n;
    do {
        *--q = (char)('0' + u % 10);
        u /= 10;
    } while (u);
    if (neg)
        *--q = '-';
    n = (int)(e - q);
    return fmt_put(buf, size, q, n);
}

/* A value that is m / 10^d for an integer m below 1e15 and the smallest
 * such d, at least 1e-4 in magnitude: the text "%.15g" gives, without
 * printf, or -1. Since m < 2^53 and 10^d are exact, m / 10^d is the
 * correctly rounded value of the decimal m e-d, so the text reads back to
 * v; it has at most 15 significant digits and lies within half an ulp of
 * v, far closer than half a unit of the 15th digit, so rounding v to 15
 * digits gives the same digits, and %g prints them in fixed notation
 * (exponent -4 to 14) with the trailing zeros removed. */
static int fmt_decimal(char *buf, size_t size, double v)
{
    static const double p10[18] = { 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9,
                                     1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17 };
    static const unsigned long long u10[18] = {
        1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull, 10000000ull,
        100000000ull, 1000000000ull, 10000000000ull, 100000000000ull, 1000000000000ull,
        10000000000000ull, 100000000000000ull, 1000000000000000ull, 10000000000000000ull,
        100000000000000000ull };
    double a = v < 0 ? -v : v, mv;
    unsigned long long m, ip, fp;
    char tmp[48], *q = tmp + sizeof(tmp);
    int d, k;
    if (!(a >= 1e-4 && a < 1e15))
        return -1;
    for (d = 1; d < 18; d++) {
        mv = a * p10[d];
        if (mv >= 1e15)
            return -1;
        m = (unsigned long long)(mv + 0.5);
        if ((double)m / p10[d] == a)
            break;
    }
    if (d == 18 || m < u10[d] / 10000)
        return -1; /* below 1e-4 as a decimal: %g prints an exponent */
    ip = m / u10[d];
    fp = m % u10[d];
    if (!fp)
        return -1; /* an integer: not here */
    for (k = 0; k < d; k++) {
        *--q = (char)('0' + fp % 10);
        fp /= 10;
    }
    *--q = '.';
    do {
        *--q = (char)('0' + ip % 10);
        ip /= 10;
    } while (ip);
    if (v < 0)
        *--q = '-';
    /* the smallest d has a last digit that is not 0 */
    return tmp[sizeof(tmp) - 1] == '0' ? -1 : fmt_put(buf, size, q, (int)(tmp + sizeof(tmp) - q));
}

int ta_fmt_double(char *buf, size_t size, double v)
{
    locale_t old = (locale_t)0, c = (locale_t)0;
    const char *radix;
    int prec, n = 0;
    if (!buf || !size)
        return 0;
    if (v != v)
        return snprintf(buf, size, "nan");
    if (v - v != 0)
        return snprintf(buf, size, v < 0 ? "-inf" : "inf");
    if (v > -1e15 && v < 1e15 && v == (double)(long long)v)
        return fmt_integer(buf, size, v);
    if ((n = fmt_decimal(buf, size, v)) >= 0)
        return n;
    /* printf and strtod read only the radix character from LC_NUMERIC
     * (no grouping without the ' flag): a '.' needs no private locale */
    radix = nl_langinfo(RADIXCHAR);
    if (!radix || strcmp(radix, "."))
        c = c_locale_enter(&old);
    for (prec = 15; prec <= 17; prec++) {
        n = snprintf(buf, size, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            break;
    }
    c_locale_leave(c, old);
    return n;
}

int ta_parse_double(const char *s, double *out, const char **end)
{
    locale_t old, c;
    char *e;
    double v;
    if (!s || !out)
        return TA_ERR_INVAL;
    c = c_locale_enter(&old);
    v = strtod(s, &e);
    c_locale_leave(c, old);
    if (e == s)
        return TA_ERR_INVAL;
    *out = v;
    if (end)
        *end = e;
    return 0;
}

int ta_is_ident(const char *s, size_t max)
{
    size_t n = strlen(s), i;
    if (n < 1 || n > max || !((s[0] >= 'A' && s[0] <= 'Z') || (s[0] >= 'a' && s[0] <= 'z')))
        return 0;
    for (i = 1; i < n; i++) {
        char c = s[i];
        if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
              c == '_'))
            return 0;
    }
    return 1;
}
