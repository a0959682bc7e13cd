/*
 * suggest.c: the closest known name to an unknown one, for the "did you
 * mean" of the scene-file loader and of the C API (effects, parameters,
 * choices, presets, emitters), so both suggest the same name for the same
 * mistake.
 */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "internal.h"

/* Longer names are never close to anything (and bound the row below). */
#define SUGGEST_MAX_NAME 64

/* Levenshtein distance (names are short; longer ones count as far). */
static size_t edit_distance(const char *a, const char *b)
{
    size_t row[SUGGEST_MAX_NAME + 1], la = strlen(a), lb = strlen(b), i, j;
    if (la > SUGGEST_MAX_NAME || lb > SUGGEST_MAX_NAME)
        return SIZE_MAX;
    for (j = 0; j <= lb; j++)
        row[j] = j;
    for (i = 1; i <= la; i++) {
        size_t diag = row[0];
        row[0] = i;
        for (j = 1; j <= lb; j++) {
            size_t up = row[j], best = diag + (a[i - 1] != b[j - 1]);
            if (up + 1 < best)
                best = up + 1;
            if (row[j - 1] + 1 < best)
                best = row[j - 1] + 1;
            diag = up;
            row[j] = best;
        }
    }
    return row[lb];
}

const char *ta_suggest(ta_name_at_fn at, const void *ctx, size_t n, const char *word)
{
    const char *best = NULL;
    size_t bestd = SIZE_MAX, i, lw = word ? strlen(word) : 0;
    if (!lw)
        return NULL;
    for (i = 0; i < n; i++) {
        const char *k = at(ctx, i);
        size_t d = edit_distance(word, k), lk = strlen(k);
        int prefix = (lw < lk && !strncmp(k, word, lw)) || (lk < lw && !strncmp(k, word, lk));
        if ((d <= 2 || prefix) && d < bestd) {
            best = k;
            bestd = d;
        }
    }
    return best;
}

void ta_suggest_hint(ta_name_at_fn at, const void *ctx, size_t n, const char *word, char *buf,
                     size_t size)
{
    const char *s = ta_suggest(at, ctx, n, word);
    size_t i, o;
    if (!size)
        return;
    if (s) {
        snprintf(buf, size, "; did you mean '%s'?", s);
        return;
    }
    o = (size_t)snprintf(buf, size, "; expected one of: ");
    for (i = 0; i < n && o < size; i++)
        o += (size_t)snprintf(buf + o, size - o, "%s%s", i ? ", " : "", at(ctx, i));
}
