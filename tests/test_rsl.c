/*
 * test_rsl.c: the RenderMan Shading Language backend.
 *
 * No RenderMan renderer runs in CI, so the output is checked three ways:
 *   1. structure: every part and mode of programs built from the public
 *      API (fbm, linear, palette) and of one program per IR op: balanced
 *      braces and parentheses, exactly one return per function, functions
 *      defined before use (so no recursion), every ?: condition and every
 *      && / || operand a relation, every declared name prefixed (or one of
 *      the shader's fixed parameters), every prefixed name declared,
 *      determinism, disjoint names for two prefixes, reserved prefixes
 *      rejected;
 *   2. the exact-mode noise: the helper functions as printed (identifiers
 *      reduced to their stems) equal the texts below, and a C emulation of
 *      those same formulas in float agrees with ta_noise3f / ta_noise4f /
 *      the float fractal sums, its hash stages equal the integer table for
 *      all 578 stage inputs and its cell reduction equals integer mod 289;
 *   3. the RIB: declares ntime, one FrameBegin per frame with the right
 *      ntime, the screen window, the patch on it, the view shader and the
 *      image names, and no light sources;
 *   4. the view shader for every kind of camera (plane and sphere,
 *      orthographic and perspective, lit and unlit, the eye inside the
 *      sphere): structure and the lines that set it apart, and a C float
 *      emulation of its camera formulas agrees with ta_camera_ray (hits,
 *      misses, points and normals). Aqsis renders of it are tests/aqsis.sh.
 */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_common.h"
#include "test_prog.h"

#include "buf.h"
#include "expand.h"
#include "internal.h"
#include "ir.h"
#include "prog_int.h"
#include "rsl.h"
#include <texanim/texanim.h>

/* ------------------------------------------------------------------ */

static void prog_free(struct ta_prog *p)
{
    ta_prog *q = p;
    ta_prog_destroy(&q);
}

/* The scene of test_ir.c: linear + fbm with time bindings + palette. */
static ta_prog *scene_prog(int with_bindings, int loop, int frames)
{
    static const double pal[4][3] = { { 0, 0, 0.2 }, { 0.1, 0.5, 0.9 }, { 0.9, 0.9, 0.3 },
                                      { 1, 1, 1 } };
    const double dir[3] = { 0.3, 1, -0.2 };
    struct ta_scene_settings st;
    struct ta_binding bind;
    struct ta_error err;
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    ta_effect *e;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    ta_scene_settings_default(&st);
    st.loop = loop;
    if (frames)
        st.frames = frames;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), 0);
    assert_int_equal(ta_scene_add(s, "linear", &e, &err), 0);
    assert_int_equal(ta_effect_set_vec3(e, "direction", dir, &err), 0);
    assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
    if (with_bindings) {
        memset(&bind, 0, sizeof(bind));
        ta_timefn_default(&bind.f);
        bind.a = 3;
        bind.b = 2.5;
        bind.f.kind = TA_TIMEFN_SMOOTHSTEP;
        assert_int_equal(ta_effect_bind(e, "octaves", &bind, &err), 0);
        bind.a = 0.4;
        bind.b = 0.2;
        bind.f.kind = TA_TIMEFN_IDENTITY;
        assert_int_equal(ta_effect_bind(e, "gain", &bind, &err), 0);
    }
    assert_int_equal(ta_scene_add(s, "palette", &e, &err), 0);
    assert_int_equal(ta_effect_set_colors(e, "colors", 4, pal, &err), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    ta_scene_destroy(&s);
    return p;
}

/* A program with 3-D and 4-D fractal sums and noises. */
static struct ta_prog *noise_prog(void)
{
    struct ta_prog *p = prog_new();
    struct ta_ir *ir = &p->ir;
    uint32_t P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0);
    uint32_t T = ta_ir_op(ir, TA_OP_NTIME, NULL, 0, 0, 0);
    uint32_t a3[4] = { P, ta_ir_const(ir, 4.5), ta_ir_const(ir, 2), ta_ir_const(ir, 0.5) };
    uint32_t a4[5] = { P, T, ta_ir_const(ir, 3), ta_ir_const(ir, 2), ta_ir_const(ir, 0.5) };
    uint32_t f3 = ta_ir_op(ir, TA_OP_FBM, a3, 4, 7, 0);
    uint32_t f4 = ta_ir_op(ir, TA_OP_TURB4, a4, 5, 300, 4);
    uint32_t n3 = ta_ir_op(ir, TA_OP_NOISE3, &P, 1, -5, 0);
    uint32_t c = ta_ir_op3(ir, TA_OP_VEC, f3, f4, n3);
    prog_finish(p, c, ta_ir_op2(ir, TA_OP_ADD, f3, f4));
    return p;
}

/* The parts of the rsl backend, by name. */
enum { TA_PART_MAIN, TA_PART_DISPLACEMENT, TA_PART_VIEW, TA_PART_RIB };

static const char *part_name(int part, int snippet)
{
    return part == TA_PART_RIB ? "rib"
         : part == TA_PART_DISPLACEMENT ? "displacement"
         : part == TA_PART_VIEW ? "view"
         : snippet ? "snippet" : "surface";
}

static char *emit_text(const ta_prog *p, const char *prefix, int part,
                       enum ta_emit_mode mode, int snippet, int lit)
{
    struct ta_emit_params ep;
    struct ta_text t;
    struct ta_error err;
    int r;
    ta_emit_params_default(&ep);
    ep.backend = "rsl";
    ep.prefix = prefix;
    ep.part = part_name(part, snippet);
    ep.mode = mode;
    ep.options = lit ? "lit" : NULL;
    ep.basename = "anim_01";
    r = ta_emit(p, &ep, &t, &err);
    if (r != 0)
        print_error("emit failed: %s\n", err.msg);
    assert_int_equal(r, 0);
    assert_non_null(t.data);
    assert_int_equal(strlen(t.data), t.len);
    return t.data;
}

/* ------------------------------------------------------------------ */
/* A small RSL scanner. */

/* The text with comments and string literals blanked (same length). */
static char *strip(const char *s)
{
    size_t n = strlen(s), i;
    char *o = malloc(n + 1);
    assert_non_null(o);
    memcpy(o, s, n + 1);
    for (i = 0; i < n; i++) {
        if (o[i] == '/' && o[i + 1] == '*') {
            size_t j = i;
            while (j < n && !(o[j] == '*' && o[j + 1] == '/'))
                o[j++] = ' ';
            assert_true(j < n); /* unterminated comment */
            o[j] = o[j + 1] = ' ';
            i = j + 1;
        } else if (o[i] == '"') {
            size_t j = i + 1;
            while (j < n && o[j] != '"') {
                assert_true(o[j] != '\n');
                o[j++] = ' ';
            }
            assert_true(j < n);
            i = j;
        }
    }
    return o;
}

static int is_id0(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

static int is_id(char c)
{
    return is_id0(c) || (c >= '0' && c <= '9');
}

/* Reads the identifier at s[i] (which must start one) into out. */
static size_t ident_at(const char *s, size_t i, char *out, size_t size)
{
    size_t j = 0;
    while (is_id(s[i]) && j + 1 < size)
        out[j++] = s[i++];
    out[j] = 0;
    return j;
}

static size_t skip_ws(const char *s, size_t i)
{
    while (s[i] == ' ' || s[i] == '\n' || s[i] == '\t')
        i++;
    return i;
}

static int has_relation(const char *s, size_t a, size_t b)
{
    size_t i;
    for (i = a; i < b; i++)
        if (s[i] == '<' || s[i] == '>' || (s[i] == '=' && s[i + 1] == '=') ||
            (s[i] == '!' && s[i + 1] == '='))
            return 1;
    return 0;
}

/* Start of the operand that ends just before position `i` (ternary
 * condition or left operand of && / ||). */
static size_t operand_start(const char *s, size_t i)
{
    int depth = 0;
    while (i > 0) {
        char c = s[i - 1];
        if (c == ')')
            depth++;
        else if (c == '(') {
            if (depth == 0)
                return i;
            depth--;
        } else if (depth == 0) {
            if (c == ',' || c == ';' || c == '{' || c == '}' || c == '?' || c == ':')
                return i;
            if ((c == '&' || c == '|') && i >= 2 && s[i - 2] == c)
                return i;
            if (c == '=' && i >= 2 && s[i - 2] != '=' && s[i - 2] != '<' && s[i - 2] != '>' &&
                s[i - 2] != '!' && s[i] != '=')
                return i;
        }
        i--;
    }
    return 0;
}

/* End of the operand that starts at position `i` (right of && / ||). */
static size_t operand_end(const char *s, size_t i)
{
    int depth = 0;
    for (; s[i]; i++) {
        char c = s[i];
        if (c == '(')
            depth++;
        else if (c == ')') {
            if (depth == 0)
                return i;
            depth--;
        } else if (depth == 0) {
            if (c == ',' || c == ';' || c == '?' || c == ':')
                return i;
            if ((c == '&' || c == '|') && s[i + 1] == c)
                return i;
        }
    }
    return i;
}

static const char *const type_words[] = { "float", "point", "color", "normal", "vector",
                                          "string", "matrix", "void", NULL };
static const char *const fixed_names[] = { "ntime", "Ka", "Kd", "Ks", "Km", "roughness",
                                           "specularcolor", NULL };

static int in_list(const char *const *l, const char *w)
{
    for (; *l; l++)
        if (!strcmp(*l, w))
            return 1;
    return 0;
}

#define MAXDECL 4096

struct scan {
    char decl[MAXDECL][64]; /* declared names, in order */
    size_t ndecl;
    char func[256][64];     /* function names, in definition order */
    size_t nfunc;
    int nshaders;
};

static int declared(const struct scan *sc, const char *w)
{
    size_t i;
    for (i = 0; i < sc->ndecl; i++)
        if (!strcmp(sc->decl[i], w))
            return 1;
    return 0;
}

static int prefixed(const char *w, const char *prefix)
{
    size_t n = strlen(prefix);
    return !strncmp(w, prefix, n) && w[n] == '_';
}

/* The structural checks of one shader or snippet. */
static void check_rsl(const char *text, const char *prefix, int snippet, struct scan *sc)
{
    char *s = strip(text);
    size_t n = strlen(s), i;
    int brace = 0, paren = 0;
    size_t stmt_start = 0;   /* start of the current depth-0 header */
    int in_func = 0, returns = 0, func_index = -1;
    char w[64], prev[64] = "";
    size_t prev_pos = 0;
    memset(sc, 0, sizeof(*sc));
    for (i = 0; i < n; i++) {
        char c = s[i];
        if (c == '(')
            paren++;
        else if (c == ')') {
            paren--;
            assert_true(paren >= 0);
        } else if (c == '{') {
            if (brace == 0) {
                /* a function, a shader, or (in a snippet) an if block */
                size_t h = skip_ws(s, stmt_start);
                char head[64];
                ident_at(s, h, head, sizeof(head));
                if (in_list(type_words, head)) {
                    size_t j = skip_ws(s, h + strlen(head));
                    char fname[64];
                    ident_at(s, j, fname, sizeof(fname));
                    assert_true(prefixed(fname, prefix));
                    assert_true(sc->nfunc < 256);
                    snprintf(sc->func[sc->nfunc], sizeof(sc->func[0]), "%s", fname);
                    func_index = (int)sc->nfunc++;
                    in_func = 1;
                    returns = 0;
                } else if (!strcmp(head, "surface") || !strcmp(head, "displacement")) {
                    assert_false(snippet);
                    sc->nshaders++;
                    in_func = 2;
                    returns = 0;
                    func_index = -1;
                } else {
                    assert_true(snippet);
                    assert_true(!strcmp(head, "if"));
                    in_func = 0;
                }
            }
            brace++;
        } else if (c == '}') {
            brace--;
            assert_true(brace >= 0);
            if (brace == 0) {
                if (in_func == 1)
                    assert_int_equal(returns, 1);
                if (in_func == 2)
                    assert_int_equal(returns, 0);
                in_func = 0;
                stmt_start = i + 1;
            }
        } else if (c == ';' && brace == 0 && paren == 0) {
            stmt_start = i + 1;
        } else if (c == '?') {
            size_t a = operand_start(s, i);
            if (!has_relation(s, a, i)) {
                print_error("?: condition without a relation: %.*s\n", (int)(i - a), s + a);
                fail();
            }
        } else if ((c == '&' || c == '|') && s[i + 1] == c) {
            size_t a = operand_start(s, i), b = operand_end(s, i + 2);
            assert_true(has_relation(s, a, i));
            assert_true(has_relation(s, i + 2, b));
            i++;
        } else if (is_id0(c) && (i == 0 || !is_id(s[i - 1]))) {
            size_t len = ident_at(s, i, w, sizeof(w));
            size_t j = skip_ws(s, i + len);
            /* no non-finite literals */
            assert_true(strcmp(w, "nan") != 0 && strcmp(w, "inf") != 0);
            if (!strcmp(w, "return")) {
                assert_true(in_func == 1);
                returns++;
            }
            /* a declaration: type name followed by = ; , ) or, for a
             * function or a shader, ( at depth 0 */
            if ((in_list(type_words, prev) &&
                 (s[j] == '=' || s[j] == ';' || s[j] == ',' || s[j] == ')' ||
                  (s[j] == '(' && brace == 0 && prev_pos == skip_ws(s, stmt_start)))) ||
                ((!strcmp(prev, "surface") || !strcmp(prev, "displacement")) && s[j] == '(')) {
                if (!prefixed(w, prefix) && !(in_list(fixed_names, w) && !snippet)) {
                    print_error("declared name '%s' lacks the prefix '%s'\n", w, prefix);
                    fail();
                }
                if (s[j] != '(' && !declared(sc, w)) {
                    assert_true(sc->ndecl < MAXDECL);
                    snprintf(sc->decl[sc->ndecl++], sizeof(sc->decl[0]), "%s", w);
                }
                if (s[j] == '(') {
                    assert_true(sc->ndecl < MAXDECL);
                    snprintf(sc->decl[sc->ndecl++], sizeof(sc->decl[0]), "%s", w);
                }
            } else if (prefixed(w, prefix) && strcmp(w + strlen(prefix), "_P")) {
                /* a use: declared before (functions too: no recursion) */
                if (!declared(sc, w)) {
                    print_error("'%s' used before its declaration\n", w);
                    fail();
                }
                if (in_func == 1 && func_index >= 0)
                    assert_true(strcmp(w, sc->func[func_index]) != 0);
            }
            snprintf(prev, sizeof(prev), "%s", w);
            prev_pos = i;
            i += len - 1;
            continue;
        }
        if (c != ' ' && c != '\n' && c != '\t')
            prev[0] = 0;
    }
    assert_int_equal(brace, 0);
    assert_int_equal(paren, 0);
    if (!snippet)
        assert_int_equal(sc->nshaders, 1);
    free(s);
}

/* Every part of a program in both modes: structure and determinism. */
static void check_program(const ta_prog *p)
{
    static const struct {
        int part;
        int snippet, lit;
    } parts[] = {
        { TA_PART_MAIN, 0, 0 },
        { TA_PART_MAIN, 0, 1 },
        { TA_PART_MAIN, 1, 0 },
        { TA_PART_DISPLACEMENT, 0, 0 },
        { TA_PART_VIEW, 0, 0 },
    };
    struct scan *sc = malloc(sizeof(*sc)), *sc2 = malloc(sizeof(*sc2));
    size_t i, m, j, k;
    assert_non_null(sc);
    assert_non_null(sc2);
    for (m = 0; m < 2; m++) {
        enum ta_emit_mode mode = m ? TA_EMIT_NATIVE : TA_EMIT_EXACT;
        for (i = 0; i < sizeof(parts) / sizeof(parts[0]); i++) {
            char *a = emit_text(p, "ta", parts[i].part, mode, parts[i].snippet, parts[i].lit);
            char *b = emit_text(p, "ta", parts[i].part, mode, parts[i].snippet, parts[i].lit);
            char *c = emit_text(p, "ta_b", parts[i].part, mode, parts[i].snippet, parts[i].lit);
            assert_string_equal(a, b);
            check_rsl(a, "ta", parts[i].snippet, sc);
            check_rsl(c, "ta_b", parts[i].snippet, sc2);
            /* two prefixes: disjoint names (the fixed shader parameters
             * live in each shader's own parameter list) */
            for (j = 0; j < sc->ndecl; j++)
                for (k = 0; k < sc2->ndecl; k++)
                    if (!in_list(fixed_names, sc->decl[j]))
                        assert_true(strcmp(sc->decl[j], sc2->decl[k]) != 0);
            if (parts[i].part == TA_PART_MAIN && !parts[i].snippet) {
                assert_non_null(strstr(a, "surface ta_surface(\n    float ntime = 0"));
                assert_non_null(strstr(a, "point ta_P = transform(\"shader\", P);"));
                assert_non_null(strstr(a, "Oi = Os;"));
                assert_non_null(strstr(a, parts[i].lit ? ", -normalize(I), roughness));"
                                                       : "Ci = Os * ta_color;"));
            }
            if (parts[i].snippet) {
                assert_null(strstr(a, "surface"));
                assert_non_null(strstr(a, "float ta_value = "));
                assert_non_null(strstr(a, "color ta_color = color(xcomp("));
                assert_null(strstr(a, "ta_P ="));
            }
            if (parts[i].part == TA_PART_VIEW) {
                /* the default camera: orthographic onto the plane z = 0 */
                assert_non_null(strstr(a, "surface ta_view(\n    float ntime = 0"));
                assert_non_null(strstr(a, "point ta_P = point(xcomp(ta_w"));
                assert_non_null(strstr(a, "Oi = Os;\n    Ci = Os * ta_color;\n}\n"));
                assert_null(strstr(a, "_hit"));
            }
            if (parts[i].part == TA_PART_DISPLACEMENT) {
                assert_non_null(strstr(a, "displacement ta_displace(\n    float ntime = 0;\n"
                                          "    float Km = 0.1"));
                assert_non_null(strstr(a, "N = calculatenormal(P);"));
            }
            if (mode == TA_EMIT_NATIVE)
                assert_null(strstr(a, "_perm"));
            free(a);
            free(b);
            free(c);
        }
    }
    free(sc);
    free(sc2);
}

static void test_structure_scenes(void **state)
{
    int b, loop;
    (void)state;
    for (b = 0; b < 2; b++) {
        for (loop = 0; loop < 2; loop++) {
            ta_prog *p = scene_prog(b, loop, 0), *f = NULL;
            struct ta_error err;
            char *t;
            check_program(p);
            /* a time-folded program too */
            assert_int_equal(ta_prog_fold(&f, p, 0.5, &err), 0);
            check_program(f);
            /* helpers only when used, each once */
            t = emit_text(p, "ta", TA_PART_MAIN, TA_EMIT_EXACT, 0, 0);
            assert_non_null(strstr(t, "float ta_perm0(float "));
            assert_null(strstr(strstr(t, "float ta_perm0(") + 1, "float ta_perm0("));
            assert_null(strstr(t, "_snoisew")); /* no 4-D noise in this scene */
            assert_null(strstr(t, "_cellw"));
            free(t);
            ta_prog_destroy(&f);
            ta_prog_destroy(&p);
        }
    }
}

static void test_structure_ops(void **state)
{
    struct ta_prog *np = noise_prog();
    int op;
    (void)state;
    check_program(np);
    prog_free(np);
    for (op = TA_OP_ADD; op < TA_OP_COUNT; op++) {
        if (op == TA_OP_CALL) /* only in expanded programs */
            continue;
        int nvar = op == TA_OP_SPLINE || op == TA_OP_SPLINEV ? TA_SPLINE_BASIS_COUNT : 2, v;
        for (v = 0; v < nvar; v++) {
            struct ta_prog *p = ir_op_prog(op, v);
            check_program(p);
            prog_free(p);
        }
    }
}

/* Details of the printed code: classes, parameters, splines, noise calls. */
static void test_printed_details(void **state)
{
    struct ta_prog *p;
    char *t, *sub;
    (void)state;
    /* parameters become shader parameters with their defaults; the
     * uniform chain on ntime is a uniform local, the point never */
    p = ir_op_prog(TA_OP_SPLINE, TA_SPLINE_CATMULL_ROM);
    t = emit_text(p, "ta", TA_PART_MAIN, TA_EMIT_EXACT, 0, 0);
    assert_non_null(strstr(t, ";\n    float ta_fbm_scale = 0.25 /* fbm_scale */"));
    assert_non_null(strstr(t, ";\n    float ta_weird_ = -2 /* weird */)"));
    sub = strstr(t, "    uniform float ta_add");
    assert_non_null(sub);
    assert_true(strstr(sub, "= sin(ntime) + ta_fbm_scale") == strchr(sub, '='));
    assert_null(strstr(t, "uniform float ta_vx")); /* varying */
    /* exact mode: the spline written out, a select tree over 4 segments */
    assert_null(strstr(t, "spline(\""));
    assert_non_null(strstr(t, " = 4 * min(max(0.5 + 0.5 * ta_snoise"));
    assert_non_null(strstr(t, " = min(floor(ta_mul"));
    assert_non_null(strstr(t, "), 3);\n"));
    assert_non_null(strstr(t, " < 2 ? ("));
    free(t);
    t = emit_text(p, "ta", TA_PART_MAIN, TA_EMIT_EXACT, 1, 0);
    assert_non_null(strstr(t, "    uniform float ta_fbm_scale = 0.25; /* fbm_scale */"));
    free(t);
    /* a parameter whose name is no identifier is refused, in every backend */
    {
        static const char *const bad[] = { "weird */ name", "9lives", "" };
        size_t q, b;
        for (q = 0; q < TA_ARRAY_SIZE(bad); q++)
            for (b = 0; b < ta_emitter_count(); b++) {
                struct ta_emit_params ep;
                struct ta_text tx;
                struct ta_error err;
                snprintf(p->params[1].name, sizeof(p->params[1].name), "%s", bad[q]);
                ta_emit_params_default(&ep);
                ep.backend = ta_emitter_name(b);
                assert_int_equal(ta_emit(p, &ep, &tx, &err), TA_ERR_INVAL);
                assert_non_null(strstr(err.msg, "has no identifier for a name"));
            }
        snprintf(p->params[1].name, sizeof(p->params[1].name), "weird");
    }
    prog_free(p);
    /* native-splines: the built-in spline where the knots are uniform */
    p = ir_op_prog(TA_OP_SPLINEV, TA_SPLINE_LINEAR);
    {
        struct ta_emit_params ep;
        struct ta_text tx;
        struct ta_error err;
        ta_emit_params_default(&ep);
        ep.backend = "rsl";
        ep.part = "surface";
        ep.options = "native-splines";
        assert_int_equal(ta_emit(p, &ep, &tx, &err), 0);
        assert_non_null(strstr(tx.data, "point ta_rgb = spline(\"linear\", min(max("));
        ta_text_free(&tx);
    }
    prog_free(p);
    /* exact and native noise calls: seed 3, w period 5, seed mod period 3 */
    p = ir_op_prog(TA_OP_NOISE4, 0);
    t = emit_text(p, "ta", TA_PART_MAIN, TA_EMIT_EXACT, 0, 0);
    assert_non_null(strstr(t, " = 0.5 + 0.5 * ta_snoisew"));
    assert_non_null(strstr(t, ", 3, 5, 3);\n"));
    free(t);
    t = emit_text(p, "ta", TA_PART_MAIN, TA_EMIT_NATIVE, 0, 0);
    assert_non_null(strstr(t, " = float pnoise((ta_P + point("));
    assert_non_null(strstr(t, "point(256, 256, 256), 5);\n"));
    assert_null(strstr(t, "_perm"));
    free(t);
    prog_free(p);
    p = ir_op_prog(TA_OP_SNOISE3, 0);
    t = emit_text(p, "ta", TA_PART_MAIN, TA_EMIT_NATIVE, 0, 0);
    assert_non_null(strstr(t, " = float noise((ta_P + point("));
    assert_non_null(strstr(t, " = 2 * ta_noise"));
    free(t);
    prog_free(p);
    p = ir_op_prog(TA_OP_VNOISE3, 0);
    t = emit_text(p, "ta", TA_PART_MAIN, TA_EMIT_EXACT, 0, 0);
    assert_non_null(strstr(t, ", 3), 0.5 + 0.5 * ta_snoise"));
    assert_non_null(strstr(t, ", 104), 0.5 + 0.5 * ta_snoise"));
    assert_non_null(strstr(t, ", 206));\n"));
    free(t);
    prog_free(p);
}

static void test_errors(void **state)
{
    ta_prog *p = scene_prog(0, 0, 0);
    struct ta_emit_params ep;
    struct ta_text t;
    struct ta_error err;
    static const char *const bad[] = { "surface", "float", "noise", "P", "Ci", "ntime", "if",
                                       "spline", NULL };
    size_t i;
    (void)state;
    ta_emit_params_default(&ep);
    ep.backend = "rsl";
    assert_string_equal(ta_emitter_extension("rsl"), ".sl");
    for (i = 0; bad[i]; i++) {
        ep.prefix = bad[i];
        assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
        assert_null(t.data);
    }
    ep.prefix = "ta";
    ep.part = "include";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_NOTFOUND);
    ep.part = "ini";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_NOTFOUND);
    ep.part = "displacement";
    ep.options = "lit";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    assert_non_null(strstr(err.msg, "does not apply"));
    ep.options = "clock";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    assert_non_null(strstr(err.msg, "no option 'clock'"));
    ta_prog_destroy(&p);
}

/* ------------------------------------------------------------------ */
/* 2. The printed program computes the expanded program's float values.
 *
 * The RSL of many programs (every op, every preset), each under its own
 * prefix, is compiled as one C++ file: C++ reads this RSL subset as it is
 * (float, point and colour values, ?:, user functions) given the
 * built-ins below, defined as RISpec 3.2 defines them; the parameter
 * separator ';' of RSL function headers becomes ','. Floating constants
 * are single precision (-fsingle-precision-constant) and nothing is
 * contracted, so the compiled code computes in IEEE float what a float
 * RenderMan renderer computes. Its values must equal ta_xevalf of the
 * expansion the backend prints, bit for bit: a wrong template, a swapped
 * operand or a lost parenthesis shows. (What C++ cannot check is the
 * renderer's own built-ins; tests/aqsis.sh renders with Aqsis.) */

static const char cxx_prelude[] =
    "extern \"C\" { float floorf(float); float sqrtf(float); float powf(float, float);\n"
    "  float expf(float); float sinf(float); float cosf(float); float atan2f(float, float); }\n"
    "#define uniform\n"
    "struct point { float x, y, z; point(float a, float b, float c) : x(a), y(b), z(c) {} };\n"
    "typedef point color;\n"
    "static point operator+(point a, point b) { return point(a.x + b.x, a.y + b.y, a.z + b.z); }\n"
    "static point operator-(point a, point b) { return point(a.x - b.x, a.y - b.y, a.z - b.z); }\n"
    "static point operator*(point a, float s) { return point(a.x * s, a.y * s, a.z * s); }\n"
    "static float xcomp(point p) { return p.x; }\n"
    "static float ycomp(point p) { return p.y; }\n"
    "static float zcomp(point p) { return p.z; }\n"
    "static float floor(float x) { return floorf(x); }\n"
    "static float sqrt(float x) { return sqrtf(x); }\n"
    "static float pow(float x, float y) { return powf(x, y); }\n"
    "static float exp(float x) { return expf(x); }\n"
    "static float sin(float x) { return sinf(x); }\n"
    "static float cos(float x) { return cosf(x); }\n"
    "static float atan(float y, float x) { return atan2f(y, x); }\n"
    "static float abs(float x) { return x < 0 ? -x : x; }\n"
    "static float min(float a, float b) { return a < b ? a : b; }\n"
    "static float max(float a, float b) { return a > b ? a : b; }\n"
    "static float step(float e, float x) { return x < e ? 0 : 1; }\n"
    "static float smoothstep(float lo, float hi, float x)\n"
    "{ float v = (x - lo) / (hi - lo); return x < lo ? 0 : (x >= hi ? 1 : v * v * (3 - 2 * v)); }\n";

/* Appends the snippet of p under `prefix` and an entry point
 * PREFIX_eval(P, ntime, out[4]) to the C++ text. */
static void cxx_unit(struct ta_buf *b, const ta_prog *p, const char *prefix)
{
    char *t = emit_text(p, prefix, TA_PART_MAIN, TA_EMIT_EXACT, 1, 0), *line, *save = NULL;
    char begin[64];
    int in_block = 0;
    snprintf(begin, sizeof(begin), "/* ---- BEGIN %s block ---- */", prefix);
    for (line = strtok_r(t, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        size_t n = strlen(line);
        if (!strcmp(line, begin)) {
            ta_buf_printf(b, "extern \"C\" void %s_eval(const float *P, float ntime, float *out)\n"
                             "{\n    point %s_P(P[0], P[1], P[2]);\n", prefix, prefix);
            in_block = 1;
            continue;
        }
        if (in_block && !strncmp(line, "/* ---- END", 11)) {
            ta_buf_printf(b, "    out[0] = %s_color.x;\n    out[1] = %s_color.y;\n"
                             "    out[2] = %s_color.z;\n    out[3] = %s_value;\n}\n",
                          prefix, prefix, prefix, prefix);
            in_block = 0;
            continue;
        }
        if (!in_block && !strncmp(line, "float ", 6) && n && line[n - 1] == ')') {
            /* a function header: "; float " separates parameters */
            char *s;
            while ((s = strstr(line, "; float ")) != NULL)
                s[0] = ',';
        }
        ta_buf_puts(b, line);
        ta_buf_puts(b, "\n");
    }
    free(t);
}

typedef void (*cxx_fn)(const float *, float, float *);

static void test_compiled_as_cxx(void **state)
{
    enum { NP = 320, MAXP = 160 };
    static const float times[2] = { 0.0f, 0.62f };
    ta_prog *progs[MAXP];
    struct ta_buf b;
    char dir[] = "/tmp/ta_rsl_cxx_XXXXXX", src[128], so[160], cmd[512];
    float px[NP], py[NP], pz[NP];
    void *h;
    size_t np = 0, i, nval = 0;
    uint32_t seed = 99;
    int op, v, k;
    (void)state;
    for (op = TA_OP_ADD; op < TA_OP_COUNT; op++) {
        int nv = op == TA_OP_SPLINE || op == TA_OP_SPLINEV ? TA_SPLINE_BASIS_COUNT : 2;
        if (op == TA_OP_CALL)
            continue;
        assert_true(np + (size_t)nv + 1 + ta_preset_count() <= MAXP);
        for (v = 0; v < nv; v++)
            progs[np++] = ir_op_prog(op, v);
    }
    progs[np++] = noise_prog();
    for (i = 0; i < ta_preset_count(); i++) {
        ta_scene *s = NULL;
        struct ta_error err;
        assert_int_equal(ta_scene_load_preset(&s, ta_preset_name(i), NULL, &err), 0);
        assert_int_equal(ta_prog_create(&progs[np++], s, NULL, &err), 0);
        ta_scene_destroy(&s);
    }
    ta_buf_init(&b);
    ta_buf_puts(&b, cxx_prelude);
    for (i = 0; i < np; i++) {
        char pre[16];
        snprintf(pre, sizeof(pre), "t%zu", i);
        cxx_unit(&b, progs[i], pre);
    }
    assert_int_equal(b.failed, 0);
    assert_non_null(mkdtemp(dir));
    snprintf(src, sizeof(src), "%s/all.cc", dir);
    snprintf(so, sizeof(so), "%s/all.so", dir);
    {
        FILE *f = fopen(src, "w");
        assert_non_null(f);
        assert_int_equal(fwrite(b.data, 1, b.len, f), b.len);
        assert_int_equal(fclose(f), 0);
    }
    ta_buf_free(&b);
    snprintf(cmd, sizeof(cmd),
             "c++ -std=c++11 -O1 -fsingle-precision-constant -ffp-contract=off -fPIC -shared "
             "-Wno-narrowing -o %s %s", so, src);
    if (system(cmd) != 0)
        fail_msg("the RSL did not compile as C++: %s", src);
    h = dlopen(so, RTLD_NOW);
    assert_non_null(h);
    for (i = 0; i < NP; i++) {
        float u[3];
        for (k = 0; k < 3; k++) {
            seed = seed * 1664525u + 1013904223u;
            u[k] = (float)((seed >> 8) & 0xffff) / 65536.0f;
        }
        /* the view's range, a wider one, and lattice points */
        px[i] = i % 5 == 0 ? (float)(int)(u[0] * 40 - 20) : (u[0] - 0.5f) * (i % 2 ? 3.0f : 60.0f);
        py[i] = (u[1] - 0.5f) * (i % 3 ? 3.0f : 60.0f);
        pz[i] = i % 7 == 0 ? 0.0f : (u[2] - 0.5f) * 4.0f;
    }
    for (i = 0; i < np; i++) {
        char fn[32];
        cxx_fn f;
        struct ta_expand_params xp;
        struct ta_xprog x;
        struct ta_error err;
        float ref[4][NP];
        snprintf(fn, sizeof(fn), "t%zu_eval", i);
        *(void **)&f = dlsym(h, fn);
        assert_non_null(f);
        ta_rsl_expand_params(0, 0, &xp);
        assert_int_equal(ta_expand(&x, progs[i], &xp, &err), 0);
        for (k = 0; k < 2; k++) {
            size_t j;
            int c;
            assert_int_equal(ta_xevalf(&x, times[k], NP, px, py, pz, ref[0], ref[1], ref[2],
                                       ref[3]), 0);
            for (j = 0; j < NP; j++) {
                float P[3] = { px[j], py[j], pz[j] }, out[4];
                f(P, times[k], out);
                for (c = 0; c < 4; c++, nval++)
                    if (!(out[c] == ref[c][j] || (out[c] != out[c] && ref[c][j] != ref[c][j])))
                        fail_msg("program %zu, t %g, output %d at (%.9g, %.9g, %.9g): compiled "
                                 "RSL %.9g, expanded program %.9g", i, (double)times[k], c,
                                 (double)P[0], (double)P[1], (double)P[2], (double)out[c],
                                 (double)ref[c][j]);
            }
        }
        ta_xprog_free(&x);
        ta_prog_destroy(&progs[i]);
    }
    print_message("compiled RSL of %zu programs: %zu values equal to ta_xevalf\n", np, nval);
    dlclose(h);
    unlink(so);
    unlink(src);
    rmdir(dir);
}

/* ------------------------------------------------------------------ */
/* 3. The RIB. */

static void check_rib(const ta_prog *p, int frames, int loop, int want_frames)
{
    struct ta_emit_params ep;
    struct ta_text t;
    struct ta_error err;
    char line[256];
    const char *s;
    int i, count = 0;
    ta_emit_params_default(&ep);
    ep.backend = "rsl";
    ep.prefix = "shd";
    ep.part = "rib";
    ep.basename = "my-anim.v2";
    ep.frames = frames;
    ep.width = 64;
    assert_int_equal(ta_emit(p, &ep, &t, &err), 0);
    assert_true(strncmp(t.data, "##RenderMan RIB\n", 16) == 0);
    assert_non_null(strstr(t.data, "(compile the view part, my-anim.v2_view.sl, to shd_view.slx "
                                   "first)"));
    assert_non_null(strstr(t.data, "Declare \"ntime\" \"uniform float\"\n"));
    assert_non_null(strstr(t.data, "    Format 64 256 1\n"));
    assert_non_null(strstr(t.data, "    Projection \"orthographic\"\n"));
    assert_non_null(strstr(t.data, "    ScreenWindow -1 1 -1 1\n"));
    assert_non_null(strstr(t.data, "    PixelSamples 1 1\n"));
    assert_non_null(strstr(t.data, "    PixelFilter \"box\" 1 1\n"));
    assert_non_null(strstr(t.data, "    Hider \"hidden\" \"jitter\" [0]\n"));
    assert_non_null(strstr(t.data, "    Quantize \"rgba\" 0 0 0 0\n"));
    assert_non_null(strstr(t.data, "        ShadingRate 0.25\n"));
    assert_non_null(strstr(t.data, "        ShadingInterpolation \"smooth\"\n"));
    assert_non_null(strstr(t.data, "Patch \"bilinear\" \"P\" [-1 1 0  1 1 0  -1 -1 0  1 -1 0]"));
    /* the view shader lights the hit itself; the surface shader is not used */
    assert_null(strstr(t.data, "LightSource"));
    assert_null(strstr(t.data, "_surface"));
    for (s = t.data; (s = strstr(s, "FrameBegin ")) != NULL; s++)
        count++;
    assert_int_equal(count, want_frames);
    for (s = t.data; (s = strstr(s, "FrameEnd\n")) != NULL; s++)
        count--;
    assert_int_equal(count, 0);
    for (i = 0; i < want_frames; i++) {
        char num[40];
        double tm = loop ? (double)i / want_frames
                         : (want_frames > 1 ? (double)i / (want_frames - 1) : 0.0);
        const char *fb, *next;
        double got;
        char *end;
        snprintf(line, sizeof(line), "FrameBegin %d\n", i);
        fb = strstr(t.data, line);
        assert_non_null(fb);
        next = strstr(fb + 1, "FrameBegin ");
        snprintf(line, sizeof(line), "    Display \"my-anim.v2.%04d.tif\" \"file\" \"rgba\"\n", i);
        s = strstr(fb, line);
        assert_non_null(s);
        assert_true(!next || s < next);
        s = strstr(fb, "Surface \"shd_view\" \"uniform float ntime\" [");
        assert_non_null(s);
        assert_true(!next || s < next);
        s += strlen("Surface \"shd_view\" \"uniform float ntime\" [");
        snprintf(num, sizeof(num), "%.*s", (int)strcspn(s, "]"), s);
        got = strtod(num, &end);
        assert_true(*end == 0);
        assert_true(got == tm); /* printed to round-trip */
    }
    ta_text_free(&t);
}

static void test_rib(void **state)
{
    ta_prog *p = scene_prog(1, 0, 0), *q = scene_prog(1, 1, 12);
    (void)state;
    check_rib(p, 5, 0, 5);
    check_rib(p, 1, 0, 1);
    check_rib(p, 0, 0, 16); /* the settings' frame count */
    check_rib(q, 0, 1, 12); /* looping: i / N */
    check_rib(q, 3, 1, 3);
    ta_prog_destroy(&p);
    ta_prog_destroy(&q);
}

/* ------------------------------------------------------------------ */
/* 4. The view shader. */

/* The cameras: kind, projection, fov, distance, radius, lit, light,
 * ambient, background, and the view window and z. */
struct camcase {
    const char *what;
    struct ta_camera c;
    struct ta_view v;
};

static const struct camcase camcases[] = {
    { "plane, orthographic",
      { TA_CAMERA_PLANE, TA_PROJ_ORTHOGRAPHIC, 40, 4, 1, 0, { -1, 1, 1 }, 0.1, { 0, 0, 0 } },
      { -1, 1, -1, 1, 0 } },
    { "plane, orthographic, lit, off-centre",
      { TA_CAMERA_PLANE, TA_PROJ_ORTHOGRAPHIC, 40, 4, 1, 1, { 0.3, -0.5, 1 }, 0.25, { 0, 0, 0 } },
      { -1.5, 1, -1.2, 1.3, 0.2 } },
    { "plane, perspective, lit",
      { TA_CAMERA_PLANE, TA_PROJ_PERSPECTIVE, 60, 3, 1, 1, { 0.3, -0.5, 1 }, 0.25, { 0, 0, 0 } },
      { -1, 1, -1, 1, 0.5 } },
    { "sphere, orthographic, lit, off-centre",
      { TA_CAMERA_SPHERE, TA_PROJ_ORTHOGRAPHIC, 40, 2, 0.9, 1, { 1, -0.5, 0.7 }, 0.3,
        { 0.2, 0.1, 0.3 } },
      { -1.5, 1, -1.2, 1.3, 0.2 } },
    { "sphere, orthographic (planet)",
      { TA_CAMERA_SPHERE, TA_PROJ_ORTHOGRAPHIC, 40, 4, 1, 1, { -1, 1, 1 }, 0.15, { 0, 0, 0 } },
      { -1, 1, -1, 1, 0 } },
    { "sphere, perspective",
      { TA_CAMERA_SPHERE, TA_PROJ_PERSPECTIVE, 50, 3, 1.2, 0, { -1, 1, 1 }, 0.1,
        { 0.05, 0.1, 0.2 } },
      { -1, 1, -1, 1, 0 } },
    { "sphere, perspective, lit (apple)",
      { TA_CAMERA_SPHERE, TA_PROJ_PERSPECTIVE, 35, 4, 1, 1, { -1, 1, 1.5 }, 0.2, { 0, 0, 0 } },
      { -1, 1, -1, 1, 0 } },
    { "sphere, orthographic, origin inside",
      { TA_CAMERA_SPHERE, TA_PROJ_ORTHOGRAPHIC, 40, 0.5, 1.25, 1, { 0.4, 0.3, -1 }, 0.2,
        { 0.1, 0.2, 0.3 } },
      { -1, 1, -1, 1, 0 } },
    { "sphere, perspective, eye inside",
      { TA_CAMERA_SPHERE, TA_PROJ_PERSPECTIVE, 90, 0.5, 2, 1, { 0, 0, -1 }, 0.3, { 0, 0, 0 } },
      { -1, 1, -1, 1, 0 } },
};

/* A small program of the scene point (colour: noise, y, z) seen by a camera. */
static struct ta_prog *camera_prog(const struct camcase *cc)
{
    struct ta_prog *p = prog_new();
    struct ta_ir *ir = &p->ir;
    uint32_t P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0);
    uint32_t n = ta_ir_op(ir, TA_OP_NOISE3, &P, 1, 0, 0);
    uint32_t col = ta_ir_op3(ir, TA_OP_VEC, n, ta_ir_op1(ir, TA_OP_VY, P), ta_ir_op1(ir, TA_OP_VZ, P));
    p->settings.camera = cc->c;
    p->settings.view = cc->v;
    prog_finish(p, col, n);
    return p;
}

static int emit_part(const ta_prog *p, const char *part, enum ta_emit_mode mode, int w, int h,
                     struct ta_text *t, struct ta_error *err)
{
    struct ta_emit_params ep;
    ta_emit_params_default(&ep);
    ep.backend = "rsl";
    ep.prefix = "ta";
    ep.part = part;
    ep.mode = mode;
    ep.width = w;
    ep.height = h;
    ep.frames = 2;
    return ta_emit(p, &ep, t, err);
}

static void assert_has_num(const char *text, const char *before, double v, const char *after)
{
    char num[40], want[160];
    ta_fmt_double(num, sizeof(num), v);
    snprintf(want, sizeof(want), "%s%s%s", before, num, after);
    if (!strstr(text, want)) {
        print_error("missing '%s'\n", want);
        fail();
    }
}

static void test_view_structure(void **state)
{
    struct scan *sc = malloc(sizeof(*sc));
    size_t k;
    int m;
    (void)state;
    assert_non_null(sc);
    for (k = 0; k < sizeof(camcases) / sizeof(camcases[0]); k++) {
        const struct camcase *cc = &camcases[k];
        struct ta_prog *p = camera_prog(cc);
        int sphere = cc->c.kind == TA_CAMERA_SPHERE;
        int persp = cc->c.projection == TA_PROJ_PERSPECTIVE;
        struct ta_text t, t2, rib;
        struct ta_error err;
        for (m = 0; m < 2; m++) {
            enum ta_emit_mode mode = m ? TA_EMIT_NATIVE : TA_EMIT_EXACT;
            assert_int_equal(emit_part(p, "view", mode, 0, 0, &t, &err), 0);
            assert_int_equal(emit_part(p, "view", mode, 0, 0, &t2, &err), 0);
            assert_string_equal(t.data, t2.data);
            check_rsl(t.data, "ta", 0, sc);
            assert_non_null(strstr(t.data, "surface ta_view(\n    float ntime = 0"));
            assert_non_null(strstr(t.data, " = transform(\"shader\", P);\n"));
            assert_non_null(strstr(t.data, "    point ta_P = point("));
            assert_non_null(strstr(t.data, "    Oi = Os;\n"));
            /* no light sources: the shader computes the reference's Lambert */
            assert_null(strstr(t.data, "illuminance"));
            assert_null(strstr(t.data, "diffuse("));
            assert_null(strstr(t.data, "ambient()"));
            assert_null(strstr(t.data, "specular("));
            if (sphere) {
                assert_non_null(strstr(t.data, "    if (ta_hit"));
                assert_non_null(strstr(t.data, "    } else {\n        Ci = Os * color("));
                assert_has_num(t.data, "Ci = Os * color(", cc->c.background[0], ", ");
                assert_has_num(t.data, "zcomp(ta_P) / ", cc->c.radius, ";\n");
            } else {
                assert_null(strstr(t.data, "_hit"));
                assert_null(strstr(t.data, "} else {"));
            }
            if (cc->c.lit) {
                assert_non_null(strstr(t.data, "/* Lambert: ambient + (1 - ambient) max(0, N . L)"));
            } else {
                assert_null(strstr(t.data, "Lambert"));
                assert_non_null(strstr(t.data, "Ci = Os * ta_color;\n"));
            }
            if (persp)
                assert_has_num(t.data, ") * ", tan(cc->c.fov * 3.141592653589793 / 360.0), ";\n");
            else
                assert_null(strstr(t.data, "ta_sx"));
            if (sphere && persp) {
                double dd = cc->c.distance * cc->c.distance - cc->c.radius * cc->c.radius;
                /* eye inside: the farther root */
                assert_true((strstr(t.data, " / (1 + ta_q") != NULL) == (dd < 0));
            }
            if (sphere && !persp)
                assert_non_null(strstr(t.data, "    float ta_z")); /* the hit's z */
            ta_text_free(&t);
            ta_text_free(&t2);
        }
        /* the RIB: the screen window is the view window (orthographic) or
         * the window coordinate [-1,1] x [-H/W, H/W] (perspective), the patch
         * exactly on it at the view's z; no light sources */
        assert_int_equal(emit_part(p, "rib", TA_EMIT_EXACT, 64, 256, &rib, &err), 0);
        {
            double win[4], z = cc->v.z;
            char want[600], n[4][40], zs[40], ds[40];
            int i;
            if (persp) {
                win[0] = -1, win[1] = 1, win[2] = -4, win[3] = 4;
            } else {
                win[0] = cc->v.x0, win[1] = cc->v.x1, win[2] = cc->v.y0, win[3] = cc->v.y1;
            }
            for (i = 0; i < 4; i++)
                ta_fmt_double(n[i], sizeof(n[i]), win[i]);
            ta_fmt_double(zs, sizeof(zs), z);
            ta_fmt_double(ds, sizeof(ds), z + 1);
            snprintf(want, sizeof(want), "    ScreenWindow %s %s %s %s\n    Translate 0 0 %s\n",
                     n[0], n[1], n[2], n[3], ds);
            assert_non_null(strstr(rib.data, want));
            snprintf(want, sizeof(want),
                     "Patch \"bilinear\" \"P\" [%s %s %s  %s %s %s  %s %s %s  %s %s %s]\n", n[0],
                     n[3], zs, n[1], n[3], zs, n[0], n[2], zs, n[1], n[2], zs);
            assert_non_null(strstr(rib.data, want));
            assert_non_null(strstr(rib.data, "Surface \"ta_view\" \"uniform float ntime\" [0]\n"));
            assert_non_null(strstr(rib.data, "Surface \"ta_view\" \"uniform float ntime\" [1]\n"));
            assert_null(strstr(rib.data, "LightSource"));
        }
        ta_text_free(&rib);
        prog_free(p);
    }
    free(sc);
}

static void test_view_errors(void **state)
{
    struct ta_text t;
    struct ta_error err;
    struct camcase cc = camcases[5];
    struct ta_prog *p;
    (void)state;
    /* cameras the reference renderer refuses: the view and its RIB fail */
    cc.c.radius = 0;
    p = camera_prog(&cc);
    assert_int_equal(emit_part(p, "view", TA_EMIT_EXACT, 0, 0, &t, &err), TA_ERR_INVAL);
    assert_non_null(strstr(err.msg, "radius"));
    assert_int_equal(emit_part(p, "rib", TA_EMIT_EXACT, 0, 0, &t, &err), TA_ERR_INVAL);
    prog_free(p);
    cc = camcases[5];
    cc.c.fov = 0;
    p = camera_prog(&cc);
    assert_int_equal(emit_part(p, "view", TA_EMIT_EXACT, 0, 0, &t, &err), TA_ERR_INVAL);
    assert_non_null(strstr(err.msg, "fov"));
    prog_free(p);
    cc = camcases[5];
    cc.c.lit = 1;
    cc.c.light[0] = cc.c.light[1] = cc.c.light[2] = 0;
    p = camera_prog(&cc);
    assert_int_equal(emit_part(p, "view", TA_EMIT_EXACT, 0, 0, &t, &err), TA_ERR_INVAL);
    assert_non_null(strstr(err.msg, "light"));
    prog_free(p);
    /* a plane camera has no radius to check */
    cc = camcases[0];
    cc.c.radius = 0;
    p = camera_prog(&cc);
    assert_int_equal(emit_part(p, "view", TA_EMIT_EXACT, 0, 0, &t, &err), 0);
    ta_text_free(&t);
    prog_free(p);
    /* the RIB no longer takes the surface shader's lighting option */
    p = camera_prog(&camcases[4]);
    {
        struct ta_emit_params ep;
        ta_emit_params_default(&ep);
        ep.backend = "rsl";
        ep.part = "rib";
        ep.options = "lit";
        assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
        ep.part = "surface";
        assert_int_equal(ta_emit(p, &ep, &t, &err), 0);
        ta_text_free(&t);
    }
    prog_free(p);
}

/* The view shader's camera in C float, formula for formula as
 * backends/rsl_view.c prints it: from the window coordinate (wx, wy) to
 * the hit point and the normal; returns the hit flag. */
static int view_emulated(const struct ta_scene_settings *st, float wx, float wy, float hit[3],
                         float nrm[3])
{
    const struct ta_camera *c = &st->camera;
    const float z = (float)st->view.z, D = (float)c->distance, r = (float)c->radius;
    const float rr = (float)(c->radius * c->radius);
    const int persp = c->projection == TA_PROJ_PERSPECTIVE;
    float sx = 0, sy = 0, disc, sq;
    int h, k;
    if (persp) {
        float tx = (float)tan(c->fov * 3.141592653589793 / 360.0);
        sx = wx * tx;
        sy = wy * tx;
    }
    if (c->kind == TA_CAMERA_PLANE) {
        hit[0] = persp ? D * sx : wx;
        hit[1] = persp ? D * sy : wy;
        hit[2] = z;
        nrm[0] = nrm[1] = 0;
        nrm[2] = 1;
        return 1;
    }
    if (!persp) {
        const double r2 = c->radius * c->radius;
        const float hi = (float)r2, lo = (float)(r2 - (double)hi);
        const float oz = (float)(st->view.z + c->distance);
        disc = (hi - (wx * wx + wy * wy)) + lo;
        sq = sqrtf(disc > 0 ? disc : 0);
        hit[0] = wx;
        hit[1] = wy;
        hit[2] = oz < sq ? -sq : sq;
        h = disc < 0 ? 0 : (oz + sq < 0 ? 0 : 1);
    } else {
        const double dd = c->distance * c->distance - c->radius * c->radius;
        const float q = sx * sx + sy * sy;
        float s;
        disc = rr - q * (float)dd;
        sq = sqrtf(disc > 0 ? disc : 0);
        if (dd >= 0) {
            s = (float)dd / (D + sq);
            hit[2] = (D * sq + rr) / (D + sq);
        } else {
            s = (D + sq) / (1 + q);
            hit[2] = (D * q - sq) / (1 + q);
        }
        hit[0] = s * sx;
        hit[1] = s * sy;
        h = disc < 0 ? 0 : 1;
    }
    for (k = 0; k < 3; k++)
        nrm[k] = hit[k] / r;
    return h;
}

static void test_view_maths(void **state)
{
    static const int sizes[][2] = { { 64, 64 }, { 128, 64 }, { 48, 80 } };
    size_t k, si;
    (void)state;
    for (k = 0; k < sizeof(camcases) / sizeof(camcases[0]); k++) {
        for (si = 0; si < sizeof(sizes) / sizeof(sizes[0]); si++) {
            struct ta_scene_settings st;
            const struct ta_view *v = &camcases[k].v;
            double maxh = 0, maxn = 0;
            int i, j, W = sizes[si][0], H = sizes[si][1], nhit = 0;
            ta_scene_settings_default(&st);
            st.camera = camcases[k].c;
            st.view = *v;
            st.width = W;
            st.height = H;
            for (j = 0; j < H; j++) {
                for (i = 0; i < W; i++) {
                    double hd[3], nd[3];
                    float hf[3], nf[3], wx, wy;
                    int a, b, q;
                    /* P at the pixel centre, in float (the RIB's window) */
                    if (st.camera.projection == TA_PROJ_PERSPECTIVE) {
                        wx = (float)(2.0 * (i + 0.5) / W - 1.0);
                        wy = (float)((1.0 - 2.0 * (j + 0.5) / H) * H / W);
                    } else {
                        wx = (float)(v->x0 + (i + 0.5) * (v->x1 - v->x0) / W);
                        wy = (float)(v->y1 - (j + 0.5) * (v->y1 - v->y0) / H);
                    }
                    a = ta_camera_ray(&st, i, j, hd, nd);
                    b = view_emulated(&st, wx, wy, hf, nf);
                    if (a != b) {
                        print_error("%s, %dx%d: pixel (%d, %d): the reference %s, the view "
                                    "shader %s\n", camcases[k].what, W, H, i, j,
                                    a ? "hits" : "misses", b ? "hits" : "misses");
                        fail();
                    }
                    if (!a)
                        continue;
                    nhit++;
                    /* the cosine between the normal and the ray: a tangent ray
                     * magnifies the rounding of P (the pixel centre in float) */
                    {
                        double dir[3], len, cosi;
                        if (st.camera.projection == TA_PROJ_PERSPECTIVE) {
                            dir[0] = hd[0];
                            dir[1] = hd[1];
                            dir[2] = hd[2] - ((st.camera.kind == TA_CAMERA_PLANE ? v->z : 0) +
                                              st.camera.distance);
                        } else {
                            dir[0] = dir[1] = 0;
                            dir[2] = -1;
                        }
                        len = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
                        cosi = fabs(nd[0] * dir[0] + nd[1] * dir[1] + nd[2] * dir[2]) / len;
                        for (q = 0; q < 3; q++) {
                            double eh = fabs((double)hf[q] - hd[q]) * cosi;
                            double en = fabs((double)nf[q] - nd[q]) * cosi;
                            maxh = eh > maxh ? eh : maxh;
                            maxn = en > maxn ? en : maxn;
                        }
                    }
                }
            }
            printf("view camera %-38s %3dx%-3d: %4d hits; max |diff| cos(incidence): "
                   "hit %.3g, normal %.3g\n", camcases[k].what, W, H, nhit, maxh, maxn);
            assert_true(nhit > 0);
            assert_true(maxh <= 5e-7);
            assert_true(maxn <= 5e-7);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_structure_scenes),
        cmocka_unit_test(test_structure_ops),
        cmocka_unit_test(test_printed_details),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_compiled_as_cxx),
        cmocka_unit_test(test_rib),
        cmocka_unit_test(test_view_structure),
        cmocka_unit_test(test_view_errors),
        cmocka_unit_test(test_view_maths),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
