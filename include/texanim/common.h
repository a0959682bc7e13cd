/*
 * common.h: export macro, error codes, error records and logging.
 *
 * Every public function that can fail returns 0 on success or a negative
 * TA_ERR_* code. The detail of a failure (a sentence, and for scene files
 * the file, line and column) is written into an optional `struct ta_error`
 * that the caller passes in, and sent to the optional log callback of the
 * object involved. The library never prints, never exits, and keeps no
 * global mutable state: objects are independent of one another.
 */
#ifndef TEXANIM_COMMON_H
#define TEXANIM_COMMON_H

#include <stddef.h>

#include "texanim/version.h"

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32)
#  if defined(TA_BUILDING_LIB)
#    define TA_API __declspec(dllexport)
#  else
#    define TA_API
#  endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#  define TA_API __attribute__((visibility("default")))
#else
#  define TA_API
#endif

/* Error codes. All negative; 0 is success. */
#define TA_OK              0
#define TA_ERR_INVAL     (-1)  /* an argument is invalid (NULL, out of range, NaN) */
#define TA_ERR_NOMEM     (-2)  /* an allocation failed */
#define TA_ERR_RANGE     (-3)  /* a parameter is outside its documented range */
#define TA_ERR_NOTFOUND  (-4)  /* no effect, parameter, emitter or preset of that name */
#define TA_ERR_TYPE      (-5)  /* a value of the wrong type for its parameter */
#define TA_ERR_PARSE     (-6)  /* a scene file is not well-formed YAML or not a scene */
#define TA_ERR_IO        (-7)  /* a file could not be read or written */
#define TA_ERR_LIMIT     (-8)  /* a resource limit was exceeded */
#define TA_ERR_STATE     (-9)  /* the object is not in a state that allows the call */
#define TA_ERR_UNSUPPORTED (-10) /* the request is valid but not supported by this target */

/* Returns a static English sentence for a TA_ERR_* code (never NULL). */
TA_API const char *ta_strerror(int code);

/* Returns the runtime library version as TA_VERSION_INT would encode it. */
TA_API unsigned ta_version(void);
/* Returns the runtime version as "MAJOR.MINOR.PATCH" (static storage). */
TA_API const char *ta_version_string(void);

/* The detail of an error. `line` and `col` are 1-based and 0 when unknown;
 * `file` is empty when the error is not about a file. */
struct ta_error {
    int code;
    char file[256];
    int line;
    int col;
    char msg[512];
};

/* Log levels for the log callback. */
enum ta_log_level {
    TA_LOG_ERROR = 0,
    TA_LOG_WARN  = 1,
    TA_LOG_INFO  = 2,
    TA_LOG_DEBUG = 3,
};

/* Log callback: `msg` is one line without a trailing newline, valid only
 * during the call. Called from the thread that made the library call. */
typedef void (*ta_log_fn)(void *priv, enum ta_log_level level, const char *msg);

/* Where a log goes; both fields may be zero (no logging). */
struct ta_logger {
    ta_log_fn fn;
    void *priv;
    enum ta_log_level max_level; /* messages above this level are dropped */
};

#ifdef __cplusplus
}
#endif

#endif /* TEXANIM_COMMON_H */
