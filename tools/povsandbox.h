/*
 * povsandbox.h: a private directory to run POV-Ray in, for `texanim pov`
 * and the benchmark. It is POV-Ray's working directory and HOME: its
 * .povray/3.7/povray.conf restricts file I/O (reads only from the include
 * directory) and forbids shell-outs, and its povray.ini (POVINI) holds the
 * caller's settings, so no povray.ini or povray.conf of the user's or of
 * the current directory is read.
 */
#ifndef TA_TOOLS_POVSANDBOX_H
#define TA_TOOLS_POVSANDBOX_H

#include <stddef.h>

/* Makes $TMPDIR/TAG-XXXXXX (or under /tmp) with the two files; `ini` is
 * the text of povray.ini. Returns 0, or -1 with a message in err; dir is
 * the directory made ("" when none was), which the caller removes in
 * either case. */
int pov_sandbox_make(char *dir, size_t dirsize, const char *tag, const char *ini, char *err,
                     size_t errsize);

/* Removes the directory and everything in it (without running a program;
 * links are not followed). 0, or -1 when it is still there. */
int pov_sandbox_remove(const char *dir);

#endif /* TA_TOOLS_POVSANDBOX_H */
