/*
 * test_preview.c: the request handling of texanim preview
 * (tools/preview/server.c) called directly, with no sockets: the access
 * checks, the endpoints' answers, saving, the file watch; and the JSON
 * writer (tools/preview/json.c).
 */
#include "test_common.h"

#include <errno.h>
#include <sys/stat.h>
#include <time.h>

#include "json.h"
#include "preview.h"
#include "scene_commented.h"
#include "yedit.h"

#define TOKEN "0123456789abcdef0123456789abcdef"
#define PORT 4711
#define HOST "127.0.0.1:4711"
#define ORIGIN "http://127.0.0.1:4711"

static const char good_scene[] = "texanim: 1\n"
                                 "frames: 8\n"
                                 "size: [64, 32]\n"
                                 "base:\n"
                                 "  - fbm: {octaves: 3, gain: 0.5}\n"
                                 "color:\n"
                                 "  palette: {colors: [[0, 0, 0], [1, 1, 1]]}\n";

/* a fixture: a server for a preset, or for a file in a temporary directory */
struct fx {
    pv_server *s;
    char dir[64], file[128];
};

static pv_server *make_server_named(const char *text, const char *file, const char *save,
                                    const char *name)
{
    struct pv_config c;
    pv_server *s = NULL;
    char err[512];
    memset(&c, 0, sizeof(c));
    c.token = TOKEN;
    c.port = PORT;
    c.text = text;
    c.len = strlen(text);
    c.name = name;
    c.file = file;
    c.save = save;
    if (pv_create(&s, &c, err, sizeof(err)) < 0)
        print_error("pv_create: %s\n", err);
    assert_non_null(s);
    return s;
}

static pv_server *make_server(const char *text, const char *file, const char *save)
{
    return make_server_named(text, file, save, "test");
}

static int setup_preset(void **state)
{
    struct fx *f = calloc(1, sizeof(*f));
    f->s = make_server(ta_preset_text("flame"), NULL, NULL);
    *state = f;
    return 0;
}

static void write_text(const char *path, const char *text)
{
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    assert_int_equal(fwrite(text, 1, strlen(text), fp), strlen(text));
    assert_int_equal(fclose(fp), 0);
}

static int setup_file(void **state)
{
    struct fx *f = calloc(1, sizeof(*f));
    snprintf(f->dir, sizeof(f->dir), "/tmp/test_preview.XXXXXX");
    assert_non_null(mkdtemp(f->dir));
    snprintf(f->file, sizeof(f->file), "%s/scene.yaml", f->dir);
    write_text(f->file, good_scene);
    f->s = make_server(good_scene, f->file, f->file);
    *state = f;
    return 0;
}

static int teardown(void **state)
{
    struct fx *f = *state;
    pv_destroy(&f->s);
    assert_null(f->s);
    if (f->dir[0]) {
        unlink(f->file);
        rmdir(f->dir);
    }
    free(f);
    return 0;
}

/* A request as the page sends it: right Host, token header, Origin. */
static struct pv_request req(const char *method, const char *path, const char *body)
{
    struct pv_request rq;
    memset(&rq, 0, sizeof(rq));
    rq.method = method;
    rq.path = path;
    rq.host = HOST;
    rq.origin = !strcmp(method, "POST") ? ORIGIN : NULL;
    rq.token = TOKEN;
    rq.body = body;
    rq.len = body ? strlen(body) : 0;
    return rq;
}

static int call(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    pv_handle(s, rq, r);
    assert_non_null(r->type);
    if (r->kind == PV_BODY)
        assert_non_null(r->body);
    return r->status;
}

static void assert_has(const struct pv_response *r, const char *needle)
{
    if (!r->body || !strstr(r->body, needle)) {
        /* from the fields after the shader, when there are some */
        const char *at = r->body ? strstr(r->body, "\"changed\"") : NULL;
        print_error("'%s' not in the answer: %.600s\n", needle,
                    at ? at : r->body ? r->body : "(none)");
        fail();
    }
}

static void test_token(void **state)
{
    struct fx *f = *state;
    struct pv_request rq = req("GET", "/api/scene", NULL);
    struct pv_response r;
    struct pv_query q = { "token", TOKEN };
    rq.token = NULL;
    assert_int_equal(call(f->s, &rq, &r), 403);
    assert_has(&r, "no token");
    pv_response_free(&r);
    rq.token = "0123456789abcdef0123456789abcdee";
    assert_int_equal(call(f->s, &rq, &r), 403);
    assert_has(&r, "wrong token");
    pv_response_free(&r);
    rq.token = "0123456789abcdef"; /* a prefix of it */
    assert_int_equal(call(f->s, &rq, &r), 403);
    pv_response_free(&r);
    rq.token = "";
    assert_int_equal(call(f->s, &rq, &r), 403);
    pv_response_free(&r);
    /* in the query instead of the header */
    rq.token = NULL;
    rq.query = &q;
    rq.nquery = 1;
    assert_int_equal(call(f->s, &rq, &r), 200);
    pv_response_free(&r);
    /* the page itself needs it too */
    rq = req("GET", "/", NULL);
    rq.token = NULL;
    assert_int_equal(call(f->s, &rq, &r), 403);
    pv_response_free(&r);
}

static void test_host(void **state)
{
    struct fx *f = *state;
    static const char *const bad[] = { "evil.example:4711", "127.0.0.1:4712", "127.0.0.1",
                                       "localhost", "LOCALHOST:4711x", "", "127.0.0.2:4711" };
    struct pv_request rq = req("GET", "/api/scene", NULL);
    struct pv_response r;
    size_t i;
    for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
        rq.host = bad[i];
        assert_int_equal(call(f->s, &rq, &r), 403);
        assert_has(&r, "Host");
        pv_response_free(&r);
    }
    rq.host = NULL;
    assert_int_equal(call(f->s, &rq, &r), 403);
    pv_response_free(&r);
    rq.host = "localhost:4711";
    assert_int_equal(call(f->s, &rq, &r), 200);
    pv_response_free(&r);
}

static void test_origin(void **state)
{
    struct fx *f = *state;
    struct pv_request rq = req("POST", "/api/scene", good_scene);
    struct pv_response r;
    static const char *const bad[] = { "http://evil.example", "http://127.0.0.1:4712",
                                       "https://127.0.0.1:4711", "null", "http://localhost:4711" };
    size_t i;
    for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
        rq.origin = bad[i];
        assert_int_equal(call(f->s, &rq, &r), 403);
        assert_has(&r, "Origin");
        pv_response_free(&r);
    }
    rq.origin = NULL;
    assert_int_equal(call(f->s, &rq, &r), 403);
    pv_response_free(&r);
    /* the origin of the Host the page came from */
    rq.host = "localhost:4711";
    rq.origin = "http://localhost:4711";
    assert_int_equal(call(f->s, &rq, &r), 200);
    pv_response_free(&r);
}

static void test_body_limit(void **state)
{
    struct fx *f = *state;
    char *big = malloc(PV_BODY_MAX + 2);
    struct pv_request rq;
    struct pv_response r;
    memset(big, ' ', PV_BODY_MAX + 1);
    big[PV_BODY_MAX + 1] = 0;
    rq = req("POST", "/api/scene", big);
    assert_int_equal(call(f->s, &rq, &r), 413);
    pv_response_free(&r);
    /* announced before the body is read */
    rq = req("POST", "/api/scene", NULL);
    assert_int_equal(pv_check(f->s, &rq, PV_BODY_MAX + 1, &r), -1);
    assert_int_equal(r.status, 413);
    pv_response_free(&r);
    assert_int_equal(pv_check(f->s, &rq, PV_BODY_MAX, &r), 0);
    free(big);
}

static void test_routes(void **state)
{
    struct fx *f = *state;
    struct pv_request rq = req("GET", "/api/nothing", NULL);
    struct pv_response r;
    assert_int_equal(call(f->s, &rq, &r), 404);
    pv_response_free(&r);
    rq = req("GET", "/../../etc/passwd", NULL);
    assert_int_equal(call(f->s, &rq, &r), 404);
    pv_response_free(&r);
    rq = req("DELETE", "/api/scene", NULL);
    assert_int_equal(call(f->s, &rq, &r), 405);
    pv_response_free(&r);
    rq = req("GET", "/api/save", NULL);
    assert_int_equal(call(f->s, &rq, &r), 405);
    pv_response_free(&r);
    rq = req("GET", "/api/events", NULL);
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_int_equal(r.kind, PV_EVENTS);
    assert_string_equal(r.type, "text/event-stream");
    pv_response_free(&r);
}

static void test_page(void **state)
{
    struct fx *f = *state;
    struct pv_request rq = req("GET", "/", NULL);
    struct pv_response r;
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_string_equal(r.type, "text/html; charset=utf-8");
    assert_has(&r, "<canvas");
    /* the token is in the page's own URLs, the placeholder is gone */
    assert_has(&r, "app.js?token=" TOKEN);
    assert_null(strstr(r.body, "__TA_TOKEN__"));
    assert_int_equal(r.len, strlen(r.body));
    pv_response_free(&r);
    rq = req("GET", "/app.js", NULL);
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_string_equal(r.type, "text/javascript; charset=utf-8");
    assert_has(&r, "webgl2");
    pv_response_free(&r);
    rq = req("GET", "/style.css", NULL);
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_string_equal(r.type, "text/css; charset=utf-8");
    pv_response_free(&r);
}

static void test_bad_yaml(void **state)
{
    struct fx *f = *state;
    struct pv_request rq = req("POST", "/api/scene", "texanim: 1\nbase:\n  - fbm: {octaves: x}\n");
    struct pv_response r;
    assert_int_equal(call(f->s, &rq, &r), 422);
    assert_has(&r, "\"ok\":false");
    assert_has(&r, "\"line\":3");
    assert_has(&r, "\"col\":");
    assert_has(&r, "preset:test:3:");
    pv_response_free(&r);
    /* an unknown key: the loader's suggestion comes along */
    rq = req("POST", "/api/scene", "texanim: 1\nbase:\n  - fbm: {gian: 0.5}\n");
    assert_int_equal(call(f->s, &rq, &r), 422);
    assert_has(&r, "\"line\":3");
    assert_has(&r, "gain");
    pv_response_free(&r);
    /* not YAML at all */
    rq = req("POST", "/api/scene", "texanim: 1\nbase: [\n");
    assert_int_equal(call(f->s, &rq, &r), 422);
    assert_has(&r, "\"line\":");
    pv_response_free(&r);
    /* a bad scene changes nothing: the server keeps its scene */
    rq = req("GET", "/api/scene", NULL);
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "\"name\":\"test\"");
    assert_has(&r, "# flame:");
    assert_has(&r, "\"dirty\":false");
    pv_response_free(&r);
}

static void test_good_scene(void **state)
{
    struct fx *f = *state;
    struct pv_request rq = req("POST", "/api/scene", good_scene);
    struct pv_response r;
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_string_equal(r.type, "application/json; charset=utf-8");
    assert_has(&r, "\"ok\":true");
    assert_has(&r, "\"frames\":8");
    assert_has(&r, "\"width\":64");
    assert_has(&r, "\"height\":32");
    assert_has(&r, "\"loop\":false");
    /* the GLSL fragment shader, with the parameters as uniforms */
    assert_has(&r, "#version 300 es\\n");
    assert_has(&r, "uniform highp float ntime;");
    assert_has(&r, "uniform highp float ta_base1_gain;");
    assert_has(&r, "\"uniform\":\"ta_base1_gain\",\"name\":\"base1_gain\",\"section\":\"base\","
                   "\"index\":1,\"effect\":\"fbm\",\"key\":\"gain\"");
    assert_has(&r, "\"value\":0.5");
    assert_has(&r, "\"dirty\":true");
    pv_response_free(&r);
    /* it is the server's scene now */
    rq = req("GET", "/api/scene", NULL);
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "fbm: {octaves: 3, gain: 0.5}");
    pv_response_free(&r);
}

/* Every preset compiles to a fragment shader with uniforms. */
static void test_presets(void **state)
{
    struct fx *f = *state;
    size_t i;
    (void)f;
    for (i = 0; i < ta_preset_count(); i++) {
        const char *text = ta_preset_text(ta_preset_name(i));
        pv_server *s = make_server(text, NULL, NULL);
        struct pv_request rq = req("GET", "/api/scene", NULL);
        struct pv_response r;
        assert_int_equal(call(s, &rq, &r), 200);
        assert_has(&r, "\"ok\":true");
        assert_has(&r, "\"shader\":\"#version 300 es");
        assert_has(&r, "\"uniforms\":[{");
        pv_response_free(&r);
        pv_destroy(&s);
    }
}

static void test_bound_not_exposed(void **state)
{
    struct fx *f = *state;
    static const char scene[] = "texanim: 1\nbase:\n  - fbm: {gain: {a: 0.3, b: 0.4}, octaves: 2}\n";
    struct pv_request rq = req("POST", "/api/scene", scene);
    struct pv_response r;
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "\"ok\":true");
    assert_null(strstr(r.body, "base1_gain"));
    assert_has(&r, "base1_lacunarity");
    pv_response_free(&r);
}

static void test_registry(void **state)
{
    struct fx *f = *state;
    struct pv_request rq = req("GET", "/api/registry", NULL);
    struct pv_response r;
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "\"effects\":[{\"name\":");
    assert_has(&r, "{\"name\":\"fbm\",\"kind\":\"base\",\"section\":\"base\"");
    assert_has(&r, "{\"key\":\"gain\",\"type\":\"float\"");
    assert_has(&r, "\"timefns\":[\"identity\",\"inverse\",\"power\"");
    assert_has(&r, "\"palette\":{\"max_colors\":64");
    assert_has(&r, "\"backends\":[");
    assert_has(&r, "\"glsl\"");
    pv_response_free(&r);
}

static void test_export(void **state)
{
    struct fx *f = *state;
    struct pv_query q = { "backend", "rsl" };
    struct pv_request rq = req("GET", "/api/export", NULL);
    struct pv_response r;
    static const char *const backends[] = { "rsl", "pov", "osl", "glsl" };
    size_t i;
    for (i = 0; i < 4; i++) {
        q.value = backends[i];
        rq.query = &q;
        rq.nquery = 1;
        assert_int_equal(call(f->s, &rq, &r), 200);
        assert_has(&r, "\"files\":[{\"part\":");
        assert_has(&r, "\"file\":\"test");
        pv_response_free(&r);
    }
    q.value = "basic";
    assert_int_equal(call(f->s, &rq, &r), 400);
    assert_has(&r, "rsl");
    pv_response_free(&r);
    rq.nquery = 0;
    assert_int_equal(call(f->s, &rq, &r), 400);
    pv_response_free(&r);
}

/* Export names its files and identifiers as texanim emit does: from the
 * scene's name by the library's rule, so a name of 70 characters is cut
 * and hashed (it was refused as a base name) and identifiers carry the
 * scene's prefix, not "ta". */
static void test_export_names(void **state)
{
    static const char *const backends[] = { "rsl", "pov", "osl", "glsl" };
    char name[80], prefix[32], base[80], want[160];
    struct pv_query q = { "backend", "pov" };
    struct pv_request rq = req("GET", "/api/export", NULL);
    struct pv_response r;
    pv_server *s;
    size_t i;
    (void)state;
    memset(name, 'a', 70);
    memcpy(name + 60, "-fire.x.y", 9);
    name[70] = 0;
    assert_int_equal(ta_emit_default_prefix(name, prefix, sizeof(prefix)), 0);
    assert_int_equal(ta_emit_default_basename(name, base, sizeof(base)), 0);
    assert_true(strlen(base) <= 64);
    s = make_server_named(ta_preset_text("flame"), NULL, NULL, name);
    for (i = 0; i < 4; i++) {
        q.value = backends[i];
        rq.query = &q;
        rq.nquery = 1;
        assert_int_equal(call(s, &rq, &r), 200);
        snprintf(want, sizeof(want), "\"file\":\"%s.", base);
        assert_has(&r, want);
        snprintf(want, sizeof(want), "%s_", prefix);
        assert_has(&r, want);
        pv_response_free(&r);
    }
    pv_destroy(&s);
}

static void test_save_readonly(void **state)
{
    struct fx *f = *state;
    struct pv_request rq = req("POST", "/api/save", NULL);
    struct pv_response r;
    assert_int_equal(call(f->s, &rq, &r), 409);
    assert_has(&r, "read-only");
    assert_has(&r, "--save");
    pv_response_free(&r);
    rq = req("GET", "/api/scene", NULL);
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "\"readonly\":true");
    pv_response_free(&r);
    rq = req("POST", "/api/reload", NULL);
    assert_int_equal(call(f->s, &rq, &r), 409);
    pv_response_free(&r);
}

static char *slurp(const char *path)
{
    char *t = NULL, err[256];
    size_t n;
    if (pv_read_file(path, &t, &n, err, sizeof(err)) < 0)
        print_error("%s\n", err);
    assert_non_null(t);
    return t;
}

static void test_save(void **state)
{
    struct fx *f = *state;
    static const char edited[] = "# my comment\ntexanim: 1\nframes: 4\nbase:\n  - noise: {}\n";
    struct pv_request rq;
    struct pv_response r;
    char *t;
    rq = req("GET", "/api/scene", NULL);
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "\"readonly\":false");
    assert_has(&r, "\"file\":\"scene.yaml\"");
    pv_response_free(&r);
    /* a bad scene is not saved */
    rq = req("POST", "/api/save", "texanim: 1\nframes: -1\n");
    assert_int_equal(call(f->s, &rq, &r), 422);
    assert_has(&r, "\"line\":2");
    pv_response_free(&r);
    t = slurp(f->file);
    assert_string_equal(t, good_scene);
    free(t);
    /* a good one is, byte for byte; the server's own write is no change */
    rq = req("POST", "/api/save", edited);
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "\"ok\":true");
    pv_response_free(&r);
    t = slurp(f->file);
    assert_string_equal(t, edited);
    free(t);
    assert_int_equal(pv_file_changed(f->s), 0);
    assert_int_equal(pv_version(f->s), 0);
    rq = req("GET", "/api/scene", NULL);
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "\"dirty\":false");
    pv_response_free(&r);
    /* an edit on disk is: the version moves, reload takes it */
    {
        char tmp[160];
        snprintf(tmp, sizeof(tmp), "%s.new", f->file);
        write_text(tmp, good_scene);
        assert_int_equal(rename(tmp, f->file), 0);
    }
    assert_int_equal(pv_file_changed(f->s), 1);
    assert_int_equal(pv_version(f->s), 1);
    assert_int_equal(pv_file_changed(f->s), 0);
    rq = req("POST", "/api/reload", NULL);
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "\"ok\":true");
    assert_has(&r, "\"version\":1");
    assert_has(&r, "fbm: {octaves: 3");
    pv_response_free(&r);
    {
        char ev[128];
        assert_int_equal(pv_event_text(f->s, 1, ev, sizeof(ev)), 0);
        assert_string_equal(ev, "event: file\ndata: {\"version\":1}\n\n");
    }
    /* no temporary file is left */
    {
        char tmp[200];
        snprintf(tmp, sizeof(tmp), "%s.tmp%ld", f->file, (long)getpid());
        assert_int_equal(access(tmp, F_OK), -1);
    }
}

/* commented[] with `from` replaced by `to` (once). */
static char *replaced(const char *from, const char *to)
{
    const char *at = strstr(commented, from);
    char *t;
    assert_non_null(at);
    t = malloc(sizeof(commented) + strlen(to));
    memcpy(t, commented, (size_t)(at - commented));
    strcpy(t + (at - commented), to);
    strcat(t, at + strlen(from));
    return t;
}

static void check_set(const char *section, size_t index, const char *key, const char *value,
                      const char *from, const char *to)
{
    struct ye_addr a = { section, index, key };
    struct ye_result r;
    char err[256], *want = replaced(from, to);
    ta_scene *sc = NULL;
    struct ta_error e;
    if (ye_set_param(commented, strlen(commented), &a, value, &r, err, sizeof(err)) < 0) {
        print_error("ye_set_param %s %zu %s: %s\n", section, index, key, err);
        fail();
    }
    assert_string_equal(r.text, want);
    assert_int_equal(r.len, strlen(want));
    /* the new value is where the answer says */
    assert_true(r.at + r.span <= r.len);
    if (ta_scene_load_string(&sc, r.text, r.len, "t", NULL, &e) < 0) {
        print_error("%d:%d: %s\n%s", e.line, e.col, e.msg, r.text);
        fail();
    }
    ta_scene_destroy(&sc);
    free(want);
    free(r.text);
}

/* Edits in place: only the value's bytes change; comments, blank lines,
 * key order and styles stay. */
static void test_yedit(void **state)
{
    struct ye_addr a = { "base", 1, "gain" };
    struct ye_result r;
    char err[256];
    (void)state;
    /* a value replaced, flow and block */
    check_set("base", 1, "gain", "0.75", "gain: 0.5}", "gain: 0.75}");
    check_set("base", 2, "scale", "2.5", "scale: 2 ", "scale: 2.5 ");
    /* a key added to a flow mapping, to a block one (after the last key's
     * line, at its indentation), to a name-only effect, to `noise:` */
    check_set("base", 1, "scale", "4", "gain: 0.5}", "gain: 0.5, scale: 4}");
    check_set("base", 2, "evolve", "2", "weight: 0.5\n", "weight: 0.5\n      evolve: 2\n");
    check_set("base", 3, "scale", "3", "  - noise\n", "  - {noise: {scale: 3}}\n");
    check_set("base", 4, "scale", "3", "  - noise:\ncolor", "  - noise: {scale: 3}\ncolor");
    /* a binding for a number, and a number for a binding */
    check_set("base", 1, "gain", "{a: 0.5, b: 0.25, f: {kind: power, p: 2}}", "gain: 0.5}",
              "gain: {a: 0.5, b: 0.25, f: {kind: power, p: 2}}}");
    /* a palette: the flow sequence replaced, its comment kept */
    check_set("color", 1, "colors", "[[0, 0, 0.5], [1, 0.5, 0], [1, 1, 1]]",
              "[[0, 0, 0], [1, 1, 1]]", "[[0, 0, 0.5], [1, 0.5, 0], [1, 1, 1]]");
    /* libfyaml writes the value: nothing reaches outside it */
    assert_int_equal(ye_set_param(commented, strlen(commented), &a, "'0.5, octaves: 9'", &r, err,
                                  sizeof(err)), 0);
    assert_non_null(strstr(r.text, "gain: '0.5, octaves: 9'}  # after fbm\n  - noise:\n"));
    free(r.text);
    /* errors */
    assert_int_equal(ye_set_param(commented, strlen(commented), &a, "1\nframes: 2", &r, err,
                                  sizeof(err)), -1);
    assert_int_equal(ye_set_param(commented, strlen(commented), &a, "0.5, octaves: 9", &r, err,
                                  sizeof(err)), 0);
    assert_non_null(strstr(r.text, "gain: {0.5, octaves: 9}}  # after fbm\n"));
    free(r.text);
    assert_int_equal(ye_set_param(commented, strlen(commented), &a, "1}, octaves: {", &r, err,
                                  sizeof(err)), -1);
    assert_non_null(strstr(err, "not a YAML value"));
    assert_int_equal(ye_set_param(commented, strlen(commented), &a, "1, 2", &r, err,
                                  sizeof(err)), -1);
    assert_non_null(strstr(err, "not one value"));
    a.index = 9;
    assert_int_equal(ye_set_param(commented, strlen(commented), &a, "1", &r, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "holds 4 effects"));
    a.section = "shapes";
    a.index = 1;
    assert_int_equal(ye_set_param(commented, strlen(commented), &a, "1", &r, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "no section"));
}

static void check_edit(int rc, const struct ye_result *r, const char *want, int dropped,
                       const char *err)
{
    ta_scene *sc = NULL;
    struct ta_error e;
    if (rc < 0)
        print_error("%s\n", err);
    assert_int_equal(rc, 0);
    assert_string_equal(r->text, want);
    assert_int_equal(r->dropped_comments, dropped);
    if (ta_scene_load_string(&sc, r->text, r->len, "t", NULL, &e) < 0) {
        print_error("%d:%d: %s\n%s", e.line, e.col, e.msg, r->text);
        fail();
    }
    ta_scene_destroy(&sc);
    free(r->text);
}

/* Effects added and removed in place: block and flow lists, a section
 * that is one effect, a new section. */
static void test_yedit_effects(void **state)
{
    static const char flow[] = "texanim: 1\nbase: fbm\nshapes: [power, {scale: {factor: 2}}]  # two\n";
    struct ye_result r;
    char err[256], *want;
    (void)state;
    want = replaced("  - noise:\ncolor", "  - noise:\n  - marble\ncolor");
    check_edit(ye_add_effect(commented, strlen(commented), "base", "marble", &r, err, sizeof(err)),
               &r, want, 0, err);
    free(want);
    want = replaced("  - noise:\n      scale: 2   # trailing scale\n      # own line\n"
                    "      weight: 0.5\n", "");
    check_edit(ye_remove_effect(commented, strlen(commented), "base", 2, &r, err, sizeof(err)), &r,
               want, 2, err);
    free(want);
    want = replaced("  - fbm: {octaves: 3, gain: 0.5}  # after fbm\n", "");
    check_edit(ye_remove_effect(commented, strlen(commented), "base", 1, &r, err, sizeof(err)), &r,
               want, 1, err);
    free(want);
    want = replaced("palette: {colors: [[0, 0, 0], [1, 1, 1]]}", "[]");
    check_edit(ye_remove_effect(commented, strlen(commented), "color", 1, &r, err, sizeof(err)),
               &r, want, 0, err);
    free(want);
    want = replaced("palette: {colors: [[0, 0, 0], [1, 1, 1]]}", "hermite");
    check_edit(ye_add_effect(commented, strlen(commented), "color", "hermite", &r, err,
                             sizeof(err)), &r, want, 0, err);
    free(want);
    want = replaced("# the end\n", "# the end\nmotions:\n  - linear\n");
    check_edit(ye_add_effect(commented, strlen(commented), "motions", "linear", &r, err,
                             sizeof(err)), &r, want, 0, err);
    free(want);
    check_edit(ye_add_effect(flow, strlen(flow), "shapes", "{remap: {}}", &r, err, sizeof(err)),
               &r, "texanim: 1\nbase: fbm\nshapes: [power, {scale: {factor: 2}}, {remap: {}}]  # two\n", 0,
               err);
    check_edit(ye_remove_effect(flow, strlen(flow), "shapes", 1, &r, err, sizeof(err)), &r,
               "texanim: 1\nbase: fbm\nshapes: [{scale: {factor: 2}}]  # two\n", 0, err);
    check_edit(ye_remove_effect(flow, strlen(flow), "shapes", 2, &r, err, sizeof(err)), &r,
               "texanim: 1\nbase: fbm\nshapes: [power]  # two\n", 0, err);
    assert_int_equal(ye_remove_effect(flow, strlen(flow), "shapes", 3, &r, err, sizeof(err)), -1);
}

/* POST /api/add and /api/remove; the effects as written, in the answer. */
static void test_add_remove(void **state)
{
    struct fx *f = *state;
    struct pv_query q[2] = { { "section", "shapes" }, { "index", "1" } };
    struct pv_request rq;
    struct pv_response r;
    rq = req("POST", "/api/add", "{power: {exponent: 2}}");
    rq.query = q;
    rq.nquery = 1;
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "\"section\":\"shapes\",\"index\":1,\"effect\":\"power\","
                   "\"params\":{\"exponent\":2}");
    assert_has(&r, "\"section\":\"base\",\"index\":1,\"effect\":\"fbm\","
                   "\"params\":{\"octaves\":3,\"gain\":0.5}");
    assert_has(&r, "shapes:\\n  - {power: {exponent: 2}}\\n");
    pv_response_free(&r);
    /* an unknown effect: the loader's message */
    rq = req("POST", "/api/add", "powr");
    rq.query = q;
    rq.nquery = 1;
    assert_int_equal(call(f->s, &rq, &r), 422);
    assert_has(&r, "did you mean 'power'?");
    pv_response_free(&r);
    rq = req("POST", "/api/remove", NULL);
    rq.query = q;
    rq.nquery = 2;
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "shapes:\\n  []\\n");
    pv_response_free(&r);
    rq = req("POST", "/api/remove", NULL);
    rq.query = q;
    rq.nquery = 2;
    assert_int_equal(call(f->s, &rq, &r), 400);
    pv_response_free(&r);
    q[0].value = "secret";
    rq = req("POST", "/api/add", "fbm");
    rq.query = q;
    rq.nquery = 1;
    assert_int_equal(call(f->s, &rq, &r), 400);
    pv_response_free(&r);
}

/* A stand-in for texanim render: records the arguments, and writes the
 * files render would (the frames of --range, the GIF, the sheet). */
struct fake_render {
    char args[1024];
    int fail;
};

static int fake_spawn(void *ctx, char *const argv[], const char *log, char *err, size_t errsize)
{
    struct fake_render *fr = ctx;
    const char *out = NULL, *gif = NULL, *sheet = NULL, *range = NULL;
    size_t i;
    int a, b, k;
    (void)err;
    (void)errsize;
    fr->args[0] = 0;
    for (i = 0; argv[i]; i++) {
        strncat(fr->args, argv[i], sizeof(fr->args) - strlen(fr->args) - 2);
        strcat(fr->args, " ");
        if (argv[i + 1] && !strcmp(argv[i], "-o"))
            out = argv[i + 1];
        if (argv[i + 1] && !strcmp(argv[i], "--gif"))
            gif = argv[i + 1];
        if (argv[i + 1] && !strcmp(argv[i], "--sheet"))
            sheet = argv[i + 1];
        if (argv[i + 1] && !strcmp(argv[i], "--range"))
            range = argv[i + 1];
    }
    assert_non_null(out);
    assert_non_null(range);
    assert_int_equal(sscanf(range, "%d:%d", &a, &b), 2);
    assert_non_null(strstr(out, "%04d"));
    for (k = a; k <= b; k++) {
        char path[512];
        const char *at = strstr(out, "%04d");
        snprintf(path, sizeof(path), "%.*s%04d%s", (int)(at - out), out, k, at + 4);
        write_text(path, "PNG frame");
    }
    write_text(gif, "GIF89a");
    write_text(sheet, "PNG sheet");
    write_text(log, fr->fail ? "render: out of disk\n" : "");
    return 0;
}

/* POST /api/render: texanim render into the private folder, progress, the
 * files by number; a second render while one runs is refused. */
static void test_render(void **state)
{
    struct fx *f = *state;
    struct fake_render fr;
    struct pv_config c;
    struct pv_query q[1] = { { "range", "2:4" } };
    struct pv_request rq;
    struct pv_response r;
    char err[512], ev[4096];
    memset(&fr, 0, sizeof(fr));
    memset(&c, 0, sizeof(c));
    c.token = TOKEN;
    c.port = PORT;
    c.text = good_scene;
    c.len = strlen(good_scene);
    c.name = "my scene";
    c.workdir = f->dir;
    c.spawn = fake_spawn;
    c.spawn_ctx = &fr;
    pv_destroy(&f->s);
    assert_int_equal(pv_create(&f->s, &c, err, sizeof(err)), 0);
    rq = req("POST", "/api/render", NULL);
    rq.query = q;
    rq.nquery = 1;
    assert_int_equal(call(f->s, &rq, &r), 202);
    assert_has(&r, "\"state\":\"running\",\"first\":2,\"last\":4,\"done\":0,\"total\":3");
    pv_response_free(&r);
    assert_non_null(strstr(fr.args, "render "));
    assert_non_null(strstr(fr.args, "--range 2:4 "));
    assert_non_null(strstr(fr.args, "/my_scene-%04d.png"));
    assert_int_equal(call(f->s, &rq, &r), 409);
    pv_response_free(&r);
    pv_render_poll(f->s);
    assert_int_equal(pv_render_event_text(f->s, ev, sizeof(ev)), 0);
    assert_non_null(strstr(ev, "event: render\ndata: {\"state\":\"running\""));
    assert_non_null(strstr(ev, "\"done\":3"));
    pv_render_finished(f->s, 0);
    rq = req("GET", "/api/render", NULL);
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "\"files\":[\"my_scene-0002.png\",\"my_scene-0003.png\",\"my_scene-0004.png\","
                   "\"my_scene.gif\",\"my_scene-sheet.png\"]");
    pv_response_free(&r);
    {
        struct pv_query d[1] = { { "id", "3" } };
        rq = req("GET", "/api/download", NULL);
        rq.query = d;
        rq.nquery = 1;
        assert_int_equal(call(f->s, &rq, &r), 200);
        assert_string_equal(r.type, "image/gif");
        assert_string_equal(r.filename, "my_scene.gif");
        assert_int_equal(r.len, 6);
        pv_response_free(&r);
        d[0].value = "5";
        assert_int_equal(call(f->s, &rq, &r), 404);
        pv_response_free(&r);
        d[0].value = "../scene.yaml";
        assert_int_equal(call(f->s, &rq, &r), 404);
        pv_response_free(&r);
    }
    /* a bad range; a failed render says why */
    q[0].value = "3:99";
    rq = req("POST", "/api/render", NULL);
    rq.query = q;
    rq.nquery = 1;
    assert_int_equal(call(f->s, &rq, &r), 400);
    pv_response_free(&r);
    fr.fail = 1;
    q[0].value = "0:0";
    assert_int_equal(call(f->s, &rq, &r), 202);
    pv_response_free(&r);
    pv_render_finished(f->s, 1 << 8);
    rq = req("GET", "/api/render", NULL);
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "\"state\":\"failed\"");
    assert_has(&r, "\"message\":\"render: out of disk\"");
    pv_response_free(&r);
    /* the folder holds only what the server made */
    {
        char path[256];
        int k;
        for (k = 0; k < 8; k++) {
            snprintf(path, sizeof(path), "%s/my_scene-%04d.png", f->dir, k);
            unlink(path);
        }
        snprintf(path, sizeof(path), "%s/my_scene.gif", f->dir);
        unlink(path);
        snprintf(path, sizeof(path), "%s/my_scene-sheet.png", f->dir);
        unlink(path);
        snprintf(path, sizeof(path), "%s/render.log", f->dir);
        assert_int_equal(unlink(path), 0);
        /* scene.yaml, the render's scene, is the fixture's file: teardown */
    }
}

/* The IR dump of a scene text. */
static char *ir_of(const char *text)
{
    ta_scene *sc = NULL;
    ta_prog *p = NULL;
    struct ta_error e;
    struct ta_emit_params ep;
    struct ta_text t = { NULL, 0 };
    char *out;
    assert_int_equal(ta_scene_load_string(&sc, text, strlen(text), "t", NULL, &e), 0);
    assert_int_equal(ta_prog_create(&p, sc, NULL, &e), 0);
    ta_emit_params_default(&ep);
    ep.backend = "ir";
    assert_int_equal(ta_emit(p, &ep, &t, &e), 0);
    out = strdup(t.data);
    ta_text_free(&t);
    ta_prog_destroy(&p);
    ta_scene_destroy(&sc);
    return out;
}

/* POST /api/edit: the server's scene changes in place; a bad value is the
 * field's error and changes nothing; save writes the edited text, whose
 * program is the one of the scene with the new values. */
static void test_edit_save(void **state)
{
    struct fx *f = *state;
    struct pv_query q[3] = { { "section", "base" }, { "index", "1" }, { "key", "gain" } };
    struct pv_request rq;
    struct pv_response r;
    char *t, *want, *ir_saved, *ir_want;
    pv_destroy(&f->s);
    write_text(f->file, commented);
    f->s = make_server(commented, f->file, f->file);
    rq = req("POST", "/api/edit", "0.75");
    rq.query = q;
    rq.nquery = 3;
    assert_int_equal(call(f->s, &rq, &r), 200);
    assert_has(&r, "\"ok\":true");
    assert_has(&r, "\"dirty\":true");
    assert_has(&r, "\"dropped_comments\":0");
    assert_has(&r, "\"changed\":{\"line\":9,\"col\":29,\"end_line\":9,\"end_col\":33}");
    assert_has(&r, "gain: 0.75}  # after fbm");
    pv_response_free(&r);
    /* the palette, a key added in a block mapping */
    q[0].value = "color";
    q[2].value = "colors";
    rq = req("POST", "/api/edit", "[[0, 0, 0.5], [1, 0.5, 0], [1, 1, 1]]");
    rq.query = q;
    rq.nquery = 3;
    assert_int_equal(call(f->s, &rq, &r), 200);
    pv_response_free(&r);
    q[0].value = "base";
    q[1].value = "2";
    q[2].value = "evolve";
    rq = req("POST", "/api/edit", "1.5");
    rq.query = q;
    rq.nquery = 3;
    assert_int_equal(call(f->s, &rq, &r), 200);
    pv_response_free(&r);
    /* a value out of range: the loader's message, at the field; no change */
    q[2].value = "scale";
    rq = req("POST", "/api/edit", "-3");
    rq.query = q;
    rq.nquery = 3;
    assert_int_equal(call(f->s, &rq, &r), 422);
    assert_has(&r, "\"ok\":false");
    assert_has(&r, "\"line\":11");
    assert_has(&r, "\"field\":true");
    pv_response_free(&r);
    /* no such parameter: the loader's suggestion */
    q[2].value = "scal";
    rq = req("POST", "/api/edit", "3");
    rq.query = q;
    rq.nquery = 3;
    assert_int_equal(call(f->s, &rq, &r), 422);
    assert_has(&r, "did you mean 'scale'?");
    pv_response_free(&r);
    /* save: the text with the three values changed, comments and all */
    rq = req("POST", "/api/save", NULL);
    assert_int_equal(call(f->s, &rq, &r), 200);
    pv_response_free(&r);
    t = slurp(f->file);
    want = replaced("gain: 0.5}", "gain: 0.75}");
    {
        char *w2 = strstr(want, "[[0, 0, 0], [1, 1, 1]]"), *w3;
        size_t n = strlen(want) + 64;
        w3 = malloc(n);
        assert_non_null(w2);
        snprintf(w3, n, "%.*s[[0, 0, 0.5], [1, 0.5, 0], [1, 1, 1]]%s", (int)(w2 - want), want,
                 w2 + strlen("[[0, 0, 0], [1, 1, 1]]"));
        free(want);
        want = w3;
        w2 = strstr(want, "weight: 0.5\n");
        w3 = malloc(n);
        snprintf(w3, n, "%.*sweight: 0.5\n      evolve: 1.5\n%s", (int)(w2 - want), want,
                 w2 + strlen("weight: 0.5\n"));
        free(want);
        want = w3;
    }
    assert_string_equal(t, want);
    /* its program is the one of the scene with the values set by the API */
    ir_saved = ir_of(t);
    {
        ta_scene *sc = NULL;
        ta_prog *p = NULL;
        struct ta_error e;
        struct ta_emit_params ep;
        struct ta_text tx = { NULL, 0 };
        static const double pal[3][3] = { { 0, 0, 0.5 }, { 1, 0.5, 0 }, { 1, 1, 1 } };
        assert_int_equal(ta_scene_load_string(&sc, commented, strlen(commented), "t", NULL, &e), 0);
        ta_effect *fbm = ta_scene_get(sc, TA_EFFECT_BASE, 0);
        ta_effect *noise = ta_scene_get(sc, TA_EFFECT_BASE, 1);
        ta_effect *palette = ta_scene_get(sc, TA_EFFECT_COLOR, 0);
        assert_int_equal(ta_effect_set_float(fbm, "gain", 0.75, &e), 0);
        assert_int_equal(ta_effect_set_float(noise, "evolve", 1.5, &e), 0);
        assert_int_equal(ta_effect_set_colors(palette, "colors", 3, pal, &e), 0);
        assert_int_equal(ta_prog_create(&p, sc, NULL, &e), 0);
        ta_emit_params_default(&ep);
        ep.backend = "ir";
        assert_int_equal(ta_emit(p, &ep, &tx, &e), 0);
        ir_want = strdup(tx.data);
        ta_text_free(&tx);
        ta_prog_destroy(&p);
        ta_scene_destroy(&sc);
    }
    assert_string_equal(ir_saved, ir_want);
    free(ir_saved);
    free(ir_want);
    free(want);
    free(t);
}
static void test_create_errors(void **state)
{
    struct pv_config c;
    pv_server *s = NULL;
    char err[512];
    (void)state;
    memset(&c, 0, sizeof(c));
    c.token = TOKEN;
    c.port = PORT;
    c.text = "texanim: 1\nframes: 0\n";
    c.len = strlen(c.text);
    c.name = "bad";
    assert_int_equal(pv_create(&s, &c, err, sizeof(err)), -1);
    assert_null(s);
    assert_non_null(strstr(err, "preset:bad:2:"));
    c.text = good_scene;
    c.len = strlen(good_scene);
    c.token = "short";
    assert_int_equal(pv_create(&s, &c, err, sizeof(err)), -1);
    c.token = "0123456789ABCDEF0123456789abcdef"; /* upper case */
    assert_int_equal(pv_create(&s, &c, err, sizeof(err)), -1);
    c.token = TOKEN;
    c.port = 0;
    assert_int_equal(pv_create(&s, &c, err, sizeof(err)), -1);
    pv_destroy(&s);
}

/* ------------------------------------------------------------------ */
/* The JSON writer */

static char *finish(struct json *j)
{
    size_t n = 0;
    char *t = json_finish(j, &n);
    assert_non_null(t);
    assert_int_equal(n, strlen(t));
    return t;
}

static void test_json(void **state)
{
    struct json j;
    char *t;
    (void)state;
    json_init(&j);
    json_object(&j);
    json_kstr(&j, "s", "a\"b\\c\n\t\x01\x7f/");
    json_knum(&j, "x", 0.1);
    json_knum(&j, "y", 1.0 / 3.0);
    json_knum(&j, "z", -2.5e-300);
    json_knum(&j, "big", 1e21);
    json_knum(&j, "neg0", -0.0);
    json_knum(&j, "nan", NAN);
    json_knum(&j, "inf", INFINITY);
    json_kint(&j, "i", -42);
    json_kbool(&j, "t", 1);
    json_key(&j, "a");
    json_array(&j);
    json_int(&j, 1);
    json_null(&j);
    json_array(&j);
    json_end(&j);
    json_object(&j);
    json_end(&j);
    json_end(&j);
    json_end(&j);
    t = finish(&j);
    assert_string_equal(t, "{\"s\":\"a\\\"b\\\\c\\n\\t\\u0001\\u007f/\",\"x\":0.1,"
                           "\"y\":0.3333333333333333,\"z\":-2.5e-300,\"big\":1e+21,\"neg0\":0,"
                           "\"nan\":null,\"inf\":null,\"i\":-42,\"t\":true,\"a\":[1,null,[],{}]}");
    free(t);
    /* UTF-8 kept, invalid bytes replaced */
    json_init(&j);
    json_str(&j, "\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80 \xff \xc0\xaf \xed\xa0\x80 \xe2\x82");
    t = finish(&j);
    assert_string_equal(t, "\"\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80 \xef\xbf\xbd \xef\xbf\xbd"
                           "\xef\xbf\xbd \xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd \xef\xbf\xbd\xef\xbf\xbd\"");
    free(t);
    /* a NUL inside a counted string */
    json_init(&j);
    json_strn(&j, "a\0b", 3);
    t = finish(&j);
    assert_string_equal(t, "\"a\\u0000b\"");
    free(t);
    /* misuse is sticky: a value without a key, an unclosed container,
     * two top-level values, a close too many */
    json_init(&j);
    json_object(&j);
    json_int(&j, 1);
    json_end(&j);
    assert_null(json_finish(&j, NULL));
    json_init(&j);
    json_array(&j);
    assert_null(json_finish(&j, NULL));
    json_init(&j);
    json_int(&j, 1);
    json_int(&j, 2);
    assert_null(json_finish(&j, NULL));
    json_init(&j);
    json_array(&j);
    json_end(&j);
    json_end(&j);
    assert_null(json_finish(&j, NULL));
    json_init(&j);
    json_key(&j, "k");
    assert_null(json_finish(&j, NULL));
}

/* Numbers do not follow the locale: a comma-decimal locale prints '.' */
static void test_json_locale(void **state)
{
    struct json j;
    char *t;
    (void)state;
    assert_non_null(setlocale(LC_NUMERIC, "de_DE.UTF-8"));
    json_init(&j);
    json_array(&j);
    json_num(&j, 0.1);
    json_num(&j, 1.5e-7);
    json_num(&j, 1.0 / 3.0);
    json_end(&j);
    t = json_finish(&j, NULL);
    setlocale(LC_NUMERIC, "C");
    assert_non_null(t);
    assert_string_equal(t, "[0.1,1.5e-07,0.3333333333333333]");
    free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_token, setup_preset, teardown),
        cmocka_unit_test_setup_teardown(test_host, setup_preset, teardown),
        cmocka_unit_test_setup_teardown(test_origin, setup_preset, teardown),
        cmocka_unit_test_setup_teardown(test_body_limit, setup_preset, teardown),
        cmocka_unit_test_setup_teardown(test_routes, setup_preset, teardown),
        cmocka_unit_test_setup_teardown(test_page, setup_preset, teardown),
        cmocka_unit_test_setup_teardown(test_bad_yaml, setup_preset, teardown),
        cmocka_unit_test_setup_teardown(test_good_scene, setup_preset, teardown),
        cmocka_unit_test_setup_teardown(test_presets, setup_preset, teardown),
        cmocka_unit_test_setup_teardown(test_bound_not_exposed, setup_preset, teardown),
        cmocka_unit_test_setup_teardown(test_registry, setup_preset, teardown),
        cmocka_unit_test_setup_teardown(test_export, setup_preset, teardown),
        cmocka_unit_test(test_export_names),
        cmocka_unit_test_setup_teardown(test_save_readonly, setup_preset, teardown),
        cmocka_unit_test_setup_teardown(test_save, setup_file, teardown),
        cmocka_unit_test_setup_teardown(test_edit_save, setup_file, teardown),
        cmocka_unit_test(test_yedit),
        cmocka_unit_test(test_yedit_effects),
        cmocka_unit_test_setup_teardown(test_render, setup_file, teardown),
        cmocka_unit_test_setup_teardown(test_add_remove, setup_file, teardown),
        cmocka_unit_test(test_create_errors),
        cmocka_unit_test(test_json),
    };
    const struct CMUnitTest locale_tests[] = {
        cmocka_unit_test(test_json_locale),
    };
    int failed = cmocka_run_group_tests(tests, NULL, NULL), need;
    /* the comma-decimal locale: skipped (77) without it, unless required */
    need = test_require("locale", test_have_locale("de_DE.UTF-8"));
    if (need)
        return failed ? 1 : need;
    failed |= cmocka_run_group_tests(locale_tests, NULL, NULL);
    return failed ? 1 : 0;
}
