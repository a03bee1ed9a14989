#include "core/vision/colour_lut.h"

#include <opencv2/imgproc.hpp>

#include <bit>


namespace deltapick::vision {

void ColourLut::build(const std::vector<ColourClass> &classes)
{
    m_coarse.assign(32768, 0);
    m_block.assign(32768, 0);
    m_fine.clear();
    // One slab = 8 values of B × 256 G × 256 R (index k = db << 16 | g << 8 | r), converted in one
    // cvtColor call, which keeps the temporary memory at 3 MB.
    constexpr int kSlab = 1 << 19;
    cv::Mat slab(512, 1024, CV_8UC3), hsv;
    std::vector<std::uint8_t> labels(std::size_t(kSlab) + 8);
    // Class membership as bit masks: bit c of hueSat[h][s] & val[v] set ⇔ classes[c] contains (h, s, v).
    std::vector<std::uint16_t> hueSat(256u * 256u, 0), val(256, 0);
    for (std::size_t c = 0; c < classes.size(); ++c) {
        const HsvRange &r = classes[c].range;
        const auto bit = std::uint16_t(1u << c);
        for (int hue = 0; hue < 256; ++hue)
            for (int sat = 0; sat < 256; ++sat)
                if (r.contains(hue, sat, r.valMin))
                    hueSat[std::size_t(hue) * 256u + std::size_t(sat)] |= bit;
        for (int v = r.valMin; v <= r.valMax; ++v)
            val[std::size_t(v)] |= bit;
    }
    for (int bb = 0; bb < 32; ++bb) {
        std::uint8_t *p = slab.ptr<std::uint8_t>(0);
        for (int k = 0; k < kSlab; ++k, p += 3) {
            p[0] = std::uint8_t(bb * 8 + (k >> 16));
            p[1] = std::uint8_t(k >> 8);
            p[2] = std::uint8_t(k);
        }
        cv::cvtColor(slab, hsv, cv::COLOR_BGR2HSV);
        const std::uint8_t *h = hsv.ptr<std::uint8_t>(0);
        for (int k = 0; k < kSlab; ++k, h += 3) {
            const std::uint16_t members = hueSat[std::size_t(h[0]) * 256u + h[1]] & val[h[2]];
            labels[std::size_t(k)] = members == 0 ? 0 : std::uint8_t(std::countr_zero(members) + 1);
        }
        for (int gb = 0; gb < 32; ++gb)
            for (int rb = 0; rb < 32; ++rb) {
                // The bin's 512 colours as 64 runs of 8 consecutive R values.
                auto run = [&](int db, int dg) { return labels.data() + ((db << 16) | ((gb * 8 + dg) << 8) | (rb * 8)); };
                const std::uint8_t first = *run(0, 0);
                bool uniform = true;
                for (int i = 0; i < 64 && uniform; ++i) {
                    const std::uint8_t *r = run(i >> 3, i & 7);
                    for (int j = 0; j < 8; ++j)
                        uniform = uniform && r[j] == first;
                }
                const std::size_t index = std::size_t((bb << 10) | (gb << 5) | rb);
                if (uniform) {
                    m_coarse[index] = first;
                    continue;
                }
                // At most 32768 blocks: the block number fits 16 bits.
                m_coarse[index] = kMixed;
                m_block[index] = std::uint16_t(m_fine.size() / 512u);
                for (int i = 0; i < 64; ++i) {
                    const std::uint8_t *r = run(i >> 3, i & 7); // fine index (db << 6 | dg << 3 | dr)
                    m_fine.insert(m_fine.end(), r, r + 8);
                }
            }
    }
}

} // namespace deltapick::vision
