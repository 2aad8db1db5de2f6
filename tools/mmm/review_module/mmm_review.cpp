// mmm_review: cpp-httplib's server carrying requests to mmm's handler and its answers back
// (mmm_review.h).
#include "mmm_review.h"

#include <httplib.h>

#include <string>

int mmm_review_abi_version(void) { return MMM_REVIEW_ABI_VERSION; }

int mmm_review_serve(mmm_review_handler handler, mmm_review_listening listening, void* context) {
    httplib::Server server;
    // One worker: requests (and so accepts, which write references) never run at once.
    server.new_task_queue = [] { return new httplib::ThreadPool(1); };
    const int port = server.bind_to_any_port("127.0.0.1");
    if (port < 0) return -1;
    const auto answer = [&](const httplib::Request& request, httplib::Response& response) {
        const std::string scene = request.has_param("scene") ? request.get_param_value("scene") : "";
        mmm_review_answer a{404, "text/plain; charset=utf-8", "not found", 9, 0};
        handler(context, request.method.c_str(), request.path.c_str(), scene.c_str(),
                request.get_header_value("Host").c_str(), &a);
        response.status = a.status;
        response.set_content(std::string(a.body, a.body_size), a.content_type);
        response.set_header("Cache-Control", "no-store");
        if (a.done != 0) server.stop();
    };
    server.Get(".*", answer);
    server.Post(".*", answer);
    listening(context, port);
    server.listen_after_bind();
    return 0;
}
