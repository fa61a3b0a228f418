#pragma once
// What a run prints while it goes: on a terminal one live line ("[12/200] lab/phong 45 ms")
// with every non-passing case kept above it; otherwise one plain line per case.
#include <cstdio>
#include <string>

#include "snapshot/result.hpp"

namespace eclat::cli {

class Progress {
public:
    Progress(std::FILE* stream, std::size_t total);
    void report(const CaseResult& result);
    // Clears the live line (before the summary).
    void done();

private:
    std::FILE* stream_;
    bool tty_;
    std::size_t total_, count_ = 0;
};

}  // namespace eclat::cli
