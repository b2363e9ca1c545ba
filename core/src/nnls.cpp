#include "nnls.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace bushing::core {

NnlsResult solveNnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& y, int maxIterations) {
    const Eigen::Index n = a.cols();
    if (maxIterations <= 0) maxIterations = static_cast<int>(3 * n + 10);
    NnlsResult res;
    res.w = Eigen::VectorXd::Zero(n);
    std::vector<bool> passive(static_cast<std::size_t>(n), false);
    const double tol = 10.0 * std::numeric_limits<double>::epsilon() * a.norm() *
                       static_cast<double>(std::max(a.rows(), n));

    auto solvePassive = [&](Eigen::VectorXd& z) {
        std::vector<Eigen::Index> idx;
        for (Eigen::Index j = 0; j < n; ++j)
            if (passive[static_cast<std::size_t>(j)]) idx.push_back(j);
        Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(idx.size()));
        for (std::size_t k = 0; k < idx.size(); ++k)
            sub.col(static_cast<Eigen::Index>(k)) = a.col(idx[k]);
        const Eigen::VectorXd zs = sub.colPivHouseholderQr().solve(y);
        z = Eigen::VectorXd::Zero(n);
        for (std::size_t k = 0; k < idx.size(); ++k) z(idx[k]) = zs(static_cast<Eigen::Index>(k));
    };

    int iter = 0;
    while (iter < maxIterations) {
        const Eigen::VectorXd grad = a.transpose() * (y - a * res.w);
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
        Eigen::VectorXd z;
        for (int inner = 0; inner < 3 * n + 10; ++inner) {
            ++iter;
            solvePassive(z);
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
