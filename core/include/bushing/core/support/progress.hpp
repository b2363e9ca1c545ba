#pragma once
// Progress and cancel for long core computations (fits). The core never depends on a
// GUI: the designer implements this with a progress bar and a Cancel button.
#include <string>

namespace bushing::core {

class ProgressSink {
  public:
    virtual ~ProgressSink() = default;
    // fraction in [0, 1]; stage is a short description ("global search", ...)
    virtual void progress(double fraction, const std::string& stage) = 0;
    // polled often; returning true stops the computation with its best result so far
    virtual bool cancelRequested() = 0;
};

}  // namespace bushing::core
