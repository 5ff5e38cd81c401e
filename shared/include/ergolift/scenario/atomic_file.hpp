#pragma once
// Writes a whole file through a temporary beside it and a rename, so that a failed write
// leaves no partial output and the previous file, if any, intact. Setup / offline work.
#include <string>
#include <string_view>

namespace ergolift {

// False and a one-line error naming the file.
bool write_file_atomically(const std::string& path, std::string_view text, std::string& error);

}  // namespace ergolift
