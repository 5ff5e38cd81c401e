#pragma once
// The URDF's text checked before urdfdom reads it. urdfdom reads numeric attributes
// leniently: "1,5" becomes 1, "heavy" or "nan" a massless link, "0.0l" a zero inertia, and
// the generator would bake those dynamics without a word. Every numeric attribute of the URDF
// specification must be a whitespace-separated list of the right count of finite decimal
// numbers, and every name (of a link, a joint, a material, and the links a joint connects)
// a word without white space or control characters: it becomes a C++ identifier and a field
// of one-line messages.
#include <string>

namespace ergolift::codegen {

// Throws InputError "PATH:LINE: <element attribute="value"> in link 'NAME': why" on the
// first attribute that is not, or when `text` is not well-formed XML.
void check_urdf_text(const std::string& path, const std::string& text);

}  // namespace ergolift::codegen
