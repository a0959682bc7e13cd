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
    if ((size_t)n < size) {
        memcpy(buf, q, (size_t)n);
        buf[n] = 0;
    } else {
        memcpy(buf, q, size - 1);
        buf[size - 1] = 0;
    }
    return n;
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
