/*
 * gen-man-effects.c: prints the effect reference of texanim(5) from the
 * effect descriptors (public API only). The block between the BEGIN
 * EFFECTS and END EFFECTS markers of man/texanim.5 is this program's
 * output; the test suite checks that they agree, and
 * `ninja -C build update-man` rewrites the block.
 */
#include <stdio.h>
#include <string.h>

#include <texanim/texanim.h>

static const char *type_name(enum ta_param_type t)
{
    switch (t) {
    case TA_PARAM_FLOAT: return "number, may change over time";
    case TA_PARAM_INT: return "integer";
    case TA_PARAM_BOOL: return "boolean";
    case TA_PARAM_VEC3: return "[x, y, z]";
    case TA_PARAM_ENUM: return "choice";
    case TA_PARAM_COLORS: return "list of [r, g, b]";
    case TA_PARAM_FLOATS: return "list of numbers";
    case TA_PARAM_TIMEFN: return "time function";
    case TA_PARAM_TIMEFNS: return "list of time functions";
    }
    return "?";
}

/* Numbers in roff: %g is fine here (the program runs in the C locale). */
static void roff_text(const char *s)
{
    for (; *s; s++) {
        if (*s == '\\')
            fputs("\\e", stdout);
        else if (*s == '-')
            fputs("\\-", stdout);
        else
            putchar(*s);
    }
}

/* A number with roff minus signs. */
static const char *num(double v)
{
    static char buf[8][40];
    static int slot;
    char tmp[32], *o = buf[slot = (slot + 1) % 8];
    const char *c;
    snprintf(tmp, sizeof(tmp), "%g", v);
    for (c = tmp; *c; c++) {
        if (*c == '-') {
            *o++ = '\\';
            *o++ = '-';
        } else {
            *o++ = *c;
        }
    }
    *o = 0;
    return buf[slot];
}

int main(void)
{
    size_t i, k;
    int kind;
    static const char *section[] = { "Base textures (section base)", "Motions (section motions)",
                                     "Shapes (section shapes)", "Colour maps (section color)" };
    for (kind = 0; kind < TA_EFFECT_KIND_COUNT; kind++) {
        printf(".SS %s\n", section[kind]);
        for (i = 0; i < ta_effect_count(); i++) {
            const struct ta_effect_info *e = ta_effect_info_get(i);
            if ((int)e->kind != kind)
                continue;
            printf(".TP\n.B %s\n", e->name);
            roff_text(e->doc);
            printf(".\n.RS\n");
            for (k = 0; k < e->nparams; k++) {
                const struct ta_param_def *p = &e->params[k];
                printf(".TP\n.BR %s \" (", p->key);
                roff_text(type_name(p->type));
                printf(")\"\n");
                roff_text(p->doc);
                printf(".\n.br\n");
                switch (p->type) {
                case TA_PARAM_FLOAT:
                case TA_PARAM_INT:
                    printf("Default %s, range [%s, %s].\n", num(p->def[0]), num(p->min), num(p->max));
                    break;
                case TA_PARAM_BOOL:
                    printf("Default %s.\n", p->def[0] != 0 ? "true" : "false");
                    break;
                case TA_PARAM_VEC3:
                    printf("Default [%s, %s, %s], each component in [%s, %s].\n", num(p->def[0]),
                           num(p->def[1]), num(p->def[2]), num(p->min), num(p->max));
                    break;
                case TA_PARAM_ENUM: {
                    size_t j;
                    printf("One of");
                    for (j = 0; p->enums[j]; j++)
                        printf("%s \\fB%s\\fR", j ? "," : "", p->enums[j]);
                    printf("; default \\fB%s\\fR.\n", p->enums[(size_t)p->def[0]]);
                    break;
                }
                case TA_PARAM_COLORS:
                    printf("%s to %s colours.\n", num(p->min), num(p->max));
                    break;
                case TA_PARAM_FLOATS:
                    printf("Each in [%s, %s].\n", num(p->min), num(p->max));
                    break;
                case TA_PARAM_TIMEFN:
                case TA_PARAM_TIMEFNS:
                    printf("Default \\fBidentity\\fR.\n");
                    break;
                }
            }
            printf(".RE\n");
        }
    }
    return 0;
}
