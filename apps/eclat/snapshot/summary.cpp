#include "snapshot/reports.hpp"

namespace eclat::cli {

RunSummary summarise(const std::vector<CaseResult>& results, double seconds) {
    RunSummary s;
    s.seconds = seconds;
    for (const auto& r : results) switch (r.status) {
            case CaseStatus::pass: ++s.passed; break;
            case CaseStatus::fail: ++s.failed; break;
            case CaseStatus::new_golden: ++s.new_goldens; break;
            case CaseStatus::error: ++s.errors; break;
            case CaseStatus::missing: ++s.missing; break;
            case CaseStatus::updated: ++s.updated; break;
        }
    return s;
}

int report_rank(CaseStatus status) {
    switch (status) {
        case CaseStatus::error: return 0;
        case CaseStatus::fail: return 1;
        case CaseStatus::new_golden: return 2;
        case CaseStatus::missing: return 3;
        case CaseStatus::updated: return 4;
        case CaseStatus::pass: return 5;
    }
    return 6;
}

Json summary_json(const std::vector<CaseResult>& results, const RunSummary& s, int exit_code) {
    Json cases = Json::array();
    for (const auto& r : results) cases.push_back(r.to_json());
    return {{"total", s.total()},   {"passed", s.passed},   {"failed", s.failed},   {"new", s.new_goldens},  {"errors", s.errors},
            {"missing", s.missing}, {"updated", s.updated}, {"seconds", s.seconds}, {"exitCode", exit_code}, {"cases", cases}};
}

}  // namespace eclat::cli
