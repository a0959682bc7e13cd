/*
 * page.h: the page's files (index.html, app.js, style.css), embedded at
 * build time by tools/embed.c --page into page_data.c.
 */
#ifndef TA_PREVIEW_PAGE_H
#define TA_PREVIEW_PAGE_H

#include <stddef.h>

struct pv_page_file {
    const char *name; /* the file's base name, e.g. "app.js" */
    const char *text;
};

extern const struct pv_page_file pv_page_files[];
extern const size_t pv_npage_files;

#endif /* TA_PREVIEW_PAGE_H */
