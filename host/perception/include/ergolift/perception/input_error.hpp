#pragma once
// The error of every host-side reader: one line naming the file, the line or element and
// the offending value ("walk.rec:12: field 'pelvis_imu.qw': 'abc' is not a number").
#include <stdexcept>
#include <string>

namespace ergolift::perception {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ergolift::perception
