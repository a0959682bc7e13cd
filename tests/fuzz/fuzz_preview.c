/*
 * fuzz_preview.c: a fuzz target over texanim preview's request handler
 * (tools/preview/preview.h), without sockets.
 *
 *   bytes -> a pv_server on a private folder (a preset's text as its scene
 *   file, saved there or read-only, rendering or not, a name from a table
 *   or raw bytes) -> up to FUZZ_OPS steps: a request to pv_handle (method,
 *   a path from the real routes or raw bytes, query pairs, the Host,
 *   Origin and token headers, right or wrong, a body), a render's progress
 *   or end, a change of the scene file on disk.
 *
 * No process is started: the server's spawn hook (struct pv_config) is a
 * stand-in that checks the arguments and writes what texanim render would
 * (a few frames, the GIF, the sheet, the log) or fails, as the input says.
 *
 * Contracts checked (abort when broken):
 *   - every response has a status in 100..599, a type, and a body of its
 *     length, NUL-terminated; a JSON body has no NUL and is valid JSON
 *     (UTF-8 strings included); an error (4xx, 5xx) is {"error": text} or,
 *     for a scene the loader refuses, an object with "ok": false; the
 *     event stream only for an allowed GET /api/events; a download's file
 *     name is a plain name;
 *   - access: a request without the right Host, token (and Origin for a
 *     POST) is 403, one too large 413, one without method or path 400,
 *     exactly as pv_check() says; nothing else is 403 or 413; an unknown
 *     path is 404;
 *   - files: the render's arguments name files in its folder only; after
 *     every step the private folder holds only the scene file, the save
 *     file and the render's files (no temporary file is left), and none
 *     of those names appears in the current directory or at / (a path
 *     that lost its folder);
 *   - the event texts fit the buffer they are given, or are refused.
 *
 * Built like fuzz_scene (tests/meson.build): a libFuzzer target with
 * clang, and with tests/fuzz/replay.c over tests/fuzz/corpus-preview/.
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif
#include <dirent.h>
#include <limits.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define FUZZ_NAME "fuzz_preview"
#include "fuzz_input.h"

#include <texanim/texanim.h>

#include "preview.h"

#define FUZZ_OPS 8
#define FUZZ_QUERY 4
/* frames the stand-in render writes at most (the rest are missing, as
 * after a crash) */
#define FUZZ_FRAMES 3
#define PORT 8321

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const char token[] = "0123456789abcdef0123456789abcdef";
static const char wrong_token[] = "0123456789abcdef0123456789abcdee";

/* The routes of server.c, as a client may call them (a new route belongs
 * here too: unknown paths must be 404). */
static const char *const routes[] = {
    "/", "/index.html", "/app.js", "/style.css", "/api/scene", "/api/edit", "/api/add",
    "/api/remove", "/api/render", "/api/download", "/api/registry", "/api/export",
    "/api/save", "/api/reload", "/api/events",
};
/* Paths that are not routes but look like them */
static const char *const near_paths[] = {
    "/api/scene/", "//", "/api/../api/scene", "/API/scene", "/api/scene?token=x", "",
    "/../scene.yaml", "/index.htm", "/api/download/0", "/favicon.ico",
};
static const char *const methods[] = { "GET", "POST", "PUT", "HEAD", "DELETE", "get", "" };
static const char *const keys[] = { "token", "section", "index", "key", "range", "id", "backend" };
static const char *const values[] = {
    "", "1", "0", "2", "-1", "1000", "1001", "99999999999999999999", "base", "motions",
    "shapes", "color", "gain", "octaves", "colors", "1:2", "0:0", "0:15", "3:1", "0:5000",
    "pov", "glsl", "rsl", "osl", "ir", "nope", "1x", " 1", token,
};
static const char *const bodies[] = {
    "0.5", "[1, 2, 3]", "fbm", "{fbm: {gain: 0.3}}", "\"x\"", "1e999", "{marble: {}}",
    "helix", "[[0,0,0],[1,1,1]]", "- a\n- b", "&a 1", "*a", "{", "scale: {factor: 2}",
};
static const char *const names[] = {
    "scene", "my scene", "../../etc/passwd", "a/b", "", ".", "-x", "%s%n", "\"><script>",
    "0123456789012345678901234567890123456789012345678901234567890123456789",
};

#define NELEM(a) (sizeof(a) / sizeof((a)[0]))

static const char *pick(struct fz_in *in, const char *const *tab, size_t n, char *raw,
                        size_t rawsize, size_t rawmax)
{
    unsigned s = fz_u8(in);
    if (s == 0xff)
        return NULL;
    if (s >= 0xe0)
        return fz_str(in, raw, rawsize, rawmax);
    return tab[s % n];
}

/* ------------------------------------------------------------------ */
/* JSON: what a browser's JSON.parse takes (RFC 8259, UTF-8 strings) */

struct jv {
    const unsigned char *p, *end;
    int depth;
};

static void jv_ws(struct jv *v)
{
    while (v->p < v->end && (*v->p == ' ' || *v->p == '\t' || *v->p == '\n' || *v->p == '\r'))
        v->p++;
}

static int jv_lit(struct jv *v, const char *w)
{
    size_t n = strlen(w);
    if ((size_t)(v->end - v->p) < n || memcmp(v->p, w, n))
        return 0;
    v->p += n;
    return 1;
}

static int jv_digits(struct jv *v)
{
    const unsigned char *s = v->p;
    while (v->p < v->end && *v->p >= '0' && *v->p <= '9')
        v->p++;
    return v->p > s;
}

static int jv_number(struct jv *v)
{
    if (v->p < v->end && *v->p == '-')
        v->p++;
    if (v->p < v->end && *v->p == '0')
        v->p++;
    else if (!(v->p < v->end && *v->p >= '1' && *v->p <= '9') || !jv_digits(v))
        return 0;
    if (v->p < v->end && *v->p == '.') {
        v->p++;
        if (!jv_digits(v))
            return 0;
    }
    if (v->p < v->end && (*v->p == 'e' || *v->p == 'E')) {
        v->p++;
        if (v->p < v->end && (*v->p == '+' || *v->p == '-'))
            v->p++;
        if (!jv_digits(v))
            return 0;
    }
    return 1;
}

/* One UTF-8 sequence (no overlong form, surrogate or code past U+10FFFF). */
static int jv_utf8(struct jv *v)
{
    unsigned c = *v->p, cp, n, k;
    if (c >= 0xc2 && c <= 0xdf)
        n = 2, cp = c & 0x1f;
    else if (c >= 0xe0 && c <= 0xef)
        n = 3, cp = c & 0x0f;
    else if (c >= 0xf0 && c <= 0xf4)
        n = 4, cp = c & 0x07;
    else
        return 0;
    if ((size_t)(v->end - v->p) < n)
        return 0;
    for (k = 1; k < n; k++) {
        if ((v->p[k] & 0xc0) != 0x80)
            return 0;
        cp = cp << 6 | (v->p[k] & 0x3fu);
    }
    if ((n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000) || cp > 0x10ffff ||
        (cp >= 0xd800 && cp <= 0xdfff))
        return 0;
    v->p += n;
    return 1;
}

static int jv_string(struct jv *v)
{
    if (v->p >= v->end || *v->p != '"')
        return 0;
    v->p++;
    while (v->p < v->end && *v->p != '"') {
        unsigned c = *v->p;
        if (c < 0x20)
            return 0;
        if (c == '\\') {
            v->p++;
            if (v->p >= v->end)
                return 0;
            if (*v->p == 'u') {
                int k;
                for (k = 1; k <= 4; k++)
                    if (v->p + k >= v->end || !strchr("0123456789abcdefABCDEF", v->p[k]) ||
                        !v->p[k])
                        return 0;
                v->p += 5;
            } else if (strchr("\"\\/bfnrt", *v->p) && *v->p) {
                v->p++;
            } else {
                return 0;
            }
        } else if (c < 0x80) {
            v->p++;
        } else if (!jv_utf8(v)) {
            return 0;
        }
    }
    if (v->p >= v->end)
        return 0;
    v->p++;
    return 1;
}

static int jv_value(struct jv *v)
{
    int ok = 1;
    jv_ws(v);
    if (v->p >= v->end)
        return 0;
    if (*v->p == '{' || *v->p == '[') {
        unsigned char close = *v->p == '{' ? '}' : ']';
        int obj = *v->p == '{';
        if (++v->depth > 64)
            return 0;
        v->p++;
        jv_ws(v);
        if (v->p < v->end && *v->p == close) {
            v->p++;
            v->depth--;
            return 1;
        }
        for (;;) {
            if (obj) {
                jv_ws(v);
                if (!jv_string(v))
                    return 0;
                jv_ws(v);
                if (v->p >= v->end || *v->p != ':')
                    return 0;
                v->p++;
            }
            if (!jv_value(v))
                return 0;
            jv_ws(v);
            if (v->p < v->end && *v->p == ',') {
                v->p++;
                continue;
            }
            if (v->p < v->end && *v->p == close) {
                v->p++;
                v->depth--;
                return 1;
            }
            return 0;
        }
    }
    if (*v->p == '"')
        ok = jv_string(v);
    else if (*v->p == 't')
        ok = jv_lit(v, "true");
    else if (*v->p == 'f')
        ok = jv_lit(v, "false");
    else if (*v->p == 'n')
        ok = jv_lit(v, "null");
    else
        ok = jv_number(v);
    return ok;
}

static int json_valid(const char *s, size_t n)
{
    struct jv v;
    v.p = (const unsigned char *)s;
    v.end = v.p + n;
    v.depth = 0;
    if (!jv_value(&v))
        return 0;
    jv_ws(&v);
    return v.p == v.end;
}

/* ------------------------------------------------------------------ */
/* The private folder */

static char root[PATH_MAX], scene_path[PATH_MAX + 16], save_path[PATH_MAX + 16],
    work[PATH_MAX + 16];

static void remove_in(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char p[PATH_MAX + 300];
    if (!d)
        return;
    while ((e = readdir(d)) != NULL) {
        struct stat sb;
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        snprintf(p, sizeof(p), "%s/%s", dir, e->d_name);
        if (lstat(p, &sb) == 0 && S_ISDIR(sb.st_mode)) {
            remove_in(p);
            rmdir(p);
        } else {
            unlink(p);
        }
    }
    closedir(d);
}

static void remove_root(void)
{
    if (root[0]) {
        remove_in(root);
        rmdir(root);
    }
}

static void write_file(const char *path, const char *text, size_t len)
{
    FILE *f = fopen(path, "wb");
    CHECK(f != NULL);
    CHECK(fwrite(text, 1, len, f) == len);
    CHECK(fclose(f) == 0);
}

/* Names the server writes, which must never appear through a path that
 * lost its folder (relative, or at the root of the file system). */
static const char *const stray[] = {
    "scene.yaml", "render.log", "saved.yaml", "/scene.yaml", "/render.log", "/saved.yaml",
};
static unsigned stray_before;

static unsigned stray_now(void)
{
    struct stat sb;
    unsigned k, m = 0;
    for (k = 0; k < NELEM(stray); k++)
        if (lstat(stray[k], &sb) == 0)
            m |= 1u << k;
    return m;
}

static void setup(void)
{
    const char *tmp = getenv("TMPDIR");
    if (root[0])
        return;
    snprintf(root, sizeof(root), "%s/fuzz_preview.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    CHECK(mkdtemp(root) != NULL);
    atexit(remove_root);
    snprintf(scene_path, sizeof(scene_path), "%s/scene.yaml", root);
    snprintf(save_path, sizeof(save_path), "%s/saved.yaml", root);
    snprintf(work, sizeof(work), "%s/render", root);
    stray_before = stray_now();
}

/* A render's file name: [A-Za-z0-9_-]+ then -NNNN.png, .gif or -sheet.png. */
static int render_file(const char *n)
{
    static const char stem_chars[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-";
    size_t len = strlen(n), k;
    if (len > 4 && !strcmp(n + len - 4, ".gif"))
        k = len - 4;
    else if (len > 10 && !strcmp(n + len - 10, "-sheet.png"))
        k = len - 10;
    else if (len > 9 && n[len - 9] == '-' && strspn(n + len - 8, "0123456789") == 4 &&
             !strcmp(n + len - 4, ".png"))
        k = len - 9;
    else
        return 0;
    return strspn(n, stem_chars) >= k;
}

static void check_files(void)
{
    DIR *d;
    struct dirent *e;
    CHECK((d = opendir(root)) != NULL);
    while ((e = readdir(d)) != NULL) {
        const char *n = e->d_name;
        if (strcmp(n, ".") && strcmp(n, "..") && strcmp(n, "scene.yaml") &&
            strcmp(n, "saved.yaml") && strcmp(n, "render")) {
            fprintf(stderr, "fuzz_preview: unexpected file %s/%s\n", root, n);
            CHECK(!"a file the server should not have written");
        }
    }
    closedir(d);
    if ((d = opendir(work)) != NULL) {
        while ((e = readdir(d)) != NULL) {
            const char *n = e->d_name;
            if (strcmp(n, ".") && strcmp(n, "..") && strcmp(n, "scene.yaml") &&
                strcmp(n, "render.log") && !render_file(n)) {
                fprintf(stderr, "fuzz_preview: unexpected file %s/%s\n", work, n);
                CHECK(!"a file the server should not have written");
            }
        }
        closedir(d);
    }
    CHECK(stray_now() == stray_before);
}

/* ------------------------------------------------------------------ */
/* The stand-in for texanim render */

struct spawner {
    unsigned mode;  /* 0: writes its files, 1: fails to start, 2: writes nothing */
    int calls;
};

static int in_work(const char *path)
{
    size_t n = strlen(work);
    return !strncmp(path, work, n) && path[n] == '/' && !strstr(path + n, "/..") &&
           !strchr(path + n + 1, '/');
}

static int fake_spawn(void *ctx, char *const argv[], const char *log, char *err, size_t errsize)
{
    struct spawner *sp = ctx;
    const char *out = NULL, *gif = NULL, *sheet = NULL, *range = NULL;
    size_t i;
    int a, b, k;
    sp->calls++;
    CHECK(argv[0] != NULL && log != NULL && in_work(log));
    for (i = 1; argv[i]; i++) {
        if (strchr(argv[i], '/'))
            CHECK(in_work(argv[i]));
        if (argv[i + 1] && !strcmp(argv[i], "-o"))
            out = argv[i + 1];
        if (argv[i + 1] && !strcmp(argv[i], "--gif"))
            gif = argv[i + 1];
        if (argv[i + 1] && !strcmp(argv[i], "--sheet"))
            sheet = argv[i + 1];
        if (argv[i + 1] && !strcmp(argv[i], "--range"))
            range = argv[i + 1];
    }
    CHECK(out && gif && sheet && range);
    CHECK(sscanf(range, "%d:%d", &a, &b) == 2 && a >= 0 && a <= b);
    CHECK(strstr(out, "%04d") != NULL);
    if (sp->mode == 1) {
        snprintf(err, errsize, "cannot start texanim render");
        return -1;
    }
    if (sp->mode == 0) {
        for (k = a; k <= b && k < a + FUZZ_FRAMES; k++) {
            char path[PATH_MAX + 64];
            const char *at = strstr(out, "%04d");
            snprintf(path, sizeof(path), "%.*s%04d%s", (int)(at - out), out, k, at + 4);
            write_file(path, "PNG frame", 9);
        }
        write_file(gif, "GIF89a", 6);
        write_file(sheet, "PNG sheet", 9);
    }
    write_file(log, "render: a line\n", 15);
    return 0;
}

/* ------------------------------------------------------------------ */
/* Requests */

static int is_route(const char *path)
{
    size_t k;
    for (k = 0; k < NELEM(routes); k++)
        if (!strcmp(routes[k], path))
            return 1;
    return 0;
}

/* What pv_check decides, from preview.h: 0 (pass), or the status. */
static int access_status(const struct pv_request *rq, const char *ip, const char *name)
{
    const char *t = rq->token;
    size_t i;
    if (!rq->method || !rq->path)
        return 400;
    if (!rq->host || (strcmp(rq->host, ip) && strcmp(rq->host, name)))
        return 403;
    if (!t)
        for (i = 0; i < rq->nquery && !t; i++)
            if (rq->query[i].key && !strcmp(rq->query[i].key, "token"))
                t = rq->query[i].value ? rq->query[i].value : "";
    if (!t || strcmp(t, token))
        return 403;
    if (!strcmp(rq->method, "POST")) {
        char want[64];
        snprintf(want, sizeof(want), "http://%s", rq->host);
        if (!rq->origin || strcmp(rq->origin, want))
            return 403;
    }
    if (rq->len > PV_BODY_MAX)
        return 413;
    return 0;
}

static void check_response(const struct pv_request *rq, const struct pv_response *r, int access)
{
    CHECK(r->status >= 100 && r->status <= 599);
    CHECK(memchr(r->filename, 0, sizeof(r->filename)) != NULL);
    if (access)
        CHECK(r->status == access);
    else
        CHECK(r->status != 403 && r->status != 413);
    if (!access && !is_route(rq->path))
        CHECK(r->status == 404);
    if (r->kind == PV_EVENTS) {
        CHECK(!access && !strcmp(rq->path, "/api/events") && !strcmp(rq->method, "GET"));
        CHECK(r->status == 200 && r->body == NULL && r->len == 0);
        return;
    }
    CHECK(r->kind == PV_BODY);
    CHECK(r->type != NULL);
    CHECK(r->body != NULL);
    CHECK(r->body[r->len] == 0);
    if (r->filename[0])
        CHECK(!strchr(r->filename, '/') && strcmp(r->filename, ".") &&
              strcmp(r->filename, ".."));
    if (!strncmp(r->type, "application/json", 16)) {
        CHECK(strlen(r->body) == r->len);
        if (!json_valid(r->body, r->len)) {
            fprintf(stderr, "fuzz_preview: not JSON: %.300s\n", r->body);
            CHECK(!"a JSON body that is not JSON");
        }
        if (r->status >= 400)
            CHECK(!strncmp(r->body, "{\"error\":\"", 10) || !strncmp(r->body, "{\"ok\":false", 11));
    } else if (!strncmp(r->type, "text/", 5)) {
        CHECK(strlen(r->body) == r->len);
        CHECK(!strstr(r->body, "__TA_TOKEN__"));
    }
}

/* The text of an event into a buffer of the input's size. */
static void check_event(int r, const char *buf, size_t size, const char *kind)
{
    const char *data;
    if (r < 0)
        return;
    CHECK(r == 0);
    CHECK(memchr(buf, 0, size) != NULL);
    CHECK(!strncmp(buf, kind, strlen(kind)));
    data = strstr(buf, "data: ");
    CHECK(data != NULL);
    data += 6;
    CHECK(strlen(data) >= 2 && !strcmp(data + strlen(data) - 2, "\n\n"));
    CHECK(json_valid(data, strlen(data) - 2));
}

static char *big_body;

static void one_request(pv_server *s, struct fz_in *in, unsigned sel, const char *ip,
                        const char *name)
{
    char rawm[24], rawp[72], rawh[40], rawo[48], rawt[40], rawk[FUZZ_QUERY][24],
        rawv[FUZZ_QUERY][40], host[40], origin[48];
    struct pv_query q[FUZZ_QUERY];
    struct pv_request rq;
    struct pv_response r, rc;
    unsigned n, k, hs;
    int access, chk;
    size_t blen;

    memset(&rq, 0, sizeof(rq));
    rq.method = sel < 0xd0 ? methods[sel % NELEM(methods)] : sel < 0xe8 ? fz_str(in, rawm, sizeof(rawm), 16) : NULL;
    k = fz_u8(in);
    if (k < 0xc0)
        rq.path = routes[k % NELEM(routes)];
    else if (k < 0xe0)
        rq.path = near_paths[k % NELEM(near_paths)];
    else if (k < 0xfe)
        rq.path = fz_str(in, rawp, sizeof(rawp), 64);
    n = fz_u8(in) % (FUZZ_QUERY + 1);
    for (k = 0; k < n; k++) {
        q[k].key = pick(in, keys, NELEM(keys), rawk[k], sizeof(rawk[k]), 16);
        q[k].value = pick(in, values, NELEM(values), rawv[k], sizeof(rawv[k]), 32);
    }
    rq.query = q;
    rq.nquery = n;
    /* Host: ours (either form), absent, other, raw */
    hs = fz_u8(in);
    snprintf(host, sizeof(host), "%s", hs % 8 == 1 ? name : ip);
    rq.host = hs >= 0xf0 ? fz_str(in, rawh, sizeof(rawh), 32)
              : hs % 8 < 2 ? host
              : hs % 8 == 2 ? NULL
              : hs % 8 == 3 ? "127.0.0.1"
              : hs % 8 == 4 ? "evil.example:8321"
              : hs % 8 == 5 ? "127.0.0.1:8321 "
              : hs % 8 == 6 ? "LOCALHOST:8321" : "[::1]:8321";
    hs = fz_u8(in);
    snprintf(origin, sizeof(origin), "http://%s", rq.host ? rq.host : ip);
    rq.origin = hs >= 0xf0 ? fz_str(in, rawo, sizeof(rawo), 40)
                : hs % 4 == 0 ? origin
                : hs % 4 == 1 ? NULL
                : hs % 4 == 2 ? "null" : "http://evil.example";
    hs = fz_u8(in);
    rq.token = hs >= 0xf0 ? fz_str(in, rawt, sizeof(rawt), 34)
               : hs % 4 == 0 ? token
               : hs % 4 == 1 ? NULL
               : hs % 4 == 2 ? wrong_token : "";
    /* body: none, raw bytes, a table value, a preset, too large */
    hs = fz_u8(in);
    switch (hs % 6) {
    case 0:
        break;
    case 1:
    case 2: {
        const uint8_t *b = fz_rest(in, fz_u16(in) % 4096, &blen);
        rq.body = (const char *)b;
        rq.len = blen;
        break;
    }
    case 3:
        rq.body = bodies[fz_u8(in) % NELEM(bodies)];
        rq.len = strlen(rq.body);
        break;
    case 4:
        rq.body = ta_preset_text(ta_preset_name(fz_u8(in) % ta_preset_count()));
        rq.len = strlen(rq.body);
        break;
    default:
        if (!big_body) {
            big_body = calloc(PV_BODY_MAX + 2, 1);
            CHECK(big_body != NULL);
            memset(big_body, 'a', PV_BODY_MAX + 1);
        }
        rq.body = big_body;
        rq.len = PV_BODY_MAX + 1 - (fz_u8(in) & 1);
        break;
    }

    access = access_status(&rq, ip, name);
    if (rq.method && rq.path) {
        chk = pv_check(s, &rq, rq.len, &rc);
        CHECK((chk == 0) == (access == 0));
        if (chk < 0) {
            CHECK(rc.status == access);
            pv_response_free(&rc);
        }
    }
    pv_handle(s, &rq, &r);
#ifdef FUZZ_TRACE
    /* what each input asks for (-DFUZZ_TRACE, for writing seeds) */
    fprintf(stderr, "%s %s (%zu query, host %s, origin %s, token %s, %zu bytes): %d %.100s\n",
            rq.method ? rq.method : "(null)", rq.path ? rq.path : "(null)", rq.nquery,
            rq.host ? rq.host : "(null)", rq.origin ? rq.origin : "(null)",
            rq.token ? rq.token : "(null)", rq.len, r.status, r.body ? r.body : "");
#endif
    check_response(&rq, &r, access);
    pv_response_free(&r);
    CHECK(r.body == NULL && r.len == 0);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    struct fz_in in = { data, size, 0 };
    struct pv_config c;
    struct spawner sp;
    pv_server *s = NULL;
    char err[512], rawname[80], ip[32], name[32], ev[512];
    const char *text;
    unsigned head, nops, k;
    int r;

    setup();
    /* a fresh folder: the scene file and an empty render folder */
    remove_in(root);
    CHECK(mkdir(work, 0700) == 0);
    head = fz_u8(&in);
    text = ta_preset_text(ta_preset_name(fz_u8(&in) % ta_preset_count()));
    write_file(scene_path, text, strlen(text));

    memset(&c, 0, sizeof(c));
    memset(&sp, 0, sizeof(sp));
    c.token = token;
    c.port = PORT;
    c.text = text;
    c.len = strlen(text);
    c.name = pick(&in, names, NELEM(names), rawname, sizeof(rawname), 72);
    if (!c.name)
        c.name = "scene";
    switch (head & 3) {
    case 0: /* a file, saved in place */
        c.file = scene_path;
        c.save = scene_path;
        break;
    case 1: /* a file, read-only */
        c.file = scene_path;
        break;
    case 2: /* a preset, read-only */
        break;
    default: /* a preset, saved to a new file */
        c.save = save_path;
        break;
    }
    if (!((head >> 2) & 1)) {
        c.workdir = work;
        c.spawn = fake_spawn;
        c.spawn_ctx = &sp;
    }
    r = pv_create(&s, &c, err, sizeof(err));
    CHECK(r == 0 && s != NULL);
    snprintf(ip, sizeof(ip), "127.0.0.1:%d", PORT);
    snprintf(name, sizeof(name), "localhost:%d", PORT);

    nops = 1 + fz_u8(&in) % FUZZ_OPS;
    for (k = 0; k < nops; k++) {
        unsigned sel = fz_u8(&in);
        sp.mode = fz_u8(&in) % 3;
        if (sel < 0xf0) {
            one_request(s, &in, sel, ip, name);
        } else {
            size_t evsize = 1 + fz_u8(&in) % sizeof(ev);
            switch (sel & 3) {
            case 0: /* progress */
                pv_render_poll(s);
                break;
            case 1: { /* the render ends: exit 0, exit 1, killed (Linux's wait status) */
                static const int status[] = { 0, 1 << 8, 9 };
                pv_render_finished(s, status[fz_u8(&in) % 3]);
                break;
            }
            case 2: { /* the file changes on disk */
                size_t len;
                const uint8_t *b = fz_rest(&in, fz_u8(&in), &len);
                write_file(scene_path, (const char *)b, len);
                pv_file_changed(s);
                break;
            }
            default:
                break;
            }
            check_event(pv_render_event_text(s, ev, evsize), ev, evsize, "event: render\n");
            check_event(pv_event_text(s, pv_version(s), ev, evsize), ev, evsize,
                        "event: file\n");
        }
        check_files();
    }
    pv_destroy(&s);
    CHECK(s == NULL);
    return 0;
}
