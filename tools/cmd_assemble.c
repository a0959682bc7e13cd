/*
 * cmd_assemble.c: `texanim assemble`: the animated GIF and the contact
 * sheet from frame files on disk (rendered in pieces, e.g. by a farm's
 * tasks), with the bytes `texanim render --gif --sheet` writes, and a check
 * that every frame exists and decodes.
 */
#include <getopt.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "frames.h"
#include "image.h"
#include "imgmod.h"

static const char *const cmd = "assemble";

static void usage(FILE *f)
{
    fprintf(f, "usage: texanim assemble PATTERN (--frames N | --range A:B) [--gif FILE [--fps F]]\n"
               "       [--sheet FILE [--sheet-cols N]] [--depth 8|16|32] [--linear|--srgb]\n"
               "       [--force] [--quiet]\n"
               "Reads frames PATTERN (e.g. out/flame-%%04d.png), checks that each exists and\n"
               "decodes at one size, and writes the GIF and contact sheet that render would.\n");
}

int cmd_assemble(int argc, char **argv)
{
    static const struct option opts[] = {
        { "frames", required_argument, NULL, 'n' }, { "range", required_argument, NULL, 'r' },
        { "gif", required_argument, NULL, 'g' },    { "fps", required_argument, NULL, 'F' },
        { "sheet", required_argument, NULL, 'k' },  { "sheet-cols", required_argument, NULL, 'c' },
        { "depth", required_argument, NULL, 'd' },  { "linear", no_argument, NULL, 'L' },
        { "srgb", no_argument, NULL, 'S' },         { "force", no_argument, NULL, 'f' },
        { "quiet", no_argument, NULL, 'q' },        { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    const char *pattern = NULL, *gif = NULL, *sheet = NULL;
    long frames = 0, cols = 0, depth = 0;
    double fps = 12;
    int first = 0, last = -1, has_range = 0, srgb_opt = -1, force = 0, quiet = 0;
    int c, k, count, w = 0, h = 0, bad = 0, ret = CLI_FAIL, srgb;
    float **keep = NULL;
    char path[PATH_MAX], err[PATH_MAX + 256];
    optind = 1;
    while ((c = getopt_long(argc, argv, "n:r:fqh", opts, NULL)) != -1) {
        switch (c) {
        case 'n':
            if (cli_int(optarg, 1, TA_MAX_FRAMES, &frames) < 0)
                goto badval;
            break;
        case 'r':
            if (cli_range(optarg, &first, &last) < 0)
                goto badval;
            has_range = 1;
            break;
        case 'g': gif = optarg; break;
        case 'F':
            if (cli_double(optarg, 0.1, 100, &fps) < 0)
                goto badval;
            break;
        case 'k': sheet = optarg; break;
        case 'c':
            if (cli_int(optarg, 1, 64, &cols) < 0)
                goto badval;
            break;
        case 'd':
            if (cli_int(optarg, 8, 32, &depth) < 0 || (depth != 8 && depth != 16 && depth != 32))
                goto badval;
            break;
        case 'L': srgb_opt = 0; break;
        case 'S': srgb_opt = 1; break;
        case 'f': force = 1; break;
        case 'q': quiet = 1; break;
        case 'h': usage(stdout); return CLI_OK;
        default: usage(stderr); return CLI_USAGE;
        }
        continue;
    badval:
        cli_error(cmd, "invalid value '%s' for --%s", optarg,
                  c == 'n' ? "frames" : c == 'r' ? "range (A:B, 0-based, A <= B)"
                  : c == 'F' ? "fps (0.1..100)" : c == 'c' ? "sheet-cols (1..64)"
                  : "depth (8, 16 or 32)");
        return CLI_USAGE;
    }
    if (optind < argc)
        pattern = argv[optind++];
    if (optind < argc) {
        cli_error(cmd, "unexpected argument '%s'", argv[optind]);
        return CLI_USAGE;
    }
    if (!pattern || cli_pattern(pattern, 0, path, sizeof(path)) < 0) {
        cli_error(cmd, "give the frames' PATTERN, with one integer conversion, e.g. frame-%%04d.png");
        return CLI_USAGE;
    }
    if (!has_range && !frames) {
        cli_error(cmd, "give the frames: --frames N (0 .. N-1) or --range A:B");
        return CLI_USAGE;
    }
    if (has_range && frames && last >= frames) {
        cli_error(cmd, "--range %d:%d lies outside the %ld frames", first, last, frames);
        return CLI_USAGE;
    }
    if (!has_range)
        last = (int)frames - 1;
    if (gif && !cli_ext_is(gif, ".gif")) {
        cli_error(cmd, "--gif needs a file name ending in .gif");
        return CLI_USAGE;
    }
    if (sheet && !cli_ext_is(sheet, ".png")) {
        cli_error(cmd, "--sheet needs a file name ending in .png");
        return CLI_USAGE;
    }
    if (tai_module_require() < 0) /* before any work */
        return CLI_FAIL;
    /* The encoding render used for these frames: its defaults by extension. */
    if (!depth)
        depth = cli_ext_is(pattern, ".png") ? 8 : cli_ext_is(pattern, ".exr") ? 32 : 16;
    srgb = frames_encoded_srgb(pattern, (int)depth, depth == 8 ? 1 : (srgb_opt < 0 ? 0 : srgb_opt));
    if ((gif && cli_check_new(cmd, gif, force) < 0) || (sheet && cli_check_new(cmd, sheet, force) < 0))
        return CLI_FAIL;
    count = last - first + 1;
    if (gif || sheet) {
        keep = calloc((size_t)count, sizeof(*keep));
        if (!keep) {
            cli_error(cmd, "out of memory");
            return CLI_FAIL;
        }
    }
    cli_install_signals();
    /* Every frame is read, so that all the missing or broken ones are
     * named at once (the first ten). */
    for (k = 0; k < count && !cli_interrupted; k++) {
        float *img = NULL;
        cli_pattern(pattern, first + k, path, sizeof(path));
        if (frames_load(path, &w, &h, srgb, &img, err, sizeof(err)) < 0) {
            if (++bad <= 10)
                cli_error(cmd, "frame %d: %s", first + k, err);
            continue;
        }
        if (keep)
            keep[k] = img;
        else
            free(img);
    }
    if (cli_interrupted) {
        cli_error(cmd, "interrupted");
        ret = cli_exit_status_signal();
        goto done;
    }
    if (bad) {
        cli_error(cmd, "%d of the %d frames %d..%d are missing or do not decode", bad, count, first,
                  last);
        goto done;
    }
    if (gif && frames_write_gif(gif, force, w, h, count, (const float *const *)keep, fps, err,
                                sizeof(err)) < 0) {
        cli_error(cmd, "%s", err);
        goto done;
    }
    if (sheet && frames_write_sheet(sheet, force, w, h, count, keep, cols, err, sizeof(err)) < 0) {
        cli_error(cmd, "%s", err);
        goto done;
    }
    if (!quiet)
        fprintf(stderr, "texanim assemble: %d frames of %dx%d ok%s%s%s%s\n", count, w, h,
                gif ? ", " : "", gif ? gif : "", sheet ? ", " : "", sheet ? sheet : "");
    ret = CLI_OK;
done:
    if (keep) {
        for (k = 0; k < count; k++)
            free(keep[k]);
        free(keep);
    }
    return ret;
}
