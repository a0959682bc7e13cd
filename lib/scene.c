/*
 * scene.c: scenes, effect instances and their parameters.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "effect.h"
#include "internal.h"

struct ta_scene {
    struct ta_logger log;
    struct ta_scene_settings settings;
    /* per kind: the instances in order */
    struct ta_effect *fx[TA_EFFECT_KIND_COUNT][TA_MAX_MOTIONS];
    size_t n[TA_EFFECT_KIND_COUNT];
};

static const size_t kind_max[TA_EFFECT_KIND_COUNT] = {
    [TA_EFFECT_BASE] = TA_MAX_TERMS,
    [TA_EFFECT_MOTION] = TA_MAX_MOTIONS,
    [TA_EFFECT_SHAPE] = TA_MAX_SHAPES,
    [TA_EFFECT_COLOR] = 1,
};

int ta_isfinite(double v)
{
    return v == v && v - v == 0;
}

size_t ta_effect_count(void)
{
    return ta_effect_ndefs;
}

const struct ta_effect_info *ta_effect_info_get(size_t index)
{
    return index < ta_effect_ndefs ? &ta_effect_defs[index]->info : NULL;
}

const struct ta_effect_def *ta_effect_def_find(const char *name)
{
    size_t i;
    if (!name)
        return NULL;
    for (i = 0; i < ta_effect_ndefs; i++)
        if (!strcmp(ta_effect_defs[i]->info.name, name))
            return ta_effect_defs[i];
    return NULL;
}

const struct ta_effect_info *ta_effect_info_find(const char *name)
{
    const struct ta_effect_def *d = ta_effect_def_find(name);
    return d ? &d->info : NULL;
}

/* Name lists for the suggestions of an unknown name (ta_suggest_hint). */
static const char *effect_name_at(const void *ctx, size_t i)
{
    (void)ctx;
    return ta_effect_defs[i]->info.name;
}

static const char *param_key_at(const void *ctx, size_t i)
{
    return ((const struct ta_param_def *)ctx)[i].key;
}

static const char *enum_name_at(const void *ctx, size_t i)
{
    return ((const char *const *)ctx)[i];
}

const char *ta_effect_kind_name(enum ta_effect_kind kind)
{
    switch (kind) {
    case TA_EFFECT_BASE: return "base";
    case TA_EFFECT_MOTION: return "motion";
    case TA_EFFECT_SHAPE: return "shape";
    case TA_EFFECT_COLOR: return "color";
    default: return NULL;
    }
}

void ta_scene_params_default(struct ta_scene_params *p)
{
    if (p)
        memset(p, 0, sizeof(*p));
}

void ta_scene_settings_default(struct ta_scene_settings *s)
{
    if (!s)
        return;
    memset(s, 0, sizeof(*s));
    s->frames = 16;
    s->width = 256;
    s->height = 256;
    s->loop = 0;
    s->view.x0 = -1;
    s->view.x1 = 1;
    s->view.y0 = -1;
    s->view.y1 = 1;
    s->view.z = 0;
    s->camera.kind = TA_CAMERA_PLANE;
    s->camera.projection = TA_PROJ_ORTHOGRAPHIC;
    s->camera.fov = 40;
    s->camera.distance = 4;
    s->camera.radius = 1;
    s->camera.lit = 0;
    s->camera.light[0] = -1;
    s->camera.light[1] = 1;
    s->camera.light[2] = 1;
    s->camera.ambient = 0.1;
}

int ta_scene_create(ta_scene **out, const struct ta_scene_params *p)
{
    ta_scene *s;
    if (!out)
        return TA_ERR_INVAL;
    *out = NULL;
    s = calloc(1, sizeof(*s));
    if (!s)
        return TA_ERR_NOMEM;
    if (p)
        s->log = p->log;
    ta_scene_settings_default(&s->settings);
    *out = s;
    return 0;
}

static void effect_free(struct ta_effect *e)
{
    size_t i;
    if (!e)
        return;
    for (i = 0; i < e->def->info.nparams; i++)
        free(e->values[i].fns);
    free(e->values);
    free(e);
}

void ta_scene_destroy(ta_scene **ps)
{
    size_t i, k;
    ta_scene *s;
    if (!ps || !*ps)
        return;
    s = *ps;
    for (k = 0; k < TA_EFFECT_KIND_COUNT; k++)
        for (i = 0; i < s->n[k]; i++)
            effect_free(s->fx[k][i]);
    free(s);
    *ps = NULL;
}

/* Relative margins of the degenerate cameras (see internal.h). */
#define CAM_NEAR 1e-3

int ta_settings_check_camera(const struct ta_scene_settings *st, enum ta_settings_field *field,
                             char *msg, size_t size)
{
    const struct ta_view *v = &st->view;
    const struct ta_camera *c = &st->camera;
    int sphere = c->kind == TA_CAMERA_SPHERE, persp = c->projection == TA_PROJ_PERSPECTIVE;
    double w = v->x1 - v->x0, h = v->y1 - v->y0, extent = w > h ? w : h;
    double z0 = (sphere && persp ? 0 : v->z) + c->distance;
#define BAD(f, ...)                                                                             \
    do {                                                                                        \
        *field = (f);                                                                           \
        snprintf(msg, size, __VA_ARGS__);                                                       \
        return TA_ERR_RANGE;                                                                    \
    } while (0)
    if (!ta_isfinite(w) || !ta_isfinite(v->x0 + v->x1))
        BAD(TA_SF_VIEW_X,
            "view.x: the window [%g, %g] overflows: its width x1 - x0 and its centre must be "
            "finite",
            v->x0, v->x1);
    if (!ta_isfinite(h) || !ta_isfinite(v->y0 + v->y1))
        BAD(TA_SF_VIEW_Y,
            "view.y: the window [%g, %g] overflows: its height y1 - y0 and its centre must be "
            "finite",
            v->y0, v->y1);
    if (!ta_isfinite(z0))
        BAD(TA_SF_VIEW_Z, "view.z: %g plus the camera distance %g overflows", v->z, c->distance);
    if (sphere && !persp) {
        /* the rays start at (x, y, z0): |start|^2 - r^2 must be finite */
        double X = fabs(v->x0) > fabs(v->x1) ? fabs(v->x0) : fabs(v->x1);
        double Y = fabs(v->y0) > fabs(v->y1) ? fabs(v->y0) : fabs(v->y1);
        if (!ta_isfinite(X * X + Y * Y + z0 * z0))
            BAD(X >= Y && X >= fabs(z0) ? TA_SF_VIEW_X : Y >= fabs(z0) ? TA_SF_VIEW_Y : TA_SF_VIEW_Z,
                "view: the sphere camera's rays start up to %g from the sphere's centre, whose "
                "square overflows",
                X > Y ? (X > fabs(z0) ? X : fabs(z0)) : (Y > fabs(z0) ? Y : fabs(z0)));
        if (!(z0 >= c->radius * (1 + CAM_NEAR)))
            BAD(TA_SF_DISTANCE,
                "camera.distance: the orthographic sphere camera's rays start at z = view.z + "
                "distance = %g, on or inside the sphere of radius %g (or behind it); give view.z "
                "+ distance of at least %g",
                z0, c->radius, c->radius * (1 + CAM_NEAR));
    }
    if (sphere && persp && !(c->distance >= c->radius * (1 + CAM_NEAR)))
        BAD(TA_SF_DISTANCE,
            "camera.distance %g puts the eye on or inside the sphere of radius %g; give a distance "
            "of at least %g",
            c->distance, c->radius, c->radius * (1 + CAM_NEAR));
    if (!sphere && persp) {
        if (!(c->distance >= CAM_NEAR * extent))
            BAD(TA_SF_DISTANCE,
                "camera.distance %g is below 1e-3 of the view's extent %g: so near a perspective "
                "camera is degenerate; give a distance of at least %g",
                c->distance, extent, CAM_NEAR * extent);
        if (!(fabs((z0 - v->z) - c->distance) <= 1e-6 * c->distance))
            BAD(TA_SF_VIEW_Z,
                "view.z %g is so large that the camera distance %g is lost in its rounding "
                "(the eye is %g above the plane)",
                v->z, c->distance, z0 - v->z);
    }
#undef BAD
    return 0;
}

int ta_scene_set_settings(ta_scene *s, const struct ta_scene_settings *st, struct ta_error *err)
{
    const struct ta_logger *log = s ? &s->log : NULL;
    if (!s || !st)
        return ta_fail(err, log, TA_ERR_INVAL, "scene settings: NULL pointer");
    if (st->frames < 1 || st->frames > TA_MAX_FRAMES)
        return ta_fail(err, log, TA_ERR_RANGE, "frames must lie in 1..%d (got %d)",
                       TA_MAX_FRAMES, st->frames);
    if (st->width < 1 || st->width > TA_MAX_IMAGE_SIZE || st->height < 1 ||
        st->height > TA_MAX_IMAGE_SIZE)
        return ta_fail(err, log, TA_ERR_RANGE, "image size must lie in 1..%d (got %dx%d)",
                       TA_MAX_IMAGE_SIZE, st->width, st->height);
    if (st->loop != 0 && st->loop != 1)
        return ta_fail(err, log, TA_ERR_RANGE, "loop must be 0 or 1 (got %d)", st->loop);
    if (!ta_isfinite(st->view.x0) || !ta_isfinite(st->view.x1) || !ta_isfinite(st->view.y0) ||
        !ta_isfinite(st->view.y1) || !ta_isfinite(st->view.z) || !(st->view.x1 > st->view.x0) ||
        !(st->view.y1 > st->view.y0))
        return ta_fail(err, log, TA_ERR_RANGE,
                       "view window must be finite with x1 > x0 and y1 > y0");
    {
        const struct ta_camera *c = &st->camera;
        int k, ok = 1;
        for (k = 0; k < 3; k++)
            ok &= ta_isfinite(c->light[k]) && ta_isfinite(c->background[k]) &&
                  c->background[k] >= 0;
        if ((unsigned)c->kind > TA_CAMERA_SPHERE || (unsigned)c->projection > TA_PROJ_PERSPECTIVE)
            return ta_fail(err, log, TA_ERR_RANGE, "camera: unknown kind or projection");
        if (!(c->fov > 0 && c->fov < 170) || !(c->distance > 0 && c->distance < 1e6) ||
            !(c->radius > 0 && c->radius < 1e6) || (c->lit != 0 && c->lit != 1) ||
            !(c->ambient >= 0 && c->ambient <= 1) || !ok ||
            (c->lit && c->light[0] == 0 && c->light[1] == 0 && c->light[2] == 0))
            return ta_fail(err, log, TA_ERR_RANGE,
                           "camera: fov must lie in (0,170), distance and radius must be "
                           "positive, ambient in [0,1], light a non-zero finite direction");
    }
    {
        enum ta_settings_field f;
        char msg[300];
        if (ta_settings_check_camera(st, &f, msg, sizeof(msg)) < 0)
            return ta_fail(err, log, TA_ERR_RANGE, "%s", msg);
    }
    s->settings = *st;
    return 0;
}

int ta_scene_get_settings(const ta_scene *s, struct ta_scene_settings *st)
{
    if (!s || !st)
        return TA_ERR_INVAL;
    *st = s->settings;
    return 0;
}

double ta_scene_frame_time(const ta_scene *s, int i)
{
    int n;
    if (!s)
        return NAN;
    n = s->settings.frames;
    if (s->settings.loop)
        return (double)i / n;
    return n <= 1 ? 0.0 : (double)i / (n - 1);
}

static int effect_new(const struct ta_effect_def *d, struct ta_effect **out)
{
    struct ta_effect *e = calloc(1, sizeof(*e));
    size_t i;
    if (!e)
        return TA_ERR_NOMEM;
    e->def = d;
    e->values = calloc(d->info.nparams ? d->info.nparams : 1, sizeof(*e->values));
    if (!e->values) {
        free(e);
        return TA_ERR_NOMEM;
    }
    for (i = 0; i < d->info.nparams; i++) {
        const struct ta_param_def *pd = &d->info.params[i];
        memcpy(e->values[i].v, pd->def, sizeof(pd->def));
        if (pd->type == TA_PARAM_COLORS && pd->min >= 1) {
            /* Default palette: black to white (or black alone). */
            e->values[i].ncolors = pd->min > 2 ? (size_t)pd->min : (pd->max >= 2 ? 2 : 1);
            if (e->values[i].ncolors >= 2) {
                size_t k, nc = e->values[i].ncolors;
                for (k = 0; k < nc; k++)
                    e->values[i].colors[k][0] = e->values[i].colors[k][1] =
                        e->values[i].colors[k][2] = (double)k / (double)(nc - 1);
            }
        }
        ta_timefn_default(&e->values[i].fn);
        if (pd->type == TA_PARAM_TIMEFNS) {
            e->values[i].fns = calloc(TA_LIST_MAX, sizeof(*e->values[i].fns));
            if (!e->values[i].fns) {
                effect_free(e);
                return TA_ERR_NOMEM;
            }
        }
    }
    *out = e;
    return 0;
}

int ta_scene_add(ta_scene *s, const char *name, ta_effect **out, struct ta_error *err)
{
    const struct ta_effect_def *d;
    struct ta_effect *e;
    int r;
    if (out)
        *out = NULL;
    if (!s || !name)
        return ta_fail(err, s ? &s->log : NULL, TA_ERR_INVAL, "ta_scene_add: NULL argument");
    d = ta_effect_def_find(name);
    if (!d) {
        char h[320];
        ta_suggest_hint(effect_name_at, NULL, ta_effect_ndefs, name, h, sizeof(h));
        return ta_fail(err, &s->log, TA_ERR_NOTFOUND, "no effect named '%.64s'%s", name, h);
    }
    if (d->info.kind != TA_EFFECT_COLOR && s->n[d->info.kind] >= kind_max[d->info.kind])
        return ta_fail(err, &s->log, TA_ERR_LIMIT, "a scene holds at most %zu %s effects",
                       kind_max[d->info.kind], ta_effect_kind_name(d->info.kind));
    if ((r = effect_new(d, &e)) < 0)
        return ta_fail(err, &s->log, r, "out of memory adding effect '%s'", name);
    if (d->info.kind == TA_EFFECT_COLOR && s->n[TA_EFFECT_COLOR]) {
        effect_free(s->fx[TA_EFFECT_COLOR][0]);
        s->n[TA_EFFECT_COLOR] = 0;
    }
    s->fx[d->info.kind][s->n[d->info.kind]++] = e;
    if (out)
        *out = e;
    return 0;
}

size_t ta_scene_count(const ta_scene *s, enum ta_effect_kind kind)
{
    return s && (unsigned)kind < TA_EFFECT_KIND_COUNT ? s->n[kind] : 0;
}

ta_effect *ta_scene_get(const ta_scene *s, enum ta_effect_kind kind, size_t i)
{
    return s && (unsigned)kind < TA_EFFECT_KIND_COUNT && i < s->n[kind] ? s->fx[kind][i] : NULL;
}

const struct ta_effect_info *ta_effect_info_of(const ta_effect *e)
{
    return e ? &e->def->info : NULL;
}

int ta_effect_param_index(const struct ta_effect_def *d, const char *key)
{
    size_t i;
    for (i = 0; i < d->info.nparams; i++)
        if (!strcmp(d->info.params[i].key, key))
            return (int)i;
    return -1;
}

static int find_param(const ta_effect *e, const char *key, struct ta_error *err)
{
    char h[320];
    int i;
    if (!e || !key)
        return ta_fail(err, NULL, TA_ERR_INVAL, "effect parameter: NULL %s",
                       e ? "key" : "effect");
    if ((i = ta_effect_param_index(e->def, key)) >= 0)
        return i;
    ta_suggest_hint(param_key_at, e->def->info.params, e->def->info.nparams, key, h, sizeof(h));
    return ta_fail(err, NULL, TA_ERR_NOTFOUND, "effect '%s' has no parameter '%.64s'%s",
                   e->def->info.name, key, h);
}

static int check_range(const ta_effect *e, const struct ta_param_def *pd, double v,
                       struct ta_error *err)
{
    if (!ta_isfinite(v))
        return ta_fail(err, NULL, TA_ERR_RANGE, "%s.%s: value must be a finite number",
                       e->def->info.name, pd->key);
    if (v < pd->min || v > pd->max)
        return ta_fail(err, NULL, TA_ERR_RANGE, "%s.%s must lie in [%g, %g] (got %g)",
                       e->def->info.name, pd->key, pd->min, pd->max, v);
    return 0;
}

int ta_effect_set_float(ta_effect *e, const char *key, double v, struct ta_error *err)
{
    int i = find_param(e, key, err), r;
    const struct ta_param_def *pd;
    if (i < 0)
        return i;
    pd = &e->def->info.params[i];
    switch (pd->type) {
    case TA_PARAM_FLOAT:
        break;
    case TA_PARAM_INT:
    case TA_PARAM_BOOL:
        if (ta_isfinite(v) && v != floor(v))
            return ta_fail(err, NULL, TA_ERR_TYPE, "%s.%s must be an integer (got %g)",
                           e->def->info.name, key, v);
        break;
    default:
        return ta_fail(err, NULL, TA_ERR_TYPE, "%s.%s is not a number parameter",
                       e->def->info.name, key);
    }
    if ((r = check_range(e, pd, v, err)) < 0)
        return r;
    e->values[i].v[0] = v;
    e->values[i].bound = 0;
    return 0;
}

int ta_effect_set_int(ta_effect *e, const char *key, long v, struct ta_error *err)
{
    return ta_effect_set_float(e, key, (double)v, err);
}

int ta_effect_set_vec3(ta_effect *e, const char *key, const double v[3], struct ta_error *err)
{
    int i = find_param(e, key, err), r, k;
    const struct ta_param_def *pd;
    if (i < 0)
        return i;
    pd = &e->def->info.params[i];
    if (!v)
        return ta_fail(err, NULL, TA_ERR_INVAL, "%s.%s: NULL vector", e->def->info.name, key);
    if (pd->type != TA_PARAM_VEC3)
        return ta_fail(err, NULL, TA_ERR_TYPE, "%s.%s is not a vector parameter",
                       e->def->info.name, key);
    for (k = 0; k < 3; k++)
        if ((r = check_range(e, pd, v[k], err)) < 0)
            return r;
    memcpy(e->values[i].v, v, 3 * sizeof(*v));
    return 0;
}

int ta_effect_set_enum(ta_effect *e, const char *key, const char *name, struct ta_error *err)
{
    int i = find_param(e, key, err), k;
    const struct ta_param_def *pd;
    if (i < 0)
        return i;
    pd = &e->def->info.params[i];
    if (pd->type != TA_PARAM_ENUM)
        return ta_fail(err, NULL, TA_ERR_TYPE, "%s.%s is not a choice parameter",
                       e->def->info.name, key);
    if (!name)
        return ta_fail(err, NULL, TA_ERR_INVAL, "%s.%s: NULL name", e->def->info.name, key);
    for (k = 0; pd->enums[k]; k++) {
        if (!strcmp(pd->enums[k], name)) {
            e->values[i].v[0] = k;
            return 0;
        }
    }
    {
        char h[320];
        ta_suggest_hint(enum_name_at, pd->enums, (size_t)k, name, h, sizeof(h));
        return ta_fail(err, NULL, TA_ERR_NOTFOUND, "%s.%s: unknown choice '%.64s'%s",
                       e->def->info.name, key, name, h);
    }
}

int ta_effect_set_colors(ta_effect *e, const char *key, size_t n, const double (*rgb)[3],
                         struct ta_error *err)
{
    int i = find_param(e, key, err);
    size_t k;
    const struct ta_param_def *pd;
    if (i < 0)
        return i;
    pd = &e->def->info.params[i];
    if (pd->type != TA_PARAM_COLORS)
        return ta_fail(err, NULL, TA_ERR_TYPE, "%s.%s is not a colour list",
                       e->def->info.name, key);
    if (!rgb && n)
        return ta_fail(err, NULL, TA_ERR_INVAL, "%s.%s: NULL colour array for %zu colours",
                       e->def->info.name, key, n);
    if (n < (size_t)pd->min || n > (size_t)pd->max)
        return ta_fail(err, NULL, TA_ERR_RANGE, "%s.%s needs %g to %g colours (got %zu)",
                       e->def->info.name, key, pd->min, pd->max, n);
    for (k = 0; k < n; k++) {
        int c;
        for (c = 0; c < 3; c++)
            if (!ta_isfinite(rgb[k][c]) || rgb[k][c] < 0 || rgb[k][c] > 64)
                return ta_fail(err, NULL, TA_ERR_RANGE,
                               "%s.%s: colour %zu must have finite components in [0, 64]",
                               e->def->info.name, key, k);
    }
    memcpy(e->values[i].colors, rgb, n * sizeof(*rgb));
    e->values[i].ncolors = n;
    return 0;
}

static int param_of_type(ta_effect *e, const char *key, enum ta_param_type type,
                         const char *what, struct ta_error *err)
{
    int i = find_param(e, key, err);
    if (i < 0)
        return i;
    if (e->def->info.params[i].type != type)
        return ta_fail(err, NULL, TA_ERR_TYPE, "%s.%s is not %s", e->def->info.name, key, what);
    return i;
}

int ta_effect_set_floats(ta_effect *e, const char *key, size_t n, const double *v,
                         struct ta_error *err)
{
    int i = param_of_type(e, key, TA_PARAM_FLOATS, "a list of numbers", err), r;
    size_t k;
    if (i < 0)
        return i;
    if (n && !v)
        return ta_fail(err, NULL, TA_ERR_INVAL, "%s.%s: NULL number array for %zu numbers",
                       e->def->info.name, key, n);
    if (n > TA_LIST_MAX)
        return ta_fail(err, NULL, TA_ERR_RANGE, "%s.%s holds at most %d numbers (got %zu)",
                       e->def->info.name, key, TA_LIST_MAX, n);
    for (k = 0; k < n; k++)
        if ((r = check_range(e, &e->def->info.params[i], v[k], err)) < 0)
            return r;
    if (n)
        memcpy(e->values[i].list, v, n * sizeof(*v));
    e->values[i].nlist = n;
    return 0;
}

int ta_effect_set_timefn(ta_effect *e, const char *key, const struct ta_timefn *f,
                         struct ta_error *err)
{
    int i = param_of_type(e, key, TA_PARAM_TIMEFN, "a time function", err), r;
    if (i < 0)
        return i;
    if (!f)
        return ta_fail(err, NULL, TA_ERR_INVAL, "%s.%s: NULL time function", e->def->info.name, key);
    if ((r = ta_timefn_check(f, err)) < 0)
        return r;
    e->values[i].fn = *f;
    return 0;
}

int ta_effect_set_timefns(ta_effect *e, const char *key, size_t n, const struct ta_timefn *f,
                          struct ta_error *err)
{
    int i = param_of_type(e, key, TA_PARAM_TIMEFNS, "a list of time functions", err), r;
    size_t k;
    if (i < 0)
        return i;
    if (n && !f)
        return ta_fail(err, NULL, TA_ERR_INVAL,
                       "%s.%s: NULL time function array for %zu functions", e->def->info.name,
                       key, n);
    if (n > TA_LIST_MAX)
        return ta_fail(err, NULL, TA_ERR_RANGE, "%s.%s holds at most %d time functions (got %zu)",
                       e->def->info.name, key, TA_LIST_MAX, n);
    for (k = 0; k < n; k++)
        if ((r = ta_timefn_check(&f[k], err)) < 0)
            return r;
    if (n)
        memcpy(e->values[i].fns, f, n * sizeof(*f));
    e->values[i].nlist = n;
    return 0;
}

int ta_effect_bind(ta_effect *e, const char *key, const struct ta_binding *b,
                   struct ta_error *err)
{
    int i = find_param(e, key, err), r;
    const struct ta_param_def *pd;
    if (i < 0)
        return i;
    pd = &e->def->info.params[i];
    if (!b)
        return ta_fail(err, NULL, TA_ERR_INVAL, "%s.%s: NULL binding", e->def->info.name, key);
    if (pd->type != TA_PARAM_FLOAT)
        return ta_fail(err, NULL, TA_ERR_TYPE, "%s.%s cannot change over time",
                       e->def->info.name, key);
    if (e->values[i].exposed[0])
        return ta_fail(err, NULL, TA_ERR_STATE, "%s.%s is exposed as a parameter and cannot change "
                       "over time", e->def->info.name, key);
    if (!ta_isfinite(b->a) || !ta_isfinite(b->b))
        return ta_fail(err, NULL, TA_ERR_RANGE, "%s.%s: a and b must be finite",
                       e->def->info.name, key);
    if ((r = ta_timefn_check(&b->f, err)) < 0)
        return r;
    /* f(t) lies in [0,1], so the value lies between a and a + b. */
    if ((r = check_range(e, pd, b->a, err)) < 0 || (r = check_range(e, pd, b->a + b->b, err)) < 0)
        return r;
    e->values[i].bind = *b;
    e->values[i].bound = 1;
    e->values[i].v[0] = b->a + b->b * ta_timefn_eval(&b->f, 0);
    return 0;
}

int ta_effect_expose(ta_effect *e, const char *key, const char *name, struct ta_error *err)
{
    int i = param_of_type(e, key, TA_PARAM_FLOAT, "a number parameter", err);
    size_t n;
    if (i < 0)
        return i;
    if (!name)
        return ta_fail(err, NULL, TA_ERR_INVAL, "%s.%s: NULL parameter name", e->def->info.name, key);
    if (!ta_is_ident(name, 31))
        return ta_fail(err, NULL, TA_ERR_INVAL,
                       "%s.%s: a parameter name is a letter followed by up to 30 letters, digits "
                       "or '_'", e->def->info.name, key);
    n = strlen(name);
    if (e->values[i].bound)
        return ta_fail(err, NULL, TA_ERR_STATE, "%s.%s changes over time and cannot be exposed",
                       e->def->info.name, key);
    memcpy(e->values[i].exposed, name, n + 1);
    return 0;
}

int ta_effect_get_float(const ta_effect *e, const char *key, double *v)
{
    int i = find_param(e, key, NULL);
    if (i < 0)
        return i;
    if (!v)
        return TA_ERR_INVAL;
    *v = e->values[i].v[0];
    return 0;
}

int ta_effect_get_vec3(const ta_effect *e, const char *key, double v[3])
{
    int i = find_param(e, key, NULL);
    if (i < 0)
        return i;
    if (!v || e->def->info.params[i].type != TA_PARAM_VEC3)
        return TA_ERR_INVAL;
    memcpy(v, e->values[i].v, 3 * sizeof(*v));
    return 0;
}
