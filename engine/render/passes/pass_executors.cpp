#include "render/passes/pass_executors.hpp"

#include <array>
#include <stdexcept>
#include <utility>

namespace eclat {

namespace {

constexpr std::array<std::pair<PassKind, PassExecutor>, 4> kExecutors{{
    {PassKind::scene, execute_scene_pass},
    {PassKind::fullscreen, execute_fullscreen_pass},
    {PassKind::blit, execute_blit_pass},
    {PassKind::debug, execute_debug_pass},
}};

}  // namespace

PassExecutor pass_executor(PassKind kind) {
    for (const auto& [k, execute] : kExecutors)
        if (k == kind) return execute;
    throw std::logic_error("pass kind " + std::to_string(static_cast<int>(kind)) + " has no executor in kExecutors");
}

}  // namespace eclat
