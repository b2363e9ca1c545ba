#include "bushing/core/model/viscous.hpp"

#include <algorithm>
#include <cmath>

#include "bushing/core/support/units.hpp"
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

FractionalLawRealizer::FractionalLawRealizer(const RealizationSpec& spec) : spec_(spec) {
    // Unit laws (b = 1) are realised on relative error, then scaled by b.
    const int nb = std::max(spec.branchCount, 1);
    branches_ = nb;
    const double tauMin = 1.0 / (hzToRadPerS(spec.fHighHz) * spec.tauMargin);
    const double tauMax = spec.tauMargin / hzToRadPerS(spec.fLowHz);
    tauS_.resize(static_cast<std::size_t>(nb));
    for (int i = 0; i < nb; ++i) {
        const double f = nb == 1 ? 0.5 : static_cast<double>(i) / (nb - 1);
        tauS_[static_cast<std::size_t>(i)] = tauMin * std::pow(tauMax / tauMin, f);
    }
    const double wa = hzToRadPerS(spec.anchorHz);
    tauCvS_ = 1.0 / wa;

    // Fitting frequencies: 12 per decade over the band, at least 40; the anchor last.
    const double decades = std::log10(spec.fHighHz / spec.fLowHz);
    const int nf = std::max(40, static_cast<int>(std::ceil(12.0 * decades)));
    for (int r = 0; r < nf; ++r)
        omegaRadPerS_.push_back(hzToRadPerS(
            spec.fLowHz * std::pow(spec.fHighHz / spec.fLowHz, static_cast<double>(r) / (nf - 1))));
    omegaRadPerS_.push_back(wa);

    const std::size_t rows = 2 * omegaRadPerS_.size();
    columns_.resize(rows * static_cast<std::size_t>(nb + 1));
    for (std::size_t r = 0; r < omegaRadPerS_.size(); ++r) {
        const double w = omegaRadPerS_[r];
        for (int j = 0; j <= nb; ++j) {
            std::complex<double> c{0.0, w * tauCvS_};
            if (j < nb) {
                const double wt = w * tauS_[static_cast<std::size_t>(j)];
                const double d = 1.0 + wt * wt;
                c = {wt * wt / d, wt / d};
            }
            double* col = columns_.data() + static_cast<std::size_t>(j) * rows;
            col[2 * r] = c.real();
            col[2 * r + 1] = c.imag();
        }
    }
}

ViscousNetwork FractionalLawRealizer::realize(const FractionalLaw& law) {
    const int nb = branches_, ncol = nb + 1;
    const std::size_t points = omegaRadPerS_.size(), anchor = points - 1;
    const auto rows = static_cast<Eigen::Index>(2 * points);
    const Eigen::Map<const Eigen::MatrixXd> columns(columns_.data(), rows, ncol);

    // Relative error: each row divided by |b (i w)^alpha| = w^alpha, the target then being
    // the law's phase; the anchor row weighted 1e3.
    const double anchorWeight = 1e3;
    const std::complex<double> phase = std::polar(1.0, law.alpha * kPi / 2.0);
    Eigen::VectorXd rowScale(rows), y(rows);
    for (std::size_t r = 0; r < points; ++r) {
        const double weight = r == anchor ? anchorWeight : 1.0;
        const double scale = weight / std::pow(omegaRadPerS_[r], law.alpha);
        const auto row = static_cast<Eigen::Index>(2 * r);
        rowScale(row) = rowScale(row + 1) = scale;
        y(row) = weight * phase.real();
        y(row + 1) = weight * phase.imag();
    }
    const Eigen::MatrixXd a = rowScale.asDiagonal() * columns;
    const NnlsResult fit =
        solveNnls(a, y, 50 * ncol, lastPassive_.empty() ? nullptr : &lastPassive_);
    lastPassive_ = fit.passive;
    Eigen::VectorXd wts = fit.w;

    // Make the anchor exact: minimum-norm correction on the active columns.
    const auto column = [&](int j) {
        return std::complex<double>(columns(static_cast<Eigen::Index>(2 * anchor), j),
                                    columns(static_cast<Eigen::Index>(2 * anchor + 1), j));
    };
    const std::complex<double> ta = fractionalLawNPerMm({law.alpha, 1.0}, omegaRadPerS_[anchor]);
    std::complex<double> ra{0.0, 0.0};
    for (int j = 0; j < ncol; ++j) ra += wts(j) * column(j);
    const std::complex<double> res = ta - ra;
    std::vector<int> active;
    for (int j = 0; j < ncol; ++j)
        if (wts(j) > 0.0) active.push_back(j);
    if (active.size() >= 2) {
        Eigen::MatrixXd m(2, static_cast<Eigen::Index>(active.size()));
        for (std::size_t k = 0; k < active.size(); ++k) {
            const std::complex<double> c = column(active[k]);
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
    net.branches.reserve(static_cast<std::size_t>(nb));
    for (int j = 0; j < nb; ++j) {
        const double k = law.bNsAlphaPerMm * wts(j);
        // b = 0 (no viscous part) realises as no branches: a zero spring would make
        // tau = 0/0 and the time step NaN
        if (k > 0.0) net.branches.push_back({k, k * tauS_[static_cast<std::size_t>(j)]});
    }
    net.cvNsPerMm = law.bNsAlphaPerMm * wts(nb) * tauCvS_;
    return net;
}

ViscousNetwork realizeFractionalLaw(const FractionalLaw& law, const RealizationSpec& spec) {
    return FractionalLawRealizer(spec).realize(law);
}

}  // namespace bushing::core
