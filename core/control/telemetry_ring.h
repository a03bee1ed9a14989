#pragma once
/// A fixed-size ring of per-cycle samples written by one real-time thread and read by any number of
/// other threads (GUI plots, loggers, CSV export) without locks: the writer never waits, a reader
/// never blocks the writer. Each slot is a seqlock over relaxed atomic words, so the payload copy is
/// race-free in the C++ memory model; a reader that meets a slot being rewritten skips it.
///
/// T must be trivially copyable. Capacity N must be a power of two.

#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

namespace deltapick::control {

template<typename T, std::size_t N>
class TelemetryRing
{
    static_assert(std::is_trivially_copyable_v<T>);
    static_assert(N >= 2 && (N & (N - 1)) == 0, "capacity must be a power of two");
    static constexpr std::size_t kWords = (sizeof(T) + sizeof(std::uint64_t) - 1) / sizeof(std::uint64_t);

public:
    /// Writer side (one thread only). Wait-free.
    void push(const T &sample) noexcept
    {
        const std::uint64_t index = m_written.load(std::memory_order_relaxed);
        Slot &slot = m_slots[index & (N - 1)];
        slot.sequence.store(2 * index + 1, std::memory_order_relaxed); // odd: being written
        std::atomic_thread_fence(std::memory_order_release);
        std::array<std::uint64_t, kWords> words{};
        std::memcpy(words.data(), &sample, sizeof(T));
        for (std::size_t w = 0; w < kWords; ++w)
            slot.words[w].store(words[w], std::memory_order_relaxed);
        slot.sequence.store(2 * index + 2, std::memory_order_release); // even: complete
        m_written.store(index + 1, std::memory_order_release);
    }

    /// Total number of samples ever pushed.
    [[nodiscard]] std::uint64_t written() const noexcept { return m_written.load(std::memory_order_acquire); }

    /// Copies the samples with index ≥ `from` that are still in the ring (oldest first) into `out`,
    /// at most `max`; returns the index to pass next time. Samples overwritten meanwhile are skipped.
    std::uint64_t readSince(std::uint64_t from, std::vector<T> &out, std::size_t max = N) const
    {
        const std::uint64_t end = written();
        std::uint64_t begin = end > N ? std::max(from, end - N) : from;
        if (end - begin > max)
            begin = end - max;
        for (std::uint64_t i = begin; i < end; ++i) {
            T sample;
            if (read(i, sample))
                out.push_back(sample);
        }
        return end;
    }

    /// The newest sample, if any.
    bool latest(T &out) const
    {
        const std::uint64_t end = written();
        return end > 0 && read(end - 1, out);
    }

private:
    struct Slot
    {
        std::atomic<std::uint64_t> sequence{0};
        std::array<std::atomic<std::uint64_t>, kWords> words{};
    };

    bool read(std::uint64_t index, T &out) const
    {
        const Slot &slot = m_slots[index & (N - 1)];
        const std::uint64_t before = slot.sequence.load(std::memory_order_acquire);
        if (before != 2 * index + 2)
            return false;
        std::array<std::uint64_t, kWords> words{};
        for (std::size_t w = 0; w < kWords; ++w)
            words[w] = slot.words[w].load(std::memory_order_relaxed);
        std::atomic_thread_fence(std::memory_order_acquire);
        if (slot.sequence.load(std::memory_order_relaxed) != before)
            return false;
        std::memcpy(static_cast<void *>(&out), words.data(), sizeof(T)); // T is trivially copyable
        return true;
    }

    std::array<Slot, N> m_slots{};
    std::atomic<std::uint64_t> m_written{0};
};

} // namespace deltapick::control
