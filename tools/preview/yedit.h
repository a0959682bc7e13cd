/*
 * yedit.h: edits of a scene file's text in place, for the preview page.
 *
 * libfyaml 0.7.12 can parse comments (FYPCF_PARSE_COMMENTS) and emit them
 * (FYECF_OUTPUT_COMMENTS), both experimental: emitting a document it
 * parsed, unchanged, with FYECF_MODE_ORIGINAL, keeps only the trailing
 * comments of block values; it drops the comments above the first key,
 * every comment on a line of its own, the comments after flow
 * collections, the blank lines, and writes each flow collection over one
 * line per item (tests/fyaml_emit.c prints what it
 * keeps). So the scene is not emitted again: the edit finds the value's node
 * through the document API (mapping lookups, sequence items, the scalar
 * tokens' marks, the collections' first tokens from a node report) and
 * replaces only that value's bytes in the text, or inserts a new key
 * after the last one of its mapping. Everything else (comments, blank
 * lines, key order, flow or block style, number spelling) stays as the
 * user wrote it, byte for byte.
 *
 * The new value is given as YAML (a number, a name, a flow collection);
 * it is parsed alone and written back by libfyaml on one line in flow
 * style, and must then be one bracketed collection, one quoted scalar or
 * a plain scalar with no flow indicator (libfyaml's flow writing leaves
 * "a, b" unquoted), so it cannot reach outside its place. Comments inside
 * a replaced collection value are lost, and counted.
 */
#ifndef TA_PREVIEW_YEDIT_H
#define TA_PREVIEW_YEDIT_H

#include <stddef.h>

struct ye_result {
    char *text;            /* the edited file, malloc'ed, NUL-terminated */
    size_t len;
    size_t at, span;       /* where the new value is in `text` (bytes) */
    int dropped_comments;  /* comments inside the replaced value */
};

/* The address of an effect's parameter: the section (motions, base,
 * shapes, color), the effect's index in it from 1, and the parameter's
 * key. */
struct ye_addr {
    const char *section;
    size_t index;
    const char *key;
};

/* Sets the parameter at `a` to `value` (YAML), replacing its value or
 * adding the key to the effect's parameters. 0 and *out filled (free
 * out->text), or -1 with a sentence in err. The result is not checked
 * against the scene format: load it. */
int ye_set_param(const char *text, size_t len, const struct ye_addr *a, const char *value,
                 struct ye_result *out, char *err, size_t errsize);

/* Appends the effect `item` (YAML: a name, or {name: {params}}) to
 * `section`: a new line of a block list, an item of a flow list, the
 * section's new value when it was empty (or, for color, which holds one
 * effect, in place of the old one), or a new section at the end. Removes
 * the effect at `index` (from 1): its lines in a block list, the item and
 * a comma in a flow list, or the section's value (then []). Same returns
 * as ye_set_param. */
int ye_add_effect(const char *text, size_t len, const char *section, const char *item,
                  struct ye_result *out, char *err, size_t errsize);
int ye_remove_effect(const char *text, size_t len, const char *section, size_t index,
                     struct ye_result *out, char *err, size_t errsize);

#endif /* TA_PREVIEW_YEDIT_H */
