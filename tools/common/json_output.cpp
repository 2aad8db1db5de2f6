// --json's text (json_output.hpp).
#include "json_output.hpp"

#include <nlohmann/json.hpp>

namespace mmm::cli {

std::string dump_json(const nlohmann::ordered_json& j) {
    return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace mmm::cli
