#pragma once
// The C interface of mmm_review, the loadable module holding the local HTTP server of
// `mmm golden review`. The server library (cpp-httplib) brings OpenSSL, brotli and zlib with it,
// so only this module links it: every other mmm run maps none of them. What the server answers
// is decided in mmm (review_server.cpp's Reviewer); the module only moves requests and answers,
// and only C types cross, so the two need not share a C++ ABI.
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/// Bumped whenever a declaration below changes; mmm refuses a module of another version.
#define MMM_REVIEW_ABI_VERSION 1

int mmm_review_abi_version(void);

/// An answer, filled by the handler; the strings are the handler's and need only live until it
/// is called again (the module copies them before the next request).
typedef struct {
    int status;
    const char* content_type;  ///< NUL-terminated
    const char* body;
    size_t body_size;
    int done;                  ///< non-zero: stop serving once this answer is sent
} mmm_review_answer;

/// One request: method ("GET"/"POST"), the URL's path (percent-decoded), the form or query
/// field `scene` ("" when absent) and the Host header.
typedef void (*mmm_review_handler)(void* context, const char* method, const char* path, const char* scene,
                                   const char* host, mmm_review_answer* answer);
/// Called once the server listens, with its port, before the first request is taken.
typedef void (*mmm_review_listening)(void* context, int port);

/// Serves on 127.0.0.1 at a port the system picks, one request at a time, until an answer says
/// done. Returns 0 then, or -1 when it cannot listen (nothing was called).
int mmm_review_serve(mmm_review_handler handler, mmm_review_listening listening, void* context);

#ifdef __cplusplus
}
#endif
