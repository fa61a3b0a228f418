#include "snapshot/result.hpp"

#include <array>

namespace eclat::cli {

namespace {
constexpr std::array<const char*, 6> kNames = {"PASS", "FAIL", "NEW", "ERROR", "MISSING", "UPDATED"};
}

std::string status_name(CaseStatus status) { return kNames[static_cast<std::size_t>(status)]; }

bool is_failure(CaseStatus status) { return status != CaseStatus::pass && status != CaseStatus::updated; }

Json CaseResult::to_json() const {
    Json j = {{"name", name},       {"status", status_name(status)},
              {"message", message}, {"ms", ms},
              {"subject", subject}, {"golden", golden},
              {"render", render},   {"diff", diff}};
    j["phases"] = {{"setupMs", phases.setup_ms},
                   {"loadMs", phases.load_ms},
                   {"uploadMs", phases.upload_ms},
                   {"drawMs", phases.draw_ms},
                   {"readbackMs", phases.readback_ms},
                   {"finishMs", phases.finish_ms},
                   {"earlyTextures", phases.early_textures}};
    j["prefetched"] = prefetched;
    if (!metric.empty())
        j["comparison"] = {{"metric", metric},
                           {"failingPixels", failing_pixels},
                           {"totalPixels", total_pixels},
                           {"maxError", max_error},
                           {"meanError", mean_error},
                           {"threshold", threshold},
                           {"maxFailingFraction", max_failing_fraction}};
    return j;
}

CaseResult CaseResult::from_json(const Json& j) {
    CaseResult r;
    r.name = j.at("name").get<std::string>();
    const std::string status = j.at("status").get<std::string>();
    for (std::size_t i = 0; i < kNames.size(); ++i)
        if (status == kNames[i]) r.status = static_cast<CaseStatus>(i);
    r.message = j.at("message").get<std::string>();
    r.ms = j.at("ms").get<double>();
    r.subject = j.at("subject").get<std::string>();
    r.golden = j.at("golden").get<std::string>();
    r.render = j.at("render").get<std::string>();
    r.diff = j.at("diff").get<std::string>();
    if (j.contains("phases")) {
        const Json& p = j["phases"];
        r.phases = {p.at("setupMs").get<double>(), p.at("loadMs").get<double>(),     p.at("uploadMs").get<double>(),
                    p.at("drawMs").get<double>(),  p.at("readbackMs").get<double>(), p.at("finishMs").get<double>(),
                    p.value("earlyTextures", 0)};
    }
    r.prefetched = j.value("prefetched", false);
    if (j.contains("comparison")) {
        const Json& c = j["comparison"];
        r.metric = c.at("metric").get<std::string>();
        r.failing_pixels = c.at("failingPixels").get<long long>();
        r.total_pixels = c.at("totalPixels").get<long long>();
        r.max_error = c.at("maxError").get<double>();
        r.mean_error = c.at("meanError").get<double>();
        r.threshold = c.at("threshold").get<double>();
        r.max_failing_fraction = c.at("maxFailingFraction").get<double>();
    }
    return r;
}

}  // namespace eclat::cli
