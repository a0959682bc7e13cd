/*
 * fuzz_scene.c: a fuzz target over the whole path of a scene file.
 *
 *   bytes -> ta_scene_load_string -> ta_prog_create -> ta_eval, ta_evalf
 *   (a few points at two times) and ta_render_scene_rows (a 3 x 2 image)
 *   -> ta_emit with every emitter, exact and native, every part (parts a
 *   backend lacks must fail with TA_ERR_UNSUPPORTED) -> ta_prog_fold at a
 *   time, evaluated against the unfolded program and emitted as a POV-Ray
 *   scene (what `texanim pov` does per frame) -> free everything.
 *
 * Besides crashes, leaks and hangs, the target aborts when a documented
 * contract breaks: a failure leaves *out NULL and fills the error record
 * (code, a message, positions >= 0) and logs once; emitted text is
 * NUL-terminated at its length; the same program emits the same bytes; a
 * folded program evaluates as the program at the folding time.
 *
 * Work is capped: the loader's limits bound the scene (at most 1 MiB of
 * text, 8 terms, 32 motions, 32 shapes), and programs with more than
 * FUZZ_MAX_EMIT_NODES IR nodes skip the emitters and the folding (they
 * are still evaluated); above FUZZ_FULL_EMIT_NODES nodes one emit
 * chosen from the input stands for all of them. The emitters are asked
 * for at most FUZZ_MAX_FRAMES frames of at most FUZZ_MAX_SIZE pixels a
 * side (a scene may say 100000 frames of 16384 x 16384: its RIB alone
 * was 57 MB), and once the texts emitted for one input reach
 * FUZZ_MAX_TEXT bytes the remaining emits are skipped. The emit flags (snippet, lit, clock) and
 * the image size of the scene parts come from a hash of the input, so
 * one input always takes the same path.
 *
 * Built two ways (tests/meson.build): with libFuzzer (-fsanitize=fuzzer,
 * clang) as the fuzzer, and with tests/fuzz/replay.c, whose main() runs
 * the target over corpus files with any compiler (suite 'fuzz').
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <texanim/texanim.h>
#include <texanim/loader.h>

#define FUZZ_NAME "fuzz_scene"
#include "fuzz_input.h"

/* Programs larger than this skip the emit and fold steps. The presets
 * lower to 22..96 nodes; a scene at every loader limit (8 terms of 16
 * octaves, 32 motions with bindings, 32 shapes, a palettes map of 64
 * colours and 64 time functions) to about 650, emitted everywhere in some
 * 30 ms. So the cap is a guard, not a filter: no accepted scene found so far
 * reaches it. */
#ifndef FUZZ_MAX_EMIT_NODES
#define FUZZ_MAX_EMIT_NODES 4096
#endif
/* Larger programs make one emit per input, of a part, mode and backend
 * chosen by the input's hash (or of the folded program), instead of every
 * one: the POV-Ray backend's chain planner takes about 0.5 s per emit of a
 * program of 650 nodes under the fuzzer's instrumentation, and every part
 * of every backend in both modes is 29 emits. The presets have 22..96
 * nodes. */
#ifndef FUZZ_FULL_EMIT_NODES
#define FUZZ_FULL_EMIT_NODES 256
#endif
/* The frames and the image side the emitters are asked for (the scene's
 * own when smaller), and the emitted bytes per input after which the
 * remaining emits are skipped: an input's work stays in milliseconds
 * whatever its settings say (the emitters' text grows with frames). */
#ifndef FUZZ_MAX_FRAMES
#define FUZZ_MAX_FRAMES 64
#endif
#ifndef FUZZ_MAX_SIZE
#define FUZZ_MAX_SIZE 256
#endif
#ifndef FUZZ_MAX_TEXT
#define FUZZ_MAX_TEXT (4u << 20)
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

struct logcount {
    int errors, total;
};

static void log_fn(void *priv, enum ta_log_level level, const char *msg)
{
    struct logcount *lc = priv;
    CHECK(msg != NULL);
    CHECK(strlen(msg) < 4096);
    CHECK(!strchr(msg, '\n'));
    lc->total++;
    if (level == TA_LOG_ERROR)
        lc->errors++;
}

static uint32_t hash_bytes(const uint8_t *d, size_t n)
{
    uint32_t h = 2166136261u;
    size_t i;
    for (i = 0; i < n; i++)
        h = (h ^ d[i]) * 16777619u;
    return h;
}

/* The bounds of one input's emits (FUZZ_MAX_*): the frames and size asked
 * for, and the bytes emitted so far. */
struct budget {
    int frames, width, height;
    size_t text;
};

static int at_most(int v, int max)
{
    return v < max ? v : max;
}

#define NPTS 5

static const double px[NPTS] = { 0, 0.5, -0.75, 3.25, -1e3 };
static const double py[NPTS] = { 0, -0.25, 0.9, 1e-3, 7.5 };
static const double pz[NPTS] = { 0, 0.37, -2, 0.5, 1e2 };

static int same_value(double a, double b)
{
    if (isnan(a) || isnan(b))
        return isnan(a) && isnan(b);
    if (isinf(a) || isinf(b))
        return a == b;
    return fabs(a - b) <= 1e-9 * (1 + fabs(a) + fabs(b));
}

static void eval_prog(const ta_prog *p, double t, double out[4][NPTS])
{
    float fx[NPTS], fy[NPTS], fz[NPTS], fr[NPTS], fg[NPTS], fb[NPTS], fv[NPTS];
    int i;
    CHECK(ta_eval(p, t, NPTS, px, py, pz, out[0], out[1], out[2], out[3]) == 0);
    /* NULL outputs are allowed */
    CHECK(ta_eval(p, t, 2, px, py, pz, NULL, NULL, NULL, out[3]) == 0);
    for (i = 0; i < NPTS; i++) {
        fx[i] = (float)px[i];
        fy[i] = (float)py[i];
        fz[i] = (float)pz[i];
    }
    CHECK(ta_evalf(p, (float)t, NPTS, fx, fy, fz, fr, fg, fb, fv) == 0);
}

/* Emits part `part` of a backend with some of the part's options (bits of h). */
static void emit_one(const ta_prog *p, const char *backend, enum ta_emit_mode mode, size_t part,
                     uint32_t h, struct budget *bu)
{
    const struct ta_emit_part_info *pi = ta_emitter_part(backend, part);
    struct ta_emit_params ep;
    struct ta_text t = { NULL, 0 }, t2 = { NULL, 0 };
    struct ta_error err;
    char opts[128] = "";
    size_t k;
    int r, bit = 0;
    CHECK(pi != NULL);
    if (bu->text >= FUZZ_MAX_TEXT)
        return;
    ta_emit_params_default(&ep);
    ep.backend = backend;
    ep.mode = mode;
    ep.part = pi->name;
    for (k = 0; k < ta_emitter_option_count(backend); k++) {
        const char *o = ta_emitter_option(backend, k)->name, *w = strstr(pi->options, o);
        size_t n = strlen(o);
        if (w && (w[n] == 0 || w[n] == ' ') && ((h >> bit++) & 1) && strlen(opts) + n + 2 < sizeof(opts)) {
            strcat(opts, *opts ? "," : "");
            strcat(opts, o);
        }
    }
    ep.options = opts;
    if ((h >> 3) & 1) {
        ep.width = 1 + (int)((h >> 4) & 63);
        ep.height = 1 + (int)((h >> 10) & 63);
        ep.frames = 1 + (int)((h >> 16) & 7);
    } else {
        ep.width = bu->width;
        ep.height = bu->height;
        ep.frames = bu->frames;
    }
    memset(&err, 0, sizeof(err));
    r = ta_emit(p, &ep, &t, &err);
    if (r < 0) {
        fz_check_error(r, &err);
        CHECK(t.data == NULL && t.len == 0);
        /* a valid request fails only for what the target cannot express */
        CHECK(r == TA_ERR_UNSUPPORTED || r == TA_ERR_LIMIT || r == TA_ERR_NOMEM ||
              r == TA_ERR_INVAL);
        return;
    }
    CHECK(t.data != NULL);
    CHECK(strlen(t.data) == t.len);
    bu->text += t.len;
    /* deterministic: the cheap first part of ir, emitted again */
    if (!strcmp(backend, "ir")) {
        CHECK(ta_emit(p, &ep, &t2, &err) == 0);
        CHECK(t2.len == t.len && !memcmp(t.data, t2.data, t.len));
        ta_text_free(&t2);
    }
    ta_text_free(&t);
    CHECK(t.data == NULL);
}

/* Every part of every registered emitter, in each of its modes; or, when
 * `pick` is not negative, only combination number pick (modulo their
 * count) of that order. */
static void emit_all(const ta_prog *p, uint32_t h, long pick, struct budget *bu)
{
    size_t b, k, total = 0;
    long at = 0;
    int m, pass;
    for (pass = pick < 0; pass < 2; pass++) {
        if (pass == 1 && pick >= 0) {
            if (!total)
                return;
            pick %= (long)total;
        }
        for (b = 0; b < ta_emitter_count(); b++) {
            const char *name = ta_emitter_name(b);
            for (m = 0; m < 2; m++) {
                if (!((ta_emitter_modes(name) >> m) & 1))
                    continue;
                for (k = 0; k < ta_emitter_part_count(name); k++) {
                    if (pass == 0)
                        total++;
                    else if (pick < 0 || at++ == pick)
                        emit_one(p, name, m ? TA_EMIT_NATIVE : TA_EMIT_EXACT, k, h, bu);
                }
            }
        }
    }
}

static void fold_and_check(const ta_prog *p, double t, const double ref[4][NPTS], uint32_t h,
                           int emit, struct budget *bu)
{
    struct ta_error err;
    ta_prog *f = NULL;
    double got[4][NPTS];
    int r, i, c;
    memset(&err, 0, sizeof(err));
    r = ta_prog_fold(&f, p, t, &err);
    if (r < 0) {
        fz_check_error(r, &err);
        CHECK(f == NULL);
        return;
    }
    CHECK(f != NULL);
    CHECK(!ta_prog_uses_time(f));
    eval_prog(f, 0.25, got); /* any time: the folded program reads none */
    for (c = 0; c < 4; c++)
        for (i = 0; i < NPTS; i++)
            if (!same_value(ref[c][i], got[c][i])) {
                fprintf(stderr, "fuzz_scene: fold at %.17g: channel %d point %d: %.17g != %.17g\n",
                        t, c, i, ref[c][i], got[c][i]);
                CHECK(!"ta_prog_fold changed a value");
            }
    if (emit)
        emit_one(f, "pov", (h >> 20) & 1 ? TA_EMIT_NATIVE : TA_EMIT_EXACT, 0, h, bu);
    ta_prog_destroy(&f);
    CHECK(f == NULL);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    struct ta_scene_params sp;
    struct ta_scene_settings st;
    struct logcount lc;
    struct ta_error err;
    struct budget bu;
    ta_scene *s = (ta_scene *)&lc; /* not NULL: the loader must clear it */
    ta_prog *p = NULL;
    double v1[4][NPTS], v2[4][NPTS], rgb[3 * 3 * 2];
    uint32_t h = hash_bytes(data, size);
    int r;

    memset(&lc, 0, sizeof(lc));
    ta_scene_params_default(&sp);
    sp.log.fn = log_fn;
    sp.log.priv = &lc;
    sp.log.max_level = TA_LOG_DEBUG;
    memset(&err, 0, sizeof(err));
    r = ta_scene_load_string(&s, (const char *)data, size, "fuzz.yaml", &sp, &err);
    if (r < 0) {
        fz_check_error(r, &err);
        CHECK(s == NULL);
        CHECK(lc.errors == 1);
        CHECK(!strcmp(err.file, "fuzz.yaml"));
        return 0;
    }
    CHECK(r == 0 && s != NULL);
    CHECK(lc.errors == 0);

    memset(&err, 0, sizeof(err));
    r = ta_prog_create(&p, s, NULL, &err);
    if (r < 0) {
        fz_check_error(r, &err);
        CHECK(p == NULL);
        ta_scene_destroy(&s);
        return 0;
    }
    CHECK(p != NULL && ta_prog_size(p) > 0);

    eval_prog(p, 0.0, v1);
    eval_prog(p, 0.625, v2);

    /* the scene's own camera, on a tiny image */
    ta_prog_settings(p, &st);
    st.width = 3;
    st.height = 2;
    CHECK(ta_render_scene_rows(p, 0.5, &st, 0, 2, rgb) == 0);

    if (ta_prog_size(p) <= FUZZ_MAX_EMIT_NODES) {
        ta_prog_settings(p, &st);
        bu.frames = at_most(st.frames, FUZZ_MAX_FRAMES);
        bu.width = at_most(st.width, FUZZ_MAX_SIZE);
        bu.height = at_most(st.height, FUZZ_MAX_SIZE);
        bu.text = 0;
        if (ta_prog_size(p) <= FUZZ_FULL_EMIT_NODES) {
            emit_all(p, h, -1, &bu);
            fold_and_check(p, 0.625, (const double(*)[NPTS])v2, h, 1, &bu);
        } else {
            /* one emit of the program or of the folded one */
            if ((h >> 21) & 1)
                emit_all(p, h, (long)(h >> 22), &bu);
            fold_and_check(p, 0.625, (const double(*)[NPTS])v2, h, !((h >> 21) & 1), &bu);
        }
    }

    ta_prog_destroy(&p);
    CHECK(p == NULL);
    ta_scene_destroy(&s);
    CHECK(s == NULL);
    return 0;
}
