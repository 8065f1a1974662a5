#pragma once
// Summed-area tables (Crow 1984) of K channels at once, interleaved so that one box sum reads
// four contiguous runs of K doubles. Entry (r, c) holds the sums over rows [0, r) and columns
// [0, c); any axis-aligned box sum is then four reads, O(1) whatever the box's size.
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace sistr::landing {

template <int K>
class SummedAreaTable {
  public:
    using Values = std::array<double, K>;

    // `cell(r, c, out)` writes the K values of cell (r, c) into out. The table lives in
    // `storage`, resized (its memory reused when it is already large enough).
    template <typename CellValues>
    SummedAreaTable(int rows, int cols, CellValues&& cell, std::vector<double>& storage)
        : rows_(rows),
          cols_(cols),
          stride_(static_cast<std::size_t>(cols + 1) * K),
          sums_(storage) {
        sums_.resize(static_cast<std::size_t>(rows + 1) * stride_);
        std::fill(sums_.begin(), sums_.begin() + static_cast<std::ptrdiff_t>(stride_), 0.0);
        Values v;
        Values row_sum;
        for (int r = 0; r < rows; ++r) {
            row_sum.fill(0.0);
            const double* above = &sums_[static_cast<std::size_t>(r) * stride_];
            double* here = &sums_[static_cast<std::size_t>(r + 1) * stride_];
            for (int k = 0; k < K; ++k) here[k] = 0.0;
            for (int c = 0; c < cols; ++c) {
                cell(r, c, v);
                const std::size_t at = static_cast<std::size_t>(c + 1) * K;
                for (int k = 0; k < K; ++k) {
                    row_sum[k] += v[k];
                    here[at + k] = above[at + k] + row_sum[k];
                }
            }
        }
    }

    // Sums over rows [r0, r1) and columns [c0, c1), clipped by the caller to the grid.
    void BoxSum(int r0, int c0, int r1, int c1, Values& out) const {
        const double* a = &sums_[static_cast<std::size_t>(r0) * stride_];
        const double* b = &sums_[static_cast<std::size_t>(r1) * stride_];
        const std::size_t i0 = static_cast<std::size_t>(c0) * K,
                          i1 = static_cast<std::size_t>(c1) * K;
        for (int k = 0; k < K; ++k) out[k] = b[i1 + k] - b[i0 + k] - a[i1 + k] + a[i0 + k];
    }

    int Rows() const { return rows_; }
    int Cols() const { return cols_; }

  private:
    int rows_;
    int cols_;
    std::size_t stride_;
    std::vector<double>& sums_;
};

}  // namespace sistr::landing
