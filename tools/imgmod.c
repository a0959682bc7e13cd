/*
 * imgmod.c: the export of the image module (texanim-image.so): image.cc's
 * functions in the table of imgmod.h. The module's only exported symbol
 * (tools/imgmod.map).
 */
#include "imgmod.h"

#include <texanim/version.h>

#include "image.h"

const struct tai_module *texanim_image_module(void)
{
    static const struct tai_module table = {
        TAI_MODULE_ABI, sizeof(struct tai_module), TA_VERSION_INT,
        tai_write,      tai_write_gif,              tai_read,
        tai_srgb_encode, tai_srgb_decode,
    };
    return &table;
}
