#pragma once
// The text of the JSON that `--json` prints (mmm info, mmm trace, ...) and mmm view writes
// (its trace of a pinned pixel): one function, so the same object is the same bytes in both.
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace mmm::cli {

/// `j` as the text every `--json` prints: indented by 2, and always valid UTF-8: a byte from a
/// file that is not part of valid UTF-8 becomes U+FFFD (nlohmann's error_handler_t::replace),
/// where a plain dump() would throw; control characters are escaped (`\u001b`) as JSON wants.
std::string dump_json(const nlohmann::ordered_json& j);

}  // namespace mmm::cli
