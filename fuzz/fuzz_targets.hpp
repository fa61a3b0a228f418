#pragma once
// The two fuzz harnesses as plain functions, so one replay binary (replay_main.cpp, built with
// any compiler) can run both over their corpora; gltf_fuzz.cpp and pipeline_fuzz.cpp each add
// the libFuzzer entry point LLVMFuzzerTestOneInput when built as a fuzzer (ECLAT_LIBFUZZER).
//
// A harness returns normally when the input loads (and the result passes its consistency checks)
// or is refused with an eclat::Error. Anything else is a finding and ends the process: another
// exception type escapes (std::terminate), a consistency check fails (abort with a message), or a
// sanitizer reports.
#include <cstddef>
#include <cstdint>

namespace eclat::fuzz {

enum class Outcome { loaded, refused };

Outcome gltf_one_input(const std::uint8_t* data, std::size_t size);
Outcome pipeline_one_input(const std::uint8_t* data, std::size_t size);
Outcome scene_one_input(const std::uint8_t* data, std::size_t size);

}  // namespace eclat::fuzz
