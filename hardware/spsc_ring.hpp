#pragma once

// A bounded lock-free single-producer single-consumer ring: the worker's channels for commands,
// samples and events (architecture.md, "Threads and the path of one sample"). The storage is
// allocated once, at construction; push and pop never allocate, lock or block.

#include <atomic>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <type_traits>

namespace genu::hardware {

// Fixed rather than std::hardware_destructive_interference_size, whose value g++ warns may change
// between compiler versions (the layout would then depend on the compiler).
inline constexpr std::size_t kCacheLineBytes = 64;

template <typename T> class SpscRing {
    static_assert(std::is_trivially_copyable_v<T>, "items cross threads by value");

public:
    // Capacity is minimumCapacity rounded up to a power of two, so that a slot is index & mask.
    explicit SpscRing(std::size_t minimumCapacity)
        : capacity_(roundedCapacity(minimumCapacity)), mask_(capacity_ - 1),
          slots_(std::make_unique<T[]>(capacity_))
    {
    }
    SpscRing(const SpscRing&) = delete;
    SpscRing& operator=(const SpscRing&) = delete;

    std::size_t capacity() const noexcept { return capacity_; }

    // Producer: appends item; false (and one more drop counted) when the ring is full.
    // Thread: real-time (no alloc, no lock, no throw).
    [[nodiscard]] bool push(const T& item) noexcept
    {
        const std::uint64_t head = head_.load(std::memory_order_relaxed);
        if (head - producerTailCache_ >= capacity_) {
            producerTailCache_ = tail_.load(std::memory_order_acquire);
            if (head - producerTailCache_ >= capacity_) {
                // Only the producer writes the counter; the consumer reads it.
                dropped_.store(
                    dropped_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
                return false;
            }
        }
        slots_[static_cast<std::size_t>(head) & mask_] = item;
        head_.store(head + 1, std::memory_order_release);
        return true;
    }

    // Producer: how many items a push could still place without dropping (exact for the producer,
    // since the consumer only ever frees slots).
    // Thread: real-time (no alloc, no lock, no throw).
    std::size_t freeSlots() const noexcept
    {
        const std::uint64_t used =
            head_.load(std::memory_order_relaxed) - tail_.load(std::memory_order_acquire);
        return capacity_ - static_cast<std::size_t>(used);
    }

    // Consumer: takes the oldest item into out; false when empty.
    [[nodiscard]] bool pop(T& out) noexcept
    {
        const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
        if (tail == consumerHeadCache_) {
            consumerHeadCache_ = head_.load(std::memory_order_acquire);
            if (tail == consumerHeadCache_) {
                return false;
            }
        }
        out = slots_[static_cast<std::size_t>(tail) & mask_];
        tail_.store(tail + 1, std::memory_order_release);
        return true;
    }

    // Consumer: moves up to out.size() items, oldest first; returns how many.
    std::size_t popInto(std::span<T> out) noexcept
    {
        const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
        consumerHeadCache_ = head_.load(std::memory_order_acquire);
        const auto available = static_cast<std::size_t>(consumerHeadCache_ - tail);
        const std::size_t n = available < out.size() ? available : out.size();
        for (std::size_t i = 0; i < n; ++i) {
            out[i] = slots_[static_cast<std::size_t>(tail + i) & mask_];
        }
        tail_.store(tail + n, std::memory_order_release);
        return n;
    }

    // Either side: items waiting (a snapshot; the other side may be moving).
    std::size_t size() const noexcept
    {
        const std::uint64_t tail = tail_.load(std::memory_order_acquire);
        const std::uint64_t head = head_.load(std::memory_order_acquire);
        return static_cast<std::size_t>(head - tail);
    }

    // Pushes refused because the ring was full, since construction.
    std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

private:
    static std::size_t roundedCapacity(std::size_t minimumCapacity)
    {
        if (minimumCapacity == 0 || minimumCapacity > (std::size_t{1} << 40)) {
            throw std::invalid_argument("SpscRing capacity must be between 1 and 2^40");
        }
        return std::bit_ceil(minimumCapacity);
    }

    const std::size_t capacity_;
    const std::size_t mask_;
    const std::unique_ptr<T[]> slots_;

    // 64-bit positions that only grow: head - tail is the fill level and never wraps in practice.
    // Each side's index and its cache of the other's sit on their own cache line (the class is
    // aligned to a line, so nothing after it shares tail_'s), so the producer and the consumer do
    // not invalidate each other's line on every item.
    alignas(kCacheLineBytes) std::atomic<std::uint64_t> head_{0}; // written by the producer
    std::uint64_t producerTailCache_ = 0;                         // producer's last view of tail_
    std::atomic<std::uint64_t> dropped_{0};                       // written by the producer
    alignas(kCacheLineBytes) std::atomic<std::uint64_t> tail_{0}; // written by the consumer
    std::uint64_t consumerHeadCache_ = 0;                         // consumer's last view of head_
};

// The two ends of a ring, for the two threads that share it: whoever holds the producer can only
// push, the consumer only take. The worker hands out one of each per channel, so that a second
// producer (the reason for a lock) cannot appear by accident.
template <typename T> class RingProducer {
public:
    explicit RingProducer(SpscRing<T>& ring) noexcept : ring_(&ring) { }
    // False (counted in dropped()) when the ring is full.
    [[nodiscard]] bool push(const T& item) noexcept { return ring_->push(item); }
    std::size_t freeSlots() const noexcept { return ring_->freeSlots(); }
    std::size_t capacity() const noexcept { return ring_->capacity(); }
    std::uint64_t dropped() const noexcept { return ring_->dropped(); }

private:
    SpscRing<T>* ring_;
};

template <typename T> class RingConsumer {
public:
    explicit RingConsumer(SpscRing<T>& ring) noexcept : ring_(&ring) { }
    // False when empty.
    [[nodiscard]] bool pop(T& out) noexcept { return ring_->pop(out); }
    std::size_t popInto(std::span<T> out) noexcept { return ring_->popInto(out); }
    std::size_t size() const noexcept { return ring_->size(); }
    std::size_t capacity() const noexcept { return ring_->capacity(); }
    std::uint64_t dropped() const noexcept { return ring_->dropped(); }
    // Drops everything waiting; returns how many.
    std::size_t discard() noexcept
    {
        std::size_t n = 0;
        T item;
        while (ring_->pop(item)) {
            ++n;
        }
        return n;
    }

private:
    SpscRing<T>* ring_;
};

} // namespace genu::hardware
