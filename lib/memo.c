/*
 * memo.c: the emitters' memo (see memo.h).
 */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "memo.h"

/* Bounds: a long animation of a large program keeps its first plans; what
 * is not stored is recomputed. */
#define MEMO_BUCKETS 64
#define MEMO_MAX_ENTRIES 1024
#define MEMO_MAX_BYTES ((size_t)16 << 20)

struct memo_entry {
    struct memo_entry *next;
    uint64_t hash;
    uint32_t kind;
    size_t klen, vlen;
    unsigned char data[]; /* key, then value */
};

struct ta_memo {
    pthread_mutex_t lock;
    long refs;
    size_t nentries, bytes, hits;
    int verify;
    struct memo_entry *bucket[MEMO_BUCKETS];
};

/* Over the kind and the key, eight bytes a step (keys run to tens of
 * kilobytes), then the tail; a multiply-xorshift mix. */
static uint64_t memo_hash(uint32_t kind, const unsigned char *k, size_t n)
{
    uint64_t h = 14695981039346656037u ^ kind, w;
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        memcpy(&w, k + i, 8);
        h = (h ^ w) * 0x9e3779b97f4a7c15u;
        h ^= h >> 29;
    }
    for (; i < n; i++)
        h = (h ^ k[i]) * 1099511628211u;
    h ^= h >> 32;
    return h;
}

struct ta_memo *ta_memo_new(void)
{
    struct ta_memo *m = calloc(1, sizeof(*m));
    if (!m)
        return NULL;
    if (pthread_mutex_init(&m->lock, NULL)) {
        free(m);
        return NULL;
    }
    m->refs = 1;
    return m;
}

struct ta_memo *ta_memo_ref(struct ta_memo *m)
{
    if (!m)
        return NULL;
    pthread_mutex_lock(&m->lock);
    m->refs++;
    pthread_mutex_unlock(&m->lock);
    return m;
}

void ta_memo_unref(struct ta_memo *m)
{
    long left;
    size_t b;
    if (!m)
        return;
    pthread_mutex_lock(&m->lock);
    left = --m->refs;
    pthread_mutex_unlock(&m->lock);
    if (left)
        return;
    for (b = 0; b < MEMO_BUCKETS; b++)
        while (m->bucket[b]) {
            struct memo_entry *e = m->bucket[b];
            m->bucket[b] = e->next;
            free(e);
        }
    pthread_mutex_destroy(&m->lock);
    free(m);
}

static struct memo_entry *find(struct ta_memo *m, uint64_t h, uint32_t kind, const void *key,
                               size_t klen)
{
    struct memo_entry *e;
    for (e = m->bucket[h % MEMO_BUCKETS]; e; e = e->next)
        if (e->hash == h && e->kind == kind && e->klen == klen && !memcmp(e->data, key, klen))
            return e;
    return NULL;
}

int ta_memo_get(struct ta_memo *m, uint32_t kind, const void *key, size_t klen, void *val,
                size_t vlen)
{
    struct memo_entry *e;
    uint64_t h;
    int hit = 0;
    if (!m || !key || !val)
        return 0;
    h = memo_hash(kind, key, klen);
    pthread_mutex_lock(&m->lock);
    e = find(m, h, kind, key, klen);
    if (e && e->vlen == vlen) {
        memcpy(val, e->data + klen, vlen);
        m->hits++;
        hit = 1;
    }
    pthread_mutex_unlock(&m->lock);
    return hit;
}

int ta_memo_get_copy(struct ta_memo *m, uint32_t kind, const void *key, size_t klen, void **val,
                     size_t *vlen)
{
    struct memo_entry *e;
    uint64_t h;
    int hit = 0;
    if (val)
        *val = NULL;
    if (vlen)
        *vlen = 0;
    if (!m || !key || !val || !vlen)
        return 0;
    h = memo_hash(kind, key, klen);
    pthread_mutex_lock(&m->lock);
    e = find(m, h, kind, key, klen);
    if (e && (*val = malloc(e->vlen + 1))) {
        memcpy(*val, e->data + klen, e->vlen);
        *vlen = e->vlen;
        m->hits++;
        hit = 1;
    }
    pthread_mutex_unlock(&m->lock);
    return hit;
}

void ta_memo_put(struct ta_memo *m, uint32_t kind, const void *key, size_t klen, const void *val,
                 size_t vlen)
{
    struct memo_entry *e;
    uint64_t h;
    size_t sz;
    if (!m || !key || !val || klen > MEMO_MAX_BYTES || vlen > MEMO_MAX_BYTES - klen)
        return;
    sz = sizeof(*e) + klen + vlen;
    h = memo_hash(kind, key, klen);
    pthread_mutex_lock(&m->lock);
    if (m->nentries < MEMO_MAX_ENTRIES && m->bytes + sz <= MEMO_MAX_BYTES &&
        !find(m, h, kind, key, klen) && (e = malloc(sz))) {
        e->hash = h;
        e->kind = kind;
        e->klen = klen;
        e->vlen = vlen;
        memcpy(e->data, key, klen);
        memcpy(e->data + klen, val, vlen);
        e->next = m->bucket[h % MEMO_BUCKETS];
        m->bucket[h % MEMO_BUCKETS] = e;
        m->nentries++;
        m->bytes += sz;
    }
    pthread_mutex_unlock(&m->lock);
}

void ta_memo_stats(struct ta_memo *m, size_t *entries, size_t *hits)
{
    size_t e = 0, h = 0;
    if (m) {
        pthread_mutex_lock(&m->lock);
        e = m->nentries;
        h = m->hits;
        pthread_mutex_unlock(&m->lock);
    }
    if (entries)
        *entries = e;
    if (hits)
        *hits = h;
}

void ta_memo_set_verify(struct ta_memo *m, int on)
{
    if (!m)
        return;
    pthread_mutex_lock(&m->lock);
    m->verify = on;
    pthread_mutex_unlock(&m->lock);
}

int ta_memo_verify(struct ta_memo *m)
{
    int v = 0;
    if (m) {
        pthread_mutex_lock(&m->lock);
        v = m->verify;
        pthread_mutex_unlock(&m->lock);
    }
    return v;
}
