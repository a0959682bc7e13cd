/*
 * webgl_ops.c: the per-op GPU cases of ops_cases.h for a browser
 * (tests/webgl.sh runs it twice around tests/browser/webgl_ops.mjs).
 *
 *   webgl_ops write DIR   writes DIR/cases.json: the frame size and, per
 *                         case, its name, fragment shader and uniforms
 *   webgl_ops check DIR   reads DIR/NNN.f32, what the browser drew for case
 *                         NNN (RGBA floats as WebGL2's readPixels gives
 *                         them, bottom row first, little-endian), and
 *                         DIR/renderer.txt, and checks every case against
 *                         the C float evaluator (ops_case_check)
 *
 * Exit 0 when every case holds, 1 otherwise.
 */
#include "../test_common.h"
#include "../test_prog.h"

#include "ops_cases.h"

static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\')
            fprintf(f, "\\%c", ch);
        else if (ch == '\n')
            fputs("\\n", f);
        else if (ch < 0x20)
            fprintf(f, "\\u%04x", ch);
        else
            fputc(ch, f);
    }
    fputc('"', f);
}

static int write_cases(const char *dir)
{
    char path[4096];
    FILE *f;
    int op, var, n = 0, k;
    snprintf(path, sizeof(path), "%s/cases.json", dir);
    f = fopen(path, "w");
    if (!f) {
        perror(path);
        return 1;
    }
    fprintf(f, "{\"size\": %d, \"cases\": [\n", OPS_S);
    for (op = TA_OP_ADD; op < TA_OP_COUNT; op++)
        for (var = 0; var < ops_variants(op); var++) {
            struct ops_case c;
            char name[96];
            ops_case_build(&c, op, var);
            snprintf(name, sizeof(name), "%s variant %d", ta_opinfo[op].name, var);
            fprintf(f, "%s{\"name\": ", n ? ",\n" : "");
            json_string(f, name);
            fputs(", \"frag\": ", f);
            json_string(f, c.frag);
            fputs(", \"uniforms\": [", f);
            for (k = 0; k < c.nuniform; k++) {
                fprintf(f, "%s[", k ? ", " : "");
                json_string(f, c.uname[k]);
                fprintf(f, ", %.9g]", (double)c.uvalue[k]);
            }
            fputs("]}", f);
            ops_case_free(&c);
            n++;
        }
    fputs("\n]}\n", f);
    if (fclose(f) != 0) {
        perror(path);
        return 1;
    }
    fprintf(stderr, "webgl_ops: %d cases in %s\n", n, path);
    return 0;
}

static int check_cases(const char *dir)
{
    static float raw[4 * OPS_S * OPS_S], gpu[4 * OPS_S * OPS_S];
    struct ops_totals tot = { 0 };
    char path[4096], renderer[512] = "an unnamed renderer";
    FILE *f;
    int op, var, n = 0, j;
    snprintf(path, sizeof(path), "%s/renderer.txt", dir);
    f = fopen(path, "r");
    if (f) {
        if (fgets(renderer, sizeof(renderer), f))
            renderer[strcspn(renderer, "\n")] = 0;
        fclose(f);
    }
    for (op = TA_OP_ADD; op < TA_OP_COUNT; op++)
        for (var = 0; var < ops_variants(op); var++) {
            struct ops_case c;
            size_t got;
            snprintf(path, sizeof(path), "%s/%03d.f32", dir, n++);
            f = fopen(path, "rb");
            if (!f) {
                perror(path);
                return 1;
            }
            got = fread(raw, sizeof(float), 4 * OPS_S * OPS_S + 1, f);
            fclose(f);
            if (got != 4 * OPS_S * OPS_S) {
                fprintf(stderr, "%s: %zu floats, not %d\n", path, got, 4 * OPS_S * OPS_S);
                return 1;
            }
            for (j = 0; j < OPS_S; j++) /* bottom row first -> top row first */
                memcpy(gpu + 4 * OPS_S * (OPS_S - 1 - j), raw + 4 * OPS_S * j,
                       4 * OPS_S * sizeof(float));
            ops_case_build(&c, op, var);
            ops_totals_add(&tot, op, ops_case_check(&c, gpu));
            ops_case_free(&c);
        }
    ops_totals_print(&tot, renderer);
    return tot.nfail != 0;
}

int main(int argc, char **argv)
{
    if (argc == 3 && !strcmp(argv[1], "write"))
        return write_cases(argv[2]);
    if (argc == 3 && !strcmp(argv[1], "check"))
        return check_cases(argv[2]);
    fprintf(stderr, "usage: webgl_ops write|check DIR\n");
    return 2;
}
