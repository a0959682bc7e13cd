/*
 * frames.h: frame files on disk, shared by `texanim render/pov --missing`
 * and `texanim assemble`: reading a frame back as the linear values the
 * renderer had, the contact sheet's layout, and the temporary files of a
 * killed writer.
 */
#ifndef TA_TOOLS_FRAMES_H
#define TA_TOOLS_FRAMES_H

#include <stddef.h>

/* Reads the frame file `path` into a new linear RGB float buffer (*rgb,
 * malloc'ed). With w and h > 0 the file must have that size; otherwise
 * they receive it. `srgb`: the file holds sRGB-encoded integers (decoded
 * here), as tai_write writes them with srgb set and an integer depth; an
 * 8-bit frame read this way encodes back to the same bytes. 0, or -1 with
 * a message in err. */
int frames_load(const char *path, int *w, int *h, int srgb, float **rgb, char *err,
                size_t errsize);

/* Whether frames written at `depth` (8, 16, 32) to `pattern`'s format with
 * `srgb` were sRGB-encoded (float formats never are). */
int frames_encoded_srgb(const char *pattern, int depth, int srgb);

/* An image (tai_write()) or an animated GIF (tai_write_gif()) written to
 * a temporary name beside `path` (cli_temp_name()) and put in place with
 * cli_rename_new(): never replacing a file, even one that appeared while
 * it was written, unless force. 0, or -1 with a message naming path. */
int frames_write_image(const char *path, int force, int w, int h, const float *rgb, int depth,
                       int srgb, char *err, size_t errsize);
int frames_write_gif(const char *path, int force, int w, int h, int n, const float *const *frames,
                     double fps, char *err, size_t errsize);

/* The contact sheet of n frames of w x h: `cols` columns (0: up to 4), a
 * 2-pixel black gap around each frame, 8-bit sRGB, written as
 * frames_write_image() writes. */
int frames_write_sheet(const char *path, int force, int w, int h, int n, float *const *frames,
                       long cols, char *err, size_t errsize);

/* Removes the temporary files that image writers of other, dead processes
 * left beside frames first .. first + count - 1 of `pattern` (".NAME.tmpPID.EXT",
 * see tools/image.cc). A file whose PID is this process or a live process
 * of this machine is kept: it may still be written. *removed receives the
 * number of files removed. 0, or -1 with a message in err. */
int frames_remove_stale(const char *pattern, int first, int count, int *removed, char *err,
                        size_t errsize);

#endif /* TA_TOOLS_FRAMES_H */
