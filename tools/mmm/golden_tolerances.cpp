// See golden_tolerances.hpp. The reader is strict: unknown keys, duplicate keys, wrong types,
// values out of range and "images" keys naming no reference are errors, each with the line and
// column it is on, because a tolerance that silently does not apply passes what it should fail.
#include "golden_tolerances.hpp"

#include <cmath>
#include <fstream>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include "mmm/core/diagnostics.hpp"
#include "mmm/loaders/json_bounds.hpp"
#include "mmm/scene/json_positions.hpp"

namespace mmm::cli {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

constexpr std::uintmax_t k_max_tolerances_bytes = 16u << 20;
constexpr int k_max_depth = 32;  // the format needs 3 levels; deeper is an error found above it

using scene::json_text::Position;

/// Paths of keys joined with '\x1f' (a byte no key needs), each step after one: "\x1fimages\x1fa.png".
std::string member_path(const std::string& parent, const std::string& key) { return parent + '\x1f' + key; }
std::string element_path(const std::string& parent, std::size_t index) {
    return member_path(parent, std::to_string(index));
}

/// Where each key starts; positions beyond k_max_depth are not needed, as the type error above
/// them is what gets reported.
class KeyPositions {
public:
    explicit KeyPositions(std::string_view text) : locator_(text, {member_path, element_path}, k_max_depth) {}
    Position of(const std::string& path) const {
        const Position at = locator_.find(path);
        return at.line > 0 ? at : Position{1, 1};
    }
    /// The first key given twice, by its path, and where it is repeated.
    std::optional<std::pair<std::string, Position>> duplicate() const {
        if (locator_.duplicates().empty()) return std::nullopt;
        const auto& first = locator_.duplicates().front();
        return std::make_pair(first.path, first.at);
    }

private:
    scene::json_text::KeyLocator locator_;
};

std::string display_path(const std::string& path) {
    std::string out;
    std::size_t start = 1;  // paths start with the separator
    bool in_images = false;
    while (start <= path.size()) {
        const std::size_t end = std::min(path.find('\x1f', start), path.size());
        const std::string key = path.substr(start, end - start);
        if (in_images) out += "[\"" + key + "\"]";
        else out += (out.empty() ? "" : ".") + key;
        in_images = out == "images";
        start = end + 1;
    }
    return out.empty() ? "the top level" : out;
}

std::string error_line(const std::string& file, Position at, const std::string& message) {
    core::Diagnostic d;
    d.code = core::DiagCode::invalid_tolerances;
    d.where = {file, at.line, at.line > 0 ? at.column : 0};
    d.message = message;
    return core::format_diagnostic(d);
}

class Reader {
public:
    Reader(const std::string& file, const KeyPositions& positions, std::vector<std::string>& errors)
        : file_(file), positions_(positions), errors_(errors) {}

    void read(const json& root, const imagediff::DiffOptions& base, const std::vector<std::string>& known,
              Tolerances& out) {
        if (!expect_object(root, "")) return;
        out.defaults.options = base;
        for (const auto& [key, value] : root.items()) {
            const std::string path = std::string("\x1f") + key;
            if (key == "default") read_entry(value, path, false, out.defaults);
            else if (key != "images") error(path, "unknown key (the keys are \"default\" and \"images\")");
        }
        if (!root.contains("images") || !expect_object(root["images"], "\x1fimages")) return;
        const std::set<std::string> known_set(known.begin(), known.end());
        for (const auto& [name, value] : root["images"].items()) {
            const std::string path = std::string("\x1fimages\x1f") + name;
            if (known_set.count(name) == 0) {
                error(path, "no reference image has this path (paths are relative to the folder, with '/')");
                continue;
            }
            ImageTolerance entry = out.defaults;
            entry.skip = false;
            read_entry(value, path, true, entry);
            out.images[name] = entry;
        }
    }

private:
    const std::string& file_;
    const KeyPositions& positions_;
    std::vector<std::string>& errors_;

    void error(const std::string& path, const std::string& message) {
        errors_.push_back(error_line(file_, positions_.of(path), display_path(path) + ": " + message));
    }
    bool expect_object(const json& j, const std::string& path) {
        if (j.is_object()) return true;
        error(path, std::string("must be an object, not ") + j.type_name());
        return false;
    }
    void read_entry(const json& j, const std::string& path, bool image, ImageTolerance& out) {
        if (!expect_object(j, path)) return;
        for (const auto& [key, value] : j.items()) {
            const std::string child = path + '\x1f' + key;
            if (key == "fail") number(value, child, 0, false, out.options.fail);
            else if (key == "warn") number(value, child, 0, false, out.options.warn);
            else if (key == "failpercent") number(value, child, 0, true, out.options.fail_percent);
            else if (key == "warnpercent") number(value, child, 0, true, out.options.warn_percent);
            else if (key == "hardfail") number(value, child, 0, false, out.options.hard_fail);
            else if (key == "hardwarn") number(value, child, 0, false, out.options.hard_warn);
            else if (key == "why") text(value, child, &out.why);
            else if (key == "skip" && image) out.skip = text(value, child, &out.skip_reason);
            else
                error(child, std::string("unknown key (the keys are fail, warn, failpercent, warnpercent, hardfail, "
                                         "hardwarn, why") + (image ? ", skip)" : ")"));
        }
    }
    void number(const json& j, const std::string& path, double lo, bool percent, double& out) {
        if (!j.is_number()) {
            error(path, std::string("must be a number, not ") + j.type_name());
            return;
        }
        const double v = j.get<double>();
        if (!std::isfinite(v) || v < lo || (percent && v > 100.0)) {
            error(path, percent ? "must be between 0 and 100, got " + imagediff::format_number(v)
                                : "must be a number >= 0, got " + imagediff::format_number(v));
            return;
        }
        out = v;
    }
    bool text(const json& j, const std::string& path, std::string* out) {
        if (!j.is_string() || j.get<std::string>().empty()) {
            error(path, "must be a non-empty string (the reason)");
            return false;
        }
        if (out != nullptr) *out = j.get<std::string>();
        return true;
    }
};

}  // namespace

std::string describe_tolerance(const ImageTolerance& tolerance) {
    const imagediff::DiffOptions& o = tolerance.options;
    if (tolerance.skip) return "skipped: " + tolerance.skip_reason;
    if (o.fail == 0.0 && o.fail_percent == 0.0 && std::isinf(o.hard_fail)) return "exact (any differing value fails)";
    std::string text = "fail " + imagediff::format_number(o.fail) + ", failpercent " + imagediff::format_number(o.fail_percent);
    if (!std::isinf(o.hard_fail)) text += ", hardfail " + imagediff::format_number(o.hard_fail);
    return text;
}

const ImageTolerance& Tolerances::of(const std::string& relative_path) const {
    const auto it = images.find(relative_path);
    return it == images.end() ? defaults : it->second;
}

TolerancesResult parse_tolerances(std::string_view text, const std::string& file_name,
                                  const imagediff::DiffOptions& base, const std::vector<std::string>& known_images) {
    TolerancesResult result;
    result.tolerances.defaults.options = base;
    // Before parsing: no tree for text nested absurdly deep or out of proportion to its size.
    if (const auto bound = loaders::check_json_bounds(text, file_name)) {
        result.errors.push_back(core::format_diagnostic(*bound));
        return result;
    }
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        // "[json.exception.parse_error.101] parse error at line 3, column 5: WHAT": the place is
        // given our way, the explanation kept.
        std::string what = e.what();
        if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
        const Position at = core::position_in_text(text, e.byte > 0 ? e.byte - 1 : 0);
        result.errors.push_back(error_line(file_name, at, "invalid JSON: " + what));
        return result;
    } catch (const json::exception& e) {  // a number beyond double ("1e999")
        std::string what = e.what();
        if (const auto close = what.find("] "); close != std::string::npos) what = what.substr(close + 2);
        result.errors.push_back(error_line(file_name, {}, "invalid JSON: " + what));
        return result;
    }
    const KeyPositions positions(text);
    if (const auto duplicate = positions.duplicate()) {
        const auto& [path, at] = *duplicate;
        result.errors.push_back(error_line(file_name, at, display_path(path) + ": duplicate key"));
        return result;
    }
    Reader(file_name, positions, result.errors).read(root, base, known_images, result.tolerances);
    return result;
}

TolerancesResult read_tolerances(const fs::path& dir, const imagediff::DiffOptions& base,
                                 const std::vector<std::string>& known_images) {
    const fs::path path = dir / k_tolerances_file;
    const std::string name = path.string();
    TolerancesResult result;
    result.tolerances.defaults.options = base;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) return result;
    if (!fs::is_regular_file(status)) {
        result.errors.push_back(error_line(name, {}, "is not a regular file"));
        return result;
    }
    const std::uintmax_t size = fs::file_size(path, ec);
    std::ifstream in(path, std::ios::binary);
    if (ec || !in) {
        result.errors.push_back(error_line(name, {}, "cannot open the file"));
        return result;
    }
    if (size > k_max_tolerances_bytes) {
        result.errors.push_back(error_line(name, {}, "larger than 16 MiB"));
        return result;
    }
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    text.resize(static_cast<std::size_t>(in.gcount()));
    return parse_tolerances(text, name, base, known_images);
}

}  // namespace mmm::cli
