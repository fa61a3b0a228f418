#include "core/file_io.hpp"
#include "snapshot/reports.hpp"

namespace eclat::cli {

namespace {
std::string xml_escape(const std::string& text) {
    std::string out;
    for (unsigned char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default:
                // XML 1.0 allows no control characters but tab, newline and carriage return.
                if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') out += ' ';
                else out += static_cast<char>(c);
        }
    }
    return out;
}

std::string relative_to(const std::string& path, const std::filesystem::path& dir) {
    if (path.empty()) return "";
    std::error_code ec;
    std::filesystem::path rel = std::filesystem::relative(std::filesystem::absolute(path, ec), dir, ec);
    return ec ? path : rel.generic_string();
}

std::string seconds_text(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", ms / 1000.0);
    return text;
}
}  // namespace

void write_junit(const std::filesystem::path& file, const std::vector<CaseResult>& results, const RunSummary& s) {
    std::error_code ec;
    const std::filesystem::path dir = std::filesystem::absolute(file, ec).parent_path();
    const int failures = s.failed + s.new_goldens + s.missing;
    std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    const std::string counts = " tests=\"" + std::to_string(s.total()) + "\" failures=\"" + std::to_string(failures) +
                               "\" errors=\"" + std::to_string(s.errors) + "\" skipped=\"0\" time=\"" +
                               seconds_text(s.seconds * 1000.0) + "\"";
    xml += "<testsuites name=\"eclat snapshot\"" + counts + ">\n";
    xml += "  <testsuite name=\"eclat snapshot\"" + counts + ">\n";
    for (const auto& r : results) {
        xml += "    <testcase classname=\"eclat.snapshot\" name=\"" + xml_escape(r.name) + "\" time=\"" + seconds_text(r.ms) +
               "\"";
        std::string files;
        if (!r.golden.empty()) files += "golden: " + relative_to(r.golden, dir) + "\n";
        if (!r.render.empty()) files += "render: " + relative_to(r.render, dir) + "\n";
        if (!r.diff.empty()) files += "diff: " + relative_to(r.diff, dir) + "\n";
        auto element = [&](const char* tag, const std::string& type, const std::string& message) {
            xml += ">\n      <" + std::string(tag) + " type=\"" + type + "\" message=\"" + xml_escape(message) + "\">" +
                   xml_escape(message + "\n" + files) + "</" + tag + ">\n    </testcase>\n";
        };
        switch (r.status) {
            case CaseStatus::fail: element("failure", "FAIL", r.message); break;
            case CaseStatus::new_golden: element("failure", "NEW", "no golden: " + r.message); break;
            case CaseStatus::missing: element("failure", "MISSING", r.message); break;
            case CaseStatus::error: element("error", "ERROR", r.message); break;
            case CaseStatus::updated:
                xml += ">\n      <system-out>" + xml_escape(r.message) + "</system-out>\n    </testcase>\n";
                break;
            case CaseStatus::pass: xml += "/>\n"; break;
        }
    }
    xml += "  </testsuite>\n</testsuites>\n";
    if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path());
    write_text_file_atomically(file, xml);
}

}  // namespace eclat::cli
