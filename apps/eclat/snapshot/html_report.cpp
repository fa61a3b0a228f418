#include <algorithm>
#include <cctype>

#include "core/file_io.hpp"
#include "snapshot/reports.hpp"

namespace eclat::cli {

namespace {
std::string html_escape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

// A case name as a relative URL ("lab/phong" stays, odd characters %-escaped).
std::string url_escape(const std::string& text) {
    static const char* hex = "0123456789ABCDEF";
    std::string out;
    for (unsigned char c : text) {
        if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') out += static_cast<char>(c);
        else {
            out += '%';
            out += hex[c >> 4];
            out += hex[c & 15];
        }
    }
    return out;
}

// Copies `source` to `dir`/images/<name>.<kind>.png (atomically) and returns the link to it.
std::string copy_image(const std::string& source, const std::filesystem::path& dir, const std::string& name,
                       const std::string& kind) {
    std::error_code ec;
    if (source.empty() || !std::filesystem::exists(source, ec)) return "";
    const std::string relative = "images/" + name + "." + kind + ".png";
    const std::filesystem::path target = dir / relative;
    std::filesystem::create_directories(target.parent_path());
    write_atomically(target, [&](const std::filesystem::path& tmp) {
        std::filesystem::copy_file(source, tmp, std::filesystem::copy_options::overwrite_existing);
    });
    return url_escape(relative);
}

constexpr const char* kStyle = R"(
body{font:14px system-ui,sans-serif;margin:1em;background:#1e1e1e;color:#ddd}
h1{font-size:20px} .counts span{margin-right:1em}
input#filter{font-size:14px;width:24em;padding:4px}
.case{border-top:1px solid #444;padding:.6em 0}
.status{display:inline-block;min-width:6em;font-weight:bold}
.ERROR .status{color:#f66}.FAIL .status{color:#fa4}.NEW .status{color:#6af}.MISSING .status{color:#c8f}
.PASS .status{color:#6c6}.UPDATED .status{color:#6cc}
.message{font-family:monospace;white-space:pre-wrap;color:#bbb;margin:.3em 0}
.images{display:flex;gap:8px;flex-wrap:wrap}.images figure{margin:0}
.images img{max-width:420px;image-rendering:pixelated;border:1px solid #555;display:block}
figcaption{font-size:12px;color:#999}
.slider{position:relative;display:inline-block}.slider .top{position:absolute;left:0;top:0;overflow:hidden;height:100%}
.slider .top img{max-width:none}
.hidden{display:none}
)";

// Filter by name or status; the slider shows the render over the golden up to its position;
// "flip" swaps the two on each click.
constexpr const char* kScript = R"(
const filter = document.getElementById('filter');
function applyFilter() {
  const q = filter.value.toLowerCase();
  for (const c of document.querySelectorAll('.case'))
    c.classList.toggle('hidden', q !== '' && !(c.dataset.name.toLowerCase().includes(q) || c.dataset.status.toLowerCase() === q));
}
filter.addEventListener('input', applyFilter);
for (const s of document.querySelectorAll('.slider')) {
  const base = s.querySelector('.base'), top = s.querySelector('.top'), range = s.parentElement.querySelector('input[type=range]');
  const fit = () => { top.querySelector('img').style.width = base.clientWidth + 'px'; top.style.width = range.value + '%'; };
  range.addEventListener('input', fit); base.addEventListener('load', fit); fit();
  s.parentElement.querySelector('button').addEventListener('click', () => { range.value = range.value > 50 ? 0 : 100; fit(); });
}
// For tests and the curious: how many images the page has and how many failed to load.
window.addEventListener('load', () => {
  const images = [...document.images];
  document.body.dataset.images = images.length;
  document.body.dataset.brokenImages = images.filter(i => !(i.complete && i.naturalWidth > 0)).length;
});
)";
}  // namespace

void write_html_report(const std::filesystem::path& dir, const std::vector<CaseResult>& results, const RunSummary& s) {
    std::filesystem::create_directories(dir);
    std::vector<const CaseResult*> order;
    for (const auto& r : results) order.push_back(&r);
    std::stable_sort(order.begin(), order.end(),
                     [](const CaseResult* a, const CaseResult* b) { return report_rank(a->status) < report_rank(b->status); });

    std::string html =
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>eclat snapshot report</title>"
        "<style>" +
        std::string(kStyle) + "</style></head><body>\n<h1>eclat snapshot</h1>\n<p class=\"counts\">";
    html += "<span>" + std::to_string(s.total()) + " cases</span><span>" + std::to_string(s.passed) + " PASS</span><span>" +
            std::to_string(s.failed) + " FAIL</span><span>" + std::to_string(s.new_goldens) + " NEW</span><span>" +
            std::to_string(s.errors) + " ERROR</span><span>" + std::to_string(s.missing) + " MISSING</span><span>" +
            std::to_string(s.updated) + " UPDATED</span></p>\n";
    html +=
        "<p><input id=\"filter\" type=\"search\" placeholder=\"filter: part of a name, or a status (fail, error, ...)\"></p>\n";
    for (const CaseResult* r : order) {
        const std::string status = status_name(r->status);
        html += "<div class=\"case " + status + "\" data-name=\"" + html_escape(r->name) + "\" data-status=\"" + status + "\">\n";
        html += "<div><span class=\"status\">" + status + "</span> <b>" + html_escape(r->name) + "</b> <small>" +
                html_escape(r->subject) + "</small></div>\n";
        html += "<div class=\"message\">" + html_escape(r->message) + "</div>\n";
        const std::string golden = copy_image(r->golden, dir, r->name, "golden");
        const std::string render = copy_image(r->render, dir, r->name, "render");
        const std::string diff = copy_image(r->diff, dir, r->name, "diff");
        auto figure = [](const std::string& src, const std::string& caption) {
            return "<figure><img src=\"" + src + "\" alt=\"" + caption + "\"><figcaption>" + caption + "</figcaption></figure>";
        };
        html += "<div class=\"images\">";
        if (!golden.empty()) html += figure(golden, "golden");
        if (!render.empty()) html += figure(render, "render");
        if (!diff.empty()) html += figure(diff, "diff heat map");
        if (!golden.empty() && !render.empty())
            html += "<figure><div class=\"slider\"><img class=\"base\" src=\"" + golden +
                    "\" alt=\"golden\"><div class=\"top\"><img src=\"" + render +
                    "\" alt=\"render\"></div></div><figcaption>render over golden: <input type=\"range\" min=\"0\" "
                    "max=\"100\" value=\"50\"> <button type=\"button\">flip</button></figcaption></figure>";
        html += "</div>\n</div>\n";
    }
    html += "<script>" + std::string(kScript) + "</script>\n</body></html>\n";
    write_text_file_atomically(dir / "index.html", html);
}

}  // namespace eclat::cli
