/*
 * mhd_lazy.c: libmicrohttpd's functions by dlsym (see mhd_lazy.h).
 */
#define MHD_LAZY_IMPL
#include "mhd_lazy.h"

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

#ifndef MHD_LIB_NAME
#error "MHD_LIB_NAME (the library's file name) comes from tools/meson.build"
#endif

struct mhd_api mhd_api;

/* The type of every pointer against the header's prototype, checked by
 * the compiler: sizeof does not evaluate its operand, so no reference to
 * the library's symbols is made (nor is the library linked). */
#define CHECK(member, fn) (void)sizeof(mhd_api.member = fn)

int mhd_lazy_load(char *err, size_t errsize)
{
    static const struct {
        const char *name;
        size_t offset;
    } syms[] = {
#define SYM(member, fn) { #fn, offsetof(struct mhd_api, member) }
        SYM(start_daemon, MHD_start_daemon),
        SYM(get_daemon_info, MHD_get_daemon_info),
        SYM(stop_daemon, MHD_stop_daemon),
        SYM(get_connection_values, MHD_get_connection_values),
        SYM(lookup_connection_value, MHD_lookup_connection_value),
        SYM(create_response_from_callback, MHD_create_response_from_callback),
        SYM(create_response_from_buffer, MHD_create_response_from_buffer),
        SYM(add_response_header, MHD_add_response_header),
        SYM(queue_response, MHD_queue_response),
        SYM(destroy_response, MHD_destroy_response),
#undef SYM
    };
    static int loaded;
    struct mhd_api api;
    void *h;
    size_t i;
    CHECK(start_daemon, MHD_start_daemon);
    CHECK(get_daemon_info, MHD_get_daemon_info);
    CHECK(stop_daemon, MHD_stop_daemon);
    CHECK(get_connection_values, MHD_get_connection_values);
    CHECK(lookup_connection_value, MHD_lookup_connection_value);
    CHECK(create_response_from_callback, MHD_create_response_from_callback);
    CHECK(create_response_from_buffer, MHD_create_response_from_buffer);
    CHECK(add_response_header, MHD_add_response_header);
    CHECK(queue_response, MHD_queue_response);
    CHECK(destroy_response, MHD_destroy_response);
    if (loaded)
        return 0;
    h = dlopen(MHD_LIB_NAME, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char *why = dlerror();
        snprintf(err, errsize, "cannot load the HTTP library %s: %s", MHD_LIB_NAME,
                 why ? why : "unknown error");
        return -1;
    }
    for (i = 0; i < sizeof(syms) / sizeof(syms[0]); i++) {
        void *p = dlsym(h, syms[i].name);
        if (!p) {
            snprintf(err, errsize, "cannot load the HTTP library %s: it has no %s", MHD_LIB_NAME,
                     syms[i].name);
            dlclose(h);
            return -1;
        }
        /* POSIX's way from a data pointer to a function pointer */
        memcpy((char *)&api + syms[i].offset, &p, sizeof(p));
    }
    mhd_api = api;
    loaded = 1;
    return 0;
}
