/*
 * memo.h: results an emitter computed once and may reuse, shared by a
 * program and every program folded from it.
 *
 * An animation is emitted frame by frame from programs folded at each
 * frame's time; their structure is usually the same, and so is what an
 * emitter decides from structure alone (the POV-Ray chain plans, a search
 * over thousands of candidate plans). An entry maps a key that holds every
 * input of such a decision to its result, so a hit gives exactly the bytes
 * the computation would: the output never depends on what is cached.
 *
 * Programs stay immutable to their users: the memo has its own lock, and
 * any number of threads may emit from programs that share one.
 */
#ifndef TA_MEMO_H
#define TA_MEMO_H

#include <stddef.h>
#include <stdint.h>

struct ta_memo;

/* A new, empty memo, or NULL when out of memory (callers then work
 * without one: every call below accepts NULL). */
struct ta_memo *ta_memo_new(void);
/* Another reference to `m` (a folded program shares its parent's). */
struct ta_memo *ta_memo_ref(struct ta_memo *m);
/* Drops a reference; the last frees the memo. */
void ta_memo_unref(struct ta_memo *m);

/* Copies the result stored under (kind, key) to `val` when it exists and
 * has exactly `vlen` bytes: returns 1 then, 0 otherwise. */
int ta_memo_get(struct ta_memo *m, uint32_t kind, const void *key, size_t klen, void *val,
                size_t vlen);
/* The same for a result of any length: a copy in *val (malloc'ed, one
 * byte more, for the caller to free) of *vlen bytes; returns 1, or 0 with
 * *val NULL when there is none (or no memory for the copy). */
int ta_memo_get_copy(struct ta_memo *m, uint32_t kind, const void *key, size_t klen, void **val,
                     size_t *vlen);
/* Stores a result under (kind, key), unless one is there or the memo is
 * full (a bounded number of entries and bytes: then nothing is stored). */
void ta_memo_put(struct ta_memo *m, uint32_t kind, const void *key, size_t klen, const void *val,
                 size_t vlen);

/* The number of entries and of hits so far (for tests); 0 for NULL. */
void ta_memo_stats(struct ta_memo *m, size_t *entries, size_t *hits);

/* For tests: whether a user of a hit should also compute the result
 * and fail when the two differ (a key that misses an input). */
void ta_memo_set_verify(struct ta_memo *m, int on);
int ta_memo_verify(struct ta_memo *m);

/* Kinds of entries. */
enum { TA_MEMO_POV_CHAIN = 1, TA_MEMO_POV_HELPERS, TA_MEMO_EXPAND_FN };

#endif /* TA_MEMO_H */
