/*
 * image.h: image files through OpenImageIO, for the CLI and the tests
 * (C-callable; the implementation is image.cc).
 *
 * Pixels are interleaved RGB floats, rows from the top. Writers take linear
 * values and encode them: `srgb` applies the sRGB transfer function before
 * quantising (8- and 16-bit), and is recorded in the file's colour-space
 * metadata. Every writer writes a temporary file in the same directory and
 * renames it over `path` only when complete; on failure nothing is left.
 * Functions return 0 or -1 with a message in err.
 */
#ifndef TA_TOOLS_IMAGE_H
#define TA_TOOLS_IMAGE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* depth: 8 or 16 (integer formats, PNG/TIFF), 32 (float: EXR/TIFF) or
 * 16 for EXR (half). The format follows the extension of `path`. */
int tai_write(const char *path, int w, int h, const float *rgb, int depth, int srgb,
              char *err, size_t errsize);

/* An animated GIF of n frames (8-bit, sRGB-encoded), fps frames per second. */
int tai_write_gif(const char *path, int w, int h, int n, const float *const *frames, double fps,
                  char *err, size_t errsize);

/* Reads subimage `sub` (0 for still images; GIF frames are subimages) as
 * floats in [0,1] for integer formats, values as stored (no colour
 * conversion). *rgb is malloc'ed (3 channels; grey is expanded, alpha
 * dropped); *nsub receives the number of subimages (may be NULL). */
int tai_read(const char *path, int sub, int *w, int *h, float **rgb, int *nsub,
             char *err, size_t errsize);

/* The sRGB transfer function and its inverse, on linear [0,1] values. */
float tai_srgb_encode(float v);
float tai_srgb_decode(float v);

#ifdef __cplusplus
}
#endif

#endif /* TA_TOOLS_IMAGE_H */
