#include "ergolift/scenario/atomic_file.hpp"

#include <filesystem>
#include <fstream>

namespace ergolift {

bool write_file_atomically(const std::string& path, std::string_view text, std::string& error) {
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      error = temporary + ": cannot open for writing";
      return false;
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      error = temporary + ": write failed";
      std::filesystem::remove(temporary);
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    error = path + ": cannot rename the temporary file into place: " + ec.message();
    std::filesystem::remove(temporary);
    return false;
  }
  return true;
}

}  // namespace ergolift
