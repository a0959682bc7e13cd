/*
 * mhd_lazy.h: libmicrohttpd opened with dlopen when `texanim preview`
 * starts its server, not at every start of texanim: linked, it and GnuTLS
 * (which it links, with nine more libraries and a constructor) cost about
 * 3.5 ms of CPU time and 3 MB of memory before main, a third of the
 * start-up budget of list or --help.
 *
 * Included by cmd_preview.c after <microhttpd.h>: the MHD_ functions it
 * calls are then calls through the table (the code reads as before).
 * mhd_lazy.c checks at compile time that each pointer has the type of the
 * header's function.
 */
#ifndef TA_TOOLS_MHD_LAZY_H
#define TA_TOOLS_MHD_LAZY_H

#include <stddef.h>
#include <stdint.h>

#include <microhttpd.h>

struct mhd_api {
    struct MHD_Daemon *(*start_daemon)(unsigned int flags, uint16_t port,
                                       MHD_AcceptPolicyCallback apc, void *apc_cls,
                                       MHD_AccessHandlerCallback dh, void *dh_cls, ...);
    const union MHD_DaemonInfo *(*get_daemon_info)(struct MHD_Daemon *daemon,
                                                   enum MHD_DaemonInfoType info_type, ...);
    void (*stop_daemon)(struct MHD_Daemon *daemon);
    int (*get_connection_values)(struct MHD_Connection *connection, enum MHD_ValueKind kind,
                                 MHD_KeyValueIterator iterator, void *iterator_cls);
    const char *(*lookup_connection_value)(struct MHD_Connection *connection,
                                           enum MHD_ValueKind kind, const char *key);
    struct MHD_Response *(*create_response_from_callback)(uint64_t size, size_t block_size,
                                                          MHD_ContentReaderCallback crc,
                                                          void *crc_cls,
                                                          MHD_ContentReaderFreeCallback crfc);
    struct MHD_Response *(*create_response_from_buffer)(size_t size, void *buffer,
                                                        enum MHD_ResponseMemoryMode mode);
    enum MHD_Result (*add_response_header)(struct MHD_Response *response, const char *header,
                                           const char *content);
    enum MHD_Result (*queue_response)(struct MHD_Connection *connection, unsigned int status_code,
                                      struct MHD_Response *response);
    void (*destroy_response)(struct MHD_Response *response);
};

extern struct mhd_api mhd_api;

/* Opens the library (MHD_LIB_NAME, from tools/meson.build) and fills
 * mhd_api, once; 0, or -1 with "cannot load the HTTP library NAME: why"
 * in err. Call before any MHD_ function. Not thread-safe: the preview
 * calls it in the main thread before it starts the server. */
int mhd_lazy_load(char *err, size_t errsize);

#ifndef MHD_LAZY_IMPL
#define MHD_start_daemon mhd_api.start_daemon
#define MHD_get_daemon_info mhd_api.get_daemon_info
#define MHD_stop_daemon mhd_api.stop_daemon
#define MHD_get_connection_values mhd_api.get_connection_values
#define MHD_lookup_connection_value mhd_api.lookup_connection_value
#define MHD_create_response_from_callback mhd_api.create_response_from_callback
#define MHD_create_response_from_buffer mhd_api.create_response_from_buffer
#define MHD_add_response_header mhd_api.add_response_header
#define MHD_queue_response mhd_api.queue_response
#define MHD_destroy_response mhd_api.destroy_response
#endif

#endif /* TA_TOOLS_MHD_LAZY_H */
