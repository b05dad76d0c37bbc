#pragma once
// Heap-free dense kernels for the readout solve. Internal header.
//
// Eigen's GEMM-based kernels (products, blocked LLT, matrix triangular solves) pack
// operand panels into scratch buffers that live on the stack only while they are below
// EIGEN_STACK_ALLOCATION_LIMIT (128 KiB) and come from the heap beyond it, which for
// Eigen's own blocking happens from systems of about 400 unknowns on. These kernels
// call Eigen only on tiles of at most kTileRows x kTileDepth (64 KiB), so the packing
// always stays on the stack, whatever the window or feature count.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace tf::esn::detail {

inline constexpr Eigen::Index kTileRows = 256;
inline constexpr Eigen::Index kTileDepth = 32;

/// dst += alpha * lhs * rhs, tiled over the rows and the inner dimension of the
/// product (rhs.cols() is used whole; keep it <= kTileRows).
template <typename Dst, typename Lhs, typename Rhs>
void add_product_tiled(Dst&& dst, const Lhs& lhs, const Rhs& rhs, double alpha) {
  const Eigen::Index rows = lhs.rows();
  const Eigen::Index depth = lhs.cols();
  for (Eigen::Index r0 = 0; r0 < rows; r0 += kTileRows) {
    const Eigen::Index nr = std::min(kTileRows, rows - r0);
    for (Eigen::Index d0 = 0; d0 < depth; d0 += kTileDepth) {
      const Eigen::Index nd = std::min(kTileDepth, depth - d0);
      dst.middleRows(r0, nr).noalias() += alpha * lhs.block(r0, d0, nr, nd) * rhs.middleRows(d0, nd);
    }
  }
}

/// Right-looking blocked Cholesky A = L L^T in place on the lower triangle of `a`
/// (the strictly upper part is neither read nor written). Panels of kTileDepth
/// columns; the trailing update is done tile by tile. Returns false if a pivot is not
/// positive (or not finite): `a` is then partly overwritten.
template <typename Derived>
bool cholesky_in_place(Eigen::MatrixBase<Derived>& a) {
  const Eigen::Index n = a.rows();
  for (Eigen::Index k = 0; k < n; k += kTileDepth) {
    const Eigen::Index kb = std::min(kTileDepth, n - k);
    auto a11 = a.block(k, k, kb, kb);
    for (Eigen::Index j = 0; j < kb; ++j) {
      const double pivot = a11(j, j) - a11.row(j).head(j).squaredNorm();
      if (!(pivot > 0.0) || !std::isfinite(pivot)) {
        return false;
      }
      const double d = std::sqrt(pivot);
      a11(j, j) = d;
      const Eigen::Index below = kb - j - 1;
      if (below > 0) {
        a11.col(j).tail(below).noalias() -= a11.block(j + 1, 0, below, j) * a11.row(j).head(j).transpose();
        a11.col(j).tail(below) /= d;
      }
    }
    const Eigen::Index rest = n - k - kb;
    if (rest == 0) {
      break;
    }
    auto a21 = a.block(k + kb, k, rest, kb);
    // A21 <- A21 L11^-T, in row chunks.
    for (Eigen::Index r0 = 0; r0 < rest; r0 += kTileRows) {
      auto chunk = a21.middleRows(r0, std::min(kTileRows, rest - r0));
      a11.template triangularView<Eigen::Lower>().transpose().template solveInPlace<Eigen::OnTheRight>(chunk);
    }
    // A22 <- A22 - A21 A21^T on the lower triangle, tile by tile.
    for (Eigen::Index j0 = 0; j0 < rest; j0 += kTileRows) {
      const Eigen::Index jb = std::min(kTileRows, rest - j0);
      const auto a21_j = a21.middleRows(j0, jb);
      a.block(k + kb + j0, k + kb + j0, jb, jb).template selfadjointView<Eigen::Lower>().rankUpdate(a21_j, -1.0);
      for (Eigen::Index i0 = j0 + jb; i0 < rest; i0 += kTileRows) {
        const Eigen::Index ib = std::min(kTileRows, rest - i0);
        a.block(k + kb + i0, k + kb + j0, ib, jb).noalias() -= a21.middleRows(i0, ib) * a21_j.transpose();
      }
    }
  }
  return true;
}

/// b <- (L L^T)^-1 b with L the lower triangle of `l` (vector triangular solves only).
template <typename Factor, typename Vector>
void cholesky_solve_in_place(const Factor& l, Vector&& b) {
  l.template triangularView<Eigen::Lower>().solveInPlace(b);
  l.template triangularView<Eigen::Lower>().transpose().solveInPlace(b);
}

}  // namespace tf::esn::detail
