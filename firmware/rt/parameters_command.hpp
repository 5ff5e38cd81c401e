#pragma once
// `ergolift-rt parameters`: the compiled-in parameters as a parameters file.
namespace ergolift::rt {

int run_parameters(int argc, char** argv);

}  // namespace ergolift::rt
