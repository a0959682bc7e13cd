/*
 * effect.h: effect descriptors, instances and the lowering context.
 */
#ifndef TA_EFFECT_H
#define TA_EFFECT_H

#include <stdint.h>

#include "internal.h"
#include "ir.h"
#include "texanim/scene.h"
#include "texanim/spline.h"

struct ta_lower;
struct ta_effect;

/* Lowering hook: appends IR for one instance. For a base effect `in` is
 * the (moved) point and *out the scalar value; for a motion `in` and *out
 * are points; for a colour map `in` is the value and *out the colour.
 * Returns 0 or a negative error (with ta_lower_fail). */
typedef int (*ta_lower_fn)(struct ta_lower *L, const struct ta_effect *e, uint32_t in,
                           uint32_t *out);

/* Check hook: what a per-parameter range cannot say, on the parameters
 * together (remap's lo below hi, palettes of one size, a bound evolve in a
 * looping scene). Returns 0, or a negative error made with ta_lower_fail
 * and *param set to the index of the parameter at fault (-1: the effect as
 * a whole). L->ir is NULL: the loader runs it on each effect as it is read,
 * so that the error names the effect's place in the file, and
 * ta_prog_create runs it before lowering (lower then assumes it passed). */
typedef int (*ta_check_fn)(struct ta_lower *L, const struct ta_effect *e, int *param);

struct ta_effect_def {
    struct ta_effect_info info;
    ta_lower_fn lower;
    ta_check_fn check; /* NULL: nothing to check */
};

/* One parameter value of an instance. */
struct ta_pvalue {
    double v[3];
    int bound;                 /* FLOAT only: value(t) = bind.a + bind.b * f(t) */
    struct ta_binding bind;
    size_t ncolors;            /* COLORS only */
    double colors[TA_PALETTE_MAX][3];
    size_t nlist;              /* FLOATS and TIMEFNS */
    double list[TA_LIST_MAX];
    struct ta_timefn fn;       /* TIMEFN */
    struct ta_timefn *fns;     /* TIMEFNS: TA_LIST_MAX entries, allocated */
    char exposed[32];          /* FLOAT: the program parameter it is exposed as, or "" */
};

struct ta_effect {
    const struct ta_effect_def *def;
    struct ta_pvalue *values;  /* def->info.nparams entries */
};

/* The registry (effects/registry.c). */
extern const struct ta_effect_def *const ta_effect_defs[];
extern const size_t ta_effect_ndefs;
const struct ta_effect_def *ta_effect_def_find(const char *name);

/* Lowering context. */
struct ta_lower {
    struct ta_ir *ir;
    struct ta_error *err;
    const struct ta_logger *log;
    int loop;  /* the scene loops: time-dependent parts must be periodic in ntime */
    double pixel; /* > 0: the pixel footprint in scene units (octave cut); 0: full detail */
    struct ta_prog *prog; /* receives exposed parameters */
};

/* The largest magnitude a FLOAT parameter takes over time (|v|, or
 * max(|a|, |a + b|) when bound). */
double ta_effect_max_abs(const struct ta_effect *e, size_t idx);
/* Finds a parameter index by key (or -1). */
int ta_effect_param_index(const struct ta_effect_def *d, const char *key);
/* Geometry helpers for lowering (plain C, on constants): u = v/|v| (fb when
 * v is zero), computed without overflow; and an orthonormal frame (e1, e2)
 * perpendicular to the unit vector a, with (e1, e2, a) right-handed: e1 is
 * the coordinate axis with the smallest |a_k| (the first on a tie) made
 * perpendicular to a, e2 = a x e1. */
void ta_unit3(const double v[3], const double fb[3], double u[3]);
void ta_frame3(const double a[3], double e1[3], double e2[3]);
/* The NTIME node. */
uint32_t ta_lower_ntime(struct ta_lower *L);

/* A FLOAT/INT/BOOL/ENUM parameter as an IR node: a constant, or the
 * expression a + b * f(clamp(ntime, 0, 1)) when bound. */
uint32_t ta_lower_param(struct ta_lower *L, const struct ta_effect *e, size_t idx);
/* A VEC3 parameter as a constant vector node. */
uint32_t ta_lower_vec3(struct ta_lower *L, const struct ta_effect *e, size_t idx);
/* The plain value of a parameter (its constant; `a + b*f(0)` when bound). */
double ta_effect_value(const struct ta_effect *e, size_t idx);
/* The IR of f(u) for a time function, where u = clamp(ntime, 0, 1); in a
 * looping scene u = 0.5 - 0.5 cos(2 pi ntime), so that f(u) at ntime 0
 * and 1 agree. */
uint32_t ta_lower_timefn(struct ta_lower *L, const struct ta_timefn *f);

/* The fourth coordinate of an evolving noise texture, from its evolve
 * parameter (index evolve_idx): returns 0 when the texture is 3-D (evolve 0,
 * unbound), or 1 with *w = evolve * ntime and *wp = 0 (the lattice's w
 * period). In a looping scene evolve is rounded to a whole number E >= 1,
 * *w = E * ntime and *wp = E; a bound evolve is then refused with
 * TA_ERR_UNSUPPORTED (it must set a constant period) and a message naming
 * the effect. */
int ta_lower_evolve(struct ta_lower *L, const struct ta_effect *e, size_t evolve_idx, uint32_t *w,
                    int *wp);
/* The scaled point scale * in + offset of a noise texture (scale_idx a FLOAT
 * parameter, offset_idx a VEC3). */
uint32_t ta_lower_point(struct ta_lower *L, const struct ta_effect *e, uint32_t in, size_t scale_idx,
                        size_t offset_idx);
/* Flags of ta_lower_fractal. */
enum {
    TA_FRACTAL_TURB = 1,      /* turbulence (TURB/TURB4) instead of fbm (FBM/FBM4) */
    TA_FRACTAL_WHOLE_LAC = 2, /* the lacunarity is a whole-number constant: never round it */
};
/* A fractal sum at the point q: 3-D (FBM or TURB) when w is 0, else 4-D
 * (FBM4 or TURB4) at w with w period wp (from ta_lower_evolve). A 4-D sum in
 * a looping scene rounds the lacunarity to a whole number (floor(l + 0.5)),
 * so that every octave's w is periodic too, unless TA_FRACTAL_WHOLE_LAC. */
/* `freq` is the largest factor by which the fractal's input q scales the
 * point (e.g. the effect's scale): with a pixel footprint set (L->pixel > 0)
 * octaves whose lattice cells fall below 1.5 pixels are faded out and cut
 * (turbulence keeps the mean of the octaves cut). */
uint32_t ta_lower_fractal(struct ta_lower *L, uint32_t q, uint32_t w, int wp, double freq,
                          uint32_t octaves,
                          uint32_t lacunarity, uint32_t gain, int32_t seed, int flags);

int ta_lower_fail(struct ta_lower *L, int code, const char *fmt, ...) TA_PRINTF(3, 4);

/* Runs e's check hook (if any) for a scene that loops (loop 1) or not; on
 * failure err holds the message, log (may be NULL) has it logged and
 * *param (may be NULL) names the parameter at fault (an index, or -1). */
int ta_effect_check(const struct ta_effect *e, int loop, struct ta_error *err,
                    const struct ta_logger *log, int *param);
/* The shared check of an evolve parameter (ta_lower_evolve): in a looping
 * scene it must not be bound to time. */
int ta_check_evolve(struct ta_lower *L, const struct ta_effect *e, size_t evolve_idx, int *param);

#endif /* TA_EFFECT_H */
