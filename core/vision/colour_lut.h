#pragma once
/// An exact BGR → colour-class table, so one pass over the image replaces cvtColor + one inRange per
/// class. Two levels: a 32×32×32 table over the top 5 bits of B, G and R answers directly for bins
/// whose 512 colours all fall in the same class (almost every bin); the few bins that straddle a class
/// boundary point to a 512-entry sub-table over the low 3 bits. Built by converting all 2²⁴ colours with
/// the same cvtColor(BGR2HSV) the paper pipeline uses and applying the same inclusive ranges, so the
/// label of every pixel equals what the per-class inRange masks say, bit for bit.

#include "core/vision/detection_types.h"

#include <cstdint>
#include <vector>

namespace deltapick::vision {

class ColourLut
{
public:
    /// Labels: 0 = no class, i + 1 = classes[i]. Classes must not overlap (validateParams()).
    void build(const std::vector<ColourClass> &classes);

    [[nodiscard]] bool isBuilt() const { return !m_coarse.empty(); }

    [[nodiscard]] std::uint8_t label(std::uint8_t b, std::uint8_t g, std::uint8_t r) const
    {
        const std::size_t bin = std::size_t(((b >> 3) << 10) | ((g >> 3) << 5) | (r >> 3));
        const std::uint8_t e = m_coarse[bin];
        if (e != kMixed)
            return e;
        return m_fine[std::size_t(m_block[bin]) * 512u + std::size_t(((b & 7) << 6) | ((g & 7) << 3) | (r & 7))];
    }

    /// 32768 bins: the label, or kMixed (then the bin's sub-table is block()[bin]). 32 KB: stays in L1.
    [[nodiscard]] const std::uint8_t *coarse() const { return m_coarse.data(); }
    [[nodiscard]] const std::uint16_t *block() const { return m_block.data(); }
    [[nodiscard]] const std::uint8_t *fine() const { return m_fine.data(); }
    /// Fraction of the 32768 bins that needed a sub-table.
    [[nodiscard]] double mixedBinFraction() const { return double(m_fine.size() / 512u) / 32768.0; }
    [[nodiscard]] std::size_t memoryBytes() const { return m_coarse.size() + m_block.size() * 2 + m_fine.size(); }

    static constexpr std::uint8_t kMixed = 0xff;

private:
    std::vector<std::uint8_t> m_coarse;
    std::vector<std::uint16_t> m_block;
    std::vector<std::uint8_t> m_fine;
};

} // namespace deltapick::vision
