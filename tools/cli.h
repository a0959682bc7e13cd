/*
 * cli.h: shared pieces of the texanim command-line tool.
 */
#ifndef TA_TOOLS_CLI_H
#define TA_TOOLS_CLI_H

#include <signal.h>
#include <stddef.h>
#include <stdio.h>

#include <texanim/texanim.h>

/* Exit statuses. */
#define CLI_OK 0
#define CLI_FAIL 1
#define CLI_USAGE 2

/* Set by SIGINT/SIGTERM; long loops stop at the next frame. */
extern volatile sig_atomic_t cli_interrupted;
void cli_install_signals(void);

/* Diagnostics: "texanim CMD: message" on stderr. */
void cli_error(const char *cmd, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Number parsing (the tool never calls setlocale, so strtod reads the C
 * locale's '.' whatever the environment says). 0 or -1. */
int cli_int(const char *s, long lo, long hi, long *out);
int cli_double(const char *s, double lo, double hi, double *out);
int cli_size(const char *s, int *w, int *h);
int cli_range(const char *s, int *a, int *b);

/* Loads a scene file or a preset; `name` receives a file base name for
 * outputs (the preset name or the file's stem, reduced to safe characters).
 * Prints the error (file:line:col) and returns -1 on failure. */
int cli_load_scene(const char *cmd, const char *arg, ta_scene **out, char *name, size_t size);

/* A logger printing warnings as "texanim: warning: ..." on stderr (the
 * scenes' and the programs' warnings, e.g. the precision warnings). */
void cli_logger(struct ta_logger *log);

/* Writes text to path through a temporary file and a rename. */
int cli_write_text(const char *path, const char *text, size_t len, char *err, size_t errsize);

/* Fails (printing) when path exists and force is not set. */
int cli_check_new(const char *cmd, const char *path, int force);

/* Formats a printf-style frame pattern with one integer; -1 when the
 * pattern does not hold exactly one integer conversion. */
int cli_pattern(const char *pattern, int frame, char *out, size_t size);

/* Whether `word` is one of the space-separated words of `list` (an
 * emitter part's sets and options). */
int cli_has_word(const char *list, const char *word);

/* The number of online CPUs (at least 1). */
int cli_ncpu(void);

/* Progress on stderr: a bar on a terminal, plain lines otherwise. */
struct cli_progress {
    int quiet, tty, total, done;
    double start, last;
};
void cli_progress_start(struct cli_progress *p, int total, int quiet);
void cli_progress_step(struct cli_progress *p, const char *what);
void cli_progress_end(struct cli_progress *p);
double cli_now(void);

/* Subcommands. */
int cmd_render(int argc, char **argv);
int cmd_pov(int argc, char **argv);
int cmd_emit(int argc, char **argv);
int cmd_compare(int argc, char **argv);
int cmd_preview(int argc, char **argv);

#endif /* TA_TOOLS_CLI_H */
