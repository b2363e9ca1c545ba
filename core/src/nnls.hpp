#pragma once
// Non-negative least squares (internal to the core: viscous.cpp realises the Maxwell
// network with it), Lawson & Hanson (1974) active-set algorithm:
//   minimise ||A w - y||_2 subject to w >= 0.
#include <Eigen/Dense>

namespace bushing::core {

struct NnlsResult {
    Eigen::VectorXd w;
    double residualNorm = 0.0;
    int iterations = 0;
    bool converged = false;
};

NnlsResult solveNnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& y, int maxIterations = 0);

}  // namespace bushing::core
