// ImageHandoff: decode threads offer images and wait; the consumer takes them on its own thread.
#include <gtest/gtest.h>

#include <future>
#include <stdexcept>
#include <vector>

#include "assets/image_handoff.hpp"

namespace eclat {
namespace {

ImageData image_of_width(int width) {
    ImageData image;
    image.width = width;
    image.height = 1;
    image.pixels.assign(static_cast<std::size_t>(4 * width), 7);
    return image;
}

TEST(ImageHandoff, EachOfferIsTakenOnTheServingThreadAndGetsItsId) {
    ImageHandoff handoff;
    handoff.accept();
    ImageData a = image_of_width(3), b = image_of_width(5);
    auto offer_a = std::async(std::launch::async, [&] { return handoff.offer(a, true, true); });
    auto offer_b = std::async(std::launch::async, [&] { return handoff.offer(b, false, false); });
    std::vector<ImageHandoff::Offer> taken;
    std::vector<int> widths_read;
    // finish() only once both offers are made, as a load calls it after its last decode.
    auto finisher = std::async(std::launch::async, [&] {
        offer_a.wait();
        offer_b.wait();
        handoff.finish();
    });
    handoff.serve([&](const ImageHandoff::Offer& offer) {
        taken.push_back(offer);
        widths_read.push_back(offer.image->width);  // the decode thread waits while this reads
        return true;
    });
    finisher.get();
    const std::uint64_t id_a = offer_a.get(), id_b = offer_b.get();
    ASSERT_EQ(taken.size(), 2u);
    EXPECT_NE(id_a, 0u);
    EXPECT_NE(id_b, 0u);
    EXPECT_NE(id_a, id_b);
    EXPECT_EQ(a.upload_id, id_a);
    EXPECT_EQ(b.upload_id, id_b);
    for (const ImageHandoff::Offer& offer : taken) {
        const bool is_a = offer.image == &a;
        EXPECT_EQ(offer.id, is_a ? id_a : id_b);
        EXPECT_EQ(offer.srgb, is_a);
        EXPECT_EQ(offer.mipmaps, is_a);
    }
    EXPECT_EQ(widths_read.size(), 2u);
}

TEST(ImageHandoff, ADeclinedOfferLeavesTheImageWithoutAnId) {
    ImageHandoff handoff;
    handoff.accept();
    ImageData a = image_of_width(2);
    auto offer = std::async(std::launch::async, [&] {
        const std::uint64_t id = handoff.offer(a, true, true);
        handoff.finish();
        return id;
    });
    handoff.serve([](const ImageHandoff::Offer&) { return false; });
    EXPECT_EQ(offer.get(), 0u);
    EXPECT_EQ(a.upload_id, 0u);
}

TEST(ImageHandoff, CloseReleasesWaitingOffersAndRefusesLaterOnes) {
    ImageHandoff handoff;
    handoff.accept();
    ImageData a = image_of_width(2), b = image_of_width(2);
    // Nobody serves: without close() this offer would wait forever.
    auto waiting = std::async(std::launch::async, [&] { return handoff.offer(a, true, true); });
    handoff.close();
    EXPECT_EQ(waiting.get(), 0u);
    EXPECT_EQ(handoff.offer(b, false, true), 0u);  // returns at once
    EXPECT_EQ(a.upload_id, 0u);
    EXPECT_EQ(b.upload_id, 0u);
    handoff.serve([](const ImageHandoff::Offer&) -> bool { throw std::logic_error("a closed handoff serves nothing"); });
}

TEST(ImageHandoff, AThrowingConsumerDeclinesClosesAndRethrows) {
    ImageHandoff handoff;
    handoff.accept();
    ImageData a = image_of_width(2), b = image_of_width(2);
    auto first = std::async(std::launch::async, [&] { return handoff.offer(a, true, true); });
    EXPECT_THROW(handoff.serve([](const ImageHandoff::Offer&) -> bool { throw std::runtime_error("no GL"); }),
                 std::runtime_error);
    EXPECT_EQ(first.get(), 0u);
    EXPECT_EQ(handoff.offer(b, true, true), 0u);  // closed: a load after the failure is not held up
}

TEST(ImageHandoff, BeforeAcceptAnOfferIsDeclinedAtOnce) {
    ImageHandoff handoff;
    ImageData a = image_of_width(2), b = image_of_width(2);
    EXPECT_EQ(handoff.offer(a, true, true), 0u);  // nobody serves yet: it would wait forever
    EXPECT_EQ(a.upload_id, 0u);
    EXPECT_FALSE(a.pixels.empty());
    handoff.accept();
    auto later = std::async(std::launch::async, [&] {
        const std::uint64_t id = handoff.offer(b, true, true);
        handoff.finish();
        return id;
    });
    int served = 0;
    handoff.serve([&](const ImageHandoff::Offer& offer) { return ++served > 0 && offer.image == &b; });
    EXPECT_NE(later.get(), 0u);
    EXPECT_EQ(served, 1);
}

TEST(ImageHandoff, ServeReturnsAtFinishWhenNothingWasOffered) {
    ImageHandoff handoff;
    handoff.finish();
    int calls = 0;
    handoff.serve([&](const ImageHandoff::Offer&) { return ++calls > 0; });
    EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace eclat
