// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>
#include <cstddef>
#include <optional>
#include <vector>

namespace neurohand::engine {

/// Bounded single-producer/single-consumer queue without locks. Exactly one thread (the
/// producer, e.g. acquisition) may call tryPush(); exactly one other thread (the consumer, e.g.
/// the decoder) may call tryPop(). size(), capacity() and overruns() may be called by anyone.
/// A push into a full ring is refused and counted as an overrun: the producer decides what to
/// drop, nothing is overwritten silently.
template <class T>
class SpscRing {
public:
    /// `capacity` ≥ 1 elements.
    explicit SpscRing(std::size_t capacity)
        : m_slots(capacity + 1) {}

    /// Producer only. False (and overruns() + 1) when full.
    bool tryPush(T value) {
        const auto head = m_head.load(std::memory_order_relaxed);
        const auto next = increment(head);
        if (next == m_tail.load(std::memory_order_acquire)) {
            m_overruns.fetch_add(1, std::memory_order_relaxed);
            return false;
        }
        m_slots[head] = std::move(value);
        m_head.store(next, std::memory_order_release);
        return true;
    }

    /// Consumer only. The oldest element, or nothing when empty.
    std::optional<T> tryPop() {
        const auto tail = m_tail.load(std::memory_order_relaxed);
        if (tail == m_head.load(std::memory_order_acquire)) {
            return std::nullopt;
        }
        std::optional<T> value(std::move(m_slots[tail]));
        m_tail.store(increment(tail), std::memory_order_release);
        return value;
    }

    /// Any thread; a snapshot that may be stale by the time it is used.
    [[nodiscard]] std::size_t size() const noexcept {
        const auto head = m_head.load(std::memory_order_acquire);
        const auto tail = m_tail.load(std::memory_order_acquire);
        return head >= tail ? head - tail : head + m_slots.size() - tail;
    }

    [[nodiscard]] std::size_t capacity() const noexcept { return m_slots.size() - 1; }

    /// Any thread: pushes refused because the ring was full.
    [[nodiscard]] std::size_t overruns() const noexcept {
        return m_overruns.load(std::memory_order_relaxed);
    }

private:
    [[nodiscard]] std::size_t increment(std::size_t index) const noexcept {
        return index + 1 == m_slots.size() ? 0 : index + 1;
    }

    std::vector<T> m_slots;
    alignas(64) std::atomic<std::size_t> m_head{0};
    alignas(64) std::atomic<std::size_t> m_tail{0};
    std::atomic<std::size_t> m_overruns{0};
};

} // namespace neurohand::engine
