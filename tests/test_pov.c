/*
 * test_pov.c: the POV-Ray 3.7 SDL emitter.
 *
 * Conformance: POV-Ray parses a scene made of emitted include texts (each
 * with its own prefix, one per program and time) and evaluates their
 * functions at parse time, printing the values with #debug into a file
 * (+GD) in a form that reads back exactly; the values are compared with
 * ta_eval in double. Exact mode must agree bit for bit (and so within the
 * required 1e-9). Structure: the forbidden directives, determinism,
 * prefixes, parts, the INI. Render: a 32 x 32 MAIN scene rendered to a
 * 16-bit PPM (+FP16: the same pipeline as PNG, but readable without a
 * library) is compared with the C reference renderer pixel by pixel.
 *
 * POV-Ray runs in a private mkdtemp directory with HOME pointed there (an
 * empty $HOME/.povray/3.7/povray.conf) and POVINI set to an INI written
 * there. Two tests (see main()): `test_pov emit` (structure, INI, errors)
 * needs no POV-Ray; `test_pov povray` (conformance, pigments, renders)
 * exits 77 without povray on PATH, or fails when TA_REQUIRE names povray.
 */
#include <dirent.h>
#include <fcntl.h>
#include <stdarg.h>
#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "test_common.h"
#include "test_prog.h"

#include "ir.h"
#include "prog_int.h"
#include <texanim/texanim.h>

/* ------------------------------------------------------------------------
 * A growable string.
 */
struct tbuf {
    char *d;
    size_t n, cap;
};

#if defined(__GNUC__)
#define TP_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define TP_PRINTF(a, b)
#endif

static void tb_printf(struct tbuf *b, const char *fmt, ...) TP_PRINTF(2, 3);

static void tb_printf(struct tbuf *b, const char *fmt, ...)
{
    va_list ap;
    int n;
    va_start(ap, fmt);
    n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    assert_true(n >= 0);
    if (b->n + (size_t)n + 1 > b->cap) {
        size_t nc = (b->n + (size_t)n + 1) * 2;
        char *nd = realloc(b->d, nc);
        assert_non_null(nd);
        b->d = nd;
        b->cap = nc;
    }
    va_start(ap, fmt);
    vsnprintf(b->d + b->n, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->n += (size_t)n;
}

static void tb_puts(struct tbuf *b, const char *s)
{
    tb_printf(b, "%s", s);
}

static void tb_free(struct tbuf *b)
{
    free(b->d);
    memset(b, 0, sizeof(*b));
}

/* ------------------------------------------------------------------------
 * Running POV-Ray in a sandbox.
 */
struct sandbox {
    char dir[64];
    char home[128];
    char ini[128];
};

static void sb_write(const struct sandbox *sb, const char *name, const char *text, size_t len)
{
    char path[256];
    FILE *f;
    snprintf(path, sizeof(path), "%s/%s", sb->dir, name);
    f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(text, 1, len, f), len);
    assert_int_equal(fclose(f), 0);
}

static char *sb_read(const struct sandbox *sb, const char *name, size_t *len)
{
    char path[256];
    FILE *f;
    char *d;
    long n;
    snprintf(path, sizeof(path), "%s/%s", sb->dir, name);
    f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    d = malloc((size_t)n + 1);
    assert_non_null(d);
    assert_int_equal(fread(d, 1, (size_t)n, f), (size_t)n);
    d[n] = 0;
    fclose(f);
    if (len)
        *len = (size_t)n;
    return d;
}

static void sb_open(struct sandbox *sb)
{
    char path[256];
    static const char *const libs[] = { "/usr/share/povray-3.7/include",
                                        "/usr/local/share/povray-3.7/include" };
    struct tbuf ini;
    size_t i;
    const char *tmp = getenv("TMPDIR");
    if (!tmp || !*tmp || strlen(tmp) > 40)
        tmp = "/tmp";
    snprintf(sb->dir, sizeof(sb->dir), "%s/ta_pov_XXXXXX", tmp);
    assert_non_null(mkdtemp(sb->dir));
    snprintf(sb->home, sizeof(sb->home), "%s/home", sb->dir);
    assert_int_equal(mkdir(sb->home, 0700), 0);
    snprintf(path, sizeof(path), "%s/.povray", sb->home);
    assert_int_equal(mkdir(path, 0700), 0);
    snprintf(path, sizeof(path), "%s/.povray/3.7", sb->home);
    assert_int_equal(mkdir(path, 0700), 0);
    sb_write(sb, "home/.povray/3.7/povray.conf", "", 0);
    snprintf(sb->ini, sizeof(sb->ini), "%s/test.ini", sb->dir);
    /* the system INI is not read: name the include directory here */
    memset(&ini, 0, sizeof(ini));
    tb_puts(&ini, "; texanim test INI (POVINI)\n");
    for (i = 0; i < sizeof(libs) / sizeof(libs[0]); i++)
        if (access(libs[i], R_OK) == 0)
            tb_printf(&ini, "Library_Path=%s\n", libs[i]);
    sb_write(sb, "test.ini", ini.d, ini.n);
    tb_free(&ini);
}

static void sb_close(struct sandbox *sb)
{
    char path[512];
    DIR *d;
    struct dirent *de;
    if (getenv("TA_POV_KEEP")) {
        print_message("kept %s\n", sb->dir);
        return;
    }
    d = opendir(sb->dir);
    if (d) {
        while ((de = readdir(d)) != NULL) {
            if (!strcmp(de->d_name, ".") || !strcmp(de->d_name, "..") ||
                !strcmp(de->d_name, "home"))
                continue;
            snprintf(path, sizeof(path), "%s/%s", sb->dir, de->d_name);
            unlink(path);
        }
        closedir(d);
    }
    snprintf(path, sizeof(path), "%s/.povray/3.7/povray.conf", sb->home);
    unlink(path);
    snprintf(path, sizeof(path), "%s/.povray/3.7", sb->home);
    rmdir(path);
    snprintf(path, sizeof(path), "%s/.povray", sb->home);
    rmdir(path);
    rmdir(sb->home);
    rmdir(sb->dir);
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Runs povray with the given arguments (NULL-terminated) in the sandbox;
 * returns its exit status. stdout and stderr go to out.txt and err.txt. */
static int sb_run(const struct sandbox *sb, const char *const *args, double *secs)
{
    const char *argv[32];
    double t0 = now_seconds();
    pid_t pid;
    int st = 0, n = 0;
    argv[n++] = "povray";
    while (*args && n < 31)
        argv[n++] = *args++;
    argv[n] = NULL;
    pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        int fo, fe;
        if (chdir(sb->dir) != 0)
            _exit(126);
        setenv("HOME", sb->home, 1);
        setenv("POVINI", sb->ini, 1);
        fo = open("out.txt", O_WRONLY | O_CREAT | O_TRUNC, 0600);
        fe = open("err.txt", O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (fo < 0 || fe < 0)
            _exit(126);
        dup2(fo, 1);
        dup2(fe, 2);
        close(fo);
        close(fe);
        execvp("povray", (char *const *)argv);
        _exit(127);
    }
    assert_true(waitpid(pid, &st, 0) == pid);
    if (secs)
        *secs = now_seconds() - t0;
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* Prints POV-Ray's parse and trace time lines, and the error output when
 * the run failed. */
static void sb_report(const struct sandbox *sb, const char *what, int status, double secs)
{
    char *e = sb_read(sb, "err.txt", NULL), *line;
    char parse[128] = "", trace[128] = "";
    if (e) {
        if ((line = strstr(e, "Parse Time:")) != NULL)
            sscanf(line, "Parse Time: %127[^\n]", parse);
        if ((line = strstr(e, "Trace Time:")) != NULL)
            sscanf(line, "Trace Time: %127[^\n]", trace);
    }
    print_message("%s: povray exit %d, %.2f s wall; parse %s; trace %s\n", what, status, secs,
                  parse, trace);
    if (status != 0 && e) {
        size_t n = strlen(e);
        print_message("%s\n", n > 3000 ? e + n - 3000 : e);
    }
    free(e);
}

/* Writes `len` bytes of `text` as `file` in the sandbox and renders it at
 * 1x1 without output: the scene's #debug lines, returned as sb_read()
 * returns debug.txt (the run must succeed). */
static char *sb_debug(struct sandbox *sb, const char *file, const char *text, size_t len,
                      const char *what)
{
    char iarg[64];
    const char *args[] = { iarg, "+W1", "+H1", "-D", "-F", "+GDdebug.txt", NULL };
    double secs;
    int status;
    snprintf(iarg, sizeof(iarg), "+I%s", file);
    sb_write(sb, file, text, len);
    status = sb_run(sb, args, &secs);
    sb_report(sb, what, status, secs);
    assert_int_equal(status, 0);
    return sb_read(sb, "debug.txt", NULL);
}

/* Renders `file` of the sandbox at w x h, unantialiased, into render.ppm
 * (16 bits per channel, linear: File_Gamma 1); the run must succeed. */
static void sb_render_ppm(struct sandbox *sb, const char *file, int w, int h, const char *what)
{
    char iarg[64], warg[16], harg[16];
    const char *args[] = { iarg, warg, harg, "-D", "-A", "+FP16", "File_Gamma=1.0",
                           "+Orender.ppm", NULL };
    double secs;
    int status;
    snprintf(iarg, sizeof(iarg), "+I%s", file);
    snprintf(warg, sizeof(warg), "+W%d", w);
    snprintf(harg, sizeof(harg), "+H%d", h);
    status = sb_run(sb, args, &secs);
    sb_report(sb, what, status, secs);
    assert_int_equal(status, 0);
}

/* ------------------------------------------------------------------------
 * Programs.
 */


enum variant { VAR_VARYING, VAR_MIXED, VAR_UNIFORM, VAR_COUNT };

/* One op with varying, mixed (first argument varying, the rest depending
 * on time only) or uniform (time only) arguments. */
static struct ta_prog *op_prog(int op, int variant, int32_t i0, int32_t i1, int nargs_spline)
{
    struct ta_prog *p = prog_new();
    struct ta_ir *ir = &p->ir;
    const struct ta_opinfo *oi = &ta_opinfo[op];
    uint32_t P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0);
    uint32_t X = ta_ir_op1(ir, TA_OP_VX, P), Y = ta_ir_op1(ir, TA_OP_VY, P);
    uint32_t Z = ta_ir_op1(ir, TA_OP_VZ, P);
    uint32_t T = ta_ir_op(ir, TA_OP_NTIME, NULL, 0, 0, 0);
    uint32_t vf[5], uf[5], args[TA_SPLINE_MAX_KNOTS + 1], res, color, value;
    int nargs = oi->nargs, k;
    vf[0] = X;
    vf[1] = Y;
    vf[2] = Z;
    vf[3] = ta_ir_op2(ir, TA_OP_ADD, X, Y);
    vf[4] = T;
    uf[0] = T;
    uf[1] = ta_ir_op2(ir, TA_OP_SUB, ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 2), T),
                      ta_ir_const(ir, 1));
    uf[2] = ta_ir_op2(ir, TA_OP_ADD, T, ta_ir_const(ir, 0.5));
    uf[3] = ta_ir_op2(ir, TA_OP_SUB, ta_ir_const(ir, 0.25), ta_ir_op2(ir, TA_OP_MUL, T, T));
    uf[4] = ta_ir_op1(ir, TA_OP_SIN, ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 3), T));
    if (op == TA_OP_SPLINE || op == TA_OP_SPLINEV)
        nargs = nargs_spline;
    for (k = 0; k < nargs; k++) {
        char want = (char)toupper((unsigned char)(oi->nargs >= 0 ? oi->args[k] : oi->args[k ? 1 : 0]));
        int vary = variant == VAR_VARYING || (variant == VAR_MIXED && k == 0);
        const uint32_t *f = vary ? vf : uf;
        if (want == 'V')
            args[k] = vary && k == 0 ? P
                                     : ta_ir_op3(ir, TA_OP_VEC, f[(k + 1) % 4], f[k % 4],
                                                 vary ? T : f[(k + 2) % 5]);
        else
            args[k] = f[k % 5];
    }
    if (op == TA_OP_FBM || op == TA_OP_TURB) {
        args[1] = ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 2.5), T);
        args[2] = variant == VAR_MIXED ? ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 1.5), T)
                                       : ta_ir_const(ir, 2);
        args[3] = variant == VAR_MIXED ? ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 0.3), T)
                                       : ta_ir_const(ir, 0.5);
    }
    if (op == TA_OP_FBM4 || op == TA_OP_TURB4) {
        args[2] = ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 2.5), T);
        args[3] = ta_ir_const(ir, 2);
        args[4] = ta_ir_const(ir, 0.5);
    }
    if (op == TA_OP_SPLINE || op == TA_OP_SPLINEV) {
        /* the value sweeps past both ends of [0,1] */
        uint32_t a0 = variant == VAR_UNIFORM ? ta_ir_op2(ir, TA_OP_SUB, ta_ir_op2(ir, TA_OP_MUL,
                                                         ta_ir_const(ir, 1.6), T),
                                                         ta_ir_const(ir, 0.3))
                                             : X;
        args[0] = ta_ir_op2(ir, TA_OP_ADD, ta_ir_op2(ir, TA_OP_MUL, a0, ta_ir_const(ir, 0.3)),
                            ta_ir_const(ir, 0.5));
        if (variant == VAR_UNIFORM)
            args[0] = a0;
    }
    if (op == TA_OP_SQRT || op == TA_OP_POW)
        args[0] = ta_ir_op1(ir, TA_OP_ABS, args[0]);
    if (op == TA_OP_IMOD || op == TA_OP_REM) {
        /* integer remainders: an integer of either sign by 17 */
        args[0] = ta_ir_op1(ir, TA_OP_FLOOR, ta_ir_op2(ir, TA_OP_MUL, args[0], ta_ir_const(ir, 37)));
        args[1] = ta_ir_const(ir, 17);
    }
    res = ta_ir_op(ir, (enum ta_op)op, args, (uint32_t)nargs, i0, i1);
    assert_int_not_equal(res, 0);
    if (oi->result == TA_T_V) {
        color = res;
        value = ta_ir_op1(ir, TA_OP_VX, res);
    } else {
        color = ta_ir_op3(ir, TA_OP_VEC, res, X, res);
        value = res;
    }
    prog_finish(p, color, value);
    return p;
}

static void bind(ta_effect *e, const char *key, double a, double b, enum ta_timefn_kind kind,
                 double pp)
{
    struct ta_binding bd;
    struct ta_error err;
    memset(&bd, 0, sizeof(bd));
    ta_timefn_default(&bd.f);
    bd.a = a;
    bd.b = b;
    bd.f.kind = kind;
    bd.f.p = pp;
    assert_int_equal(ta_effect_bind(e, key, &bd, &err), 0);
}

/* Scenes from the public effects:
 *   0: fbm + palette (defaults);
 *   1: linear motion + fbm with octaves, gain and amplitude bound to time
 *      + palette;
 *   2: a looping fbm evolving in 4-D + a linear palette;
 *   3: linear motion + fbm with other fractal parameters and a
 *      one-colour palette (a constant colour). */
static ta_prog *effect_prog(int which)
{
    static const double pal[4][3] = {
        { 0, 0, 0.2 }, { 0.1, 0.5, 0.9 }, { 0.9, 0.9, 0.3 }, { 1, 1, 1 }
    };
    static const double pal2[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
    const double dir[3] = { 0.3, 1, -0.2 };
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    ta_effect *e;
    struct ta_error err;
    struct ta_scene_settings st;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    switch (which) {
    case 0:
        assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
        assert_int_equal(ta_scene_add(s, "palette", &e, &err), 0);
        assert_int_equal(ta_effect_set_colors(e, "colors", 4, pal, &err), 0);
        break;
    case 1:
        assert_int_equal(ta_scene_add(s, "linear", &e, &err), 0);
        assert_int_equal(ta_effect_set_vec3(e, "direction", dir, &err), 0);
        assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
        bind(e, "octaves", 3, 2.5, TA_TIMEFN_SMOOTHSTEP, 0);
        bind(e, "gain", 0.4, 0.2, TA_TIMEFN_IDENTITY, 0);
        bind(e, "amplitude", 1, -0.5, TA_TIMEFN_POWER, 2);
        assert_int_equal(ta_scene_add(s, "palette", &e, &err), 0);
        assert_int_equal(ta_effect_set_colors(e, "colors", 4, pal, &err), 0);
        break;
    case 2:
        assert_int_equal(ta_scene_get_settings(s, &st), 0);
        st.loop = 1;
        assert_int_equal(ta_scene_set_settings(s, &st, &err), 0);
        assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
        assert_int_equal(ta_effect_set_float(e, "evolve", 3, &err), 0);
        assert_int_equal(ta_effect_set_float(e, "octaves", 3.5, &err), 0);
        assert_int_equal(ta_effect_set_float(e, "seed", -17, &err), 0);
        assert_int_equal(ta_scene_add(s, "palette", &e, &err), 0);
        assert_int_equal(ta_effect_set_colors(e, "colors", 3, pal2, &err), 0);
        assert_int_equal(ta_effect_set_enum(e, "interp", "linear", &err), 0);
        break;
    default:
        assert_int_equal(ta_scene_add(s, "linear", &e, &err), 0);
        assert_int_equal(ta_effect_set_vec3(e, "direction", dir, &err), 0);
        assert_int_equal(ta_effect_set_float(e, "speed", 2.5, &err), 0);
        assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
        assert_int_equal(ta_effect_set_float(e, "octaves", 2.25, &err), 0);
        assert_int_equal(ta_effect_set_float(e, "lacunarity", 2.7, &err), 0);
        assert_int_equal(ta_effect_set_float(e, "gain", 0.6, &err), 0);
        assert_int_equal(ta_effect_set_float(e, "seed", 5, &err), 0);
        assert_int_equal(ta_scene_add(s, "palette", &e, &err), 0);
        assert_int_equal(ta_effect_set_colors(e, "colors", 1, pal2, &err), 0);
        break;
    }
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    ta_scene_destroy(&s);
    return p;
}

/* ------------------------------------------------------------------------
 * Emitting.
 */

/* The pov backend's outputs: the scene (with `clock`, the animation scene),
 * the include (the snippet) and the INI. */
enum { TA_PART_MAIN, TA_PART_INCLUDE, TA_PART_INI, TA_PART_RIB, TA_PART_DISPLACEMENT };

/* The text without its comment lines (the header names ntime and clock in
 * its prose); the caller frees it. */
static char *code_only(const char *t)
{
    char *c = malloc(strlen(t) + 1), *o = c;
    const char *s = t;
    assert_non_null(c);
    while (*s) {
        const char *e = strchr(s, '\n');
        size_t n = e ? (size_t)(e - s) + 1 : strlen(s);
        const char *q = s;
        while (q < s + n && (*q == ' ' || *q == '\t'))
            q++;
        if (strncmp(q, "//", 2)) {
            memcpy(o, s, n);
            o += n;
        }
        s += n;
    }
    *o = 0;
    return c;
}

static char *emit_text_sp(const ta_prog *p, const char *prefix, int part,
                          enum ta_emit_mode mode, int clock, int snippet, int splines)
{
    struct ta_emit_params ep;
    struct ta_text t;
    struct ta_error err;
    char opts[64] = "";
    int r;
    if (snippet)
        part = TA_PART_INCLUDE;
    ta_emit_params_default(&ep);
    ep.backend = "pov";
    ep.prefix = prefix;
    ep.part = part == TA_PART_INCLUDE ? "include" : part == TA_PART_INI ? "ini"
            : clock ? "animation" : "scene";
    ep.mode = mode;
    if (clock && part == TA_PART_INCLUDE)
        strcat(opts, "clock,");
    if (splines && part != TA_PART_INI)
        strcat(opts, "native-splines");
    ep.options = opts;
    r = ta_emit(p, &ep, &t, &err);
    if (r != 0)
        print_error("ta_emit: %s\n", err.msg);
    assert_int_equal(r, 0);
    assert_int_equal(strlen(t.data), t.len);
    return t.data;
}

static char *emit_text(const ta_prog *p, const char *prefix, int part,
                       enum ta_emit_mode mode, int clock, int snippet)
{
    return emit_text_sp(p, prefix, part, mode, clock, snippet, 0);
}

/* ------------------------------------------------------------------------
 * Conformance.
 */

struct points {
    size_t n;
    double *x, *y, *z;
};

static void points_make(struct points *pt, size_t nrand, uint64_t seed, double range)
{
    static const double special[][3] = {
        { 0, 0, 0 }, { 1, 2, 3 }, { -1, -2, -3 }, { 0.5, -0.5, 0.25 }, { 288.75, -289.5, 577.25 },
        { -1e-300, 1e-300, -0.0 }, { 1e6 + 0.3, -2.5e6 - 0.7, 123456.789 },
        { 3e9 + 0.25, -2.5e9 - 0.5, 2147483000.5 }, { -2147483100.25, 2147483647.5, 1e12 + 0.125 },
        { 4, -4, 3.999999999 }, { 0.999999999999, -0.999999999999, 2 },
    };
    size_t ns = sizeof(special) / sizeof(special[0]), i;
    pt->n = nrand + ns;
    pt->x = malloc(pt->n * sizeof(double));
    pt->y = malloc(pt->n * sizeof(double));
    pt->z = malloc(pt->n * sizeof(double));
    assert_true(pt->x && pt->y && pt->z);
    for (i = 0; i < ns; i++) {
        pt->x[i] = special[i][0];
        pt->y[i] = special[i][1];
        pt->z[i] = special[i][2];
    }
    for (i = ns; i < pt->n; i++) {
        pt->x[i] = test_rng_range(&seed, -range, range);
        pt->y[i] = test_rng_range(&seed, -range, range);
        pt->z[i] = test_rng_range(&seed, -range, range);
    }
}

static void points_free(struct points *pt)
{
    free(pt->x);
    free(pt->y);
    free(pt->z);
}

/* TSTP(v) prints v so that it reads back exactly: %.20f for |v| >= 1e-3
 * (17 or more significant digits), otherwise, subnormal numbers included,
 * a mantissa in [1, 2) scaled by exact powers of two (two factors: 2^1074
 * alone would overflow) and its exponent ("m p k" = m * 2^k); zero prints
 * as zero. Each record ends with ';'. */
static const char tstp_macro[] =
    "#macro TSTP(V)\n"
    "  #local TSTA = abs(V);\n"
    "  #if (TSTA * 1e3 < 1 & TSTA > 0)\n"
    "    #local TSTK = floor(ln(TSTA) / ln(2));\n"
    "    #debug concat(str(V * pow(2, 600) * pow(2, -TSTK - 600), 0, 20), \"p\", str(TSTK, 0, 0), \";\\n\")\n"
    "  #else\n"
    "    #debug concat(str(V, 0, 20), \";\\n\")\n"
    "  #end\n"
    "#end\n";

/* Reads one TSTP record. */
static int read_record(char **s, double *v)
{
    char *e;
    *v = strtod(*s, &e);
    if (e == *s)
        return -1;
    if (*e == 'p') {
        char *e2;
        long k = strtol(e + 1, &e2, 10);
        if (e2 == e + 1)
            return -1;
        *v = ldexp(*v, (int)k);
        e = e2;
    }
    if (*e != ';')
        return -1;
    *s = e + 1;
    return 0;
}

static void points_sdl(struct tbuf *b, const struct points *pt)
{
    size_t i;
    int c;
    const double *v[3];
    static const char *const nm[3] = { "TSTX", "TSTY", "TSTZ" };
    v[0] = pt->x;
    v[1] = pt->y;
    v[2] = pt->z;
    tb_printf(b, "#declare TSTN = %zu;\n", pt->n);
    for (c = 0; c < 3; c++) {
        tb_printf(b, "#declare %s = array[%zu] {", nm[c], pt->n);
        for (i = 0; i < pt->n; i++)
            tb_printf(b, "%s%s%.17g", i ? "," : "", i % 4 ? " " : "\n  ", v[c][i]);
        tb_puts(b, "\n}\n");
    }
}

/* One program at one time: the include text and the loop that prints its
 * four functions at every point. */
struct unit {
    const ta_prog *p;
    double t;
    int native;
    int splines; /* ep.native_splines */
};

static void unit_sdl(struct tbuf *b, const struct unit *u, const char *prefix, int fold,
                     int clock)
{
    char *inc;
    ta_prog *f = NULL;
    struct ta_error err;
    if (fold) {
        assert_int_equal(ta_prog_fold(&f, u->p, u->t, &err), 0);
        inc = emit_text_sp(f, prefix, TA_PART_INCLUDE,
                           u->native ? TA_EMIT_NATIVE : TA_EMIT_EXACT, clock, 0, u->splines);
        ta_prog_destroy(&f);
        {
            char *code = code_only(inc);
            assert_null(strstr(code, "ntime"));
            free(code);
        }
    } else {
        inc = emit_text_sp(u->p, prefix, TA_PART_INCLUDE,
                           u->native ? TA_EMIT_NATIVE : TA_EMIT_EXACT, clock, 0, u->splines);
    }
    tb_puts(b, inc);
    free(inc);
    if (!fold && !clock) {
        /* through the macro, at the unit's time: no ntime is declared (the
         * file's own functions are at 0, the macro's at t) */
        int c;
        for (c = 0; c < 4; c++)
            tb_printf(b, "#declare %s_f%d = %s_function(%.17g, %d);\n", prefix, c, prefix,
                      u->t, c);
        tb_printf(b,
                  "#declare TSTI = 0;\n"
                  "#while (TSTI < TSTN)\n"
                  "TSTP(%s_f0(TSTX[TSTI], TSTY[TSTI], TSTZ[TSTI]))\n"
                  "TSTP(%s_f1(TSTX[TSTI], TSTY[TSTI], TSTZ[TSTI]))\n"
                  "TSTP(%s_f2(TSTX[TSTI], TSTY[TSTI], TSTZ[TSTI]))\n"
                  "TSTP(%s_f3(TSTX[TSTI], TSTY[TSTI], TSTZ[TSTI]))\n"
                  "#declare TSTI = TSTI + 1;\n"
                  "#end\n",
                  prefix, prefix, prefix, prefix);
        return;
    }
    tb_printf(b,
              "#declare TSTI = 0;\n"
              "#while (TSTI < TSTN)\n"
              "TSTP(%s_value(TSTX[TSTI], TSTY[TSTI], TSTZ[TSTI]))\n"
              "TSTP(%s_r(TSTX[TSTI], TSTY[TSTI], TSTZ[TSTI]))\n"
              "TSTP(%s_g(TSTX[TSTI], TSTY[TSTI], TSTZ[TSTI]))\n"
              "TSTP(%s_b(TSTX[TSTI], TSTY[TSTI], TSTZ[TSTI]))\n"
              "#declare TSTI = TSTI + 1;\n"
              "#end\n",
              prefix, prefix, prefix, prefix);
}

struct stats {
    double maxabs, maxrel;
    size_t n, same, bad;
    size_t differ; /* not bit-identical */
};

static void cmp_value(struct stats *st, double pv, double ref, const char *what, size_t unit,
                      size_t pt, int ch)
{
    double d, rel;
    st->n++;
    if (pv != pv || ref != ref) {
        if (!(pv != pv && ref != ref)) {
            if (st->bad++ < 10)
                print_message("%s unit %zu point %zu ch %d: pov %.17g ref %.17g\n", what, unit,
                              pt, ch, pv, ref);
        } else {
            st->same++;
        }
        return;
    }
    if (pv == ref) {
        st->same++;
        return;
    }
    d = fabs(pv - ref);
    rel = d / (fabs(ref) > 1 ? fabs(ref) : 1);
    st->differ++;
    if (d > st->maxabs)
        st->maxabs = d;
    if (rel > st->maxrel)
        st->maxrel = rel;
    if (rel > 1e-9 && st->bad++ < 10)
        print_message("%s unit %zu point %zu ch %d: pov %.17g ref %.17g\n", what, unit, pt, ch,
                      pv, ref);
}

/* Evaluates units in one POV-Ray run; fold selects folded programs (one
 * per time), otherwise the unfolded programs read ntime. clock_arg, when
 * set, is the +K option (clock mode: one time, read back from POV-Ray). */
static void run_conformance(const char *what, const struct unit *units, size_t nunits,
                            const struct points *pt, int fold, const char *clock_arg,
                            struct stats *st, int check)
{
    struct sandbox sb;
    struct tbuf scene;
    char prefix[24], *out, *s, *e;
    const char *args[12];
    double secs, pclock = 0, *x, *r, *g, *b, *v;
    size_t i, j, nargs = 0;
    int status;
    memset(&scene, 0, sizeof(scene));
    tb_puts(&scene, "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n");
    tb_puts(&scene, tstp_macro);
    points_sdl(&scene, pt);
    if (clock_arg)
        tb_puts(&scene, "#debug concat(str(clock, 0, 20), \";\\n\")\n");
    for (i = 0; i < nunits; i++) {
        snprintf(prefix, sizeof(prefix), "U%zu", i);
        unit_sdl(&scene, &units[i], prefix, fold, clock_arg != NULL);
    }
    sb_open(&sb);
    sb_write(&sb, "conf.pov", scene.d, scene.n);
    args[nargs++] = "+Iconf.pov";
    args[nargs++] = "+W1";
    args[nargs++] = "+H1";
    args[nargs++] = "-D";
    args[nargs++] = "-F";
    args[nargs++] = "+GDdebug.txt";
    if (clock_arg)
        args[nargs++] = clock_arg;
    args[nargs] = NULL;
    status = sb_run(&sb, args, &secs);
    sb_report(&sb, what, status, secs);
    assert_int_equal(status, 0);
    out = sb_read(&sb, "debug.txt", NULL);
    assert_non_null(out);
    /* records end with ';'; the stream wraps long lines anywhere */
    for (s = e = out; *s; s++)
        if (*s != ' ' && *s != '\n' && *s != '\r' && *s != '\t')
            *e++ = *s;
    *e = 0;
    s = out;
    if (clock_arg) {
        pclock = strtod(s, &e);
        assert_true(e != s && *e == ';');
        s = e + 1;
    }
    x = malloc(5 * pt->n * sizeof(double));
    assert_non_null(x);
    r = x + pt->n;
    g = r + pt->n;
    b = g + pt->n;
    v = b + pt->n;
    for (i = 0; i < nunits; i++) {
        double t = clock_arg ? pclock : units[i].t;
        assert_int_equal(ta_eval(units[i].p, t, pt->n, pt->x, pt->y, pt->z, r, g, b, v), 0);
        for (j = 0; j < pt->n; j++) {
            double pv[4];
            int c;
            for (c = 0; c < 4; c++) {
                if (read_record(&s, &pv[c]) < 0) {
                    print_error("%s: bad debug output at unit %zu point %zu: %.40s\n", what, i,
                                j, s);
                    fail();
                }
            }
            if (check) {
                cmp_value(st, pv[0], v[j], what, i, j, 0);
                cmp_value(st, pv[1], r[j], what, i, j, 1);
                cmp_value(st, pv[2], g[j], what, i, j, 2);
                cmp_value(st, pv[3], b[j], what, i, j, 3);
            } else {
                for (c = 0; c < 4; c++) {
                    st->n++;
                    if (!(pv[c] - pv[c] == 0))
                        st->bad++;
                }
            }
        }
    }
    assert_int_equal(*s, 0);
    free(x);
    free(out);
    tb_free(&scene);
    sb_close(&sb);
}

static void report(const char *what, const struct stats *st)
{
    print_message("%s: %zu values, %zu bit-identical, %zu differ, max |diff| %.3g, "
                  "max relative %.3g, %zu bad\n",
                  what, st->n, st->same, st->differ, st->maxabs, st->maxrel, st->bad);
}

/* The read-back itself is exact: values made in SDL as m * pow(2, k),
 * normal, subnormal down to 2^-1074, zero, negative, around the 1e-3
 * switch of TSTP and large, printed by TSTP and read by read_record, equal
 * ldexp(m, k) bit for bit. Without it "bit for bit" could hide a rounding
 * in the printing (as it did below 1e-307 before). */
static void test_readback_exact(void **state)
{
    static const struct { double m; int k; } vals[] = {
        { 1, -1074 }, { -3, -1074 }, { 12345, -1074 }, { 1.5, -1030 }, { -1.75, -1023 },
        { 1, -1022 }, { 1.9999999999999998, -1022 }, { 1.2345678901234567, -700 },
        { -1, -11 }, { 1.0000000000000002, -10 }, { 1.9999999999999998, -10 },
        { 1, -9 }, { -1.3333333333333333, 0 }, { 1.1, 40 }, { -1.5, 1000 }, { 0, 0 },
    };
    size_t nv = sizeof(vals) / sizeof(vals[0]), i;
    struct sandbox sb;
    struct tbuf scene;
    char *out, *s, *e;
    (void)state;
    memset(&scene, 0, sizeof(scene));
    tb_puts(&scene, "#version 3.7;\n");
    tb_puts(&scene, tstp_macro);
    for (i = 0; i < nv; i++) /* m * 2^k is exact: the m have few enough bits */
        tb_printf(&scene, "TSTP(%.17g * pow(2, %d))\n", vals[i].m, vals[i].k);
    sb_open(&sb);
    out = sb_debug(&sb, "rb.pov", scene.d, scene.n, "read-back");
    assert_non_null(out);
    for (s = e = out; *s; s++)
        if (*s != ' ' && *s != '\n' && *s != '\r' && *s != '\t')
            *e++ = *s;
    *e = 0;
    s = out;
    for (i = 0; i < nv; i++) {
        double got, want = ldexp(vals[i].m, vals[i].k);
        assert_int_equal(read_record(&s, &got), 0);
        if (memcmp(&got, &want, sizeof(got)) != 0 && !(got == 0 && want == 0)) {
            print_error("read-back of %.17g * 2^%d: %a, want %a\n", vals[i].m, vals[i].k, got,
                        want);
            fail();
        }
    }
    assert_int_equal(*s, 0);
    free(out);
    tb_free(&scene);
    sb_close(&sb);
}

/* Every op of the IR, with varying, mixed and uniform arguments, at three
 * times (unfolded: POV-Ray computes the uniform values from ntime). */
static void test_conformance_ops(void **state)
{
    struct unit units[768];
    struct ta_prog *progs[768];
    size_t nu = 0, np = 0, i;
    struct points pt;
    struct stats st;
    static const double times[3] = { 0.1, 0.6, 0.95 };
    int op, var, k;
    (void)state;
    memset(units, 0, sizeof(units));
    for (op = TA_OP_ADD; op < TA_OP_COUNT; op++) {
        if (op == TA_OP_CALL) /* only in expanded programs */
            continue;
        for (var = 0; var < VAR_COUNT; var++) {
            int nb = op == TA_OP_SPLINE || op == TA_OP_SPLINEV ? TA_SPLINE_BASIS_COUNT : 1, bi;
            for (bi = 0; bi < nb; bi++) {
                int32_t i0 = 3, i1 = 0;
                int nsp = 7;
                if (op == TA_OP_SPLINE || op == TA_OP_SPLINEV) {
                    i0 = bi;
                    nsp = bi == TA_SPLINE_BEZIER ? 8 : 7;
                    if (bi == TA_SPLINE_HERMITE)
                        nsp = 7; /* 6 knots */
                }
                if (op == TA_OP_NOISE4 || op == TA_OP_FBM4 || op == TA_OP_TURB4)
                    i1 = var == VAR_MIXED ? 0 : 5;
                if (op >= TA_OP_NOISE3 && op <= TA_OP_TURB4 && var == VAR_UNIFORM)
                    i0 = -123457;
                progs[np] = op_prog(op, var, i0, i1, nsp);
                for (k = 0; k < 3; k++) {
                    units[nu].p = progs[np];
                    units[nu].t = times[k];
                    units[nu].native = 0;
                    nu++;
                }
                np++;
            }
        }
    }
    /* noise seeds and periods */
    {
        static const int32_t seeds[] = { 0, -1, 288, 289, 1000000, -1000000 };
        for (k = 0; k < (int)(sizeof(seeds) / sizeof(seeds[0])); k++) {
            progs[np] = op_prog(k % 2 ? TA_OP_NOISE4 : TA_OP_VNOISE3, VAR_VARYING, seeds[k],
                                k == 1 ? 1 : k == 3 ? 289 : 7, 7);
            units[nu].p = progs[np++];
            units[nu].t = 0.3;
            units[nu].native = 0;
            nu++;
        }
    }
    /* constants POV-Ray's function compiler would rewrite: x/c becomes
     * x*(1/c) and pow(x, 2..8) products unless the emitter hides them */
    {
        static const double cs[] = { 2, 3, 4, 5, 6, 7, 8, 0.5, -1, 0.1, 10 };
        for (k = 0; k < (int)(sizeof(cs) / sizeof(cs[0])); k++) {
            struct ta_prog *q = prog_new();
            struct ta_ir *ir = &q->ir;
            uint32_t P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0);
            uint32_t X = ta_ir_op1(ir, TA_OP_VX, P), Y = ta_ir_op1(ir, TA_OP_VY, P);
            uint32_t c = ta_ir_const(ir, cs[k]);
            uint32_t pw = ta_ir_op2(ir, TA_OP_POW, ta_ir_op1(ir, TA_OP_ABS, X), c);
            uint32_t dv = ta_ir_op2(ir, TA_OP_DIV, Y, c);
            prog_finish(q, ta_ir_op3(ir, TA_OP_VEC, pw, dv, ta_ir_op2(ir, TA_OP_DIV, c, X)), pw);
            progs[np] = q;
            units[nu].p = progs[np++];
            units[nu].t = 0;
            units[nu].native = 0;
            nu++;
        }
    }
    /* more live values than a POV-Ray function takes parameters: a spline
     * over 60 varying knots, each read by four segments */
    {
        struct ta_prog *q = prog_new();
        struct ta_ir *ir = &q->ir;
        uint32_t P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0);
        uint32_t X = ta_ir_op1(ir, TA_OP_VX, P), Y = ta_ir_op1(ir, TA_OP_VY, P);
        uint32_t Z = ta_ir_op1(ir, TA_OP_VZ, P), a[61], sp;
        a[0] = ta_ir_op2(ir, TA_OP_ADD, ta_ir_op2(ir, TA_OP_MUL, X, ta_ir_const(ir, 0.2)),
                         ta_ir_const(ir, 0.5));
        for (k = 1; k <= 60; k++)
            a[k] = ta_ir_op2(ir, TA_OP_ADD, ta_ir_op2(ir, TA_OP_MUL, Y, ta_ir_const(ir, k)),
                             ta_ir_op1(ir, TA_OP_SIN, ta_ir_op2(ir, TA_OP_MUL, Z,
                                                                 ta_ir_const(ir, 0.1 * k))));
        sp = ta_ir_op(ir, TA_OP_SPLINE, a, 61, TA_SPLINE_CATMULL_ROM, 0);
        prog_finish(q, ta_ir_op3(ir, TA_OP_VEC, sp, X, Y), sp);
        progs[np] = q;
        units[nu].p = progs[np++];
        units[nu].t = 0;
        units[nu].native = 0;
        nu++;
    }
    /* a program parameter (its default) */
    {
        struct ta_prog *q = prog_new();
        struct ta_ir *ir = &q->ir;
        uint32_t P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0);
        uint32_t X = ta_ir_op1(ir, TA_OP_VX, P);
        uint32_t par = ta_ir_op(ir, TA_OP_PARAM, NULL, 0, 0, 0), v;
        q->nparams = 1;
        snprintf(q->params[0].name, sizeof(q->params[0].name), "gain");
        q->params[0].def = 0.7;
        q->params[0].min = 0;
        q->params[0].max = 1;
        v = ta_ir_op2(ir, TA_OP_MUL, X, ta_ir_op2(ir, TA_OP_ADD, par, ta_ir_const(ir, 0.125)));
        prog_finish(q, ta_ir_op3(ir, TA_OP_VEC, v, par, X), v);
        progs[np] = q;
        units[nu].p = progs[np++];
        units[nu].t = 0;
        units[nu].native = 0;
        nu++;
    }
    assert_true(nu <= 768);
    points_make(&pt, 50, 0xabcdefu, 4);
    memset(&st, 0, sizeof(st));
    run_conformance("ops", units, nu, &pt, 0, NULL, &st, 1);
    report("exact, every op (unfolded, ntime at parse time)", &st);
    assert_int_equal(st.bad, 0);
    assert_true(st.maxrel <= 1e-9);
    assert_int_equal(st.differ, 0);
    for (i = 0; i < np; i++)
        ta_prog_destroy(&progs[i]);
    points_free(&pt);
}

/* Scenes from the public effects, folded and unfolded, at several times. */
static void test_conformance_effects(void **state)
{
    static const double times[5] = { 0, 0.3, 0.5, 0.71, 1 };
    struct unit units[32];
    ta_prog *progs[4];
    size_t nu = 0;
    struct points pt;
    struct stats st;
    int w, k, fold;
    (void)state;
    memset(units, 0, sizeof(units));
    for (w = 0; w < 4; w++)
        progs[w] = effect_prog(w);
    for (w = 0; w < 4; w++)
        for (k = 0; k < 5; k++) {
            units[nu].p = progs[w];
            units[nu].t = times[k];
            units[nu].native = 0;
            nu++;
        }
    points_make(&pt, 150, 0x5eedu, 2);
    for (fold = 0; fold < 2; fold++) {
        memset(&st, 0, sizeof(st));
        run_conformance(fold ? "effects, folded" : "effects, unfolded", units, nu, &pt, fold,
                        NULL, &st, 1);
        report(fold ? "exact, effects folded per time" : "exact, effects unfolded (ntime)", &st);
        assert_int_equal(st.bad, 0);
        assert_true(st.maxrel <= 1e-9);
        assert_int_equal(st.differ, 0);
    }
    points_free(&pt);
    for (w = 0; w < 4; w++)
        ta_prog_destroy(&progs[w]);
}

/* Appends every preset's program to progs and a unit per preset and time
 * (ntimes times) to units; `splines` sets ep.native_splines. */
static void preset_units(struct unit *units, size_t *nu, ta_prog **progs, size_t *np,
                         const double *times, int ntimes, int splines)
{
    struct ta_error err;
    size_t i;
    int k;
    for (i = 0; i < ta_preset_count(); i++) {
        ta_scene *s = NULL;
        assert_int_equal(ta_scene_load_preset(&s, ta_preset_name(i), NULL, &err), 0);
        assert_int_equal(ta_prog_create(&progs[*np], s, NULL, &err), 0);
        ta_scene_destroy(&s);
        for (k = 0; k < ntimes; k++) {
            units[*nu].p = progs[*np];
            units[*nu].t = times[k];
            units[*nu].native = 0;
            units[*nu].splines = splines;
            (*nu)++;
        }
        (*np)++;
    }
}

/* Every preset at two times, and every registered effect in a small scene
 * of its kind (a base alone, a motion or shape before/after fbm, a colour
 * map after fbm), with default parameters: POV-Ray's values equal ta_eval. */
static void test_conformance_presets(void **state)
{
    static const double times[2] = { 0.23, 0.8 };
    struct unit units[64];
    ta_prog *progs[64];
    size_t nu = 0, np = 0, i;
    struct points pt;
    struct stats st;
    struct ta_error err;
    (void)state;
    memset(units, 0, sizeof(units));
    preset_units(units, &nu, progs, &np, times, 2, 0);
    for (i = 0; i < ta_effect_count(); i++) {
        const struct ta_effect_info *ei = ta_effect_info_get(i);
        ta_scene *s = NULL;
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        if (ei->kind != TA_EFFECT_BASE)
            assert_int_equal(ta_scene_add(s, "fbm", NULL, &err), 0);
        assert_int_equal(ta_scene_add(s, ei->name, NULL, &err), 0);
        assert_int_equal(ta_prog_create(&progs[np], s, NULL, &err), 0);
        ta_scene_destroy(&s);
        units[nu].p = progs[np];
        units[nu].t = 0.37;
        units[nu].native = 0;
        nu++;
        np++;
    }
    points_make(&pt, 40, 0xfeedu, 1.5);
    memset(&st, 0, sizeof(st));
    run_conformance("presets and effects, folded", units, nu, &pt, 1, NULL, &st, 1);
    report("exact, every preset and effect kind", &st);
    assert_int_equal(st.bad, 0);
    assert_true(st.maxrel <= 1e-9);
    assert_int_equal(st.differ, 0);
    points_free(&pt);
    for (i = 0; i < np; i++)
        ta_prog_destroy(&progs[i]);
}

/* Every preset's default include (part "include", exact mode, no options)
 * of the unfolded program, as a user includes it: `#declare ntime = T;`
 * before it, at three times; POV-Ray's values equal ta_eval's at those
 * times bit for bit. */
static void test_conformance_presets_unfolded(void **state)
{
    static const double times[3] = { 0.23, 0.61, 1 };
    struct unit units[96];
    ta_prog *progs[32];
    size_t nu = 0, np = 0, i;
    struct points pt;
    struct stats st;
    (void)state;
    memset(units, 0, sizeof(units));
    assert_true(ta_preset_count() <= 32);
    preset_units(units, &nu, progs, &np, times, 3, 0);
    /* they are animated: the include reads ntime */
    for (i = 0; i < np; i++) {
        char *inc = emit_text(progs[i], "ta", TA_PART_INCLUDE, TA_EMIT_EXACT, 0, 0);
        assert_true(ta_prog_uses_time(progs[i]));
        assert_non_null(strstr(inc, "#ifdef (ntime) ta__at(ntime, 8) #else ta__at(0, 8) #end"));
        free(inc);
    }
    points_make(&pt, 40, 0x0f01du, 1.5);
    memset(&st, 0, sizeof(st));
    run_conformance("presets, unfolded", units, nu, &pt, 0, NULL, &st, 1);
    report("exact, every preset unfolded (through the macro, at its argument's time)", &st);
    assert_int_equal(st.n, 4 * pt.n * nu);
    assert_int_equal(st.bad, 0);
    assert_int_equal(st.differ, 0);
    points_free(&pt);
    for (i = 0; i < np; i++)
        ta_prog_destroy(&progs[i]);
}

/* POV-Ray's own cubic_spline / linear_spline for the colour maps
 * (ep.native_splines): every preset, folded and reading ntime, agrees with
 * the reference to rounding, and the splines are really POV-Ray's. */
static void test_conformance_native_splines(void **state)
{
    static const double times[2] = { 0.23, 0.8 };
    struct unit units[64];
    ta_prog *progs[32];
    size_t nu = 0, np = 0, i;
    struct points pt;
    struct stats st;
    int fold, ncubic = 0;
    (void)state;
    memset(units, 0, sizeof(units));
    preset_units(units, &nu, progs, &np, times, 2, 1);
    for (i = 0; i < np; i++) {
        char *inc = emit_text_sp(progs[i], "ta", TA_PART_INCLUDE, TA_EMIT_EXACT, 0, 0, 1);
        ncubic += strstr(inc, "cubic_spline") != NULL;
        free(inc);
    }
    /* the palettes of most presets are catmull-rom */
    assert_true(ncubic >= 5);
    points_make(&pt, 40, 0x5b1eu, 1.5);
    for (fold = 0; fold < 2; fold++) {
        memset(&st, 0, sizeof(st));
        run_conformance(fold ? "native splines, folded" : "native splines, ntime", units, nu, &pt,
                        fold, NULL, &st, 1);
        report(fold ? "exact with POV-Ray's splines, folded" : "exact with POV-Ray's splines",
               &st);
        assert_int_equal(st.bad, 0);
        /* POV-Ray's spline arithmetic rounds differently: measured 4.44e-16 */
        assert_true(st.maxabs <= 4e-15);
        assert_true(st.maxrel <= 4e-15);
    }
    points_free(&pt);
    for (i = 0; i < np; i++)
        ta_prog_destroy(&progs[i]);
}

/* Clock mode: one scene, ntime = clock given on the command line. */
static void test_conformance_clock(void **state)
{
    struct unit units[3];
    ta_prog *progs[3];
    struct points pt;
    struct stats st;
    static const char *const clocks[2] = { "+K0.37", "+K1" };
    int k;
    (void)state;
    memset(units, 0, sizeof(units));
    progs[0] = effect_prog(1);
    progs[1] = effect_prog(2);
    progs[2] = op_prog(TA_OP_FBM, VAR_MIXED, 11, 0, 7);
    for (k = 0; k < 3; k++) {
        units[k].p = progs[k];
        units[k].t = 0;
        units[k].native = 0;
    }
    points_make(&pt, 300, 0xc10cu, 2);
    memset(&st, 0, sizeof(st));
    for (k = 0; k < 2; k++)
        run_conformance(clocks[k], units, 3, &pt, 0, clocks[k], &st, 1);
    report("exact, clock mode", &st);
    assert_int_equal(st.bad, 0);
    assert_true(st.maxrel <= 1e-9);
    assert_int_equal(st.differ, 0);
    points_free(&pt);
    for (k = 0; k < 3; k++)
        ta_prog_destroy(&progs[k]);
}

/* Native mode parses and gives finite values (they differ from the
 * reference by design). */
static void test_native_parses(void **state)
{
    struct unit units[8];
    ta_prog *progs[3];
    struct points pt;
    struct stats st;
    size_t nu = 0;
    int k;
    (void)state;
    memset(units, 0, sizeof(units));
    progs[0] = effect_prog(0);
    progs[1] = effect_prog(2);
    progs[2] = op_prog(TA_OP_VNOISE3, VAR_VARYING, 5, 0, 7);
    for (k = 0; k < 3; k++) {
        units[nu].p = progs[k];
        units[nu].t = 0.4;
        units[nu].native = 1;
        nu++;
    }
    points_make(&pt, 100, 0x7au, 3);
    memset(&st, 0, sizeof(st));
    run_conformance("native", units, nu, &pt, 1, NULL, &st, 0);
    print_message("native mode: %zu values, %zu not finite\n", st.n, st.bad);
    assert_int_equal(st.bad, 0);
    points_free(&pt);
    for (k = 0; k < 3; k++)
        ta_prog_destroy(&progs[k]);
}

/* One channel of a pigment: exactly 0 and 1 at the ends (not wrapped by
 * the colour map's fmod), single precision in between. */
static void check_channel(int c, double in, double got, double want)
{
    if (want == 0 || want == 1) {
        if (got != want)
            print_error("pigment channel %d of %g: %.17g, want %g\n", c, in, got, want);
        assert_true(got == want);
    } else {
        /* colours are single precision in POV-Ray (measured 1.79e-8) */
        assert_near(got, want, 1.7e-7);
    }
}

/* The pigment gives the colour exactly, also for channels of exactly 0 and
 * 1 and for values outside [0,1] (clamped, not wrapped). */
static void test_pigment_exact(void **state)
{
    static const double vals[] = { 0, 1, -0.25, 1.5, 0.3, 0.999, 2, -1 };
    struct ta_prog *p, *q;
    struct sandbox sb;
    struct tbuf scene;
    char *inc, *out, *s, *e;
    uint32_t P, X, Y, Z;
    size_t i, j, nv = sizeof(vals) / sizeof(vals[0]);
    int c;
    (void)state;
    p = prog_new();
    P = ta_ir_op(&p->ir, TA_OP_P, NULL, 0, 0, 0);
    X = ta_ir_op1(&p->ir, TA_OP_VX, P);
    Y = ta_ir_op1(&p->ir, TA_OP_VY, P);
    Z = ta_ir_op1(&p->ir, TA_OP_VZ, P);
    prog_finish(p, P, ta_ir_op2(&p->ir, TA_OP_ADD, X, ta_ir_op2(&p->ir, TA_OP_MUL, Y, Z)));
    /* and a grey one (one function pigment) */
    q = prog_new();
    P = ta_ir_op(&q->ir, TA_OP_P, NULL, 0, 0, 0);
    X = ta_ir_op1(&q->ir, TA_OP_VX, P);
    prog_finish(q, ta_ir_op3(&q->ir, TA_OP_VEC, X, X, X), X);
    memset(&scene, 0, sizeof(scene));
    tb_puts(&scene, "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n");
    inc = emit_text(p, "pg", TA_PART_INCLUDE, TA_EMIT_EXACT, 0, 0);
    tb_puts(&scene, inc);
    free(inc);
    inc = emit_text(q, "gr", TA_PART_INCLUDE, TA_EMIT_EXACT, 0, 0);
    tb_puts(&scene, inc);
    free(inc);
    tb_puts(&scene, "#declare TSTPF = function { pigment { pg_pigment(0) } }\n"
                    "#declare TSTGF = function { pigment { gr_pigment(0) } }\n");
    for (i = 0; i < nv; i++)
        for (j = 0; j < nv; j++)
            tb_printf(&scene,
                      "#declare TSTC = TSTPF(%.17g, %.17g, %.17g);\n"
                      "#debug concat(str(TSTC.red, 0, 20), \" \", str(TSTC.green, 0, 20), \"\\n\")\n"
                      "#debug concat(str(TSTC.blue, 0, 20), \"\\n\")\n",
                      vals[i], vals[j], vals[(i + j) % nv]);
    for (i = 0; i < nv; i++)
        tb_printf(&scene,
                  "#declare TSTC = TSTGF(%.17g, 0.5, 0.25);\n"
                  "#debug concat(str(TSTC.red, 0, 20), \" \", str(TSTC.green, 0, 20), \"\\n\")\n"
                  "#debug concat(str(TSTC.blue, 0, 20), \"\\n\")\n",
                  vals[i]);
    sb_open(&sb);
    out = sb_debug(&sb, "pig.pov", scene.d, scene.n, "pigment");
    assert_non_null(out);
    s = out;
    for (i = 0; i < nv; i++)
        for (j = 0; j < nv; j++) {
            double in[3], want, got;
            in[0] = vals[i];
            in[1] = vals[j];
            in[2] = vals[(i + j) % nv];
            for (c = 0; c < 3; c++) {
                got = strtod(s, &e);
                assert_true(e != s);
                s = e;
                want = in[c] < 0 ? 0 : in[c] > 1 ? 1 : in[c];
                check_channel(c, in[c], got, want);
            }
        }
    for (i = 0; i < nv; i++)
        for (c = 0; c < 3; c++) {
            double got = strtod(s, &e);
            assert_true(e != s);
            s = e;
            check_channel(c, vals[i], got, vals[i] < 0 ? 0 : vals[i] > 1 ? 1 : vals[i]);
        }
    free(out);
    tb_free(&scene);
    sb_close(&sb);
    ta_prog_destroy(&p);
    ta_prog_destroy(&q);
}

/* ------------------------------------------------------------------------
 * Structure.
 */

/* No directive but #declare/#ifndef/#if/#end/#version/#include
 * "functions.inc", no quotes elsewhere, no file access of any kind. */
static void check_safe(const char *t, int native)
{
    static const char *const banned[] = {
        "#fopen", "#read", "#write", "#fclose", "#system", "file_exists", "image_map",
        "density_file", "load_file", "save_file", "height_field", "ttf", "Command",
        "#render", "#statistics", "#warning", "#debug",
    };
    const char *s;
    size_t i;
    int includes = 0, errors = 0;
    for (i = 0; i < sizeof(banned) / sizeof(banned[0]); i++) {
        if (strstr(t, banned[i]))
            print_error("forbidden '%s' in output\n", banned[i]);
        assert_null(strstr(t, banned[i]));
    }
    for (s = strchr(t, '#'); s; s = strchr(s + 1, '#')) {
        static const char *const ok[] = { "#declare ", "#ifndef (", "#if (", "#end",
                                          "#version 3.7;", "#include \"functions.inc\"\n",
                                          "#local ", "#macro ", "#switch (", "#case (",
                                          "#break", "#else", "#ifdef (", "#error \"", "#undef " };
        int good = 0;
        for (i = 0; i < sizeof(ok) / sizeof(ok[0]); i++)
            if (!strncmp(s, ok[i], strlen(ok[i])))
                good = 1;
        if (!good)
            print_error("unexpected directive: %.40s\n", s);
        assert_true(good);
        if (!strncmp(s, "#include", 8))
            includes++;
        if (!strncmp(s, "#error", 6))
            errors++;
    }
    assert_int_equal(includes, native ? 1 : 0);
    assert_true(errors <= 1);
    /* quotes only around functions.inc and the one #error message: no
     * other file name */
    {
        int quotes = 0;
        for (s = strchr(t, '"'); s; s = strchr(s + 1, '"'))
            quotes++;
        assert_int_equal(quotes, 2 * includes + 2 * errors);
    }
}

static int ident_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

/* Every #declare'd, #local and #macro identifier and every function or
 * macro parameter (but x, y, z) starts with the prefix and an underscore,
 * and is at most 40 characters; the only ones without the internal infix
 * PREFIX__ are the public names of the header and the exposed parameters
 * (declared as defaults, #ifndef (ID) #declare ID). */
static void check_prefix(const char *t, const char *prefix)
{
    static const char *const pub[] = { "value", "r", "g", "b", "pigment", "normal",
                                       "transmit", "density", "function" };
    static const char *const kw[] = { "#declare ", "#local ", "#macro " };
    size_t pl = strlen(prefix), k, i;
    const char *s;
    size_t ndecl = 0;
    for (k = 0; k < 3; k++)
        for (s = strstr(t, kw[k]); s; s = strstr(s + 1, kw[k])) {
            const char *id = s + strlen(kw[k]), *e = id, *ls = s;
            int ok;
            char guard[64];
            while (ls > t && ls[-1] != '\n')
                ls--;
            if (!strncmp(ls, "//", 2))
                continue; /* the header's examples */
            while (ident_char(*e))
                e++;
            assert_true(e - id <= 40);
            if (e - id == 5 && !strncmp(id, "ntime", 5))
                continue;
            if (!(strncmp(id, prefix, pl) == 0 && id[pl] == '_'))
                print_error("identifier %.*s without prefix %s\n", (int)(e - id), id, prefix);
            assert_true(strncmp(id, prefix, pl) == 0 && id[pl] == '_');
            ok = id[pl + 1] == '_';
            for (i = 0; !ok && i < sizeof(pub) / sizeof(pub[0]); i++)
                ok = (size_t)(e - id) == pl + 1 + strlen(pub[i]) &&
                     !strncmp(id + pl + 1, pub[i], strlen(pub[i]));
            snprintf(guard, sizeof(guard), "#ifndef (%.*s) #declare", (int)(e - id), id);
            if (!ok && strstr(t, guard))
                ok = 1; /* an exposed parameter */
            if (!ok)
                print_error("public identifier %.*s is not in the header's list\n",
                            (int)(e - id), id);
            assert_true(ok);
            ndecl++;
        }
    assert_true(ndecl >= 6);
    for (k = 0; k < 2; k++)
        for (s = strstr(t, k ? "#macro " : "function("); s;
             s = strstr(s + 1, k ? "#macro " : "function(")) {
            const char *q = s + 9, *ls = s;
            while (ls > t && ls[-1] != '\n')
                ls--;
            if (!strncmp(ls, "//", 2))
                continue; /* a comment */
            if (k) {
                q = strchr(s, '(');
                assert_non_null(q);
                q++;
            }
            while (*q && *q != ')') {
                const char *e;
                while (*q == ' ' || *q == ',' || *q == '\n')
                    q++;
                e = q;
                while (ident_char(*e))
                    e++;
                assert_true(e > q);
                if (!(e - q == 1 && (*q == 'x' || *q == 'y' || *q == 'z'))) {
                    if (!(strncmp(q, prefix, pl) == 0 && q[pl] == '_' && q[pl + 1] == '_'))
                        print_error("parameter %.*s without %s__\n", (int)(e - q), q, prefix);
                    assert_true(strncmp(q, prefix, pl) == 0 && q[pl] == '_' && q[pl + 1] == '_');
                    assert_true(e - q <= 40);
                }
                q = e;
            }
        }
}

static void test_structure(void **state)
{
    ta_prog *progs[5], *f = NULL;
    struct ta_error err;
    int k, mode, clock, part;
    (void)state;
    for (k = 0; k < 4; k++)
        progs[k] = effect_prog(k);
    progs[4] = op_prog(TA_OP_SMOOTHSTEP, VAR_MIXED, 0, 0, 7);
    for (k = 0; k < 5; k++) {
        for (mode = 0; mode < 2; mode++)
            for (clock = 0; clock < 2; clock++)
                for (part = 0; part < 3; part++) {
                    int pp = part == 0 ? TA_PART_MAIN
                                           : part == 1 ? TA_PART_INCLUDE : TA_PART_INI;
                    const char *pre = k % 2 ? "Tex_1" : "ta";
                    char *a = emit_text(progs[k], pre, pp, (enum ta_emit_mode)mode, clock, 0);
                    char *b = emit_text(progs[k], pre, pp, (enum ta_emit_mode)mode, clock, 0);
                    int uses_time = ta_prog_uses_time(progs[k]);
                    /* same input, same bytes */
                    assert_string_equal(a, b);
                    if (pp != TA_PART_INI) {
                        int native_inc = strstr(a, "f_noise_generator(") != NULL;
                        char *code = code_only(a), want[96];
                        if (mode == TA_EMIT_EXACT)
                            assert_false(native_inc);
                        check_safe(a, native_inc);
                        check_prefix(a, pre);
                        if (!uses_time) {
                            assert_null(strstr(code, "ntime"));
                            assert_null(strstr(code, "clock"));
                        } else if (clock) {
                            assert_null(strstr(code, "ntime"));
                            assert_non_null(strstr(code, "clock"));
                        } else {
                            /* the file's own functions at the time of the #include */
                            snprintf(want, sizeof(want),
                                     "#ifdef (ntime) %s__at(ntime, 8) #else %s__at(0, 8) #end", pre,
                                     pre);
                            assert_non_null(strstr(code, want));
                            if (pp == TA_PART_MAIN)
                                assert_non_null(strstr(code, "#ifndef (ntime) #declare ntime = 0; #end"));
                            assert_null(strstr(code, "clock"));
                        }
                        free(code);
                        if (pp == TA_PART_MAIN) {
                            assert_true(!strncmp(a, "//", 2));
                            assert_non_null(strstr(a, "#version 3.7;"));
                            assert_non_null(strstr(a, "assumed_gamma 1.0"));
                            assert_non_null(strstr(a, "orthographic"));
                            assert_non_null(strstr(a, "finish { ambient 1 diffuse 0 }"));
                        }
                    }
                    free(a);
                    free(b);
                }
        /* folded: no time at all */
        assert_int_equal(ta_prog_fold(&f, progs[k], 0.5, &err), 0);
        for (clock = 0; clock < 2; clock++) {
            char *a = emit_text(f, "ta", TA_PART_INCLUDE, TA_EMIT_EXACT, clock, 0);
            char *m = emit_text(f, "ta", TA_PART_MAIN, TA_EMIT_EXACT, clock, 1);
            char *code = code_only(a);
            assert_null(strstr(code, "ntime"));
            assert_null(strstr(code, "clock"));
            free(code);
            /* the snippet is the include text */
            assert_string_equal(a, m);
            free(a);
            free(m);
        }
        ta_prog_destroy(&f);
    }
    for (k = 0; k < 5; k++)
        ta_prog_destroy(&progs[k]);
}

static void test_ini(void **state)
{
    ta_prog *p = effect_prog(2); /* a loop */
    ta_prog *q = effect_prog(0);
    struct ta_emit_params ep;
    struct ta_text t;
    struct ta_error err;
    static const char *const keys[] = {
        "Input_File_Name=", "Output_File_Name=", "Output_File_Type=", "Bits_Per_Color=",
        "File_Gamma=", "Width=", "Height=", "Antialias=", "Initial_Frame=", "Final_Frame=",
        "Initial_Clock=", "Final_Clock=",
    };
    const char *s;
    size_t k, found = 0;
    (void)state;
    ta_emit_params_default(&ep);
    ep.backend = "pov";
    ep.part = "ini";
    ep.basename = "anim-1.x";
    ep.frames = 16;
    ep.width = 320;
    ep.height = 200;
    assert_int_equal(ta_emit(p, &ep, &t, &err), 0);
    for (s = t.data; *s;) {
        const char *nl = strchr(s, '\n');
        assert_non_null(nl); /* every line ends */
        if (*s != ';') {
            for (k = 0; k < sizeof(keys) / sizeof(keys[0]); k++)
                if (!strncmp(s, keys[k], strlen(keys[k])))
                    break;
            if (k == sizeof(keys) / sizeof(keys[0]))
                print_error("unexpected INI line: %.60s\n", s);
            assert_true(k < sizeof(keys) / sizeof(keys[0]));
            found++;
        }
        s = nl + 1;
    }
    assert_int_equal(found, sizeof(keys) / sizeof(keys[0]));
    assert_non_null(strstr(t.data, "Input_File_Name=anim-1.x.pov\n"));
    assert_non_null(strstr(t.data, "Output_File_Name=anim-1.x.png\n"));
    assert_non_null(strstr(t.data, "Final_Frame=15\n"));
    assert_non_null(strstr(t.data, "Final_Clock=0.9375\n"));
    assert_non_null(strstr(t.data, "Width=320\nHeight=200\n"));
    assert_non_null(strstr(t.data, "Antialias=Off\n"));
    assert_non_null(strstr(t.data, "File_Gamma=1.0\n"));
    assert_non_null(strstr(t.data, "+SF"));
    assert_null(strstr(t.data, "Command"));
    assert_null(strstr(t.data, "Shellout"));
    ta_text_free(&t);
    /* not a loop: the clock runs to 1 */
    assert_int_equal(ta_emit(q, &ep, &t, &err), 0);
    assert_non_null(strstr(t.data, "Final_Clock=1\n"));
    ta_text_free(&t);
    ta_prog_destroy(&p);
    ta_prog_destroy(&q);
}

static void test_errors(void **state)
{
    ta_prog *p = effect_prog(0);
    struct ta_emit_params ep;
    struct ta_text t;
    struct ta_error err;
    (void)state;
    ta_emit_params_default(&ep);
    ep.backend = "pov";
    assert_string_equal(ta_emitter_extension("pov"), ".pov");
    ep.prefix = "clock";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    ep.prefix = "pigment";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    ep.prefix = "x";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    ep.prefix = "ta";
    ep.part = "rib";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_NOTFOUND);
    ep.part = "displacement";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_NOTFOUND);
    ep.part = "ini";
    ep.options = "clock";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    ep.options = NULL;
    ta_prog_destroy(&p);
    ep.part = "include";
    {
        /* octaves that depend on the point, and a constant that is not
         * finite, cannot be written */
        struct ta_prog *q = prog_new();
        struct ta_ir *ir = &q->ir;
        uint32_t P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0);
        uint32_t X = ta_ir_op1(ir, TA_OP_VX, P), args[4], f;
        args[0] = P;
        args[1] = X;
        args[2] = ta_ir_const(ir, 2);
        args[3] = ta_ir_const(ir, 0.5);
        f = ta_ir_op(ir, TA_OP_FBM, args, 4, 0, 0);
        prog_finish(q, ta_ir_op3(ir, TA_OP_VEC, f, f, f), f);
        assert_int_equal(ta_emit(q, &ep, &t, &err), TA_ERR_UNSUPPORTED);
        ta_prog_destroy(&q);
        q = prog_new();
        ir = &q->ir;
        P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0);
        X = ta_ir_op1(ir, TA_OP_VX, P);
        f = ta_ir_op2(ir, TA_OP_MUL, X, ta_ir_const(ir, HUGE_VAL));
        prog_finish(q, ta_ir_op3(ir, TA_OP_VEC, f, f, f), f);
        assert_int_equal(ta_emit(q, &ep, &t, &err), TA_ERR_UNSUPPORTED);
        ta_prog_destroy(&q);
    }
}

/* Two includes with different prefixes, and the pigment and normal of
 * both, in one scene: POV-Ray parses and renders it. */
static void test_two_prefixes(void **state)
{
    ta_prog *a = effect_prog(1), *b = effect_prog(2);
    struct sandbox sb;
    struct tbuf scene;
    const char *args[8];
    char *t;
    double secs;
    int status;
    (void)state;
    memset(&scene, 0, sizeof(scene));
    tb_puts(&scene, "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
                    "#declare ntime = 0.5;\n");
    t = emit_text(a, "first", TA_PART_INCLUDE, TA_EMIT_EXACT, 0, 0);
    tb_puts(&scene, t);
    free(t);
    t = emit_text(b, "second", TA_PART_INCLUDE, TA_EMIT_NATIVE, 0, 0);
    tb_puts(&scene, t);
    free(t);
    t = emit_text(b, "third", TA_PART_INCLUDE, TA_EMIT_EXACT, 0, 0);
    tb_puts(&scene, t);
    free(t);
    tb_puts(&scene,
            "camera { orthographic location <0, 0, 5> direction <0, 0, -1> right <2, 0, 0>"
            " up <0, 2, 0> }\n"
            "light_source { <0, 0, 10> rgb 1 }\n"
            "box { <-1, -1, 0>, <0, 1, 0.1> texture { pigment { first_pigment(0.5) }"
            " normal { first_normal(0.5) } finish { ambient 1 diffuse 0 } } }\n"
            "box { <0, -1, 0>, <1, 0, 0.1> texture { pigment { second_pigment(0.5) }"
            " normal { second_normal(0.5) } } }\n"
            "box { <0, 0, 0>, <1, 1, 0.1> texture { pigment { third_pigment(0.5) } } }\n");
    sb_open(&sb);
    sb_write(&sb, "two.pov", scene.d, scene.n);
    args[0] = "+Itwo.pov";
    args[1] = "+W8";
    args[2] = "+H8";
    args[3] = "-D";
    args[4] = "-F";
    args[5] = NULL;
    status = sb_run(&sb, args, &secs);
    sb_report(&sb, "two prefixes", status, secs);
    assert_int_equal(status, 0);
    tb_free(&scene);
    sb_close(&sb);
    ta_prog_destroy(&a);
    ta_prog_destroy(&b);
}

/* The default names (ta_emit_default_prefix, ta_emit_default_basename):
 * every result is a prefix ta_emit accepts for every backend, reserved
 * words get "_t", long names are cut and end in a hash of the whole name,
 * so two long names agreeing on the kept part still differ. */
static void test_default_names(void **state)
{
    static const char *const cases[][2] = {
        { "flame", "flame" },       { "color", "color_t" },  { "01-fire", "t01fire" },
        { "a-b", "ab" },            { "a_b", "a_b" },        { "_x__y_", "t_x_y" },
        { "", "t_t" },              { "t", "t_t" },          { "-.-", "t_t" },
        { "Abcdefghijklmnop", "Abcdefghijklmnop" },
    };
    char longa[201], longb[201], pa[32], pb[32], ba[80], bb[80];
    size_t i, j, nb = ta_emitter_count();
    (void)state;
    for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
        assert_int_equal(ta_emit_default_prefix(cases[i][0], pa, sizeof(pa)), 0);
        if (strcmp(pa, cases[i][1]))
            print_error("prefix of '%s': '%s', want '%s'\n", cases[i][0], pa, cases[i][1]);
        assert_string_equal(pa, cases[i][1]);
    }
    memset(longa, 'x', 200);
    longa[200] = 0;
    memcpy(longb, longa, sizeof(longb));
    longb[199] = 'y';
    assert_int_equal(ta_emit_default_prefix(longa, pa, sizeof(pa)), 0);
    assert_int_equal(ta_emit_default_prefix(longb, pb, sizeof(pb)), 0);
    assert_int_equal(strlen(pa), 16);
    assert_true(strncmp(pa, "xxxxxxxxxx_", 11) == 0);
    assert_string_not_equal(pa, pb);
    /* a 17-character name is cut too */
    assert_int_equal(ta_emit_default_prefix("Abcdefghijklmnopq", pa, sizeof(pa)), 0);
    assert_int_equal(strlen(pa), 16);
    assert_true(strncmp(pa, "Abcdefghij_", 11) == 0);
    /* every backend takes every result */
    {
        const char *names[] = { "flame", "color", "01-fire", longa, "_", "a-b", "surface" };
        for (i = 0; i < sizeof(names) / sizeof(names[0]); i++) {
            ta_prog *p = effect_prog(1);
            assert_int_equal(ta_emit_default_prefix(names[i], pa, sizeof(pa)), 0);
            for (j = 0; j < nb; j++) {
                struct ta_emit_params ep;
                struct ta_text t;
                struct ta_error err;
                int r;
                ta_emit_params_default(&ep);
                ep.backend = ta_emitter_name(j);
                ep.prefix = pa;
                r = ta_emit(p, &ep, &t, &err);
                if (r)
                    print_error("%s with prefix '%s': %s\n", ep.backend, pa, err.msg);
                assert_int_equal(r, 0);
                ta_text_free(&t);
            }
            ta_prog_destroy(&p);
        }
    }
    /* base names: kept up to 64 characters, cut and hashed beyond */
    assert_int_equal(ta_emit_default_basename("01-fire", ba, sizeof(ba)), 0);
    assert_string_equal(ba, "01-fire");
    assert_int_equal(ta_emit_default_basename("a b", ba, sizeof(ba)), 0);
    assert_string_equal(ba, "a_b");
    assert_int_equal(ta_emit_default_basename("-x", ba, sizeof(ba)), 0);
    assert_string_equal(ba, "scene");
    assert_int_equal(ta_emit_default_basename(longa, ba, sizeof(ba)), 0);
    assert_int_equal(ta_emit_default_basename(longb, bb, sizeof(bb)), 0);
    assert_int_equal(strlen(ba), 64);
    assert_string_not_equal(ba, bb);
    assert_true(strncmp(ba, longa, 58) == 0 && ba[58] == '_');
    memset(longa + 64, 0, 1);
    assert_int_equal(ta_emit_default_basename(longa, ba, sizeof(ba)), 0);
    assert_string_equal(ba, longa);
    /* errors */
    assert_int_equal(ta_emit_default_prefix(NULL, pa, sizeof(pa)), TA_ERR_INVAL);
    assert_int_equal(ta_emit_default_prefix("x", NULL, 4), TA_ERR_INVAL);
    assert_int_equal(ta_emit_default_prefix("flame", pa, 3), TA_ERR_RANGE);
    assert_int_equal(ta_emit_default_basename(NULL, ba, sizeof(ba)), TA_ERR_INVAL);
    assert_int_equal(ta_emit_default_basename("flame", ba, 3), TA_ERR_RANGE);
}

/* A base name ta_emit refuses says what is wrong with it. */
static void test_basename_message(void **state)
{
    char longname[80];
    struct ta_emit_params ep;
    struct ta_text t;
    struct ta_error err;
    ta_prog *p = effect_prog(1);
    (void)state;
    memset(longname, 'a', 70);
    longname[70] = 0;
    ta_emit_params_default(&ep);
    ep.backend = "pov";
    ep.basename = longname;
    memset(&err, 0, sizeof(err));
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    assert_non_null(strstr(err.msg, "70 characters, more than 64"));
    ep.basename = "a b";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    assert_non_null(strstr(err.msg, "has ' ' at character 2"));
    ta_prog_destroy(&p);
}

/* ------------------------------------------------------------------------
 * Render.
 */

/* Reads a binary PPM (P6) with 8 or 16 bits into doubles in [0,1]. */
static double *read_ppm(const char *d, size_t len, int *w, int *h)
{
    int maxval = 0, i, field = 0, vals[3];
    const unsigned char *p = (const unsigned char *)d, *end = p + len;
    double *rgb;
    if (len < 2 || p[0] != 'P' || p[1] != '6')
        return NULL;
    p += 2;
    /* width, height and maxval, with # comments between them */
    while (field < 3 && p < end) {
        if (*p == '#') {
            while (p < end && *p != '\n')
                p++;
        } else if (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t') {
            p++;
        } else if (*p >= '0' && *p <= '9') {
            int v = 0;
            while (p < end && *p >= '0' && *p <= '9')
                v = v * 10 + (*p++ - '0');
            vals[field++] = v;
        } else {
            return NULL;
        }
    }
    if (field < 3 || p >= end)
        return NULL;
    p++; /* the single whitespace after maxval */
    *w = vals[0];
    *h = vals[1];
    maxval = vals[2];
    if (maxval < 1 || maxval > 65535)
        return NULL;
    if ((size_t)(p - (const unsigned char *)d) +
            (size_t)(*w) * (size_t)(*h) * 3 * (maxval > 255 ? 2 : 1) > len)
        return NULL;
    rgb = malloc((size_t)(*w) * (size_t)(*h) * 3 * sizeof(double));
    assert_non_null(rgb);
    for (i = 0; i < *w * *h * 3; i++) {
        unsigned v = maxval > 255 ? (unsigned)p[2 * i] << 8 | p[2 * i + 1] : p[i];
        rgb[i] = (double)v / maxval;
    }
    return rgb;
}

/* A MAIN scene rendered at 32 x 32 with a non-square, off-centre view
 * window: every pixel equals the C reference renderer's pixel (16-bit
 * quantisation), so the camera samples the same pixel centres. */
static void test_render(void **state)
{
    enum { W = 32, H = 32 };
    struct sandbox sb;
    ta_scene *s = NULL;
    ta_prog *p = NULL, *f = NULL;
    ta_effect *e;
    struct ta_error err;
    struct ta_scene_settings st;
    static const double pal[3][3] = { { 0, 0, 1 }, { 1, 1, 0 }, { 1, 0, 0.5 } };
    char *text, *img;
    size_t len = 0;
    double *rgb, ref[W * H * 3], maxd = 0;
    int w, h, i, pass;
    (void)state;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    assert_int_equal(ta_scene_get_settings(s, &st), 0);
    st.width = W;
    st.height = H;
    st.view.x0 = -1.5;
    st.view.x1 = 0.5;
    st.view.y0 = 0.25;
    st.view.y1 = 1.5;
    st.view.z = 0.3;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), 0);
    {
        /* colour = ((x + 1.5)/2, (y - 0.25)/1.25, 0.5): a pixel's position
         * is its colour */
        struct ta_prog *g = prog_new();
        struct ta_ir *ir = &g->ir;
        uint32_t P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0);
        uint32_t X = ta_ir_op1(ir, TA_OP_VX, P), Y = ta_ir_op1(ir, TA_OP_VY, P);
        uint32_t R = ta_ir_op2(ir, TA_OP_MUL, ta_ir_op2(ir, TA_OP_ADD, X, ta_ir_const(ir, 1.5)),
                               ta_ir_const(ir, 0.5));
        uint32_t G = ta_ir_op2(ir, TA_OP_MUL, ta_ir_op2(ir, TA_OP_SUB, Y, ta_ir_const(ir, 0.25)),
                               ta_ir_const(ir, 0.8));
        g->settings = st;
        prog_finish(g, ta_ir_op3(ir, TA_OP_VEC, R, G, ta_ir_const(ir, 0.5)), X);
        p = g;
    }
    for (pass = 0; pass < 2; pass++) {
        /* pass 0: the gradient (position check); pass 1: fbm */
        if (pass == 1) {
            ta_scene_destroy(&s);
            ta_prog_destroy(&p);
            assert_int_equal(ta_scene_create(&s, NULL), 0);
            assert_int_equal(ta_scene_set_settings(s, &st, &err), 0);
            assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
            assert_int_equal(ta_effect_set_float(e, "scale", 6, &err), 0);
            assert_int_equal(ta_scene_add(s, "palette", &e, &err), 0);
            assert_int_equal(ta_effect_set_colors(e, "colors", 3, pal, &err), 0);
            assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
        }
        assert_int_equal(ta_prog_fold(&f, p, 0.4, &err), 0);
        text = emit_text(f, "ta", TA_PART_MAIN, TA_EMIT_EXACT, 0, 0);
        check_safe(text, 0);
        sb_open(&sb);
        sb_write(&sb, "scene.pov", text, strlen(text));
        sb_render_ppm(&sb, "scene.pov", 32, 32, pass ? "render 32x32 fbm" : "render 32x32 gradient");
        img = sb_read(&sb, "render.ppm", &len);
        assert_non_null(img);
        rgb = read_ppm(img, len, &w, &h);
        assert_non_null(rgb);
        assert_int_equal(w, W);
        assert_int_equal(h, H);
        assert_int_equal(ta_render_rows(f, 0.4, &st.view, W, H, 0, H, ref), 0);
        maxd = 0;
        for (i = 0; i < W * H * 3; i++) {
            double r = ref[i] < 0 ? 0 : ref[i] > 1 ? 1 : ref[i];
            double d = fabs(rgb[i] - r);
            if (d > maxd)
                maxd = d;
            if (d > 1.01 / 65535 + 1e-6)
                print_error("pixel %d,%d ch %d: pov %.6f ref %.6f\n", (i / 3) % W, (i / 3) / W,
                            i % 3, rgb[i], r);
            assert_true(d <= 1.01 / 65535 + 1e-6);
        }
        print_message("render pass %d: max |pixel - reference| = %.3g (1/65535 = %.3g)\n", pass,
                      maxd, 1.0 / 65535);
        free(rgb);
        free(img);
        free(text);
        sb_close(&sb);
        ta_prog_destroy(&f);
    }
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

/* ------------------------------------------------------------------------
 * Option color-map and the normal's clamp.
 */

static char *emit_opts_prefix(const ta_prog *p, const char *part, enum ta_emit_mode mode,
                              const char *opts, const char *prefix)
{
    struct ta_emit_params ep;
    struct ta_text t;
    struct ta_error err;
    int r;
    ta_emit_params_default(&ep);
    ep.backend = "pov";
    ep.prefix = prefix;
    ep.part = part;
    ep.mode = mode;
    ep.options = opts;
    ep.width = 128;
    ep.height = 128;
    r = ta_emit(p, &ep, &t, &err);
    if (r != 0)
        print_error("ta_emit: %s\n", err.msg);
    assert_int_equal(r, 0);
    return t.data;
}

static char *emit_opts(const ta_prog *p, const char *part, enum ta_emit_mode mode,
                       const char *opts)
{
    return emit_opts_prefix(p, part, mode, opts, "ta");
}

/* The 8-bit sRGB level of a linear value, as `texanim render` writes an
 * 8-bit PNG (tools/image.cc, in double here). */
static double srgb_d(double v)
{
    v = v < 0 ? 0 : v > 1 ? 1 : v;
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
}

static int srgb_level(double v)
{
    return (int)floor(srgb_d(v) * 255 + 0.5);
}

enum { CM_MAX = 256 };

/* The entries of the color-map pigment in t: their count, 0 when t has
 * none. */
static size_t cmap_parse(const char *t, double *pos, double (*col)[3])
{
    const char *s = strstr(t, "#case (0)\n"
                              "  function { max(0, min(1, ta__value(x, y, z))) }\n"
                              "  color_map {\n");
    size_t n = 0;
    if (!s)
        return 0;
    s = strchr(strstr(s, "color_map {"), '\n') + 1;
    while (!strncmp(s, "    [", 5)) {
        assert_true(n < CM_MAX);
        assert_int_equal(sscanf(s, "    [%lf rgb <%lf, %lf, %lf>]", &pos[n], &col[n][0],
                                &col[n][1], &col[n][2]),
                         4);
        n++;
        s = strchr(s, '\n') + 1;
    }
    assert_true(!strncmp(s, "  }\n#break\n", 10));
    return n;
}

/* The map's colour at v (in the gap between entries j - 1 and j) against
 * the clamped colour spline: within 0.5/255 in every channel, linear and
 * sRGB-encoded. */
static void cmap_check(const struct ta_prog_stats *st, const double *pos, const double (*col)[3],
                       size_t j, double v, const char *what, double *worst, double *worst_s)
{
    double want[3];
    int ch;
    assert_int_equal(ta_spline_eval_color((enum ta_spline_basis)st->color_map, v,
                                          st->color_nknots,
                                          (const double (*)[3])st->color_knots, want),
                     0);
    for (ch = 0; ch < 3; ch++) {
        double w = want[ch] < 0 ? 0 : want[ch] > 1 ? 1 : want[ch];
        double t = (v - pos[j - 1]) / (pos[j] - pos[j - 1]);
        /* POV-Ray's colours are single precision */
        double c0 = (float)col[j - 1][ch], c1 = (float)col[j][ch];
        double l = c0 + t * (c1 - c0), d = fabs(l - w), ds = fabs(srgb_d(l) - srgb_d(w));
        if (d > *worst)
            *worst = d;
        if (ds > *worst_s)
            *worst_s = ds;
        if (d > 0.5 / 255 || ds > 0.5 / 255)
            print_error("%s: v=%.9g ch %d map %.9g spline %.9g\n", what, v, ch, l, w);
        assert_true(d <= 0.5 / 255 && ds <= 0.5 / 255);
    }
}

/* Every preset at two times with option color-map (the per-frame scene,
 * folded): the pigment is the clamped value under 2..256 map entries from 0
 * to 1 whose linear interpolation is within 0.5/255 of the clamped colour
 * spline in every channel, linear and sRGB-encoded, at 2^20 + 1 points
 * and every entry gap's midpoint; the same bytes twice; the normal is
 * clamped too. A colour that is not a spline of the value, and an animated
 * palette in the unfolded include, fall back to the per-channel pigment
 * with a comment. */
static void test_colormap_text(void **state)
{
    static const double times[2] = { 0.23, 0.8 };
    struct ta_error err;
    size_t i, fallbacks = 0;
    double worst = 0, worst_s = 0;
    int k;
    (void)state;
    for (i = 0; i < ta_preset_count(); i++) {
        ta_scene *s = NULL;
        ta_prog *p = NULL, *f = NULL;
        char *inc;
        assert_int_equal(ta_scene_load_preset(&s, ta_preset_name(i), NULL, &err), 0);
        assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
        for (k = 0; k < 2; k++) {
            static double pos[CM_MAX], col[CM_MAX][3];
            struct ta_prog_stats st;
            char *a, *b;
            size_t n, j, m, M = test_count((size_t)1 << 20, (size_t)1 << 13);
            assert_int_equal(ta_prog_fold(&f, p, times[k], &err), 0);
            assert_int_equal(ta_prog_stats(f, &st), 0);
            assert_true(st.color_map >= 0);
            a = emit_opts(f, "scene", TA_EMIT_EXACT, "color-map");
            b = emit_opts(f, "scene", TA_EMIT_EXACT, "color-map");
            assert_string_equal(a, b);
            check_safe(a, 0);
            assert_non_null(strstr(a, "#case (1)\n  function { max(0, min(1, "
                                      "ta__value(x, y, z))) }\n#break"));
            n = cmap_parse(a, pos, col);
            assert_true(n >= 2 && n <= CM_MAX);
            assert_true(pos[0] == 0 && pos[n - 1] == 1);
            for (j = 1; j < n; j++)
                assert_true(pos[j] > pos[j - 1]);
            /* the uniform points and the gaps' midpoints */
            for (m = 0, j = 1; m <= M; m++) {
                double v = (double)m / (double)M;
                while (j < n - 1 && v > pos[j])
                    j++;
                cmap_check(&st, pos, col, j, v, ta_preset_name(i), &worst, &worst_s);
            }
            for (j = 1; j < n; j++)
                cmap_check(&st, pos, col, j, 0.5 * (pos[j - 1] + pos[j]), ta_preset_name(i),
                           &worst, &worst_s);
            free(a);
            free(b);
            /* native noise too: the same map */
            a = emit_opts(f, "scene", TA_EMIT_NATIVE, "color-map");
            assert_int_equal(cmap_parse(a, pos, col), n);
            free(a);
            ta_prog_destroy(&f);
        }
        /* the unfolded include: the map when the palette is constant */
        {
            struct ta_prog_stats st;
            static double pos[CM_MAX], col[CM_MAX][3];
            assert_int_equal(ta_prog_stats(p, &st), 0);
            inc = emit_opts(p, "include", TA_EMIT_EXACT, "color-map");
            if (st.color_map < 0) {
                assert_int_equal(cmap_parse(inc, pos, col), 0);
                assert_non_null(strstr(inc, "// color-map: the colour is not one colour spline"));
                assert_non_null(strstr(inc, "#case (0)\n  average\n"));
                fallbacks++;
            } else {
                assert_true(cmap_parse(inc, pos, col) >= 2);
            }
            free(inc);
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    print_message("color-map: largest map error %.3g linear, %.3g sRGB (bound 0.5/255 = %.3g); "
                  "%zu unfolded include(s) fall back\n",
                  worst, worst_s, 0.5 / 255, fallbacks);
    /* a colour that is not a spline of the value: the per-channel pigment */
    {
        struct ta_prog *q = effect_prog(0);
        struct ta_prog_stats st;
        char *a;
        assert_int_equal(ta_prog_stats(q, &st), 0);
        if (st.color_map < 0) {
            a = emit_opts(q, "scene", TA_EMIT_EXACT, "color-map");
            assert_non_null(strstr(a, "// color-map: the colour is not one colour spline"));
            assert_non_null(strstr(a, "ta__r(x, y, z)"));
            free(a);
        }
        ta_prog_destroy(&q);
    }
    {
        /* value x, colour (x, y, z): never a colour map */
        struct ta_prog *q = prog_new();
        uint32_t P = ta_ir_op(&q->ir, TA_OP_P, NULL, 0, 0, 0);
        uint32_t X = ta_ir_op1(&q->ir, TA_OP_VX, P), Y = ta_ir_op1(&q->ir, TA_OP_VY, P);
        uint32_t Z = ta_ir_op1(&q->ir, TA_OP_VZ, P);
        char *a;
        prog_finish(q, ta_ir_op3(&q->ir, TA_OP_VEC, X, Y, Z), X);
        a = emit_opts(q, "include", TA_EMIT_EXACT, "color-map");
        assert_non_null(strstr(a, "// color-map: the colour is not one colour spline"));
        assert_non_null(strstr(a, "  average\n"));
        assert_non_null(strstr(a, "#case (1)\n  function { max(0, min(1, "
                                  "ta__value(x, y, z))) }\n#break"));
        free(a);
        /* without the option: no colour map, the normal clamped all the same */
        a = emit_opts(q, "include", TA_EMIT_EXACT, "");
        assert_null(strstr(a, "color-map"));
        assert_non_null(strstr(a, "#case (1)\n  function { max(0, min(1, "
                                  "ta__value(x, y, z))) }\n#break"));
        free(a);
        ta_prog_destroy(&q);
    }
}

/* No emitted line is longer than 120 columns: every preset, unfolded and
 * folded, in both modes, with every option, in the scene, include and
 * animation parts, with a prefix of the longest length (16). The long
 * chain stages are wrapped (backends/pov.c); the header's lines are short
 * for any prefix. */
static void test_line_width(void **state)
{
    static const char *const opts[] = { "", "native-splines", "color-map",
                                         "native-splines,color-map" };
    static const char *const parts[] = { "scene", "include", "animation" };
    struct ta_error err;
    size_t i, o, q, worst = 0, checked = 0;
    int mode, fold;
    (void)state;
    for (i = 0; i < ta_preset_count(); i++) {
        ta_scene *s = NULL;
        ta_prog *p = NULL, *f = NULL;
        assert_int_equal(ta_scene_load_preset(&s, ta_preset_name(i), NULL, &err), 0);
        assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
        assert_int_equal(ta_prog_fold(&f, p, 0.4, &err), 0);
        for (fold = 0; fold < 2; fold++)
            for (mode = 0; mode < 2; mode++)
                for (o = 0; o < sizeof(opts) / sizeof(opts[0]); o++)
                    for (q = 0; q < sizeof(parts) / sizeof(parts[0]); q++) {
                        struct ta_emit_params ep;
                        struct ta_text t;
                        const char *l;
                        ta_emit_params_default(&ep);
                        ep.backend = "pov";
                        ep.prefix = "Abcdefghij_k1m2n";
                        ep.part = parts[q];
                        ep.mode = (enum ta_emit_mode)mode;
                        ep.options = opts[o];
                        assert_int_equal(ta_emit(fold ? f : p, &ep, &t, &err), 0);
                        for (l = t.data; *l;) {
                            const char *e = strchr(l, '\n');
                            size_t n = e ? (size_t)(e - l) : strlen(l);
                            if (n > worst)
                                worst = n;
                            if (n > 120)
                                print_error("%s %s %s %s: a line of %zu characters: %.60s...\n",
                                            ta_preset_name(i), parts[q], mode ? "native" : "exact",
                                            opts[o], n, l);
                            assert_true(n <= 120);
                            l = e ? e + 1 : l + n;
                        }
                        checked++;
                        ta_text_free(&t);
                    }
        ta_prog_destroy(&f);
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    print_message("line width: %zu outputs, longest line %zu characters\n", checked, worst);
}

/* The exact noise helpers (the text before the include's first macro) in
 * the forms POV-Ray's VM runs fastest: no leaf (-a)+b (written b-a), no
 * constant left of + or * with a variable right of it (written e+c, e*c). */
static void check_vm_forms(const char *t, const char *what)
{
    const char *end = strstr(t, "#macro"), *s;
    assert_non_null(end);
    for (s = t; s < end; s++) {
        const char *q = s + 1;
        if (*s != '(')
            continue;
        if (q[0] == '(' && q[1] == '-' && ident_char(q[2])) {
            const char *r = q + 2;
            while (ident_char(*r))
                r++;
            if (r[0] == ')' && r[1] == '+') {
                print_error("%s: a leaf (-a)+b: %.40s\n", what, s);
                fail();
            }
        }
        if ((*q >= '0' && *q <= '9') || *q == '.') {
            while ((*q >= '0' && *q <= '9') || *q == '.' || *q == 'e')
                q++;
            if ((*q == '+' || *q == '*') && (ident_char(q[1]) || q[1] == '(') &&
                !(q[1] >= '0' && q[1] <= '9')) {
                print_error("%s: a constant left of %c: %.40s\n", what, *q, s);
                fail();
            }
        }
    }
}

static void test_vm_forms(void **state)
{
    struct ta_error err;
    size_t i, n = 0;
    (void)state;
    for (i = 0; i < ta_preset_count(); i++) {
        ta_scene *s = NULL;
        ta_prog *p = NULL;
        struct ta_emit_params ep;
        struct ta_text t;
        assert_int_equal(ta_scene_load_preset(&s, ta_preset_name(i), NULL, &err), 0);
        assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
        ta_emit_params_default(&ep);
        ep.backend = "pov";
        ep.part = "include";
        assert_int_equal(ta_emit(p, &ep, &t, &err), 0);
        check_vm_forms(t.data, ta_preset_name(i));
        n += strstr(t.data, "#macro") - t.data;
        ta_text_free(&t);
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    print_message("VM forms: %zu presets, %zu characters of noise helpers\n", ta_preset_count(), n);
}

/* The scene of p (reusing plans) and of q (no memo) folded at each of the
 * times, which must be the same bytes; returns how many were compared. */
static size_t memo_frames(const ta_prog *p, const ta_prog *q, enum ta_emit_mode mode,
                          const char *opts, const char *pre, const char *what, int shared)
{
    static const double times[] = { 0, 0.3, 0.7, 1, 0.3 };
    struct ta_error err;
    size_t k;
    /* (a light run: three times, the last not repeated) */
    size_t nt = test_count(sizeof(times) / sizeof(times[0]), 3);
    for (k = 0; k < nt; k++) {
        ta_prog *f = NULL, *g = NULL;
        char *a, *b;
        assert_int_equal(ta_prog_fold(&f, p, times[k], &err), 0);
        assert_true(f->memo == p->memo);
        assert_int_equal(ta_prog_fold(&g, q, times[k], &err), 0);
        assert_null(g->memo);
        a = emit_opts_prefix(f, "scene", mode, opts, pre);
        b = emit_opts_prefix(g, "scene", mode, opts, pre);
        if (strcmp(a, b))
            print_error("%s %s %s at %g%s: the scene differs when plans are reused\n", what,
                        mode ? "native" : "exact", opts, times[k],
                        shared ? " (one memo for every preset)" : "");
        assert_string_equal(a, b);
        free(a);
        free(b);
        ta_prog_destroy(&g);
        ta_prog_destroy(&f);
    }
    return k;
}

/* Chain plans reused across frames (lib/memo.h). Every preset's scene at
 * five times, emitted in turn from programs folded from one parent (later
 * frames reuse the plans of earlier ones), is byte for byte the scene
 * emitted from a program with no memo, in exact and native mode, with
 * options color-map and native-splines; the include emitted twice is the
 * same; plans are reused. Then all of it again through one memo shared by every preset's
 * programs and the effect scenes', under three prefixes, which checks each
 * reused plan against the search and each reused noise helper text against
 * the text made (ta_memo_set_verify): chains of different textures meet
 * there, and a key that left out an input of the plan would hand one
 * texture another's plan. */
static void test_plan_memo(void **state)
{
    static const char *const opts[] = { "", "color-map", "native-splines" };
    static const char *const prefixes[] = { "ta", "tb", "t_long_prefix" };
    struct ta_memo *shared = ta_memo_new();
    struct ta_error err;
    size_t i, o, hits_all = 0, compared = 0, entries, hits;
    int mode, pass;
    (void)state;
    assert_non_null(shared);
    ta_memo_set_verify(shared, 1);
    /* (a light run, under valgrind: every third preset, two option sets) */
    size_t stride = test_count(1, 3), nopts = test_count(sizeof(opts) / sizeof(opts[0]), 2);
    for (pass = 0; pass < 2; pass++)
        for (i = 0; i < ta_preset_count(); i += stride) {
            ta_scene *s = NULL;
            ta_prog *p = NULL, *q = NULL;
            assert_int_equal(ta_scene_load_preset(&s, ta_preset_name(i), NULL, &err), 0);
            assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
            assert_int_equal(ta_prog_create(&q, s, NULL, &err), 0);
            assert_non_null(p->memo);
            if (pass) {
                ta_memo_unref(p->memo);
                p->memo = ta_memo_ref(shared);
            }
            ta_memo_unref(q->memo);
            q->memo = NULL;
            for (mode = 0; mode < 2; mode++)
                for (o = 0; o < nopts; o++) {
                    const char *pre = prefixes[pass ? (i + o) % 3 : 0];
                    char *inc1 = emit_opts_prefix(p, "include", (enum ta_emit_mode)mode, opts[o], pre);
                    char *inc2 = emit_opts_prefix(p, "include", (enum ta_emit_mode)mode, opts[o], pre);
                    char *inc3 = emit_opts_prefix(q, "include", (enum ta_emit_mode)mode, opts[o], pre);
                    assert_string_equal(inc1, inc2);
                    assert_string_equal(inc1, inc3);
                    free(inc1);
                    free(inc2);
                    free(inc3);
                    compared += memo_frames(p, q, (enum ta_emit_mode)mode, opts[o], pre,
                                            ta_preset_name(i), pass);
                }
            if (!pass) {
                ta_memo_stats(p->memo, &entries, &hits);
                /* at least the repeated time and the second include hit */
                assert_true(entries > 0 && hits > 0);
                hits_all += hits;
            }
            ta_prog_destroy(&q);
            ta_prog_destroy(&p);
            ta_scene_destroy(&s);
        }
    for (i = 0; i < 4; i++) {
        ta_prog *p = effect_prog((int)i), *q = effect_prog((int)i);
        ta_memo_unref(p->memo);
        p->memo = ta_memo_ref(shared);
        ta_memo_unref(q->memo);
        q->memo = NULL;
        for (mode = 0; mode < 2; mode++)
            compared += memo_frames(p, q, (enum ta_emit_mode)mode, "", "ta", "an effect scene", 1);
        ta_prog_destroy(&q);
        ta_prog_destroy(&p);
    }
    ta_memo_stats(shared, &entries, &hits);
    print_message("plan memo: %zu scenes the same with and without reuse; %zu plans reused "
                  "within presets, %zu through one memo of %zu plans for all\n",
                  compared, hits_all, hits, entries);
    ta_memo_unref(shared);
}

/* The normal pattern's function, evaluated in POV-Ray where the texture
 * value leaves [0,1]: it is the value clamped to [0,1] (a function pattern
 * wraps what is outside, which drew false cliffs). */
static void test_normal_clamp(void **state)
{
    static const double vals[] = { -0.75, -0.25, 0, 0.3, 1, 1.5, 2.25, 3.5 };
    struct ta_prog *p;
    struct sandbox sb;
    struct tbuf scene;
    char *inc, *out, *s, *e, *fn;
    uint32_t P, X;
    size_t i, nv = sizeof(vals) / sizeof(vals[0]);
    int outside = 0;
    (void)state;
    p = prog_new();
    P = ta_ir_op(&p->ir, TA_OP_P, NULL, 0, 0, 0);
    X = ta_ir_op1(&p->ir, TA_OP_VX, P);
    prog_finish(p, ta_ir_op3(&p->ir, TA_OP_VEC, X, X, X), X);
    inc = emit_text(p, "nm", TA_PART_INCLUDE, TA_EMIT_EXACT, 0, 0);
    /* the normal's function body, as a function of its own */
    fn = strstr(inc, "#case (1)\n  function { ");
    assert_non_null(fn);
    fn += strlen("#case (1)\n  function { ");
    e = strstr(fn, " }\n#break\n");
    assert_non_null(e);
    memset(&scene, 0, sizeof(scene));
    tb_puts(&scene, "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n");
    tb_puts(&scene, inc);
    tb_printf(&scene, "#declare nm__value = function(x, y, z) { nm_value(x, y, z) }\n"
                      "#declare TSTN = function(x, y, z) { %.*s }\n", (int)(e - fn), fn);
    for (i = 0; i < nv; i++)
        tb_printf(&scene, "#debug concat(str(TSTN(%.17g, 0, 0), 0, 20), \"\\n\")\n", vals[i]);
    sb_open(&sb);
    out = sb_debug(&sb, "nrm.pov", scene.d, scene.n, "normal");
    assert_non_null(out);
    s = out;
    for (i = 0; i < nv; i++) {
        double got = strtod(s, &e), want = vals[i] < 0 ? 0 : vals[i] > 1 ? 1 : vals[i];
        assert_true(e != s);
        s = e;
        outside += vals[i] < 0 || vals[i] > 1;
        if (got != want)
            print_error("normal at value %g: %.17g, want %g\n", vals[i], got, want);
        assert_true(got == want);
    }
    assert_true(outside >= 4);
    free(out);
    free(inc);
    tb_free(&scene);
    sb_close(&sb);
    ta_prog_destroy(&p);
}

/* Every preset at 128 x 128, frames 2 and 5 of 8, in a per-frame scene
 * with option color-map and exact noise, rendered by POV-Ray (16-bit PPM):
 * no pixel is more than one 8-bit sRGB level (how `texanim render` writes
 * an 8-bit PNG) from the C reference renderer's. */
static void test_colormap_render(void **state)
{
    enum { W = 128, H = 128 };
    static const int frames[2] = { 2, 5 };
    static double ref[W * H * 3];
    struct ta_error err;
    size_t i;
    int fi, worst = 0;
    double worst_lin = 0;
    (void)state;
    for (i = 0; i < ta_preset_count(); i++) {
        ta_scene *s = NULL;
        ta_prog *p = NULL, *f = NULL;
        struct ta_scene_settings st;
        assert_int_equal(ta_scene_load_preset(&s, ta_preset_name(i), NULL, &err), 0);
        assert_int_equal(ta_scene_get_settings(s, &st), 0);
        st.width = W;
        st.height = H;
        st.frames = 8;
        assert_int_equal(ta_scene_set_settings(s, &st, &err), 0);
        assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
        for (fi = 0; fi < 2; fi++) {
            double t = ta_scene_frame_time(s, frames[fi]), *rgb, maxl = 0;
            struct sandbox sb;
            char *text, *img, what[64];
            size_t len = 0;
            int w, h, q, lev = 0;
            assert_int_equal(ta_prog_fold(&f, p, t, &err), 0);
            text = emit_opts(f, "scene", TA_EMIT_EXACT, "color-map");
            assert_non_null(strstr(text, "color_map {\n    [0 rgb"));
            sb_open(&sb);
            sb_write(&sb, "scene.pov", text, strlen(text));
            snprintf(what, sizeof(what), "color-map %s frame %d", ta_preset_name(i), frames[fi]);
            sb_render_ppm(&sb, "scene.pov", 128, 128, what);
            img = sb_read(&sb, "render.ppm", &len);
            assert_non_null(img);
            rgb = read_ppm(img, len, &w, &h);
            assert_non_null(rgb);
            assert_int_equal(w, W);
            assert_int_equal(h, H);
            assert_int_equal(ta_render_scene_rows(p, t, &st, 0, H, ref), 0);
            for (q = 0; q < W * H * 3; q++) {
                double r = ref[q] < 0 ? 0 : ref[q] > 1 ? 1 : ref[q];
                int d = abs(srgb_level(rgb[q]) - srgb_level(r));
                if (fabs(rgb[q] - r) > maxl)
                    maxl = fabs(rgb[q] - r);
                if (d > lev)
                    lev = d;
                if (d > 1)
                    print_error("%s: pixel %d,%d ch %d: pov %.6f ref %.6f\n", what, (q / 3) % W,
                                (q / 3) / W, q % 3, rgb[q], r);
            }
            print_message("%s: max |pixel - reference| %.3g linear, %d 8-bit sRGB level(s)\n",
                          what, maxl, lev);
            assert_true(lev <= 1);
            if (lev > worst)
                worst = lev;
            if (maxl > worst_lin)
                worst_lin = maxl;
            free(rgb);
            free(img);
            free(text);
            sb_close(&sb);
            ta_prog_destroy(&f);
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    print_message("color-map, every preset: at most %d 8-bit sRGB level(s), %.3g linear\n", worst,
                  worst_lin);
}

/* Two groups, two tests: `test_pov emit` needs no POV-Ray (the emitted
 * text); `test_pov povray` runs POV-Ray and, when it is missing, exits 77
 * (skipped) or 1 (TA_REQUIRE=povray) before running anything. Without an
 * argument both run. */
int main(int argc, char **argv)
{
    const struct CMUnitTest emit_tests[] = {
        cmocka_unit_test(test_structure),
        cmocka_unit_test(test_ini),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_colormap_text),
        cmocka_unit_test(test_default_names),
        cmocka_unit_test(test_basename_message),
        cmocka_unit_test(test_line_width),
        cmocka_unit_test(test_vm_forms),
        cmocka_unit_test(test_plan_memo),
    };
    const struct CMUnitTest povray_tests[] = {
        cmocka_unit_test(test_readback_exact),
        cmocka_unit_test(test_pigment_exact),
        cmocka_unit_test(test_two_prefixes),
        cmocka_unit_test(test_conformance_effects),
        cmocka_unit_test(test_conformance_presets),
        cmocka_unit_test(test_conformance_presets_unfolded),
        cmocka_unit_test(test_conformance_clock),
        cmocka_unit_test(test_conformance_native_splines),
        cmocka_unit_test(test_conformance_ops),
        cmocka_unit_test(test_native_parses),
        cmocka_unit_test(test_render),
        cmocka_unit_test(test_normal_clamp),
    };
    const struct CMUnitTest colormap_tests[] = {
        cmocka_unit_test(test_colormap_render),
    };
    const char *group = argc > 1 ? argv[1] : "";
    int all = argc < 2, failed = 0, need;
    if (argc > 2 ||
        (!all && strcmp(group, "emit") && strcmp(group, "povray") && strcmp(group, "colormap"))) {
        fprintf(stderr, "usage: %s [emit|povray|colormap]\n", argv[0]);
        return 2;
    }
    if (all || !strcmp(group, "emit"))
        failed += cmocka_run_group_tests_name("emit", emit_tests, NULL, NULL);
    if (all || !strcmp(group, "povray")) {
        need = test_require("povray", test_have_program("povray"));
        if (need)
            return failed ? 1 : need;
        failed += cmocka_run_group_tests_name("povray", povray_tests, NULL, NULL);
    }
    if (all || !strcmp(group, "colormap")) {
        need = test_require("povray", test_have_program("povray"));
        if (need)
            return failed ? 1 : need;
        failed += cmocka_run_group_tests_name("colormap", colormap_tests, NULL, NULL);
    }
    return failed ? 1 : 0;
}
