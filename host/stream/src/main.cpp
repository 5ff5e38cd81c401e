// ergolift-stream: the `ergolift stream` subcommand as its own program.
#include "ergolift/stream/run_stream.hpp"

int main(int argc, char** argv) { return ergolift::stream::run_stream(argc, argv); }
