/*
 * fyaml_emit.c: what libfyaml's emitter keeps of a scene file's comments
 * and layout when it writes back a document it parsed with comments
 * (suite docs; the reason for tools/preview/yedit.c).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libfyaml.h>

#include "scene_commented.h" /* the scene of tests/test_preview.c's edit tests */

/* What libfyaml's own emitter keeps of `commented` (its comment support
 * is experimental in 0.7.12), printed for the record: the reason the
 * preview splices values into the text instead (yedit.h). Nothing is
 * asserted about the emitter but that it writes something. Not in the
 * unit suite: libfyaml 0.7.12 leaks the input of a parse with comments
 * (valgrind), and the unit suite runs under valgrind in CI. */
int main(void)
{
    static const char *const marks[] = { "# head comment", "# before frames", "# trailing",
                                         "# before the first term", "# after fbm",
                                         "# trailing scale", "# own line", "# grey", "# the end",
                                         "size: [64, 32]", "\n\n" };
    struct fy_parse_cfg pc;
    struct fy_parser *fyp;
    struct fy_document *d;
    char *out;
    size_t i, kept = 0;
    memset(&pc, 0, sizeof(pc));
    pc.flags = (enum fy_parse_cfg_flags)(FYPCF_PARSE_COMMENTS | FYPCF_QUIET);
    fyp = fy_parser_create(&pc);
    if (!fyp)
        return 1;
    if (fy_parser_set_string(fyp, commented, strlen(commented)) != 0)
        return 1;
    d = fy_parse_load_document(fyp);
    if (!d)
        return 1;
    out = fy_emit_document_to_string(d, (enum fy_emitter_cfg_flags)(FYECF_OUTPUT_COMMENTS |
                                                                    FYECF_MODE_ORIGINAL));
    if (!out)
        return 1;
    for (i = 0; i < sizeof(marks) / sizeof(marks[0]); i++) {
        int has = strstr(out, marks[i]) != NULL;
        kept += (size_t)has;
        printf("libfyaml %s emitter %s '%s'\n", fy_library_version(), has ? "keeps" : "drops",
               marks[i][0] == '\n' ? "(blank line)" : marks[i]);
    }
    printf("libfyaml keeps %zu of %zu (the in-place edit keeps all: tests/test_preview.c)\n",
           kept, sizeof(marks) / sizeof(marks[0]));
    free(out);
    fy_parse_document_destroy(fyp, d);
    fy_parser_destroy(fyp);
    return 0;
}
