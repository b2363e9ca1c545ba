#include "nnls.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace bushing::core {

NnlsResult solveNnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& y, int maxIterations,
                     const std::vector<bool>* startPassive) {
    const Eigen::Index n = a.cols();
    if (maxIterations <= 0) maxIterations = static_cast<int>(3 * n + 10);
    NnlsResult res;
    res.w = Eigen::VectorXd::Zero(n);
    std::vector<bool>& passive = res.passive;
    passive.assign(static_cast<std::size_t>(n), false);
    const double tol = 10.0 * std::numeric_limits<double>::epsilon() * a.norm() *
                       static_cast<double>(std::max(a.rows(), n));

    // With the thin QR A = Q R, ||A w - y||^2 = ||R w - Q^T y||^2 + const, and the gradient
    // A^T (y - A w) = R^T (Q^T y - R w): the active-set passes work on the n x n triangle
    // instead of the m x n matrix (one factorisation of A instead of one of each passive
    // subset of its columns; measured: 5x faster on the Maxwell realisation's 114 x 17).
    // Factorising [A y] gives Q^T y as the top of R's last column (cheaper than applying Q).
    Eigen::MatrixXd r;
    Eigen::VectorXd qty;
    if (a.rows() > n) {
        Eigen::MatrixXd ay(a.rows(), n + 1);
        ay << a, y;
        const Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(ay);
        r = ay.topLeftCorner(n, n).triangularView<Eigen::Upper>();
        qty = ay.col(n).head(n);
    } else {
        r = a;
        qty = y;
    }

    std::vector<Eigen::Index> idx;
    idx.reserve(static_cast<std::size_t>(n));
    Eigen::MatrixXd sub(r.rows(), n);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    auto solvePassive = [&] {
        idx.clear();
        for (Eigen::Index j = 0; j < n; ++j)
            if (passive[static_cast<std::size_t>(j)]) idx.push_back(j);
        const auto k = static_cast<Eigen::Index>(idx.size());
        for (Eigen::Index c = 0; c < k; ++c) sub.col(c) = r.col(idx[static_cast<std::size_t>(c)]);
        const Eigen::VectorXd zs = sub.leftCols(k).colPivHouseholderQr().solve(qty);
        z.setZero();
        for (Eigen::Index c = 0; c < k; ++c) z(idx[static_cast<std::size_t>(c)]) = zs(c);
    };

    int iter = 0;
    if (startPassive && startPassive->size() == passive.size()) {
        passive = *startPassive;
        ++iter;
        solvePassive();
        bool allPositive = true;
        for (Eigen::Index j = 0; j < n; ++j)
            if (passive[static_cast<std::size_t>(j)] && z(j) <= 0.0) allPositive = false;
        if (allPositive)
            res.w = z;
        else
            passive.assign(passive.size(), false);
    }
    Eigen::VectorXd grad(n);
    while (iter < maxIterations) {
        grad.noalias() = r.transpose() * (qty - r * res.w);
        Eigen::Index t = -1;
        double best = tol;
        for (Eigen::Index j = 0; j < n; ++j) {
            if (!passive[static_cast<std::size_t>(j)] && grad(j) > best) {
                best = grad(j);
                t = j;
            }
        }
        if (t < 0) {
            res.converged = true;
            break;
        }
        passive[static_cast<std::size_t>(t)] = true;
        for (int inner = 0; inner < 3 * n + 10; ++inner) {
            ++iter;
            solvePassive();
            bool allPositive = true;
            for (Eigen::Index j = 0; j < n; ++j)
                if (passive[static_cast<std::size_t>(j)] && z(j) <= 0.0) allPositive = false;
            if (allPositive) break;
            double step = 1.0;
            for (Eigen::Index j = 0; j < n; ++j) {
                if (passive[static_cast<std::size_t>(j)] && z(j) <= 0.0) {
                    const double denom = res.w(j) - z(j);
                    if (denom > 0.0) step = std::min(step, res.w(j) / denom);
                }
            }
            res.w += step * (z - res.w);
            for (Eigen::Index j = 0; j < n; ++j) {
                if (passive[static_cast<std::size_t>(j)] && res.w(j) <= 1e-300) {
                    passive[static_cast<std::size_t>(j)] = false;
                    res.w(j) = 0.0;
                }
            }
        }
        for (Eigen::Index j = 0; j < n; ++j)
            res.w(j) = passive[static_cast<std::size_t>(j)] ? std::max(z(j), 0.0) : 0.0;
    }
    res.iterations = iter;
    res.residualNorm = (a * res.w - y).norm();
    return res;
}

}  // namespace bushing::core
