#include "assets/image_handoff.hpp"

#include "assets/buffer_memory.hpp"

#include <atomic>
#include <exception>
#include <vector>

namespace eclat {

namespace {
std::atomic<std::uint64_t> next_id{1};
}  // namespace

std::uint64_t ImageHandoff::offer(ImageData& image, bool srgb, bool mipmaps) {
    Pending pending{Offer{&image, srgb, mipmaps, next_id.fetch_add(1)}};
    std::unique_lock lock(mutex_);
    if (closed_ || !accepting_) return 0;
    queue_.push_back(&pending);
    changed_.notify_all();
    changed_.wait(lock, [&] { return pending.answered; });
    if (!pending.taken) return 0;
    lock.unlock();
    image.upload_id = pending.offer.id;
    if (free_taken_) {
        release_buffer(image.pixels);
        for (ImageData& level : image.mips) release_buffer(level.pixels);
        std::vector<ImageData>().swap(image.mips);
    }
    return pending.offer.id;
}

void ImageHandoff::accept() {
    std::lock_guard lock(mutex_);
    accepting_ = true;
}

void ImageHandoff::finish() {
    std::lock_guard lock(mutex_);
    finished_ = true;
    changed_.notify_all();
}

void ImageHandoff::close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    for (Pending* p : queue_) p->answered = true;  // declined
    queue_.clear();
    changed_.notify_all();
}

void ImageHandoff::serve(const std::function<bool(const Offer&)>& take) {
    for (;;) {
        Pending* pending = nullptr;
        {
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [&] { return closed_ || !queue_.empty() || finished_; });
            if (closed_ || queue_.empty()) return;  // finished with nothing left, or closed
            pending = queue_.front();
            queue_.pop_front();
        }
        // The decode thread waits on `pending` (its stack) until answered: reading its image
        // here, unlocked, races with nothing.
        bool taken = false;
        std::exception_ptr failure;
        try {
            taken = take(pending->offer);
        } catch (...) {
            failure = std::current_exception();
        }
        {
            std::lock_guard lock(mutex_);
            pending->taken = taken;
            pending->answered = true;
            changed_.notify_all();
        }
        if (failure) {
            close();
            std::rethrow_exception(failure);
        }
    }
}

}  // namespace eclat
