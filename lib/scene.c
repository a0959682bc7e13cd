/*
 * scene.c: scenes, effect instances and their parameters.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "effect.h"
#include "internal.h"

struct ta_scene {
    struct ta_logger log;
    struct ta_scene_settings settings;
    struct ta_effect *base;
    struct ta_effect *color;
    struct ta_effect *motions[TA_MAX_MOTIONS];
    size_t nmotions;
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

const char *ta_effect_kind_name(enum ta_effect_kind kind)
{
    switch (kind) {
    case TA_EFFECT_BASE: return "base";
    case TA_EFFECT_MOTION: return "motion";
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
    if (!e)
        return;
    free(e->values);
    free(e);
}

void ta_scene_destroy(ta_scene **ps)
{
    size_t i;
    ta_scene *s;
    if (!ps || !*ps)
        return;
    s = *ps;
    effect_free(s->base);
    effect_free(s->color);
    for (i = 0; i < s->nmotions; i++)
        effect_free(s->motions[i]);
    free(s);
    *ps = NULL;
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
        if (pd->type == TA_PARAM_COLORS) {
            /* Default palette: black to white. */
            e->values[i].ncolors = 2;
            e->values[i].colors[1][0] = e->values[i].colors[1][1] = e->values[i].colors[1][2] = 1;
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
    if (!d)
        return ta_fail(err, &s->log, TA_ERR_NOTFOUND, "no effect named '%s'", name);
    if (d->info.kind == TA_EFFECT_MOTION && s->nmotions >= TA_MAX_MOTIONS)
        return ta_fail(err, &s->log, TA_ERR_LIMIT, "a scene holds at most %d motions",
                       TA_MAX_MOTIONS);
    if ((r = effect_new(d, &e)) < 0)
        return ta_fail(err, &s->log, r, "out of memory adding effect '%s'", name);
    switch (d->info.kind) {
    case TA_EFFECT_BASE:
        effect_free(s->base);
        s->base = e;
        break;
    case TA_EFFECT_COLOR:
        effect_free(s->color);
        s->color = e;
        break;
    default:
        s->motions[s->nmotions++] = e;
        break;
    }
    if (out)
        *out = e;
    return 0;
}

ta_effect *ta_scene_base(const ta_scene *s)
{
    return s ? s->base : NULL;
}

ta_effect *ta_scene_color(const ta_scene *s)
{
    return s ? s->color : NULL;
}

size_t ta_scene_motion_count(const ta_scene *s)
{
    return s ? s->nmotions : 0;
}

ta_effect *ta_scene_motion(const ta_scene *s, size_t i)
{
    return s && i < s->nmotions ? s->motions[i] : NULL;
}

const struct ta_effect_info *ta_effect_info_of(const ta_effect *e)
{
    return e ? &e->def->info : NULL;
}

static int find_param(const ta_effect *e, const char *key, struct ta_error *err)
{
    size_t i;
    if (!e || !key)
        return ta_fail(err, NULL, TA_ERR_INVAL, "effect parameter: NULL argument");
    for (i = 0; i < e->def->info.nparams; i++)
        if (!strcmp(e->def->info.params[i].key, key))
            return (int)i;
    return ta_fail(err, NULL, TA_ERR_NOTFOUND, "effect '%s' has no parameter '%s'",
                   e->def->info.name, key);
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
    return ta_fail(err, NULL, TA_ERR_NOTFOUND, "%s.%s: unknown choice '%s'", e->def->info.name,
                   key, name);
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
    if (!rgb || n < (size_t)pd->min || n > (size_t)pd->max)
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
