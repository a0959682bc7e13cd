/*
 * scene.h: the scene model and the effect registry.
 *
 * A scene is evaluated at a point P and a time ntime as
 *     P'  = motion_m(... motion_1(P))                 (paper sec. 2.1)
 *     q   = sum_i weight_i * base_i(P')               (eq. 1-2)
 *     v   = shape_k(... shape_1(q))                   (eq. 3-4)
 *     rgb = color(v)                                  (sec. 2.3)
 * Each stage is an instance of a registered effect: a name, a kind and a
 * table of typed parameters with defaults and ranges. Any float parameter
 * can instead be bound to a function of time, value(t) = a + b * f(t)
 * (eq. 2 and 4); every base effect has a float parameter `weight`.
 * Without a colour map the colour is grey (v, v, v).
 *
 * Lifetime: a scene owns its effect instances; `ta_effect` handles stay
 * valid until the scene is destroyed. A scene is not thread-safe while it
 * is being changed; programs built from it (prog.h) are independent of it.
 */
#ifndef TEXANIM_SCENE_H
#define TEXANIM_SCENE_H

#include <stddef.h>

#include "texanim/common.h"
#include "texanim/timefn.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ta_scene ta_scene;
typedef struct ta_effect ta_effect;

enum ta_effect_kind {
    TA_EFFECT_BASE = 0,  /* a texture term: point -> value (usually in [0,1]) */
    TA_EFFECT_MOTION,    /* point -> moved point, applied before the base */
    TA_EFFECT_SHAPE,     /* value -> value, applied after the sum of the terms */
    TA_EFFECT_COLOR,     /* value -> linear RGB colour */
    TA_EFFECT_KIND_COUNT
};

enum ta_param_type {
    TA_PARAM_FLOAT = 0, /* a real number; may be bound to time */
    TA_PARAM_INT,       /* an integer (stored as a double with no fraction) */
    TA_PARAM_BOOL,      /* 0 or 1 */
    TA_PARAM_VEC3,      /* three reals */
    TA_PARAM_ENUM,      /* one of a list of names, stored as its index */
    TA_PARAM_COLORS,    /* a list of linear RGB colours (count in [min, max]) */
    TA_PARAM_FLOATS,    /* a list of 0..TA_LIST_MAX reals, each in [min, max] */
    TA_PARAM_TIMEFN,    /* one time function (default: identity) */
    TA_PARAM_TIMEFNS,   /* a list of 0..TA_LIST_MAX time functions */
};

#define TA_LIST_MAX 64

/* One parameter of an effect. For VEC3 the default is def[0..2] and the
 * range applies to each component. For ENUM, `enums` is a NULL-terminated
 * list of names and def[0] the index of the default. For COLORS, min and max
 * bound the number of colours and the default is the effect's own. */
struct ta_param_def {
    const char *key;
    enum ta_param_type type;
    double def[3];
    double min, max;
    const char *doc;
    const char *const *enums;
};

/* The public description of an effect. */
struct ta_effect_info {
    const char *name;
    enum ta_effect_kind kind;
    const char *doc;
    size_t nparams;
    const struct ta_param_def *params;
};

/* The registry: effects in a fixed order. */
TA_API size_t ta_effect_count(void);
TA_API const struct ta_effect_info *ta_effect_info_get(size_t index);
TA_API const struct ta_effect_info *ta_effect_info_find(const char *name);
TA_API const char *ta_effect_kind_name(enum ta_effect_kind kind);

/* The view the reference renderer and the emitted reference scenes use:
 * an orthographic view of the plane z = `z`, window [x0,x1] x [y0,y1].
 * Pixel (i, j) of a W x H image, i from the left and j from the top, is
 * sampled at its centre: x = x0 + (i + 0.5) (x1 - x0) / W,
 * y = y1 - (j + 0.5) (y1 - y0) / H. */
struct ta_view {
    double x0, x1, y0, y1, z;
};

/* The camera of the C reference renderer (and of the emitted reference
 * scenes). A plane camera looks down -z at the plane z = view.z; a sphere
 * camera looks at a sphere of `radius` at the origin. Orthographic views
 * show the window of `view` (for a sphere, the window frames the sphere);
 * perspective views put the eye at (0, 0, view.z + distance) looking down
 * -z with a horizontal field of view of `fov` degrees. Pixels where the
 * view misses the sphere get `background`. With `lit`, the colour is
 * multiplied by ambient + (1 - ambient) * max(0, N . L) for the unit light
 * direction `light` (Lambert), N the surface normal. */
enum ta_camera_kind { TA_CAMERA_PLANE = 0, TA_CAMERA_SPHERE };
enum ta_projection { TA_PROJ_ORTHOGRAPHIC = 0, TA_PROJ_PERSPECTIVE };

struct ta_camera {
    enum ta_camera_kind kind;         /* default plane */
    enum ta_projection projection;    /* default orthographic */
    double fov;                       /* degrees, (0, 170); default 40 */
    double distance;                  /* > 0; default 4 */
    double radius;                    /* sphere radius > 0; default 1 */
    int lit;                          /* 0 or 1; default 0 */
    double light[3];                  /* default (-1, 1, 1), normalised when used */
    double ambient;                   /* [0,1]; default 0.1 */
    double background[3];             /* default black */
};

/* Scene-wide settings. Frame i of N has ntime = i / (N - 1) (0 for N = 1),
 * or i / N when `loop` is set. */
struct ta_scene_settings {
    int frames;           /* 1..TA_MAX_FRAMES; default 16 */
    int width, height;    /* 1..TA_MAX_IMAGE_SIZE; default 256 x 256 */
    int loop;             /* 0 or 1 */
    struct ta_view view;  /* default: x and y in [-1,1], z = 0 */
    struct ta_camera camera;
};

#define TA_MAX_FRAMES 100000
#define TA_MAX_IMAGE_SIZE 16384
#define TA_MAX_MOTIONS 32
#define TA_MAX_SHAPES 32
#define TA_MAX_TERMS 8

struct ta_scene_params {
    struct ta_logger log;
};
TA_API void ta_scene_params_default(struct ta_scene_params *p);
TA_API void ta_scene_settings_default(struct ta_scene_settings *s);

/* Creates an empty scene (default settings, no effects). p may be NULL. */
TA_API int ta_scene_create(ta_scene **out, const struct ta_scene_params *p);
/* Destroys *s (accepts *s == NULL) and sets *s to NULL. */
TA_API void ta_scene_destroy(ta_scene **s);

TA_API int ta_scene_set_settings(ta_scene *s, const struct ta_scene_settings *st,
                                 struct ta_error *err);
TA_API int ta_scene_get_settings(const ta_scene *s, struct ta_scene_settings *st);
/* The ntime of frame `i` under the scene's settings (frames and loop). */
TA_API double ta_scene_frame_time(const ta_scene *s, int i);

/* Adds an instance of the named effect with its default parameters. A base
 * effect adds a term to the sum, a motion or shape is pushed on top of its
 * stack, and a colour effect replaces the scene's colour map. `out` may be
 * NULL. Fails with TA_ERR_LIMIT past TA_MAX_TERMS, TA_MAX_MOTIONS or
 * TA_MAX_SHAPES. */
TA_API int ta_scene_add(ta_scene *s, const char *effect, ta_effect **out, struct ta_error *err);

/* The effects of a scene of one kind, in order (the colour map: 0 or 1). */
TA_API size_t ta_scene_count(const ta_scene *s, enum ta_effect_kind kind);
TA_API ta_effect *ta_scene_get(const ta_scene *s, enum ta_effect_kind kind, size_t i);

TA_API const struct ta_effect_info *ta_effect_info_of(const ta_effect *e);

/* Parameter setters. Each checks the key, the type and the range; on
 * failure the instance is unchanged. INT and BOOL take set_float with an
 * integral value (or set_int). */
TA_API int ta_effect_set_float(ta_effect *e, const char *key, double v, struct ta_error *err);
TA_API int ta_effect_set_int(ta_effect *e, const char *key, long v, struct ta_error *err);
TA_API int ta_effect_set_vec3(ta_effect *e, const char *key, const double v[3], struct ta_error *err);
TA_API int ta_effect_set_enum(ta_effect *e, const char *key, const char *name, struct ta_error *err);
TA_API int ta_effect_set_colors(ta_effect *e, const char *key, size_t n, const double (*rgb)[3],
                                struct ta_error *err);
TA_API int ta_effect_set_floats(ta_effect *e, const char *key, size_t n, const double *v,
                                struct ta_error *err);
TA_API int ta_effect_set_timefn(ta_effect *e, const char *key, const struct ta_timefn *f,
                                struct ta_error *err);
TA_API int ta_effect_set_timefns(ta_effect *e, const char *key, size_t n,
                                 const struct ta_timefn *f, struct ta_error *err);

/* A float parameter bound to time: value(ntime) = a + b * f(ntime). */
struct ta_binding {
    double a, b;
    struct ta_timefn f;
};
/* Binds a FLOAT parameter; the range is checked at both ends (f(t) in [0,1]
 * makes the value lie between a + b*min f and a + b*max f). */
TA_API int ta_effect_bind(ta_effect *e, const char *key, const struct ta_binding *b,
                          struct ta_error *err);

/* Makes a FLOAT parameter a parameter of the generated code: an argument
 * of the RSL shader and a #declare of the POV-Ray scene, with the
 * parameter's current value as its default, so it can be changed without
 * generating the code again. `name` ([A-Za-z][A-Za-z0-9_]*, at most 31
 * characters) names it in the program (two effects exposing the same name
 * share one parameter); the emitted identifier comes from the emitter's
 * name allocator. An exposed parameter cannot also be bound to time
 * (TA_ERR_STATE); the C reference evaluates it at its default. */
TA_API int ta_effect_expose(ta_effect *e, const char *key, const char *name, struct ta_error *err);

/* Getters (for tools and tests). */
TA_API int ta_effect_get_float(const ta_effect *e, const char *key, double *v);
TA_API int ta_effect_get_vec3(const ta_effect *e, const char *key, double v[3]);

#ifdef __cplusplus
}
#endif

#endif /* TEXANIM_SCENE_H */
