#include "bushing/core/export/bus_export.hpp"
#include "bushing/core/export/field_export.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "adams_text.hpp"
#include "bushing/core/design/inputs.hpp"
#include "bushing/core/evaluation/evaluation.hpp"
#include "bushing/core/measured/csv.hpp"
#include "bushing/core/model/simulation.hpp"
#include "bushing/core/support/atomic_file.hpp"
#include "bushing/core/support/units.hpp"

namespace bushing::core {

namespace {

// Text inside a TeimOrbit '...' string: a quote would end the string early and a line
// break would end the line, so ' becomes ` and control characters become blanks.
std::string busQuotedText(std::string s) {
    for (char& c : s) {
        if (c == '\'') c = '`';
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    }
    return s;
}

}  // namespace

std::string exportBusFile(const Design& d, const BusExportOptions& o) {
    if (const std::string errs = calibrationErrors(d); !errs.empty())
        throw InputError("", 0, 0, "", "the design has errors, export refused: " + errs);
    const int points = std::max(3, o.points | 1);
    std::ostringstream out;
    const std::string stamp = o.timestamp.empty() ? utcTimestampNow() : o.timestamp;
    out << "$---------------------------------------------------------------------MDI_HEADER\n"
        << "[MDI_HEADER]\n FILE_TYPE     =  'bus'\n FILE_VERSION  =  2.0\n FILE_FORMAT   =  "
           "'ASCII'\n"
        << "(COMMENTS)\n{comment_string}\n'" << busQuotedText(d.name) << "'\n"
        << "'Bushing Designer " << BUSHING_VERSION << ", exported " << stamp << "'\n"
        << "$ Static curves: elastic element plus friction backbone (virgin curve from 0).\n"
        << "$ Damping: equivalent linear c = Im K*(w_cal, x0) / w_cal of the dynamic calibration "
           "point.\n"
        << "$--------------------------------------------------------------------------UNITS\n"
        << "[UNITS]\n LENGTH = 'mm'\n FORCE  = 'newton'\n ANGLE  = 'degrees'\n MASS   = 'kg'\n "
           "TIME   = 'second'\n";
    struct Dir {
        bool modelled = false;
        ModelParameters p;
        double damping = 0.0;
        double travel = 0.0;
    };
    Dir dirs[6];
    for (const auto& [direction, r] : modelledDirections(d)) {
        const int i = directionIndex(direction);
        const CalibrationResult c = calibrate(r);
        Dir& dd = dirs[i];
        dd.modelled = true;
        dd.p = c.parameters;
        const Model m(c.parameters);
        // equivalent linear damping at the design's characteristic point: f_cal and x0
        // (rubber), the loss-angle peak (hydro); a linear bushing's own c
        const double f = r.type == BushingType::Hydro    ? r.hydro.peakFrequencyHz
                         : r.type == BushingType::Linear ? 1.0
                                                         : r.calibration.frequencyHz;
        const double w = hzToRadPerS(f);
        dd.damping = r.type == BushingType::Linear
                         ? r.linear.dampingNsPerMm()
                         : m.equivalentStiffnessNPerMm(w, r.calibration.amplitudeMm).imag() / w;
        const bool rot = isRotational(direction);
        const double asked = rot ? o.travelDeg : o.travelMm;
        dd.travel = asked > 0.0 ? asked
                                : std::max(staticCurveRangeMm(r),
                                           rot ? kBusDefaultTravelDeg : kBusDefaultTravelMm);
    }
    // an unmodelled direction is no free degree of freedom: a stiff linear default of
    // kBusUnmodelledStiffnessFactor x the stiffest modelled tangent of its kind (Kmax),
    // or the fixed default where no direction of its kind is modelled
    double stiffest[2] = {0.0, 0.0};  // translational N/mm, rotational N*mm/deg
    for (int i = 0; i < 6; ++i)
        if (dirs[i].modelled)
            stiffest[i < 3 ? 0 : 1] =
                std::max(stiffest[i < 3 ? 0 : 1], dirs[i].p.elastic.kmaxNPerMm);
    const double stiffDefault[2] = {stiffest[0] > 0.0 ? kBusUnmodelledStiffnessFactor * stiffest[0]
                                                      : kBusUnmodelledStiffnessNPerMm,
                                    stiffest[1] > 0.0 ? kBusUnmodelledStiffnessFactor * stiffest[1]
                                                      : kBusUnmodelledStiffnessNmmPerDeg};
    out << "$------------------------------------------------------------------------DAMPING\n["
           "DAMPING]\n";
    for (int i = 0; i < 6; ++i) {
        out << " " << kCurveNames[i] << "_DAMPING = " << fortranNumber(dirs[i].damping);
        if (!dirs[i].modelled) out << "   $ not modelled";
        out << "\n";
    }
    for (int i = 0; i < 6; ++i) {
        const std::string n = kCurveNames[i];
        out << "$" << std::string(std::max<std::size_t>(1, 79 - (n.size() + 6)), '-') << n
            << "_CURVE\n[" << n << "_CURVE]\n";
        const bool rot = isRotational(kAllDirections[static_cast<std::size_t>(i)]);
        const std::string xcol = rot ? std::string("a") + static_cast<char>('x' + (i - 3))
                                     : std::string(1, static_cast<char>('x' + i));
        out << " { " << xcol << "  " << static_cast<char>(std::tolower(n[0]))
            << static_cast<char>(std::tolower(n[1])) << " }\n";
        if (!dirs[i].modelled) {
            const double k = stiffDefault[rot ? 1 : 0];
            const double travel = rot ? (o.travelDeg > 0.0 ? o.travelDeg : kBusDefaultTravelDeg)
                                      : (o.travelMm > 0.0 ? o.travelMm : kBusDefaultTravelMm);
            out << "$ WARNING: direction " << kDirectionNames[i]
                << " is not modelled: stiff linear default k = " << fortranNumber(k)
                << (rot ? " N*mm/deg" : " N/mm") << " ("
                << fortranNumber(kBusUnmodelledStiffnessFactor) << " x the stiffest modelled "
                << (rot ? "rotational" : "translational") << " Kmax, or "
                << fortranNumber(rot ? kBusUnmodelledStiffnessNmmPerDeg
                                     : kBusUnmodelledStiffnessNPerMm)
                << " if none), no damping\n";
            for (double x : {-1.0, 0.0, 1.0})
                out << " " << fortranNumber(x * travel) << "  "
                    << fortranNumber(x == 0.0 ? 0.0 : k * x * travel) << "\n";
            continue;
        }
        std::vector<double> xs = linSpace(-dirs[i].travel, dirs[i].travel, points);
        const ElasticParameters& e = dirs[i].p.elastic;
        if (e.kind == ElasticKind::Table) {
            // the table's own points inside the travel, so that the curve passes through
            // them (with the side scales applied) and through its force at zero (a preload)
            for (const ElasticPoint& t : e.table)
                if (std::abs(t.deflectionMm) < dirs[i].travel) xs.push_back(t.deflectionMm);
            std::sort(xs.begin(), xs.end());
            xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
            const double f0 = ElasticCurve(e).forceN(0.0);
            out << "$ elastic table of " << e.table.size() << " points (scales "
                << fortranNumber(e.scaleNeg) << " negative, " << fortranNumber(e.scalePos)
                << " positive side)\n";
            if (f0 != 0.0)
                out << "$ force " << fortranNumber(f0) << (rot ? " N*mm" : " N")
                    << " at zero deflection (a preload)\n";
        } else if (e.kind == ElasticKind::PolynomialAsymmetric) {
            out << "$ elastic curve polynomial-asymmetric (each side its own)\n";
        }
        const std::vector<double> fs = staticBackboneForceN(dirs[i].p, xs);
        for (std::size_t k = 0; k < xs.size(); ++k)
            out << " " << fortranNumber(xs[k]) << "  " << fortranNumber(fs[k] == 0.0 ? 0.0 : fs[k])
                << "\n";
    }
    return out.str();
}

}  // namespace bushing::core
