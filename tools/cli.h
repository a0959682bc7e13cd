/*
 * cli.h: shared pieces of the texanim command-line tool.
 */
#ifndef TA_TOOLS_CLI_H
#define TA_TOOLS_CLI_H

#include <signal.h>
#include <stddef.h>
#include <stdio.h>
#include <sys/types.h>

#include <texanim/texanim.h>

/* Exit statuses. */
#define CLI_OK 0
#define CLI_FAIL 1
#define CLI_USAGE 2

/* The signal (SIGINT, SIGTERM or SIGHUP) received, 0 before any; long loops
 * stop at the next frame. The handler forwards it to the registered child
 * processes. */
extern volatile sig_atomic_t cli_interrupted;
void cli_install_signals(void);
/* The exit status of an interrupted run: 128 + the signal (130 for SIGINT,
 * 143 for SIGTERM, 129 for SIGHUP). */
int cli_exit_status_signal(void);
/* The signals the handler takes, as a set (to block them around a step that
 * must not be cut in two). */
void cli_signal_set(sigset_t *set);
/* One of those signals pending (not yet handled, and not ignored), or 0. */
int cli_signal_pending(void);
/* Child processes the handler forwards its signal to, one slot per thread
 * (0 .. CLI_MAX_CHILDREN - 1). add returns -1 on a bad slot or pid. */
#define CLI_MAX_CHILDREN 256
int cli_child_add(int slot, pid_t pid);
void cli_child_remove(int slot);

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
 * pattern does not hold exactly one integer conversion, -2 when the
 * conversion's field width exceeds CLI_PATTERN_MAX_WIDTH, -3 when the name
 * does not fit in size (or snprintf fails). */
#define CLI_PATTERN_MAX_WIDTH 9
int cli_pattern(const char *pattern, int frame, char *out, size_t size);

/* snprintf that fails: -1 (and out "") when the text does not fit or
 * snprintf reports an error, else 0. For names and paths, which must never
 * be cut short. */
int cli_fmt(char *out, size_t size, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* A message into err: cut short when it does not fit (a message may be;
 * a name may not: cli_fmt). */
void cli_msg(char *err, size_t size, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* 1 when path ends in ext (lower case, e.g. ".png"), in any case. */
int cli_ext_is(const char *path, const char *ext);

/* The temporary name for `path`: hidden, beside it, the process id and
 * `tag` in it, path's extension last. 0, or -1 when it does not fit. */
int cli_temp_name(const char *path, const char *tag, char *out, size_t size);

/* Renames the complete temporary file tmp to path. Without force it never
 * replaces a file, even one that appeared after the run's checks (renameat2
 * RENAME_NOREPLACE, else link()); tmp is removed on failure. 0, or -1 with a
 * message in err. */
int cli_rename_new(const char *tmp, const char *path, int force, char *err, size_t errsize);
/* The same from one of its ways on (for tests): 0 renameat2, 1 link(),
 * 2 an O_EXCL file renamed over (a file system without hard links). */
int cli_rename_new_from(const char *tmp, const char *path, int force, int way, char *err,
                        size_t errsize);

/* path with its directory resolved by realpath(3) and its last name kept
 * (the directory must exist). 0 or -1. */
int cli_resolve(const char *path, char *out, size_t size);

/* The output files of one run, to refuse two that are the same file. add
 * returns -1 when the path cannot be resolved or memory runs out; check
 * prints "A and B are the same file" (the labels given to add) and returns
 * -1 when two are. */
struct cli_outputs {
    void *v;
    size_t n, cap;
};
void cli_outputs_init(struct cli_outputs *o);
int cli_outputs_add(struct cli_outputs *o, const char *path, const char *what);
int cli_outputs_check(struct cli_outputs *o, const char *cmd);
void cli_outputs_free(struct cli_outputs *o);

/* Flushes and closes stdout at exit; -1 (message printed) when a write to
 * it failed, as with a full disk. */
int cli_close_stdout(void);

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
int cmd_assemble(int argc, char **argv);
int cmd_farm(int argc, char **argv);

#endif /* TA_TOOLS_CLI_H */
