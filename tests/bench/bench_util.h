#pragma once
/// Small helpers shared by the deltapick-bench sub-commands: timing with medians over repeats, a
/// plain-text table, and the final JSON line that scripts compare between runs.

#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace deltapick::bench {

struct BenchOptions
{
    int repeats = 7;       ///< repeated runs; the median is reported
    bool quick = false;    ///< fewer iterations (smoke runs in CI)
    unsigned seed = 12345; ///< every random input is drawn from this seed
};

/// Median of the per-call time [ns] of `fn`, called `calls` times per run, over `repeats` runs.
template<typename Fn>
double medianNsPerCall(int repeats, int calls, Fn &&fn)
{
    std::vector<double> runs;
    runs.reserve(std::size_t(repeats));
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < calls; ++i)
            fn(i);
        const auto t1 = std::chrono::steady_clock::now();
        runs.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / calls);
    }
    std::sort(runs.begin(), runs.end());
    return runs[runs.size() / 2];
}

/// Keeps a value alive so the optimiser cannot drop the computation that produced it.
template<typename T>
inline void keep(const T &value)
{
    asm volatile("" : : "g"(&value) : "memory");
}

class Table
{
public:
    explicit Table(std::vector<std::string> header) : m_rows{std::move(header)} {}
    void add(std::vector<std::string> row) { m_rows.push_back(std::move(row)); }
    void print() const
    {
        std::vector<std::size_t> width;
        for (const auto &row : m_rows)
            for (std::size_t c = 0; c < row.size(); ++c) {
                width.resize(std::max(width.size(), row.size()), 0);
                width[c] = std::max(width[c], row[c].size());
            }
        for (std::size_t r = 0; r < m_rows.size(); ++r) {
            for (std::size_t c = 0; c < m_rows[r].size(); ++c)
                std::printf("%-*s  ", int(width[c]), m_rows[r][c].c_str());
            std::printf("\n");
            if (r == 0) {
                for (std::size_t c = 0; c < width.size(); ++c)
                    std::printf("%s  ", std::string(width[c], '-').c_str());
                std::printf("\n");
            }
        }
    }

private:
    std::vector<std::vector<std::string>> m_rows;
};

inline std::string fmt(double v, int decimals = 1)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

/// Prints the JSON object as the single last line of the benchmark's output.
inline void printJsonLine(const QJsonObject &o)
{
    std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Compact).constData());
    std::fflush(stdout);
}

} // namespace deltapick::bench
