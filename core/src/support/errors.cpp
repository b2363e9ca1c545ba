#include "bushing/core/support/errors.hpp"

#include <string>
#include <utility>

namespace bushing::core {

InputError::InputError(std::string f, int l, int c, std::string k, const std::string& message)
    : std::runtime_error([&] {
          std::string s;
          if (!f.empty()) s += f;
          if (l > 0) s += ":" + std::to_string(l);
          if (l > 0 && c > 0) s += ":" + std::to_string(c);
          if (!s.empty()) s += ": ";
          if (!k.empty()) s += k + ": ";
          return s + message;
      }()),
      file(std::move(f)),
      line(l),
      column(c),
      key(std::move(k)),
      detail(message) {}

}  // namespace bushing::core
