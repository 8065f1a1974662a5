#pragma once
// Sums of K per-cell values over the (2 h + 1)^2-cell windows centred on the cells of one row at
// a time, clipped to the grid: running column sums over the window's rows (as the window moves
// down, the rows it leaves are subtracted and the rows it enters added) and a prefix sum across
// them, so each window's sums are two reads. O(1) per window like a summed-area table (Crow
// 1984), in O(cols K) memory instead of O(rows cols K): the table of a 1024^2 grid's ten plane
// moments was 84 MB of fresh pages on every first call.
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace sistr::landing {

template <int K, typename CellValues>
class WindowRowSums {
  public:
    using Values = std::array<double, K>;

    // `cell(r, c, out)` writes the K values of cell (r, c) into out. The sums live in `storage`
    // (its memory reused when it is already large enough).
    WindowRowSums(int rows, int cols, int half_window, CellValues cell,
                  std::vector<double>& storage)
        : rows_(rows), cols_(cols), h_(half_window), cell_(cell), storage_(storage) {
        storage_.assign(static_cast<std::size_t>(2 * cols + 1) * K, 0.0);
    }

    // Centres the windows on row r; rows are visited in increasing order.
    void MoveTo(int r) {
        const int top = std::max(0, r - h_), bottom = std::min(rows_, r + h_ + 1);
        if (top >= bottom_) {
            std::fill(storage_.begin(), storage_.begin() + cols_ * K, 0.0);
            top_ = bottom_ = top;
        }
        for (; top_ < top; ++top_) AddRow(top_, -1.0);
        for (; bottom_ < bottom; ++bottom_) AddRow(bottom_, 1.0);
        const double* column = storage_.data();
        double* prefix = storage_.data() + static_cast<std::ptrdiff_t>(cols_) * K;
        for (int k = 0; k < K; ++k) prefix[k] = 0.0;
        for (int c = 0; c < cols_; ++c) {
            for (int k = 0; k < K; ++k)
                prefix[(c + 1) * K + k] = prefix[c * K + k] + column[c * K + k];
        }
    }

    // Sums over the window centred on (r, c) of the last MoveTo(r).
    void Sum(int c, Values& out) const {
        const double* prefix = storage_.data() + static_cast<std::ptrdiff_t>(cols_) * K;
        const int c0 = std::max(0, c - h_), c1 = std::min(cols_, c + h_ + 1);
        for (int k = 0; k < K; ++k) out[k] = prefix[c1 * K + k] - prefix[c0 * K + k];
    }

  private:
    void AddRow(int r, double sign) {
        Values v;
        double* column = storage_.data();
        for (int c = 0; c < cols_; ++c) {
            cell_(r, c, v);
            for (int k = 0; k < K; ++k) column[c * K + k] += sign * v[k];
        }
    }

    int rows_, cols_, h_;
    CellValues cell_;
    int top_ = 0, bottom_ = 0;      // the rows [top_, bottom_) summed in the column sums
    std::vector<double>& storage_;  // cols x K column sums, then (cols + 1) x K prefix sums
};

}  // namespace sistr::landing
