#pragma once
// Non-negative least squares (internal to the core: viscous.cpp realises the Maxwell
// network with it), Lawson & Hanson (1974) active-set algorithm:
//   minimise ||A w - y||_2 subject to w >= 0.
#include <vector>

#include <Eigen/Dense>

namespace bushing::core {

struct NnlsResult {
    Eigen::VectorXd w;
    std::vector<bool> passive;  // by column: w_j > 0 (the active set's complement)
    double residualNorm = 0.0;
    int iterations = 0;
    bool converged = false;
};

// `startPassive` (by column, optional): a guess of the passive set, e.g. that of a nearby
// problem. When the least-squares solution on it is positive the iterations start there
// (usually done at once), else from w = 0. The answer is the same either way: the final w is
// the least-squares solution on the final passive set, computed the same way, and that set
// is the problem's (unique for A of full column rank, barring gradients at the tolerance).
NnlsResult solveNnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& y, int maxIterations = 0,
                     const std::vector<bool>* startPassive = nullptr);

}  // namespace bushing::core
