#pragma once
// Entity-component storage in the style of EnTT: one sparse set per component type, views that
// walk the smallest set over packed arrays. Header-only because everything is templated on the
// component type.
//
// Handles. An Entity is 32 bits: 20 bits of slot index (up to 1,048,575 live entities; the all-ones
// index is reserved for null) and 12 bits of generation. Destroying an entity bumps its slot's
// generation, so every older handle to that slot becomes stale and every API detects it:
// get/emplace/emplace_or_replace/destroy throw eclat::Error, try_get returns nullptr, has, valid and
// remove return false. A slot whose generation would wrap past 4095 is retired instead of recycled,
// so a stale handle can never alias a newer entity.
//
// Components are any move-constructible, move-assignable type. A component may declare
//   static void on_remove(World&, Entity self);
// World calls it just before that component leaves `self` (remove, replace, destroy), while all of
// self's components are still readable; Hierarchy (transform.hpp) uses it to unlink itself.
//
// Iteration rules (views, both range-for and each()):
//  * A view walks the dense array of its smallest set (the "driver", chosen when the view is made)
//    from the back to the front, re-checking the other sets at every step.
//  * During iteration it is safe to remove the current entity's components (viewed or not) or to
//    destroy the current entity: removal swaps the last element into the hole, and the last element
//    has already been visited, so nothing is skipped or visited twice. Taking *other* entities out
//    of the driver (removing its component, destroying them) may skip or revisit; since the driver
//    depends on set sizes, avoid removing components of other entities while iterating.
//  * Creating entities and adding components is allowed. Elements appended to the driver's dense
//    array during iteration are never visited (they land behind the cursor). An entity already in
//    the driver that gains the view's other components is visited if the cursor has not passed it
//    (membership in the other sets is checked when the cursor reaches an entity).
//  * References to components are invalidated by adding or removing a component of the same type
//    (the packed array may reallocate or swap). Re-fetch after such changes; entities stay valid.
//
// Caches over the packed arrays (transform propagation keeps positions into them): every pool has
// a version, bumped whenever an entity enters or leaves it (so whenever positions or addresses may
// have moved) and by World::touch<T>() for edits a cache must hear of that change no membership
// (set_parent's links). World::context<T>() holds such a cache per World; it moves with the World.
#include "core/error.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <memory>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace eclat {

class Entity {
public:
    static constexpr unsigned index_bits = 20;
    static constexpr unsigned generation_bits = 12;
    static constexpr std::uint32_t index_mask = (1u << index_bits) - 1;
    static constexpr std::uint32_t generation_mask = (1u << generation_bits) - 1;
    static constexpr std::uint32_t max_index = index_mask - 1;  // index_mask itself marks null

    constexpr Entity() noexcept = default;  // null
    static constexpr Entity null() noexcept { return Entity{}; }
    static constexpr Entity from_parts(std::uint32_t index, std::uint32_t generation) noexcept {
        return Entity((index & index_mask) | ((generation & generation_mask) << index_bits));
    }
    static constexpr Entity from_bits(std::uint32_t bits) noexcept { return Entity(bits); }

    constexpr std::uint32_t index() const noexcept { return bits_ & index_mask; }
    constexpr std::uint32_t generation() const noexcept { return bits_ >> index_bits; }
    constexpr std::uint32_t bits() const noexcept { return bits_; }
    constexpr explicit operator bool() const noexcept { return bits_ != null_bits; }
    friend constexpr bool operator==(Entity, Entity) noexcept = default;

private:
    static constexpr std::uint32_t null_bits = 0xFFFFFFFFu;
    constexpr explicit Entity(std::uint32_t bits) noexcept : bits_(bits) {}
    std::uint32_t bits_ = null_bits;
};

// "entity 5v2" (index 5, generation 2) or "null entity": short enough for error messages.
inline std::string to_string(Entity e) {
    if (!e) return "null entity";
    return "entity " + std::to_string(e.index()) + "v" + std::to_string(e.generation());
}

class World;

namespace detail {

// The component's name as the compiler spells it, for error messages.
template <class T>
constexpr std::string_view type_name() {
    std::string_view name = __PRETTY_FUNCTION__;  // "... [with T = Foo; ...]" or "... [T = Foo]"
    const auto start = name.find("T = ") + 4;
    const auto end = name.find_first_of(";]", start);
    return name.substr(start, end - start);
}

inline std::size_t next_type_id() {
    static std::atomic<std::size_t> counter{0};
    return counter++;
}
template <class T>
std::size_t type_id() {
    static const std::size_t id = next_type_id();
    return id;
}

template <class T>
concept HasRemoveHook = requires(World& world, Entity e) { T::on_remove(world, e); };

// Entities only: sparse[index] -> position in dense, dense holds the full handle so a stale
// handle (same index, other generation) never matches.
class SparseSet {
public:
    virtual ~SparseSet() = default;

    bool contains(Entity e) const noexcept {
        const auto i = e.index();
        return e && i < sparse_.size() && sparse_[i] != npos && dense_[sparse_[i]] == e;
    }
    std::size_t size() const noexcept { return dense_.size(); }
    const std::vector<Entity>& entities() const noexcept { return dense_; }
    std::uint32_t position(Entity e) const noexcept { return sparse_[e.index()]; }  // precondition: contains(e)
    // Starts at 1 (0 means "no pool" to World::version), bumped by every push, swap_pop and touch.
    std::uint64_t version() const noexcept { return version_; }
    void touch() noexcept { ++version_; }

    virtual void before_remove(World& world, Entity e) = 0;
    virtual void erase(Entity e) = 0;  // precondition: contains(e)

protected:
    static constexpr std::uint32_t npos = 0xFFFFFFFFu;

    void push(Entity e) {  // strong guarantee: throws before changing anything
        if (e.index() >= sparse_.size()) sparse_.resize(e.index() + 1, npos);
        dense_.push_back(e);
        sparse_[e.index()] = static_cast<std::uint32_t>(dense_.size() - 1);
        ++version_;
    }
    // Moves the last entity into e's place; the caller does the same to its component array.
    void swap_pop(Entity e) noexcept {
        const auto hole = sparse_[e.index()];
        const Entity last = dense_.back();
        dense_[hole] = last;
        sparse_[last.index()] = hole;
        sparse_[e.index()] = npos;
        dense_.pop_back();
        ++version_;
    }

private:
    std::vector<std::uint32_t> sparse_;
    std::vector<Entity> dense_;
    std::uint64_t version_ = 1;
};

template <class T>
class Pool final : public SparseSet {
public:
    template <class... A>
    T& add(Entity e, A&&... args) {
        components_.emplace_back(std::forward<A>(args)...);
        try {
            push(e);
        } catch (...) {
            components_.pop_back();
            throw;
        }
        return components_.back();
    }
    T& get(Entity e) noexcept { return components_[position(e)]; }  // precondition: contains(e)
    const T& get(Entity e) const noexcept { return components_[position(e)]; }
    T* data() noexcept { return components_.data(); }  // in the order of entities()
    const T* data() const noexcept { return components_.data(); }

    void before_remove(World& world, Entity e) override {
        if constexpr (HasRemoveHook<T>) T::on_remove(world, e);
        else (void)world, (void)e;
    }
    void erase(Entity e) override {
        const auto hole = position(e);
        if (hole + 1 != components_.size()) components_[hole] = std::move(components_.back());
        components_.pop_back();
        swap_pop(e);
    }

private:
    std::vector<T> components_;
};

template <class T>
using PoolPtr = std::conditional_t<std::is_const_v<T>, const Pool<std::remove_const_t<T>>*, Pool<std::remove_const_t<T>>*>;

}  // namespace detail

// Entities having all of T... (T may be const-qualified for read-only access). Cheap to make and
// copy; holds raw pointers into the World, which must outlive it.
template <class... T>
class View {
    static_assert(sizeof...(T) > 0, "a view needs at least one component type");

public:
    explicit View(detail::PoolPtr<T>... pools) : pools_(pools...) {
        if ((!pools || ...)) return;  // a type nobody ever stored: empty view
        driver_ = std::get<0>(pools_);
        ((driver_ = pools->size() < driver_->size() ? pools : driver_), ...);
    }

    // Input iterator yielding entities; the cursor is "one past" the current dense position.
    class iterator {
    public:
        using iterator_category = std::input_iterator_tag;
        using value_type = Entity;
        using difference_type = std::ptrdiff_t;
        using reference = Entity;
        using pointer = void;

        iterator() = default;
        iterator(const View* view, std::size_t pos) : view_(view), pos_(pos) { settle(); }
        Entity operator*() const { return view_->driver_->entities()[pos_ - 1]; }
        iterator& operator++() {
            --pos_;
            settle();
            return *this;
        }
        iterator operator++(int) {
            iterator before = *this;
            ++*this;
            return before;
        }
        bool operator==(const iterator& other) const noexcept { return pos_ == other.pos_; }

    private:
        void settle() {
            while (pos_ > 0 && !view_->accepts(pos_ - 1)) --pos_;
        }
        const View* view_ = nullptr;
        std::size_t pos_ = 0;
    };

    iterator begin() const { return iterator(this, driver_ ? driver_->size() : 0); }
    iterator end() const { return iterator(this, 0); }

    // f(Entity, T&...) or f(T&...).
    template <class F>
    void each(F&& f) const {
        for (Entity e : *this) {
            if constexpr (std::is_invocable_v<F&, Entity, T&...>) f(e, fetch<T>(e)...);
            else f(fetch<T>(e)...);
        }
    }

    // Range of std::tuple<Entity, T&...>, for `for (auto [e, a, b] : view.each())`. It holds a
    // copy of the view, because range-for does not keep `world.view<...>()` alive past `.each()`.
    auto each() const {
        struct Range {
            View view;
            struct It {
                const View* view;
                iterator it;
                std::tuple<Entity, T&...> operator*() const {
                    const Entity e = *it;
                    return {e, view->template fetch<T>(e)...};
                }
                It& operator++() {
                    ++it;
                    return *this;
                }
                bool operator==(const It& other) const { return it == other.it; }
            };
            It begin() const { return {&view, view.begin()}; }
            It end() const { return {&view, view.end()}; }
        };
        return Range{*this};
    }

    bool contains(Entity e) const noexcept { return driver_ && (std::get<detail::PoolPtr<T>>(pools_)->contains(e) && ...); }
    // U must be one of T... with the same constness; e must be in the view.
    template <class U>
    U& get(Entity e) const {
        if (!contains(e))
            throw Error("View::get<" + std::string(detail::type_name<U>()) + ">: " + to_string(e) + " is not in the view");
        return fetch<U>(e);
    }
    // Upper bound on the number of entities visited: the driver's size.
    std::size_t size_hint() const noexcept { return driver_ ? driver_->size() : 0; }

private:
    template <class U>
    U& fetch(Entity e) const noexcept {  // precondition: the iterator just accepted e
        return std::get<detail::PoolPtr<U>>(pools_)->get(e);
    }
    bool accepts(std::size_t pos) const {
        if (pos >= driver_->size()) return false;  // the driver shrank under the cursor
        const Entity e = driver_->entities()[pos];
        return (std::get<detail::PoolPtr<T>>(pools_)->contains(e) && ...);
    }

    std::tuple<detail::PoolPtr<T>...> pools_;
    const detail::SparseSet* driver_ = nullptr;
};

class World {
public:
    World() = default;
    World(const World&) = delete;
    World& operator=(const World&) = delete;
    World(World&&) noexcept = default;
    World& operator=(World&&) noexcept = default;
    ~World() = default;

    Entity create() {
        if (!free_.empty()) {
            const auto index = free_.back();
            free_.pop_back();
            slots_[index].alive = true;
            ++alive_;
            return Entity::from_parts(index, slots_[index].generation);
        }
        if (slots_.size() > Entity::max_index) throw Error("World::create: out of entity slots");
        slots_.push_back({0, true});
        ++alive_;
        return Entity::from_parts(static_cast<std::uint32_t>(slots_.size() - 1), 0);
    }

    // Removes every component (after running their on_remove hooks) and recycles the slot.
    // Throws eclat::Error for a null or stale handle (destroying twice is a bug worth hearing of).
    void destroy(Entity e) {
        check_valid(e, "World::destroy");
        for (std::size_t i = 0; i < pools_.size(); ++i)  // index: a hook may add pools
            if (pools_[i] && pools_[i]->contains(e)) pools_[i]->before_remove(*this, e);
        for (auto& pool : pools_)
            if (pool && pool->contains(e)) pool->erase(e);
        Slot& slot = slots_[e.index()];
        slot.alive = false;
        --alive_;
        if (slot.generation < Entity::generation_mask) {
            ++slot.generation;
            free_.push_back(e.index());
        }  // else: retired, so no handle generation ever repeats
    }

    bool valid(Entity e) const noexcept {
        return e && e.index() < slots_.size() && slots_[e.index()].alive && slots_[e.index()].generation == e.generation();
    }
    std::size_t alive() const noexcept { return alive_; }

    template <class T, class... A>
    T& emplace(Entity e, A&&... args) {
        static_assert_component<T>();
        check_valid(e, "World::emplace");
        auto& pool = pool_for<T>();
        if (pool.contains(e))
            throw Error("World::emplace<" + std::string(detail::type_name<T>()) + ">: " + to_string(e) + " already has one");
        return pool.add(e, std::forward<A>(args)...);
    }

    template <class T, class... A>
    T& emplace_or_replace(Entity e, A&&... args) {
        static_assert_component<T>();
        check_valid(e, "World::emplace_or_replace");
        auto& pool = pool_for<T>();
        if (!pool.contains(e)) return pool.add(e, std::forward<A>(args)...);
        T replacement(std::forward<A>(args)...);  // built first: args may refer to the old value
        pool.before_remove(*this, e);
        pool_for<T>().touch();  // a whole new value: caches keyed on the version look again
        T& slot = pool_for<T>().get(e);
        slot = std::move(replacement);
        return slot;
    }

    template <class T>
    T& get(Entity e) {
        return const_cast<T&>(std::as_const(*this).get<T>(e));
    }
    template <class T>
    const T& get(Entity e) const {
        static_assert_component<T>();
        check_valid(e, "World::get<" + std::string(detail::type_name<T>()) + ">");
        const auto* pool = find_pool<T>();
        if (!pool || !pool->contains(e))
            throw Error("World::get<" + std::string(detail::type_name<T>()) + ">: " + to_string(e) + " has no " +
                        std::string(detail::type_name<T>()));
        return pool->get(e);
    }

    template <class T>
    T* try_get(Entity e) {
        return const_cast<T*>(std::as_const(*this).try_get<T>(e));
    }
    template <class T>
    const T* try_get(Entity e) const {
        static_assert_component<T>();
        const auto* pool = find_pool<T>();
        // contains() compares the full handle, so a stale one never matches.
        return pool && pool->contains(e) ? &pool->get(e) : nullptr;
    }

    template <class T>
    bool has(Entity e) const {
        return try_get<T>(e) != nullptr;
    }

    // False if e did not have T (or is stale/null); runs T's on_remove hook first.
    template <class T>
    bool remove(Entity e) {
        static_assert_component<T>();
        auto* pool = find_pool<T>();
        if (!pool || !pool->contains(e)) return false;
        pool->before_remove(*this, e);
        pool->erase(e);
        return true;
    }

    // Number of entities that have T.
    template <class T>
    std::size_t size() const {
        const auto* pool = find_pool<T>();
        return pool ? pool->size() : 0;
    }

    template <class... T>
    View<T...> view() {
        return View<T...>(&pool_for<std::remove_const_t<T>>()...);
    }
    template <class... T>
    View<const T...> view() const {
        return View<const T...>(find_pool<std::remove_const_t<T>>()...);
    }

    // T's packed array (size<T>() long, in the order of entities<T>()) and the entities that own
    // it, for systems that walk or index it directly; invalidated as references are (above).
    template <class T>
    T* packed() {
        return size<T>() ? pool_for<T>().data() : nullptr;
    }
    template <class T>
    const T* packed() const {
        const auto* pool = find_pool<T>();
        return pool && pool->size() ? pool->data() : nullptr;
    }
    template <class T>
    const std::vector<Entity>* entities() const {
        const auto* pool = find_pool<T>();
        return pool ? &pool->entities() : nullptr;
    }
    // Where e's T sits in packed<T>(); precondition: has<T>(e).
    template <class T>
    std::uint32_t position(Entity e) const {
        return find_pool<T>()->position(e);
    }

    // 0 while no T was ever stored; changes whenever an entity gains or loses a T, and at touch<T>().
    template <class T>
    std::uint64_t version() const {
        const auto* pool = find_pool<T>();
        return pool ? pool->version() : 0;
    }
    template <class T>
    void touch() {
        pool_for<T>().touch();
    }

    // Per-World state of a system (a cache), default-constructed on first use.
    template <class T>
    T& context() {
        const auto id = detail::type_id<T>();
        if (id >= contexts_.size()) contexts_.resize(id + 1);
        if (!contexts_[id]) contexts_[id] = std::make_unique<ContextHolder<T>>();
        return static_cast<ContextHolder<T>&>(*contexts_[id]).value;
    }

private:
    struct ContextSlot {
        virtual ~ContextSlot() = default;
    };
    template <class T>
    struct ContextHolder final : ContextSlot {
        T value{};
    };

    struct Slot {
        std::uint32_t generation;
        bool alive;
    };

    template <class T>
    static constexpr void static_assert_component() {
        static_assert(std::is_same_v<T, std::remove_cvref_t<T>>, "component types are plain (non-const, non-reference) types");
        static_assert(std::is_move_constructible_v<T> && std::is_move_assignable_v<T>,
                      "components must be movable (packed arrays move them on removal)");
    }

    void check_valid(Entity e, const std::string& where) const {
        if (!valid(e)) throw Error(where + ": " + to_string(e) + (e ? " is stale (destroyed, or its slot was recycled)" : ""));
    }

    template <class T>
    detail::Pool<T>& pool_for() {
        const auto id = detail::type_id<T>();
        if (id >= pools_.size()) pools_.resize(id + 1);
        if (!pools_[id]) pools_[id] = std::make_unique<detail::Pool<T>>();
        return static_cast<detail::Pool<T>&>(*pools_[id]);
    }
    template <class T>
    detail::Pool<T>* find_pool() const {
        const auto id = detail::type_id<T>();
        return id < pools_.size() ? static_cast<detail::Pool<T>*>(pools_[id].get()) : nullptr;
    }

    std::vector<Slot> slots_;
    std::vector<std::uint32_t> free_;  // LIFO: the most recently destroyed slot is reused first
    std::size_t alive_ = 0;
    std::vector<std::unique_ptr<detail::SparseSet>> pools_;  // by detail::type_id<T>()
    std::vector<std::unique_ptr<ContextSlot>> contexts_;    // by detail::type_id<T>()
};

}  // namespace eclat

template <>
struct std::hash<eclat::Entity> {
    std::size_t operator()(eclat::Entity e) const noexcept { return std::hash<std::uint32_t>{}(e.bits()); }
};
