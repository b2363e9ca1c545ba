#include "bushing/core/viscous.hpp"

#include <algorithm>
#include <cmath>

#include "bushing/core/units.hpp"
#include "nnls.hpp"

namespace bushing::core {

std::complex<double> viscousStiffnessNPerMm(const ViscousNetwork& n, double omegaRadPerS) {
    std::complex<double> k{0.0, omegaRadPerS * n.cvNsPerMm};
    for (const auto& b : n.branches) {
        const double wt = omegaRadPerS * b.tauS();
        const double d = 1.0 + wt * wt;
        k += b.kNPerMm * std::complex<double>(wt * wt / d, wt / d);
    }
    return k;
}

std::complex<double> fractionalLawNPerMm(const FractionalLaw& law, double omegaRadPerS) {
    return law.bNsAlphaPerMm * std::pow(omegaRadPerS, law.alpha) *
           std::polar(1.0, law.alpha * kPi / 2.0);
}

FractionalLaw fractionalLawThrough(std::complex<double> target, double omegaRadPerS) {
    FractionalLaw law;
    law.alpha = 2.0 * std::arg(target) / kPi;
    law.bNsAlphaPerMm = std::abs(target) / std::pow(omegaRadPerS, law.alpha);
    return law;
}

RealizationSpec defaultRealization(double qsFrequencyHz, double calFrequencyHz) {
    RealizationSpec s;
    s.fLowHz = qsFrequencyHz / 3.0;
    s.fHighHz = 30.0 * calFrequencyHz;
    s.anchorHz = calFrequencyHz;
    return s;
}

ViscousNetwork realizeFractionalLaw(const FractionalLaw& law, const RealizationSpec& spec) {
    // Unit law (b = 1) realised on relative error, then scaled by b.
    const int nb = std::max(spec.branchCount, 1);
    const double tauMin = 1.0 / (hzToRadPerS(spec.fHighHz) * spec.tauMargin);
    const double tauMax = spec.tauMargin / hzToRadPerS(spec.fLowHz);
    std::vector<double> tau(static_cast<std::size_t>(nb));
    for (int i = 0; i < nb; ++i) {
        const double f = nb == 1 ? 0.5 : static_cast<double>(i) / (nb - 1);
        tau[static_cast<std::size_t>(i)] = tauMin * std::pow(tauMax / tauMin, f);
    }
    const double wa = hzToRadPerS(spec.anchorHz);
    const double tauCv = 1.0 / wa;  // the damper column is i*w*tauCv
    const int ncol = nb + 1;

    // Fitting frequencies: 12 per decade over the band, at least 40.
    const double decades = std::log10(spec.fHighHz / spec.fLowHz);
    const int nf = std::max(40, static_cast<int>(std::ceil(12.0 * decades)));
    const double anchorWeight = 1e3;
    Eigen::MatrixXd a(2 * nf + 2, ncol);
    Eigen::VectorXd y(2 * nf + 2);
    auto column = [&](int j, double w) -> std::complex<double> {
        if (j == nb) return {0.0, w * tauCv};
        const double wt = w * tau[static_cast<std::size_t>(j)];
        const double d = 1.0 + wt * wt;
        return {wt * wt / d, wt / d};
    };
    const FractionalLaw unit{law.alpha, 1.0};
    for (int r = 0; r <= nf; ++r) {
        const bool anchor = r == nf;
        const double f = anchor ? spec.anchorHz
                                : spec.fLowHz * std::pow(spec.fHighHz / spec.fLowHz,
                                                         static_cast<double>(r) / (nf - 1));
        const double w = hzToRadPerS(f);
        const std::complex<double> target = fractionalLawNPerMm(unit, w);
        const double scale = (anchor ? anchorWeight : 1.0) / std::abs(target);
        for (int j = 0; j < ncol; ++j) {
            const std::complex<double> c = column(j, w);
            a(2 * r, j) = c.real() * scale;
            a(2 * r + 1, j) = c.imag() * scale;
        }
        y(2 * r) = target.real() * scale;
        y(2 * r + 1) = target.imag() * scale;
    }
    const NnlsResult fit = solveNnls(a, y, 50 * ncol);
    Eigen::VectorXd wts = fit.w;

    // Make the anchor exact: minimum-norm correction on the active columns.
    const std::complex<double> ta = fractionalLawNPerMm(unit, wa);
    std::complex<double> ra{0.0, 0.0};
    for (int j = 0; j < ncol; ++j) ra += wts(j) * column(j, wa);
    const std::complex<double> res = ta - ra;
    std::vector<int> active;
    for (int j = 0; j < ncol; ++j)
        if (wts(j) > 0.0) active.push_back(j);
    if (active.size() >= 2) {
        Eigen::MatrixXd m(2, static_cast<Eigen::Index>(active.size()));
        for (std::size_t k = 0; k < active.size(); ++k) {
            const std::complex<double> c = column(active[k], wa);
            m(0, static_cast<Eigen::Index>(k)) = c.real();
            m(1, static_cast<Eigen::Index>(k)) = c.imag();
        }
        const Eigen::Vector2d rhs(res.real(), res.imag());
        const Eigen::VectorXd dw = m.transpose() * (m * m.transpose()).ldlt().solve(rhs);
        bool nonNegative = true;
        for (std::size_t k = 0; k < active.size(); ++k)
            if (wts(active[k]) + dw(static_cast<Eigen::Index>(k)) < 0.0) nonNegative = false;
        if (nonNegative)
            for (std::size_t k = 0; k < active.size(); ++k)
                wts(active[k]) += dw(static_cast<Eigen::Index>(k));
    }

    ViscousNetwork net;
    for (int j = 0; j < nb; ++j) {
        const double k = law.bNsAlphaPerMm * wts(j);
        // b = 0 (no viscous part) realises as no branches: a zero spring would make
        // tau = 0/0 and the time step NaN
        if (k > 0.0) net.branches.push_back({k, k * tau[static_cast<std::size_t>(j)]});
    }
    net.cvNsPerMm = law.bNsAlphaPerMm * wts(nb) * tauCv;
    return net;
}

}  // namespace bushing::core
