/*
 * texanim.h: the umbrella header. Include this one.
 */
#ifndef TEXANIM_TEXANIM_H
#define TEXANIM_TEXANIM_H

#include "texanim/version.h"
#include "texanim/common.h"
#include "texanim/noise.h"
#include "texanim/spline.h"
#include "texanim/timefn.h"
#include "texanim/scene.h"
#include "texanim/prog.h"
#include "texanim/emit.h"
#include "texanim/loader.h"
#include "texanim/presets.h"

#endif /* TEXANIM_TEXANIM_H */
