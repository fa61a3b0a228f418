#include "render/pass_timer.hpp"

namespace eclat {

void PassTimer::set_passes(std::vector<std::string> run_order, std::vector<bool> as_declared,
                           std::vector<std::string> never_run) {
    run_order_ = std::move(run_order);
    as_declared_ = std::move(as_declared);
    never_run_ = std::move(never_run);
    for (Slot& slot : slots_) slot = Slot{};
    timings_.clear();
}

bool PassTimer::available(const Slot& slot) const {
    for (std::size_t i = 0; i < slot.queries.size(); ++i) {
        if (!slot.ran[i]) continue;
        GLuint ready = GL_FALSE;
        glGetQueryObjectuiv(slot.queries[i].get(), GL_QUERY_RESULT_AVAILABLE, &ready);
        if (!ready) return false;
    }
    return true;
}

void PassTimer::publish(Slot& slot) {
    timings_.clear();
    for (std::size_t i = 0; i < run_order_.size(); ++i) {
        PassTiming t{run_order_[i], 0.0, false};
        if (slot.ran[i]) {
            GLuint64 ns = 0;
            glGetQueryObjectui64v(slot.queries[i].get(), GL_QUERY_RESULT, &ns);
            t.gpu_ms = static_cast<double>(ns) * 1e-6;
            t.enabled = as_declared_[i];
        }
        timings_.push_back(std::move(t));
    }
    for (const auto& name : never_run_) timings_.push_back(PassTiming{name, 0.0, false});
    slot.pending = false;
}

void PassTimer::collect() {
    for (;;) {
        Slot* oldest = nullptr;
        for (Slot& slot : slots_)
            if (slot.pending && (!oldest || slot.frame < oldest->frame)) oldest = &slot;
        // Frames finish in order: when the oldest is not done, no newer one is.
        if (!oldest || !available(*oldest)) return;
        publish(*oldest);
    }
}

void PassTimer::begin_frame() {
    Slot& slot = slots_[frames_ % kSlots];
    if (slot.pending) publish(slot);  // the whole ring is in flight: this one is the oldest
    if (slot.queries.size() != run_order_.size()) {
        std::vector<GLuint> names(run_order_.size());
        if (!names.empty()) glCreateQueries(GL_TIME_ELAPSED, static_cast<GLsizei>(names.size()), names.data());
        slot.queries.clear();
        for (GLuint name : names) slot.queries.emplace_back(name);
    }
    slot.ran.assign(run_order_.size(), 0);
    if (!scratch_) {
        GLuint texture = 0, framebuffer = 0;
        glCreateTextures(GL_TEXTURE_2D, 1, &texture);
        scratch_texture_ = GlTexture(texture);
        glTextureStorage2D(texture, 1, GL_RGBA8, 1, 1);
        glCreateFramebuffers(1, &framebuffer);
        scratch_ = GlFramebuffer(framebuffer);
        glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, texture, 0);
    }
    // llvmpipe records a query's start when its rasterizer runs the scene the begin was binned
    // into, and a pass's clear starts a fresh scene, dropping commands binned before it: the
    // first pass of a frame (no scene open) came back with no start and a result of the whole
    // clock (~4 hours). A clear of a 1×1 target opens a scene for that begin to land in; the
    // first pass's framebuffer switch then runs it. Costs nothing measurable elsewhere.
    glBindFramebuffer(GL_FRAMEBUFFER, scratch_.get());
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT);
    slot.frame = frames_++;
    current_ = &slot;
}

void PassTimer::begin_pass(std::size_t pass) {
    if (!current_) return;
    glBeginQuery(GL_TIME_ELAPSED, current_->queries[pass].get());
}

void PassTimer::end_pass(std::size_t pass) {
    if (!current_) return;
    glEndQuery(GL_TIME_ELAPSED);
    glFlush();  // the end is submitted with the pass's work, not with the next pass's
    current_->ran[pass] = 1;
}

void PassTimer::end_frame() {
    if (!current_) return;
    current_->pending = true;
    current_ = nullptr;
}

}  // namespace eclat
