#include "bushing/ui/evaluation.hpp"

#include <chrono>

namespace bushing::ui {

Evaluation evaluate(const core::DirectionDesign& design, std::uint64_t sequence,
                    const PlotOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    Evaluation e;
    static_cast<core::Evaluation&>(e) = core::evaluate(design, options);
    e.sequence = sequence;
    e.computeMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return e;
}

}  // namespace bushing::ui
