/*
 * prog.h: programs (the lowered, folded IR of a scene), evaluation and the
 * C reference renderer.
 *
 * A program is built from a scene once and is then immutable: any number of
 * threads may evaluate one program at the same time. Evaluation runs the IR
 * over blocks of points (structure of arrays); values that depend only on
 * time are computed once per call. The double-precision evaluation is the
 * reference every backend is compared against; the float one is for speed.
 *
 * Colours are linear RGB. Values are not clamped unless the scene says so.
 */
#ifndef TEXANIM_PROG_H
#define TEXANIM_PROG_H

#include <stddef.h>

#include "texanim/common.h"
#include "texanim/scene.h"
#include "texanim/spline.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ta_prog ta_prog;

/* How much detail a program models. FOOTPRINT stops adding fractal octaves
 * whose lattice cells are smaller than the pixels of the scene's camera and
 * image size: full weight down to 1.5 pixels, faded to 0 over the next
 * octave; turbulence adds the mean of the octaves it cuts (|noise| does not
 * average to 0). The same in the C reference and in every emitted shader:
 * detail finer than a pixel only aliases. */
enum ta_detail {
    TA_DETAIL_FULL = 0,
    TA_DETAIL_FOOTPRINT,
};

struct ta_prog_params {
    struct ta_logger log;
    enum ta_detail detail;  /* default TA_DETAIL_FULL */
};
TA_API void ta_prog_params_default(struct ta_prog_params *p);

/* Lowers a scene into a program; constant subexpressions are folded and
 * nodes that do not reach an output are pruned. p may be NULL. */
TA_API int ta_prog_create(ta_prog **out, const ta_scene *s, const struct ta_prog_params *p,
                          struct ta_error *err);
/* A copy of `in` with ntime fixed to `ntime`: everything that depends only
 * on time becomes a constant, and what no longer reaches an output is
 * pruned. Evaluating the result at any ntime equals evaluating `in` at
 * `ntime`. */
TA_API int ta_prog_fold(ta_prog **out, const ta_prog *in, double ntime, struct ta_error *err);
TA_API void ta_prog_destroy(ta_prog **p);

/* Number of IR nodes (for tests and tools). */
TA_API size_t ta_prog_size(const ta_prog *p);
/* Whether the program still reads ntime. */
TA_API int ta_prog_uses_time(const ta_prog *p);
/* The scene settings the program was built with. */
TA_API void ta_prog_settings(const ta_prog *p, struct ta_scene_settings *st);

/* Room in struct ta_prog_stats for per-op counts: at least the library's
 * op count (checked when the library is built). Raising it changes the
 * size of the struct. */
#define TA_PROG_STATS_MAX_OPS 128

/* Facts about a program, for tools (see ta_prog_stats). */
struct ta_prog_stats {
    size_t nodes;         /* IR nodes (ta_prog_size()) */
    size_t varying;       /* nodes that depend on the point */
    /* Of the varying nodes (a noise of a uniform argument is computed once
     * per call, not per point): */
    size_t noise_calls;   /* lattice noise evaluations per point: each 3-D, 4-D or
                             signed noise counts 1, a vector noise 3, a fractal sum
                             its octave count rounded up */
    size_t open_octaves;  /* fractal sums whose octave count is not a constant (it
                             changes with ntime: fold the program first); they are
                             not in noise_calls or octaves */
    double octaves;       /* the largest constant octave count of a fractal sum
                             (0 when none) */
    int uses_time;        /* ta_prog_uses_time() */
    /* The colour map, when the colour output is one colour spline of the
     * value output over constant knots (a palette; fold the program first
     * when its colours change with ntime): */
    int color_map;        /* its basis (enum ta_spline_basis), or -1 when the colour
                             is not such a spline (then the knot fields are 0) */
    size_t color_nknots;  /* its knot count */
    double color_knots[TA_SPLINE_MAX_KNOTS][3]; /* its knots, linear RGB */
    /* Node count per IR op: ops[k] for the op named ta_prog_op_name(k);
     * entries from nops on are 0. */
    size_t nops;          /* the library's op count */
    size_t ops[TA_PROG_STATS_MAX_OPS];
};
/* Fills *st with the facts about p. Returns 0, or TA_ERR_INVAL when p or
 * st is NULL (st is then untouched). */
TA_API int ta_prog_stats(const ta_prog *p, struct ta_prog_stats *st);
/* The name of IR op k (as the "ir" emitter prints it), for k below
 * struct ta_prog_stats.nops; NULL otherwise. Static storage. */
TA_API const char *ta_prog_op_name(size_t k);

/* The program's exposed parameters (ta_effect_expose(), or `expose:` in a
 * scene file), in a fixed order: the count, and entry `index` (0, or
 * TA_ERR_INVAL for a NULL argument or an index past the end). `name` is
 * owned by the program; the C evaluators use `def`. */
struct ta_prog_param_info {
    const char *name;  /* as exposed, e.g. "fbm_gain" */
    double def;        /* the default: the value in the scene */
    double min, max;   /* the parameter's range from the effect descriptor */
};
TA_API size_t ta_prog_param_count(const ta_prog *p);
TA_API int ta_prog_param_info(const ta_prog *p, size_t index, struct ta_prog_param_info *out);

/* Evaluates n points (x[i], y[i], z[i]) at `ntime` into linear RGB.
 * Output arrays may be NULL when not wanted; `value` (the scalar texture
 * value before the colour map) likewise. Returns 0 or TA_ERR_INVAL
 * (NULL program, NULL inputs with n > 0, non-finite ntime) or TA_ERR_NOMEM. */
TA_API int ta_eval(const ta_prog *p, double ntime, size_t n,
                   const double *x, const double *y, const double *z,
                   double *r, double *g, double *b, double *value);
TA_API int ta_evalf(const ta_prog *p, float ntime, size_t n,
                    const float *x, const float *y, const float *z,
                    float *r, float *g, float *b, float *value);

/* The C reference renderer: rows [row0, row1) of a width x height image of
 * the view (see struct ta_view for the pixel-centre mapping) at `ntime`,
 * written as interleaved RGB doubles, 3 * width values per row, starting
 * at `rgb` for row0. */
TA_API int ta_render_rows(const ta_prog *p, double ntime, const struct ta_view *view,
                          int width, int height, int row0, int row1, double *rgb);
TA_API int ta_render_rowsf(const ta_prog *p, double ntime, const struct ta_view *view,
                           int width, int height, int row0, int row1, float *rgb);

/* The largest |coordinate| that reaches a noise lattice anywhere the
 * scene's camera looks, over ntime in [0,1] (an interval bound over the
 * program, so it may overestimate). Float evaluation (ta_evalf, RSL) keeps
 * about 24 - log2(bound) fraction bits there: its noise differs from the
 * double reference by up to about 3 * bound * 2^-24, and from 2^23 on the
 * float noise is constant. Double evaluation (the C reference, POV-Ray)
 * holds up to 2^52. */
TA_API int ta_prog_coord_bound(const ta_prog *p, double *bound);

/* The reference renderer's primary ray through the centre of pixel (i, j)
 * (i from the left, j from the top) of the camera of `st`: returns 1 and
 * writes the hit point and the unit surface normal when the ray meets the
 * plane or sphere, 0 when it misses. Arguments are not checked (it is the
 * per-pixel inner step of ta_render_scene_rows). */
TA_API int ta_camera_ray(const struct ta_scene_settings *st, int i, int j, double hit[3],
                         double nrm[3]);

/* The same for the scene's whole camera (struct ta_camera in scene.h):
 * plane or sphere, orthographic or perspective, unlit or Lambert lit.
 * Rows [row0, row1) of st->width x st->height. */
TA_API int ta_render_scene_rows(const ta_prog *p, double ntime,
                                const struct ta_scene_settings *st, int row0, int row1,
                                double *rgb);

#ifdef __cplusplus
}
#endif

#endif /* TEXANIM_PROG_H */
