#pragma once
// The error of every host-side and setup-time reader (the scenario, the parameters and
// references files, recordings, URDFs): one line naming the file, the line or field and the
// offending value, e.g. "paper.yaml:12: contacts[0].friction: must be positive (-1)".
#include <stdexcept>

namespace ergolift {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ergolift
