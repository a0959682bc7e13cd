/*
 * preview.h: the request handling of `texanim preview`, apart from HTTP.
 *
 * The server's state (struct pv_server) holds the scene the page edits,
 * its file, the access token and the port. pv_handle() turns one request
 * (method, path, query, the Host and Origin headers, the token header and
 * the body) into one response (status, content type, body): no sockets,
 * no threads, so the unit tests call it directly; tools/cmd_preview.c is
 * the thin libmicrohttpd layer around it, and keeps the calls on one
 * state serial (one lock).
 *
 * Every request must carry the token (?token= or the X-Texanim-Token
 * header) and a Host of 127.0.0.1:PORT or localhost:PORT (no DNS
 * rebinding); a POST must come with the page's own Origin; bodies are
 * limited to PV_BODY_MAX bytes. The client never names a file: saves go
 * to the one path given at start. Each rejection is a 4xx with a JSON
 * body {"error": sentence}.
 *
 * Endpoints:
 *   GET  /               the page (tools/preview/index.html; also
 *                        /app.js, /style.css)
 *   GET  /api/scene      the scene: YAML text, name, file, read-only flag,
 *                        frames and size, and what POST /api/scene answers
 *   POST /api/scene      body: a whole scene file; answers the loader's
 *                        error (422, with line and column) or the GLSL
 *                        fragment shader with every float parameter of
 *                        every effect exposed as a uniform, and the list
 *                        of those uniforms, and "program": a key of the
 *                        shader without its comments (the same when only
 *                        uniform values changed); a good scene becomes
 *                        the server's scene; "effects": each effect of the
 *                        scene with its parameters as the file writes them
 *   POST /api/edit?section=S&index=I&key=K   body: a parameter's new
 *                        value (YAML); edits the scene text in place
 *                        (yedit.h: comments, layout and key order kept)
 *                        and answers as POST /api/scene, with the new
 *                        text, where the value went (line:col), and
 *                        "field" when the loader's error lies in it
 *   POST /api/add?section=S   body: an effect (YAML: a name or
 *                        {name: {params}}), appended to the section
 *   POST /api/remove?section=S&index=I   removes an effect; both answer
 *                        as /api/edit
 *   GET  /api/registry   the effects and their parameters, time functions,
 *                        palette limits, backends
 *   GET  /api/export?backend=NAME   the code of the scene (every file of
 *                        the backend's default set written once per scene)
 *   POST /api/save       body: empty, or a scene to take first; writes the
 *                        scene to its file (temporary file and rename);
 *                        409 when it opened read-only
 *   POST /api/reload     reads the scene file again (after a change on
 *                        disk)
 *   POST /api/render?range=A:B   renders frames A..B (all: no range) of
 *                        the current scene with the C reference (texanim
 *                        render) into the private folder: PNG frames, a
 *                        GIF and a contact sheet; 202, then "render" events
 *   GET  /api/render     the render's state and its files (by number)
 *   GET  /api/download?id=N   file N of the last render (only files the
 *                        server made; the client names no path)
 *   GET  /api/events     server-sent events (kind PV_EVENTS: the HTTP layer
 *                        streams them): "file" when the file changed on
 *                        disk, "render" as a render progresses
 */
#ifndef TA_PREVIEW_H
#define TA_PREVIEW_H

#include <stddef.h>

#include <texanim/texanim.h>

/* The largest request body: the scene-file limit. */
#define PV_BODY_MAX TA_MAX_SCENE_FILE
/* The token: 128 random bits as 32 lowercase hex digits. */
#define PV_TOKEN_LEN 32
/* The identifier prefix of the preview's shader. */
#define PV_PREFIX "ta"

typedef struct pv_server pv_server;

struct pv_config {
    const char *token;      /* PV_TOKEN_LEN lowercase hex digits */
    int port;               /* the port the server listens on, 1..65535 */
    const char *text;       /* the scene file's text, `len` bytes */
    size_t len;
    const char *name;       /* the scene's name (a preset's, or the file's stem) */
    const char *file;       /* the scene file (reloaded, watched), NULL for a preset */
    const char *save;       /* where save writes; NULL: read-only */
    /* render: a private folder for its outputs (made and removed by the
     * caller; NULL: no render), and how to start `texanim render` with
     * the NULL-terminated arguments argv (0, or -1 with a message) */
    const char *workdir;
    int (*spawn)(void *ctx, char *const argv[], const char *log, char *err, size_t errsize);
    void *spawn_ctx;
};

/* Creates the state; the scene must load. 0, or -1 with a message. */
int pv_create(pv_server **out, const struct pv_config *c, char *err, size_t errsize);
void pv_destroy(pv_server **pp);

struct pv_query {
    const char *key, *value;
};

struct pv_request {
    const char *method;        /* "GET", "POST", ... */
    const char *path;          /* without the query, e.g. "/api/scene" */
    const struct pv_query *query;
    size_t nquery;
    const char *host;          /* the Host header, NULL when absent */
    const char *origin;        /* the Origin header, NULL when absent */
    const char *token;         /* the X-Texanim-Token header, NULL when absent */
    const char *body;          /* `len` bytes; may be more than PV_BODY_MAX (413) */
    size_t len;
};

enum pv_kind {
    PV_BODY = 0,    /* an ordinary response: body, len */
    PV_EVENTS,      /* 200 and a stream of server-sent events (pv_events) */
};

struct pv_response {
    int status;
    const char *type;    /* static */
    char *body;          /* malloc'ed, NUL-terminated; free with pv_response_free */
    size_t len;
    enum pv_kind kind;
    char filename[64];   /* a download's name (Content-Disposition), or "" */
};

/* The checks every request passes before its body is read (Host, token,
 * Origin of a POST, a declared body size): 0, or -1 with the rejection in
 * *r. pv_handle() makes them too. */
int pv_check(const pv_server *s, const struct pv_request *rq, size_t declared_len,
             struct pv_response *r);
void pv_handle(pv_server *s, const struct pv_request *rq, struct pv_response *r);
void pv_response_free(struct pv_response *r);

/* Reads a whole scene file (at most PV_BODY_MAX bytes) into *out
 * (malloc'ed, NUL-terminated). 0, or -1 with a message. */
int pv_read_file(const char *path, char **out, size_t *len, char *err, size_t errsize);

/* The watched scene file and its directory ("" for none). */
const char *pv_watch_file(const pv_server *s);
/* After a change in the file's directory: 1 when the file differs from
 * what the server last read or wrote (its own saves do not count), which
 * bumps the version, else 0. */
int pv_file_changed(pv_server *s);
/* How many times the file changed on disk since start. */
unsigned long pv_version(const pv_server *s);
/* The text of the event announcing version `v` ("event: file\ndata: ..."). */
int pv_event_text(const pv_server *s, unsigned long v, char *buf, size_t size);

/* Render progress: the HTTP layer calls pv_render_poll() a few times a
 * second (it counts the frames written) and pv_render_finished() with
 * the wait status when the render process ends. Each change bumps
 * pv_render_version(); pv_render_event_text() is its event ("event:
 * render\ndata: {state, done, total, files, message}"). */
void pv_render_poll(pv_server *s);
void pv_render_finished(pv_server *s, int wait_status);
unsigned long pv_render_version(const pv_server *s);
int pv_render_event_text(const pv_server *s, char *buf, size_t size);

#endif /* TA_PREVIEW_H */
