/*
 * texanim: animated procedural textures, emitted as RenderMan SL and POV-Ray SDL.
 * version.h: the library version (the one place it is written; Meson reads it back).
 */
#ifndef TEXANIM_VERSION_H
#define TEXANIM_VERSION_H

#define TA_VERSION_MAJOR 0
#define TA_VERSION_MINOR 3
#define TA_VERSION_PATCH 0

/* Packed version for compile-time comparisons. */
#define TA_VERSION_NUM(a, b, c) (((a) << 16) | ((b) << 8) | (c))
#define TA_VERSION_INT TA_VERSION_NUM(TA_VERSION_MAJOR, TA_VERSION_MINOR, TA_VERSION_PATCH)

#endif /* TEXANIM_VERSION_H */
