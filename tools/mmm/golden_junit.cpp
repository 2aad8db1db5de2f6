// See golden_junit.hpp.
#include "golden_junit.hpp"

#include "mmm/core/output.hpp"

namespace mmm::cli {

std::string xml_escape(std::string_view text, bool attribute) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        case '\t': out += attribute ? "&#9;" : "\t"; break;
        case '\n': out += attribute ? "&#10;" : "\n"; break;
        case '\r': out += attribute ? "&#13;" : "\r"; break;
        default: out += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
        }
    }
    return out;
}

namespace {

std::string suite_element(const std::string& suite, const std::vector<JunitCase>& cases) {
    std::size_t failures = 0, skipped = 0;
    for (const JunitCase& c : cases) {
        failures += c.outcome == JunitCase::Outcome::failed ? 1 : 0;
        skipped += c.outcome == JunitCase::Outcome::skipped ? 1 : 0;
    }
    const std::string s = xml_escape(suite);
    std::string xml = "<testsuite name=\"" + s + "\" tests=\"" + std::to_string(cases.size()) + "\" failures=\"" +
           std::to_string(failures) + "\" errors=\"0\" skipped=\"" + std::to_string(skipped) + "\">\n";
    for (const JunitCase& c : cases) {
        xml += "  <testcase classname=\"" + (c.classname.empty() ? s : xml_escape(c.classname)) + "\" name=\"" +
               xml_escape(c.name) + "\"";
        if (c.outcome == JunitCase::Outcome::passed) {
            xml += "/>\n";
        } else if (c.outcome == JunitCase::Outcome::failed) {
            xml += ">\n    <failure message=\"" + xml_escape(c.message) + "\">" + xml_escape(c.details, false) +
                   "</failure>\n  </testcase>\n";
        } else {
            xml += ">\n    <skipped message=\"" + xml_escape(c.message) + "\"/>\n  </testcase>\n";
        }
    }
    xml += "</testsuite>\n";
    return xml;
}

constexpr const char* k_declaration = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

}  // namespace

std::string junit_xml(const std::string& suite, const std::vector<JunitCase>& cases) {
    return k_declaration + suite_element(suite, cases);
}

std::string junit_suites_xml(const std::vector<JunitSuite>& suites) {
    if (suites.size() == 1) return junit_xml(suites.front().name, suites.front().cases);
    std::string xml = std::string(k_declaration) + "<testsuites>\n";
    for (const JunitSuite& suite : suites) xml += suite_element(suite.name, suite.cases);
    return xml + "</testsuites>\n";
}

std::string write_junit(const std::filesystem::path& path, const std::string& suite, const std::vector<JunitCase>& cases) {
    return core::write_file_atomically(path, junit_xml(suite, cases));
}

}  // namespace mmm::cli
