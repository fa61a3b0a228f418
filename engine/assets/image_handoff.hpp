#pragma once
// Decoded images handed from a load's decode threads to the thread that uploads them, each as
// soon as it (and its mip chain) is decoded, while the other images still decode: the GL
// thread of `eclat render` uploads them instead of waiting for the whole scene (render verb,
// docs/architecture.md "Upload"). No GL here; the consumer decides what taking an image means.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>

#include "assets/image.hpp"

namespace eclat {

class ImageHandoff {
public:
    // One decoded image on offer. `image` (pixels and chain) belongs to the decode thread, which
    // waits until the consumer's `take` has returned: the consumer reads it there and keeps no
    // pointer. `srgb` is the colour space its materials sample it in; `mipmaps`, whether any of
    // them reads mipmaps (then `image->mips` is the chain for that space).
    struct Offer {
        const ImageData* image = nullptr;
        bool srgb = false;
        bool mipmaps = false;
        std::uint64_t id = 0;  // nonzero, unique in this process: what ImageData::upload_id becomes
    };

    // `free_taken`: an image the consumer took leaves its pixels and chain there: its decode
    // thread frees them (the ImageData keeps its size and type, as a released upload leaves it),
    // so the load's buffers go as their textures come instead of all at once after the load,
    // and the textures' storage can reuse their pages. For a consumer that uploads a bare glTF
    // file once and frees its CPU copies anyway (eclat render, contact-sheet).
    explicit ImageHandoff(bool free_taken = false) : free_taken_(free_taken) {}
    ImageHandoff(const ImageHandoff&) = delete;  // decode threads hold a pointer to it
    ImageHandoff& operator=(const ImageHandoff&) = delete;

    // Consumer: from now on offers wait for serve(). Before, an offer returns 0 at once: an
    // image decoded while the consumer cannot take it yet (eclat render: its context is still
    // coming up) goes the ordinary way, uploaded after the load, instead of holding its decode
    // thread and, through it, the load until the consumer is ready.
    void accept();
    // Decode thread: offers `image` and waits until the consumer took it (its id, also written
    // to image.upload_id; with free_taken its pixels are freed) or will not (0: closed, or
    // `take` threw). Returns 0 at once when closed or not accepting yet.
    std::uint64_t offer(ImageData& image, bool srgb, bool mipmaps);
    // Producer: no more offers come (the load finished, or failed). serve() then returns once
    // the offers already made are taken.
    void finish();
    // Consumer: runs `take` on this thread for each offer, in the order they came, until
    // finish(). `take` returning false or throwing declines the offer (offer() returns 0; the
    // exception is rethrown after close()).
    void serve(const std::function<bool(const Offer&)>& take);
    // Consumer: takes nothing more; waiting and later offers return 0. Idempotent; a consumer
    // that stops before finish() (an error on its side) must call it, or offers wait forever.
    void close();

private:
    struct Pending {
        Offer offer;
        bool answered = false;
        bool taken = false;
    };
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Pending*> queue_;  // offers not yet served; each lives on its decode thread's stack
    const bool free_taken_;
    bool accepting_ = false;
    bool finished_ = false;
    bool closed_ = false;
};

}  // namespace eclat
