/*
 * texanim.c: the command-line tool (public API only): the subcommand table,
 * and list, show, check, bench and demo.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "cli.h"

static const char *kind_label(enum ta_effect_kind k)
{
    return ta_effect_kind_name(k);
}

/* "--help" or "-h" as a subcommand's only argument. */
static int is_help(int argc, char **argv)
{
    return argc == 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"));
}

static int cmd_list(int argc, char **argv)
{
    size_t i;
    if (is_help(argc, argv)) {
        printf("usage: texanim list\nThe backends (name, modes, parts), the effects (name, kind, "
               "summary) and the presets.\n");
        return CLI_OK;
    }
    if (argc > 1) {
        cli_error("list", "takes no arguments");
        return CLI_USAGE;
    }
    printf("backends:\n");
    for (i = 0; i < ta_emitter_count(); i++) {
        const char *b = ta_emitter_name(i);
        unsigned m = ta_emitter_modes(b);
        size_t k;
        printf("  %-6s %-13s", b,
               m == (1u << TA_EMIT_EXACT | 1u << TA_EMIT_NATIVE) ? "exact native"
               : m == (1u << TA_EMIT_NATIVE)                    ? "native"
                                                                : "exact");
        for (k = 0; k < ta_emitter_part_count(b); k++)
            printf(" %s", ta_emitter_part(b, k)->name);
        printf("\n");
    }
    printf("effects:\n");
    for (i = 0; i < ta_effect_count(); i++) {
        const struct ta_effect_info *e = ta_effect_info_get(i);
        printf("  %-12s %-7s %s\n", e->name, kind_label(e->kind), e->doc);
    }
    printf("presets:\n");
    for (i = 0; i < ta_preset_count(); i++) {
        const char *t = ta_preset_text(ta_preset_name(i)), *nl;
        /* The summary: the header comment after "# NAME: " up to the first
         * line that ends a sentence ('.'), its lines joined, so that a
         * sentence wrapped over lines is never cut. */
        const char *c = t[0] == '#' ? strchr(t, ':') : NULL;
        int first = 1;
        c = c ? c + 2 : "";
        printf("  %-12s ", ta_preset_name(i));
        for (;;) {
            size_t n;
            nl = strchr(c, '\n');
            n = nl ? (size_t)(nl - c) : strlen(c);
            printf("%s%.*s", first ? "" : " ", (int)n, c);
            first = 0;
            if (!nl || (n && c[n - 1] == '.') || strncmp(nl + 1, "# ", 2))
                break;
            c = nl + 3;
        }
        printf("\n");
    }
    return CLI_OK;
}

static const char *ptype(enum ta_param_type t)
{
    switch (t) {
    case TA_PARAM_FLOAT: return "float";
    case TA_PARAM_INT: return "int";
    case TA_PARAM_BOOL: return "bool";
    case TA_PARAM_VEC3: return "vec3";
    case TA_PARAM_ENUM: return "choice";
    case TA_PARAM_COLORS: return "colors";
    case TA_PARAM_FLOATS: return "floats";
    case TA_PARAM_TIMEFN: return "timefn";
    case TA_PARAM_TIMEFNS: return "timefns";
    }
    return "?";
}

static int cmd_show(int argc, char **argv)
{
    const struct ta_effect_info *e;
    const char *text, *name;
    size_t k;
    int only = 0; /* 'e': --effect, 'p': --preset */
    if (is_help(argc, argv)) {
        printf("usage: texanim show [--effect|--preset] NAME\nAn effect's parameters, or a "
               "preset's scene file (a preset when NAME is both, unless --effect).\n");
        return CLI_OK;
    }
    if (argc == 3 && (!strcmp(argv[1], "--effect") || !strcmp(argv[1], "--preset"))) {
        only = argv[1][2];
        argv++;
        argc--;
    }
    if (argc != 2 || argv[1][0] == '-') {
        cli_error("show", "give one effect or preset name (texanim list shows them)");
        return CLI_USAGE;
    }
    name = argv[1];
    text = only == 'e' ? NULL : ta_preset_text(name);
    e = only == 'p' ? NULL : ta_effect_info_find(name);
    if (text) {
        /* Some names (flame, lens) are both; the scene file stays alone on
         * stdout, so that it can be redirected into a file. */
        if (e && !only)
            fprintf(stderr, "texanim show: '%s' is also an effect: texanim show --effect %s\n", name,
                    name);
        fputs(text, stdout);
        return CLI_OK;
    }
    if (!e) {
        cli_error("show", "no %s named '%s'",
                  only == 'e' ? "effect" : only == 'p' ? "preset" : "effect or preset", name);
        return CLI_FAIL;
    }
    printf("%s (%s): %s\n", e->name, kind_label(e->kind), e->doc);
    for (k = 0; k < e->nparams; k++) {
        const struct ta_param_def *p = &e->params[k];
        printf("  %-12s %-7s ", p->key, ptype(p->type));
        switch (p->type) {
        case TA_PARAM_FLOAT:
        case TA_PARAM_INT:
            printf("default %g, range [%g, %g]", p->def[0], p->min, p->max);
            break;
        case TA_PARAM_BOOL:
            printf("default %s", p->def[0] != 0 ? "true" : "false");
            break;
        case TA_PARAM_VEC3:
            printf("default [%g, %g, %g], range [%g, %g]", p->def[0], p->def[1], p->def[2], p->min,
                   p->max);
            break;
        case TA_PARAM_ENUM: {
            size_t j;
            printf("default %s, one of", p->enums[(size_t)p->def[0]]);
            for (j = 0; p->enums[j]; j++)
                printf(" %s", p->enums[j]);
            break;
        }
        case TA_PARAM_COLORS:
            printf("%g to %g colours", p->min, p->max);
            break;
        case TA_PARAM_FLOATS:
            printf("each in [%g, %g]", p->min, p->max);
            break;
        default:
            printf("default identity");
            break;
        }
        printf("\n  %-12s %-7s %s\n", "", "", p->doc);
    }
    return CLI_OK;
}

static int cmd_check(int argc, char **argv)
{
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    struct ta_error err;
    char name[128];
    size_t n;
    int k;
    if (is_help(argc, argv)) {
        printf("usage: texanim check SCENE\nLoads and lowers a scene file or preset; errors are "
               "printed as file:line:col: message.\n");
        return CLI_OK;
    }
    if (argc != 2) {
        cli_error("check", "give one scene file or preset");
        return CLI_USAGE;
    }
    if (cli_load_scene("check", argv[1], &s, name, sizeof(name)) < 0)
        return CLI_FAIL;
    {
        /* the program's warnings (precision) on stderr, as render says them */
        struct ta_prog_params pp;
        ta_prog_params_default(&pp);
        cli_logger(&pp.log);
        if (ta_prog_create(&p, s, &pp, &err) < 0)
            p = NULL;
    }
    if (!p) {
        cli_error("check", "%s: %s", argv[1], err.msg);
        ta_scene_destroy(&s);
        return CLI_FAIL;
    }
    for (k = 0, n = 0; k < TA_EFFECT_KIND_COUNT; k++)
        n += ta_scene_count(s, (enum ta_effect_kind)k);
    printf("%s: ok (%zu effects, %zu IR nodes)\n", argv[1], n, ta_prog_size(p));
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    return CLI_OK;
}

static int cmd_bench(int argc, char **argv)
{
    return ta_bench_main(argc, argv);
}

/* Runs a subcommand on a NULL-terminated argument list (copied, since
 * getopt may permute it). */
static int run_cmd(int (*fn)(int, char **), const char *const *args)
{
    char store[16][1024], *argv[17];
    int n;
    for (n = 0; args[n] && n < 16; n++) {
        if (cli_fmt(store[n], sizeof(store[n]), "%s", args[n]) < 0) {
            cli_error(args[0], "an argument is too long");
            return CLI_USAGE;
        }
        argv[n] = store[n];
    }
    argv[n] = NULL;
    return fn(n, argv);
}

/* The main job of the README's first command: frames, a GIF and a contact
 * sheet of the preset from the C reference, and its RSL and POV-Ray code. */
static int cmd_demo(int argc, char **argv)
{
    const char *dir = "out", *preset = "flame", *frames = NULL, *size = NULL;
    char pat[1024], gif[1024], sheet[1024], rsl[1024], pov[1024];
    const char *args[16];
    int force = 0, i, r, n, b;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-o") && i + 1 < argc)
            dir = argv[++i];
        else if (!strcmp(argv[i], "--force"))
            force = 1;
        else if (!strcmp(argv[i], "--frames") && i + 1 < argc)
            frames = argv[++i];
        else if (!strcmp(argv[i], "--size") && i + 1 < argc)
            size = argv[++i];
        else if (!strcmp(argv[i], "--help")) {
            printf("usage: texanim demo [PRESET] [--frames N] [--size WxH] [-o DIR] [--force]\n");
            return CLI_OK;
        } else if (argv[i][0] != '-' && !ta_preset_text(argv[i])) {
            cli_error("demo", "no preset named '%s' (texanim list shows them)", argv[i]);
            return CLI_USAGE;
        } else if (argv[i][0] != '-')
            preset = argv[i];
        else {
            cli_error("demo", "unknown option '%s'", argv[i]);
            return CLI_USAGE;
        }
    }
    if (cli_fmt(pat, sizeof(pat), "%s/%s-%%04d.png", dir, preset) < 0 ||
        cli_fmt(gif, sizeof(gif), "%s/%s.gif", dir, preset) < 0 ||
        cli_fmt(sheet, sizeof(sheet), "%s/%s-sheet.png", dir, preset) < 0 ||
        cli_fmt(rsl, sizeof(rsl), "%s/rsl", dir) < 0 || cli_fmt(pov, sizeof(pov), "%s/pov", dir) < 0) {
        cli_error("demo", "-o: the directory's name is too long (%zu characters)", strlen(dir));
        return CLI_USAGE;
    }
    /* emit first: it makes the directories */
    for (b = 0; b < 2; b++) {
        n = 0;
        args[n++] = "emit";
        args[n++] = "--backend";
        args[n++] = b ? "pov" : "rsl";
        if (frames) {
            args[n++] = "--frames";
            args[n++] = frames;
        }
        if (size) {
            args[n++] = "--size";
            args[n++] = size;
        }
        if (force)
            args[n++] = "--force";
        args[n++] = preset;
        args[n++] = "-o";
        args[n++] = b ? pov : rsl;
        args[n] = NULL;
        if ((r = run_cmd(cmd_emit, args)) != CLI_OK)
            return r;
    }
    n = 0;
    args[n++] = "render";
    args[n++] = preset;
    args[n++] = "-o";
    args[n++] = pat;
    args[n++] = "--gif";
    args[n++] = gif;
    args[n++] = "--sheet";
    args[n++] = sheet;
    if (frames) {
        args[n++] = "--frames";
        args[n++] = frames;
    }
    if (size) {
        args[n++] = "--size";
        args[n++] = size;
    }
    if (force)
        args[n++] = "--force";
    args[n] = NULL;
    if ((r = run_cmd(cmd_render, args)) != CLI_OK)
        return r;
    printf("texanim demo: frames %s, %s, %s; code in %s and %s\n", pat, gif, sheet, rsl, pov);
    return CLI_OK;
}

static const struct {
    const char *name;
    int (*fn)(int, char **);
    const char *help;
} commands[] = {
    { "list", cmd_list, "the effects and presets" },
    { "show", cmd_show, "an effect's parameters or a preset's scene" },
    { "check", cmd_check, "validate a scene file" },
    { "emit", cmd_emit, "write RSL, POV-Ray or IR code" },
    { "render", cmd_render, "render frames with the C reference renderer" },
    { "pov", cmd_pov, "render frames with POV-Ray" },
    { "assemble", cmd_assemble, "the GIF and sheet from frames on disk, checking each" },
    { "farm", cmd_farm, "a Slurm job array that renders an animation on a cluster" },
    { "compare", cmd_compare, "differences between two images or frame sequences" },
    { "preview", cmd_preview, "the designer page in the browser (a local server)" },
    { "bench", cmd_bench, "the speed and accuracy benchmark" },
    { "demo", cmd_demo, "the quick-start job: frames, GIF, sheet and code of a preset" },
};

static int usage(FILE *f)
{
    size_t i;
    fprintf(f, "usage: texanim COMMAND [OPTIONS]   (texanim COMMAND --help for each)\n");
    for (i = 0; i < sizeof(commands) / sizeof(commands[0]); i++)
        fprintf(f, "  %-8s %s\n", commands[i].name, commands[i].help);
    fprintf(f, "  --version\n");
    return f == stdout ? CLI_OK : CLI_USAGE;
}

static int run_main(int argc, char **argv)
{
    size_t i;
    /* A full disk or a file-size limit makes writes fail with EFBIG, which
     * is reported like any write error, instead of killing the process. */
    signal(SIGXFSZ, SIG_IGN);
    if (argc < 2)
        return usage(stderr);
    if (!strcmp(argv[1], "--version")) {
        printf("texanim %d.%d.%d (library %s)\n", TA_VERSION_MAJOR, TA_VERSION_MINOR, TA_VERSION_PATCH,
               ta_version_string());
        if (ta_version() != TA_VERSION_INT) {
            cli_error(NULL, "the library (%s) does not match the headers this program was built with",
                      ta_version_string());
            return CLI_FAIL;
        }
        return CLI_OK;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help"))
        return usage(stdout);
    if (ta_version() != TA_VERSION_INT) {
        cli_error(NULL, "the library (%s) does not match the headers this program was built with",
                  ta_version_string());
        return CLI_FAIL;
    }
    for (i = 0; i < sizeof(commands) / sizeof(commands[0]); i++)
        if (!strcmp(argv[1], commands[i].name))
            return commands[i].fn(argc - 1, argv + 1);
    cli_error(NULL, "unknown command '%s'", argv[1]);
    return usage(stderr);
}

int main(int argc, char **argv)
{
    int r = run_main(argc, argv);
    /* Whatever went to stdout must have been written (a full disk, a
     * closed pipe's file): otherwise exit 1, after the command's own
     * status when that is a failure already. */
    if (cli_close_stdout() < 0 && r == CLI_OK)
        r = CLI_FAIL;
    return r;
}
