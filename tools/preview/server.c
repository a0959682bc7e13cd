/*
 * server.c: the request handling of `texanim preview` (preview.h): access
 * checks, the endpoints, and the scene the page edits. No HTTP here.
 */
#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <libfyaml.h>

#include "cli.h"
#include "json.h"
#include "page.h"
#include "preview.h"
#include "yedit.h"

/* The most files one render lists: its frames, the GIF, the sheet. */
#define PV_RENDER_FILES 1026

/* What identifies a file's content on disk without reading it. */
struct pv_stamp {
    int exists;
    dev_t dev;
    ino_t ino;
    off_t size;
    struct timespec mtime;
};

struct pv_server {
    char token[PV_TOKEN_LEN + 1];
    int port;
    char host_ip[32], host_name[32];  /* "127.0.0.1:PORT", "localhost:PORT" */
    char origin_ip[40], origin_name[40];
    char name[128];
    char label[PATH_MAX];             /* the file in messages: base name or preset:NAME */
    char file[PATH_MAX];              /* the scene file, "" for a preset */
    char save[PATH_MAX];              /* where save writes, "" for read-only */
    char *text;                       /* the current scene (it loads) */
    size_t len;
    char *saved;                      /* the text last read from or written to disk */
    size_t saved_len;
    struct pv_stamp disk;             /* the file as last read or written */
    unsigned long version;
    /* render */
    char workdir[PATH_MAX];           /* "" : no render */
    int (*spawn)(void *, char *const[], const char *, char *, size_t);
    void *spawn_ctx;
    struct {
        int state;                    /* PV_R_* */
        int first, last, done;
        char stem[64];                /* the output files' stem */
        char msg[256];
        char files[PV_RENDER_FILES][80];
        size_t nfiles;
        unsigned long version;
    } render;
};

enum { PV_R_NONE = 0, PV_R_RUNNING, PV_R_DONE, PV_R_FAILED };

static const char json_type[] = "application/json; charset=utf-8";

/* ------------------------------------------------------------------ */
/* Responses */

void pv_response_free(struct pv_response *r)
{
    free(r->body);
    r->body = NULL;
    r->len = 0;
}

static void set_body(struct pv_response *r, int status, const char *type, char *body, size_t len)
{
    r->status = status;
    r->type = type;
    r->body = body;
    r->len = len;
    r->kind = PV_BODY;
}

/* The writer's text as the response; 500 when the writer failed. */
static void reply_json(struct pv_response *r, int status, struct json *j)
{
    size_t len = 0;
    char *t = json_finish(j, &len);
    if (!t) {
        static const char msg[] = "{\"error\":\"out of memory\"}";
        char *b = malloc(sizeof(msg));
        if (b)
            memcpy(b, msg, sizeof(msg));
        set_body(r, 500, json_type, b, b ? sizeof(msg) - 1 : 0);
        return;
    }
    set_body(r, status, json_type, t, len);
}

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static void reply_error(struct pv_response *r, int status, const char *fmt, ...)
{
    char msg[1024];
    struct json j;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof(msg), fmt, ap);
    va_end(ap);
    json_init(&j);
    json_object(&j);
    json_kstr(&j, "error", msg);
    json_end(&j);
    reply_json(r, status, &j);
}

/* ------------------------------------------------------------------ */
/* State */

static int copy_text(char **dst, size_t *dlen, const char *src, size_t len)
{
    char *t = malloc(len + 1);
    if (!t)
        return -1;
    memcpy(t, src, len);
    t[len] = 0;
    free(*dst);
    *dst = t;
    *dlen = len;
    return 0;
}

static void stamp_of(const char *path, struct pv_stamp *st)
{
    struct stat sb;
    memset(st, 0, sizeof(*st));
    if (!path[0] || stat(path, &sb) != 0)
        return;
    st->exists = 1;
    st->dev = sb.st_dev;
    st->ino = sb.st_ino;
    st->size = sb.st_size;
    st->mtime = sb.st_mtim;
}

static int stamp_eq(const struct pv_stamp *a, const struct pv_stamp *b)
{
    if (a->exists != b->exists)
        return 0;
    return !a->exists || (a->dev == b->dev && a->ino == b->ino && a->size == b->size &&
                          a->mtime.tv_sec == b->mtime.tv_sec &&
                          a->mtime.tv_nsec == b->mtime.tv_nsec);
}

static int is_token(const char *t)
{
    size_t i;
    for (i = 0; i < PV_TOKEN_LEN; i++)
        if (!((t[i] >= '0' && t[i] <= '9') || (t[i] >= 'a' && t[i] <= 'f')))
            return 0;
    return t[i] == 0;
}

static int load(const pv_server *s, const char *text, size_t len, ta_scene **out,
                struct ta_error *err)
{
    memset(err, 0, sizeof(*err));
    return ta_scene_load_string(out, text, len, s->label, NULL, err);
}

int pv_create(pv_server **out, const struct pv_config *c, char *err, size_t errsize)
{
    pv_server *s;
    ta_scene *sc = NULL;
    struct ta_error e;
    const char *base;
    *out = NULL;
    if (!c->token || !is_token(c->token) || c->port < 1 || c->port > 65535 || !c->text ||
        !c->name || c->len > PV_BODY_MAX) {
        snprintf(err, errsize, "invalid preview settings");
        return -1;
    }
    if (!(s = calloc(1, sizeof(*s)))) {
        snprintf(err, errsize, "out of memory");
        return -1;
    }
    memcpy(s->token, c->token, PV_TOKEN_LEN + 1);
    s->port = c->port;
    snprintf(s->host_ip, sizeof(s->host_ip), "127.0.0.1:%d", c->port);
    snprintf(s->host_name, sizeof(s->host_name), "localhost:%d", c->port);
    snprintf(s->origin_ip, sizeof(s->origin_ip), "http://%s", s->host_ip);
    snprintf(s->origin_name, sizeof(s->origin_name), "http://%s", s->host_name);
    snprintf(s->name, sizeof(s->name), "%s", c->name);
    if (c->file) {
        if (snprintf(s->file, sizeof(s->file), "%s", c->file) >= (int)sizeof(s->file))
            goto toolong;
        base = strrchr(c->file, '/') ? strrchr(c->file, '/') + 1 : c->file;
        snprintf(s->label, sizeof(s->label), "%s", base);
    } else {
        snprintf(s->label, sizeof(s->label), "preset:%s", c->name);
    }
    if (c->save && snprintf(s->save, sizeof(s->save), "%s", c->save) >= (int)sizeof(s->save))
        goto toolong;
    if (c->workdir && c->spawn) {
        size_t i, n = 0;
        if (snprintf(s->workdir, sizeof(s->workdir), "%s", c->workdir) >= (int)sizeof(s->workdir))
            goto toolong;
        s->spawn = c->spawn;
        s->spawn_ctx = c->spawn_ctx;
        /* the output files' stem: the scene's name, letters, digits, - and _ */
        for (i = 0; c->name[i] && n < sizeof(s->render.stem) - 1; i++) {
            char ch = c->name[i];
            int ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                     (ch >= '0' && ch <= '9') || ch == '-' || ch == '_';
            s->render.stem[n++] = ok ? ch : '_';
        }
        s->render.stem[n] = 0;
        if (!n)
            strcpy(s->render.stem, "scene");
    }
    if (load(s, c->text, c->len, &sc, &e) < 0) {
        if (e.line > 0)
            snprintf(err, errsize, "%s:%d:%d: %s", e.file, e.line, e.col, e.msg);
        else
            snprintf(err, errsize, "%s: %s", s->label, e.msg);
        pv_destroy(&s);
        return -1;
    }
    ta_scene_destroy(&sc);
    if (copy_text(&s->text, &s->len, c->text, c->len) < 0 ||
        copy_text(&s->saved, &s->saved_len, c->text, c->len) < 0) {
        snprintf(err, errsize, "out of memory");
        pv_destroy(&s);
        return -1;
    }
    stamp_of(s->file, &s->disk);
    *out = s;
    return 0;
toolong:
    snprintf(err, errsize, "path too long");
    pv_destroy(&s);
    return -1;
}

void pv_destroy(pv_server **pp)
{
    if (!pp || !*pp)
        return;
    free((*pp)->text);
    free((*pp)->saved);
    free(*pp);
    *pp = NULL;
}

const char *pv_watch_file(const pv_server *s)
{
    return s->file;
}

int pv_file_changed(pv_server *s)
{
    struct pv_stamp now;
    if (!s->file[0])
        return 0;
    stamp_of(s->file, &now);
    if (stamp_eq(&now, &s->disk))
        return 0;
    s->disk = now;
    s->version++;
    return 1;
}

unsigned long pv_version(const pv_server *s)
{
    return s->version;
}

int pv_event_text(const pv_server *s, unsigned long v, char *buf, size_t size)
{
    (void)s;
    return snprintf(buf, size, "event: file\ndata: {\"version\":%lu}\n\n", v) < (int)size ? 0 : -1;
}

/* ------------------------------------------------------------------ */
/* Access */

static const char *query_get(const struct pv_request *rq, const char *key)
{
    size_t i;
    for (i = 0; i < rq->nquery; i++)
        if (rq->query[i].key && !strcmp(rq->query[i].key, key))
            return rq->query[i].value ? rq->query[i].value : "";
    return NULL;
}

/* Compares a given token with ours in time that does not depend on where
 * they differ. */
static int token_ok(const pv_server *s, const char *t)
{
    unsigned diff = 0;
    size_t i;
    if (!t || strlen(t) != PV_TOKEN_LEN)
        return 0;
    for (i = 0; i < PV_TOKEN_LEN; i++)
        diff |= (unsigned)(unsigned char)(t[i] ^ s->token[i]);
    return diff == 0;
}

int pv_check(const pv_server *s, const struct pv_request *rq, size_t declared_len,
             struct pv_response *r)
{
    const char *t;
    int post = rq->method && !strcmp(rq->method, "POST");
    if (!rq->host || (strcmp(rq->host, s->host_ip) && strcmp(rq->host, s->host_name))) {
        reply_error(r, 403, "the Host header must be %s or %s", s->host_ip, s->host_name);
        return -1;
    }
    t = rq->token ? rq->token : query_get(rq, "token");
    if (!token_ok(s, t)) {
        reply_error(r, 403, "%s: open the URL that texanim preview printed",
                    t ? "wrong token" : "no token");
        return -1;
    }
    if (post) {
        /* the page's own origin: the one of the Host it was loaded from */
        const char *want = !strcmp(rq->host, s->host_ip) ? s->origin_ip : s->origin_name;
        if (!rq->origin || strcmp(rq->origin, want)) {
            reply_error(r, 403, "a POST must come from the page (Origin %s)", want);
            return -1;
        }
    }
    if (declared_len > PV_BODY_MAX) {
        reply_error(r, 413, "the request body is larger than %d bytes", PV_BODY_MAX);
        return -1;
    }
    return 0;
}

/* ------------------------------------------------------------------ */
/* Compiling a scene for the page */

/* Section names as the scene file has them, by kind. */
static const char *section_of(enum ta_effect_kind k)
{
    switch (k) {
    case TA_EFFECT_BASE: return "base";
    case TA_EFFECT_MOTION: return "motions";
    case TA_EFFECT_SHAPE: return "shapes";
    case TA_EFFECT_COLOR: return "color";
    default: return "?";
    }
}

static const char *stem_of(enum ta_effect_kind k)
{
    switch (k) {
    case TA_EFFECT_BASE: return "base";
    case TA_EFFECT_MOTION: return "motion";
    case TA_EFFECT_SHAPE: return "shape";
    case TA_EFFECT_COLOR: return "color";
    default: return "x";
    }
}

/* The order the sections appear in the scene file and the panel. */
static const enum ta_effect_kind kind_order[] = { TA_EFFECT_MOTION, TA_EFFECT_BASE,
                                                  TA_EFFECT_SHAPE, TA_EFFECT_COLOR };
#define NKINDS (sizeof(kind_order) / sizeof(kind_order[0]))

/* One parameter the preview exposed. */
struct exposed {
    char name[32];
    enum ta_effect_kind kind;
    size_t index; /* from 0 */
    const struct ta_effect_info *info;
    const struct ta_param_def *def;
};

/* Exposes every float parameter that is not bound to time, as
 * STEM<N>_KEY (base1_gain, motion2_speed), up to the program's limit
 * (64: the first ones in file order). Returns the count. */
static size_t expose_all(ta_scene *sc, struct exposed *ex, size_t max)
{
    size_t n = 0, k, i, q;
    for (k = 0; k < NKINDS; k++) {
        enum ta_effect_kind kind = kind_order[k];
        for (i = 0; i < ta_scene_count(sc, kind); i++) {
            ta_effect *e = ta_scene_get(sc, kind, i);
            const struct ta_effect_info *info = ta_effect_info_of(e);
            for (q = 0; q < info->nparams && n < max; q++) {
                const struct ta_param_def *d = &info->params[q];
                struct ta_error err;
                if (d->type != TA_PARAM_FLOAT)
                    continue;
                snprintf(ex[n].name, sizeof(ex[n].name), "%s%zu_%s", stem_of(kind), i + 1, d->key);
                if (ta_effect_expose(e, d->key, ex[n].name, &err) < 0)
                    continue; /* bound to time */
                ex[n].kind = kind;
                ex[n].index = i;
                ex[n].info = info;
                ex[n].def = d;
                n++;
            }
        }
    }
    return n;
}

static void error_json(struct json *j, const struct ta_error *e)
{
    char text[1024];
    json_key(j, "error");
    json_object(j);
    json_kstr(j, "message", e->msg);
    json_kint(j, "line", e->line);
    json_kint(j, "col", e->col);
    if (e->line > 0)
        snprintf(text, sizeof(text), "%s:%d:%d: %s", e->file, e->line, e->col, e->msg);
    else
        snprintf(text, sizeof(text), "%s", e->msg);
    json_kstr(j, "text", text);
    json_end(j);
}

static void settings_json(struct json *j, const struct ta_scene_settings *st)
{
    json_kint(j, "frames", st->frames);
    json_kint(j, "width", st->width);
    json_kint(j, "height", st->height);
    json_kbool(j, "loop", st->loop);
}

/* A YAML value as JSON: numbers (as strtod reads the whole scalar),
 * true and false, text; sequences and mappings. */
static void yaml_json(struct json *j, struct fy_node *n, int depth)
{
    if (!n || depth > 16) {
        json_null(j);
    } else if (fy_node_get_type(n) == FYNT_SEQUENCE) {
        void *it = NULL;
        struct fy_node *c;
        json_array(j);
        while ((c = fy_node_sequence_iterate(n, &it)) != NULL)
            yaml_json(j, c, depth + 1);
        json_end(j);
    } else if (fy_node_get_type(n) == FYNT_MAPPING) {
        void *it = NULL;
        struct fy_node_pair *p;
        json_object(j);
        while ((p = fy_node_mapping_iterate(n, &it)) != NULL) {
            const char *k = fy_node_get_scalar0(fy_node_pair_key(p));
            json_key(j, k ? k : "");
            yaml_json(j, fy_node_pair_value(p), depth + 1);
        }
        json_end(j);
    } else {
        const char *t = fy_node_get_scalar0(n);
        char *end;
        double v;
        if (!t || !*t) {
            json_null(j);
            return;
        }
        v = strtod(t, &end);
        if (fy_node_get_style(n) == FYNS_PLAIN && !*end)
            json_num(j, v);
        else if (fy_node_get_style(n) == FYNS_PLAIN && (!strcmp(t, "true") || !strcmp(t, "false")))
            json_bool(j, t[0] == 't');
        else
            json_str(j, t);
    }
}

/* The effects of a scene text as the file writes them: "effects": [{
 * section, index (from 1), effect, params: {key: value as written}}] in
 * the panel's order. The text loads (the loader checked it). */
static void effects_json(struct json *j, const char *text, size_t len)
{
    struct fy_parse_cfg pc;
    struct fy_document *d;
    size_t k;
    memset(&pc, 0, sizeof(pc));
    pc.flags = (enum fy_parse_cfg_flags)(FYPCF_QUIET | FYPCF_JSON_NONE | FYPCF_DISABLE_MMAP_OPT);
    json_key(j, "effects");
    json_array(j);
    d = fy_document_build_from_string(&pc, text, len);
    for (k = 0; d && k < NKINDS; k++) {
        const char *sec = section_of(kind_order[k]);
        struct fy_node *v = fy_node_mapping_lookup_by_string(fy_document_root(d), sec, FY_NT);
        struct fy_node *item;
        void *it = NULL;
        int i = 0, seq = v && fy_node_get_type(v) == FYNT_SEQUENCE;
        if (!v || (fy_node_get_type(v) == FYNT_SCALAR && !fy_node_get_scalar0(v)[0]))
            continue;
        while ((item = seq ? fy_node_sequence_iterate(v, &it) : (i ? NULL : v)) != NULL) {
            struct fy_node *params = NULL;
            const char *name;
            i++;
            if (fy_node_get_type(item) == FYNT_MAPPING) {
                struct fy_node_pair *p = fy_node_mapping_get_by_index(item, 0);
                name = fy_node_get_scalar0(fy_node_pair_key(p));
                params = fy_node_pair_value(p);
            } else {
                name = fy_node_get_scalar0(item);
            }
            json_object(j);
            json_kstr(j, "section", sec);
            json_kint(j, "index", i);
            json_kstr(j, "effect", name ? name : "");
            json_key(j, "params");
            if (params && fy_node_get_type(params) == FYNT_MAPPING)
                yaml_json(j, params, 0);
            else {
                json_object(j);
                json_end(j);
            }
            json_end(j);
        }
    }
    json_end(j);
    fy_document_destroy(d);
}

/* A fingerprint of a GLSL text without its comments (FNV-1a, 64 bits,
 * as 16 hex digits): the shader's header comment lists the exposed
 * parameters' current values, so two scenes that differ only in those
 * give the same program, which the page need not compile again. GLSL has
 * no string literals, so comments are all that is skipped. */
static void program_key(const char *t, char out[17])
{
    unsigned long long h = 1469598103934665603ULL;
    while (*t) {
        if (t[0] == '/' && t[1] == '*') {
            const char *e = strstr(t + 2, "*/");
            t = e ? e + 2 : t + strlen(t);
            continue;
        }
        if (t[0] == '/' && t[1] == '/') {
            t += strcspn(t, "\n");
            continue;
        }
        h = (h ^ (unsigned char)*t++) * 1099511628211ULL;
    }
    snprintf(out, 17, "%016llx", h);
}

/* Loads, exposes, lowers and emits `text`; writes the fields of the
 * answer into the open object of j. Returns 0, or the HTTP status of the
 * failure (the fields say why). */
static int compile(const pv_server *s, const char *text, size_t len, struct json *j)
{
    enum { MAXEX = 64 };
    struct exposed ex[MAXEX];
    ta_scene *sc = NULL;
    ta_prog *p = NULL;
    struct ta_error err;
    struct ta_emit_params ep;
    struct ta_scene_settings st;
    struct ta_text code = { NULL, 0 };
    size_t nex, i, k;
    int status = 422;
    if (load(s, text, len, &sc, &err) < 0) {
        json_kbool(j, "ok", 0);
        error_json(j, &err);
        goto done;
    }
    nex = expose_all(sc, ex, MAXEX);
    memset(&err, 0, sizeof(err));
    if (ta_prog_create(&p, sc, NULL, &err) < 0) {
        json_kbool(j, "ok", 0);
        error_json(j, &err);
        goto done;
    }
    ta_emit_params_default(&ep);
    ep.backend = "glsl";
    ep.part = "fragment";
    ep.prefix = PV_PREFIX;
    memset(&err, 0, sizeof(err));
    if (ta_emit(p, &ep, &code, &err) < 0) {
        json_kbool(j, "ok", 0);
        error_json(j, &err);
        goto done;
    }
    ta_scene_get_settings(sc, &st);
    json_kbool(j, "ok", 1);
    settings_json(j, &st);
    effects_json(j, text, len);
    json_kstr(j, "shader", code.data);
    {
        char key[17];
        program_key(code.data, key);
        json_kstr(j, "program", key);
    }
    json_key(j, "uniforms");
    json_array(j);
    for (i = 0; i < ta_prog_param_count(p); i++) {
        struct ta_prog_param_info pi;
        char ident[64];
        const struct exposed *x = NULL;
        if (ta_prog_param_info(p, i, &pi) < 0 ||
            ta_emit_param_ident(p, &ep, i, ident, sizeof(ident)) < 0)
            continue;
        for (k = 0; k < nex && !x; k++)
            if (!strcmp(ex[k].name, pi.name))
                x = &ex[k];
        if (!x)
            continue;
        json_object(j);
        json_kstr(j, "uniform", ident);
        json_kstr(j, "name", pi.name);
        json_kstr(j, "section", section_of(x->kind));
        json_kint(j, "index", (long long)x->index + 1);
        json_kstr(j, "effect", x->info->name);
        json_kstr(j, "key", x->def->key);
        json_knum(j, "min", pi.min);
        json_knum(j, "max", pi.max);
        json_knum(j, "default", x->def->def[0]);
        json_knum(j, "value", pi.def);
        json_kstr(j, "doc", x->def->doc);
        json_end(j);
    }
    json_end(j);
    status = 0;
done:
    ta_text_free(&code);
    ta_prog_destroy(&p);
    ta_scene_destroy(&sc);
    return status;
}

/* The scene's description: name, file, read-only, dirty, the text. */
static void scene_fields(const pv_server *s, struct json *j)
{
    json_kstr(j, "name", s->name);
    json_kstr(j, "file", s->label);
    json_kbool(j, "readonly", !s->save[0]);
    if (!s->save[0])
        json_kstr(j, "readonly_reason",
                  s->file[0] ? "no file to save to"
                             : "a preset opens read-only: start texanim preview with --save FILE "
                               "to save it");
    json_kbool(j, "dirty", s->len != s->saved_len || memcmp(s->text, s->saved, s->len) != 0);
    json_kint(j, "version", (long long)s->version);
    json_key(j, "yaml");
    json_strn(j, s->text, s->len);
}

/* ------------------------------------------------------------------ */
/* Endpoints */

static void get_page(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    static const char *const types[][2] = {
        { ".html", "text/html; charset=utf-8" },
        { ".js", "text/javascript; charset=utf-8" },
        { ".css", "text/css; charset=utf-8" },
    };
    const char *want = !strcmp(rq->path, "/") ? "index.html" : rq->path + 1;
    const char *type = "application/octet-stream", *text, *at;
    static const char mark[] = "__TA_TOKEN__";
    size_t i, n, len, cnt = 0;
    char *out, *o;
    for (i = 0; i < pv_npage_files; i++)
        if (!strcmp(pv_page_files[i].name, want))
            break;
    if (i == pv_npage_files) {
        reply_error(r, 404, "no page file %s", rq->path);
        return;
    }
    text = pv_page_files[i].text;
    n = strlen(want);
    for (i = 0; i < sizeof(types) / sizeof(types[0]); i++) {
        size_t m = strlen(types[i][0]);
        if (n > m && !strcmp(want + n - m, types[i][0]))
            type = types[i][1];
    }
    /* the token goes where the page names it (its script and style URLs) */
    for (at = strstr(text, mark); at; at = strstr(at + 1, mark))
        cnt++;
    len = strlen(text) + cnt * PV_TOKEN_LEN;
    if (!(out = malloc(len + 1))) {
        reply_error(r, 500, "out of memory");
        return;
    }
    for (o = out; (at = strstr(text, mark)); text = at + sizeof(mark) - 1) {
        memcpy(o, text, (size_t)(at - text));
        o += at - text;
        memcpy(o, s->token, PV_TOKEN_LEN);
        o += PV_TOKEN_LEN;
    }
    strcpy(o, text);
    set_body(r, 200, type, out, strlen(out));
}

static void get_scene(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    struct json j;
    (void)rq;
    json_init(&j);
    json_object(&j);
    scene_fields(s, &j);
    compile(s, s->text, s->len, &j);
    json_end(&j);
    reply_json(r, 200, &j);
}

static void post_scene(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    struct json j;
    int status;
    json_init(&j);
    json_object(&j);
    status = compile(s, rq->body, rq->len, &j);
    if (!status && copy_text(&s->text, &s->len, rq->body, rq->len) < 0) {
        json_free(&j);
        reply_error(r, 500, "out of memory");
        return;
    }
    json_kbool(&j, "dirty", s->len != s->saved_len || memcmp(s->text, s->saved, s->len) != 0);
    json_end(&j);
    reply_json(r, status ? status : 200, &j);
}

/* The 1-based line and column of byte `at` of text. */
static void line_col(const char *text, size_t at, int *line, int *col)
{
    size_t i;
    *line = *col = 1;
    for (i = 0; i < at; i++) {
        if (text[i] == '\n') {
            (*line)++;
            *col = 1;
        } else if (((unsigned char)text[i] & 0xc0) != 0x80) {
            (*col)++;
        }
    }
}

/* Answers an edit of the scene text (ed, whose text it takes): as POST
 * /api/scene, with where the new text went and, when the edited scene
 * does not load, whether the loader's position lies in it ("field");
 * a scene that loads becomes the server's. */
static void answer_edit(pv_server *s, struct ye_result *edp, struct pv_response *r)
{
    struct ye_result ed = *edp;
    struct json j;
    int status, l0, c0, l1, c1;
    json_init(&j);
    json_object(&j);
    status = compile(s, ed.text, ed.len, &j);
    line_col(ed.text, ed.at, &l0, &c0);
    line_col(ed.text, ed.at + ed.span, &l1, &c1);
    json_key(&j, "changed");
    json_object(&j);
    json_kint(&j, "line", l0);
    json_kint(&j, "col", c0);
    json_kint(&j, "end_line", l1);
    json_kint(&j, "end_col", c1);
    json_end(&j);
    if (status) {
        /* the loader's position, inside the new value or not */
        ta_scene *sc = NULL;
        struct ta_error err;
        int field = 0;
        if (load(s, ed.text, ed.len, &sc, &err) < 0 && err.line > 0)
            field = (err.line > l0 || (err.line == l0 && err.col >= c0)) &&
                    (err.line < l1 || (err.line == l1 && err.col < c1));
        ta_scene_destroy(&sc);
        json_kbool(&j, "field", field);
        free(ed.text);
    } else {
        free(s->text);
        s->text = ed.text;
        s->len = ed.len;
        json_kint(&j, "dropped_comments", ed.dropped_comments);
        json_key(&j, "yaml");
        json_strn(&j, s->text, s->len);
    }
    json_kbool(&j, "dirty", s->len != s->saved_len || memcmp(s->text, s->saved, s->len) != 0);
    json_end(&j);
    reply_json(r, status ? status : 200, &j);
}

/* POST /api/edit?section=S&index=I&key=K, body: the new value (YAML).
 * The value replaces the parameter's in the scene text (yedit.h: in
 * place, comments kept); the edited scene must load, and becomes the
 * server's scene. A loader error inside the new value is the field's
 * ("field": true). */
static void post_edit(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    const char *section = query_get(rq, "section"), *idx = query_get(rq, "index"),
               *key = query_get(rq, "key");
    struct ye_addr a;
    struct ye_result ed;
    char msg[512], *value, *end;
    unsigned long index;
    if (!section || !idx || !key) {
        reply_error(r, 400, "edit takes section=, index= and key=, and the value as the body");
        return;
    }
    index = strtoul(idx, &end, 10);
    if (!*idx || *end || index < 1 || index > 1000) {
        reply_error(r, 400, "index= takes the effect's number in its section, from 1");
        return;
    }
    if (!(value = malloc(rq->len + 1))) {
        reply_error(r, 500, "out of memory");
        return;
    }
    memcpy(value, rq->body ? rq->body : "", rq->len);
    value[rq->len] = 0;
    if (strlen(value) != rq->len) {
        free(value);
        reply_error(r, 400, "the value holds a NUL byte");
        return;
    }
    a.section = section;
    a.index = index;
    a.key = key;
    if (ye_set_param(s->text, s->len, &a, value, &ed, msg, sizeof(msg)) < 0) {
        free(value);
        reply_error(r, 400, "%s", msg);
        return;
    }
    free(value);
    answer_edit(s, &ed, r);
}

static int known_section(const char *sec)
{
    size_t k;
    for (k = 0; k < NKINDS; k++)
        if (!strcmp(sec, section_of(kind_order[k])))
            return 1;
    return 0;
}

/* POST /api/add?section=S, body: the effect (YAML: its name, or
 * {name: {params}}). */
static void post_add(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    const char *section = query_get(rq, "section");
    struct ye_result ed;
    char msg[512], *item;
    if (!section || !known_section(section)) {
        reply_error(r, 400, "add takes section= (motions, base, shapes or color), and the effect "
                            "as the body");
        return;
    }
    if (!(item = malloc(rq->len + 1))) {
        reply_error(r, 500, "out of memory");
        return;
    }
    memcpy(item, rq->body ? rq->body : "", rq->len);
    item[rq->len] = 0;
    if (strlen(item) != rq->len)
        snprintf(msg, sizeof(msg), "the effect holds a NUL byte");
    if (strlen(item) != rq->len || ye_add_effect(s->text, s->len, section, item, &ed, msg,
                                                 sizeof(msg)) < 0) {
        free(item);
        reply_error(r, 400, "%s", msg);
        return;
    }
    free(item);
    answer_edit(s, &ed, r);
}

/* POST /api/remove?section=S&index=I */
static void post_remove(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    const char *section = query_get(rq, "section"), *idx = query_get(rq, "index");
    struct ye_result ed;
    char msg[512], *end;
    unsigned long index;
    if (!section || !idx || !known_section(section)) {
        reply_error(r, 400, "remove takes section= and index=");
        return;
    }
    index = strtoul(idx, &end, 10);
    if (!*idx || *end || index < 1 || index > 1000) {
        reply_error(r, 400, "index= takes the effect's number in its section, from 1");
        return;
    }
    if (ye_remove_effect(s->text, s->len, section, index, &ed, msg, sizeof(msg)) < 0) {
        reply_error(r, 400, "%s", msg);
        return;
    }
    answer_edit(s, &ed, r);
}

/* ------------------------------------------------------------------ */
/* Render */

static const char *const render_states[] = { "none", "running", "done", "failed" };

static void render_fields(const pv_server *s, struct json *j)
{
    size_t i;
    json_kstr(j, "state", render_states[s->render.state]);
    json_kint(j, "first", s->render.first);
    json_kint(j, "last", s->render.last);
    json_kint(j, "done", s->render.done);
    json_kint(j, "total", s->render.state ? s->render.last - s->render.first + 1 : 0);
    json_kstr(j, "message", s->render.msg);
    json_key(j, "files");
    json_array(j);
    for (i = 0; i < s->render.nfiles; i++)
        json_str(j, s->render.files[i]);
    json_end(j);
}

static int in_workdir(const pv_server *s, const char *name, char *out, size_t size)
{
    int n = snprintf(out, size, "%s/%s", s->workdir, name);
    return n >= 0 && (size_t)n < size ? 0 : -1; /* -1 from snprintf is a failure too */
}

static void frame_name(const pv_server *s, int i, char *out, size_t size)
{
    snprintf(out, size, "%s-%04d.png", s->render.stem, i);
}

/* Removes the files of the last render (only those the server named). */
static void render_clean(pv_server *s)
{
    char path[PATH_MAX + 100], name[96];
    int i;
    if (s->render.state == PV_R_NONE)
        return;
    for (i = s->render.first; i <= s->render.last; i++) {
        frame_name(s, i, name, sizeof(name));
        if (!in_workdir(s, name, path, sizeof(path)))
            unlink(path);
    }
    snprintf(name, sizeof(name), "%s.gif", s->render.stem);
    if (!in_workdir(s, name, path, sizeof(path)))
        unlink(path);
    snprintf(name, sizeof(name), "%s-sheet.png", s->render.stem);
    if (!in_workdir(s, name, path, sizeof(path)))
        unlink(path);
    s->render.nfiles = 0;
}

static int exists(const char *path)
{
    struct stat sb;
    return stat(path, &sb) == 0 && S_ISREG(sb.st_mode);
}

void pv_render_poll(pv_server *s)
{
    char path[PATH_MAX + 100], name[96];
    int i, n = 0;
    if (s->render.state != PV_R_RUNNING)
        return;
    for (i = s->render.first; i <= s->render.last; i++) {
        frame_name(s, i, name, sizeof(name));
        n += !in_workdir(s, name, path, sizeof(path)) && exists(path);
    }
    if (n != s->render.done) {
        s->render.done = n;
        s->render.version++;
    }
}

void pv_render_finished(pv_server *s, int wait_status)
{
    char path[PATH_MAX + 100];
    int i;
    if (s->render.state != PV_R_RUNNING)
        return;
    pv_render_poll(s);
    s->render.nfiles = 0;
    if (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0) {
        s->render.state = PV_R_DONE;
        snprintf(s->render.msg, sizeof(s->render.msg), "rendered %d frames",
                 s->render.last - s->render.first + 1);
        for (i = s->render.first; i <= s->render.last && s->render.nfiles < PV_RENDER_FILES; i++)
            frame_name(s, i, s->render.files[s->render.nfiles++], sizeof(s->render.files[0]));
        snprintf(s->render.files[s->render.nfiles++], sizeof(s->render.files[0]), "%s.gif",
                 s->render.stem);
        snprintf(s->render.files[s->render.nfiles++], sizeof(s->render.files[0]),
                 "%s-sheet.png", s->render.stem);
    } else {
        /* the last line texanim render wrote */
        FILE *f;
        s->render.state = PV_R_FAILED;
        snprintf(s->render.msg, sizeof(s->render.msg), "texanim render failed");
        if (!in_workdir(s, "render.log", path, sizeof(path)) && (f = fopen(path, "r"))) {
            char line[256];
            while (fgets(line, sizeof(line), f))
                if (line[0] && line[0] != '\n') {
                    line[strcspn(line, "\n")] = 0;
                    snprintf(s->render.msg, sizeof(s->render.msg), "%s", line);
                }
            fclose(f);
        }
    }
    s->render.version++;
}

unsigned long pv_render_version(const pv_server *s)
{
    return s->render.version;
}

int pv_render_event_text(const pv_server *s, char *buf, size_t size)
{
    struct json j;
    size_t len = 0;
    char *t;
    int n;
    json_init(&j);
    json_object(&j);
    render_fields(s, &j);
    json_end(&j);
    if (!(t = json_finish(&j, &len)))
        return -1;
    n = snprintf(buf, size, "event: render\ndata: %s\n\n", t);
    free(t);
    return n >= 0 && (size_t)n < size ? 0 : -1;
}

/* POST /api/render?range=A:B */
static void post_render(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    const char *range = query_get(rq, "range");
    char scene[PATH_MAX + 100], log[PATH_MAX + 100], gif[PATH_MAX + 100], sheet[PATH_MAX + 100],
        out[PATH_MAX + 100], rng[32], name[96], msg[PATH_MAX + 256];
    struct ta_scene_settings st;
    ta_scene *sc = NULL;
    struct ta_error err;
    struct json j;
    int a = 0, b;
    if (!s->workdir[0]) {
        reply_error(r, 409, "this server does not render");
        return;
    }
    if (s->render.state == PV_R_RUNNING) {
        reply_error(r, 409, "a render is running (%d of %d frames)", s->render.done,
                    s->render.last - s->render.first + 1);
        return;
    }
    if (load(s, s->text, s->len, &sc, &err) < 0) {
        reply_error(r, 500, "%s", err.msg);
        return;
    }
    ta_scene_get_settings(sc, &st);
    ta_scene_destroy(&sc);
    b = st.frames - 1;
    if (range && (cli_range(range, &a, &b) < 0 || a < 0 || b >= st.frames || a > b)) {
        reply_error(r, 400, "range= takes A:B with 0 <= A <= B < %d (the scene's frames)",
                    st.frames);
        return;
    }
    if (b - a + 1 > PV_RENDER_FILES - 2) {
        reply_error(r, 400, "a render from the page makes at most %d frames",
                    PV_RENDER_FILES - 2);
        return;
    }
    render_clean(s);
    snprintf(name, sizeof(name), "%s-%%04d.png", s->render.stem);
    if (in_workdir(s, "scene.yaml", scene, sizeof(scene)) < 0 ||
        in_workdir(s, "render.log", log, sizeof(log)) < 0 ||
        in_workdir(s, name, out, sizeof(out)) < 0) {
        reply_error(r, 500, "path too long");
        return;
    }
    snprintf(name, sizeof(name), "%s.gif", s->render.stem);
    in_workdir(s, name, gif, sizeof(gif));
    snprintf(name, sizeof(name), "%s-sheet.png", s->render.stem);
    in_workdir(s, name, sheet, sizeof(sheet));
    snprintf(rng, sizeof(rng), "%d:%d", a, b);
    if (cli_write_text(scene, s->text, s->len, msg, sizeof(msg)) < 0) {
        reply_error(r, 500, "render: %s", msg);
        return;
    }
    {
        char *const argv[] = { (char *)"texanim", (char *)"render", scene, (char *)"--range", rng,
                               (char *)"--gif", gif, (char *)"--sheet", sheet, (char *)"--force",
                               (char *)"--quiet", (char *)"-o", out, NULL };
        if (s->spawn(s->spawn_ctx, argv, log, msg, sizeof(msg)) < 0) {
            reply_error(r, 500, "render: %s", msg);
            return;
        }
    }
    s->render.state = PV_R_RUNNING;
    s->render.first = a;
    s->render.last = b;
    s->render.done = 0;
    snprintf(s->render.msg, sizeof(s->render.msg), "rendering frames %d to %d", a, b);
    s->render.version++;
    json_init(&j);
    json_object(&j);
    render_fields(s, &j);
    json_end(&j);
    reply_json(r, 202, &j);
}

static void get_render(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    struct json j;
    (void)rq;
    json_init(&j);
    json_object(&j);
    json_kbool(&j, "available", s->workdir[0] != 0);
    render_fields(s, &j);
    json_end(&j);
    reply_json(r, 200, &j);
}

/* GET /api/download?id=N: a file of the last render, by its number. */
static void get_download(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    const char *id = query_get(rq, "id"), *name;
    char path[PATH_MAX + 100], *end, *buf;
    unsigned long k;
    FILE *f;
    long n;
    if (!id || !*id || (k = strtoul(id, &end, 10), *end) || s->render.state != PV_R_DONE ||
        k >= s->render.nfiles) {
        reply_error(r, 404, "no such render file: id= takes a number from GET /api/render");
        return;
    }
    name = s->render.files[k];
    if (in_workdir(s, name, path, sizeof(path)) < 0 || !(f = fopen(path, "rb"))) {
        reply_error(r, 404, "%s is not there", name);
        return;
    }
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0 ||
        !(buf = malloc((size_t)n + 1))) {
        fclose(f);
        reply_error(r, 500, "cannot read %s", name);
        return;
    }
    if (fread(buf, 1, (size_t)n, f) != (size_t)n) {
        fclose(f);
        free(buf);
        reply_error(r, 500, "cannot read %s", name);
        return;
    }
    fclose(f);
    buf[n] = 0;
    set_body(r, 200, strstr(name, ".gif") ? "image/gif" : "image/png", buf, (size_t)n);
    snprintf(r->filename, sizeof(r->filename), "%s", name);
}

static void put_kind_name(struct json *j, enum ta_param_type t)
{
    static const char *const names[] = { "float", "int", "bool", "vec3", "choice",
                                         "colors", "floats", "timefn", "timefns" };
    json_str(j, (size_t)t < sizeof(names) / sizeof(names[0]) ? names[t] : "?");
}

static void get_registry(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    struct json j;
    size_t i, k;
    (void)s;
    (void)rq;
    json_init(&j);
    json_object(&j);
    json_key(&j, "effects");
    json_array(&j);
    for (i = 0; i < ta_effect_count(); i++) {
        const struct ta_effect_info *e = ta_effect_info_get(i);
        json_object(&j);
        json_kstr(&j, "name", e->name);
        json_kstr(&j, "kind", ta_effect_kind_name(e->kind));
        json_kstr(&j, "section", section_of(e->kind));
        json_kstr(&j, "doc", e->doc);
        json_key(&j, "params");
        json_array(&j);
        for (k = 0; k < e->nparams; k++) {
            const struct ta_param_def *p = &e->params[k];
            json_object(&j);
            json_kstr(&j, "key", p->key);
            json_key(&j, "type");
            put_kind_name(&j, p->type);
            json_kstr(&j, "doc", p->doc);
            json_knum(&j, "min", p->min);
            json_knum(&j, "max", p->max);
            switch (p->type) {
            case TA_PARAM_FLOAT:
            case TA_PARAM_INT:
                json_knum(&j, "default", p->def[0]);
                break;
            case TA_PARAM_BOOL:
                json_kbool(&j, "default", p->def[0] != 0);
                break;
            case TA_PARAM_VEC3:
                json_key(&j, "default");
                json_array(&j);
                json_num(&j, p->def[0]);
                json_num(&j, p->def[1]);
                json_num(&j, p->def[2]);
                json_end(&j);
                break;
            case TA_PARAM_ENUM: {
                size_t c;
                json_kstr(&j, "default", p->enums[(size_t)p->def[0]]);
                json_key(&j, "choices");
                json_array(&j);
                for (c = 0; p->enums[c]; c++)
                    json_str(&j, p->enums[c]);
                json_end(&j);
                break;
            }
            default:
                break;
            }
            json_end(&j);
        }
        json_end(&j);
        json_end(&j);
    }
    json_end(&j);
    json_key(&j, "timefns");
    json_array(&j);
    for (i = 0; i < TA_TIMEFN_KIND_COUNT; i++)
        json_str(&j, ta_timefn_kind_name((enum ta_timefn_kind)i));
    json_end(&j);
    json_key(&j, "palette");
    json_object(&j);
    json_kint(&j, "max_colors", TA_PALETTE_MAX);
    json_kstr(&j, "space", "linear");
    json_end(&j);
    json_key(&j, "backends");
    json_array(&j);
    for (i = 0; i < ta_emitter_count(); i++)
        json_str(&j, ta_emitter_name(i));
    json_end(&j);
    json_end(&j);
    reply_json(r, 200, &j);
}

static void get_export(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    const char *backend = query_get(rq, "backend");
    ta_scene *sc = NULL;
    ta_prog *p = NULL;
    struct ta_error err;
    struct ta_emit_params ep;
    struct json j;
    char prefix[32], base[80];
    size_t k, n;
    if (!backend || !ta_emitter_extension(backend)) {
        char list[256] = "";
        for (k = 0; k < ta_emitter_count(); k++) {
            strncat(list, k ? ", " : "", sizeof(list) - strlen(list) - 1);
            strncat(list, ta_emitter_name(k), sizeof(list) - strlen(list) - 1);
        }
        reply_error(r, 400, "backend= takes one of: %s", list);
        return;
    }
    if (load(s, s->text, s->len, &sc, &err) < 0 || ta_prog_create(&p, sc, NULL, &err) < 0) {
        ta_scene_destroy(&sc);
        reply_error(r, 500, "%s", err.msg);
        return;
    }
    /* the names texanim emit gives the scene's outputs (a long name is
     * cut and hashed, not refused) */
    if (ta_emit_default_prefix(s->name, prefix, sizeof(prefix)) < 0 ||
        ta_emit_default_basename(s->name, base, sizeof(base)) < 0) {
        ta_prog_destroy(&p);
        ta_scene_destroy(&sc);
        reply_error(r, 500, "no default names for the scene name");
        return;
    }
    ta_emit_params_default(&ep);
    ep.backend = backend;
    ep.prefix = prefix;
    ep.basename = base;
    json_init(&j);
    json_object(&j);
    json_kstr(&j, "backend", backend);
    json_key(&j, "files");
    json_array(&j);
    n = ta_emitter_part_count(backend);
    for (k = 0; k < n; k++) {
        const struct ta_emit_part_info *pi = ta_emitter_part(backend, k);
        struct ta_text t = { NULL, 0 };
        char fname[256];
        if (!cli_has_word(pi->sets, "default") || pi->per_frame)
            continue;
        ep.part = pi->name;
        memset(&err, 0, sizeof(err));
        if (ta_emit(p, &ep, &t, &err) < 0) {
            json_free(&j);
            ta_prog_destroy(&p);
            ta_scene_destroy(&sc);
            reply_error(r, 422, "%s %s: %s", backend, pi->name, err.msg);
            return;
        }
        snprintf(fname, sizeof(fname), "%s%s", base, pi->suffix);
        json_object(&j);
        json_kstr(&j, "part", pi->name);
        json_kstr(&j, "file", fname);
        json_key(&j, "text");
        json_strn(&j, t.data, t.len);
        json_end(&j);
        ta_text_free(&t);
    }
    json_end(&j);
    json_end(&j);
    ta_prog_destroy(&p);
    ta_scene_destroy(&sc);
    reply_json(r, 200, &j);
}

static void post_save(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    char msg[PATH_MAX + 256];
    struct json j;
    const char *base;
    if (!s->save[0]) {
        reply_error(r, 409, "%s is read-only: start texanim preview with --save FILE to save it",
                    s->label);
        return;
    }
    if (rq->len > 0) {
        ta_scene *sc = NULL;
        struct ta_error err;
        if (load(s, rq->body, rq->len, &sc, &err) < 0) {
            json_init(&j);
            json_object(&j);
            json_kbool(&j, "ok", 0);
            error_json(&j, &err);
            json_end(&j);
            reply_json(r, 422, &j);
            return;
        }
        ta_scene_destroy(&sc);
        if (copy_text(&s->text, &s->len, rq->body, rq->len) < 0) {
            reply_error(r, 500, "out of memory");
            return;
        }
    }
    if (cli_write_text(s->save, s->text, s->len, msg, sizeof(msg)) < 0) {
        reply_error(r, 500, "save: %s", msg);
        return;
    }
    if (copy_text(&s->saved, &s->saved_len, s->text, s->len) < 0) {
        reply_error(r, 500, "out of memory");
        return;
    }
    /* our own write is no change on disk */
    if (s->file[0] && !strcmp(s->file, s->save))
        stamp_of(s->file, &s->disk);
    base = strrchr(s->save, '/') ? strrchr(s->save, '/') + 1 : s->save;
    json_init(&j);
    json_object(&j);
    json_kbool(&j, "ok", 1);
    json_kstr(&j, "file", base);
    json_kint(&j, "bytes", (long long)s->len);
    json_end(&j);
    reply_json(r, 200, &j);
}

int pv_read_file(const char *path, char **out, size_t *len, char *err, size_t errsize)
{
    FILE *f = fopen(path, "rb");
    char *buf;
    size_t n;
    if (!f) {
        snprintf(err, errsize, "%s: %s", path, strerror(errno));
        return -1;
    }
    if (!(buf = malloc(PV_BODY_MAX + 1))) {
        fclose(f);
        snprintf(err, errsize, "out of memory");
        return -1;
    }
    n = fread(buf, 1, PV_BODY_MAX + 1, f);
    if (ferror(f) || n > PV_BODY_MAX) {
        snprintf(err, errsize, "%s: %s", path,
                 n > PV_BODY_MAX ? "larger than the scene file limit" : strerror(errno));
        fclose(f);
        free(buf);
        return -1;
    }
    fclose(f);
    buf[n] = 0;
    *out = buf;
    *len = n;
    return 0;
}

static void post_reload(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    char msg[PATH_MAX + 128], *text = NULL;
    size_t len = 0;
    struct json j;
    int status;
    (void)rq;
    if (!s->file[0]) {
        reply_error(r, 409, "%s has no file to reload", s->label);
        return;
    }
    stamp_of(s->file, &s->disk);
    if (pv_read_file(s->file, &text, &len, msg, sizeof(msg)) < 0) {
        reply_error(r, 500, "reload: %s", msg);
        return;
    }
    json_init(&j);
    json_object(&j);
    status = compile(s, text, len, &j);
    if (!status) {
        free(s->text);
        s->text = text;
        s->len = len;
        text = NULL;
        if (copy_text(&s->saved, &s->saved_len, s->text, s->len) < 0) {
            json_free(&j);
            reply_error(r, 500, "out of memory");
            return;
        }
        scene_fields(s, &j);
    }
    free(text);
    json_end(&j);
    reply_json(r, status ? status : 200, &j);
}

static void get_events(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    (void)s;
    (void)rq;
    set_body(r, 200, "text/event-stream", NULL, 0);
    r->kind = PV_EVENTS;
}

static const struct {
    const char *method, *path;
    void (*fn)(pv_server *, const struct pv_request *, struct pv_response *);
} routes[] = {
    { "GET", "/", get_page },
    { "GET", "/index.html", get_page },
    { "GET", "/app.js", get_page },
    { "GET", "/style.css", get_page },
    { "GET", "/api/scene", get_scene },
    { "POST", "/api/scene", post_scene },
    { "POST", "/api/edit", post_edit },
    { "POST", "/api/add", post_add },
    { "POST", "/api/remove", post_remove },
    { "POST", "/api/render", post_render },
    { "GET", "/api/render", get_render },
    { "GET", "/api/download", get_download },
    { "GET", "/api/registry", get_registry },
    { "GET", "/api/export", get_export },
    { "POST", "/api/save", post_save },
    { "POST", "/api/reload", post_reload },
    { "GET", "/api/events", get_events },
};

void pv_handle(pv_server *s, const struct pv_request *rq, struct pv_response *r)
{
    size_t i;
    int path_known = 0;
    memset(r, 0, sizeof(*r));
    if (!rq->method || !rq->path) {
        reply_error(r, 400, "malformed request");
        return;
    }
    if (pv_check(s, rq, rq->len, r) < 0)
        return;
    for (i = 0; i < sizeof(routes) / sizeof(routes[0]); i++) {
        if (strcmp(routes[i].path, rq->path))
            continue;
        path_known = 1;
        if (!strcmp(routes[i].method, rq->method)) {
            routes[i].fn(s, rq, r);
            return;
        }
    }
    if (path_known)
        reply_error(r, 405, "%s does not take %s", rq->path, rq->method);
    else
        reply_error(r, 404, "no such page or endpoint: %s", rq->path);
}
