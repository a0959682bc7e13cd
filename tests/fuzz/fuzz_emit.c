/*
 * fuzz_emit.c: a fuzz target over the emitter registry (emit.h) with
 * hostile requests.
 *
 *   bytes -> a program: a preset (ta_scene_load_preset) or a small scene
 *   from the input, with parameters exposed by key and name from the
 *   input (what `texanim emit --expose SECTION.N.KEY=NAME` does) ->
 *   up to FUZZ_EMITS calls of ta_emit, each with a backend, part, mode and
 *   options taken from the registry (or raw bytes), and a prefix, base
 *   name, image size and frame count from tables of good and bad values
 *   or from raw bytes.
 *
 * The backends are never named here (but "pov", whose text gets the
 * POV-Ray checks below): the registry says what exists, so the target
 * covers backends, parts and options added later.
 *
 * Contracts checked (abort when broken):
 *   - a failure leaves out->data NULL and len 0 and fills the error record;
 *     a request emit.h calls invalid (unknown backend or part, a mode that
 *     is neither exact nor native, an option not in the backend or not for
 *     the part, a malformed prefix or base name, a size or frame count out
 *     of range) fails, with the documented code when it has one fault;
 *   - a success is NUL-terminated text of its length, printable ASCII
 *     lines, the same bytes when asked again;
 *   - exposed names are identifiers ([A-Za-z][A-Za-z0-9_]*, <= 31) when
 *     ta_effect_expose takes them, and ta_emit_param_ident gives
 *     PREFIX_NAME identifiers;
 *   - POV-Ray text has no file I/O or shell-out: no #fopen, #fclose,
 *     #read, #write, #system (nor a "#" and spaces before them), #include
 *     only of "functions.inc" or of a file the backend writes
 *     (BASENAME + a part's suffix), no INI *_Command or shellout key, and
 *     everything it #declares, #locals or #macros starts with PREFIX_
 *     (but ntime, the documented input of the include).
 *
 * Work is bounded per input: at most FUZZ_EMITS emits (FUZZ_EMITS_LARGE
 * for programs over FUZZ_LARGE_NODES nodes), frames at most FUZZ_MAX_FRAMES
 * (the program's own count is replaced by it when larger), sizes at most
 * 256 a side unless out of range on purpose, and no further emit once
 * FUZZ_MAX_TEXT bytes were emitted.
 *
 * Built like fuzz_scene (tests/meson.build): a libFuzzer target with
 * clang, and with tests/fuzz/replay.c over tests/fuzz/corpus-emit/.
 */
#include <limits.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FUZZ_NAME "fuzz_emit"
#include "fuzz_input.h"

#include <texanim/texanim.h>
#include <texanim/loader.h>

#define FUZZ_EMITS 8
#define FUZZ_EMITS_LARGE 2
#define FUZZ_LARGE_NODES 256
#define FUZZ_MAX_FRAMES 64
#define FUZZ_MAX_SIZE 256
#define FUZZ_MAX_TEXT (4u << 20)
/* a fuzzed scene: enough for several effects, small enough to stay fast */
#define FUZZ_MAX_SCENE 4096
#define FUZZ_MAX_EXPOSE 4

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void log_fn(void *priv, enum ta_log_level level, const char *msg)
{
    (void)priv;
    (void)level;
    CHECK(msg != NULL);
    CHECK(strlen(msg) < 4096);
    /* one line (common.h): raw names must not break it */
    if (strchr(msg, '\n'))
        fprintf(stderr, "fuzz_emit: a log message of several lines: [%s]\n", msg);
    CHECK(!strchr(msg, '\n'));
}

/* Prefixes and base names worth trying besides raw bytes: good ones, the
 * longest good ones, one past them, and text that must never reach code. */
static const char *const prefixes[] = {
    "ta", "x", "A_b9", "abcdefghijklmnop", "abcdefghijklmnopq", "9a", "_a", "a-b", "if",
    "float", "function", "declare", "include", "color", "a\"b", "a b", "#include", "a\nb", "",
};
static const char *const basenames[] = {
    "texanim", "a.b", "x", "-a", ".a", "../x", "a/b", "a b", "a\"b", "",
    "0123456789012345678901234567890123456789012345678901234567890123",
    "01234567890123456789012345678901234567890123456789012345678901234",
    "functions.inc", "a;b", "a\\b",
};
static const char *const names[] = {
    "gain", "a", "A9_z", "abcdefghijklmnopqrstuvwxyz01234", "abcdefghijklmnopqrstuvwxyz012345",
    "", "1a", "_a", "a b", "a\"b", "a\nb", "ta_sn0", "if", "float", "declare", "#include",
};

static const char *pick(struct fz_in *in, const char *const *tab, size_t n, char *raw,
                        size_t rawsize, size_t rawmax)
{
    unsigned s = fz_u8(in);
    if (s == 0)
        return NULL;
    if (s >= 0xe0)
        return fz_str(in, raw, rawsize, rawmax);
    return tab[(s - 1) % n];
}

#define NELEM(a) (sizeof(a) / sizeof((a)[0]))

static int basename_ok(const char *s)
{
    size_t n = strlen(s), i;
    if (n < 1 || n > 64 || s[0] == '.' || s[0] == '-')
        return 0;
    for (i = 0; i < n; i++) {
        char c = s[i];
        if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
              c == '_' || c == '-' || c == '.'))
            return 0;
    }
    return 1;
}

/* Whether word w (n bytes) is one of the space-separated words of list. */
static int has_word(const char *list, const char *w, size_t n)
{
    const char *p = list;
    while (*p) {
        size_t k = strcspn(p, " ");
        if (k == n && !strncmp(p, w, n))
            return 1;
        p += k;
        p += strspn(p, " ");
    }
    return 0;
}

/* Exposes up to FUZZ_MAX_EXPOSE parameters of the scene's effects. */
static void expose_some(ta_scene *s, struct fz_in *in, unsigned count)
{
    unsigned k;
    for (k = 0; k < count; k++) {
        enum ta_effect_kind kind = (enum ta_effect_kind)(fz_u8(in) % TA_EFFECT_KIND_COUNT);
        size_t n = ta_scene_count(s, kind), idx = fz_u8(in);
        const struct ta_effect_info *info;
        char keyraw[40], nameraw[48], def[96];
        const char *key, *name;
        struct ta_error err;
        ta_effect *e;
        unsigned ks;
        int r;
        if (!n)
            continue;
        e = ta_scene_get(s, kind, idx % n);
        CHECK(e != NULL);
        info = ta_effect_info_of(e);
        CHECK(info != NULL);
        ks = fz_u8(in);
        if (ks >= 0xf0 || !info->nparams)
            key = fz_str(in, keyraw, sizeof(keyraw), 32);
        else
            key = info->params[ks % info->nparams].key;
        name = pick(in, names, NELEM(names), nameraw, sizeof(nameraw), 40);
        if (!name) {
            /* the CLI's default: EFFECT_KEY */
            snprintf(def, sizeof(def), "%s_%s", info->name, key);
            name = def;
        }
        memset(&err, 0, sizeof(err));
        r = ta_effect_expose(e, key, name, &err);
#ifdef FUZZ_TRACE
        fprintf(stderr, "expose %s.%s as '%s': %d\n", info->name, key, name, r);
#endif
        if (r < 0) {
            fz_check_error(r, &err);
            continue;
        }
        CHECK(r == 0);
        CHECK(fz_is_ident(name, 31));
    }
}

/* A POV-Ray directive at p (just after '#', spaces allowed between). */
static int directive_is(const char *p, const char *word)
{
    size_t n = strlen(word);
    while (*p == ' ' || *p == '\t')
        p++;
    return !strncmp(p, word, n) &&
           !((p[n] >= 'a' && p[n] <= 'z') || (p[n] >= 'A' && p[n] <= 'Z') ||
             (p[n] >= '0' && p[n] <= '9') || p[n] == '_');
}

/* An #include of a file the POV-Ray backend itself writes (or POV-Ray's
 * functions.inc): "BASENAME<suffix>" for one of its parts' suffixes. */
static int include_ok(const char *p, const char *basename)
{
    size_t k, bn = strlen(basename);
    while (*p == ' ' || *p == '\t')
        p++;
    p += strlen("include");
    while (*p == ' ' || *p == '\t')
        p++;
    if (*p != '"')
        return 0;
    p++;
    if (!strncmp(p, "functions.inc\"", 14))
        return 1;
    if (strncmp(p, basename, bn))
        return 0;
    p += bn;
    for (k = 0; k < ta_emitter_part_count("pov"); k++) {
        const char *suf = ta_emitter_part("pov", k)->suffix;
        size_t sn = strlen(suf);
        if (!strncmp(p, suf, sn) && p[sn] == '"')
            return 1;
    }
    return 0;
}

static int ci_contains(const char *t, const char *word)
{
    size_t n = strlen(word);
    for (; *t; t++) {
        size_t i;
        for (i = 0; i < n; i++) {
            char c = t[i];
            if (c >= 'A' && c <= 'Z')
                c = (char)(c - 'A' + 'a');
            if (c != word[i])
                break;
        }
        if (i == n)
            return 1;
    }
    return 0;
}

/* Whether position p of text t is inside a // comment. */
static int in_comment(const char *t, const char *p)
{
    const char *l = p;
    while (l > t && l[-1] != '\n')
        l--;
    for (; l + 1 < p; l++)
        if (l[0] == '/' && l[1] == '/')
            return 1;
    return 0;
}

static void check_pov(const char *t, const char *prefix, const char *basename)
{
    const char *p;
    size_t pn = strlen(prefix);
    for (p = strchr(t, '#'); p; p = strchr(p + 1, '#')) {
        const char *q = p + 1;
        CHECK(!directive_is(q, "fopen"));
        CHECK(!directive_is(q, "fclose"));
        CHECK(!directive_is(q, "read"));
        CHECK(!directive_is(q, "write"));
        CHECK(!directive_is(q, "system"));
        if (directive_is(q, "include"))
            CHECK(include_ok(q, basename));
        /* what the header's comments show a user writing in their scene
         * (#declare F = PREFIX_function(...)) names the user's own things */
        if ((directive_is(q, "declare") || directive_is(q, "local") || directive_is(q, "macro")) &&
            !in_comment(t, p)) {
            while (*q == ' ' || *q == '\t')
                q++;
            q += strcspn(q, " \t");
            while (*q == ' ' || *q == '\t')
                q++;
            /* ntime: the include's documented input (texanim(1)), which a
             * scene declares before including it */
            if (directive_is(q, "ntime"))
                continue;
            if (strncmp(q, prefix, pn) || q[pn] != '_')
                fprintf(stderr, "fuzz_emit: prefix %s: '%.40s'\n", prefix, p);
            CHECK(!strncmp(q, prefix, pn) && q[pn] == '_');
        }
    }
    /* the INI's shell-outs (Pre_Scene_Command and the like) */
    CHECK(!ci_contains(t, "_command"));
    CHECK(!ci_contains(t, "shellout"));
}

/* Printable ASCII lines: no raw input byte (or anything else) reaches the
 * text. */
static void check_text(const struct ta_text *t)
{
    size_t i;
    CHECK(t->data != NULL);
    CHECK(t->data[t->len] == 0);
    CHECK(strlen(t->data) == t->len);
    for (i = 0; i < t->len; i++) {
        unsigned char c = (unsigned char)t->data[i];
        CHECK(c == '\n' || c == '\t' || (c >= 0x20 && c < 0x7f));
    }
}

static int frames_of(struct fz_in *in, int own)
{
    static const int bad[] = { -1, TA_MAX_FRAMES + 1, INT_MIN, INT_MAX };
    unsigned s = fz_u8(in);
    if (s >= 0xf8)
        return bad[s % NELEM(bad)];
    s %= FUZZ_MAX_FRAMES + 1;
    /* 0 is the program's own count: asked for only when it is small */
    return s == 0 && own > FUZZ_MAX_FRAMES ? FUZZ_MAX_FRAMES : (int)s;
}

static int size_of(struct fz_in *in, int own)
{
    static const int bad[] = { -1, TA_MAX_IMAGE_SIZE + 1, INT_MIN, INT_MAX, TA_MAX_IMAGE_SIZE };
    unsigned s = fz_u8(in);
    if (s >= 0xf8)
        return bad[s % NELEM(bad)];
    s %= FUZZ_MAX_SIZE + 1;
    return s == 0 && own > FUZZ_MAX_SIZE ? FUZZ_MAX_SIZE : (int)s;
}

/* One request built from the input, emitted and checked; returns the
 * bytes emitted. */
static size_t emit_one(const ta_prog *p, struct fz_in *in)
{
    char rawb[40], rawp[40], rawo[80], rawpre[40], rawbase[80], opts[256] = "";
    struct ta_scene_settings st;
    struct ta_emit_params ep;
    struct ta_text t = { NULL, 0 }, t2 = { NULL, 0 };
    struct ta_error err;
    const struct ta_emit_part_info *pi = NULL;
    const char *prefix, *base;
    unsigned s, faults = 0, known = 1, exact = 1;
    int want = 0, r, m;
    size_t k, len;

    ta_prog_settings(p, &st);
    ta_emit_params_default(&ep);
    s = fz_u8(in);
    if (s == 0xff) {
        ep.backend = NULL;
        faults++, want = TA_ERR_INVAL, known = 0;
    } else if (s >= 0xf8) {
        ep.backend = fz_str(in, rawb, sizeof(rawb), 24);
    } else {
        ep.backend = ta_emitter_name(s % ta_emitter_count());
    }
    if (ep.backend && !ta_emitter_extension(ep.backend))
        faults++, want = TA_ERR_NOTFOUND, known = 0;

    s = fz_u8(in);
    if (s == 0xff || !known) {
        ep.part = NULL;
        if (known)
            pi = ta_emitter_part(ep.backend, 0);
    } else if (s >= 0xf8) {
        ep.part = fz_str(in, rawp, sizeof(rawp), 24);
        for (k = 0; k < ta_emitter_part_count(ep.backend); k++)
            if (!strcmp(ta_emitter_part(ep.backend, k)->name, ep.part))
                pi = ta_emitter_part(ep.backend, k);
        if (!pi)
            faults++, want = TA_ERR_NOTFOUND;
    } else {
        pi = ta_emitter_part(ep.backend, s % ta_emitter_part_count(ep.backend));
        ep.part = pi->name;
    }

    s = fz_u8(in);
    m = s >= 0xf0 ? (int)(signed char)fz_u8(in) : (int)(s & 1);
    ep.mode = (enum ta_emit_mode)m;
    if (m != TA_EMIT_EXACT && m != TA_EMIT_NATIVE)
        faults++, want = TA_ERR_INVAL;
    else if (known && !((ta_emitter_modes(ep.backend) >> m) & 1))
        faults++, want = TA_ERR_UNSUPPORTED;

    /* options: a subset of the backend's (some may not apply to the
     * part), or raw text */
    s = fz_u8(in);
    if (s == 0xff) {
        ep.options = fz_str(in, rawo, sizeof(rawo), 64);
        exact = 0; /* raw text may fail before any other fault */
    } else if (known) {
        static const char *const seps[] = { ",", " ", ", " };
        const char *sep = seps[fz_u8(in) % NELEM(seps)];
        int bad = 0;
        for (k = 0; k < ta_emitter_option_count(ep.backend) && k < 8; k++) {
            const char *o = ta_emitter_option(ep.backend, k)->name;
            if (!((s >> k) & 1) || strlen(opts) + strlen(o) + 3 >= sizeof(opts))
                continue;
            if (*opts)
                strcat(opts, sep);
            strcat(opts, o);
            if (!pi || !has_word(pi->options, o, strlen(o)))
                bad = 1;
        }
        ep.options = opts;
        if (bad)
            faults++, want = TA_ERR_INVAL;
    }

    prefix = pick(in, prefixes, NELEM(prefixes), rawpre, sizeof(rawpre), 24);
    ep.prefix = prefix;
    if (!prefix)
        prefix = "ta";
    if (!fz_is_ident(prefix, 16))
        faults++, want = TA_ERR_INVAL;
    base = pick(in, basenames, NELEM(basenames), rawbase, sizeof(rawbase), 72);
    ep.basename = base;
    if (!base)
        base = "texanim";
    if (!basename_ok(base))
        faults++, want = TA_ERR_INVAL;
    ep.width = size_of(in, st.width);
    ep.height = size_of(in, st.height);
    ep.frames = frames_of(in, st.frames);
    if (ep.width < 0 || ep.height < 0 || ep.width > TA_MAX_IMAGE_SIZE ||
        ep.height > TA_MAX_IMAGE_SIZE || ep.frames < 0 || ep.frames > TA_MAX_FRAMES)
        faults++, want = TA_ERR_RANGE;

    memset(&err, 0, sizeof(err));
    r = ta_emit(p, &ep, &t, &err);
#ifdef FUZZ_TRACE
    /* what each input asks for (-DFUZZ_TRACE, for writing seeds) */
    fprintf(stderr, "emit %s/%s mode %d options '%s' prefix '%s' base '%s' %dx%d x%d: %d (faults %u, want %d) %s\n",
            ep.backend ? ep.backend : "(null)", ep.part ? ep.part : "(null)", m,
            ep.options ? ep.options : "(null)", prefix, base, ep.width, ep.height, ep.frames, r,
            faults, want,
            r < 0 ? err.msg : "");
#endif
    if (r < 0) {
        fz_check_error(r, &err);
        CHECK(t.data == NULL && t.len == 0);
        if (faults == 1 && exact)
            CHECK(r == want);
        return 0;
    }
    CHECK(r == 0);
    CHECK(faults == 0);
    check_text(&t);
    if (!strcmp(ep.backend, "pov"))
        check_pov(t.data, prefix, base);
    /* the same request, the same bytes */
    memset(&err, 0, sizeof(err));
    CHECK(ta_emit(p, &ep, &t2, &err) == 0);
    CHECK(t2.len == t.len && !memcmp(t2.data, t.data, t.len));
    len = t.len;
    ta_text_free(&t2);
    ta_text_free(&t);
    CHECK(t.data == NULL && t.len == 0);
    /* the exposed parameters' identifiers with this prefix */
    for (k = 0; k < ta_prog_param_count(p); k++) {
        char id[64];
        size_t pn = strlen(prefix);
        CHECK(ta_emit_param_ident(p, &ep, k, id, sizeof(id)) == 0);
        CHECK(fz_is_ident(id, 63) && !strncmp(id, prefix, pn) && id[pn] == '_');
    }
    return len;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    struct fz_in in = { data, size, 0 };
    struct ta_scene_params sp;
    struct ta_prog_params pp;
    struct ta_error err;
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    unsigned head = fz_u8(&in), nemit, k;
    size_t text = 0;
    int r;

    ta_scene_params_default(&sp);
    sp.log.fn = log_fn;
    sp.log.max_level = TA_LOG_DEBUG;
    memset(&err, 0, sizeof(err));
    if (head & 1) {
        unsigned n = fz_u16(&in) % (FUZZ_MAX_SCENE + 1);
        size_t len;
        const uint8_t *txt = fz_rest(&in, n, &len);
        r = ta_scene_load_string(&s, (const char *)txt, len, "fuzz.yaml", &sp, &err);
    } else {
        r = ta_scene_load_preset(&s, ta_preset_name(fz_u8(&in) % ta_preset_count()), &sp, &err);
    }
    if (r < 0) {
        fz_check_error(r, &err);
        CHECK(s == NULL);
        return 0;
    }
    expose_some(s, &in, (head >> 1) % (FUZZ_MAX_EXPOSE + 1));

    ta_prog_params_default(&pp);
    pp.log.fn = log_fn;
    pp.log.max_level = TA_LOG_DEBUG;
    pp.detail = (head >> 4) & 1 ? TA_DETAIL_FOOTPRINT : TA_DETAIL_FULL;
    memset(&err, 0, sizeof(err));
    r = ta_prog_create(&p, s, &pp, &err);
    if (r < 0) {
        fz_check_error(r, &err);
        CHECK(p == NULL);
        ta_scene_destroy(&s);
        return 0;
    }
    for (k = 0; k < ta_prog_param_count(p); k++) {
        struct ta_prog_param_info pi;
        CHECK(ta_prog_param_info(p, k, &pi) == 0);
        CHECK(fz_is_ident(pi.name, 31));
    }

    nemit = 1 + fz_u8(&in) % (ta_prog_size(p) > FUZZ_LARGE_NODES ? FUZZ_EMITS_LARGE : FUZZ_EMITS);
    for (k = 0; k < nemit && text < FUZZ_MAX_TEXT; k++)
        text += emit_one(p, &in);

    /* no parameters is a mistake, not a request for the default */
    if ((head >> 5) & 1) {
        struct ta_text t = { (char *)&err, 1 };
        memset(&err, 0, sizeof(err));
        r = ta_emit(p, NULL, &t, &err);
        fz_check_error(r, &err);
        CHECK(r == TA_ERR_INVAL && t.data == NULL && t.len == 0);
    }

    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    return 0;
}
