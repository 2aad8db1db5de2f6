#pragma once
// The values flags take, parsed the same way by every command of mmm and by mmm-view: numbers
// ("x,y,z"), sizes ("WxH"), ranges, and enum names (mmm/scene/names.hpp, a scene file's own
// spelling). A bad value is a UsageError whose message names the flag.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "mmm/scene/names.hpp"

namespace mmm::cli {

/// A bad flag value: the message CLI11 would give, so it is reported as a usage error (exit 2).
struct UsageError {
    std::string message;
};

/// "x,y,z" → numbers; exactly `n` finite floats separated by commas, no spaces needed.
/// Returns false (and sets `error`) when the text is not that.
bool parse_floats(std::string_view text, std::size_t n, float* out, std::string& error);

/// "WxH" → width, height in 1..16384, (scene::k_max_pixels allows every such size).
bool parse_size(std::string_view text, int& width, int& height, std::string& error);

/// A flag's single number in lo..hi; throws UsageError naming the flag otherwise.
float float_flag(const char* flag, const std::string& text, float lo, float hi);
int int_flag(const char* flag, const std::string& text, int lo, int hi);
/// "x,y,z"; throws UsageError naming the flag otherwise.
glm::vec3 vec3_flag(const char* flag, const std::string& text);

/// The value `text` names in the enum's table; throws UsageError "FLAG: unknown value 'TEXT'
/// (expected a, b, c)" otherwise.
template <typename Enum>
Enum enum_flag(const char* flag, const std::string& text) {
    if (const std::optional<Enum> value = scene::value_of<Enum>(text)) return *value;
    throw UsageError{std::string(flag) + ": unknown value '" + text + "' (expected " + scene::name_list<Enum>() + ")"};
}

}  // namespace mmm::cli
