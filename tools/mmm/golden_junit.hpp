#pragma once
// JUnit XML for `mmm golden check|compare --junit FILE`: one <testsuite>, one <testcase> per
// scene or image, in the order they ran. No time attributes: the same run gives the same bytes,
// so a CI system's view changes only when a result does.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mmm::cli {

struct JunitCase {
    enum class Outcome { passed, failed, skipped };
    std::string name;
    Outcome outcome = Outcome::passed;
    std::string message;  ///< failed: the one-line failure (metric values); skipped: the reason
    std::string details;  ///< failed: the full text, one problem a line (may equal message)
    std::string classname;  ///< empty: the suite's name (what check and compare write)
};

/// Escapes & < > " ' and replaces the control characters XML 1.0 cannot carry (all below
/// U+0020 except tab, newline and carriage return) by '?'; tab, newline and carriage return
/// are written as character references in attribute values (which would otherwise turn them
/// into spaces) and as themselves in element text (`attribute` false).
std::string xml_escape(std::string_view text, bool attribute = true);

/// The document: an XML declaration, then
///   <testsuite name="SUITE" tests="N" failures="F" errors="0" skipped="S">
///     <testcase classname="SUITE" name="NAME"/>                                  (passed)
///     <testcase ...><failure message="MESSAGE">DETAILS</failure></testcase>      (failed)
///     <testcase ...><skipped message="REASON"/></testcase>                       (skipped)
///   </testsuite>
std::string junit_xml(const std::string& suite, const std::vector<JunitCase>& cases);

struct JunitSuite {
    std::string name;
    std::vector<JunitCase> cases;
};
/// One suite: exactly junit_xml's document; several: their <testsuite> elements inside one
/// <testsuites> (what `mmm golden merge` writes when its inputs came from different suites).
std::string junit_suites_xml(const std::vector<JunitSuite>& suites);

/// Writes junit_xml through core::write_file_atomically: a failed write leaves the old
/// file. Returns the error message, empty on success.
std::string write_junit(const std::filesystem::path& path, const std::string& suite, const std::vector<JunitCase>& cases);

}  // namespace mmm::cli
